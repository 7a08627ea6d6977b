# Uniform-depth cnoidal wave (the paper's appendix, Fig. 5): a piston wavemaker in a
# 2.7 m channel of constant depth, offshore wave H0 = 0.1 m, T = 1.0 s (deep-water
# wavelength g T^2 / 2 pi = 1.56 m).
# The depth is not stated. At h = 0.16 m linear shoaling gives H = 0.093 m: H/h = 0.58
# (below the 0.78 breaking limit) and Ursell number H L^2 / h^3 = 33 (above 26, where
# first-order cnoidal theory applies), L = 1.20 m. Deeper than 0.17 m the Ursell number
# drops below 26; shallower than 0.12 m the wave breaks at the paddle.
case: flume
mps_scheme: paper      # the seed paper's scheme (docs/theory.md, "Scheme presets")
d0: 0.005
flume:
  depth: 0.16
  slope: 0               # flat bed from the paddle to the end wall
  length: 2.7
  wall_height: 0.15
  paddle_clearance: 0.1
wave:
  type: cnoidal
  height_offshore: 0.1
  period: 1.0
  ramp_periods: 1
end_time: 5.0
output_interval: 0.05
probe_interval: 0.01
gauge_x: 0.6,1.2,1.8
viscosity: 1.0e-6
dt_max: 0.001
dt_max_courant: 0.51       # the step cap that follows d0: 0.51 d0 / (2 sqrt(g h)), just above dt_max here, so at
                           # a finer -d0 the step shrinks with it (docs/theory.md, "Time step")
