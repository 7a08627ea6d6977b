# Escaped water: a column 0.2 m wide and 0.4 m high at the left wall of a tank 0.8 m wide
# whose walls, 0.5 m high, cannot hold the run-up on the far wall. Water thrown over the
# walls leaves the domain and is taken out of the run (-escaped_particles remove; with
# stop, the default, the run stops when the first particle leaves).
case: dam_break
d0: 0.005            # m
tank:
  width: 0.8         # m
  height: 0.5        # m
column:
  width: 0.2         # m
  height: 0.4        # m
escaped_particles: remove
end_time: 0.6        # s
dt_max: 0.0005       # s
dt_max_courant: 0.40       # the step cap that follows d0: 0.40 d0 / (2 sqrt(g h)), just above dt_max here, so at
                           # a finer -d0 the step shrinks with it (docs/theory.md, "Time step")
courant: 0.2
output_interval: 0.01 # s
viscosity: 1.0e-6    # m^2/s
