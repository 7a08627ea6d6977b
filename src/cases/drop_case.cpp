#include "cases/drop_case.hpp"

#include <cmath>

#include "core/check_range.hpp"
#include "core/option_table.hpp"

namespace mpsflume {

namespace {
const OptionRow<DropParams> kDropKeys[] = {
    // >= 3 d0 holds in the drop case only: checked apart (read_drop_params).
    {{"-drop_radius", "Radius R of the initially circular drop (in the drop case also >= 3 d0)", "m", exclusive(0),
      kNoBound},
     &DropParams::radius},
    {{"-drop_strain_rate", "Initial strain rate A0 of u = -A0 x, v = A0 y", "1/s", inclusive(0), kNoBound},
     &DropParams::strain_rate},
};
}  // namespace

PetscErrorCode read_drop_params(MPI_Comm comm, const MpsParams &mps, bool is_drop_case, DropParams &p) {
  PetscFunctionBeginUser;
  PetscOptionsBegin(comm, nullptr, "Elliptical drop", nullptr);
  PetscCall(read_options(PetscOptionsObject, kDropKeys, p));
  PetscOptionsEnd();
  PetscCall(check_options(comm, kDropKeys, p));
  // Fewer than 3 spacings leave no particle with a full neighbourhood: the whole drop would
  // be free surface, at zero pressure.
  if (is_drop_case)
    MPSFLUME_CHECK_RANGE(comm, p.radius >= 3 * mps.d0, "-drop_radius", p.radius, "drop_radius >= 3 d0 = %g m",
                         3 * mps.d0);
  PetscFunctionReturn(0);
}

PetscErrorCode build_drop_case(MPI_Comm comm, const DropParams &drop, const MpsParams &mps, Particles &p,
                               CaseGeometry &geometry) {
  PetscFunctionBeginUser;
  PetscMPIInt rank, size;
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  PetscCallMPI(MPI_Comm_size(comm, &size));
  const double d0 = mps.d0, R = drop.radius, A0 = drop.strain_rate;
  const double half_w = kDropBoxHalfWidth * R, half_h = kDropBoxHalfHeight * R;
  PetscCall(check_particle_budget(comm, mps, 2 * R, 2 * R, "drop"));

  // Nodes (i d0, j d0), so that one particle sits at the centre, where the pressure is
  // compared with the exact solution; a node on the circle itself belongs to the drop (the
  // relative tolerance only absorbs the rounding of R / d0).
  const double r_cells = R / d0;
  const auto m = static_cast<std::int64_t>(std::floor(r_cells * (1 + 1e-12)));
  const double r2_cells = r_cells * r_cells * (1 + 1e-12);
  LatticeSink sink(p, rank, size);
  for (std::int64_t j = -m; j <= m; ++j)
    for (std::int64_t i = -m; i <= m; ++i) {
      if (static_cast<double>(i * i + j * j) > r2_cells) continue;
      const double x = i * d0, y = j * d0;
      sink.add(x, y, -A0 * x, A0 * y, kFluid);
    }
  geometry.box.xmin = -half_w;
  geometry.box.xmax = half_w;
  geometry.box.ymin = -half_h;
  geometry.box.ymax = half_h;
  char line[256];
  PetscCall(PetscSNPrintf(line, sizeof(line),
                          "drop: radius %g m, strain rate %g 1/s, %lld particles, domain %g m x %g m", R, A0,
                          (long long)sink.count_global(), 2 * half_w, 2 * half_h));
  geometry.summary = line;
  geometry.reference_speed = A0 * R;
  PetscFunctionReturn(0);
}

}  // namespace mpsflume
