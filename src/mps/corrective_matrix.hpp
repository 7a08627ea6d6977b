#pragma once
// The gradient correction of Khayyer & Gotoh (2011): the MPS gradient sum multiplied by the
// inverse of the neighbourhood's moment matrix, so that it is exact for any linear field
// wherever that matrix is invertible (near the free surface, on a disordered distribution),
// not only on a full, symmetric lattice.

#include <vector>

#include "core/particles.hpp"
#include "mps/neighbor_grid.hpp"
#include "mps/operators.hpp"

namespace mpsflume {

// Symmetric 2x2 matrix.
struct CorrectiveMatrix {
  double xx = 0.0, xy = 0.0, yy = 0.0;
};

// C_i = [ (1/n0) sum_j w(r_ij) r_ij (x) r_ij / r_ij^2 ]^-1 over the neighbours within
// re_density that carry pressure (those the gradient sums over), for owned i. Where the
// moment matrix's smaller eigenvalue is below min_eigen_ratio times its larger one (few
// neighbours, all on one line: a one-particle filament, a lone pair), its inverse would
// multiply noise without bound, and C_i is D0 I instead: eq. 3's own coefficient, which the
// corrected operator equals on a full lattice. Returns the number of such fallbacks.
std::size_t compute_corrective_matrices(const Particles &p, const NeighborList &list, const MpsConstants &c,
                                        double min_eigen_ratio, std::vector<CorrectiveMatrix> &matrices);

// <grad phi>_i = C_i (1/n0) sum_j (phi_j - phi_i) r_ij w(r_ij) / r_ij^2 over the same
// neighbours, for owned i.
void compute_corrected_gradient(const Particles &p, const NeighborList &list, const double *phi, const MpsConstants &c,
                                const std::vector<CorrectiveMatrix> &matrices, double *gx, double *gy);

}  // namespace mpsflume
