// MonitorSet: the monitors kept for a run, every file any of them may write, the
// -probe_interval schedule (checked by hand: samples at 0, 0.02, 0.04, ... s, a late step
// catching up to the next multiple past it), the key's range and the series sizes a
// checkpoint stores.
#include <gtest/gtest.h>

#include <algorithm>

#include "monitors/monitor_set.hpp"

using namespace mpsflume;

namespace {

class QuietErrors {
 public:
  QuietErrors() { PetscPushErrorHandler(PetscReturnErrorHandler, nullptr); }
  ~QuietErrors() { PetscPopErrorHandler(); }
};

PetscErrorCode read_set(MonitorSet &set) {
  PetscFunctionBeginUser;
  PetscOptionsBegin(PETSC_COMM_SELF, nullptr, "Monitor set test", nullptr);
  PetscCall(set.read_options(PetscOptionsObject));
  PetscOptionsEnd();
  PetscFunctionReturn(0);
}

// The keys set for one test, cleared after it whatever happens.
class MonitorSetOptions : public ::testing::Test {
 protected:
  void TearDown() override {
    PetscOptionsClearValue(nullptr, "-gauge_x");
    PetscOptionsClearValue(nullptr, "-probe_interval");
  }
};

// A 0.5 m tank at d0 = 5 mm: the context a tank run gives its monitors.
struct TankRun {
  Particles p;
  MpsParams mps;
  MpsConstants c;
  CaseGeometry geometry;
  TankParams tank;
  MonitorContext context() {
    MonitorContext ctx;
    ctx.comm = PETSC_COMM_SELF;
    ctx.case_type = "tank";
    ctx.particles = &p;
    ctx.mps = &mps;
    ctx.constants = &c;
    ctx.geometry = &geometry;
    ctx.tank = &tank;
    return ctx;
  }
};

}  // namespace

TEST_F(MonitorSetOptions, without_a_monitor_to_keep_nothing_is_ever_due) {
  MonitorSet set;
  ASSERT_EQ(read_set(set), 0);
  ASSERT_EQ(set.check_options(PETSC_COMM_SELF), 0);
  TankRun run;
  ASSERT_EQ(set.setup(run.context()), 0);
  double next = 0.0;
  EXPECT_FALSE(set.due(0.0, &next));
  EXPECT_FALSE(set.due(1.0, &next));
  EXPECT_EQ(next, 0.0);
  // The files are every monitor's, kept or not: -output_overwrite removes them all.
  const auto &files = set.file_names();
  EXPECT_NE(std::find(files.begin(), files.end(), "gauges.csv"), files.end());
  H5State state;
  std::vector<std::string> keys;
  CheckpointContext ctx;
  ctx.series_keys = &keys;
  ASSERT_EQ(set.save_state(ctx, state), 0);
  EXPECT_TRUE(keys.empty());
}

TEST_F(MonitorSetOptions, a_gauge_is_kept_and_samples_every_probe_interval) {
  ASSERT_EQ(PetscOptionsSetValue(nullptr, "-gauge_x", "0.25"), 0);
  ASSERT_EQ(PetscOptionsSetValue(nullptr, "-probe_interval", "0.02"), 0);
  MonitorSet set;
  ASSERT_EQ(read_set(set), 0);
  ASSERT_EQ(set.check_options(PETSC_COMM_SELF), 0);
  TankRun run;
  ASSERT_EQ(set.setup(run.context()), 0);
  double next = 0.0;
  EXPECT_TRUE(set.due(0.0, &next));
  EXPECT_NEAR(next, 0.02, 1e-12);
  EXPECT_FALSE(set.due(0.015, &next));
  EXPECT_NEAR(next, 0.02, 1e-12);
  EXPECT_TRUE(set.due(0.02, &next));
  EXPECT_NEAR(next, 0.04, 1e-12);
  EXPECT_TRUE(set.due(0.071, &next));  // a late sample: the next is the first multiple after it
  EXPECT_NEAR(next, 0.08, 1e-12);

  // The gauge's series (gauges.csv alone, with the default reading) under its key; only rank
  // 0's size counts.
  H5State state;
  std::vector<std::string> keys;
  CheckpointContext ctx;
  ctx.rank = 1;
  ctx.series_keys = &keys;
  ASSERT_EQ(set.save_state(ctx, state), 0);
  ASSERT_EQ(keys.size(), 1u);
  EXPECT_EQ(keys[0], "gauges_bytes");
  EXPECT_EQ(state.ints.at("gauges_bytes"), -1);
}

TEST_F(MonitorSetOptions, the_probe_interval_must_be_positive) {
  ASSERT_EQ(PetscOptionsSetValue(nullptr, "-probe_interval", "0"), 0);
  MonitorSet set;
  ASSERT_EQ(read_set(set), 0);
  QuietErrors quiet;
  EXPECT_EQ(set.check_options(PETSC_COMM_SELF), PETSC_ERR_ARG_OUTOFRANGE);
}
