# The viewer: a private Xvfb per test (skipped with the reason when none starts).
smart_add_test(viewer_command_test viewer viewer_command_test.cc xvfb_server.cc
               LIBS smart_head_view smart_attention smart_test_support opencv_imgcodecs)
target_compile_definitions(viewer_command_test PRIVATE SMART_BINARY_PATH="$<TARGET_FILE:smart>")
smart_add_test(head_view_test unit head_view_test.cc LIBS smart_head_view)
smart_add_test(viewer_script_test unit viewer_script_test.cc LIBS smart_viewer)
