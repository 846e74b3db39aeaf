add_executable(smart
  main.cc
  render_command.cc
  scene_command.cc
  saliency_command.cc
  ica_train_command.cc
  train_command.cc
  hw_command.cc
  run_command.cc
  eval_command.cc
  sweep_command.cc
  stereo_command.cc
  view_command.cc
  backend_options.cc
  config_command.cc
  config_option.cc
  calibrate_command.cc
  validators.cc
  local_parts.cc
)
target_compile_definitions(smart PRIVATE SMART_VERSION="${PROJECT_VERSION}")
# A sanitizer build's smart gets the tests' sanitizer defaults too (LeakSanitizer's use_tls=0 and
# its third-party suppressions): the tests spawn it, and its own leak check at exit crashed the
# same way theirs had ("Tracer caught signal 11" in the dynamic TLS scan).
if(SMART_SANITIZE)
  target_sources(smart PRIVATE ${SMART_SOURCE_DIR}/tests/support/sanitizer_options.cc)
endif()
target_link_libraries(smart PRIVATE smart_sim CLI11::CLI11 spdlog::spdlog)
target_link_libraries(smart PRIVATE smart_saliency)
target_link_libraries(smart PRIVATE smart_attention)
target_link_libraries(smart PRIVATE smart_hw smart_backends)
target_link_libraries(smart PRIVATE smart_eval smart_controllers smart_stereo smart_viewer smart_config)
target_link_libraries(smart PRIVATE smart_calibration opencv_calib3d)
