# OpenCV's own stereo calibration sample and its images (Debian's opencv-doc, which scripts/setup
# installs): the reference the real-data bar is set against (docs/CALIBRATION.md). Built from the
# package's file unmodified and as OpenCV ships it (no sanitizers: it is not our code). Without
# the package the comparison test fails and says so.
set(SMART_OPENCV_EXAMPLES /usr/share/doc/opencv-doc/examples)
set(SMART_OPENCV_STEREO_SAMPLE_SOURCE ${SMART_OPENCV_EXAMPLES}/cpp/stereo_calib.cpp)
set(sample_binary "")
if(EXISTS ${SMART_OPENCV_STEREO_SAMPLE_SOURCE})
  add_executable(opencv_stereo_calib_sample ${SMART_OPENCV_STEREO_SAMPLE_SOURCE})
  target_compile_options(opencv_stereo_calib_sample PRIVATE -w -fno-sanitize=all)
  target_link_options(opencv_stereo_calib_sample PRIVATE -fno-sanitize=all)
  target_link_libraries(opencv_stereo_calib_sample PRIVATE opencv_core opencv_imgproc
                        opencv_imgcodecs opencv_highgui opencv_calib3d)
  set(sample_binary $<TARGET_FILE:opencv_stereo_calib_sample>)
endif()

smart_add_test(calibration_unit_test unit
               chessboard_test.cc stereo_calibration_test.cc calibration_file_test.cc
               view_collector_test.cc calibrate_command_test.cc opencv_sample_test.cc
               synthetic_views.cc
               LIBS smart_calibration smart_test_support opencv_calib3d opencv_imgproc
                    opencv_imgcodecs)
target_compile_definitions(calibration_unit_test PRIVATE
                           SMART_OPENCV_DATA_DIR="${SMART_OPENCV_EXAMPLES}/data"
                           SMART_OPENCV_STEREO_SAMPLE="${sample_binary}")
if(TARGET opencv_stereo_calib_sample)
  add_dependencies(calibration_unit_test opencv_stereo_calib_sample)
endif()

# Calibration on boards rendered through the typical camera model (EGL + MuJoCo: label render).
smart_add_test(calibration_render_test render simulated_calibration_test.cc
               LIBS smart_sim smart_calibration smart_test_support)
target_compile_definitions(calibration_render_test PRIVATE SMART_SOURCE_DIR="${SMART_SOURCE_DIR}")
