# Irregular waves in a flat channel (issue 18): a JONSWAP sea, Hm0 = 0.03 m, Tp = 1.5 s,
# gamma = 3.3, made by the piston from 1000 components between 0.5 and 3 fp, in 0.25 m of
# water (kp h = 0.72, peak wavelength Lp = 2.17 m; Hm0/h = 0.12, Ursell number of the peak
# wave Hm0 Lp^2 / h^3 = 9, in linear theory's range). Gauges at one and two peak wavelengths
# from the paddle. The absorbing zone is 1.5 Lp long: the longest components (0.5 fp,
# wavelength 4.6 m) are damped less well than the peak, which is one source of reflection
# left in the channel. 1000 components come back (sign-flipped) only after 1 / df = 400 Tp
# (600 s), so a record of 200 waves does not see the sea twice.
# jobs/bench/irregular_channel.py runs it and compares Hm0 and Tp at 2 Lp with the target.
case: flume
mps_scheme: paper
d0: 0.0125
flume:
  depth: 0.25
  slope: 0               # flat bed from the paddle to the end wall
  length: 8.5
  wall_height: 0.15
  paddle_clearance: 0.12
damping_length: 3.3
wave:
  type: irregular
  spectrum: jonswap
  hm0: 0.03
  tp: 1.5
  gamma: 3.3
  seed: 1
  components: 1000
  ramp_periods: 2
end_time: 300.0
output_interval: 0
probe_interval: 0.02
gauge_x: 2.17,4.35
viscosity: 1.0e-6
dt_max: 0.002
dt_max_courant: 0.51       # the step cap that follows d0: 0.51 d0 / (2 sqrt(g h)), just above dt_max here, so at
                           # a finer -d0 the step shrinks with it (docs/theory.md, "Time step")
