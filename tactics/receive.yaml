# receive_pass, receive_deflection (tactics_config.h ReceiveConfig).
dribbler: 1.0                   # 0..1 while waiting
received_distance_m: 0.03       # ball surface within this of the front: received
pass_min_speed_mps: 0.3         # slower than this it is a loose ball: collect it
deflect_kick_speed_mps: 5.0     # receive_deflection's one-touch kick
passer_near_ball_m: 0.2         # receive_pass waits while a teammate is this near the ball (beyond its radius)
chip_meet_after_landing_m: 0.3  # our chip in the air: meet it this far past its first landing (after its low bounce)
deflect_touch_m: 0.05           # receive_deflection: the ball this near the front has been touched
deflect_max_turn_rad: 1.0       # ... faces halfway between ball and aim past this turn
