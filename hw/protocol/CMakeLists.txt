# The protocol in C, compiled for the host here and for the AVR by hw/firmware.
add_library(smart_hw_protocol STATIC smart_protocol.c)
target_include_directories(smart_hw_protocol PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
set_target_properties(smart_hw_protocol PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON
                      POSITION_INDEPENDENT_CODE ON)

# The byte-level examples of docs/PROTOCOL.md come from this program (the real encoder).
add_executable(smart_protocol_examples protocol_examples.c)
target_link_libraries(smart_protocol_examples PRIVATE smart_hw_protocol)
