#include "mps/pressure_gradient.hpp"

#include "mps/conservative_gradient.hpp"

namespace mpsflume {

PressureGradient::PressureGradient() : PressureGradient(MpsParams{}.gradient, MpsParams{}.gc_min_eigen_ratio) {}

PressureGradient::PressureGradient(GradientForm form, double gc_min_eigen_ratio)
    : run_(form == GradientForm::kCmps        ? run_cmps
           : form == GradientForm::kCorrected ? run_corrected
                                              : run_eq3),
      eq3_(eq3_gradient_function(form)),
      gc_min_eigen_ratio_(gc_min_eigen_ratio) {}

int PressureGradient::run_eq3(PressureGradient &g, const Particles &p, const NeighborList &list, const double *phi,
                              const MpsConstants &c, const GhostValueRefresh &, double *gx, double *gy) {
  g.eq3_(p, list, phi, c, gx, gy);
  return 0;
}

int PressureGradient::run_cmps(PressureGradient &g, const Particles &p, const NeighborList &list, const double *phi,
                               const MpsConstants &c, const GhostValueRefresh &refresh_ghosts, double *gx, double *gy) {
  g.phi_hat_.resize(p.size());
  compute_local_minimum(p, list, phi, c.re_density, g.phi_hat_.data(), c.gradient_kinds);
  if (const int err = refresh_ghosts(g.phi_hat_)) return err;
  compute_cmps_gradient(p, list, phi, g.phi_hat_.data(), c, gx, gy);
  return 0;
}

int PressureGradient::run_corrected(PressureGradient &g, const Particles &p, const NeighborList &list,
                                    const double *phi, const MpsConstants &c, const GhostValueRefresh &, double *gx,
                                    double *gy) {
  compute_corrective_matrices(p, list, c, g.gc_min_eigen_ratio_, g.corrective_);
  compute_corrected_gradient(p, list, phi, c, g.corrective_, gx, gy);
  return 0;
}

}  // namespace mpsflume
