# A standing wave in a closed tank, started from linear theory, with nothing to make or absorb
# it: the cheapest measure of how much of a wave the scheme keeps. The first mode of a tank
# 0.6 m long holds half a wavelength (1.2 m) in 0.3 m of water, k h = pi/2; amplitude 2 cm at
# the walls (k a = 0.105, wave height 2 a = 8 d0 at d0 = 5 mm). Linear period 0.9154 s; ten
# periods to 9.2 s. Thirteen gauges from 2 d0 inside one wall to 2 d0 inside the other (the
# fluid-fraction level), on which the check projects the mode's shape cos(k x).
# tests/validation/standing_wave_check.py measures period and amplitude (docs/validation.md,
# "Standing wave").
case: standing_wave
d0: 0.005            # m
tank:
  width: 0.6         # tank length L, m
  height: 0.4        # wall height, m
water_depth: 0.3     # m
standing_wave:
  amplitude: 0.02    # m at the walls
  mode: 1
end_time: 9.6        # s: ten linear periods and a half
dt_max: 0.0005       # s: the paper scheme blew up at t = 4.5 s under a 1 ms cap
dt_max_courant: 0.35       # the step cap that follows d0: 0.35 d0 / (2 sqrt(g h)), just above dt_max here, so at
                           # a finer -d0 the step shrinks with it (docs/theory.md, "Time step")
output_interval: 0.5 # s
probe_interval: 0.005
gauge_x: 0.01,0.05,0.1,0.15,0.2,0.25,0.3,0.35,0.4,0.45,0.5,0.55,0.59
viscosity: 1.0e-6    # m^2/s
