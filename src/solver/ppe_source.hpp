#pragma once
// Right-hand sides of the pressure Poisson equation, one function per -ppe_source form,
// chosen once at set-up (ppe_source_function). Each writes b_i of
//   -<lap p>_i + (rho kappa / dt^2) p_i = b_i
// for every owned particle i (the assembly replaces it by 0 on free-surface rows). With
// the matrix minus the Laplacian, a compressed or compressing neighbourhood gets b_i > 0,
// so positive pressure.

#include "core/params.hpp"
#include "core/particles.hpp"
#include "mps/operators.hpp"

namespace mpsflume {

// What a source reads, per owned particle. Which arrays a form needs is in PpeSourceNeeds;
// the others may be null.
struct PpeSourceInputs {
  double density = 1000.0;             // rho (kg/m^3)
  double dt = 1e-3;                    // s
  double relaxation = 1.0;             // gamma of the standard and mixed density terms
  const double *n_star = nullptr;      // n*: number density at the predicted positions (p.n)
  const double *n_start = nullptr;     // n^k: number density at the start of the step
  const double *divergence = nullptr;  // <div u*> at re_density (mixed)
  const double *rate_star = nullptr;   // (Dn/Dt)*: compute_number_density_rate on r*, u*
  const double *rate_start = nullptr;  // (Dn/Dt)^k: the same on r^k, u^k
};

struct PpeSourceNeeds {
  bool n_start = false, divergence = false, rate_star = false, rate_start = false;
};
PpeSourceNeeds ppe_source_needs(PpeSource form);

// standard (paper eq. 11, relaxed): gamma (rho / dt^2) (n* - n0) / n0.
void compute_source_standard(std::size_t n_owned, const MpsConstants &c, const PpeSourceInputs &in, double *b);
// mixed (Tanaka & Masunaga 2010): -(rho / dt) <div u*> + gamma (rho / dt^2) (n^k - n0) / n0.
void compute_source_mixed(std::size_t n_owned, const MpsConstants &c, const PpeSourceInputs &in, double *b);
// hs (Khayyer & Gotoh 2009): (rho / (n0 dt)) (Dn/Dt)*.
void compute_source_hs(std::size_t n_owned, const MpsConstants &c, const PpeSourceInputs &in, double *b);
// hs_ecs (Khayyer & Gotoh 2011): hs plus the error-compensating terms
//   |n^k - n0| / n0 * (rho / (n0 dt)) (Dn/Dt)^k  +  |dt (Dn/Dt)^k| / n0 * (rho / (n0 dt^2)) (n^k - n0),
// each weighted by the other's instantaneous relative deviation, so both vanish at n^k = n0
// and in a fluid at rest.
void compute_source_hs_ecs(std::size_t n_owned, const MpsConstants &c, const PpeSourceInputs &in, double *b);

using PpeSourceFunction = void (*)(std::size_t, const MpsConstants &, const PpeSourceInputs &, double *);
PpeSourceFunction ppe_source_function(PpeSource form);

}  // namespace mpsflume
