# The serial backend: termios port, protocol link with retries, SerialHead, the real cameras.
# No simulator in it: cameras rendered by MuJoCo (--cameras sim) are given by src/backends, and
# the head's constants come from the committed hw/constants/smart_head_constants.h.
add_library(smart_hw serial_port.cc serial_link.cc serial_head.cc video_stereo_source.cc)
target_include_directories(smart_hw PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                           PRIVATE ${SMART_HEAD_CONSTANTS_DIR} ${SMART_SOURCE_DIR}/hw/firmware)
target_link_libraries(smart_hw PUBLIC smart_head smart_hw_protocol PRIVATE opencv_videoio
                      opencv_imgproc spdlog::spdlog fmt::fmt)
