smart_add_test(cli_render_test render render_command_test.cc LIBS smart_sim smart_test_support
               opencv_imgcodecs)
