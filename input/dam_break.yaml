# Collapsing water column (Martin & Moyce 1952; Koshizuka & Oka 1996): column L wide
# and 2L high at the left wall of a tank 4L wide.
case: dam_break
d0: 0.0025           # m
tank:
  width: 0.4         # 4 L, m
  height: 0.3        # m
column:
  width: 0.1         # L, m
  height: 0.2        # 2 L, m
end_time: 0.5        # s
dt_max: 0.0005       # s
courant: 0.2
output_interval: 0.01 # s
viscosity: 1.0e-6    # m^2/s
# The surge climbs the right wall as a jet that leaves the domain's top (0.45 m) at
# t = 0.36 s (2.3 m/s upwards, at d0 = 2.5 and 5 mm): taken out of the run and counted
# (summary.json, step_log.csv) instead of stopping it, so the case runs to its end.
escaped_particles: remove
