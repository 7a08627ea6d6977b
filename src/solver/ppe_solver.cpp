#include "solver/ppe_solver.hpp"

namespace mpsflume {

PpeSolver::~PpeSolver() {
  // Destructors cannot report errors; PETSc objects are freed best-effort.
  if (x_) (void)VecDestroy(&x_);
  if (b_) (void)VecDestroy(&b_);
  if (A_) (void)MatDestroy(&A_);
  if (ksp_) (void)KSPDestroy(&ksp_);
}

PetscErrorCode PpeSolver::create(MPI_Comm comm) {
  PetscFunctionBeginUser;
  comm_ = comm;
  PetscCall(KSPCreate(comm, &ksp_));
  PetscCall(KSPSetType(ksp_, KSPCG));
  PC pc;
  PetscCall(KSPGetPC(ksp_, &pc));
  PetscCall(PCSetType(pc, PCHYPRE));
  PetscCall(PCHYPRESetType(pc, "boomeramg"));
  PetscCall(KSPSetTolerances(ksp_, 1.0e-8, 1.0e-50, PETSC_DEFAULT, 1000));
  PetscCall(KSPSetInitialGuessNonzero(ksp_, PETSC_TRUE));
  PetscCall(KSPSetFromOptions(ksp_));
  PetscFunctionReturn(0);
}

PetscErrorCode PpeSolver::assemble(const Particles &p, const NeighborList &list, const MpsConstants &c,
                                   const PpeCoefficients &k) {
  PetscFunctionBeginUser;
  PetscCall(assemble_ppe(comm_, p, list, c, rows_, k, &A_, &b_));
  PetscFunctionReturn(0);
}

PetscErrorCode PpeSolver::solve(Particles &p, PetscInt step, PpeSolveStats &stats, PetscLogEvent setup_event,
                                PetscLogEvent solve_event, bool *converged) {
  PetscFunctionBeginUser;
  // The preconditioner and work vectors are tied to the old layout, on every rank.
  int changed = last_local_rows_ != rows_.n_rows ? 1 : 0, any_changed = 0;
  PetscCallMPI(MPI_Allreduce(&changed, &any_changed, 1, MPI_INT, MPI_MAX, comm_));
  if (any_changed) {
    PetscCall(KSPReset(ksp_));
    if (x_) PetscCall(VecDestroy(&x_));
    last_local_rows_ = rows_.n_rows;
  }
  if (!x_) PetscCall(VecDuplicate(b_, &x_));
  PetscCall(KSPSetOperators(ksp_, A_, A_));

  // The previous pressure is the initial guess: it is close, which saves iterations.
  PetscScalar *xx;
  PetscCall(VecGetArray(x_, &xx));
  for (std::size_t i = 0; i < p.n_owned; ++i)
    if (p.row[i] >= 0) xx[p.row[i] - rows_.offset] = p.free_surface[i] ? 0.0 : p.p[i];
  PetscCall(VecRestoreArray(x_, &xx));

  PetscCall(PetscLogEventBegin(setup_event, 0, 0, 0, 0));
  PetscCall(KSPSetUp(ksp_));
  PetscCall(PetscLogEventEnd(setup_event, 0, 0, 0, 0));
  PetscCall(PetscLogEventBegin(solve_event, 0, 0, 0, 0));
  PetscCall(KSPSolve(ksp_, b_, x_));
  PetscCall(PetscLogEventEnd(solve_event, 0, 0, 0, 0));
  KSPConvergedReason reason;
  PetscCall(KSPGetConvergedReason(ksp_, &reason));
  PetscCall(KSPGetIterationNumber(ksp_, &stats.iterations));
  PetscCall(KSPGetResidualNorm(ksp_, &stats.residual_norm));
  stats.reason = reason;
  if (converged) {
    *converged = reason > 0;
    if (!*converged) PetscFunctionReturn(0);
  }
  PetscCheck(reason > 0, comm_, PETSC_ERR_NOT_CONVERGED,
             "Pressure Poisson solve failed at step %" PetscInt_FMT ": %s after %" PetscInt_FMT
             " iterations (residual norm %g). Try a smaller -dt_max or -courant, or another -ksp_type/-pc_type.",
             step, KSPConvergedReasons[reason], stats.iterations, (double)stats.residual_norm);

  const PetscScalar *xr;
  PetscCall(VecGetArrayRead(x_, &xr));
  for (std::size_t i = 0; i < p.n_owned; ++i) p.p[i] = p.row[i] >= 0 ? xr[p.row[i] - rows_.offset] : 0.0;
  PetscCall(VecRestoreArrayRead(x_, &xr));
  PetscFunctionReturn(0);
}

}  // namespace mpsflume
