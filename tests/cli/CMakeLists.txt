smart_add_test(cli_render_test render render_command_test.cc LIBS smart_sim smart_test_support
               opencv_imgcodecs)
smart_add_test(cli_stereo_test render stereo_command_test.cc LIBS smart_test_support
               opencv_imgcodecs opencv_imgproc nlohmann_json::nlohmann_json)
smart_add_test(cli_bad_values_test unit bad_values_test.cc LIBS smart_core smart_test_support)
