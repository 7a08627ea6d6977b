# Poisson-solver preset, layered on a case file:
#   mpirun -n 2 build/mpsflume -options_file_yaml input/dam_break.yaml -options_file_yaml input/solver/l1_smoother.yaml
# hypre's own smoother instead of PETSc's choice: one forward l1 Gauss-Seidel sweep going
# down the V-cycle and one backward sweep going up (the cycle stays symmetric, as CG
# needs), half the smoothing work of the default's symmetric sweeps both ways.
# Measured (docs/performance.md section 2): the same CG iterations, 9-25 % less time a
# step at 10^5 particles and 22 % less at 10^6 on one core.
# Not the default: it changes the pressure at the solver tolerance's level, and two
# validation tests at d0 = 1 cm flip with any such change (docs/validation.md); check
# the quantities your study rests on against a run with the defaults.
pc_hypre_boomeramg_relax_type_down: l1-Gauss-Seidel
pc_hypre_boomeramg_relax_type_up: backward-l1-Gauss-Seidel
