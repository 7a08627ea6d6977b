// Free-surface gauges (-gauge_x): gauges.csv, and with -gauge_reading all also
// gauges_column_volume.csv and gauges_top_particle.csv, the elevation above still water.

#include <cmath>
#include <cstdio>

#include "boundary/surface_gauges.hpp"
#include "core/check_range.hpp"
#include "monitors/monitor.hpp"

namespace mpsflume {
namespace {

class GaugeMonitor : public Monitor {
 public:
  PetscErrorCode read_options(PetscOptionItems *PetscOptionsObject) override {
    PetscFunctionBeginUser;
    PetscReal xs[256] = {};  // -help prints the first entry
    PetscInt n_gauges = 256;
    PetscBool gauges_set = PETSC_FALSE;
    PetscCall(PetscOptionsRealArray(
        "-gauge_x",
        "Comma-separated x positions of free-surface gauges [m], at least -gauge_window from the paddle at rest, the flume's end and a tank's walls (flume, tank and standing_wave cases), default none",
        nullptr, xs, &n_gauges, &gauges_set));
    const char *readings[] = {"fluid_fraction", "column_volume", "top_particle", "all"};
    PetscCall(PetscOptionsEList(
        "-gauge_reading",
        "What gauges.csv reads: fluid_fraction (the level where the interpolated fluid fraction falls through 1/2: the surface where it stands), column_volume (the water under that level counted as d0 x d0 cells over the window: the mass present), top_particle (the highest particle of the column, + d0/2), or all (fluid_fraction, and the other two into gauges_column_volume.csv and gauges_top_particle.csv) [-]",
        nullptr, readings, 4, readings[reading_], &reading_, nullptr));
    PetscCall(PetscOptionsReal(
        "-gauge_window",
        "Radius of the fluid-fraction gauge's window, in x and in y [d0], 2 to 10 (even multiples read a lattice exactly)",
        nullptr, window_, &window_, nullptr));
    if (gauges_set) x_.assign(xs, xs + n_gauges);
    PetscFunctionReturn(0);
  }

  PetscErrorCode check_options(MPI_Comm comm) override {
    PetscFunctionBeginUser;
    MPSFLUME_CHECK_RANGE(comm, window_ >= 2 && window_ <= 10, "-gauge_window", window_, "2 <= gauge_window <= 10");
    PetscFunctionReturn(0);
  }

  PetscErrorCode setup(const MonitorContext &ctx, bool *active) override {
    PetscFunctionBeginUser;
    comm_ = ctx.comm;
    p_ = ctx.particles;
    d0_ = ctx.mps->d0;
    layout_ = ctx.layout;
    const double margin = window_ * d0_;
    if (ctx.case_type == "flume") {
      const FlumeLayout &l = *ctx.layout;
      for (double x : x_)
        PetscCheck(x >= l.x_paddle + margin && x <= l.x_end - margin, comm_, PETSC_ERR_ARG_OUTOFRANGE,
                   "Option -gauge_x: gauge at x = %g m is outside the flume, %g m to %g m (the paddle at rest and the "
                   "end wall, each less -gauge_window %g d0)",
                   x, l.x_paddle + margin, l.x_end - margin, window_);
      for (double x : x_) floor_.push_back(l.impermeable_y(x));
      still_level_ = l.depth;
    } else if (ctx.case_type == "tank" || ctx.case_type == "standing_wave") {
      // The tank's inner walls are x = 0 and x = nx d0, its floor y = 0, its still water
      // round(depth / d0) rows (tank_case.cpp).
      const double width = std::llround(ctx.tank->tank_width / d0_) * d0_;
      for (double x : x_)
        PetscCheck(x >= margin && x <= width - margin, comm_, PETSC_ERR_ARG_OUTOFRANGE,
                   "Option -gauge_x: gauge at x = %g m is outside the tank, %g m to %g m (its walls less "
                   "-gauge_window %g d0)",
                   x, margin, width - margin, window_);
      floor_.assign(x_.size(), 0.0);
      still_level_ = std::llround(ctx.tank->water_depth / d0_) * d0_;
    } else {
      PetscCheck(x_.empty(), comm_, PETSC_ERR_ARG_WRONG,
                 "Option -gauge_x: gauges need still water to measure from: cases flume, tank and standing_wave; "
                 "this is -case %s",
                 ctx.case_type.c_str());
    }
    *active = !x_.empty();
    PetscFunctionReturn(0);
  }

  std::vector<std::string> file_names() const override {
    return {"gauges.csv", "gauges_top_particle.csv", "gauges_column_volume.csv"};
  }

  std::vector<MonitorSeries> series() override {
    std::vector<CsvColumn> columns{{"time", CsvNumber::fixed(6)}};
    char name[64];
    for (double x : x_) {
      snprintf(name, sizeof name, "eta_x%.4g", x);
      columns.push_back({name, CsvNumber::general(6)});
    }
    std::vector<MonitorSeries> s{{"gauges.csv", "gauges_bytes", columns, &csv_}};
    if (reading_ == kAll) {
      s.push_back({"gauges_top_particle.csv", "gauges_top_bytes", columns, &top_csv_});
      s.push_back({"gauges_column_volume.csv", "gauges_column_bytes", columns, &column_csv_});
    }
    return s;
  }

  PetscErrorCode sample(const MonitorSample &s) override {
    PetscFunctionBeginUser;
    std::vector<double> row(1 + x_.size());
    const auto write_row = [&](CsvTable &table, const std::vector<double> &level) -> PetscErrorCode {
      row[0] = s.t;
      for (std::size_t k = 0; k < level.size(); ++k) row[k + 1] = level[k] - still_level_;
      return table.append(row);
    };
    if (reading_ != kTopParticle) {
      const bool column = reading_ == kColumnVolume || reading_ == kAll;
      PetscCall(measure_water_level(comm_, *p_, x_, floor_, d0_, window_ * d0_, eta_, column ? &column_eta_ : nullptr));
      if (column) PetscCall(write_row(reading_ == kColumnVolume ? csv_ : column_csv_, column_eta_));
      if (reading_ != kColumnVolume) PetscCall(write_row(csv_, eta_));
    }
    if (reading_ >= kTopParticle) {
      PetscCall(measure_surface_elevation(comm_, *p_, x_, d0_, top_eta_, layout_));
      PetscCall(write_row(reading_ == kTopParticle ? csv_ : top_csv_, top_eta_));
    }
    PetscFunctionReturn(0);
  }

  void summarize(RunSummary &s, double) const override {
    s.gauges = RunSummary::Gauges{
        x_,
        reading_ == kColumnVolume ? "column_volume" : (reading_ == kTopParticle ? "top_particle" : "fluid_fraction"),
        window_, still_level_};
  }

 private:
  // -gauge_reading, in the order of its choices.
  enum : PetscInt { kFluidFraction = 0, kColumnVolume = 1, kTopParticle = 2, kAll = 3 };

  std::vector<double> x_;
  PetscInt reading_ = kFluidFraction;
  double window_ = 2.0;  // the fraction's window radius [d0]
  MPI_Comm comm_ = MPI_COMM_NULL;
  const Particles *p_ = nullptr;
  const FlumeLayout *layout_ = nullptr;  // the top particle stands on the flume's bed
  double d0_ = 0.0;
  std::vector<double> floor_;  // the impermeable bottom under each gauge (m)
  double still_level_ = 0.0;   // still-water y that the series subtract (m)
  std::vector<double> eta_, column_eta_, top_eta_;
  CsvTable csv_, top_csv_, column_csv_;
};

}  // namespace

std::unique_ptr<Monitor> make_gauge_monitor() {
  return std::make_unique<GaugeMonitor>();
}

}  // namespace mpsflume
