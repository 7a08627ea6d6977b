# Overtopping: the impermeable 1/10 slope of slope_impermeable.yaml (the paper's wave, offshore
# H0 = 11.8 cm, T = 1.5 s, at 0.20 m depth) topped by a crest 3 cm above still water and
# 10 cm wide, where the flume ends without an end wall. Water that crosses the crest's
# landward edge leaves the domain and is taken out (-escaped_particles remove), and its
# volume per metre width is overtopping.csv. The runup on the open slope is about 6 cm at
# d0 = 5 mm, so the crest is overtopped by every wave.
case: flume
mps_scheme: paper
d0: 0.005
flume:
  depth: 0.20
  flat_length: 0.5
  slope: 0.1
  runup_height: 0.15
  wall_height: 0.2
  paddle_clearance: 0.15
  crest_height: 0.03     # m above still water
  crest_width: 0.1       # m
escaped_particles: remove
wave:
  type: cnoidal
  height_offshore: 0.118
  period: 1.5
  ramp_periods: 1
end_time: 6.0
output_interval: 0.05
probe_interval: 0.01
gauge_x: 0.25,0.5,1.0,1.5,2.0
viscosity: 1.0e-6
dt_max: 0.001
