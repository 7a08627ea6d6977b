#include "waves/paddle_absorption.hpp"

#include <cmath>
#include <stdexcept>

#include "core/check_range.hpp"

namespace mpsflume {

PetscErrorCode read_paddle_absorption_params(MPI_Comm comm, PaddleAbsorptionParams &p) {
  PetscFunctionBeginUser;
  const char *modes[] = {"none", "linear"};
  PetscInt which = p.mode == "linear" ? 1 : 0;
  PetscOptionsBegin(comm, nullptr, "Active absorption at the paddle (flume case)", nullptr);
  PetscCall(PetscOptionsEList(
      "-paddle_absorption",
      "Paddle correction from the elevation measured at its face: none or linear (shallow-water absorption)", nullptr,
      modes, 2, modes[which], &which, nullptr));
  PetscCall(PetscOptionsReal("-paddle_absorption_filter_time",
                             "Low-pass time constant of the measured elevation error [s], 0 (no filter) to 1", nullptr,
                             p.filter_time, &p.filter_time, nullptr));
  PetscCall(
      PetscOptionsReal("-paddle_absorption_mean_time",
                       "Time constant of the slow mean taken off the elevation error [s], 0 (none) or 0.5 to 1000",
                       nullptr, p.mean_time, &p.mean_time, nullptr));
  PetscCall(PetscOptionsReal(
      "-paddle_absorption_drift_time",
      "Time constant pulling the correction displacement back to the target path [s], 0 (none) or 1 to 1000", nullptr,
      p.drift_time, &p.drift_time, nullptr));
  PetscCall(PetscOptionsReal("-paddle_absorption_gauge_offset",
                             "Distance of the absorption gauge in front of the paddle face [d0], 1 to 20", nullptr,
                             p.gauge_offset, &p.gauge_offset, nullptr));
  PetscCall(PetscOptionsReal("-paddle_absorption_gain",
                             "Factor on the correction velocity [-], 0 (the paddle measures but does not correct) to 2",
                             nullptr, p.gain, &p.gain, nullptr));
  PetscOptionsEnd();
  p.mode = modes[which];
  MPSFLUME_CHECK_RANGE(comm, p.filter_time >= 0 && p.filter_time <= 1, "-paddle_absorption_filter_time", p.filter_time,
                       "0 <= paddle_absorption_filter_time <= 1 s");
  MPSFLUME_CHECK_RANGE(comm, p.mean_time == 0 || (p.mean_time >= 0.5 && p.mean_time <= 1000),
                       "-paddle_absorption_mean_time", p.mean_time,
                       "0 (none) or 0.5 <= paddle_absorption_mean_time <= 1000 s");
  MPSFLUME_CHECK_RANGE(comm, p.drift_time == 0 || (p.drift_time >= 1 && p.drift_time <= 1000),
                       "-paddle_absorption_drift_time", p.drift_time,
                       "0 (none) or 1 <= paddle_absorption_drift_time <= 1000 s");
  MPSFLUME_CHECK_RANGE(comm, p.gauge_offset >= 1 && p.gauge_offset <= 20, "-paddle_absorption_gauge_offset",
                       p.gauge_offset, "1 <= paddle_absorption_gauge_offset <= 20 (d0)");
  MPSFLUME_CHECK_RANGE(comm, p.gain >= 0 && p.gain <= 2, "-paddle_absorption_gain", p.gain,
                       "0 <= paddle_absorption_gain <= 2");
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
