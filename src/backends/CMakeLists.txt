# smart_backends: the one place a head backend is made (simulated head, or the serial head with
# real or rendered cameras, either seen through a calibration file), for the smart subcommands
# and `smart eval` alike. No CLI11 here.
add_library(smart_backends backend_factory.cc calibrated_head.cc live_head_calibration.cc)
target_include_directories(smart_backends PUBLIC ${SMART_SOURCE_DIR}/src)
target_link_libraries(smart_backends PUBLIC smart_head smart_camera smart_calibration
                      PRIVATE smart_sim smart_hw opencv_imgproc opencv_calib3d spdlog::spdlog)
