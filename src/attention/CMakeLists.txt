# smart_attention: low-level top-down attention (paper section 2.3): fuzzy ART, its hierarchy,
# the preference/refusal memory and its file; with the saliency stage, its RegionModulator and
# the training on the scan path.
find_package(ZLIB REQUIRED)  # CRC-32 of memory files
add_library(smart_attention
  fuzzy_art.cc
  hierarchical_art.cc
  preference_memory.cc
  memory_file.cc
)
target_link_libraries(smart_attention PUBLIC smart_core Eigen3::Eigen PRIVATE ZLIB::ZLIB fmt::fmt)
if(TARGET smart_saliency)
  target_sources(smart_attention PRIVATE preference_modulator.cc scan_path_training.cc)
  target_link_libraries(smart_attention PUBLIC smart_saliency smart_head)
endif()
