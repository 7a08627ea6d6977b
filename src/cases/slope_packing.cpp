#include "cases/slope_packing.hpp"

#include <algorithm>
#include <cmath>

#include "core/mps_weight.hpp"

namespace mpsflume {

namespace {

// Cell lists over the nodes near the moved ones, rebuilt each iteration (the nodes move by
// at most 0.05 d0 a pass, but rebuilding keeps the search exact and costs little at set-up).
struct Cells {
  double x0 = 0, y0 = 0, size = 1;
  std::int64_t nx = 0, ny = 0;
  std::vector<std::int64_t> start;
  std::vector<std::size_t> node;

  void build(const std::vector<double> &x, const std::vector<double> &y, const std::vector<std::size_t> &active,
             double xmin, double ymin, double xmax, double ymax, double h) {
    x0 = xmin;
    y0 = ymin;
    size = h;
    nx = static_cast<std::int64_t>(std::floor((xmax - xmin) / h)) + 1;
    ny = static_cast<std::int64_t>(std::floor((ymax - ymin) / h)) + 1;
    start.assign(static_cast<std::size_t>(nx * ny + 1), 0);
    for (std::size_t a : active) ++start[static_cast<std::size_t>(cell(x[a], y[a])) + 1];
    for (std::size_t c = 1; c < start.size(); ++c) start[c] += start[c - 1];
    node.assign(active.size(), 0);
    std::vector<std::int64_t> fill(start.begin(), start.end() - 1);
    for (std::size_t a : active) node[static_cast<std::size_t>(fill[static_cast<std::size_t>(cell(x[a], y[a]))]++)] = a;
  }
  std::int64_t clamp(std::int64_t v, std::int64_t n) const { return std::min(std::max(v, std::int64_t{0}), n - 1); }
  std::int64_t cell(double px, double py) const {
    const std::int64_t i = clamp(static_cast<std::int64_t>(std::floor((px - x0) / size)), nx);
    const std::int64_t j = clamp(static_cast<std::int64_t>(std::floor((py - y0) / size)), ny);
    return j * nx + i;
  }
  // Calls f(j) for every node in the 3x3 cells around (px, py).
  template <class F>
  void around(double px, double py, F &&f) const {
    const std::int64_t c = cell(px, py), ci = c % nx, cj = c / nx;
    for (std::int64_t dj = -1; dj <= 1; ++dj)
      for (std::int64_t di = -1; di <= 1; ++di) {
        const std::int64_t i = ci + di, j = cj + dj;
        if (i < 0 || j < 0 || i >= nx || j >= ny) continue;
        const std::size_t k = static_cast<std::size_t>(j * nx + i);
        for (std::int64_t q = start[k]; q < start[k + 1]; ++q) f(node[static_cast<std::size_t>(q)]);
      }
  }
};

}  // namespace

PackingResult relax_to_reference_density(std::vector<double> &x, std::vector<double> &y,
                                         const std::vector<char> &movable, const std::vector<double> &reference,
                                         double d0, double re, double n0, int max_iterations, double tolerance) {
  PackingResult result;
  const std::size_t n = x.size();
  // The region that matters: the moved and counted nodes, and their neighbours within re.
  double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;
  for (std::size_t i = 0; i < n; ++i)
    if (movable[i] || reference[i] > 0.0) {
      xmin = std::min(xmin, x[i]);
      xmax = std::max(xmax, x[i]);
      ymin = std::min(ymin, y[i]);
      ymax = std::max(ymax, y[i]);
    }
  if (xmin > xmax) return result;
  xmin -= 2 * re;
  ymin -= 2 * re;
  xmax += 2 * re;
  ymax += 2 * re;
  std::vector<std::size_t> active;
  for (std::size_t i = 0; i < n; ++i)
    if (x[i] >= xmin && x[i] <= xmax && y[i] >= ymin && y[i] <= ymax) active.push_back(i);

  const double re2 = re * re, cap = 0.05 * d0;
  // Step of the descent: d0^2 / n0 scales the gradient (units 1/m) to a length; the factor
  // was chosen so the iteration is stable on a square lattice's Hessian (about 44/d0^2 n0).
  const double step = 0.05 * d0 * d0 / n0;
  std::vector<double> dev(n, 0.0), dx(n, 0.0), dy(n, 0.0);
  Cells cells;
  const auto number_density = [&](std::size_t i) {
    double s = 0;
    cells.around(x[i], y[i], [&](std::size_t j) {
      const double rx = x[j] - x[i], ry = y[j] - y[i];
      s += weight_r2(rx * rx + ry * ry, re);
    });
    return s;
  };
  for (int it = 0;; ++it) {
    cells.build(x, y, active, xmin, ymin, xmax, ymax, re);
    double worst = 0;
    for (std::size_t i : active)
      if (reference[i] > 0.0) {
        dev[i] = number_density(i) - reference[i];
        worst = std::max(worst, std::fabs(dev[i]) / n0);
      }
    if (it == 0) result.deviation_before = worst;
    result.deviation_after = worst;
    result.iterations = it;
    if (worst < tolerance || it == max_iterations) break;
    // Jacobi: every move from the same positions, so the order of the nodes cannot matter.
    for (std::size_t i : active) {
      if (!movable[i]) continue;
      double gx = 0, gy = 0;
      const double own = dev[i];
      cells.around(x[i], y[i], [&](std::size_t j) {
        const double rx = x[i] - x[j], ry = y[i] - y[j], r2 = rx * rx + ry * ry;
        if (r2 <= 0.0 || r2 >= re2) return;
        const double r = std::sqrt(r2);
        const double coef = (own + dev[j]) * (-re / r2) / r;  // w'(r) e_ij
        gx += coef * rx;
        gy += coef * ry;
      });
      double mx = -step * gx, my = -step * gy;
      const double m = std::hypot(mx, my);
      if (m > cap) {
        mx *= cap / m;
        my *= cap / m;
      }
      dx[i] = mx;
      dy[i] = my;
    }
    for (std::size_t i : active)
      if (movable[i]) {
        x[i] += dx[i];
        y[i] += dy[i];
      }
  }
  return result;
}

}  // namespace mpsflume
