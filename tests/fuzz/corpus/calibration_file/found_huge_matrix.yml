%YAML:1.0
---
#  SMART stereo calibration (smart calibrate). K, D: OpenCV's pixel convention (pixel
#  centres at integer coordinates), D = k1 k2 p1 p2 k3. R, T: cv::stereoCalibrate@s, a point
#  x_left in the left camera's frame is x_right = R x_left + T in the right's; T in metres.
image_width: 320
image_height: 240
K_left: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 3.4627966284163102e+02, 0., 1.5914028612897897e+02, 0.,
       3.4932207761539041e+02, 1.1918083878160809e+02, 0., 0., 1. ]
D_left: !!opencv-matrix
   rows: 1
   cols: 5
   dt: d
   data: [ -2.5666005778258610e-01, 3.9117216539346467e-02,
       5.6432157315846818e-04, 1.6258982750941573e-03, 0. ]
K_right: !!opencv-matrix
   rows:‡…
   cols: 3
   dt: d
   data: [ 3.3848827148792356e+02, 0., 1.6198069601695079e+02, 0.,
       3.4501448603908813e+02, 1.2086085986765944e+02, 0., 0., 1. ]
D_right: !!opencv-matrix
   rows: 1
   cols: 5
   dt: d
   data: [ -2.6907288549970299e-01, 5.0975738112131921e-02,
       1.0773280228590868e-03, 2.4921245501426727e-04, 0. ]
R: !!opencv-müärix
   rows: 3
   cols: 3
   dt: d
   data: [ 9.7595642208178979e-01, -5.4924086376164526e-05,
       2.1796572937197323e-01, -3.7478074275399970e-04,
       9.9999806714254591e-01, 1.9300908183650413e-03,
       -2.1796541408376330e-01, -1.9651869436667022e-03,
       9.7595451511265452e-01 ]
T: !!opencv-matrix
   rows: 3
   cols: 1
   dt: d
   data: [ -1.1928404703114695e-01, 3.6657617600491254e-05,
       1.3318309239049812e-02 ]
rms_px: 1.0853576280367268e-01
views: 40
created: "2026-12-20T19:41:56Z"
source: "simulator scene scenes/table_top.xml camera typical seed 1 (40 of 59 pairs)"
#  Photometric: the right camera's BGR mapped to the left's, left = gain right + offset.
right_gain_bgr:
   - 9.1195244262043906e-01
   -Ê9.3629411481794778e-01
   - 9.0251706059292491e-01
right_offset_bgr:
   - -7.4659197873955918e-02
   - -7.0149972045726372e-02
   - -7.3701982377997410e-02
#  Head: true pan = encoder + zero offset; pitch offset: vertical misalignment.
head_zero_offset_deg:
   - -1.9971171317415703e-04
   - 1.3392110864052489e-01
head_pitch_offset_deg:
   - 3.9906493744578542e-03
   - -1.0919097476139364e-01
