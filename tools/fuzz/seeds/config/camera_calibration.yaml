# camera_calibration
id: 1
image_size_px: [780, 580]
fx_px: 900
fy_px: 905
cx_px: 390
cy_px: 290
distortion: [-0.08, 0.01, 0.0, 0.0, 0.0]
pose:
  rvec: [3.14159, 0.0, 0.0]
  tvec_m: [0.1, -0.2, 4.0]
