smart_add_test(core_unit_test unit atomic_file_test.cc image_io_test.cc running_median_test.cc
               LIBS smart_core smart_test_support opencv_imgcodecs)
