# A regular wave along a flat channel with nothing coming back to the gauges: the progressive
# wave at a resolved spacing. Second-order Stokes (-wave_order 2, Madsen's second-order paddle
# motion), H = 0.04 m, T = 0.7 s in h = 0.15 m: L = 0.676 m, k h = 1.39, H/L = 0.059 (Miche's
# limit 0.125 here), Ursell 5.4 (Stokes, not cnoidal), bound second harmonic 3.0 mm. At
# d0 = 5 mm the wave height is 8 particles and a wavelength 135. The channel is 4 m long, its
# last 1.5 m a damping zone; the gauges, at 0.5 to 3 wavelengths (0.34-2.03 m), see the
# fully ramped wave from about 4.5 s at the farthest, and what the damped end sends back not
# before about 9 s. jobs/bench/progressive_wave.py reads it (docs/validation.md, "A regular
# wave at a resolved spacing").
case: flume
mps_scheme: paper
d0: 0.005
flume:
  depth: 0.15
  slope: 0
  length: 4.0
  wall_height: 0.1
  paddle_clearance: 0.1
damping_length: 1.5
wave:
  type: regular
  order: 2
  height: 0.04
  period: 0.7
  ramp_periods: 2
end_time: 8.0
output_interval: 0
probe_interval: 0.005
gauge_x: 0.34,0.68,1.01,1.35,1.69,2.03
viscosity: 1.0e-6
dt_max: 0.0005
dt_max_courant: 0.25       # the step cap that follows d0: 0.25 d0 / (2 sqrt(g h)), just above dt_max here, so at
                           # a finer -d0 the step shrinks with it (docs/theory.md, "Time step")
