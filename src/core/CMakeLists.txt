add_library(smart_core
  error.cc
  atomic_file.cc
  image_io.cc
  file_read.cc
  running_median.cc
  memory_policy.cc
  pinhole_camera.cc
  find_program.cc
  code_identity.cc
)
target_include_directories(smart_core PUBLIC ${SMART_SOURCE_DIR}/src)
target_compile_definitions(smart_core PRIVATE SMART_DEFAULT_DATA_DIR="${SMART_SOURCE_DIR}")
target_link_libraries(smart_core PUBLIC nlohmann_json::nlohmann_json Eigen3::Eigen
                      opencv_core opencv_imgcodecs)
target_link_libraries(smart_core PRIVATE fmt::fmt)
