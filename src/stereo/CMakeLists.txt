add_library(smart_stereo
  triangulation.cc
  template_matching.cc
  landmark_selector.cc
  blob_localizer.cc
  landmark_tracker.cc
  zero_disparity.cc
  object_centre.cc
  fixed_pair.cc
)
target_link_libraries(smart_stereo PUBLIC smart_core smart_head smart_saliency opencv_imgproc)
