#pragma once
// The pressure gradient of a step in the form -pressure_gradient names. The form is resolved
// once, at set-up, into the one function that runs its stages; the object keeps the scratch
// a form needs from step to step (cmps's local minima, gc's corrective matrices), so that a
// step calls compute() and nothing else, whatever the form.

#include <functional>
#include <vector>

#include "core/params.hpp"
#include "core/particles.hpp"
#include "mps/corrective_matrix.hpp"
#include "mps/neighbor_grid.hpp"
#include "mps/operators.hpp"

namespace mpsflume {

// Copies each ghost entry of a per-particle array (p.size() entries, the owned ones filled)
// from the particle's owner; returns 0 or an error code. Serial callers pass one that does
// nothing.
using GhostValueRefresh = std::function<int(std::vector<double> &values)>;

class PressureGradient {
 public:
  PressureGradient();  // the default form, min
  PressureGradient(GradientForm form, double gc_min_eigen_ratio);

  // <grad phi>_i of owned i into (gx, gy), at re_density over the neighbours that carry
  // pressure; phi holds owned and ghost values. cmps calls refresh_ghosts on its local minima
  // between computing them and the sum (a ghost's minimum is its owner's: its own neighbours
  // are not all on this rank); no other form calls it. Returns its error, or 0.
  int compute(const Particles &p, const NeighborList &list, const double *phi, const MpsConstants &c,
              const GhostValueRefresh &refresh_ghosts, double *gx, double *gy) {
    return run_(*this, p, list, phi, c, refresh_ghosts, gx, gy);
  }

 private:
  using Run = int (*)(PressureGradient &, const Particles &, const NeighborList &, const double *, const MpsConstants &,
                      const GhostValueRefresh &, double *, double *);
  static int run_eq3(PressureGradient &, const Particles &, const NeighborList &, const double *, const MpsConstants &,
                     const GhostValueRefresh &, double *, double *);
  static int run_cmps(PressureGradient &, const Particles &, const NeighborList &, const double *, const MpsConstants &,
                      const GhostValueRefresh &, double *, double *);
  static int run_corrected(PressureGradient &, const Particles &, const NeighborList &, const double *,
                           const MpsConstants &, const GhostValueRefresh &, double *, double *);

  Run run_;
  Eq3GradientFunction eq3_;  // min, plain, symmetric
  double gc_min_eigen_ratio_;
  std::vector<double> phi_hat_;               // cmps: local minima, owned and ghosts
  std::vector<CorrectiveMatrix> corrective_;  // gc: owned particles' matrices
};

}  // namespace mpsflume
