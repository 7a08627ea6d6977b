#include "boundary/escape_tracker.hpp"

namespace mpsflume {

PetscErrorCode EscapeTracker::read_options(PetscOptionItems *PetscOptionsObject) {
  PetscFunctionBeginUser;
  const char *names[] = {"stop", "remove"};
  PetscInt choice = 0;
  PetscCall(PetscOptionsEList(
      "-escaped_particles",
      "What a fluid particle that leaves the domain does: stop (the run stops with an error) or remove (it is taken out of the run and counted) [-], stop or remove",
      nullptr, names, 2, names[0], &choice, nullptr));
  policy_ = choice == 1 ? EscapePolicy::kRemove : EscapePolicy::kStop;
  PetscFunctionReturn(0);
}

std::string EscapeTracker::outside_hint(bool crest) const {
  if (policy_ != EscapePolicy::kStop) return "";
  return crest ? " (over the crest's landward edge, the flume's end, water leaves: add -escaped_particles remove)"
               : " (-escaped_particles remove takes fluid that leaves out of the run instead)";
}

PetscErrorCode EscapeTracker::save_state(const CheckpointContext & /*ctx*/, H5State &state) {
  state.ints["escaped_removed"] = record_.removed;
  auto &ids = state.int_arrays["escaped_first_id"];
  auto &times = state.real_arrays["escaped_first_time"];
  auto &xs = state.real_arrays["escaped_first_x"];
  auto &ys = state.real_arrays["escaped_first_y"];
  for (const EscapedParticle &e : record_.first) {
    ids.push_back(e.id);
    times.push_back(e.time);
    xs.push_back(e.x);
    ys.push_back(e.y);
  }
  return 0;
}

PetscErrorCode EscapeTracker::restore_state(const CheckpointContext &ctx, const H5State &state) {
  PetscFunctionBeginUser;
  const std::string &path = ctx.path;
  record_ = EscapeRecord{};
  record_.removed = state_value_or(state, "escaped_removed", std::int64_t{0});
  const auto ids = state.int_arrays.find("escaped_first_id");
  if (ids == state.int_arrays.end()) PetscFunctionReturn(0);
  std::vector<double> times, xs, ys;
  PetscCall(state_value(state, "escaped_first_time", path, &times));
  PetscCall(state_value(state, "escaped_first_x", path, &xs));
  PetscCall(state_value(state, "escaped_first_y", path, &ys));
  PetscCheck(times.size() == ids->second.size() && xs.size() == times.size() && ys.size() == times.size(),
             PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "checkpoint %s: the escaped-particle arrays differ in length",
             path.c_str());
  for (std::size_t k = 0; k < times.size(); ++k) record_.first.push_back({times[k], ids->second[k], xs[k], ys[k]});
  PetscFunctionReturn(0);
}

PetscErrorCode EscapeTracker::remove(MPI_Comm comm, Particles &p, const DomainBox &box, PetscInt step, double t) {
  PetscFunctionBeginUser;
  this_step_ = 0;
  if (policy_ != EscapePolicy::kRemove) PetscFunctionReturn(0);
  local_.clear();
  remove_escaped_fluid(p, box, t, local_);
  PetscCall(gather_escaped(comm, local_, step_));
  if (step_.empty()) PetscFunctionReturn(0);
  this_step_ = static_cast<std::int64_t>(step_.size());
  record_.removed += this_step_;
  for (const EscapedParticle &e : step_) {
    if (record_.first.size() >= EscapeRecord::kFirstKept) break;
    record_.first.push_back(e);
    PetscCall(PetscPrintf(
        comm,
        "  step %" PetscInt_FMT
        ", t = %.6f s: fluid particle %lld left the domain at (%.4g, %.4g) m and was removed%s\n",
        step, t, static_cast<long long>(e.id), e.x, e.y,
        record_.first.size() == EscapeRecord::kFirstKept ? " (further removals: step_log.csv and summary.json)" : ""));
  }
  PetscFunctionReturn(0);
}

}  // namespace mpsflume
