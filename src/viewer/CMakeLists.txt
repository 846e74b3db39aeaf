# What the head shows people. smart_head_view: the one picture of a control frame (HeadView), the
# free-camera scene view and FrameRecorder, used by the window and by `smart run --record` (no
# window system).
# smart_viewer: the GLFW window and `smart view`'s loop, keys, training and speech.
add_library(smart_head_view
  head_view.cc
  scene_camera.cc
  frame_recorder.cc
)
target_include_directories(smart_head_view PUBLIC ${SMART_SOURCE_DIR})
target_link_libraries(smart_head_view PUBLIC smart_controllers smart_sim smart_saliency
                      opencv_imgproc opencv_videoio mujoco::mujoco)

add_library(smart_viewer
  viewer_window.cc
  viewer_script.cc
  spoken_prompt.cc
  viewer_app.cc
)
target_include_directories(smart_viewer PUBLIC ${SMART_SOURCE_DIR})
target_link_libraries(smart_viewer PUBLIC smart_head_view smart_attention
                      PRIVATE glfw OpenGL::OpenGL)
