# Water at rest in a tank with the enhanced scheme (-mps_scheme enhanced: dynamic
# stabilisation, the higher-order Laplacian and the mixed source with gamma 0.1): the
# pressure of each step, not only its time average, is rho g (h - y) within a few per cent
# (docs/theory.md, "Scheme presets"; jobs/bench/pressure_noise.py measures it, and the test
# enhanced_scheme_pressure_is_hydrostatic_step_by_step checks it on a 0.3 m tank). input/hydrostatic.yaml is the same tank with
# the paper's scheme.
case: tank
mps_scheme: enhanced
d0: 0.005            # m
tank:
  width: 0.5         # inner width, m
  height: 0.6        # wall height, m
water_depth: 0.5     # m
end_time: 3.0        # s, about 13 sqrt(h/g)
dt_max: 0.001        # s
dt_max_courant: 0.89       # the step cap that follows d0: 0.89 d0 / (2 sqrt(g h)), just above dt_max here, so at
                           # a finer -d0 the step shrinks with it (docs/theory.md, "Time step")
output_interval: 0.1 # s
viscosity: 1.0e-6    # m^2/s
