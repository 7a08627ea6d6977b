#pragma once
// MPS differential operators (paper eq. 3, 5, 6, 8) over a prebuilt neighbour list.
// Each loop runs over owned particles and reads owned and ghost neighbours.

#include <algorithm>
#include <vector>

#include "core/params.hpp"
#include "core/particles.hpp"
#include "mps/kernels.hpp"
#include "mps/neighbor_grid.hpp"

namespace mpsflume {

constexpr int kDim = 2;  // D0 of the paper

// Reference values fixed at set-up from a perfect lattice (as the paper's n0).
struct MpsConstants {
  double d0 = 0.0;
  double re_density = 0.0;    // m
  double re_laplacian = 0.0;  // m
  double n0_density = 0.0;    // n0 at re_density: free surface, source term, gradient
  double n0_laplacian = 0.0;  // n0 at re_laplacian: Laplacian
  double lambda = 0.0;        // lambda at re_laplacian (m^2)
  // The neighbours a pressure gradient (and its local minimum and corrective matrix) sums
  // over: the Poisson unknowns, and with -dummy_pressure wall the dummy rows as well.
  KindMask gradient_kinds = kPressureKinds;
  double laplacian_coefficient() const { return 2.0 * kDim / (n0_laplacian * lambda); }
  // Higher-order Laplacian at re_laplacian: the lattice sums of its pair weight re/r^3
  // (1/m^2) and of re/r (see hl_laplacian_coefficient).
  double hl_n0 = 0.0;
  double hl_r2 = 0.0;
  // 2 D0 / sum_j (re/r_ij^3) r_ij^2 over the full lattice neighbourhood, the normalisation
  // that makes the HL operator exact for quadratic fields there (as lambda does for eq. 6);
  // the paper's 1/n0 would give 2.27 instead of 4 for lap |r|^2 at re = 4.1 d0.
  double hl_laplacian_coefficient() const { return 2.0 * kDim / hl_r2; }
};

// One Laplacian form at re_laplacian: <lap phi>_i = coefficient sum_j (phi_j - phi_i) w(r_ij)
// with the form's pair weight w; full_weight is sum_j w over a full lattice neighbourhood,
// so coefficient * full_weight is the diagonal of an interior row.
struct LaplacianScale {
  double coefficient;
  double full_weight;
};
LaplacianScale laplacian_scale(const MpsConstants &c, LaplacianForm form);

MpsConstants make_mps_constants(const MpsParams &params);

// n_i = sum_j w(r_ij) at radius re (eq. 5), for owned particles.
void compute_number_density(const Particles &p, const NeighborList &list, double re, std::vector<double> &n);

// <lap phi>_i = (2 D0 / (n0 lambda)) sum_j (phi_j - phi_i) w(r_ij) (eq. 6), for owned i,
// over every neighbour within re_laplacian. With LaplacianForm::kHigherOrder the pair weight
// is re/r^3 and the coefficient hl_laplacian_coefficient() (Khayyer & Gotoh 2010).
void compute_laplacian(const Particles &p, const NeighborList &list, const double *phi, const MpsConstants &c,
                       double *lap, LaplacianForm form = LaplacianForm::kStandard);

// The Laplacians of two fields (the velocity's components) in one pass over the pairs: each
// pair's weight is computed once, and each sum is the same, bit for bit, as
// compute_laplacian's of that field alone.
void compute_laplacian_pair(const Particles &p, const NeighborList &list, const double *phi, const double *psi,
                            const MpsConstants &c, double *lap_phi, double *lap_psi,
                            LaplacianForm form = LaplacianForm::kStandard);

// The smallest phi over particle i and its neighbours of the kinds in `kinds` that lie closer
// than sqrt(re2): the phi_hat of the local-minimum gradient forms (min and cmps).
inline double local_minimum(const Particles &p, const NeighborList &list, const double *phi, double re2, KindMask kinds,
                            std::size_t i) {
  const double xi = p.x[i], yi = p.y[i];
  double m = phi[i];
  for (std::int64_t k = list.offset[i]; k < list.offset[i + 1]; ++k) {
    const std::int32_t j = list.nbr[k];
    if (!in_mask(kinds, p.kind[j])) continue;
    const double rx = p.x[j] - xi, ry = p.y[j] - yi;
    if (rx * rx + ry * ry < re2) m = std::min(m, phi[j]);
  }
  return m;
}

// <grad phi>_i = (D0/n0) sum_j (phi_j - phi_hat_i) r_ij w(r_ij) / r_ij^2 (eq. 3) over
// neighbours that carry pressure; phi_hat_i is phi_i (plain) or the minimum of phi over
// i and those neighbours within re (local minimum form, repulsive); the symmetric form sums
// phi_j + phi_i instead. These are the eq. 3 forms; cmps and gc have their own modules
// (conservative_gradient.hpp, corrective_matrix.hpp), and a run reaches all five through
// PressureGradient (pressure_gradient.hpp).
using Eq3GradientFunction = void (*)(const Particles &, const NeighborList &, const double *phi, const MpsConstants &,
                                     double *gx, double *gy);
// The eq. 3 form `form` (min, plain or symmetric; any other form is plain, the sum cmps and
// gc are built on) as one function, its pair term fixed at compile time.
Eq3GradientFunction eq3_gradient_function(GradientForm form);
// The same, the form named at each call (tests and tools; a step resolves it once).
void compute_pressure_gradient(const Particles &p, const NeighborList &list, const double *phi, const MpsConstants &c,
                               GradientForm form, double *gx, double *gy);

}  // namespace mpsflume

namespace mpsflume {

// Koshizuka's collision model (not in the paper; off when distance is 0): fluid
// particles closer than `distance` that approach each other exchange momentum along
// their line of centres with restitution e, as equal masses; walls do not move. Applied
// after the explicit stage; positions move with the velocity change over dt.
// Writes the new velocities of owned particles into (u_new, v_new).
void compute_collisions(const Particles &p, const NeighborList &list, double distance, double restitution,
                        double *u_new, double *v_new);

}  // namespace mpsflume

namespace mpsflume {

// <div u>_i = (D0/n0) sum_j (u_j - u_i) . r_ij w(r_ij) / r_ij^2 at re_density, over all
// neighbours (walls and dummies carry the wall velocity), for owned i.
void compute_divergence(const Particles &p, const NeighborList &list, const MpsConstants &c, double *div);

// Rate of the number density, Dn_i/Dt = sum_j dw/dr (r_ij . u_ij) / r_ij with dw/dr =
// -re/r^2 (Khayyer & Gotoh 2009), at re_density over all neighbours (walls and dummies with
// the wall velocity), for owned i: the exact time derivative of eq. 5 for the current
// positions and velocities. Positive when the neighbourhood closes in.
void compute_number_density_rate(const Particles &p, const NeighborList &list, double re, double *rate);

}  // namespace mpsflume
