# Stereo calibration with OpenCV's calib3d: chessboards, the calibration, its file, image pairs on
# disk, the choice of live views, the head's encoder zero and pitch offsets. No simulator and no
# hardware in it; the rectification of frames through a calibration.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs calib3d)
add_library(smart_calibration
  chessboard.cc
  stereo_calibration.cc
  calibration_file.cc
  image_pairs.cc
  view_collector.cc
  head_calibration.cc
  frame_rectifier.cc
)
target_link_libraries(smart_calibration PUBLIC smart_core smart_head smart_camera opencv_core
                      PRIVATE opencv_imgproc opencv_imgcodecs opencv_calib3d fmt::fmt Threads::Threads)
