add_library(smart_sim
  egl_context.cc
  mujoco_errors.cc
  mujoco_head.cc
  stereo_renderer.cc
  gl_pixels.cc
  sim_head.cc
  ground_truth.cc
  simulator_ground_truth.cc
  sim_stereo_source.cc
  scene_generator.cc
  scene_values.cc
  scene_motion.cc
  walker_scene.cc
  simulated_cameras.cc
  calibration_board.cc
  simulated_calibration.cc
)
target_link_libraries(smart_sim PUBLIC smart_core smart_head smart_camera mujoco::mujoco opencv_core
                      PRIVATE smart_calibration fmt::fmt OpenGL::EGL OpenGL::OpenGL)
