#include "solver/ppe_source.hpp"

#include <cmath>

namespace mpsflume {

PpeSourceNeeds ppe_source_needs(PpeSource form) {
  PpeSourceNeeds needs;
  needs.n_start = form == PpeSource::kMixed || form == PpeSource::kHsEcs;
  needs.divergence = form == PpeSource::kMixed;
  needs.rate_star = form == PpeSource::kHs || form == PpeSource::kHsEcs;
  needs.rate_start = form == PpeSource::kHsEcs;
  return needs;
}

void compute_source_standard(std::size_t n_owned, const MpsConstants &c, const PpeSourceInputs &in, double *b) {
  const double source_scale = in.relaxation * in.density / (in.dt * in.dt) / c.n0_density;
  for (std::size_t i = 0; i < n_owned; ++i) b[i] = source_scale * (in.n_star[i] - c.n0_density);
}

void compute_source_mixed(std::size_t n_owned, const MpsConstants &c, const PpeSourceInputs &in, double *b) {
  const double source_scale = in.relaxation * in.density / (in.dt * in.dt) / c.n0_density;
  for (std::size_t i = 0; i < n_owned; ++i)
    b[i] = -in.density / in.dt * in.divergence[i] + source_scale * (in.n_start[i] - c.n0_density);
}

void compute_source_hs(std::size_t n_owned, const MpsConstants &c, const PpeSourceInputs &in, double *b) {
  const double rate_scale = in.density / (c.n0_density * in.dt);
  for (std::size_t i = 0; i < n_owned; ++i) b[i] = rate_scale * in.rate_star[i];
}

void compute_source_hs_ecs(std::size_t n_owned, const MpsConstants &c, const PpeSourceInputs &in, double *b) {
  const double n0 = c.n0_density;
  const double rate_scale = in.density / (n0 * in.dt);
  const double deviation_scale = in.density / (n0 * in.dt * in.dt);
  for (std::size_t i = 0; i < n_owned; ++i) {
    const double deviation = in.n_start[i] - n0;                  // n^k - n0
    const double alpha = std::abs(deviation) / n0;                // relative density error now
    const double beta = std::abs(in.dt * in.rate_start[i]) / n0;  // relative change over one step
    b[i] = rate_scale * in.rate_star[i] + alpha * rate_scale * in.rate_start[i] + beta * deviation_scale * deviation;
  }
}

PpeSourceFunction ppe_source_function(PpeSource form) {
  switch (form) {
    case PpeSource::kMixed:
      return compute_source_mixed;
    case PpeSource::kHs:
      return compute_source_hs;
    case PpeSource::kHsEcs:
      return compute_source_hs_ecs;
    case PpeSource::kStandard:
      break;
  }
  return compute_source_standard;
}

}  // namespace mpsflume
