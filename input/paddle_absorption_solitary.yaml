# Active absorption of a returning wave: the paddle makes one solitary wave, the vertical
# end wall reflects it, and it comes back to the paddle, which then only absorbs (after
# Goring's stroke the target elevation at the paddle is zero: still water). With
# -paddle_absorption none the paddle, now at rest, reflects the wave a second time; with
# linear it moves back with the returning wave and lets it out. The water left moving in
# the channel after the return measures what was absorbed (docs/validation.md, "Active
# absorption at the paddle"; tests/validation/paddle_absorption_check.py runs it coarse).
# h = 0.1 m, H = 0.03 m: c = 1.13 m/s, Goring's stroke 0.126 m; the channel is 1.2 m long.
case: flume
mps_scheme: paper
d0: 0.01
flume:
  depth: 0.1
  slope: 0
  length: 1.2
  wall_height: 0.08
  paddle_clearance: 0.2
wave:
  type: solitary
  height: 0.03
paddle_absorption: linear
end_time: 4.0
output_interval: 0
probe_interval: 0.01
gauge_x: 0.3,0.6,0.9
viscosity: 1.0e-6
dt_max: 0.002
dt_max_courant: 0.40       # the step cap that follows d0: 0.40 d0 / (2 sqrt(g h)), just above dt_max here, so at
                           # a finer -d0 the step shrinks with it (docs/theory.md, "Time step")
