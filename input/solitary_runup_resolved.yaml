# A solitary wave resolved by 8 particles over its height (d0 = 5 mm) running up a plane 1/3
# slope without breaking, against Synolakis (1987): the resolved form of solitary_runup.yaml
# (jobs/bench/solitary_runup_resolved.py, docs/validation.md "A resolved solitary runup").
# H = 4 cm in h = 0.20 m: H/h = 0.2, below the breaking limit 0.818 (cot beta)^(-10/9) = 0.241
# of a 1/3 slope, and sqrt(H/h) = 0.45 well above the law's long-wave condition 0.288 tan beta
# = 0.096. Synolakis: R/h = 2.831 sqrt(cot beta) (H/h)^(5/4), R = 13.1 cm.
case: flume
d0: 0.005
flume:
  depth: 0.20
  # The wave is 2.3 m long between its 5 % points (x = +-2.18 h / sqrt(3H/4h) about the
  # crest); on a 2.5 m flat it has formed before its front meets the slope.
  flat_length: 2.5
  slope: 0.3333333333333333
  runup_height: 0.25
  wall_height: 0.15
  paddle_clearance: 0.3
wave:
  type: solitary
  height: 0.04          # local height at the paddle, m
# The crest passes the toe at about 2.4 s; the runup peaks before 3.5 s.
end_time: 4.5
output_interval: 0.1
probe_interval: 0.01
# 0.5 m from the paddle (the wave made), 0.5 m before the toe (the wave that arrives), the toe.
gauge_x: 0.5,2.0,2.5
dt_max: 0.0005
dt_max_courant: 0.29       # the step cap that follows d0: 0.29 d0 / (2 sqrt(g h)), just above dt_max here, so at
                           # a finer -d0 the step shrinks with it (docs/theory.md, "Time step")
