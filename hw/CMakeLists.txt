# The real head (issue 6): link protocol, ATmega128 firmware, simavr bench, serial backend.
# The head's constants reach the firmware, the bench and the serial backend through one header
# made from the model, committed (hw/constants/smart_head_constants.h) so that none of them needs
# MuJoCo to build; the test hw_head_constants_current fails when it no longer matches the model,
# and `cmake --build build/release --target smart_head_constants_update` rewrites it.
set(SMART_HEAD_CONSTANTS_DIR ${CMAKE_CURRENT_SOURCE_DIR}/constants CACHE INTERNAL "")
set(SMART_HEAD_CONSTANTS_H ${SMART_HEAD_CONSTANTS_DIR}/smart_head_constants.h)

add_executable(smart_head_constants_gen constants/head_constants_gen.cc)
target_link_libraries(smart_head_constants_gen PRIVATE smart_sim)
# Run from the source folder: the header names the model by its path there.
add_custom_target(smart_head_constants_update
  COMMAND smart_head_constants_gen models/smart_head.xml ${SMART_HEAD_CONSTANTS_H}
  WORKING_DIRECTORY ${SMART_SOURCE_DIR}
  COMMENT "Head constants from models/smart_head.xml -> hw/constants/smart_head_constants.h")

add_subdirectory(protocol)
add_subdirectory(firmware)
add_subdirectory(bench)
add_subdirectory(serial)
