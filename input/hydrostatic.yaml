# Water at rest in a tank: the pressure must settle to rho g (h - y).
case: tank
d0: 0.005            # m
tank:
  width: 0.5         # inner width, m
  height: 0.6        # wall height, m
water_depth: 0.5     # m
end_time: 3.0        # s, about 13 sqrt(h/g)
# Under a 1 ms cap the paper scheme's tank blew up at t = 0.63 s (a fluid particle thrown
# through the left wall at 2 km/s, on 1 and 2 ranks); under 0.5 ms it runs to its end
# (docs/validation.md, "Every case file to its end").
dt_max: 0.0005       # s
dt_max_courant: 0.45       # the step cap that follows d0: 0.45 d0 / (2 sqrt(g h)), just above dt_max here, so at
                           # a finer -d0 the step shrinks with it (docs/theory.md, "Time step")
output_interval: 0.1 # s
viscosity: 1.0e-6    # m^2/s
