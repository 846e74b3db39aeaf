# Fails when the committed hw/constants/smart_head_constants.h is not what the generator makes of
# models/smart_head.xml now (the model changed, the header did not): run by ctest
# (hw_head_constants_current). Fix: cmake --build build/release --target smart_head_constants_update
#   cmake -DGENERATOR=... -DSOURCE_DIR=... -DOUT=... -P check_head_constants.cmake
foreach(var GENERATOR SOURCE_DIR OUT)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "check_head_constants.cmake: -D${var}=... is required")
  endif()
endforeach()
execute_process(COMMAND ${GENERATOR} models/smart_head.xml ${OUT}
                WORKING_DIRECTORY ${SOURCE_DIR} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "smart_head_constants_gen failed (${rc})")
endif()
set(committed ${SOURCE_DIR}/hw/constants/smart_head_constants.h)
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${OUT} ${committed} RESULT_VARIABLE differ)
if(NOT differ EQUAL 0)
  file(READ ${OUT} now)
  message(FATAL_ERROR "hw/constants/smart_head_constants.h is stale; models/smart_head.xml gives:\n"
                      "${now}\nrun: cmake --build build/release --target smart_head_constants_update")
endif()
message(STATUS "hw/constants/smart_head_constants.h matches models/smart_head.xml")
