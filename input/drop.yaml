# Monaghan's elliptical drop: a circle of water, no walls, no gravity, started in the
# straining flow u = -A0 x, v = A0 y. It stays an ellipse; its semi-axes and centre pressure
# follow an ordinary differential equation (docs/theory.md, "Elliptical drop").
case: drop
d0: 0.025              # m, R/40
drop:
  radius: 1.0          # R, m
  strain_rate: 100.0   # A0, 1/s
gravity: 0.0           # m/s^2
viscosity: 0.0         # m^2/s: the exact solution is inviscid
# The artificial compressibility adds rho kappa / dt^2 to each Poisson diagonal; over a
# drop 1 m across that outweighs the Laplacian of its pressure field some 45 times, and the
# drop becomes a compressible body ringing with a 2 ms period (its sound speed
# sqrt(gamma / (rho kappa)) is 1 km/s) whose rarefactions empty the interior: off.
ppe_compressibility: 0.0  # 1/Pa
# To t = 3.6 ms, where the exact b/a is 2.0 and the validation test judges it. Beyond it
# the interior opens: from about 3.4 ms holes appear (the least number density inside r <
# 0.7 falls from 1.0 n0 to 0.24 n0 by 7.6 ms), the centre pressure drops to zero and the
# area grows by 30 %; at the default Courant number the rim's fastest particles then run
# away at 4.6 ms (docs/validation.md, "Elliptical drop"). Every scheme here does this.
end_time: 0.0036       # s
dt_max: 1.0e-4         # s (the Courant limit, 5e-5 s at the start, rules)
dt_max_courant: 0.41       # the step cap that follows d0: 0.41 d0 / (A0 R), just above dt_max here, so at
                           # a finer -d0 the step shrinks with it (docs/theory.md, "Time step")
output_interval: 0.0004  # s
pressure_probe: 0,0    # the drop's centre, m
probe_interval: 1.0e-6 # s: below any time step, so every step is sampled
