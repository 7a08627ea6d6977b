#include "boundary/surface_gauges.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mpsflume {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// A runaway particle far above the flume would make the y bins of a window huge; the
// domain box stops particles long before this.
constexpr std::int64_t kMaxBins = 50000000;

// The gauges sorted by x, so that each particle visits only the windows around it (windows of
// gauges closer than twice their half-width overlap, so a particle may belong to several).
class GaugeWindows {
 public:
  GaugeWindows(const std::vector<double> &gauge_x, double half_width) : x_(gauge_x), half_(half_width) {
    order_.resize(x_.size());
    for (std::size_t g = 0; g < order_.size(); ++g) order_[g] = g;
    std::sort(order_.begin(), order_.end(), [&](std::size_t a, std::size_t b) { return x_[a] < x_[b]; });
    sorted_.resize(x_.size());
    for (std::size_t k = 0; k < order_.size(); ++k) sorted_[k] = x_[order_[k]];
  }
  // visit(g) for every gauge g with |x - gauge_x[g]| < half_width.
  template <class Visit>
  void for_each(double x, Visit &&visit) const {
    for (auto it = std::upper_bound(sorted_.begin(), sorted_.end(), x - half_); it != sorted_.end() && *it < x + half_;
         ++it) {
      const std::size_t g = order_[it - sorted_.begin()];
      if (std::abs(x - x_[g]) < half_) visit(g);
    }
  }

 private:
  const std::vector<double> &x_;
  double half_;
  std::vector<std::size_t> order_;
  std::vector<double> sorted_;
};
}  // namespace

namespace {
// The cubic B-spline of radius s (knot spacing h = s/2), of unit integral over the line. Its
// shifts by h sum to exactly 1/h, so on a lattice of spacing d0 = h / m (s = 2 m d0) the
// particles' weights d0 sum_i K(x - x_i) are exactly 1 wherever the window sits: a lattice
// reads its own level to round-off.
double window_1d(double r, double s) {
  const double h = 0.5 * s, q = std::abs(r) / h;
  if (q >= 2) return 0.0;
  if (q >= 1) {
    const double a = 2 - q;
    return a * a * a / (6 * h);
  }
  return (2.0 / 3.0 - q * q + 0.5 * q * q * q) / h;
}
}  // namespace

PetscErrorCode measure_water_level(MPI_Comm comm, const Particles &p, const std::vector<double> &gauge_x,
                                   const std::vector<double> &floor_y, double d0, double radius,
                                   std::vector<double> &level, std::vector<double> *column) {
  PetscFunctionBeginUser;
  const std::size_t ng = gauge_x.size();
  PetscCheck(floor_y.size() == ng, comm, PETSC_ERR_ARG_SIZ, "Water level: %zu gauges but %zu floor heights", ng,
             floor_y.size());
  PetscCheck(radius >= d0, comm, PETSC_ERR_ARG_OUTOFRANGE, "Water level: window radius %g m below d0 = %g m", radius,
             d0);
  level.assign(ng, kNaN);
  if (ng == 0) PetscFunctionReturn(0);
  const double dy = d0 / 8;  // samples: a crossing is interpolated to well under d0 / 100
  const GaugeWindows windows(gauge_x, radius);
  const auto for_each_window = [&](std::size_t i, auto &&visit) {
    if (!is_fluid(p.kind[i])) return;
    windows.for_each(p.x[i], [&](std::size_t g) {
      // Fluid below the floor (through a wall) is not water at the gauge.
      if (p.y[i] >= floor_y[g]) visit(g);
    });
  };

  // The highest fluid particle of each window bounds its samples.
  std::vector<double> top(ng, -kInf);
  for (std::size_t i = 0; i < p.n_owned; ++i)
    for_each_window(i, [&](std::size_t g) { top[g] = std::max(top[g], p.y[i]); });
  PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, top.data(), static_cast<int>(ng), MPI_DOUBLE, MPI_MAX, comm));
  std::vector<std::int64_t> first(ng + 1, 0);
  for (std::size_t g = 0; g < ng; ++g) {
    std::int64_t n = 0;
    if (std::isfinite(top[g])) n = static_cast<std::int64_t>(std::ceil((top[g] + radius - floor_y[g]) / dy)) + 2;
    first[g + 1] = first[g] + n;
  }
  const std::int64_t total = first[ng];
  PetscCheck(
      total <= kMaxBins, comm, PETSC_ERR_ARG_OUTOFRANGE,
      "Surface gauges: the fluid in the gauge windows spans %lld samples of d0/8 in height; a particle has run away",
      (long long)total);
  if (total == 0) PetscFunctionReturn(0);

  std::vector<double> phi(total, 0.0);
  const double cell = d0 * d0;
  for (std::size_t i = 0; i < p.n_owned; ++i)
    for_each_window(i, [&](std::size_t g) {
      const double wx = cell * window_1d(p.x[i] - gauge_x[g], radius);
      const std::int64_t n = first[g + 1] - first[g];
      const double y0 = floor_y[g];
      // The particle and its mirror image in the floor, over the samples each reaches.
      for (const double yc : {p.y[i], 2 * y0 - p.y[i]}) {
        const auto lo = std::max<std::int64_t>(0, static_cast<std::int64_t>(std::ceil((yc - radius - y0) / dy)));
        const auto hi = std::min<std::int64_t>(n - 1, static_cast<std::int64_t>(std::floor((yc + radius - y0) / dy)));
        for (std::int64_t k = lo; k <= hi; ++k) phi[first[g] + k] += wx * window_1d(yc - (y0 + k * dy), radius);
      }
    });
  PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, phi.data(), static_cast<int>(total), MPI_DOUBLE, MPI_SUM, comm));

  for (std::size_t g = 0; g < ng; ++g) {
    const double *f = phi.data() + first[g];
    const std::int64_t n = first[g + 1] - first[g];
    if (n == 0 || f[0] < 0.5) continue;
    double crossing = kNaN;
    for (std::int64_t k = 0; k + 1 < n; ++k) {
      if (f[k] >= 0.5 && f[k + 1] < 0.5) {
        crossing = floor_y[g] + (k + (f[k] - 0.5) / (f[k] - f[k + 1])) * dy;
      } else if (f[k] < 0.5 && f[k + 1] >= 0.5 && floor_y[g] + (k + 1) * dy - crossing > d0) {
        break;  // water again, but above a dip wider than d0: splash
      }
    }
    level[g] = crossing;
  }
  if (!column) PetscFunctionReturn(0);
  column->assign(ng, 0.0);
  for (std::size_t i = 0; i < p.n_owned; ++i)
    for_each_window(i, [&](std::size_t g) {
      if (std::isfinite(level[g]) && p.y[i] < level[g] + d0)
        (*column)[g] += cell * window_1d(p.x[i] - gauge_x[g], radius);
    });
  PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, column->data(), static_cast<int>(ng), MPI_DOUBLE, MPI_SUM, comm));
  for (std::size_t g = 0; g < ng; ++g) (*column)[g] = std::isfinite(level[g]) ? floor_y[g] + (*column)[g] : kNaN;
  PetscFunctionReturn(0);
}

PetscErrorCode measure_surface_elevation(MPI_Comm comm, const Particles &p, const std::vector<double> &gauge_x,
                                         double d0, std::vector<double> &eta_y, const FlumeLayout *layout) {
  PetscFunctionBeginUser;
  const std::size_t ng = gauge_x.size();
  eta_y.assign(ng, kNaN);
  if (ng == 0) PetscFunctionReturn(0);
  const GaugeWindows windows(gauge_x, d0);
  const auto for_each_window = [&](std::size_t i, auto &&visit) {
    if (is_fluid(p.kind[i])) windows.for_each(p.x[i], visit);
  };

  // Window extent: [lowest y, -highest y] per gauge, so that one MIN reduces both.
  std::vector<double> extent(2 * ng, kInf);
  for (std::size_t i = 0; i < p.n_owned; ++i)
    for_each_window(i, [&](std::size_t g) {
      extent[2 * g] = std::min(extent[2 * g], p.y[i]);
      extent[2 * g + 1] = std::min(extent[2 * g + 1], -p.y[i]);
    });
  PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, extent.data(), static_cast<int>(2 * ng), MPI_DOUBLE, MPI_MIN, comm));

  std::vector<std::int64_t> first(ng + 1, 0);
  for (std::size_t g = 0; g < ng; ++g) {
    std::int64_t nb = 0;
    if (std::isfinite(extent[2 * g]))
      nb = static_cast<std::int64_t>(std::floor((-extent[2 * g + 1] - extent[2 * g]) / d0)) + 1;
    first[g + 1] = first[g] + nb;
  }
  const std::int64_t total = first[ng];
  PetscCheck(total <= kMaxBins, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "Surface gauges: the fluid in the gauge windows spans %lld bins of d0 in height; a particle has run away",
             (long long)total);
  if (total == 0) PetscFunctionReturn(0);

  // Per bin [lowest y, -highest y]; empty bins stay at +inf.
  std::vector<double> bins(2 * total, kInf);
  const auto bin_of = [&](std::size_t g, double y) {
    const std::int64_t nb = first[g + 1] - first[g];
    const auto b = static_cast<std::int64_t>(std::floor((y - extent[2 * g]) / d0));
    return first[g] + std::clamp<std::int64_t>(b, 0, nb - 1);
  };
  for (std::size_t i = 0; i < p.n_owned; ++i)
    for_each_window(i, [&](std::size_t g) {
      const std::int64_t b = bin_of(g, p.y[i]);
      bins[2 * b] = std::min(bins[2 * b], p.y[i]);
      bins[2 * b + 1] = std::min(bins[2 * b + 1], -p.y[i]);
    });
  PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, bins.data(), static_cast<int>(2 * total), MPI_DOUBLE, MPI_MIN, comm));

  for (std::size_t g = 0; g < ng; ++g) {
    if (first[g + 1] == first[g]) continue;
    const double lowest = extent[2 * g];
    if (layout) {
      const double allowance = 2 * d0 + layout->slope * d0;
      if (lowest - layout->bed_y(gauge_x[g]) > allowance) continue;
    }
    double top = -kInf;
    for (std::int64_t b = first[g]; b < first[g + 1]; ++b) {
      if (!std::isfinite(bins[2 * b])) continue;
      if (top > -kInf && bins[2 * b] - top > 2 * d0) break;
      top = -bins[2 * b + 1];
    }
    eta_y[g] = top + 0.5 * d0;
  }
  PetscFunctionReturn(0);
}

PetscErrorCode measure_shoreline(MPI_Comm comm, const Particles &p, const FlumeLayout &layout, double d0,
                                 int body_layers, Shoreline *shoreline) {
  PetscFunctionBeginUser;
  *shoreline = {kNaN, kNaN, kNaN, kNaN};
  PetscCheck(body_layers >= 1, comm, PETSC_ERR_ARG_OUTOFRANGE, "Shoreline: body_layers %d < 1", body_layers);
  const double x0 = layout.x_toe;
  const auto nb = static_cast<std::int64_t>(std::ceil((layout.x_end - x0) / d0));
  if (nb <= 0) PetscFunctionReturn(0);
  // -1 where the particle is not in the near-bed band of the slope. The band reaches the
  // top of a body `body_layers` deep with a particle of jitter to spare.
  const double band_top = std::max(2.0, body_layers + 1.0) * d0;
  const auto bin_of = [&](std::size_t i) -> std::int64_t {
    if (!is_fluid(p.kind[i])) return -1;
    const double x = p.x[i];
    if (x < x0) return -1;
    const auto b = static_cast<std::int64_t>(std::floor((x - x0) / d0));
    if (b >= nb) return -1;
    const double above = p.y[i] - layout.bed_y(x);
    return above >= -0.5 * d0 && above <= band_top ? b : -1;
  };
  // The film keeps the original band (2 d0), so its reading is what runup.csv's shoreline
  // has always been.
  const auto in_film_band = [&](std::size_t i) { return p.y[i] - layout.bed_y(p.x[i]) <= 2 * d0; };

  // Per bin: the highest y of the film band, the highest y of the band, the particle count.
  std::vector<double> top(2 * nb, -kInf);
  std::vector<std::int64_t> count(nb, 0);
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    const std::int64_t b = bin_of(i);
    if (b < 0) continue;
    if (in_film_band(i)) top[2 * b] = std::max(top[2 * b], p.y[i]);
    top[2 * b + 1] = std::max(top[2 * b + 1], p.y[i]);
    ++count[b];
  }
  PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, top.data(), static_cast<int>(2 * nb), MPI_DOUBLE, MPI_MAX, comm));
  PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, count.data(), static_cast<int>(nb), MPI_INT64_T, MPI_SUM, comm));

  // Walking up the slope from the toe bin (wet below still water at any drawdown, which the
  // still-water shoreline bin is not during rundown), a walk ends at its first run of more
  // than 2 bins that do not count; it starts as if the flat bottom before the toe were wet.
  const auto walk = [&](auto &&counts) {
    std::int64_t last = -1, gap = 0;
    for (std::int64_t b = 0; b < nb; ++b) {
      if (counts(b)) {
        last = b;
        gap = 0;
      } else if (++gap > 2) {
        break;
      }
    }
    return last;
  };
  const std::int64_t film = walk([&](std::int64_t b) { return top[2 * b] > -kInf; });
  const std::int64_t body = walk([&](std::int64_t b) { return count[b] >= body_layers; });

  // Each maximum is one particle's y exactly, so its owner finds it by equality; ties
  // between ranks resolve to the larger x, the same on every rank.
  double x_tip[2] = {-kInf, -kInf};
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    const std::int64_t b = bin_of(i);
    if (b < 0) continue;
    if (b == film && in_film_band(i) && p.y[i] == top[2 * film]) x_tip[0] = std::max(x_tip[0], p.x[i]);
    if (b == body && p.y[i] == top[2 * body + 1]) x_tip[1] = std::max(x_tip[1], p.x[i]);
  }
  PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, x_tip, 2, MPI_DOUBLE, MPI_MAX, comm));
  if (film >= 0) {
    shoreline->film_x = x_tip[0];
    shoreline->film_y = top[2 * film];
  }
  if (body >= 0) {
    shoreline->body_x = x_tip[1];
    shoreline->body_y = top[2 * body + 1] + 0.5 * d0;
  }
  PetscFunctionReturn(0);
}

PetscErrorCode measure_runup(MPI_Comm comm, const Particles &p, const FlumeLayout &layout, double d0,
                             double *shoreline_x, double *shoreline_y) {
  PetscFunctionBeginUser;
  Shoreline s;
  PetscCall(measure_shoreline(comm, p, layout, d0, 1, &s));
  *shoreline_x = s.film_x;
  *shoreline_y = s.film_y;
  PetscFunctionReturn(0);
}

}  // namespace mpsflume
