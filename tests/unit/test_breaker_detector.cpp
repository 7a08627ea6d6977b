// The breaker detector on synthetic water shapes drawn on the particle lattice: a calm
// flume, a steep single-valued front, a plunging jet before and after it lands, and a
// detached droplet. Every expected count follows from the shape drawn, cell by cell.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "boundary/breaker_detector.hpp"

using namespace mpsflume;

namespace {

constexpr double kD0 = 0.01;

FlumeLayout flat_layout() {
  FlumeLayout L;
  L.d0 = kD0;
  L.depth = 0.2;
  L.x_toe = 3.0;  // flat bed under the whole test region
  L.slope = 0.1;
  L.x_end = 4.0;
  L.x_bed_left = -0.05;
  return L;
}

// Fluid particles on the lattice nodes ((i + 1/2) d0, (j + 1/2) d0) where inside(x, y).
Particles draw(const std::function<bool(double, double)> &inside) {
  Particles p;
  std::int64_t id = 0;
  for (int j = 0; j < 60; ++j)
    for (int i = 0; i < 300; ++i) {
      const double x = (i + 0.5) * kD0, y = (j + 0.5) * kD0;
      if (inside(x, y)) p.push_back(x, y, 0, 0, kFluid, id++);
    }
  return p;
}

BreakerObservation observe(BreakerDetector &d, const Particles &p, double t) {
  BreakerObservation o;
  EXPECT_EQ(d.observe(PETSC_COMM_SELF, p, t, 0.0, &o), 0);
  return o;
}

// Still water to 0.2 m, from the paddle to x = 3 m.
bool calm(double x, double y) {
  return x < 3.0 && y < 0.2;
}

}  // namespace

TEST(BreakerDetector, calm_water_and_a_steep_front_show_no_jet) {
  BreakerDetector d;
  d.setup(flat_layout(), 0.6, 2 * kD0, 3, 1.0, 0);
  const BreakerObservation o = observe(d, draw(calm), 0.0);
  EXPECT_EQ(o.covered_air_cells, 0);
  EXPECT_EQ(o.pocket_cells, 0);
  EXPECT_EQ(o.splash_particles, 0);
  // A vertical wall of water 0.2 m above the level: steep, but single-valued.
  const auto front = [](double x, double y) { return calm(x, y) || (x > 1.0 && x < 1.3 && y < 0.4); };
  const BreakerObservation f = observe(d, draw(front), 0.1);
  EXPECT_EQ(f.covered_air_cells, 0);
  EXPECT_FALSE(d.events().jet);
}

TEST(BreakerDetector, overhanging_jet_then_its_touchdown_are_detected_in_order) {
  BreakerDetector d;
  d.setup(flat_layout(), 0.6, 2 * kD0, 3, 1.0, 0);
  // The crest: water to y = 0.4 over 1.0 < x < 1.3; the jet: a 4 cm thick arm at
  // 0.36 < y < 0.40 reaching out to x = 1.5 over air (the level is at 0.2).
  const auto crest = [](double x, double y) { return x > 1.0 && x < 1.3 && y < 0.4; };
  const auto jet = [&](double x, double y) {
    return calm(x, y) || crest(x, y) || (x >= 1.3 && x < 1.5 && y >= 0.36 && y < 0.4);
  };
  const BreakerObservation o = observe(d, draw(jet), 0.5);
  // Covered air: columns 1.3 <= x < 1.5 (10 cells of 2 cm), rows 0.2 <= y < 0.36 (8
  // cells) = 80.
  EXPECT_EQ(o.covered_air_cells, 80);
  EXPECT_NEAR(o.tip_x, 1.49, 1e-12);  // centre of the last covered column
  EXPECT_NEAR(o.tip_y, 0.37, 1e-12);  // centre of the body cell above it
  EXPECT_EQ(o.pocket_cells, 0);
  ASSERT_TRUE(d.events().jet);
  EXPECT_DOUBLE_EQ(d.events().jet_time, 0.5);
  EXPECT_FALSE(d.events().touchdown);

  // The tip falls to the water ahead: a 4 cm column under it closes the air pocket
  // 1.3 <= x < 1.46, 0.2 <= y < 0.36: 8 x 8 = 64 cells.
  const auto landed = [&](double x, double y) { return jet(x, y) || (x >= 1.46 && x < 1.5 && y < 0.4); };
  const BreakerObservation l = observe(d, draw(landed), 0.6);
  EXPECT_EQ(l.pocket_cells, 64);
  EXPECT_NEAR(l.pocket_front_x, 1.46, 1e-12);
  ASSERT_TRUE(d.events().touchdown);
  EXPECT_DOUBLE_EQ(d.events().touchdown_time, 0.6);
  EXPECT_DOUBLE_EQ(d.events().jet_time, 0.5);  // latched at the first sighting
}

// At the paper's spacing a landed jet traps one to three cells of air. With
// -breaker_pocket_probes 3 such a pocket counts once it is seen in three probes in a row
// ahead of the jet; a pocket that flickers (a probe without it) restarts the count.
TEST(BreakerDetector, a_small_pocket_counts_as_touchdown_only_when_it_lasts) {
  const auto crest = [](double x, double y) { return x > 1.0 && x < 1.3 && y < 0.4; };
  const auto jet = [&](double x, double y) {
    return calm(x, y) || crest(x, y) || (x >= 1.3 && x < 1.5 && y >= 0.36 && y < 0.4);
  };
  // The tip landed and the air under it filled but for one 2 cm cell at
  // 1.40 <= x < 1.42, 0.30 <= y < 0.32: a one-cell pocket whose shoreward edge is 1.42.
  const auto small = [&](double x, double y) {
    return (jet(x, y) || (x >= 1.3 && x < 1.5 && y < 0.4)) && !(x >= 1.40 && x < 1.42 && y >= 0.30 && y < 0.32);
  };
  for (const bool flicker : {false, true}) {
    BreakerDetector d;
    d.setup(flat_layout(), 0.6, 2 * kD0, 3, 1.0, 3);
    observe(d, draw(jet), 0.50);
    ASSERT_TRUE(d.events().jet);
    const BreakerObservation first = observe(d, draw(small), 0.51);
    EXPECT_EQ(first.pocket_cells, 1);
    EXPECT_NEAR(first.pocket_front_x, 1.42, 1e-12);
    observe(d, draw(small), 0.52);
    EXPECT_FALSE(d.events().touchdown);  // two probes: not yet
    if (flicker) {
      observe(d, draw(jet), 0.53);  // the pocket opens again: the count restarts
      observe(d, draw(small), 0.54);
      observe(d, draw(small), 0.55);
      EXPECT_FALSE(d.events().touchdown);
      observe(d, draw(small), 0.56);
      ASSERT_TRUE(d.events().touchdown);
      EXPECT_DOUBLE_EQ(d.events().touchdown_time, 0.56);
    } else {
      observe(d, draw(small), 0.53);
      ASSERT_TRUE(d.events().touchdown);
      EXPECT_DOUBLE_EQ(d.events().touchdown_time, 0.53);
      EXPECT_NEAR(d.events().touchdown_x, 1.42, 1e-12);
    }
  }
  // With the rule off (0) the same lasting one-cell pocket never reaches min_cells = 3.
  BreakerDetector off;
  off.setup(flat_layout(), 0.6, 2 * kD0, 3, 1.0, 0);
  observe(off, draw(jet), 0.5);
  for (int k = 1; k <= 10; ++k) observe(off, draw(small), 0.5 + 0.01 * k);
  EXPECT_FALSE(off.events().touchdown);
}

TEST(BreakerDetector, a_jet_lapses_without_touchdown_in_its_window_and_a_pocket_behind_it_does_not_count) {
  BreakerDetector d;
  d.setup(flat_layout(), 0.6, 2 * kD0, 3, 1.0, 0);
  const auto crest = [](double x, double y) { return x > 1.0 && x < 1.3 && y < 0.4; };
  const auto jet = [&](double x, double y) {
    return calm(x, y) || crest(x, y) || (x >= 1.3 && x < 1.5 && y >= 0.36 && y < 0.4);
  };
  observe(d, draw(jet), 0.5);
  ASSERT_TRUE(d.events().jet);
  // A bubble far behind the jet (x = 0.5 m) within the window is not its touchdown.
  const auto bubble = [](double x, double y) { return calm(x, y) && !(x >= 0.5 && x < 0.56 && y >= 0.1 && y < 0.16); };
  observe(d, draw(bubble), 0.6);
  EXPECT_FALSE(d.events().touchdown);
  // After the window the jet lapses; a later overhang further on is the new candidate.
  observe(d, draw(calm), 1.6);
  EXPECT_FALSE(d.events().jet);
  const auto jet2 = [&](double x, double y) {
    return calm(x, y) || (x > 2.0 && x < 2.3 && y < 0.4) || (x >= 2.3 && x < 2.5 && y >= 0.36 && y < 0.4);
  };
  observe(d, draw(jet2), 1.7);
  ASSERT_TRUE(d.events().jet);
  EXPECT_DOUBLE_EQ(d.events().jet_time, 1.7);
  EXPECT_NEAR(d.events().jet_x, 2.49, 1e-12);
  EXPECT_TRUE(d.events().first_jet);
  EXPECT_DOUBLE_EQ(d.events().first_jet_time, 0.5);
}

TEST(BreakerDetector, a_pocket_before_any_jet_is_not_a_touchdown_and_a_droplet_is_splash) {
  BreakerDetector d;
  d.setup(flat_layout(), 0.6, 2 * kD0, 3, 1.0, 0);
  // A bubble of 3 x 3 cells in calm water, and a 2 x 2 particle droplet high above.
  const auto shape = [](double x, double y) {
    const bool bubble = x >= 0.5 && x < 0.56 && y >= 0.1 && y < 0.16;
    const bool droplet = x >= 2.0 && x < 2.02 && y >= 0.5 && y < 0.52;
    return (calm(x, y) && !bubble) || droplet;
  };
  const BreakerObservation o = observe(d, draw(shape), 0.2);
  EXPECT_EQ(o.pocket_cells, 9);
  EXPECT_EQ(o.splash_particles, 4);
  // The droplet is not part of the body, so the air below it is not covered.
  EXPECT_EQ(o.covered_air_cells, 0);
  EXPECT_FALSE(d.events().jet);
  EXPECT_FALSE(d.events().touchdown);
  EXPECT_EQ(d.events().max_splash_particles, 4);
}

TEST(BreakerDetector, water_in_a_permeable_layer_counts_as_bed) {
  // A slope from x = 0.5 with a layer: its pores, full or empty, are below bed_y and so
  // solid; a dry patch of layer under swash is not an air pocket.
  FlumeLayout L = flat_layout();
  L.x_toe = 0.5;
  L.permeable = true;
  L.permeable_start = 0.5;
  L.permeable_thickness = 0.05;
  L.permeable_drop = 0.05 * std::sqrt(1.01);
  BreakerDetector d;
  d.setup(L, 0.6, 2 * kD0, 3, 1.0, 0);
  const auto shape = [&](double x, double y) {
    const double bed = L.bed_y(x);
    const bool pore_water = L.in_permeable_layer(x, y) && x < 1.5;  // dry above x = 1.5
    const bool swash = y >= bed && y < std::max(0.2, bed + 0.04) && x < 3.0;
    return (x < 0.5 && y < 0.2) || pore_water || swash;
  };
  const BreakerObservation o = observe(d, draw(shape), 0.0);
  EXPECT_EQ(o.pocket_cells, 0);
  EXPECT_EQ(o.covered_air_cells, 0);
}
