#include "waves/paddle_absorption.hpp"

#include <cmath>
#include <stdexcept>

#include "core/check_range.hpp"
#include "core/option_table.hpp"

namespace mpsflume {

namespace {
// The active absorption's real keys; the mode, a choice, is read before them.
const OptionRow<PaddleAbsorptionParams> kPaddleAbsorptionKeys[] = {
    {{"-paddle_absorption_filter_time", "Low-pass time constant of the measured elevation error (0: no filter)", "s",
      inclusive(0), inclusive(1)},
     &PaddleAbsorptionParams::filter_time},
    // 0 (none) or 0.5 to 1000 is not one interval: the table holds 0 to 1000, the gap is checked apart.
    {{"-paddle_absorption_mean_time",
      "Time constant of the slow mean taken off the elevation error (0: none, else at least 0.5)", "s", inclusive(0),
      inclusive(1000)},
     &PaddleAbsorptionParams::mean_time},
    // 0 (none) or 1 to 1000 is not one interval: the table holds 0 to 1000, the gap is checked apart.
    {{"-paddle_absorption_drift_time",
      "Time constant pulling the correction displacement back to the target path (0: none, else at least 1)", "s",
      inclusive(0), inclusive(1000)},
     &PaddleAbsorptionParams::drift_time},
    {{"-paddle_absorption_gauge_offset", "Distance of the absorption gauge in front of the paddle face", "d0",
      inclusive(1), inclusive(20)},
     &PaddleAbsorptionParams::gauge_offset},
    {{"-paddle_absorption_gain", "Factor on the correction velocity (0: the paddle measures but does not correct)", "-",
      inclusive(0), inclusive(2)},
     &PaddleAbsorptionParams::gain},
};
}  // namespace

PetscErrorCode read_paddle_absorption_params(MPI_Comm comm, PaddleAbsorptionParams &p) {
  PetscFunctionBeginUser;
  const char *modes[] = {"none", "linear"};
  PetscInt which = p.mode == "linear" ? 1 : 0;
  PetscOptionsBegin(comm, nullptr, "Active absorption at the paddle (flume case)", nullptr);
  PetscCall(PetscOptionsEList(
      "-paddle_absorption",
      "Paddle correction from the elevation measured at its face: none or linear (shallow-water absorption)", nullptr,
      modes, 2, modes[which], &which, nullptr));
  PetscCall(read_options(PetscOptionsObject, kPaddleAbsorptionKeys, p));
  PetscOptionsEnd();
  p.mode = modes[which];
  // The two keys with a gap first, in full, so that their error names the whole allowed set.
  MPSFLUME_CHECK_RANGE(comm, p.mean_time == 0 || (p.mean_time >= 0.5 && p.mean_time <= 1000),
                       "-paddle_absorption_mean_time", p.mean_time,
                       "0 (none) or 0.5 <= paddle_absorption_mean_time <= 1000 s");
  MPSFLUME_CHECK_RANGE(comm, p.drift_time == 0 || (p.drift_time >= 1 && p.drift_time <= 1000),
                       "-paddle_absorption_drift_time", p.drift_time,
                       "0 (none) or 1 <= paddle_absorption_drift_time <= 1000 s");
  PetscCall(check_options(comm, kPaddleAbsorptionKeys, p));
  PetscFunctionReturn(0);
}

double absorption_velocity(double g, double h, double error) {
  return -std::sqrt(g / h) * error;
}

double low_pass_step(double y, double input, double dt, double tau) {
  if (tau <= 0.0) return input;
  return (y + (dt / tau) * input) / (1.0 + dt / tau);
}

PaddleAbsorber::PaddleAbsorber(double g, double h, double filter_time, double mean_time, double drift_time, double gain)
    : g_(g), h_(h), filter_time_(filter_time), mean_time_(mean_time), drift_time_(drift_time), gain_(gain) {
  if (!(g > 0.0) || !(h > 0.0)) throw std::invalid_argument("paddle absorption needs g > 0 and h > 0");
}

void PaddleAbsorber::observe(double error, double dt) {
  if (!std::isfinite(error)) return;
  if (mean_time_ > 0.0) s_.error_mean = low_pass_step(s_.error_mean, error, dt, mean_time_);
  s_.error_filtered = low_pass_step(s_.error_filtered, error - s_.error_mean, dt, filter_time_);
}

void PaddleAbsorber::advance(double dt) {
  const double u = correction_velocity();
  const double x_old = s_.displacement;
  // Backward Euler of dX/dt = u - X / tau_d: the restoring term can never overshoot.
  const double x_new = drift_time_ > 0.0 ? (x_old + dt * u) / (1.0 + dt / drift_time_) : x_old + dt * u;
  s_.displacement = x_new;
  s_.velocity = dt > 0.0 ? (x_new - x_old) / dt : u;
}

}  // namespace mpsflume
