# smart_saliency: the bottom-up static saliency map (paper section 2.2) and its IOR scan path.
add_library(smart_saliency
  saliency_params.cc
  gaussian_pyramid.cc
  feature_extraction.cc
  center_surround.cc
  symmetry_map.cc
  fast_ica.cc
  ica_filters.cc
  ica_integration.cc
  ica_training.cc
  saliency_map_builder.cc
  motion_conspicuity.cc
  scan_path.cc
  scan_path_drawing.cc
)
target_link_libraries(smart_saliency PUBLIC smart_core opencv_imgproc PRIVATE fmt::fmt)
