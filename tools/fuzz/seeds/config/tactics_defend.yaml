# defend
# defend_line, defend_point, defend_lane, block (DefendConfig).
keep_off_ball_m: 0.2            # never closer to the ball than this (centre to ball)
block_side_offset_radii: 1.1    # block: sideways toward side_pref, in robot radii (two blockers 2 cm apart)
