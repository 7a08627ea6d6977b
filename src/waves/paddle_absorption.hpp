#pragma once
// Active absorption at the piston paddle (-paddle_absorption linear): the paddle adds to its
// target path X_target(t) a correction X_c(t) driven by the difference between the surface
// elevation it measures in front of its face and the elevation of the wave it is meant to
// make, so that a wave coming back towards it leaves the channel through it instead of being
// reflected again. Shallow-water linear theory (Schaffer & Klopman 2000 in its simplest,
// frequency-independent form; docs/theory.md, "Active absorption at the paddle", derives it):
//     U_c = -G sqrt(g / h) e_f        (G = gain, 1 in the theory; 0: the paddle only measures),
// e_f the band-passed elevation error e = eta_measured - eta_target: its slow mean m is taken
// off (the MPS surface near a wall reads a few mm high, a bias the paddle must not chase) and
// the rest is low-passed against the step-to-step noise of the particle surface,
//     dm/dt   = (e - m) / tau_m                (tau_m = mean_time; 0: m = 0),
//     de_f/dt = (e - m - e_f) / tau_f          (tau_f = filter_time; 0: no filter),
// and the displacement held near the target stroke by a weak restoring term,
//     dX_c/dt = U_c - X_c / tau_d              (tau_d = drift_time; 0: none).
// Both equations are advanced with the implicit (backward) Euler step, which is stable and
// monotone for any step, so the state needs no sub-stepping when the MPS step changes.
//
// The class is the pure part: it sees the error series and the step lengths, never
// particles. The state (e_f, X_c) is all a checkpoint must carry to continue bitwise.

#include <string>

#include <petscsys.h>

namespace mpsflume {

enum class PaddleAbsorption { kNone, kLinear };

struct PaddleAbsorptionParams {
  std::string mode = "none";  // none, linear
  double filter_time = 0.03;  // tau_f (s)
  double mean_time = 3.0;     // tau_m (s)
  double drift_time = 10.0;   // tau_d (s)
  double gauge_offset = 2.0;  // distance of the elevation gauge in front of the paddle face (d0)
  double gain = 1.0;          // G, factor on the correction velocity (-)
};

// Collective. Reads -paddle_absorption and its -paddle_absorption_* keys, range-checked.
PetscErrorCode read_paddle_absorption_params(MPI_Comm comm, PaddleAbsorptionParams &p);

// U_c = -sqrt(g / h) * error (m/s): the depth-uniform velocity of a shallow-water wave of
// elevation `error` travelling towards the paddle (in -x).
double absorption_velocity(double g, double h, double error);

// One backward-Euler step of dy/dt = (input - y) / tau over dt; tau = 0 gives input.
double low_pass_step(double y, double input, double dt, double tau);

struct PaddleAbsorberState {
  double error_filtered = 0.0;  // e_f (m)
  double error_mean = 0.0;      // m (m)
  double displacement = 0.0;    // X_c (m)
  double velocity = 0.0;        // dX_c/dt over the last advance (m/s)
};

class PaddleAbsorber {
 public:
  PaddleAbsorber(double g, double h, double filter_time, double mean_time, double drift_time, double gain = 1.0);

  // A new elevation error e (m) measured dt (s) after the previous one. A non-finite e (a dry
  // gauge) leaves the filter as it was: the paddle keeps its last correction velocity.
  void observe(double error, double dt);
  // Moves X_c over a step of dt (s) with the correction velocity of the last observation.
  void advance(double dt);

  double displacement() const { return s_.displacement; }
  double velocity() const { return s_.velocity; }
  double correction_velocity() const { return gain_ * absorption_velocity(g_, h_, s_.error_filtered); }
  const PaddleAbsorberState &state() const { return s_; }
  void restore(const PaddleAbsorberState &s) { s_ = s; }

 private:
  double g_, h_, filter_time_, mean_time_, drift_time_, gain_;
  PaddleAbsorberState s_;
};

}  // namespace mpsflume
