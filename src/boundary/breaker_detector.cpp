#include "boundary/breaker_detector.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mpsflume {

namespace {
constexpr unsigned char kEmpty = 0, kWater = 1;
}

void BreakerDetector::setup(const FlumeLayout &layout, double y_top, double cell, std::int64_t min_cells, double window,
                            std::int64_t pocket_probes) {
  layout_ = layout;
  pocket_probes_ = pocket_probes;
  window_ = window;
  h_ = cell;
  min_cells_ = min_cells;
  const double y_low = std::min(0.0, layout.impermeable_y(layout.x_end));
  // Cell edges on multiples of the cell side, so cells hold whole lattice nodes.
  x0_ = h_ * std::floor(layout.x_bed_left / h_);
  y0_ = h_ * std::floor(y_low / h_) - h_;
  nx_ = static_cast<int>(std::ceil((layout.x_end - x0_) / h_)) + 1;
  ny_ = static_cast<int>(std::ceil((y_top - y0_) / h_)) + 1;
  const std::size_t n = static_cast<std::size_t>(nx_) * ny_;
  solid_.assign(n, 0);
  local_.assign(n, 0);
  occupied_.assign(n, 0);
  water_label_.assign(n, -1);
  air_label_.assign(n, -1);
  stack_.reserve(n);
  // Half a particle above the bed surface counts as bed: the first particles sit d0/2
  // above it, so a cell cut by the bed may be empty under thin swash without being air.
  for (int j = 0; j < ny_; ++j)
    for (int i = 0; i < nx_; ++i) {
      const double xc = x0_ + (i + 0.5) * h_, yc = y0_ + (j + 0.5) * h_;
      solid_[static_cast<std::size_t>(j) * nx_ + i] = xc >= layout.x_end || yc < layout.bed_y(xc) + 0.5 * layout.d0;
    }
  events_ = BreakerEvents{};
}

PetscErrorCode BreakerDetector::observe(MPI_Comm comm, const Particles &p, double t, double paddle_x,
                                        BreakerObservation *obs) {
  PetscFunctionBeginUser;
  // Columns up to one cell in front of the paddle face hold piston particles and water
  // side by side; their empty cells are the piston, not air.
  const int paddle_column = static_cast<int>(std::floor((paddle_x + h_ - x0_) / h_));
  for (int j = 0; j < ny_; ++j)
    for (int i = 0; i < nx_; ++i) {
      const std::size_t c = static_cast<std::size_t>(j) * nx_ + i;
      solid_[c] = (solid_[c] & 1) | (i <= paddle_column ? 2 : 0);
    }
  const auto cell_of = [&](double x, double y) -> long {
    const long i = static_cast<long>(std::floor((x - x0_) / h_)), j = static_cast<long>(std::floor((y - y0_) / h_));
    if (i < 0 || j < 0 || i >= nx_ || j >= ny_) return -1;
    return j * static_cast<long>(nx_) + i;
  };
  std::fill(local_.begin(), local_.end(), kEmpty);
  for (std::size_t k = 0; k < p.n_owned; ++k) {
    if (p.kind[k] != kFluid) continue;
    const long c = cell_of(p.x[k], p.y[k]);
    if (c >= 0 && !solid_[c]) local_[c] = kWater;
  }
  PetscCallMPI(MPI_Allreduce(local_.data(), occupied_.data(), static_cast<int>(occupied_.size()), MPI_UNSIGNED_CHAR,
                             MPI_MAX, comm));

  const std::size_t n = occupied_.size();
  const auto idx = [this](int i, int j) { return static_cast<std::size_t>(j) * nx_ + i; };

  // Water components (8-connected); the largest is the body.
  std::fill(water_label_.begin(), water_label_.end(), -1);
  std::vector<std::int64_t> water_size;
  for (std::size_t s = 0; s < n; ++s) {
    if (occupied_[s] != kWater || water_label_[s] >= 0) continue;
    const int label = static_cast<int>(water_size.size());
    std::int64_t size = 0;
    stack_.clear();
    stack_.push_back(static_cast<int>(s));
    water_label_[s] = label;
    while (!stack_.empty()) {
      const int c = stack_.back();
      stack_.pop_back();
      ++size;
      const int ci = c % nx_, cj = c / nx_;
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di) {
          const int ni = ci + di, nj = cj + dj;
          if (ni < 0 || nj < 0 || ni >= nx_ || nj >= ny_) continue;
          const std::size_t q = idx(ni, nj);
          if (occupied_[q] == kWater && water_label_[q] < 0) {
            water_label_[q] = label;
            stack_.push_back(static_cast<int>(q));
          }
        }
    }
    water_size.push_back(size);
  }
  const int body = water_size.empty()
                       ? -1
                       : static_cast<int>(std::max_element(water_size.begin(), water_size.end()) - water_size.begin());
  const auto is_body = [&](std::size_t c) { return body >= 0 && water_label_[c] == body; };

  // Air components (4-connected: air does not leak through a diagonal pair of particles).
  std::fill(air_label_.begin(), air_label_.end(), -1);
  std::vector<std::int64_t> air_size;
  std::vector<char> air_open;
  std::vector<int> air_max_i;
  std::vector<double> air_sum_y;
  for (std::size_t s = 0; s < n; ++s) {
    if (occupied_[s] != kEmpty || solid_[s] || air_label_[s] >= 0) continue;
    const int label = static_cast<int>(air_size.size());
    std::int64_t size = 0;
    bool open = false;
    int max_i = 0;
    double sum_y = 0.0;
    stack_.clear();
    stack_.push_back(static_cast<int>(s));
    air_label_[s] = label;
    while (!stack_.empty()) {
      const int c = stack_.back();
      stack_.pop_back();
      ++size;
      const int ci = c % nx_, cj = c / nx_;
      max_i = std::max(max_i, ci);
      sum_y += y0_ + (cj + 0.5) * h_;
      if (ci == 0 || ci == nx_ - 1 || cj == ny_ - 1) open = true;
      const int ni[4] = {ci - 1, ci + 1, ci, ci}, nj[4] = {cj, cj, cj - 1, cj + 1};
      for (int k = 0; k < 4; ++k) {
        if (ni[k] < 0 || nj[k] < 0 || ni[k] >= nx_ || nj[k] >= ny_) continue;
        const std::size_t q = idx(ni[k], nj[k]);
        if (occupied_[q] == kEmpty && !solid_[q] && air_label_[q] < 0) {
          air_label_[q] = label;
          stack_.push_back(static_cast<int>(q));
        }
      }
    }
    air_size.push_back(size);
    air_open.push_back(open);
    air_max_i.push_back(max_i);
    air_sum_y.push_back(sum_y);
  }

  BreakerObservation o;
  o.time = t;
  o.tip_x = o.tip_y = std::numeric_limits<double>::quiet_NaN();
  o.pocket_front_x = o.pocket_y = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t c = 0; c < n; ++c) o.body_cells += is_body(c);

  // Covered air, column by column: open air with the body above and body or bed below.
  int tip_i = -1, tip_j = -1;
  for (int i = 0; i < nx_; ++i) {
    int top_body = -1;
    for (int j = ny_ - 1; j >= 0; --j)
      if (is_body(idx(i, j))) {
        top_body = j;
        break;
      }
    if (top_body < 0) continue;
    bool support = false;
    for (int j = 0; j < top_body; ++j) {
      const std::size_t c = idx(i, j);
      if (solid_[c] || is_body(c)) {
        support = true;
        continue;
      }
      if (!support || occupied_[c] != kEmpty || !air_open[air_label_[c]]) continue;
      ++o.covered_air_cells;
      if (i >= tip_i) {
        tip_i = i;
        tip_j = j;
      }
    }
  }
  if (tip_i >= 0) {
    int j = tip_j + 1;
    while (j < ny_ && !is_body(idx(tip_i, j))) ++j;
    o.tip_x = x0_ + (tip_i + 0.5) * h_;
    o.tip_y = y0_ + (j + 0.5) * h_;
  }

  // The largest enclosed pocket.
  for (std::size_t a = 0; a < air_size.size(); ++a) {
    if (air_open[a] || air_size[a] <= o.pocket_cells) continue;
    o.pocket_cells = air_size[a];
    o.pocket_front_x = x0_ + (air_max_i[a] + 1.0) * h_;
    o.pocket_y = air_sum_y[a] / static_cast<double>(air_size[a]);
  }

  // Splash: fluid particles in water cells outside the body.
  std::int64_t splash_local = 0;
  for (std::size_t k = 0; k < p.n_owned; ++k) {
    if (p.kind[k] != kFluid) continue;
    const long c = cell_of(p.x[k], p.y[k]);
    if (c >= 0 && !solid_[c] && !is_body(static_cast<std::size_t>(c))) ++splash_local;
  }
  PetscCallMPI(MPI_Allreduce(&splash_local, &o.splash_particles, 1, MPI_INT64_T, MPI_SUM, comm));

  // A jet is a candidate until its touchdown is seen within the window, shoreward of the
  // point it left; a candidate that lapses makes way for the next overhang.
  if (!events_.touchdown) {
    if (events_.jet && t > events_.jet_time + window_) events_.jet = false;
    if (!events_.jet && o.covered_air_cells >= min_cells_) {
      events_.jet = true;
      events_.pocket_run = 0;
      events_.jet_time = t;
      events_.jet_x = o.tip_x;
      events_.jet_y = o.tip_y;
      if (events_.overhang_time.size() < BreakerEvents::kMaxOverhangs) {
        events_.overhang_time.push_back(t);
        events_.overhang_x.push_back(o.tip_x);
        events_.overhang_y.push_back(o.tip_y);
      }
      if (!events_.first_jet) {
        events_.first_jet = true;
        events_.first_jet_time = t;
        events_.first_jet_x = o.tip_x;
        events_.first_jet_y = o.tip_y;
      }
    } else if (events_.jet) {
      const bool in_place = o.pocket_cells >= 1 && o.pocket_front_x >= events_.jet_x - 5 * h_;
      events_.pocket_run = in_place ? events_.pocket_run + 1 : 0;
      const bool closed =
          in_place && (o.pocket_cells >= min_cells_ || (pocket_probes_ > 0 && events_.pocket_run >= pocket_probes_));
      if (closed) {
        events_.touchdown = true;
        events_.touchdown_time = t;
        events_.touchdown_x = o.pocket_front_x;
        events_.touchdown_y = o.pocket_y;
      }
    }
  }
  if (o.splash_particles > events_.max_splash_particles) {
    events_.max_splash_particles = o.splash_particles;
    events_.max_splash_time = t;
  }
  if (obs) *obs = o;
  PetscFunctionReturn(0);
}

}  // namespace mpsflume
