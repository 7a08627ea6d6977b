// The tank's and the walls' keys (src/cases/tank_params, wall_params): only the chosen case's
// tank keys are held to the tank, none for the drop; dummy rows default to filling re_density.
#include <gtest/gtest.h>

#include "cases/tank_params.hpp"
#include "cases/wall_params.hpp"

namespace {

using namespace mpsflume;

// A key set in PETSc's options database for one scope: cleared however the scope ends, so a
// failed assertion cannot leave it set for the tests after it.
struct ScopedOption {
  const char *key;
  ScopedOption(const char *k, const char *value) : key(k) { PetscOptionsSetValue(nullptr, k, value); }
  ~ScopedOption() { PetscOptionsClearValue(nullptr, key); }
};

// Reads the tank's keys with -water_depth above -tank_height (1 m over 0.6 m), as a dam-break
// file reused for the tank case would give.
PetscErrorCode read_with_deep_water(bool dam_break, bool check) {
  const ScopedOption deep("-water_depth", "1.0");
  TankParams t;
  PetscPushErrorHandler(PetscReturnErrorHandler, nullptr);  // no traceback on stderr
  const PetscErrorCode read = read_tank_params(PETSC_COMM_SELF, dam_break, t, check);
  PetscPopErrorHandler();
  return read;
}

TEST(TankParams, OnlyTheChosenCasesKeysAreHeldToTheTank) {
  EXPECT_NE(read_with_deep_water(false, true), 0);   // the tank at rest: its depth counts
  EXPECT_EQ(read_with_deep_water(true, true), 0);    // dam_break: its column does, not the depth
  EXPECT_EQ(read_with_deep_water(false, false), 0);  // the drop: no tank at all
}

TEST(TankParams, ReadsTheKeys) {
  const ScopedOption column("-column_width", "0.2");
  TankParams t;
  ASSERT_EQ(read_tank_params(PETSC_COMM_SELF, true, t), 0);
  EXPECT_DOUBLE_EQ(t.column_width, 0.2);
  EXPECT_DOUBLE_EQ(t.tank_width, 0.5);
}

TEST(WallParams, DummyRowsDefaultToFillingTheDensityRadius) {
  MpsParams mps;
  mps.re_density = 2.1;
  WallParams w;
  ASSERT_EQ(read_wall_params(PETSC_COMM_SELF, mps, w), 0);
  EXPECT_EQ(w.dummy_rows, 3);
  const ScopedOption rows("-wall_dummy_rows", "5");
  WallParams given;
  ASSERT_EQ(read_wall_params(PETSC_COMM_SELF, mps, given), 0);
  EXPECT_EQ(given.dummy_rows, 5);
}

}  // namespace
