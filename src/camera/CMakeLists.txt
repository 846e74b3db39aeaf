# smart_camera: a real, imperfect camera between the renderer's ideal pinhole and the pipeline:
# lens distortion (and the remap from a wider render), sensor gains and noise, motion blur, and
# the presets and per-eye draws of docs/CAMERAS.md.
add_library(smart_camera
  lens_model.cc
  distortion_remap.cc
  sensor_model.cc
  motion_blur.cc
  camera_model.cc
)
target_link_libraries(smart_camera PUBLIC smart_core opencv_core opencv_imgproc opencv_calib3d
                      nlohmann_json::nlohmann_json)
