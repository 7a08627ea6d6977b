#pragma once
// Solitary wave and the piston motion that generates it (Goring 1978).
//
//   eta(x, t) = H sech^2((k/h) (x - c t + lambda)),  k = sqrt(3 H / (4 h)),  c = sqrt(g (h + H))
//   X(t)      = (H/k) [tanh chi + tanh(k lambda / h)],  chi = (k/h) (c t - X(t) - lambda)
//
// X(t) is the exact solution of dX/dt = c eta(X, t) / (h + eta(X, t)) with X(0) = 0, so the
// paddle displaces exactly the volume of the wave it is meant to produce.

#include <string>

namespace mpsflume {

struct SolitaryWave {
  double H = 0.0;       // wave height (m)
  double h = 0.0;       // still-water depth at the paddle (m)
  double g = 0.0;       // gravity (m/s^2)
  double k = 0.0;       // sqrt(3 H / (4 h)), dimensionless; the profile decays like exp(-2 k x / h)
  double c = 0.0;       // celerity sqrt(g (h + H)) (m/s)
  double lambda = 0.0;  // distance of the crest behind the paddle at t = 0 (m); crest at c t - lambda
};

// Throws std::invalid_argument naming the quantity when H, h or g is not positive and finite.
SolitaryWave make_solitary_wave(double H, double h, double g);

// Free-surface elevation above still water (m).
double eta(const SolitaryWave &w, double x, double t);

// Paddle displacement from its rest position (m); 0 for t <= 0.
double paddle_position(const SolitaryWave &w, double t);
// dX/dt = c eta / (h + eta) evaluated at the paddle (m/s); 0 for t < 0.
double paddle_velocity(const SolitaryWave &w, double t);

// Ideal total stroke 2 H / k = sqrt(16 H h / 3) (m). The generated motion covers all but
// 0.2 % of it (0.1 % of the ideal motion is cut off before t = 0 and after duration()).
double stroke(const SolitaryWave &w);
// Time after which the remaining motion is below 0.1 % of the stroke (s).
double duration(const SolitaryWave &w);

// Empty, or a sentence for the caller to print when H/h exceeds the 0.78 breaking limit.
std::string validity_warning(const SolitaryWave &w);

}  // namespace mpsflume
