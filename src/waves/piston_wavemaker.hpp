#pragma once
// Piston wavemaker displacement X(t) for a permanent-form wave, or for an irregular sea, whose
// closed-form motion (linear transfer function per component) IrregularWave gives and this
// class passes on; likewise the closed-form motion of a regular (Airy or second-order Stokes)
// wave, regular_wave.hpp, which ramps the displacement rather than the velocity.
//
// The paddle moves with the depth-uniform velocity of the target wave at its own position,
//     dX/dt = r(t) c eta(X, t) / (h + eta(X, t)),
// so that the volume it pushes equals the flux of the wave. For a solitary wave this has the
// closed form of Goring (1978) and is used directly. For a cnoidal wave it is integrated with
// RK4 on a fixed grid t_n = n dt, dt = T / substeps_per_period, and the ramp
//     r(t) = (1 - cos(pi t / (n_ramp T))) / 2  for t < n_ramp T,  1 afterwards,
// lets the paddle start from rest instead of at the crest velocity.
//
// position(t) is a pure function of t: X at a grid node is always the result of the same RK4
// steps from X(0) = 0, and X(t) between nodes is one RK4 step of length t - t_n from the node
// below. The stored nodes only save the recomputation, so a run restarted from a checkpoint at
// time t gets bitwise the same X(t) as the run that wrote it, and calls may come in any order.

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "waves/cnoidal_wave.hpp"
#include "waves/irregular_wave.hpp"
#include "waves/regular_wave.hpp"
#include "waves/solitary_wave.hpp"

namespace mpsflume {

enum class WaveTheory { kNone, kCnoidal, kSolitary, kIrregular, kRegular };

// "none", "cnoidal", "solitary", "irregular" or "regular"; throws std::invalid_argument for
// anything else.
WaveTheory parse_wave_theory(const std::string &name);
const char *to_string(WaveTheory theory);

class PistonWavemaker {
 public:
  // H: wave height at the paddle (already shoaled), h: depth at the paddle. T and ramp_periods
  // are used by the cnoidal and regular theories, substeps_per_period by the cnoidal one only;
  // kNone ignores every argument. kRegular here is of order kDefaultRegularOrder; the
  // constructor below takes any order. Throws std::invalid_argument for inputs the chosen
  // theory cannot use.
  PistonWavemaker(WaveTheory theory, double H, double T, double h, double g, double ramp_periods = 0.0,
                  int substeps_per_period = 2000);
  // Irregular sea (kIrregular): the closed-form motion of IrregularWave at depth h.
  PistonWavemaker(const IrregularWaveSpec &spec, double h, double g);
  // Regular wave (kRegular) of the wave's order, rebuilt from its H, T, h, g and order by
  // make_regular_wave so that the stored wave is consistent; ramped over ramp_periods periods.
  PistonWavemaker(const RegularWave &wave, double ramp_periods);

  WaveTheory theory() const { return theory_; }

  // Calibration of the stroke (-wave_paddle_gain): position, velocity, target elevation, the
  // drift, the stroke and the bounds below are all this factor times the theory's. 1 (the
  // default) multiplies every value by exactly 1.0, so the motion is bitwise the theory's.
  // Throws std::invalid_argument unless 0 < gain <= 10.
  void set_paddle_gain(double gain);
  double paddle_gain() const { return gain_; }

  // Paddle displacement from rest (m) and velocity (m/s); both 0 for t <= 0 (velocity: t < 0).
  // Non-const because they extend the stored grid nodes. Memory grows by 8 bytes per substep
  // integrated (16 kB per period at the default 2000 substeps).
  double position(double t);
  double velocity(double t);

  // Elevation of the wave this paddle is meant to make (m above still water), at distance dx
  // (m) in front of its target position X(t): what an absorbing paddle compares its measured
  // elevation with. none: 0 (still water); cnoidal: r(t) eta(X(t) + dx, t), with the ramp the
  // paddle's motion uses; solitary: eta(X(t) + dx, t); regular: ramped_eta(X(t) + dx, t), the
  // first harmonic times r(t) and the second times r(t)^2. Non-const like position().
  double target_elevation(double t, double dx = 0.0);

  // Net paddle displacement per period of the unramped cnoidal motion (m), measured over ten
  // periods of the same RK4 integration; 0 for the other theories. With theta = x/L - t/T the
  // phase seen by the paddle, the paddle equation becomes dX/dtheta = -L eta(theta) / h, so the
  // drift per period is (L/h) times the mean of eta. First-order cnoidal theory places the
  // trough so that this mean is zero: the paddle returns to the same place every period and the
  // value is at rounding level. It is measured and reported rather than assumed, and nothing
  // subtracts it, so any drift a change of theory brings would show up here and in X(t).
  // Regular: (X(t0 + 10 T) - X(t0)) / 10 from the end of the ramp t0, at rounding level since
  // the motion after the ramp is periodic with zero mean.
  double mean_drift_per_period() const { return gain_ * drift_per_period_; }

  // Forward excursion of the paddle over one period (m). For cnoidal this is the exact
  // steady-state max - min of X, (L/h) * integral over one period in theta of max(eta, 0);
  // it holds once the ramp is over, whatever offset the ramp left. For solitary it is the
  // total stroke sqrt(16 H h / 3); for irregular the significant stroke 4 sigma_X
  // (IrregularWave::significant_stroke); for regular the exact steady max - min of X
  // (paddle_extremes; S for order 1); 0 for none.
  double stroke_estimate() const { return gain_ * stroke_estimate_; }

  // Smallest and largest X on the substep grid over [0, t_end] (m), for sizing the space
  // behind and in front of the paddle; the grid misses the true extremes by ~1e-5 of the
  // stroke. Solitary: {0, X(t_end)}; irregular: sampled every Tp / 200; none: {0, 0}.
  // Regular: sampled every T / 400 until one period after the ramp (the ramp's excursions
  // differ from the steady ones), then the exact steady extremes if t_end lies beyond.
  std::pair<double, double> displacement_bounds(double t_end);

  // Fixed RK4 substep (s); 0 unless cnoidal.
  double substep() const { return dt_; }

  const CnoidalWave *cnoidal_wave() const { return cnoidal_ ? &*cnoidal_ : nullptr; }
  const SolitaryWave *solitary_wave() const { return solitary_ ? &*solitary_ : nullptr; }
  const IrregularWave *irregular_wave() const { return irregular_ ? &*irregular_ : nullptr; }
  const RegularWave *regular_wave() const { return regular_ ? &*regular_ : nullptr; }

 private:
  double theory_position(double t);
  double ramp(double t) const;
  double rhs(double t, double X) const;
  double rk4_step(double t0, double X0, double dt) const;
  void extend_to(std::size_t n);
  void set_up_regular(const RegularWave &wave, double ramp_periods);
  std::pair<double, double> regular_bounds(double t_end) const;

  WaveTheory theory_ = WaveTheory::kNone;
  std::optional<CnoidalWave> cnoidal_;
  std::optional<SolitaryWave> solitary_;
  std::optional<IrregularWave> irregular_;
  std::optional<RegularWave> regular_;
  double ramp_time_ = 0.0;
  double dt_ = 0.0;
  double drift_per_period_ = 0.0;
  double stroke_estimate_ = 0.0;
  double gain_ = 1.0;
  std::vector<double> nodes_;  // X(n dt) for n = 0 .. size() - 1
};

}  // namespace mpsflume
