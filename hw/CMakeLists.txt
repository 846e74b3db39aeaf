# The real head (issue 6): link protocol, ATmega128 firmware, simavr bench, serial backend.
# The head's constants reach the firmware through one generated header made from the model.
set(SMART_HW_GENERATED_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated CACHE INTERNAL "")
set(SMART_HEAD_CONSTANTS_H ${SMART_HW_GENERATED_DIR}/smart_head_constants.h)

add_executable(smart_head_constants_gen constants/head_constants_gen.cc)
target_link_libraries(smart_head_constants_gen PRIVATE smart_sim)
add_custom_command(
  OUTPUT ${SMART_HEAD_CONSTANTS_H}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${SMART_HW_GENERATED_DIR}
  COMMAND smart_head_constants_gen ${SMART_SOURCE_DIR}/models/smart_head.xml ${SMART_HEAD_CONSTANTS_H}
  DEPENDS smart_head_constants_gen ${SMART_SOURCE_DIR}/models/smart_head.xml
  COMMENT "Head constants from models/smart_head.xml -> smart_head_constants.h")
add_custom_target(smart_head_constants DEPENDS ${SMART_HEAD_CONSTANTS_H})

add_subdirectory(protocol)
add_subdirectory(firmware)
add_subdirectory(bench)
add_subdirectory(serial)
