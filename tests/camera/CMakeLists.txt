smart_add_test(camera_unit_test unit
  lens_model_test.cc
  distortion_remap_test.cc
  sensor_model_test.cc
  motion_blur_test.cc
  camera_model_test.cc
  LIBS smart_camera smart_test_support)
