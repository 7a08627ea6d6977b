# Solitary-wave runup on a plane 1/5 slope (for runup studies; not one of the paper's
# cases). Goring's piston motion makes a solitary wave of H = 2 cm in 0.20 m of water:
# H/h = 0.1 stays below the breaking limit on a 1/5 slope (H/h > 0.818 (slope)^(10/9) =
# 0.137 breaks), so the wave runs up without breaking. Synolakis (1987) gives the runup of
# a non-breaking solitary wave as R/h = 2.831 sqrt(cot(slope angle)) (H/h)^(5/4): 7.1 cm.
case: flume
d0: 0.005
flume:
  depth: 0.20
  flat_length: 1.5      # the wave forms fully before the toe (its length ~ 2 pi h / k = 1.7 m)
  slope: 0.2
  runup_height: 0.15
  wall_height: 0.15
  paddle_clearance: 0.2
wave:
  type: solitary
  height: 0.02          # local height at the paddle, m
end_time: 4.0
output_interval: 0.05
probe_interval: 0.01
gauge_x: 0.5,1.0,1.5
