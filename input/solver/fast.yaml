# Poisson-solver preset: the built-in default since 2026-12-17 (-ppe_preset fast), written
# out key by key so that a case can pin it, or a study can start from it and change one key:
#   mpirun -n 2 build/mpsflume -options_file_yaml input/slope_permeable.yaml -options_file_yaml input/solver/fast.yaml
# A cheaper AMG hierarchy (HMIS coarsening, ext+i interpolation with at most 4 entries a
# row, one level of aggressive coarsening, strong threshold 0.5) with hypre's forward /
# backward hybrid Gauss-Seidel smoother, built on the 2.1 d0 Laplacian of the particles
# (ppe_pc_radius) while CG solves the 4.1 d0 system, and CG stopping on the true residual so that
# -ksp_rtol means the same as with PETSc's BoomerAMG defaults (-ppe_preset petsc).
# Measured (docs/performance.md section 2): 26-37 % less time a step at 10^5 particles
# and 34 % less at 10^6 on one core, at 10-10.5 CG iterations a step instead of 6-7.
# Every validation ensemble passes with it (docs/validation.md).
pc_hypre_boomeramg_coarsen_type: HMIS
pc_hypre_boomeramg_interp_type: ext+i
pc_hypre_boomeramg_P_max: 4
pc_hypre_boomeramg_agg_nl: 1
pc_hypre_boomeramg_strong_threshold: 0.5
pc_hypre_boomeramg_relax_type_down: SOR/Jacobi
pc_hypre_boomeramg_relax_type_up: backward-SOR/Jacobi
ksp_norm_type: unpreconditioned
ppe_pc_radius: 2.1
