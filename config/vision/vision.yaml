# The overhead-camera vision: colour classes, detector limits and the cameras.
colors: colors.yaml
detector:
  robot_height_m: 0.15    # the pattern is on the robots' tops
  ball_radius_m: 0.0215
  max_balls: 4
  # The robot pattern (only the standard 2010 one) and how many of its four id dots a robot
  # needs: 2 or more give its orientation, 4 its id; 0 or 1 is centre-only (a centre dot alone
  # is a robot, orientation unknown), for a team that only needs the other team's positions.
  pattern: "2010"
  min_id_dots: 2
cameras:
  # One camera 4 m above the centre of the F180 field, image +x along field +x.
  - source: "0"           # VideoCapture: device index, /dev/videoN, a video file or img_%04d.png
    format: bgr           # bgr, or uyvy / yuyv for raw YUV 4:2:2 from the device
    backend: auto         # auto (v4l2 for devices, images for %-patterns, else ffmpeg), any, v4l2, ffmpeg, gstreamer, images
    reopen_interval_s: 1.0
    calibration:
      id: 0
      image_size_px: [780, 580]
      fx_px: 900
      fy_px: 900
      cx_px: 390
      cy_px: 290
      distortion: [-0.08, 0.01, 0.0, 0.0, 0.0]   # k1, k2, p1, p2, k3 (OpenCV)
      pose:
        position_m: [0.0, 0.0, 4.0]
        yaw_deg: 0
    # With at least four of these the pose is found by solvePnP instead (field points in metres,
    # where they appear in the image):
    # field_points:
    #   - {field_m: [-1.4, -1.2], pixel: [78.5, 557.3]}
