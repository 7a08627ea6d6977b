# Active absorption at the paddle: a small cnoidal wave in a flat channel closed by a
# vertical end wall (no damping zone), so every wave comes back to the paddle. With
# -paddle_absorption none the paddle reflects it again and a standing wave builds up; with
# linear the paddle corrects its motion from the elevation it measures at its face and the
# reflected wave leaves through it (docs/user-guide.md, "Active absorption at the paddle").
# h = 0.2 m, H = 0.03 m (H/h = 0.15), T = 1.5 s: L = 2.0 m, Ursell H L^2 / h^3 = 15 (a mild
# cnoidal wave, below the Ursell range of the theory: the run warns). The channel is 1.5
# wavelengths long; gauges at 0.5 m and 1.0 m (a quarter wavelength apart) separate the
# incident and reflected waves (jobs/post/reflection.py).
case: flume
mps_scheme: paper
d0: 0.0125
flume:
  depth: 0.2
  slope: 0
  length: 3.0
  wall_height: 0.12
  paddle_clearance: 0.3
wave:
  type: cnoidal
  height: 0.03
  period: 1.5
  ramp_periods: 2
paddle_absorption: linear
paddle_absorption_filter_time: 0.03
paddle_absorption_mean_time: 3
paddle_absorption_drift_time: 10
paddle_absorption_gauge_offset: 2
end_time: 30.0
output_interval: 0
probe_interval: 0.02
gauge_x: 0.25,0.5,1.0,1.5,2.5
viscosity: 1.0e-6
dt_max: 0.0025
