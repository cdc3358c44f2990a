# clear, and active_def's clear (tactics_config.h ClearConfig).
kick_speed_mps: 4.5
aim_tolerance_rad: 0.25         # a clear needs only the general direction
lateral_tolerance_m: 0.03
active_def_clear_x_m: 0.0       # active_def clears behind this x, steals in front of it
active_def_hysteresis_m: 0.1
end_line_margin_m: 0.1          # aim at their end line this far in from the corners
abort_tolerance_scale: 2.0      # give the kick run up past this multiple of the tolerances
