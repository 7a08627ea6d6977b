#pragma once
// The `drop` case: Monaghan's elliptical drop. A circle of fluid of radius R on the square
// lattice of spacing d0, centred on the origin, with no walls, no dummy particles and (in
// its case file) no gravity, started in the straining flow u = -A0 x, v = A0 y. The
// incompressible, inviscid solution keeps it an ellipse with semi-axes a (along x, shrinking)
// and b = R^2 / a (along y). docs/theory.md, "Elliptical drop", gives the equations and what
// the free surface, domain and decomposition need here; tests/validation/drop_check.py
// integrates them.

#include "cases/case_builder.hpp"
#include "core/params.hpp"

namespace mpsflume {

struct DropParams {
  double radius = 1.0;         // R (m)
  double strain_rate = 100.0;  // A0 (1/s)
};

// Collective. Reads -drop_radius and -drop_strain_rate and checks their ranges; with
// `is_drop_case`, also that the drop spans enough spacings (a range that depends on -d0,
// which other cases must not trip over).
PetscErrorCode read_drop_params(MPI_Comm comm, const MpsParams &mps, bool is_drop_case, DropParams &p);

// Half-sides of the domain box about the drop's centre, in units of R. The drop narrows in x
// (a <= R for all time) and stretches in y (b = R^2 / a): the box leaves room for the
// fluid's spray in x and for b up to 4 R (an aspect ratio b/a of 16) in y. It does not
// depend on -end_time, so that a restart with a later end time keeps the same block grid.
constexpr double kDropBoxHalfWidth = 1.5;
constexpr double kDropBoxHalfHeight = 4.0;

// Collective. Fills `p` with this rank's share of the drop's particles (not yet
// partitioned) and `geometry` with the domain box and the summary line.
PetscErrorCode build_drop_case(MPI_Comm comm, const DropParams &drop, const MpsParams &mps, Particles &p,
                               CaseGeometry &geometry);

}  // namespace mpsflume
