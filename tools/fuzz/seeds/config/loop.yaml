# loop
vision_timeout_s: 0.25
frame_period_s: 0.0166667
