# The Python module's pytest suites (issue 29): one ctest per file, Python.<file>, label
# python_nosan (the module is built in the Release tree only: src/python/CMakeLists.txt).
if(SMART_SANITIZE)
  return()
endif()
file(GLOB smart_python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(file ${smart_python_tests})
  get_filename_component(stem ${file} NAME_WE)
  add_test(NAME Python.${stem}
           COMMAND ${SMART_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${file}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(Python.${stem} PROPERTIES
    LABELS python_nosan TIMEOUT 600
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;SMART_HOME=${SMART_SOURCE_DIR};SMART_BINARY=$<TARGET_FILE:smart>")
endforeach()
