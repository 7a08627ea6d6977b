// CheckpointedModules: the one list through which a run's stateful modules save their state,
// take it back and open their series. Two modules with a value and a series each: a save then
// a restore through the list brings every value back bit for bit and the series continue at
// the sizes saved (keys in list order, rank 0's sizes only); an entry a module needs and the
// checkpoint lacks is an error naming the file and the entry.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "caught_error.hpp"
#include "core/checkpointed_module.hpp"

using namespace mpsflume;

namespace {

// A module that keeps one real under `key` and the size of one series under `key`_bytes.
class ValueModule : public CheckpointedModule {
 public:
  explicit ValueModule(std::string key) : key_(std::move(key)), bytes_key_(key_ + "_bytes") {}
  double value = 0.0;
  std::int64_t series_bytes = 0;
  std::int64_t opened_at = -2;  // -2: never opened; -1: afresh; else the size continued at

  PetscErrorCode save_state(const CheckpointContext &ctx, H5State &state) override {
    state.reals[key_] = value;
    state.ints[bytes_key_] = ctx.rank == 0 ? series_bytes : -1;
    if (ctx.series_keys) ctx.series_keys->push_back(bytes_key_);
    return 0;
  }
  PetscErrorCode restore_state(const CheckpointContext &ctx, const H5State &state) override {
    return state_value(state, key_.c_str(), ctx.path, &value);
  }
  PetscErrorCode open_series(const CheckpointContext &ctx) override {
    opened_at = ctx.continued ? state_value_or(*ctx.continued, bytes_key_.c_str(), std::int64_t{-1}) : -1;
    return 0;
  }

 private:
  std::string key_, bytes_key_;
};

}  // namespace

TEST(CheckpointedModules, a_save_then_restore_through_the_list_brings_every_module_back) {
  ValueModule paddle("paddle"), runup("runup");
  paddle.value = 0.1 + 0.2;  // not a round number: bit for bit, not within a tolerance
  paddle.series_bytes = 123;
  runup.value = -3.0e-17;
  runup.series_bytes = 4567;
  H5State state;
  std::vector<std::string> keys;
  CheckpointContext save;
  save.comm = PETSC_COMM_SELF;
  save.series_keys = &keys;
  ASSERT_EQ(CheckpointedModules({&paddle, &runup}).save_state(save, state), 0);
  EXPECT_EQ(keys, (std::vector<std::string>{"paddle_bytes", "runup_bytes"}));
  EXPECT_EQ(state.ints.at("runup_bytes"), 4567);

  ValueModule paddle_back("paddle"), runup_back("runup");
  const CheckpointedModules restored({&paddle_back, &runup_back});
  CheckpointContext restore;
  restore.comm = PETSC_COMM_SELF;
  restore.path = "checkpoint_000100.h5";
  ASSERT_EQ(restored.restore_state(restore, state), 0);
  EXPECT_EQ(paddle_back.value, 0.1 + 0.2);
  EXPECT_EQ(runup_back.value, -3.0e-17);

  // Continued in place: each series at the size saved; in another directory: afresh.
  restore.continued = &state;
  ASSERT_EQ(restored.open_series(restore), 0);
  EXPECT_EQ(paddle_back.opened_at, 123);
  EXPECT_EQ(runup_back.opened_at, 4567);
  restore.continued = nullptr;
  ASSERT_EQ(restored.open_series(restore), 0);
  EXPECT_EQ(runup_back.opened_at, -1);

  // Only rank 0's sizes count (the other ranks' tables are not open).
  H5State other;
  save.rank = 1;
  ASSERT_EQ(CheckpointedModules({&paddle, &runup}).save_state(save, other), 0);
  EXPECT_EQ(other.ints.at("paddle_bytes"), -1);
}

TEST(CheckpointedModules, a_missing_entry_is_an_error_naming_the_checkpoint_and_the_entry) {
  ValueModule paddle("paddle"), runup("runup");
  H5State state;
  state.reals["paddle"] = 2.5;  // runup's value is missing
  CheckpointContext restore;
  restore.comm = PETSC_COMM_SELF;
  restore.path = "old_checkpoint.h5";
  PetscErrorCode ierr = 0;
  std::string message;
  {
    const test::CaughtError caught;
    ierr = CheckpointedModules({&paddle, &runup}).restore_state(restore, state);
    message = caught.message();
  }
  EXPECT_EQ(ierr, PETSC_ERR_FILE_UNEXPECTED);
  EXPECT_EQ(message, "checkpoint old_checkpoint.h5 has no /state/runup");
  EXPECT_EQ(paddle.value, 2.5);  // the modules before it in the list took theirs back
}
