// Runup on the flume's slope: runup.csv (the water body's end and the tip of any film on the
// bed) and the highest runup of the run for summary.json.

#include <algorithm>
#include <cmath>
#include <limits>

#include "boundary/surface_gauges.hpp"
#include "core/check_range.hpp"
#include "core/integer_options.hpp"
#include "monitors/monitor.hpp"

namespace mpsflume {
namespace {

class RunupMonitor : public Monitor {
 public:
  PetscErrorCode read_options(PetscOptionItems *PetscOptionsObject) override {
    PetscFunctionBeginUser;
    PetscCall(options_int(
        PetscOptionsObject, "-runup_body_layers",
        "Particles a bin of the slope d0 wide needs to count as the water body whose end is runup.csv's shoreline [-], 1 to 10",
        nullptr, body_layers_, &body_layers_, nullptr));
    PetscFunctionReturn(0);
  }

  PetscErrorCode check_options(MPI_Comm comm) override {
    PetscFunctionBeginUser;
    MPSFLUME_CHECK_RANGE(comm, body_layers_ >= 1 && body_layers_ <= 10, "-runup_body_layers", body_layers_,
                         "1 <= runup_body_layers <= 10");
    PetscFunctionReturn(0);
  }

  PetscErrorCode setup(const MonitorContext &ctx, bool *active) override {
    PetscFunctionBeginUser;
    comm_ = ctx.comm;
    p_ = ctx.particles;
    d0_ = ctx.mps->d0;
    layout_ = ctx.layout;
    *active = layout_ != nullptr;
    PetscFunctionReturn(0);
  }

  std::vector<std::string> file_names() const override { return {"runup.csv"}; }

  std::vector<MonitorSeries> series() override {
    // shoreline_*: the water body's end (-runup_body_layers deep); film_*: the tip of any
    // water on the bed, a film stranded by the backwash included.
    const CsvNumber g6 = CsvNumber::general(6);
    return {{"runup.csv",
             "runup_bytes",
             {{"time", CsvNumber::fixed(6)},
              {"shoreline_x", g6},
              {"shoreline_y", g6},
              {"runup", g6},
              {"film_x", g6},
              {"film_y", g6},
              {"film_runup", g6}},
             &csv_}};
  }

  PetscErrorCode sample(const MonitorSample &s) override {
    PetscFunctionBeginUser;
    const FlumeLayout &l = *layout_;
    constexpr double nan = std::numeric_limits<double>::quiet_NaN();
    Shoreline shore{nan, nan, nan, nan};
    if (l.slope > 0) PetscCall(measure_shoreline(comm_, *p_, l, d0_, static_cast<int>(body_layers_), &shore));
    // Water on a crest is overtopping, not runup: the runup reaches at most the crest.
    if (l.crest) {
      shore.body_y = std::min(shore.body_y, l.crest_y);
      shore.film_y = std::min(shore.film_y, l.crest_y);
    }
    const double r = shore.body_y - l.depth;
    if (std::isfinite(r) && r > max_.elevation) max_ = {r, s.t, shore.body_x};
    PetscCall(csv_.append({s.t, shore.body_x, shore.body_y, r, shore.film_x, shore.film_y, shore.film_y - l.depth}));
    PetscFunctionReturn(0);
  }

  void save_state(H5State &state) const override {
    state.reals["max_runup"] = max_.elevation;
    state.reals["max_runup_time"] = max_.time;
    state.reals["max_runup_x"] = max_.shoreline_x;
  }

  PetscErrorCode restore_state(const H5State &state, const std::string &path) override {
    PetscFunctionBeginUser;
    PetscCall(state_value(state, "max_runup", path, &max_.elevation));
    PetscCall(state_value(state, "max_runup_time", path, &max_.time));
    PetscCall(state_value(state, "max_runup_x", path, &max_.shoreline_x));
    PetscFunctionReturn(0);
  }

  void summarize(RunSummary &s, double) const override {
    if (s.flume && max_.elevation > -1e299) s.flume->max_runup = max_;
  }

 private:
  PetscInt body_layers_ = 2;  // -runup_body_layers
  MPI_Comm comm_ = MPI_COMM_NULL;
  const Particles *p_ = nullptr;
  const FlumeLayout *layout_ = nullptr;
  double d0_ = 0.0;
  RunSummary::MaxRunup max_{-1e300, 0.0, 0.0};  // none yet
  CsvTable csv_;
};

}  // namespace

std::unique_ptr<Monitor> make_runup_monitor() {
  return std::make_unique<RunupMonitor>();
}

}  // namespace mpsflume
