// The flume builder (geometry, closure of the walls, ids), its option reader, and the
// surface gauges and runup on synthetic particle sets.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <tuple>
#include <utility>
#include <vector>

#include "boundary/surface_gauges.hpp"
#include "cases/flume_case.hpp"
#include "mps/neighbor_grid.hpp"
#include "mps/operators.hpp"

using namespace mpsflume;

namespace {

struct Built {
  Particles p;
  CaseGeometry geometry;
  FlumeLayout layout;
  MpsParams mps;
};

// The paper's geometry at a coarser d0 so every test builds in milliseconds.
FlumeParams default_flume(double thickness = 0.0) {
  FlumeParams f;
  f.permeable_thickness = thickness;
  return f;
}

Built build(const FlumeParams &f, double d0) {
  Built b;
  b.mps.d0 = d0;
  WallParams walls;
  walls.dummy_rows = static_cast<PetscInt>(std::ceil(b.mps.re_density));
  EXPECT_EQ(build_flume_case(PETSC_COMM_SELF, f, walls, b.mps, b.p, b.geometry, b.layout), 0);
  return b;
}

// Area between the impermeable bed and still water in front of the paddle, by the
// midpoint rule on a grid much finer than d0.
double water_area(const FlumeLayout &L) {
  const int n = 200000;
  const double dx = L.x_end / n;
  double a = 0;
  for (int k = 0; k < n; ++k) a += std::max(0.0, L.depth - L.impermeable_y((k + 0.5) * dx)) * dx;
  return a;
}

std::int64_t count_kind(const Particles &p, std::int32_t kind) {
  return std::count(p.kind.begin(), p.kind.begin() + p.n_owned, kind);
}

}  // namespace

TEST(FlumeCase, counts_by_kind_are_positive_and_match_the_layout) {
  const Built b = build(default_flume(), 0.01);
  for (int k = 0; k < kNumKinds; ++k) {
    EXPECT_GT(b.layout.count[k], 0) << "kind " << k;
    EXPECT_EQ(b.layout.count[k], count_kind(b.p, k)) << "kind " << k;
  }
  EXPECT_EQ(b.layout.count_permeable, 0);
  // Automatic length: the slope rises to depth + runup allowance, on a lattice line.
  EXPECT_NEAR(b.layout.x_end, 1.0 + (0.25 + 0.15) / 0.1, 1e-9);
  EXPECT_GE(b.layout.bed_y(b.layout.x_end), 0.4 - 1e-9);
  for (std::size_t i = 0; i < b.p.n_owned; ++i)
    ASSERT_TRUE(b.geometry.box.contains(b.p.x[i], b.p.y[i])) << b.p.x[i] << " " << b.p.y[i];
  EXPECT_GE(b.geometry.box.ymax, 0.25 + 0.5);
  EXPECT_NE(b.geometry.summary.find("fluid"), std::string::npos);
  // The step cap's speed: the dam-break front over the still water, 2 sqrt(g h), h = 0.25 m
  // on the lattice; a cnoidal wave's celerity sqrt(g (h + H)) stays below it for H < 3 h.
  EXPECT_NEAR(b.geometry.reference_speed, 2.0 * std::sqrt(9.81 * 0.25), 1e-9);
}

TEST(FlumeCase, fluid_fills_the_still_water_region) {
  for (double d0 : {0.01, 0.005}) {
    const Built b = build(default_flume(), d0);
    const double expected = water_area(b.layout) / (d0 * d0);
    EXPECT_NEAR(b.layout.count[kFluid] / expected, 1.0, 0.01) << "d0 = " << d0;
  }
}

TEST(FlumeCase, no_fluid_below_the_bed_in_a_wall_row_or_behind_the_paddle) {
  for (double t : {0.0, 0.05}) {
    const Built b = build(default_flume(t), 0.01);
    const double d0 = 0.01;
    std::set<std::pair<long long, long long>> nodes;
    for (std::size_t i = 0; i < b.p.n_owned; ++i) {
      const double x = b.p.x[i], y = b.p.y[i];
      // Every particle on its own lattice node: nothing overlaps anything.
      ASSERT_TRUE(nodes.insert({std::llround(x / d0 - 0.5), std::llround(y / d0 - 0.5)}).second) << x << " " << y;
      if (!is_fluid(b.p.kind[i])) continue;
      ASSERT_GT(y - b.layout.impermeable_y(x), 0.0) << x << " " << y;
      ASSERT_GT(x, b.layout.x_paddle);
      ASSERT_LT(y, b.layout.depth);
      ASSERT_LT(x, b.layout.x_end);
    }
    // The paddle: one wavemaker-wall column touching the water, dummies behind, standing on
    // the bed and reaching the wall height.
    double top = 0;
    for (std::size_t i = 0; i < b.p.n_owned; ++i) {
      if (b.p.kind[i] == kWavemakerWall) {
        EXPECT_NEAR(b.p.x[i], -0.5 * d0, 1e-12);
        top = std::max(top, b.p.y[i]);
      }
      if (b.p.kind[i] == kWavemakerDummy) {
        EXPECT_LT(b.p.x[i], -0.5 * d0);
      }
      if (is_moving_wall(b.p.kind[i])) {
        EXPECT_GT(b.p.y[i], 0.0);
      }
    }
    EXPECT_GT(top + 0.5 * d0, b.layout.wall_top - 1e-9);
    // The bed runs under the whole back stroke.
    double bed_left = 0;
    for (std::size_t i = 0; i < b.p.n_owned; ++i)
      if (b.p.kind[i] == kWall) bed_left = std::min(bed_left, b.p.x[i]);
    EXPECT_LE(bed_left, -0.15 - 3 * d0);
  }
}

// Fluid near the bed, the paddle or the layer's base sees a full neighbourhood: the wall
// rows close the fluid with no gap, so nothing but the free surface reads as a surface.
TEST(FlumeCase, walls_are_closed_number_density_is_full_below_the_surface_band) {
  for (double t : {0.0, 0.05}) {
    Built b = build(default_flume(t), 0.01);
    const MpsConstants c = make_mps_constants(b.mps);
    NeighborGrid grid;
    NeighborList list;
    grid.build(b.p, b.geometry.box.xmin, b.geometry.box.ymin, c.re_density, list);
    compute_number_density(b.p, list, c.re_density, b.p.n);
    double min_ratio = 1e9, max_ratio = 0;
    std::size_t checked = 0;
    for (std::size_t i = 0; i < b.p.n_owned; ++i) {
      if (!is_fluid(b.p.kind[i])) continue;
      if (b.p.y[i] > b.layout.depth - c.re_density - 0.5 * b.mps.d0) continue;
      const double ratio = b.p.n[i] / c.n0_density;
      min_ratio = std::min(min_ratio, ratio);
      max_ratio = std::max(max_ratio, ratio);
      ++checked;
      EXPECT_GE(ratio, 0.9) << "x " << b.p.x[i] << " y " << b.p.y[i];
    }
    EXPECT_GT(checked, 1000u);
    // Tighter than asked: no fluid below the surface band would be flagged as surface.
    EXPECT_GE(min_ratio, b.mps.beta) << "layer " << t;
    EXPECT_LE(max_ratio, 1.0 + 1e-9) << "layer " << t;
  }
}

// -flume_bed_along_slope: the slope's wall row lies half a spacing below its line, d0 apart
// along it; where the rows meet the flat bed and the end wall no two particles come closer
// than the 0.75 d0 the builder keeps, and no fluid particle starts closer than d0/2 to the
// line, so none starts compressed (n <= n0). The fluid's lattice and the rows along the slope
// do not mesh: where a lattice row crosses the line the fluid above it starts with a hole
// below (about 0.70 n0 on this 1/10 slope, printed) and settles into it.
TEST(FlumeCase, bed_along_the_slope_lays_its_wall_row_half_a_spacing_below_the_line) {
  FlumeParams f = default_flume();
  f.bed_along_slope = true;
  const double d0 = 0.01;
  Built b = build(f, d0);
  const FlumeLayout &L = b.layout;
  const double cos_a = 1.0 / std::sqrt(1.0 + L.slope * L.slope);
  const auto above = [&](std::size_t i) { return (b.p.y[i] - L.slope * (b.p.x[i] - L.x_toe)) * cos_a; };
  const MpsConstants c = make_mps_constants(b.mps);
  // Past the seam above the toe (the relaxed band of 5 d0 and the reach of its number
  // density) the fluid lies on rows parallel to the slope.
  const double past_seam = L.x_toe + 5 * d0 + 2 * c.re_density;
  std::vector<double> along;
  std::size_t on_rows = 0;
  for (std::size_t i = 0; i < b.p.n_owned; ++i) {
    if (b.p.x[i] < L.x_toe + 3 * d0 || b.p.x[i] > L.x_end - 5 * d0) continue;
    if (is_fluid(b.p.kind[i])) {
      EXPECT_GE(above(i), 0.5 * d0 - 1e-12) << "x " << b.p.x[i] << " y " << b.p.y[i];
      if (b.p.x[i] > past_seam) {
        const double rows = above(i) / d0 - 0.5;
        EXPECT_NEAR(rows, std::round(rows), 1e-9) << "x " << b.p.x[i] << " y " << b.p.y[i];
        ++on_rows;
      }
    }
    if (b.p.kind[i] != kWall) continue;
    EXPECT_NEAR(above(i), -0.5 * d0, 1e-12) << "x " << b.p.x[i] << " y " << b.p.y[i];
    along.push_back(((b.p.x[i] - L.x_toe) + L.slope * b.p.y[i]) * cos_a);
  }
  ASSERT_GT(along.size(), 100u);
  EXPECT_GT(on_rows, 1000u);
  std::sort(along.begin(), along.end());
  for (std::size_t k = 1; k < along.size(); ++k) EXPECT_NEAR(along[k] - along[k - 1], d0, 1e-9);

  NeighborGrid grid;
  NeighborList list;
  grid.build(b.p, b.geometry.box.xmin, b.geometry.box.ymin, c.re_density, list);
  double closest = 1e9;
  for (std::size_t i = 0; i < b.p.n_owned; ++i)
    for (std::int64_t k = list.offset[i]; k < list.offset[i + 1]; ++k) {
      const std::int32_t j = list.nbr[k];
      closest = std::min(closest, std::hypot(b.p.x[j] - b.p.x[i], b.p.y[j] - b.p.y[i]));
    }
  compute_number_density(b.p, list, c.re_density, b.p.n);
  // Fluid whose neighbourhood lies under the surface (cut from the slope's rows, so up to d0
  // lower than the flat lattice's top row), at the seam and past it.
  double seam_min = 1e9, seam_max = 0, past_min = 1e9, past_max = 0;
  for (std::size_t i = 0; i < b.p.n_owned; ++i) {
    if (!is_fluid(b.p.kind[i]) || b.p.x[i] < L.x_toe - 5 * d0) continue;
    if (b.p.y[i] > L.depth - c.re_density - d0) continue;
    const double r = b.p.n[i] / c.n0_density;
    if (b.p.x[i] > past_seam) {
      past_min = std::min(past_min, r);
      past_max = std::max(past_max, r);
    } else {
      seam_min = std::min(seam_min, r);
      seam_max = std::max(seam_max, r);
    }
  }
  std::printf(
      "bed along the slope: closest pair %.3f d0; fluid at the seam from %.4f to %.4f n0, past it %.6f to %.6f\n",
      closest / d0, seam_min, seam_max, past_min, past_max);
  // Past the seam the rows are a rotated lattice: n0 to round-off.
  EXPECT_NEAR(past_min, 1.0, 1e-9);
  EXPECT_NEAR(past_max, 1.0, 1e-9);
  // Unrelaxed, the seam starts from 0.84 to 1.31 n0 and blows up in its first steps (395 m/s
  // within 1.4 ms at 1 cm); relaxed, it starts within 0.3 % of n0 here and the first 0.1 s
  // stays under 0.25 m/s. The relaxation sets number density, not spacing: pairs closer than
  // the lattice's remain (0.575 d0 here), still outside the collision distance of 0.5 d0.
  EXPECT_NEAR(seam_min, 1.0, 0.01);
  EXPECT_NEAR(seam_max, 1.0, 0.01);
  EXPECT_GT(closest, 0.5 * d0);
}

TEST(FlumeCase, bed_along_the_slope_holds_the_water_of_the_still_water_wedge) {
  // On the 1/10 and 1/5 slopes the still-water line cuts every row at one phase; the rows'
  // phase is chosen so that the count over the slope is the wedge's area in d0^2 (at phase 0
  // the 1/5 slope missed 12 of 1 000 at 1 cm). One node either way is the rounding.
  for (const double slope : {0.1, 0.2}) {
    FlumeParams f = default_flume();
    f.bed_along_slope = true;
    f.slope = slope;
    const double d0 = 0.01;
    const Built b = build(f, d0);
    const FlumeLayout &L = b.layout;
    std::int64_t over = 0;
    for (std::size_t i = 0; i < b.p.n_owned; ++i) over += is_fluid(b.p.kind[i]) && b.p.x[i] > L.x_toe;
    EXPECT_NEAR(static_cast<double>(over), L.depth * L.depth / (2 * slope * d0 * d0), 1.0) << "slope " << slope;
  }
}

TEST(FlumeCase, permeable_layer_adds_its_area_as_flagged_fluid) {
  const double d0 = 0.005, t = 0.05;
  const Built plain = build(default_flume(), d0);
  const Built layered = build(default_flume(t), d0);
  const FlumeLayout &L = layered.layout;
  // Layer area under still water: a strip of vertical thickness drop from the toe to the
  // still-water shoreline, and a triangle where its base rises through the water level.
  const double s = L.slope, drop = L.permeable_drop;
  const double area = drop * (L.x_still_shoreline() - L.permeable_start) + 0.5 * drop * drop / s;
  const double added = layered.layout.count[kFluid] - plain.layout.count[kFluid];
  EXPECT_NEAR(added * d0 * d0 / area, 1.0, 0.02);
  EXPECT_NEAR(L.count_permeable * d0 * d0 / area, 1.0, 0.02);
  std::int64_t flagged = 0;
  for (std::size_t i = 0; i < layered.p.n_owned; ++i) {
    const bool in = L.in_permeable_layer(layered.p.x[i], layered.p.y[i]);
    if (layered.p.permeable[i]) {
      ++flagged;
      EXPECT_TRUE(is_fluid(layered.p.kind[i]));
      EXPECT_TRUE(in);
    } else if (is_fluid(layered.p.kind[i])) {
      EXPECT_FALSE(in);
    }
  }
  EXPECT_EQ(flagged, L.count_permeable);
  // The bed surface is unchanged; only the impermeable rows move down.
  EXPECT_DOUBLE_EQ(L.bed_y(2.0), plain.layout.bed_y(2.0));
  EXPECT_NEAR(L.bed_y(2.0) - L.impermeable_y(2.0), t * std::sqrt(1 + s * s), 1e-12);
  EXPECT_EQ(L.impermeable_y(0.5), 0.0);
}

namespace {
// Builds the flume on 1 rank and on 3; every id is unique and carries the same node.
void expect_ids_independent_of_the_rank_count(const FlumeParams &f) {
  MpsParams mps;
  mps.d0 = 0.01;
  WallParams walls;
  walls.dummy_rows = 3;
  Particles whole;
  CaseGeometry g;
  FlumeLayout L;
  ASSERT_EQ(build_flume_case_share(PETSC_COMM_SELF, 0, 1, f, walls, mps, whole, g, L), 0);
  std::map<std::int64_t, std::tuple<double, double, int, int>> by_id;
  for (std::size_t i = 0; i < whole.n_owned; ++i)
    ASSERT_TRUE(
        by_id.emplace(whole.id[i], std::make_tuple(whole.x[i], whole.y[i], whole.kind[i], whole.permeable[i])).second);
  EXPECT_EQ(by_id.begin()->first, 0);
  EXPECT_EQ(by_id.rbegin()->first, static_cast<std::int64_t>(whole.n_owned) - 1);
  std::size_t total = 0;
  std::set<std::int64_t> seen;
  for (int r = 0; r < 3; ++r) {
    Particles part;
    CaseGeometry gr;
    FlumeLayout Lr;
    ASSERT_EQ(build_flume_case_share(PETSC_COMM_SELF, r, 3, f, walls, mps, part, gr, Lr), 0);
    EXPECT_EQ(gr.summary, g.summary);
    total += part.n_owned;
    for (std::size_t i = 0; i < part.n_owned; ++i) {
      ASSERT_TRUE(seen.insert(part.id[i]).second);
      const auto it = by_id.find(part.id[i]);
      ASSERT_NE(it, by_id.end());
      EXPECT_EQ(it->second, std::make_tuple(part.x[i], part.y[i], part.kind[i], int(part.permeable[i])));
    }
  }
  EXPECT_EQ(total, whole.n_owned);
}
}  // namespace

TEST(FlumeCase, ids_are_unique_and_independent_of_the_rank_count) {
  FlumeParams f = default_flume(0.05);
  f.permeable_start = 1.5;
  expect_ids_independent_of_the_rank_count(f);
  // The bed along the slope relaxes its seam on every rank alike: the same positions bit
  // for bit.
  FlumeParams along = default_flume();
  along.bed_along_slope = true;
  expect_ids_independent_of_the_rank_count(along);
}

TEST(FlumeCase, read_params_resolves_defaults_and_rejects_out_of_range_values) {
  MpsParams mps;
  mps.d0 = 0.005;
  {
    FlumeParams f;
    ASSERT_EQ(read_flume_params(PETSC_COMM_SELF, mps, f), 0);
    EXPECT_DOUBLE_EQ(f.permeable_start, 1.0);
    EXPECT_DOUBLE_EQ(f.permeable_grain_size, 0.005);
    EXPECT_NEAR(f.length, 5.0, 1e-12);
    EXPECT_EQ(f.crest_height, 0.0);
  }
  {
    // A crest sets the length: toe + (depth + crest) / slope + width.
    ASSERT_EQ(PetscOptionsSetValue(nullptr, "-flume_crest_height", "0.05"), 0);
    FlumeParams f;
    ASSERT_EQ(read_flume_params(PETSC_COMM_SELF, mps, f), 0);
    EXPECT_NEAR(f.length, 1.0 + 0.30 / 0.1 + 0.1, 1e-12);
    ASSERT_EQ(PetscOptionsClearValue(nullptr, "-flume_crest_height"), 0);
  }
  {
    ASSERT_EQ(PetscOptionsSetValue(nullptr, "-flume_flat_length", "2.0"), 0);
    FlumeParams f;
    ASSERT_EQ(read_flume_params(PETSC_COMM_SELF, mps, f), 0);
    EXPECT_DOUBLE_EQ(f.permeable_start, 2.0);  // follows the toe
    ASSERT_EQ(PetscOptionsClearValue(nullptr, "-flume_flat_length"), 0);
  }
  const char *bad[][2] = {{"-permeable_thickness", "0.3"},  // thicker than the water
                          {"-flume_length", "3.0"},         // slope ends under still water
                          {"-flume_slope", "0"},
                          {"-flume_depth", "0.001"},
                          {"-permeable_cd", "-1"},
                          {"-permeable_alpha", "7"},
                          {"-flume_crest_height", "0.2"},  // above the slope's top (runup_height 0.15)
                          {"-flume_crest_height", "-0.05"},
                          {"-flume_crest_height", "0.001"},  // under d0
                          {"-flume_crest_width", "0"}};
  ASSERT_EQ(PetscPushErrorHandler(PetscReturnErrorHandler, nullptr), 0);
  for (const auto &kv : bad) {
    ASSERT_EQ(PetscOptionsSetValue(nullptr, kv[0], kv[1]), 0);
    FlumeParams f;
    EXPECT_NE(read_flume_params(PETSC_COMM_SELF, mps, f), 0) << kv[0] << " " << kv[1];
    ASSERT_EQ(PetscOptionsClearValue(nullptr, kv[0]), 0);
  }
  {
    // A crest with a flat channel, a given length or a permeable layer.
    ASSERT_EQ(PetscOptionsSetValue(nullptr, "-flume_crest_height", "0.05"), 0);
    for (const auto &kv : {std::pair<const char *, const char *>{"-flume_slope", "0"},
                           {"-flume_length", "6"},
                           {"-permeable_thickness", "0.05"}}) {
      ASSERT_EQ(PetscOptionsSetValue(nullptr, kv.first, kv.second), 0);
      FlumeParams f;
      EXPECT_NE(read_flume_params(PETSC_COMM_SELF, mps, f), 0) << kv.first << " " << kv.second;
      ASSERT_EQ(PetscOptionsClearValue(nullptr, kv.first), 0);
    }
    ASSERT_EQ(PetscOptionsClearValue(nullptr, "-flume_crest_height"), 0);
  }
  {
    // The layer must start on the slope.
    ASSERT_EQ(PetscOptionsSetValue(nullptr, "-permeable_thickness", "0.05"), 0);
    ASSERT_EQ(PetscOptionsSetValue(nullptr, "-permeable_start", "0.5"), 0);
    FlumeParams f;
    EXPECT_NE(read_flume_params(PETSC_COMM_SELF, mps, f), 0);
    ASSERT_EQ(PetscOptionsClearValue(nullptr, "-permeable_start"), 0);
    ASSERT_EQ(PetscOptionsClearValue(nullptr, "-permeable_thickness"), 0);
  }
  ASSERT_EQ(PetscPopErrorHandler(), 0);
}

// ---- Surface gauges and runup on synthetic particle sets ----

namespace {

// Fluid block [0, nx d0) x [0, ny d0) on the lattice: surface at ny d0.
Particles water_block(int nx, int ny, double d0) {
  Particles p;
  std::int64_t id = 0;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) p.push_back((i + 0.5) * d0, (j + 0.5) * d0, 0, 0, kFluid, id++);
  return p;
}

}  // namespace

TEST(SurfaceGauges, flat_surface_is_measured_to_half_d0) {
  const double d0 = 0.01;
  Particles p = water_block(100, 30, d0);
  // A wall row under the water is not fluid and must not matter.
  for (int i = 0; i < 100; ++i) p.push_back((i + 0.5) * d0, -0.5 * d0, 0, 0, kWall, 10000 + i);
  std::vector<double> eta;
  const std::vector<double> gauges = {0.2, 0.505, 0.7, 0.71};
  ASSERT_EQ(measure_surface_elevation(PETSC_COMM_SELF, p, gauges, d0, eta), 0);
  ASSERT_EQ(eta.size(), gauges.size());
  for (double e : eta) EXPECT_NEAR(e, 0.30, 1e-12);
  // Outside the water: dry.
  ASSERT_EQ(measure_surface_elevation(PETSC_COMM_SELF, p, {1.5}, d0, eta), 0);
  EXPECT_TRUE(std::isnan(eta[0]));
}

TEST(SurfaceGauges, droplet_above_a_gap_is_ignored) {
  const double d0 = 0.01;
  Particles p = water_block(100, 30, d0);
  const double top = 29.5 * d0;
  p.push_back(0.205, top + 3.0 * d0, 0, 0, kFluid, 5000);  // gap over 2 d0: splash
  p.push_back(0.405, top + 1.8 * d0, 0, 0, kFluid, 5001);  // within 2 d0: part of the column
  p.push_back(0.405, top + 3.5 * d0, 0, 0, kFluid, 5002);  // chained to the one below
  p.push_back(0.405, top + 8.0 * d0, 0, 0, kFluid, 5003);  // then a gap: splash
  std::vector<double> eta;
  ASSERT_EQ(measure_surface_elevation(PETSC_COMM_SELF, p, {0.2, 0.4}, d0, eta), 0);
  EXPECT_NEAR(eta[0], 0.30, 1e-12);
  EXPECT_NEAR(eta[1], top + 3.5 * d0 + 0.5 * d0, 1e-12);

  // Over a dry bed a lone droplet is a column unless the bed is known.
  FlumeLayout L;
  L.x_toe = 10.0;
  L.slope = 0.1;
  L.x_end = 20.0;
  Particles drop;
  drop.push_back(2.0, 0.2, 0, 0, kFluid, 0);
  ASSERT_EQ(measure_surface_elevation(PETSC_COMM_SELF, drop, {2.0}, d0, eta), 0);
  EXPECT_NEAR(eta[0], 0.2 + 0.5 * d0, 1e-12);
  ASSERT_EQ(measure_surface_elevation(PETSC_COMM_SELF, drop, {2.0}, d0, eta, &L), 0);
  EXPECT_TRUE(std::isnan(eta[0]));
  ASSERT_EQ(measure_surface_elevation(PETSC_COMM_SELF, p, {0.2}, d0, eta, &L), 0);
  EXPECT_NEAR(eta[0], 0.30, 1e-12);
}

TEST(SurfaceGauges, runup_tongue_is_found_and_a_detached_blob_is_not) {
  const double d0 = 0.01;
  Built b = build(default_flume(), d0);
  const FlumeLayout &L = b.layout;
  double sx = 0, sy = 0;
  // At rest the shoreline is the top row's last particle: the wedge where still water is
  // thinner than one particle (d0 / slope long) holds none.
  ASSERT_EQ(measure_runup(PETSC_COMM_SELF, b.p, L, d0, &sx, &sy), 0);
  EXPECT_NEAR(sx, L.x_still_shoreline(), d0 / L.slope + 2 * d0);
  EXPECT_NEAR(sy, L.depth - 0.5 * d0, 1e-9);

  // A one-particle-thick tongue up the slope from inside the water, with one gap of 2
  // empty bins (bridged).
  std::int64_t id = 1000000;
  const double x_tip = 4.005;
  for (double x = 3.305; x <= x_tip + 1e-9; x += d0) {
    if (std::abs(x - 3.8) < d0) continue;  // the bins of 3.795 and 3.805 stay empty
    b.p.push_back(x, L.bed_y(x) + 0.6 * d0, 0, 0, kFluid, id++);
  }
  // A blob further up, separated by many empty bins, and a droplet high above the tongue.
  for (int k = 0; k < 5; ++k)
    for (int m = 0; m < 2; ++m) {
      const double x = 4.3 + k * d0;
      b.p.push_back(x, L.bed_y(x) + (0.6 + m) * d0, 0, 0, kFluid, id++);
    }
  b.p.push_back(3.9, L.bed_y(3.9) + 10 * d0, 0, 0, kFluid, id++);
  ASSERT_EQ(measure_runup(PETSC_COMM_SELF, b.p, L, d0, &sx, &sy), 0);
  EXPECT_NEAR(sx, x_tip, 1e-9);
  EXPECT_NEAR(sy, L.bed_y(x_tip) + 0.6 * d0, 1e-9);

  // A gap of 3 empty bins ends the tongue.
  Particles cut;
  std::int64_t cid = 0;
  for (std::size_t i = 0; i < b.p.n_owned; ++i) {
    const double x = b.p.x[i];
    if (is_fluid(b.p.kind[i]) && x > 3.9 && x < 3.93) continue;
    cut.push_back(x, b.p.y[i], 0, 0, b.p.kind[i], cid++);
  }
  ASSERT_EQ(measure_runup(PETSC_COMM_SELF, cut, L, d0, &sx, &sy), 0);
  EXPECT_NEAR(sx, 3.895, 1e-9);

  // Nothing wet on the slope: no shoreline.
  Particles dry;
  ASSERT_EQ(measure_runup(PETSC_COMM_SELF, dry, L, d0, &sx, &sy), 0);
  EXPECT_TRUE(std::isnan(sx) && std::isnan(sy));
}

// A crest (-flume_crest_height 0.05, width 0.1) at d0 = 1 cm on the default 1/10 slope from
// x = 1 m and 0.25 m of water: the slope rises to y = 0.30 m at x = 1 + 0.30 / 0.1 = 4 m, the
// crest runs to x = 4.1 m, and the flume and its domain end there.
TEST(FlumeCase, crest_tops_the_slope_and_the_domain_ends_at_its_landward_edge) {
  const double d0 = 0.01;
  FlumeParams f = default_flume();
  f.crest_height = 0.05;
  f.crest_width = 0.1;
  const Built b = build(f, d0);
  const FlumeLayout &L = b.layout;
  ASSERT_TRUE(L.crest);
  EXPECT_NEAR(L.crest_y, 0.30, 1e-12);
  EXPECT_NEAR(L.x_crest, 4.0, 1e-9);
  EXPECT_NEAR(L.x_end, 4.1, 1e-9);
  EXPECT_EQ(L.x_crest_land, L.x_end);
  EXPECT_NEAR(b.geometry.box.xmax, L.x_end, 1e-12);
  EXPECT_NEAR(L.bed_y(4.05), 0.30, 1e-12);  // on the crest
  EXPECT_NEAR(L.bed_y(3.5), 0.25, 1e-12);   // on the slope
  double wall_row_top_crest = -1.0;
  for (std::size_t i = 0; i < b.p.n_owned; ++i) {
    const double x = b.p.x[i], y = b.p.y[i];
    ASSERT_LT(x, L.x_end) << "no particle past the landward edge";
    ASSERT_TRUE(b.geometry.box.contains(x, y)) << x << " " << y;
    if (is_fluid(b.p.kind[i])) {
      ASSERT_LT(y, L.depth) << "fluid above still water at x = " << x;
    }
    if (b.p.kind[i] == kWall && x > L.x_crest + 3 * d0) {
      // The crest's wall row: centres d0/2 below its surface, nothing of it above.
      EXPECT_NEAR(y, L.crest_y - 0.5 * d0, 1e-12) << "x = " << x;
      wall_row_top_crest = std::max(wall_row_top_crest, y);
    }
    if (x > L.x_crest && !is_fluid(b.p.kind[i])) {
      ASSERT_LT(y, L.crest_y) << "solid above the crest at x = " << x;
    }
  }
  EXPECT_NEAR(wall_row_top_crest, 0.295, 1e-12);
  // The crest's columns each hold one wall and 3 dummy rows (re_density 2.1: nd = 3, cut at
  // sigma = -(nd + 1) d0), nothing more: there is no end wall at x_end.
  std::map<long, int> solid_per_column;
  for (std::size_t i = 0; i < b.p.n_owned; ++i)
    if (!is_fluid(b.p.kind[i]) && b.p.x[i] > L.x_crest + 3 * d0) ++solid_per_column[std::lround(b.p.x[i] / d0 - 0.5)];
  ASSERT_FALSE(solid_per_column.empty());
  for (const auto &[column, n] : solid_per_column) EXPECT_EQ(n, 4) << "column " << column;
  // Past the edge nothing is solid: a particle there is not put back onto the bed.
  EXPECT_GT(L.bed_signed_distance(L.x_end + 0.5 * d0, L.crest_y - 2 * d0), 0.0);
  EXPECT_LT(L.bed_signed_distance(L.x_end - 0.5 * d0, L.crest_y - 0.5 * d0), 0.0);
  // Without a crest the same slope still ends at the end wall (today's geometry).
  const Built plain = build(default_flume(), d0);
  EXPECT_FALSE(plain.layout.crest);
  EXPECT_GT(plain.geometry.box.xmax, plain.layout.x_end);
}
