# The closed loop: per-frame vergence control over any HeadBackend.
add_library(smart_controllers
  vergence_params.cc
  head_ior.cc
  landmark_search.cc
  neck_policy.cc
  object_aim.cc
  convergence.cc
  vergence_command.cc
  fixation_acceptance.cc
  vergence_controller.cc
  target_filter.cc
  fixation_watch.cc
)
target_include_directories(smart_controllers PUBLIC ${SMART_SOURCE_DIR})
target_link_libraries(smart_controllers PUBLIC smart_stereo smart_saliency smart_head opencv_imgproc spdlog::spdlog)
