# The Python module smart (issue 29): pybind11 bindings of the stages (smart_module.cc) and the
# package's Python files (smart/), put together in ${CMAKE_BINARY_DIR}/python/smart so that
# PYTHONPATH=build/release/python finds it; `cmake --install` puts the package in site-packages.
# Not in the sanitizer tree: an ASan module needs the runtime preloaded into python3.
# Debian's python3 (its python3-dev, python3-numpy and python3-pytest are what scripts/setup
# installs), not another one earlier on PATH (pyenv, a virtualenv), unless -DPython3_EXECUTABLE=.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG REQUIRED)

set(SMART_PYTHON_DIR ${CMAKE_BINARY_DIR}/python/smart)
# NO_EXTRAS: no link-time optimisation (the stages' libraries are not built for it) and no strip.
pybind11_add_module(smart_python MODULE NO_EXTRAS smart_module.cc)
set_target_properties(smart_python PROPERTIES OUTPUT_NAME _smart
                                              LIBRARY_OUTPUT_DIRECTORY ${SMART_PYTHON_DIR})
target_link_libraries(smart_python PRIVATE smart_backends smart_eval smart_controllers smart_attention smart_stereo smart_calibration
                                           smart_sim smart_saliency
                                           smart_config nlohmann_json::nlohmann_json)

# The package's .py files, copied at build time so that an edit reaches the build tree.
file(GLOB smart_python_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/smart/*.py)
set(copied)
foreach(source ${smart_python_sources})
  get_filename_component(name ${source} NAME)
  add_custom_command(OUTPUT ${SMART_PYTHON_DIR}/${name}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${source} ${SMART_PYTHON_DIR}/${name}
                     DEPENDS ${source} VERBATIM)
  list(APPEND copied ${SMART_PYTHON_DIR}/${name})
endforeach()
add_custom_target(smart_python_files ALL DEPENDS ${copied})
add_dependencies(smart_python smart_python_files)

# Where Debian's python3 looks under a prefix (/usr/local by default): lib/python3.X/dist-packages.
set(smart_python_site lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages)
install(TARGETS smart_python LIBRARY DESTINATION ${smart_python_site}/smart)
install(FILES ${smart_python_sources} DESTINATION ${smart_python_site}/smart)

# The interpreter the module is built for, for the tests (tests/python).
set(SMART_PYTHON_EXECUTABLE ${Python3_EXECUTABLE} PARENT_SCOPE)
