# The hardware-in-the-loop bench: firmware ELF in simavr, motors, encoders, tilt sensor, pty.
# libsimavr has no usable pkg-config file here (it wants libelf-dev): link it by name.
add_library(smart_hw_bench_models STATIC motor_model.cc link_faults.cc)
target_include_directories(smart_hw_bench_models PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(smart_hw_bench_models PUBLIC smart_core)

add_library(smart_hw_head_bench STATIC head_bench.cc)
target_include_directories(smart_hw_head_bench PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${SMART_HEAD_CONSTANTS_DIR}
                           PRIVATE /usr/include/simavr ${SMART_SOURCE_DIR}/hw/protocol)
target_link_libraries(smart_hw_head_bench PUBLIC smart_hw_bench_models simavr util)

add_executable(smart_hw_bench bench_main.cc)
add_dependencies(smart_hw_bench smart_firmware)
target_compile_definitions(smart_hw_bench PRIVATE SMART_FW_ELF_DEFAULT="${SMART_FW_ELF}")
target_link_libraries(smart_hw_bench PRIVATE smart_hw_head_bench CLI11::CLI11)

# Step responses per joint and the interrupts' CPU share (docs/HARDWARE.md).
add_executable(smart_hw_steps steps_main.cc)
add_dependencies(smart_hw_steps smart_firmware)
target_compile_definitions(smart_hw_steps PRIVATE SMART_FW_ELF_DEFAULT="${SMART_FW_ELF}")
target_include_directories(smart_hw_steps PRIVATE /usr/include/simavr)
target_link_libraries(smart_hw_steps PRIVATE smart_hw_head_bench smart_hw_protocol CLI11::CLI11)
