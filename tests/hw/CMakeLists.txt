# The real head: protocol and bench models (unit), generated constants (unit), the parser
# fuzzer (unit, bounded time) and the firmware in the simavr bench over a pty (hil).
smart_add_test(hw_protocol_test unit protocol_test.cc LIBS smart_hw_protocol)
smart_add_test(hw_bench_models_test unit bench_models_test.cc LIBS smart_hw_bench_models)
smart_add_test(hw_head_constants_test unit head_constants_test.cc LIBS smart_hw smart_sim)
target_include_directories(hw_head_constants_test PRIVATE ${SMART_HEAD_CONSTANTS_DIR})
# The committed header is what the generator makes of the model now.
add_test(NAME hw_head_constants_current
         COMMAND ${CMAKE_COMMAND} -DGENERATOR=$<TARGET_FILE:smart_head_constants_gen>
                 -DSOURCE_DIR=${SMART_SOURCE_DIR}
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/smart_head_constants_now.h
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_head_constants.cmake)
set_tests_properties(hw_head_constants_current PROPERTIES LABELS unit)
# The serial backend links no simulator: a binary of smart_hw alone lists what it needs.
smart_add_test(hw_link_closure_test unit hw_link_closure_test.cc LIBS smart_hw)
target_link_options(hw_link_closure_test PRIVATE -Wl,--no-as-needed)

smart_add_test(hw_hil_test hil hil_test.cc bench_process.cc LIBS smart_hw)
add_dependencies(hw_hil_test smart_hw_bench smart_firmware)
target_include_directories(hw_hil_test PRIVATE ${SMART_HEAD_CONSTANTS_DIR})
target_compile_definitions(hw_hil_test PRIVATE SMART_HW_BENCH_PATH="$<TARGET_FILE:smart_hw_bench>")

# libFuzzer needs clang; the project compiler may be GCC, so the target is built by hand.
find_program(SMART_CLANG clang)
if(SMART_CLANG)
  set(fuzzer ${CMAKE_CURRENT_BINARY_DIR}/hw_parser_fuzz)
  add_custom_command(
    OUTPUT ${fuzzer}
    COMMAND ${SMART_CLANG} -g -O1 -fsanitize=fuzzer,address,undefined
            -I${SMART_SOURCE_DIR}/hw/protocol ${SMART_SOURCE_DIR}/hw/protocol/fuzz_parser.c
            ${SMART_SOURCE_DIR}/hw/protocol/smart_protocol.c -o ${fuzzer}
    DEPENDS ${SMART_SOURCE_DIR}/hw/protocol/fuzz_parser.c ${SMART_SOURCE_DIR}/hw/protocol/smart_protocol.c
            ${SMART_SOURCE_DIR}/hw/protocol/smart_protocol.h
    COMMENT "clang libFuzzer: hw_parser_fuzzer")
  add_custom_target(hw_parser_fuzzer ALL DEPENDS ${fuzzer})
  add_test(NAME hw_parser_fuzz COMMAND ${fuzzer} -max_total_time=20 -seed=1 -max_len=512)
  # The fuzzer is its own ASan+UBSan build and its seed is fixed: the sanitizer tree's pass would
  # repeat the Release tree's 20 s run exactly, so it runs once (the label ends in nosan).
  set_tests_properties(hw_parser_fuzz PROPERTIES LABELS fuzz_nosan TIMEOUT 120)
endif()

# docs/PROTOCOL.md's byte-level examples are the real encoder's output.
add_test(NAME hw_protocol_doc
         COMMAND ${CMAKE_COMMAND} -DEXAMPLES=$<TARGET_FILE:smart_protocol_examples>
                 -DDOC=${SMART_SOURCE_DIR}/docs/PROTOCOL.md -P ${CMAKE_CURRENT_SOURCE_DIR}/check_protocol_doc.cmake)
set_tests_properties(hw_protocol_doc PROPERTIES LABELS unit)

# SerialHead (the backend) through the bench; one test renders with EGL.
smart_add_test(hw_serial_head_test hil serial_head_test.cc bench_process.cc LIBS smart_hw smart_sim)
add_dependencies(hw_serial_head_test smart_hw_bench smart_firmware)
target_compile_definitions(hw_serial_head_test PRIVATE SMART_HW_BENCH_PATH="$<TARGET_FILE:smart_hw_bench>")

# The closed loop through the firmware (renders with EGL, runs in real time: about 30 s). Label
# hil_nosan (ctest -L hil selects it, -LE nosan leaves it out): not in the sanitizer tree, where
# rendering and saliency are several times slower against the firmware's real-time clock and
# the loop would no longer be the one measured.
smart_add_test(hw_hil_vergence_test hil_nosan hil_vergence_test.cc bench_process.cc LIBS smart_eval)
add_dependencies(hw_hil_vergence_test smart_hw_bench smart_firmware)
target_compile_definitions(hw_hil_vergence_test PRIVATE SMART_HW_BENCH_PATH="$<TARGET_FILE:smart_hw_bench>")
# Pursuit through the firmware: a slow sine, 5 s of the firmware's clock (hil_nosan as above).
smart_add_test(hw_hil_pursuit_test hil_nosan hil_pursuit_test.cc bench_process.cc
               LIBS smart_eval smart_test_support)
add_dependencies(hw_hil_pursuit_test smart_hw_bench smart_firmware)
target_compile_definitions(hw_hil_pursuit_test PRIVATE SMART_HW_BENCH_PATH="$<TARGET_FILE:smart_hw_bench>")

# The head calibration through the firmware (renders with EGL; the bench paces at real time).
smart_add_test(hw_live_head_calibration_test hil live_head_calibration_test.cc bench_process.cc
               LIBS smart_backends smart_sim smart_calibration)
add_dependencies(hw_live_head_calibration_test smart_hw_bench smart_firmware)
target_compile_definitions(hw_live_head_calibration_test PRIVATE SMART_HW_BENCH_PATH="$<TARGET_FILE:smart_hw_bench>")

# The loop through link faults (bit errors, cuts of 0.3 to 5 s, a cut past the give-up time):
# about 90 s of wall clock against the bench's real-time firmware; hil_nosan as the closed loop's.
smart_add_test(hw_hil_link_outage_test hil_nosan hil_link_outage_test.cc bench_process.cc
               LIBS smart_backends smart_eval smart_test_support)
add_dependencies(hw_hil_link_outage_test smart_hw_bench smart_firmware smart)
target_compile_definitions(hw_hil_link_outage_test PRIVATE SMART_HW_BENCH_PATH="$<TARGET_FILE:smart_hw_bench>")
