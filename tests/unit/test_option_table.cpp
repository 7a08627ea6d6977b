// A key's range, written once, must give the -help text and the check alike: every kind of
// bound (open, closed, absent, given at read time) lets a value inside it pass, and one on it
// or beyond it pass or raise as the range says; NaN never passes.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "caught_error.hpp"
#include "core/option_table.hpp"

namespace {

using mpsflume::BoundValues;
using mpsflume::check_option;
using mpsflume::exclusive;
using mpsflume::exclusive_of;
using mpsflume::help_text;
using mpsflume::inclusive;
using mpsflume::inclusive_of;
using mpsflume::kNoBound;
using mpsflume::OptionKey;
using mpsflume::OptionRow;
using mpsflume::range_text;

const OptionKey kOpenBoth{"-beta", "Free-surface threshold", "-", exclusive(0), exclusive(1)};
const OptionKey kClosedBoth{"-restitution", "Restitution coefficient", "-", inclusive(0), inclusive(1)};
const OptionKey kLowerOnly{"-d0", "Initial particle spacing", "m", exclusive(0), kNoBound};
const OptionKey kUpperOnly{"-depth", "Depth below the crest", "m", kNoBound, inclusive(2)};
const OptionKey kNeither{"-offset", "Offset of the origin", "m", kNoBound, kNoBound};
const OptionKey kGivenUpper{"-dt_min", "Smallest time step", "s", exclusive(0), inclusive_of("dt_max")};
const OptionKey kGivenLower{"-top", "Height of the top", "m", exclusive_of("bottom"), kNoBound};

using mpsflume::test::CaughtError;  // the raised errors are the point

bool passes(const OptionKey &key, double value, const BoundValues &given = {}) {
  CaughtError caught;
  return check_option(PETSC_COMM_SELF, key, value, given) == 0;
}

std::string error_of(const OptionKey &key, double value, const BoundValues &given = {}) {
  CaughtError caught;
  const PetscErrorCode ierr = check_option(PETSC_COMM_SELF, key, value, given);
  EXPECT_EQ(ierr, PETSC_ERR_ARG_OUTOFRANGE);
  return caught.message();
}

TEST(OptionTable, HelpTextIsHelpUnitAndRange) {
  EXPECT_EQ(help_text(kOpenBoth), "Free-surface threshold [-], 0 < beta < 1");
  EXPECT_EQ(help_text(kClosedBoth), "Restitution coefficient [-], 0 <= restitution <= 1");
  EXPECT_EQ(help_text(kLowerOnly), "Initial particle spacing [m], d0 > 0");
  EXPECT_EQ(help_text(kUpperOnly), "Depth below the crest [m], depth <= 2");
  EXPECT_EQ(help_text(kNeither), "Offset of the origin [m], any finite offset");
  // A bound given at read time is named in -help; its value is not known there.
  EXPECT_EQ(help_text(kGivenUpper), "Smallest time step [s], 0 < dt_min <= dt_max");
  EXPECT_EQ(help_text(kGivenLower), "Height of the top [m], top > bottom");
  const OptionKey no_unit{"-max_steps", "Stop after this many steps", nullptr, inclusive(-1), kNoBound};
  EXPECT_EQ(help_text(no_unit), "Stop after this many steps, max_steps >= -1");
}

TEST(OptionTable, RangeTextOfTheErrorCarriesGivenValues) {
  const BoundValues given{NAN, 0.001};
  EXPECT_EQ(range_text(kGivenUpper, &given), "0 < dt_min <= dt_max = 0.001 s");
  // A pure number's unit "-" is not written after the value.
  const OptionKey ratio{"-ratio", "Share", "-", inclusive(0), exclusive_of("beta")};
  const BoundValues beta{NAN, 0.97};
  EXPECT_EQ(range_text(ratio, &beta), "0 <= ratio < beta = 0.97");
  EXPECT_EQ(range_text(kOpenBoth, &beta), "0 < beta < 1");
}

TEST(OptionTable, OpenBounds) {
  EXPECT_TRUE(passes(kOpenBoth, 0.5));
  EXPECT_FALSE(passes(kOpenBoth, 0.0));
  EXPECT_FALSE(passes(kOpenBoth, 1.0));
  EXPECT_FALSE(passes(kOpenBoth, -0.1));
  EXPECT_FALSE(passes(kOpenBoth, 1.5));
}

TEST(OptionTable, ClosedBounds) {
  EXPECT_TRUE(passes(kClosedBoth, 0.5));
  EXPECT_TRUE(passes(kClosedBoth, 0.0));
  EXPECT_TRUE(passes(kClosedBoth, 1.0));
  EXPECT_FALSE(passes(kClosedBoth, -1e-12));
  EXPECT_FALSE(passes(kClosedBoth, 1.0 + 1e-12));
}

TEST(OptionTable, AbsentBoundsLeaveOnlyFiniteness) {
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(passes(kLowerOnly, 1e300));
  EXPECT_FALSE(passes(kLowerOnly, inf));
  EXPECT_TRUE(passes(kUpperOnly, -1e300));
  EXPECT_TRUE(passes(kUpperOnly, 2.0));
  EXPECT_FALSE(passes(kUpperOnly, 2.5));
  EXPECT_FALSE(passes(kUpperOnly, -inf));
  EXPECT_TRUE(passes(kNeither, -1e300));
  EXPECT_TRUE(passes(kNeither, 0.0));
  EXPECT_FALSE(passes(kNeither, inf));
}

TEST(OptionTable, BoundsGivenAtReadTime) {
  const BoundValues dt_max{NAN, 1e-3};
  EXPECT_TRUE(passes(kGivenUpper, 1e-4, dt_max));
  EXPECT_TRUE(passes(kGivenUpper, 1e-3, dt_max));
  EXPECT_FALSE(passes(kGivenUpper, 2e-3, dt_max));
  EXPECT_FALSE(passes(kGivenUpper, 0.0, dt_max));
  const BoundValues bottom{0.2, NAN};
  EXPECT_TRUE(passes(kGivenLower, 0.3, bottom));
  EXPECT_FALSE(passes(kGivenLower, 0.2, bottom));
  EXPECT_FALSE(passes(kGivenLower, 0.1, bottom));
  const OptionKey closed_lower{"-top", "Height of the top", "m", inclusive_of("bottom"), kNoBound};
  EXPECT_TRUE(passes(closed_lower, 0.2, bottom));
  const OptionKey open_upper{"-dt_min", "Smallest time step", "s", exclusive(0), exclusive_of("dt_max")};
  EXPECT_FALSE(passes(open_upper, 1e-3, dt_max));
  // A reader that does not supply the bound is stopped, whatever the value.
  EXPECT_FALSE(passes(kGivenUpper, 1e-4));
}

TEST(OptionTable, NanIsOutOfEveryRange) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const OptionKey *key : {&kOpenBoth, &kClosedBoth, &kLowerOnly, &kUpperOnly, &kNeither})
    EXPECT_FALSE(passes(*key, nan)) << key->key;
  EXPECT_FALSE(passes(kGivenUpper, nan, BoundValues{NAN, 1e-3}));
}

TEST(OptionTable, ErrorReadsAsEveryRangeError) {
  EXPECT_EQ(error_of(kLowerOnly, -0.01), "Option -d0 = -0.01 is out of range: allowed d0 > 0");
  // The value through PETSc's printf, as every range error writes it.
  EXPECT_EQ(error_of(kOpenBoth, 1), "Option -beta = 1. is out of range: allowed 0 < beta < 1");
  EXPECT_EQ(error_of(kGivenUpper, 0.002, BoundValues{NAN, 0.001}),
            "Option -dt_min = 0.002 is out of range: allowed 0 < dt_min <= dt_max = 0.001 s");
}

// The table layer: rows bound to a struct's fields, read from the options database in order
// and checked with the bound the struct gives at read time.
struct Steps {
  PetscReal dt_max = 1e-3;
  PetscReal dt_min = 1e-8;
  PetscInt max_steps = -1;
  PetscReal unlisted = 0;
};

const OptionRow<Steps> kStepsKeys[] = {
    {{"-opttab_dt_max", "Largest time step", "s", exclusive(0), kNoBound}, &Steps::dt_max},
    {{"-opttab_dt_min", "Smallest time step", "s", exclusive(0), inclusive_of("dt_max")},
     &Steps::dt_min,
     [](const Steps &s) {
       return BoundValues{NAN, s.dt_max};
     }},
    {{"-opttab_max_steps", "Stop after this many steps", "steps", inclusive(-1), kNoBound}, &Steps::max_steps},
};

PetscErrorCode read_steps(Steps &s) {
  PetscFunctionBeginUser;
  PetscOptionsBegin(PETSC_COMM_SELF, nullptr, "Option table test", nullptr);
  PetscCall(mpsflume::read_options(PetscOptionsObject, kStepsKeys, s));
  PetscOptionsEnd();
  PetscFunctionReturn(0);
}

class OptionTableRows : public ::testing::Test {
 protected:
  void TearDown() override {
    for (const auto &row : kStepsKeys) PetscOptionsClearValue(nullptr, row.key.key);
  }
};

TEST_F(OptionTableRows, ReadsEveryRowIntoItsFieldAndKeepsDefaults) {
  ASSERT_EQ(PetscOptionsSetValue(nullptr, "-opttab_dt_max", "0.0005"), 0);
  ASSERT_EQ(PetscOptionsSetValue(nullptr, "-opttab_max_steps", "7"), 0);
  Steps s;
  ASSERT_EQ(read_steps(s), 0);
  EXPECT_EQ(s.dt_max, 0.0005);
  EXPECT_EQ(s.dt_min, 1e-8);
  EXPECT_EQ(s.max_steps, 7);
  EXPECT_EQ(mpsflume::check_options(PETSC_COMM_SELF, kStepsKeys, s), 0);
}

TEST_F(OptionTableRows, ChecksWithTheBoundGivenByTheStruct) {
  ASSERT_EQ(PetscOptionsSetValue(nullptr, "-opttab_dt_max", "0.0005"), 0);
  ASSERT_EQ(PetscOptionsSetValue(nullptr, "-opttab_dt_min", "0.001"), 0);
  Steps s;
  ASSERT_EQ(read_steps(s), 0);
  CaughtError caught;
  EXPECT_EQ(mpsflume::check_options(PETSC_COMM_SELF, kStepsKeys, s), PETSC_ERR_ARG_OUTOFRANGE);
  EXPECT_EQ(caught.message(),
            "Option -opttab_dt_min = 0.001 is out of range: allowed 0 < opttab_dt_min <= dt_max = 0.0005 s");
  EXPECT_EQ(mpsflume::check_option(PETSC_COMM_SELF, kStepsKeys, &Steps::max_steps, s), 0);
}

TEST_F(OptionTableRows, AnIntegerRowGoesThroughTheIntegerReader) {
  // PETSc alone would keep the low 32 bits of this value.
  ASSERT_EQ(PetscOptionsSetValue(nullptr, "-opttab_max_steps", "4294967297"), 0);
  Steps s;
  CaughtError caught;
  EXPECT_EQ(read_steps(s), PETSC_ERR_ARG_OUTOFRANGE);
  EXPECT_NE(caught.message().find("-opttab_max_steps = 4294967297 is out of range"), std::string::npos);
}

TEST_F(OptionTableRows, AFieldWithoutARowIsRefused) {
  Steps s;
  CaughtError caught;
  EXPECT_EQ(mpsflume::check_option(PETSC_COMM_SELF, kStepsKeys, &Steps::unlisted, s), PETSC_ERR_PLIB);
}

}  // namespace
