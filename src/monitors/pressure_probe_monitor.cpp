// Pressure probes (-pressure_probe): pressure_probes.csv, the fluid's kernel-weighted pressure
// at fixed points, in any case.

#include <cmath>
#include <cstdio>

#include "boundary/pressure_probes.hpp"
#include "monitors/monitor.hpp"

namespace mpsflume {
namespace {

class PressureProbeMonitor : public Monitor {
 public:
  PetscErrorCode read_options(PetscOptionItems *PetscOptionsObject) override {
    PetscFunctionBeginUser;
    PetscReal probe_xy[512] = {};
    PetscInt n_values = 512;
    PetscBool set = PETSC_FALSE;
    PetscCall(PetscOptionsRealArray(
        "-pressure_probe",
        "Points x1,y1,x2,y2,... where pressure_probes.csv records the fluid's kernel-weighted pressure [m], pairs inside the domain, at most 256 (any case), default none",
        nullptr, probe_xy, &n_values, &set));
    given_ = set;
    if (set) xy_.assign(probe_xy, probe_xy + n_values);
    PetscFunctionReturn(0);
  }

  PetscErrorCode check_options(MPI_Comm comm) override {
    PetscFunctionBeginUser;
    const PetscInt n_values = static_cast<PetscInt>(xy_.size());
    PetscCheck(!given_ || (n_values > 0 && n_values % 2 == 0), comm, PETSC_ERR_ARG_SIZ,
               "Option -pressure_probe takes pairs of coordinates x1,y1,x2,y2,... [m]; %d value(s) given",
               static_cast<int>(n_values));
    for (PetscInt k = 0; k < n_values; ++k)
      PetscCheck(std::isfinite(xy_[k]), comm, PETSC_ERR_ARG_OUTOFRANGE,
                 "Option -pressure_probe: value %d is %g, not a finite coordinate [m]", static_cast<int>(k + 1),
                 xy_[k]);
    PetscFunctionReturn(0);
  }

  PetscErrorCode setup(const MonitorContext &ctx, bool *active) override {
    PetscFunctionBeginUser;
    comm_ = ctx.comm;
    p_ = ctx.particles;
    re_ = ctx.constants->re_density;
    const DomainBox &b = ctx.geometry->box;
    for (std::size_t k = 0; k < xy_.size() / 2; ++k) {
      const double x = xy_[2 * k], y = xy_[2 * k + 1];
      PetscCheck(b.contains(x, y), comm_, PETSC_ERR_ARG_OUTOFRANGE,
                 "Option -pressure_probe: point (%g, %g) m is outside the domain, x %g to %g m, y %g to %g m", x, y,
                 b.xmin, b.xmax, b.ymin, b.ymax);
    }
    *active = !xy_.empty();
    PetscFunctionReturn(0);
  }

  std::vector<std::string> file_names() const override { return {"pressure_probes.csv"}; }

  std::vector<MonitorSeries> series() override {
    std::vector<CsvColumn> columns{{"time", CsvNumber::general(9)}};
    char name[96];
    for (std::size_t k = 0; k < xy_.size() / 2; ++k) {
      snprintf(name, sizeof name, "p_x%.4g_y%.4g", xy_[2 * k], xy_[2 * k + 1]);
      columns.push_back({name, CsvNumber::general(9)});
    }
    return {{"pressure_probes.csv", "pressure_probes_bytes", columns, &csv_}};
  }

  PetscErrorCode sample(const MonitorSample &s) override {
    PetscFunctionBeginUser;
    PetscCall(measure_pressure_probes(comm_, *p_, xy_, re_, pressure_));
    std::vector<double> row(1, s.t);
    row.insert(row.end(), pressure_.begin(), pressure_.end());
    PetscCall(csv_.append(row));
    PetscFunctionReturn(0);
  }

 private:
  bool given_ = false;      // -pressure_probe was set
  std::vector<double> xy_;  // x1, y1, x2, y2, ... (m)
  MPI_Comm comm_ = MPI_COMM_NULL;
  const Particles *p_ = nullptr;
  double re_ = 0.0;               // the number density's radius (m), the probes' kernel
  std::vector<double> pressure_;  // the last sample of each probe (Pa)
  CsvTable csv_;
};

}  // namespace

std::unique_ptr<Monitor> make_pressure_probe_monitor() {
  return std::make_unique<PressureProbeMonitor>();
}

}  // namespace mpsflume
