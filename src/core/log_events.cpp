#include "core/log_events.hpp"

namespace mpsflume {

namespace {

// A second Simulation in one process (the unknown-key hint reads the options again) finds
// the stages registered: it takes them, where registering twice is an error.
PetscErrorCode stage(const char *name, PetscLogStage *id) {
  PetscFunctionBeginUser;
  PetscCall(PetscLogStageGetId(name, id));
  if (*id < 0) PetscCall(PetscLogStageRegister(name, id));
  PetscFunctionReturn(0);
}

}  // namespace

PetscErrorCode register_log_events(LogEvents &e) {
  PetscFunctionBeginUser;
  PetscCall(PetscClassIdRegister("mpsflume", &e.class_id));
  PetscCall(stage("Setup", &e.stage_setup));
  PetscCall(stage("TimeLoop", &e.stage_loop));
  PetscCall(stage("Output", &e.stage_output));
  PetscCall(PetscLogEventRegister("Migrate", e.class_id, &e.migrate));
  PetscCall(PetscLogEventRegister("Ghosts", e.class_id, &e.ghosts));
  PetscCall(PetscLogEventRegister("NeighborSearch", e.class_id, &e.neighbors));
  PetscCall(PetscLogEventRegister("ExplicitStage", e.class_id, &e.explicit_stage));
  PetscCall(PetscLogEventRegister("NumberDensity", e.class_id, &e.number_density));
  PetscCall(PetscLogEventRegister("PPEAssemble", e.class_id, &e.assemble));
  PetscCall(PetscLogEventRegister("PPESetup", e.class_id, &e.ppe_setup));
  PetscCall(PetscLogEventRegister("PPESolve", e.class_id, &e.ppe_solve));
  PetscCall(PetscLogEventRegister("Correct", e.class_id, &e.correct));
  PetscCall(PetscLogEventRegister("Output", e.class_id, &e.output));
  PetscCall(PetscLogEventRegister("Rebalance", e.class_id, &e.balance));
  PetscCall(PetscLogEventRegister("SortByCell", e.class_id, &e.sort));
  PetscFunctionReturn(0);
}

}  // namespace mpsflume
