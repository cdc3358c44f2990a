# world
latency_s: &l 0.1
referee: &r
  ball_moved_m: 0.05
  ready_timeout_s: *l
