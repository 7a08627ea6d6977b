#include "cases/tank_case.hpp"

#include <algorithm>
#include <cmath>

namespace mpsflume {

PetscErrorCode build_tank_case(MPI_Comm comm, const TankParams &tank, const WallParams &walls, const MpsParams &mps,
                               bool dam_break, Particles &p, CaseGeometry &geometry) {
  PetscFunctionBeginUser;
  PetscMPIInt rank, size;
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  PetscCallMPI(MPI_Comm_size(comm, &size));
  const double d0 = mps.d0;
  const double pad_rows = (walls.dummy_rows + 2) * d0;
  PetscCall(check_particle_budget(comm, mps, tank.tank_width + 2 * pad_rows, tank.tank_height + pad_rows,
                                  dam_break ? "dam-break tank" : "tank"));
  const auto cells = [d0](double length) { return static_cast<std::int64_t>(std::llround(length / d0)); };
  const std::int64_t nx = cells(tank.tank_width), ny_wall = cells(tank.tank_height);
  const std::int64_t nx_water = dam_break ? cells(tank.column_width) : nx;
  const std::int64_t ny_water = cells(dam_break ? tank.column_height : tank.water_depth);
  PetscCheck(nx >= 2 && ny_wall >= 2, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "The tank is %g m x %g m: at -d0 %g that is fewer than 2 particles across; use a smaller -d0",
             tank.tank_width, tank.tank_height, d0);
  PetscCheck(nx_water >= 1 && ny_water >= 1, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "The water body holds no particle at -d0 %g; use a smaller -d0 or more water", d0);
  const std::int64_t nd = walls.dummy_rows;

  // One lattice for fluid, walls and dummies: fluid centres at (i + 1/2) d0 inside
  // [0, W) x [0, H); row 0 outside the inner surface is the wall, rows 1..nd dummies.
  LatticeSink sink(p, rank, size);
  for (std::int64_t j = -(nd + 1); j < ny_wall; ++j)
    for (std::int64_t i = -(nd + 1); i < nx + nd + 1; ++i) {
      const double x = (i + 0.5) * d0, y = (j + 0.5) * d0;
      const std::int64_t layer_x = i < 0 ? -i - 1 : (i >= nx ? i - nx : -1);
      const std::int64_t layer_y = j < 0 ? -j - 1 : -1;
      const std::int64_t layer = std::max(layer_x, layer_y);
      if (layer == 0)
        sink.add(x, y, kWall);
      else if (layer > 0)
        sink.add(x, y, kDummy);
      else if (i < nx_water && j < ny_water)
        sink.add(x, y, kFluid);
    }
  const double pad = (nd + 1) * d0;
  geometry.box.xmin = -pad - d0;
  geometry.box.xmax = nx * d0 + pad + d0;
  geometry.box.ymin = -pad - d0;
  // Splash may rise above the walls; the domain leaves room for it.
  geometry.box.ymax = ny_wall * d0 + std::max(0.5 * tank.tank_height, 20 * d0);
  char line[256];
  PetscCall(PetscSNPrintf(line, sizeof(line), "%s: tank %g m x %g m, water %g m x %g m, %lld particles",
                          dam_break ? "dam_break" : "tank", nx * d0, ny_wall * d0, nx_water * d0, ny_water * d0,
                          (long long)sink.count_global()));
  geometry.summary = line;
  if (mps.gravity > 0.0) geometry.reference_speed = 2.0 * std::sqrt(mps.gravity * ny_water * d0);
  PetscFunctionReturn(0);
}

}  // namespace mpsflume
