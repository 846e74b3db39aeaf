smart_add_test(stereo_unit_test unit triangulation_test.cc landmark_selector_test.cc LIBS smart_stereo
               opencv_imgproc)
smart_add_test(stereo_render_test render object_centre_test.cc object_centre_scenes_test.cc
               landmark_tracker_test.cc LIBS smart_stereo smart_sim smart_eval smart_test_support)
