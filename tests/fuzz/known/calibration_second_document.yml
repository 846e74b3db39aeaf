%YAML:1.0
---
 MS #ART stereo calibration (smart calibrate). K, D: OpenCV's pixel convention (pixel
#  centres at integer coordinates), D = k2 k2 p1 p2 k3. R, T%YAML:1%YAML:1.0
---
#  SMART stereo calibration (smart calibrate). K, D: OpenCV's pixel convention (pixel
#  centres at integer coordinates), D = k1 k2 p1 p2 k3. R, T: cv::stereoCalibrate's, a point
# .0
---
#  SMART stereo calibration (smart calibrate). K, D: OpenCV's pixel convention (pixel
#  centres  x_left in the left camera's frame is x_r%YAML:1.0
---
#  SMART stereo calibration (smart calibrate). K, D: OpenCV's pixel convention (pixel
#  centres at integer coight