// -escaped_particles: the key's two policies, and what remove() takes out of a run with
// remove: fluid outside the box, and nothing else (a wall particle outside it and a fluid
// particle with a non-finite state stay, for the run's state check to stop on).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "boundary/escape_tracker.hpp"

using namespace mpsflume;

namespace {

PetscErrorCode read_tracker(EscapeTracker &t) {
  PetscFunctionBeginUser;
  PetscOptionsBegin(PETSC_COMM_SELF, nullptr, "Escape tracker test", nullptr);
  PetscCall(t.read_options(PetscOptionsObject));
  PetscOptionsEnd();
  PetscFunctionReturn(0);
}

PetscErrorCode tracker_with(const char *policy, EscapeTracker &t) {
  PetscFunctionBeginUser;
  PetscCall(PetscOptionsSetValue(nullptr, "-escaped_particles", policy));
  const PetscErrorCode read = read_tracker(t);
  PetscCall(PetscOptionsClearValue(nullptr, "-escaped_particles"));
  PetscCall(read);
  PetscFunctionReturn(0);
}

const DomainBox kBox{0.0, 0.0, 1.0, 1.0};

// Ids 0-5: inside, out on the right, a wall out at the bottom, out at the top, a NaN
// velocity outside, inside.
Particles six_particles() {
  Particles p;
  p.push_back(0.5, 0.5, 0, 0, kFluid, 0);
  p.push_back(1.2, 0.5, 0, 0, kFluid, 1);
  p.push_back(0.5, -0.1, 0, 0, kWall, 2);
  p.push_back(0.3, 1.0, 0, 0, kFluid, 3);  // ymax itself is outside
  p.push_back(2.0, 0.5, std::numeric_limits<double>::quiet_NaN(), 0, kFluid, 4);
  p.push_back(0.1, 0.9, 0, 0, kFluid, 5);
  return p;
}

}  // namespace

TEST(EscapeTracker, the_key_chooses_stop_by_default_or_remove) {
  EscapeTracker defaults, removing, stopping;
  ASSERT_EQ(read_tracker(defaults), 0);
  EXPECT_EQ(defaults.policy(), EscapePolicy::kStop);
  ASSERT_EQ(tracker_with("remove", removing), 0);
  EXPECT_EQ(removing.policy(), EscapePolicy::kRemove);
  ASSERT_EQ(tracker_with("stop", stopping), 0);
  EXPECT_EQ(stopping.policy(), EscapePolicy::kStop);
}

TEST(EscapeTracker, stop_removes_nothing) {
  EscapeTracker t;
  ASSERT_EQ(read_tracker(t), 0);
  Particles p = six_particles();
  ASSERT_EQ(t.remove(PETSC_COMM_SELF, p, kBox, 3, 0.25), 0);
  EXPECT_EQ(p.n_owned, 6u);
  EXPECT_EQ(t.count_this_step(), 0);
  EXPECT_EQ(t.record().removed, 0);
}

TEST(EscapeTracker, remove_takes_out_escaped_fluid_only_keeping_the_order_and_records_it) {
  EscapeTracker t;
  ASSERT_EQ(tracker_with("remove", t), 0);
  Particles p = six_particles();
  ASSERT_EQ(t.remove(PETSC_COMM_SELF, p, kBox, 3, 0.25), 0);
  ASSERT_EQ(p.n_owned, 4u);
  const std::int64_t kept[] = {0, 2, 4, 5};
  for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(p.id[i], kept[i]) << i;
  EXPECT_EQ(t.count_this_step(), 2);
  ASSERT_EQ(t.removed_this_step().size(), 2u);
  EXPECT_EQ(t.removed_this_step()[0].id, 1);
  EXPECT_EQ(t.removed_this_step()[0].x, 1.2);
  EXPECT_EQ(t.removed_this_step()[0].y, 0.5);
  EXPECT_EQ(t.removed_this_step()[0].time, 0.25);
  EXPECT_EQ(t.removed_this_step()[1].id, 3);

  // A step with nothing outside: the step's count is 0, the run's record stays.
  ASSERT_EQ(t.remove(PETSC_COMM_SELF, p, DomainBox{-10.0, -10.0, 10.0, 10.0}, 4, 0.5), 0);
  EXPECT_EQ(t.count_this_step(), 0);
  EXPECT_EQ(t.record().removed, 2);
  ASSERT_EQ(t.record().first.size(), 2u);
  EXPECT_EQ(t.record().first[1].id, 3);
}

// Under stop, a report of fluid outside the domain says how to let it go, naming the crest
// where the flume ends at one; under remove there is nothing to add.
TEST(EscapeTracker, the_hint_of_a_stopped_run_names_the_key) {
  EscapeTracker stopping, removing;
  ASSERT_EQ(read_tracker(stopping), 0);
  ASSERT_EQ(tracker_with("remove", removing), 0);
  EXPECT_EQ(stopping.outside_hint(false),
            " (-escaped_particles remove takes fluid that leaves out of the run instead)");
  EXPECT_EQ(stopping.outside_hint(true),
            " (over the crest's landward edge, the flume's end, water leaves: add -escaped_particles remove)");
  EXPECT_EQ(removing.outside_hint(true), "");
}

// The record goes through a checkpoint's named state and back whole; a checkpoint written
// before escaped water existed has none: nothing removed.
TEST(EscapeTracker, the_record_round_trips_through_the_named_state) {
  EscapeTracker t;
  ASSERT_EQ(tracker_with("remove", t), 0);
  Particles p = six_particles();
  ASSERT_EQ(t.remove(PETSC_COMM_SELF, p, kBox, 3, 0.25), 0);
  H5State state;
  CheckpointContext ctx;
  ctx.path = "ck.h5";
  ASSERT_EQ(t.save_state(ctx, state), 0);
  EXPECT_EQ(state.ints.at("escaped_removed"), 2);
  EXPECT_EQ(state.int_arrays.at("escaped_first_id"), (std::vector<std::int64_t>{1, 3}));
  EXPECT_EQ(state.real_arrays.at("escaped_first_x"), (std::vector<double>{1.2, 0.3}));

  EscapeTracker restored;
  ASSERT_EQ(restored.restore_state(ctx, state), 0);
  EXPECT_EQ(restored.record().removed, 2);
  ASSERT_EQ(restored.record().first.size(), 2u);
  EXPECT_EQ(restored.record().first[1].id, 3);
  EXPECT_EQ(restored.record().first[1].y, 1.0);
  EXPECT_EQ(restored.record().first[1].time, 0.25);

  EscapeTracker from_old;
  ctx.path = "old.h5";
  ASSERT_EQ(from_old.restore_state(ctx, H5State{}), 0);
  EXPECT_EQ(from_old.record().removed, 0);
  EXPECT_TRUE(from_old.record().first.empty());
}
