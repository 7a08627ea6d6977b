#include "core/params.hpp"

#include <cmath>
#include <iterator>

#include "core/check_range.hpp"
#include "core/option_table.hpp"

namespace mpsflume {

namespace {
// Puts each {key, value} into PETSc's options database unless the user gave the key, so any
// one of a preset's choices can still be overridden and -options_view shows what a run used.
PetscErrorCode insert_unless_given(const char *const (*pairs)[2], std::size_t count) {
  PetscFunctionBeginUser;
  for (std::size_t k = 0; k < count; ++k) {
    PetscBool set = PETSC_FALSE;
    PetscCall(PetscOptionsHasName(nullptr, nullptr, pairs[k][0], &set));
    if (!set) PetscCall(PetscOptionsSetValue(nullptr, pairs[k][0], pairs[k][1]));
  }
  PetscFunctionReturn(0);
}

// A preset's source and the weight of its density term go together: a user who picks the
// source keeps the default weight with it.
PetscErrorCode insert_source_unless_given(const char *source, const char *relaxation) {
  PetscFunctionBeginUser;
  PetscBool source_set = PETSC_FALSE, relaxation_set = PETSC_FALSE;
  PetscCall(PetscOptionsHasName(nullptr, nullptr, "-ppe_source", &source_set));
  PetscCall(PetscOptionsHasName(nullptr, nullptr, "-ppe_relaxation", &relaxation_set));
  if (source_set) PetscFunctionReturn(0);
  PetscCall(PetscOptionsSetValue(nullptr, "-ppe_source", source));
  if (!relaxation_set) PetscCall(PetscOptionsSetValue(nullptr, "-ppe_relaxation", relaxation));
  PetscFunctionReturn(0);
}

// -mps_scheme enhanced and shifted (docs/theory.md, "Scheme presets"). enhanced: the choices
// that made the tank at rest quiet step by step and kept the validation cases running.
// shifted: a velocity projection that reads the velocity's divergence only (the mixed source
// with a vestigial density term), the corrected gradient, and Fickian shifting in place of the
// density term's job of keeping the particles spread, the measured set that kept the standing
// wave over ten periods (docs/validation.md, "A divergence source with shifting").
PetscErrorCode insert_scheme_preset(MPI_Comm comm) {
  PetscFunctionBeginUser;
  const char *schemes[] = {"paper", "enhanced", "shifted"};
  PetscInt scheme = 0;
  PetscOptionsBegin(comm, nullptr, "MPS scheme preset", nullptr);
  PetscCall(PetscOptionsEList(
      "-mps_scheme",
      "Preset of the scheme keys below, under any of them given by the user: paper (the seed "
      "paper's scheme with the collision model), enhanced (dynamic stabilisation and the "
      "higher-order Laplacian of Khayyer & Gotoh, the mixed source of Tanaka & Masunaga with "
      "ppe_relaxation 0.1) or shifted (the mixed source with ppe_relaxation 0.001, the gc "
      "gradient, Fickian shifting, collisions at 0.8 d0, dummy pressure, no clipping; docs/theory.md)",
      nullptr, schemes, 3, schemes[0], &scheme, nullptr));
  PetscOptionsEnd();
  if (scheme == 1) {
    static const char *const kEnhanced[][2] = {
        {"-stabilization", "ds"},
        {"-laplacian", "hl"},
    };
    PetscCall(insert_unless_given(kEnhanced, std::size(kEnhanced)));
    // The mixed source with a weak density term (gamma 0.1): the tank's step-to-step swing
    // halves again on top of ds and hl (docs/theory.md, "Scheme presets").
    PetscCall(insert_source_unless_given("mixed", "0.1"));
  } else if (scheme == 2) {
    static const char *const kShifted[][2] = {
        {"-pressure_gradient", "gc"},
        {"-particle_shifting", "fickian"},
        {"-particle_shifting_coefficient", "0.2"},
        {"-particle_shifting_max", "0.2"},
        {"-pressure_clip_negative", "false"},
        {"-free_surface", "auxiliary"},
        {"-dummy_pressure", "wall"},
        // The collision model kept, reaching further: on the surface both particles of a pair sit at
        // p = 0, so nothing but the collisions stops two of them closing in (docs/validation.md).
        {"-collision_distance", "0.8"},
    };
    PetscCall(insert_unless_given(kShifted, std::size(kShifted)));
    PetscCall(insert_source_unless_given("mixed", "0.001"));
  }
  PetscFunctionReturn(0);
}

// The MPS method's real and integer keys; the choices and the flag are read among them, where
// -help lists them (read_mps_params).
const OptionRow<MpsParams> kMpsKeys[] = {
    {{"-d0", "Initial particle spacing", "m", exclusive(0), kNoBound}, &MpsParams::d0},
    {{"-re_density", "Radius for number density and gradient", "d0", exclusive(1), exclusive(10)},
     &MpsParams::re_density},
    {{"-re_laplacian", "Radius for the Laplacian", "d0", exclusive(1), exclusive(10)}, &MpsParams::re_laplacian},
    {{"-beta", "Free-surface threshold: surface where n* < beta n0", "-", exclusive(0), exclusive(1)},
     &MpsParams::beta},
    {{"-density", "Fluid density rho", "kg/m^3", exclusive(0), kNoBound}, &MpsParams::density},
    {{"-viscosity", "Kinematic (eddy) viscosity nu", "m^2/s", inclusive(0), kNoBound}, &MpsParams::viscosity},
    {{"-gravity", "Gravitational acceleration, acting in -y", "m/s^2", inclusive(0), kNoBound}, &MpsParams::gravity},
    {{"-gc_min_eigen_ratio",
      "gc: smallest over largest eigenvalue of the moment matrix below which the plain eq. 3 coefficient is used "
      "instead of its inverse",
      "-", inclusive(0), exclusive(1)},
     &MpsParams::gc_min_eigen_ratio},
    {{"-collision_distance", "Collision model: particles closer than this are pushed apart (0: off)", "d0",
      inclusive(0), inclusive(1)},
     &MpsParams::collision_distance},
    {{"-collision_restitution", "Collision model restitution coefficient", "-", inclusive(0), inclusive(1)},
     &MpsParams::collision_restitution},
    {{"-ds_distance", "Dynamic stabilisation: pairs closer than d_DS are pushed apart", "d0", exclusive(0),
      inclusive(1)},
     &MpsParams::ds_distance},
    {{"-ds_coefficient",
      "Dynamic stabilisation: share of the shortfall d_DS - r that a pair's correction restores over one step", "-",
      exclusive(0), inclusive(1)},
     &MpsParams::ds_coefficient},
    {{"-particle_shifting_coefficient", "Particle shifting: A of the shift -A d0^2 <grad C> (stable below about 0.41)",
      "-", exclusive(0), inclusive(0.4)},
     &MpsParams::particle_shifting_coefficient},
    {{"-particle_shifting_max", "Particle shifting: largest shift of a particle in one step", "d0", exclusive(0),
      inclusive(0.5)},
     &MpsParams::particle_shifting_max},
    {{"-free_surface_asymmetry",
      "auxiliary: a particle with n* < beta n0 is on the surface when its neighbourhood asymmetry is at least this "
      "share of a flat surface's",
      "-", exclusive(0), exclusive(1)},
     &MpsParams::free_surface_asymmetry},
    // Its bound beta holds only under -free_surface auxiliary: checked apart (read_mps_params).
    {{"-free_surface_beta_min",
      "auxiliary: surface whatever the asymmetry where n* < beta_min n0 (sparse spray, one-particle filaments; "
      "with -free_surface auxiliary also <= beta)",
      "-", exclusive(0), exclusive(1)},
     &MpsParams::free_surface_beta_min},
    {{"-ppe_relaxation",
      "Relaxation factor of the density term of the standard and mixed sources, not used by hs, hs_ecs (1: the "
      "paper's eq. 11 as written)",
      "-", exclusive(0), inclusive(1)},
     &MpsParams::ppe_relaxation},
    {{"-ppe_compressibility", "Artificial compressibility kappa on the Poisson diagonal", "1/Pa", inclusive(0),
      exclusive(1e-3)},
     &MpsParams::ppe_compressibility},
    {{"-neighbor_skin", "Extra neighbour search radius covering one step's motion", "d0", inclusive(0), inclusive(2)},
     &MpsParams::neighbor_skin},
    {{"-sort_interval", "Steps between reorderings of each rank's particles by cell, for memory locality (0: never)",
      "steps", inclusive(0), kNoBound},
     &MpsParams::sort_interval},
    {{"-max_particles", "Largest number of particles a case may build (fluid, wall and dummy)", "-", inclusive(1),
      kNoBound},
     &MpsParams::max_particles},
    // A quarter spacing keeps nudged neighbours from overlapping; larger offsets are a
    // different start, not round-off.
    {{"-perturb_positions", "Largest random offset of each fluid particle's start x and y (0: the lattice)", "m",
      inclusive(0), inclusive_of("0.25 d0")},
     &MpsParams::perturb_positions,
     [](const MpsParams &p) {
       return BoundValues{NAN, 0.25 * p.d0};
     }},
    {{"-perturb_seed", "Seed of the start offsets; the same seed gives the same offsets on any number of ranks", "-",
      inclusive(0), kNoBound},
     &MpsParams::perturb_seed},
};
}  // namespace

PetscErrorCode read_mps_params(MPI_Comm comm, MpsParams &p) {
  PetscFunctionBeginUser;
  PetscCall(insert_scheme_preset(comm));
  PetscBool clip = p.clip_negative_pressure ? PETSC_TRUE : PETSC_FALSE;
  const char *grad_forms[] = {"min", "plain", "symmetric", "cmps", "gc"};
  const char *sources[] = {"standard", "mixed", "hs", "hs_ecs"};
  PetscInt source = static_cast<PetscInt>(p.ppe_source);
  const char *laplacians[] = {"standard", "hl"};
  PetscInt laplacian = static_cast<PetscInt>(p.laplacian);
  const char *stabilizations[] = {"collision", "ds", "none"};
  const char *surface_rules[] = {"number_density", "auxiliary"};
  const char *ds_references[] = {"fixed", "local"};
  PetscInt ds_reference = static_cast<PetscInt>(p.ds_reference);
  PetscInt grad = static_cast<PetscInt>(p.gradient);
  PetscInt stabilization = static_cast<PetscInt>(p.stabilization);
  PetscInt surface_rule = static_cast<PetscInt>(p.free_surface);
  PetscOptionsBegin(comm, nullptr, "MPS method", nullptr);
  PetscCall(read_option(PetscOptionsObject, kMpsKeys, &MpsParams::d0, p));
  PetscCall(read_option(PetscOptionsObject, kMpsKeys, &MpsParams::re_density, p));
  PetscCall(read_option(PetscOptionsObject, kMpsKeys, &MpsParams::re_laplacian, p));
  PetscCall(read_option(PetscOptionsObject, kMpsKeys, &MpsParams::beta, p));
  PetscCall(read_option(PetscOptionsObject, kMpsKeys, &MpsParams::density, p));
  PetscCall(read_option(PetscOptionsObject, kMpsKeys, &MpsParams::viscosity, p));
  PetscCall(read_option(PetscOptionsObject, kMpsKeys, &MpsParams::gravity, p));
  PetscCall(PetscOptionsEList(
      "-pressure_gradient",
      "Gradient form: min (p_i replaced by the local minimum, repulsive), plain, symmetric (p_i + p_j, momentum-conserving), cmps (Khayyer & Gotoh 2008: p_i + p_j less both local minima, momentum-conserving and repulsive) or gc (Khayyer & Gotoh 2011: plain with the corrective matrix, exact for linear fields)",
      nullptr, grad_forms, 5, grad_forms[grad], &grad, nullptr));
  PetscCall(read_option(PetscOptionsObject, kMpsKeys, &MpsParams::gc_min_eigen_ratio, p));
  PetscCall(PetscOptionsBool("-pressure_clip_negative", "Set negative pressures from the solve to zero", nullptr, clip,
                             &clip, nullptr));
  const char *dummy_pressures[] = {"none", "wall"};
  PetscInt dummy_pressure = static_cast<PetscInt>(p.dummy_pressure);
  PetscCall(PetscOptionsEList(
      "-dummy_pressure",
      "Pressure of the dummy rows behind the walls, summed by the pressure gradient: none (they carry none, the paper) or wall (the weighted mean of the wall particles within re_density, each plus rho g times the dummy's depth below it)",
      nullptr, dummy_pressures, 2, dummy_pressures[dummy_pressure], &dummy_pressure, nullptr));
  p.dummy_pressure = static_cast<DummyPressure>(dummy_pressure);
  PetscCall(read_option(PetscOptionsObject, kMpsKeys, &MpsParams::collision_distance, p));
  PetscCall(read_option(PetscOptionsObject, kMpsKeys, &MpsParams::collision_restitution, p));
  PetscCall(PetscOptionsEList(
      "-stabilization",
      "Pairwise stabilisation after the explicit stage: collision (the collision model, -collision_*), ds (dynamic stabilisation, Tsuruta, Khayyer & Gotoh 2013, -ds_*) or none",
      nullptr, stabilizations, 3, stabilizations[stabilization], &stabilization, nullptr));
  PetscCall(read_option(PetscOptionsObject, kMpsKeys, &MpsParams::ds_distance, p));
  PetscCall(read_option(PetscOptionsObject, kMpsKeys, &MpsParams::ds_coefficient, p));
  PetscCall(PetscOptionsEList(
      "-ds_reference",
      "Dynamic stabilisation: what d_DS is a share of: fixed (d0) or local (each pair's local spacing, the smaller of its two particles' second-nearest neighbour distances, capped at d0; a uniformly strained lattice is left alone)",
      nullptr, ds_references, 2, ds_references[ds_reference], &ds_reference, nullptr));
  const char *shiftings[] = {"none", "fickian", "optimized"};
  PetscCall(PetscOptionsEList(
      "-particle_shifting",
      "Particle shifting after the corrector: none, fickian (Lind et al. 2012: down the concentration gradient, tangential at the free surface) or optimized (Khayyer et al. 2017: tangential also just below the surface)",
      nullptr, shiftings, 3, shiftings[p.particle_shifting], &p.particle_shifting, nullptr));
  PetscCall(read_option(PetscOptionsObject, kMpsKeys, &MpsParams::particle_shifting_coefficient, p));
  PetscCall(read_option(PetscOptionsObject, kMpsKeys, &MpsParams::particle_shifting_max, p));
  PetscCall(PetscOptionsEList(
      "-free_surface",
      "Free-surface detection: number_density (n* < beta n0) or auxiliary (n* < beta n0 with an asymmetric neighbourhood, or n* < free_surface_beta_min n0)",
      nullptr, surface_rules, 2, surface_rules[surface_rule], &surface_rule, nullptr));
  PetscCall(read_option(PetscOptionsObject, kMpsKeys, &MpsParams::free_surface_asymmetry, p));
  PetscCall(read_option(PetscOptionsObject, kMpsKeys, &MpsParams::free_surface_beta_min, p));
  PetscCall(PetscOptionsEList(
      "-ppe_source",
      "Poisson source term: standard (the paper's eq. 11), mixed (divergence + relaxed density), hs (Khayyer & Gotoh 2009: rate of the number density) or hs_ecs (hs + Khayyer & Gotoh 2011's error-compensating terms)",
      nullptr, sources, 4, sources[source], &source, nullptr));
  PetscCall(read_option(PetscOptionsObject, kMpsKeys, &MpsParams::ppe_relaxation, p));
  PetscCall(read_option(PetscOptionsObject, kMpsKeys, &MpsParams::ppe_compressibility, p));
  PetscCall(PetscOptionsEList(
      "-laplacian",
      "Laplacian of the Poisson matrix and the viscous term: standard (the paper's eq. 6) or hl (Khayyer & Gotoh 2010, pair weight re/r^3)",
      nullptr, laplacians, 2, laplacians[laplacian], &laplacian, nullptr));
  PetscCall(read_option(PetscOptionsObject, kMpsKeys, &MpsParams::neighbor_skin, p));
  PetscCall(read_option(PetscOptionsObject, kMpsKeys, &MpsParams::sort_interval, p));
  PetscCall(read_option(PetscOptionsObject, kMpsKeys, &MpsParams::max_particles, p));
  PetscOptionsEnd();
  PetscOptionsBegin(comm, nullptr, "Start positions (validation ensembles)", nullptr);
  PetscCall(read_option(PetscOptionsObject, kMpsKeys, &MpsParams::perturb_positions, p));
  PetscCall(read_option(PetscOptionsObject, kMpsKeys, &MpsParams::perturb_seed, p));
  PetscOptionsEnd();
  p.gradient = static_cast<GradientForm>(grad);
  p.stabilization = static_cast<Stabilization>(stabilization);
  p.ds_reference = static_cast<DsReference>(ds_reference);
  p.free_surface = static_cast<FreeSurfaceRule>(surface_rule);
  p.clip_negative_pressure = clip == PETSC_TRUE;
  p.ppe_source = static_cast<PpeSource>(source);
  p.laplacian = static_cast<LaplacianForm>(laplacian);
  PetscCall(check_options(comm, kMpsKeys, p));
  // Only where the rule reads it: a lowered -beta alone must not trip over this default.
  if (p.free_surface == FreeSurfaceRule::kAuxiliary)
    MPSFLUME_CHECK_RANGE(comm, p.free_surface_beta_min <= p.beta, "-free_surface_beta_min", p.free_surface_beta_min,
                         "free_surface_beta_min <= beta = %g with -free_surface auxiliary", p.beta);
  PetscFunctionReturn(0);
}

namespace {
const OptionRow<TimeParams> kTimeKeys[] = {
    {{"-end_time", "Simulated end time", "s", exclusive(0), kNoBound}, &TimeParams::end_time},
    {{"-courant", "Courant number: dt <= courant d0 / max|u|", "-", exclusive(0), inclusive(1)}, &TimeParams::courant},
    {{"-dt_max", "Largest time step, a ceiling: the spacing's cap (-dt_max_courant) may be lower", "s", exclusive(0),
      kNoBound},
     &TimeParams::dt_max},
    {{"-dt_max_courant",
      "Step cap that follows the spacing: dt <= dt_max_courant d0 / U, U = 2 sqrt(g D) for water D deep (the drop: "
      "its rim's start speed; large: -dt_max alone)",
      "-", exclusive(0), kNoBound},
     &TimeParams::dt_max_courant},
    // dt_max >= dt_min is checked on dt_min, the key a user lowers to let a run go on.
    {{"-dt_min", "Smallest time step before the run stops as collapsed", "s", exclusive(0), inclusive_of("dt_max")},
     &TimeParams::dt_min,
     [](const TimeParams &p) {
       return BoundValues{NAN, p.dt_max};
     }},
    {{"-max_steps", "Stop after this many steps (-1: until end_time)", "steps", inclusive(-1), kNoBound},
     &TimeParams::max_steps},
};
}  // namespace

PetscErrorCode read_time_params(MPI_Comm comm, TimeParams &p) {
  PetscFunctionBeginUser;
  PetscOptionsBegin(comm, nullptr, "Time stepping", nullptr);
  PetscCall(read_options(PetscOptionsObject, kTimeKeys, p));
  PetscOptionsEnd();
  PetscCall(check_options(comm, kTimeKeys, p));
  PetscFunctionReturn(0);
}

namespace {
// -output_dir and -output_overwrite, a string and a flag, are read among these (read_output_params).
const OptionRow<OutputParams> kOutputKeys[] = {
    {{"-output_interval", "Simulated time between particle outputs (0: none)", "s", inclusive(0), kNoBound},
     &OutputParams::output_interval},
    {{"-log_interval", "Steps between progress lines on the terminal", "steps", inclusive(1), kNoBound},
     &OutputParams::log_interval},
};
}  // namespace

PetscErrorCode read_output_params(MPI_Comm comm, const std::string &case_name, OutputParams &p) {
  PetscFunctionBeginUser;
  char dir[PETSC_MAX_PATH_LEN];
  const std::string fallback = "output/" + case_name;
  PetscCall(PetscStrncpy(dir, fallback.c_str(), sizeof(dir)));
  PetscBool overwrite = p.overwrite ? PETSC_TRUE : PETSC_FALSE;
  PetscOptionsBegin(comm, nullptr, "Output", nullptr);
  PetscCall(PetscOptionsString("-output_dir", "Directory for this run's output (default output/<case name>)", nullptr,
                               dir, dir, sizeof(dir), nullptr));
  PetscCall(read_option(PetscOptionsObject, kOutputKeys, &OutputParams::output_interval, p));
  PetscCall(PetscOptionsBool("-output_overwrite", "Allow replacing the output of an earlier run in output_dir", nullptr,
                             overwrite, &overwrite, nullptr));
  PetscCall(read_option(PetscOptionsObject, kOutputKeys, &OutputParams::log_interval, p));
  PetscOptionsEnd();
  p.output_dir = dir;
  p.overwrite = overwrite == PETSC_TRUE;
  PetscCall(check_options(comm, kOutputKeys, p));
  PetscCheck(!p.output_dir.empty(), comm, PETSC_ERR_ARG_WRONG, "Option -output_dir must not be empty");
  PetscFunctionReturn(0);
}

namespace {
// -balance_weights, an array of three, keeps its own checks (read_decomposition_params).
const OptionRow<DecompositionParams> kDecompositionKeys[] = {
    {{"-block_cells", "Side of a partition block", "neighbour cells", inclusive(1), inclusive(64)},
     &DecompositionParams::block_cells},
    {{"-balance_interval", "Steps between load-imbalance checks", "steps", inclusive(1), kNoBound},
     &DecompositionParams::balance_interval},
    {{"-balance_threshold", "Repartition when max/mean work exceeds this", "-", exclusive(1), kNoBound},
     &DecompositionParams::balance_threshold},
};
}  // namespace

PetscErrorCode read_decomposition_params(MPI_Comm comm, DecompositionParams &p) {
  PetscFunctionBeginUser;
  // Outside the options block, which is a scope of its own.
  PetscInt weights[3] = {p.weight_fluid, p.weight_wall, p.weight_dummy}, n_weights = 3;
  PetscBool weights_set = PETSC_FALSE;
  PetscOptionsBegin(comm, nullptr, "Domain decomposition", nullptr);
  PetscCall(read_options(PetscOptionsObject, kDecompositionKeys, p));
  PetscCall(PetscOptionsIntArray("-balance_weights",
                                 "Work of a fluid, wall and dummy particle for partitioning and the imbalance, "
                                 "3 integers 0 to 1000, fluid >= 1 (default 10,4,1)",
                                 nullptr, weights, &n_weights, &weights_set));
  PetscOptionsEnd();
  PetscCheck(!weights_set || n_weights == 3, comm, PETSC_ERR_ARG_SIZ,
             "Option -balance_weights takes 3 values (fluid,wall,dummy), %d given", static_cast<int>(n_weights));
  MPSFLUME_CHECK_RANGE(comm, weights[0] >= 1 && weights[0] <= 1000, "-balance_weights (fluid)", weights[0],
                       "1 <= fluid <= 1000");
  MPSFLUME_CHECK_RANGE(comm, weights[1] >= 0 && weights[1] <= 1000, "-balance_weights (wall)", weights[1],
                       "0 <= wall <= 1000");
  MPSFLUME_CHECK_RANGE(comm, weights[2] >= 0 && weights[2] <= 1000, "-balance_weights (dummy)", weights[2],
                       "0 <= dummy <= 1000");
  p.weight_fluid = weights[0];
  p.weight_wall = weights[1];
  p.weight_dummy = weights[2];
  PetscCall(check_options(comm, kDecompositionKeys, p));
  PetscFunctionReturn(0);
}

namespace {
const OptionRow<CheckpointParams> kCheckpointKeys[] = {
    {{"-checkpoint_interval", "Simulated time between checkpoints (0: off)", "s", inclusive(0), kNoBound},
     &CheckpointParams::interval},
    {{"-checkpoint_wall_interval", "Wall-clock time between checkpoints (0: off)", "s", inclusive(0), kNoBound},
     &CheckpointParams::wall_interval},
};
}  // namespace

PetscErrorCode read_checkpoint_params(MPI_Comm comm, CheckpointParams &p) {
  PetscFunctionBeginUser;
  char path[PETSC_MAX_PATH_LEN] = "";
  PetscBool restart_set = PETSC_FALSE;
  PetscOptionsBegin(comm, nullptr, "Checkpoint and restart", nullptr);
  PetscCall(read_options(PetscOptionsObject, kCheckpointKeys, p));
  PetscCall(PetscOptionsString("-restart", "Continue the run from this checkpoint file (checkpoint_NNNNNN.h5)", nullptr,
                               path, path, sizeof(path), &restart_set));
  PetscOptionsEnd();
  p.restart = restart_set ? path : "";
  PetscCall(check_options(comm, kCheckpointKeys, p));
  PetscCheck(!restart_set || path[0] != '\0', comm, PETSC_ERR_ARG_WRONG,
             "Option -restart needs a checkpoint file name");
  PetscFunctionReturn(0);
}

PetscErrorCode check_particle_budget(MPI_Comm comm, const MpsParams &mps, double width, double height,
                                     const char *what) {
  PetscFunctionBeginUser;
  // In double: the count of a mistyped case may exceed every integer type.
  const double nodes = (width / mps.d0 + 1) * (height / mps.d0 + 1);
  PetscCheck(std::isfinite(nodes) && nodes <= static_cast<double>(mps.max_particles), comm, PETSC_ERR_ARG_OUTOFRANGE,
             "The %s, %g m x %g m with walls and dummy rows, needs about %.3g particles at -d0 %g, more than "
             "-max_particles %" PetscInt_FMT ": use a larger -d0, a smaller geometry, or raise -max_particles",
             what, width, height, nodes, mps.d0, mps.max_particles);
  PetscFunctionReturn(0);
}

}  // namespace mpsflume
