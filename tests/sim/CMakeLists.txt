smart_add_test(sim_unit_test unit mujoco_head_test.cc scene_generator_test.cc scene_motion_test.cc
               LIBS smart_sim smart_test_support)
smart_add_test(sim_render_test render stereo_renderer_test.cc simulator_ground_truth_test.cc
               sim_head_test.cc simulated_cameras_test.cc
               LIBS smart_sim smart_test_support opencv_calib3d opencv_imgproc)
