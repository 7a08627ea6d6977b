#include "core/params.hpp"

#include <cmath>

#include "core/check_range.hpp"
#include "core/integer_options.hpp"

namespace mpsflume {

namespace {
// -mps_scheme enhanced: the choices that made the tank at rest quiet step by step and keep
// the validation cases running (docs/theory.md, "Scheme presets"). They go into PETSc's
// options database under the user's own keys, so any one of them can still be overridden
// and -options_view shows what a run used.
PetscErrorCode insert_scheme_preset(MPI_Comm comm) {
  PetscFunctionBeginUser;
  const char *schemes[] = {"paper", "enhanced"};
  PetscInt scheme = 0;
  PetscOptionsBegin(comm, nullptr, "MPS scheme preset", nullptr);
  PetscCall(PetscOptionsEList("-mps_scheme",
                              "Preset of the scheme keys below, under any of them given by the user: paper (the seed "
                              "paper's scheme with the collision model) or enhanced (dynamic stabilisation and the "
                              "higher-order Laplacian of Khayyer & Gotoh, the mixed source of Tanaka & Masunaga with "
                              "ppe_relaxation 0.1)",
                              nullptr, schemes, 2, schemes[0], &scheme, nullptr));
  PetscOptionsEnd();
  if (scheme == 0) PetscFunctionReturn(0);
  static const char *const kEnhanced[][2] = {
      {"-stabilization", "ds"},
      {"-laplacian", "hl"},
  };
  for (const auto &kv : kEnhanced) {
    PetscBool set = PETSC_FALSE;
    PetscCall(PetscOptionsHasName(nullptr, nullptr, kv[0], &set));
    if (!set) PetscCall(PetscOptionsSetValue(nullptr, kv[0], kv[1]));
  }
  // The mixed source with a weak density term (gamma 0.1): the tank's step-to-step swing
  // halves again on top of ds and hl (docs/theory.md, "Scheme presets"). The gamma belongs
  // to the preset's source: a user who picks the source keeps the default gamma with it.
  PetscBool source_set = PETSC_FALSE, relaxation_set = PETSC_FALSE;
  PetscCall(PetscOptionsHasName(nullptr, nullptr, "-ppe_source", &source_set));
  PetscCall(PetscOptionsHasName(nullptr, nullptr, "-ppe_relaxation", &relaxation_set));
  if (!source_set) {
    PetscCall(PetscOptionsSetValue(nullptr, "-ppe_source", "mixed"));
    if (!relaxation_set) PetscCall(PetscOptionsSetValue(nullptr, "-ppe_relaxation", "0.1"));
  }
  PetscFunctionReturn(0);
}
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
  PetscCall(PetscOptionsReal("-d0", "Initial particle spacing [m], > 0", nullptr, p.d0, &p.d0, nullptr));
  PetscCall(PetscOptionsReal("-re_density", "Radius for number density and gradient [d0], 1 < re < 10", nullptr, p.re_density, &p.re_density, nullptr));
  PetscCall(PetscOptionsReal("-re_laplacian", "Radius for the Laplacian [d0], 1 < re < 10", nullptr, p.re_laplacian, &p.re_laplacian, nullptr));
  PetscCall(PetscOptionsReal("-beta", "Free-surface threshold: surface where n* < beta n0 [-], 0 < beta < 1", nullptr, p.beta, &p.beta, nullptr));
  PetscCall(PetscOptionsReal("-density", "Fluid density rho [kg/m^3], > 0", nullptr, p.density, &p.density, nullptr));
  PetscCall(PetscOptionsReal("-viscosity", "Kinematic (eddy) viscosity nu [m^2/s], >= 0", nullptr, p.viscosity, &p.viscosity, nullptr));
  PetscCall(PetscOptionsReal("-gravity", "Gravitational acceleration, acting in -y [m/s^2], >= 0", nullptr, p.gravity, &p.gravity, nullptr));
  PetscCall(PetscOptionsEList("-pressure_gradient", "Gradient form: min (p_i replaced by the local minimum, repulsive), plain, symmetric (p_i + p_j, momentum-conserving), cmps (Khayyer & Gotoh 2008: p_i + p_j less both local minima, momentum-conserving and repulsive) or gc (Khayyer & Gotoh 2011: plain with the corrective matrix, exact for linear fields)", nullptr, grad_forms, 5, grad_forms[grad], &grad, nullptr));
  PetscCall(PetscOptionsReal("-gc_min_eigen_ratio", "gc: smallest over largest eigenvalue of the moment matrix below which the plain eq. 3 coefficient is used instead of its inverse [-], 0 <= ratio < 1", nullptr, p.gc_min_eigen_ratio, &p.gc_min_eigen_ratio, nullptr));
  PetscCall(PetscOptionsBool("-pressure_clip_negative", "Set negative pressures from the solve to zero", nullptr, clip, &clip, nullptr));
  PetscCall(PetscOptionsReal("-collision_distance", "Collision model: particles closer than this are pushed apart [d0], 0 (off) to 1", nullptr, p.collision_distance, &p.collision_distance, nullptr));
  PetscCall(PetscOptionsReal("-collision_restitution", "Collision model restitution coefficient [-], 0 to 1", nullptr, p.collision_restitution, &p.collision_restitution, nullptr));
  PetscCall(PetscOptionsEList("-stabilization", "Pairwise stabilisation after the explicit stage: collision (the collision model, -collision_*), ds (dynamic stabilisation, Tsuruta, Khayyer & Gotoh 2013, -ds_*) or none", nullptr, stabilizations, 3, stabilizations[stabilization], &stabilization, nullptr));
  PetscCall(PetscOptionsReal("-ds_distance", "Dynamic stabilisation: pairs closer than d_DS are pushed apart [d0], 0 < d_DS <= 1", nullptr, p.ds_distance, &p.ds_distance, nullptr));
  PetscCall(PetscOptionsReal("-ds_coefficient", "Dynamic stabilisation: share of the shortfall d_DS - r that a pair's correction restores over one step [-], 0 < c <= 1", nullptr, p.ds_coefficient, &p.ds_coefficient, nullptr));
  PetscCall(PetscOptionsEList("-ds_reference", "Dynamic stabilisation: what d_DS is a share of: fixed (d0) or local (each pair's local spacing, the smaller of its two particles' second-nearest neighbour distances, capped at d0; a uniformly strained lattice is left alone)", nullptr, ds_references, 2, ds_references[ds_reference], &ds_reference, nullptr));
  const char *shiftings[] = {"none", "fickian", "optimized"};
  PetscCall(PetscOptionsEList("-particle_shifting", "Particle shifting after the corrector: none, fickian (Lind et al. 2012: down the concentration gradient, tangential at the free surface) or optimized (Khayyer et al. 2017: tangential also just below the surface)", nullptr, shiftings, 3, shiftings[p.particle_shifting], &p.particle_shifting, nullptr));
  PetscCall(PetscOptionsReal("-particle_shifting_coefficient", "Particle shifting: A of the shift -A d0^2 <grad C> [-], 0 < A <= 0.4 (stable below about 0.41)", nullptr, p.particle_shifting_coefficient, &p.particle_shifting_coefficient, nullptr));
  PetscCall(PetscOptionsReal("-particle_shifting_max", "Particle shifting: largest shift of a particle in one step [d0], 0 < max <= 0.5", nullptr, p.particle_shifting_max, &p.particle_shifting_max, nullptr));
  PetscCall(PetscOptionsEList("-free_surface", "Free-surface detection: number_density (n* < beta n0) or auxiliary (n* < beta n0 with an asymmetric neighbourhood, or n* < free_surface_beta_min n0)", nullptr, surface_rules, 2, surface_rules[surface_rule], &surface_rule, nullptr));
  PetscCall(PetscOptionsReal("-free_surface_asymmetry", "auxiliary: a particle with n* < beta n0 is on the surface when its neighbourhood asymmetry is at least this share of a flat surface's [-], 0 < alpha < 1", nullptr, p.free_surface_asymmetry, &p.free_surface_asymmetry, nullptr));
  PetscCall(PetscOptionsReal("-free_surface_beta_min", "auxiliary: surface whatever the asymmetry where n* < beta_min n0 (sparse spray, one-particle filaments) [-], 0 < beta_min <= beta", nullptr, p.free_surface_beta_min, &p.free_surface_beta_min, nullptr));
  PetscCall(PetscOptionsEList("-ppe_source", "Poisson source term: standard (the paper's eq. 11), mixed (divergence + relaxed density), hs (Khayyer & Gotoh 2009: rate of the number density) or hs_ecs (hs + Khayyer & Gotoh 2011's error-compensating terms)", nullptr, sources, 4, sources[source], &source, nullptr));
  PetscCall(PetscOptionsReal("-ppe_relaxation", "Relaxation factor of the density term of the standard and mixed sources (not used by hs, hs_ecs) [-], 0 < gamma <= 1 (1: the paper's eq. 11 as written)", nullptr, p.ppe_relaxation, &p.ppe_relaxation, nullptr));
  PetscCall(PetscOptionsReal("-ppe_compressibility", "Artificial compressibility kappa on the Poisson diagonal [1/Pa], >= 0", nullptr, p.ppe_compressibility, &p.ppe_compressibility, nullptr));
  PetscCall(PetscOptionsEList("-laplacian", "Laplacian of the Poisson matrix and the viscous term: standard (the paper's eq. 6) or hl (Khayyer & Gotoh 2010, pair weight re/r^3)", nullptr, laplacians, 2, laplacians[laplacian], &laplacian, nullptr));
  PetscCall(PetscOptionsReal("-neighbor_skin", "Extra neighbour search radius covering one step's motion [d0], 0 to 2", nullptr, p.neighbor_skin, &p.neighbor_skin, nullptr));
  PetscCall(options_int(PetscOptionsObject, "-sort_interval", "Steps between reorderings of each rank's particles by cell, for memory locality (0: never), >= 0", nullptr, p.sort_interval, &p.sort_interval, nullptr));
  PetscCall(options_int(PetscOptionsObject, "-max_particles", "Largest number of particles a case may build (fluid, wall and dummy) [-], >= 1", nullptr, p.max_particles, &p.max_particles, nullptr));
  PetscOptionsEnd();
  PetscOptionsBegin(comm, nullptr, "Start positions (validation ensembles)", nullptr);
  PetscCall(PetscOptionsReal("-perturb_positions", "Largest random offset of each fluid particle's start x and y [m], 0 (the lattice) <= eps <= 0.25 d0", nullptr, p.perturb_positions, &p.perturb_positions, nullptr));
  PetscCall(options_int(PetscOptionsObject, "-perturb_seed", "Seed of the start offsets; the same seed gives the same offsets on any number of ranks [-], >= 0", nullptr, p.perturb_seed, &p.perturb_seed, nullptr));
  PetscOptionsEnd();
  p.gradient = static_cast<GradientForm>(grad);
  p.stabilization = static_cast<Stabilization>(stabilization);
  p.ds_reference = static_cast<DsReference>(ds_reference);
  p.free_surface = static_cast<FreeSurfaceRule>(surface_rule);
  p.clip_negative_pressure = clip == PETSC_TRUE;
  p.ppe_source = static_cast<PpeSource>(source);
  p.laplacian = static_cast<LaplacianForm>(laplacian);
  MPSFLUME_CHECK_RANGE(comm, p.d0 > 0 && std::isfinite(p.d0), "-d0", p.d0, "d0 > 0");
  MPSFLUME_CHECK_RANGE(comm, p.re_density > 1 && p.re_density < 10, "-re_density", p.re_density, "1 < re_density < 10");
  MPSFLUME_CHECK_RANGE(comm, p.re_laplacian > 1 && p.re_laplacian < 10, "-re_laplacian", p.re_laplacian, "1 < re_laplacian < 10");
  MPSFLUME_CHECK_RANGE(comm, p.beta > 0 && p.beta < 1, "-beta", p.beta, "0 < beta < 1");
  MPSFLUME_CHECK_RANGE(comm, p.density > 0 && std::isfinite(p.density), "-density", p.density, "density > 0");
  MPSFLUME_CHECK_RANGE(comm, p.viscosity >= 0 && std::isfinite(p.viscosity), "-viscosity", p.viscosity, "viscosity >= 0");
  MPSFLUME_CHECK_RANGE(comm, p.gravity >= 0 && std::isfinite(p.gravity), "-gravity", p.gravity, "gravity >= 0");
  MPSFLUME_CHECK_RANGE(comm, p.collision_distance >= 0 && p.collision_distance <= 1, "-collision_distance", p.collision_distance, "0 <= collision_distance <= 1");
  MPSFLUME_CHECK_RANGE(comm, p.collision_restitution >= 0 && p.collision_restitution <= 1, "-collision_restitution", p.collision_restitution, "0 <= collision_restitution <= 1");
  MPSFLUME_CHECK_RANGE(comm, p.ds_distance > 0 && p.ds_distance <= 1, "-ds_distance", p.ds_distance, "0 < ds_distance <= 1");
  MPSFLUME_CHECK_RANGE(comm, p.ds_coefficient > 0 && p.ds_coefficient <= 1, "-ds_coefficient", p.ds_coefficient, "0 < ds_coefficient <= 1");
  MPSFLUME_CHECK_RANGE(comm, p.gc_min_eigen_ratio >= 0 && p.gc_min_eigen_ratio < 1, "-gc_min_eigen_ratio", p.gc_min_eigen_ratio, "0 <= gc_min_eigen_ratio < 1");
  MPSFLUME_CHECK_RANGE(comm, p.free_surface_asymmetry > 0 && p.free_surface_asymmetry < 1, "-free_surface_asymmetry", p.free_surface_asymmetry, "0 < free_surface_asymmetry < 1");
  MPSFLUME_CHECK_RANGE(comm, p.free_surface_beta_min > 0 && p.free_surface_beta_min < 1, "-free_surface_beta_min", p.free_surface_beta_min, "0 < free_surface_beta_min < 1");
  // Only where the rule reads it: a lowered -beta alone must not trip over this default.
  if (p.free_surface == FreeSurfaceRule::kAuxiliary)
    MPSFLUME_CHECK_RANGE(comm, p.free_surface_beta_min <= p.beta, "-free_surface_beta_min", p.free_surface_beta_min,
                         "free_surface_beta_min <= beta = %g with -free_surface auxiliary", p.beta);
  MPSFLUME_CHECK_RANGE(comm, p.particle_shifting_coefficient > 0 && p.particle_shifting_coefficient <= 0.4,
                       "-particle_shifting_coefficient", p.particle_shifting_coefficient,
                       "0 < particle_shifting_coefficient <= 0.4");
  MPSFLUME_CHECK_RANGE(comm, p.particle_shifting_max > 0 && p.particle_shifting_max <= 0.5, "-particle_shifting_max",
                       p.particle_shifting_max, "0 < particle_shifting_max <= 0.5");
  MPSFLUME_CHECK_RANGE(comm, p.ppe_relaxation > 0 && p.ppe_relaxation <= 1, "-ppe_relaxation", p.ppe_relaxation, "0 < ppe_relaxation <= 1");
  MPSFLUME_CHECK_RANGE(comm, p.ppe_compressibility >= 0 && p.ppe_compressibility < 1e-3, "-ppe_compressibility", p.ppe_compressibility, "0 <= ppe_compressibility < 1e-3");
  MPSFLUME_CHECK_RANGE(comm, p.neighbor_skin >= 0 && p.neighbor_skin <= 2, "-neighbor_skin", p.neighbor_skin, "0 <= neighbor_skin <= 2");
  MPSFLUME_CHECK_RANGE(comm, p.sort_interval >= 0, "-sort_interval", p.sort_interval, "sort_interval >= 0");
  MPSFLUME_CHECK_RANGE(comm, p.max_particles >= 1, "-max_particles", p.max_particles, "max_particles >= 1");
  // A quarter spacing keeps nudged neighbours from overlapping; larger offsets are a
  // different start, not round-off.
  MPSFLUME_CHECK_RANGE(comm, p.perturb_positions >= 0 && p.perturb_positions <= 0.25 * p.d0, "-perturb_positions",
                       p.perturb_positions, "0 <= perturb_positions <= 0.25 d0 = %g m", 0.25 * p.d0);
  MPSFLUME_CHECK_RANGE(comm, p.perturb_seed >= 0, "-perturb_seed", p.perturb_seed, "perturb_seed >= 0");
  PetscFunctionReturn(0);
}

PetscErrorCode read_time_params(MPI_Comm comm, TimeParams &p) {
  PetscFunctionBeginUser;
  PetscOptionsBegin(comm, nullptr, "Time stepping", nullptr);
  PetscCall(PetscOptionsReal("-end_time", "Simulated end time [s], > 0", nullptr, p.end_time, &p.end_time, nullptr));
  PetscCall(PetscOptionsReal("-courant", "Courant number: dt <= courant d0 / max|u| [-], 0 < courant <= 1", nullptr, p.courant, &p.courant, nullptr));
  PetscCall(PetscOptionsReal("-dt_max", "Largest time step [s], > 0: a ceiling; the spacing's cap (-dt_max_courant) may be lower", nullptr, p.dt_max, &p.dt_max, nullptr));
  PetscCall(PetscOptionsReal("-dt_max_courant", "Step cap that follows the spacing: dt <= dt_max_courant d0 / U, U = 2 sqrt(g D) for water D deep (the drop: its rim's start speed) [-], > 0 (large: -dt_max alone)", nullptr, p.dt_max_courant, &p.dt_max_courant, nullptr));
  PetscCall(PetscOptionsReal("-dt_min", "Smallest time step before the run stops as collapsed [s], 0 < dt_min <= dt_max", nullptr, p.dt_min, &p.dt_min, nullptr));
  PetscCall(options_int(PetscOptionsObject, "-max_steps", "Stop after this many steps (-1: until end_time)", nullptr, p.max_steps, &p.max_steps, nullptr));
  PetscOptionsEnd();
  MPSFLUME_CHECK_RANGE(comm, p.end_time > 0 && std::isfinite(p.end_time), "-end_time", p.end_time, "end_time > 0");
  MPSFLUME_CHECK_RANGE(comm, p.courant > 0 && p.courant <= 1, "-courant", p.courant, "0 < courant <= 1");
  MPSFLUME_CHECK_RANGE(comm, p.dt_max > 0 && std::isfinite(p.dt_max), "-dt_max", p.dt_max, "dt_max > 0");
  MPSFLUME_CHECK_RANGE(comm, p.dt_max_courant > 0 && std::isfinite(p.dt_max_courant), "-dt_max_courant", p.dt_max_courant, "dt_max_courant > 0");
  // dt_max >= dt_min is checked on dt_min, the key a user lowers to let a run go on.
  MPSFLUME_CHECK_RANGE(comm, p.dt_min > 0 && p.dt_min <= p.dt_max, "-dt_min", p.dt_min, "0 < dt_min <= dt_max");
  MPSFLUME_CHECK_RANGE(comm, p.max_steps >= -1, "-max_steps", p.max_steps, "-1 or >= 0");
  PetscFunctionReturn(0);
}

PetscErrorCode read_output_params(MPI_Comm comm, const std::string &case_name, OutputParams &p) {
  PetscFunctionBeginUser;
  char dir[PETSC_MAX_PATH_LEN];
  const std::string fallback = "output/" + case_name;
  PetscCall(PetscStrncpy(dir, fallback.c_str(), sizeof(dir)));
  PetscBool overwrite = p.overwrite ? PETSC_TRUE : PETSC_FALSE;
  PetscOptionsBegin(comm, nullptr, "Output", nullptr);
  PetscCall(PetscOptionsString("-output_dir", "Directory for this run's output (default output/<case name>)", nullptr, dir, dir, sizeof(dir), nullptr));
  PetscCall(PetscOptionsReal("-output_interval", "Simulated time between particle outputs [s], >= 0 (0: none)", nullptr, p.output_interval, &p.output_interval, nullptr));
  PetscCall(PetscOptionsBool("-output_overwrite", "Allow replacing the output of an earlier run in output_dir", nullptr, overwrite, &overwrite, nullptr));
  PetscCall(options_int(PetscOptionsObject, "-log_interval", "Steps between progress lines on the terminal, >= 1", nullptr, p.log_interval, &p.log_interval, nullptr));
  PetscOptionsEnd();
  p.output_dir = dir;
  p.overwrite = overwrite == PETSC_TRUE;
  MPSFLUME_CHECK_RANGE(comm, p.output_interval >= 0 && std::isfinite(p.output_interval), "-output_interval", p.output_interval, "output_interval >= 0");
  MPSFLUME_CHECK_RANGE(comm, p.log_interval >= 1, "-log_interval", p.log_interval, "log_interval >= 1");
  PetscCheck(!p.output_dir.empty(), comm, PETSC_ERR_ARG_WRONG, "Option -output_dir must not be empty");
  PetscFunctionReturn(0);
}

PetscErrorCode read_tank_params(MPI_Comm comm, bool dam_break, TankParams &p, bool check) {
  PetscFunctionBeginUser;
  PetscOptionsBegin(comm, nullptr, "Tank and dam-break geometry", nullptr);
  PetscCall(PetscOptionsReal("-tank_width", "Inner tank width [m], > 0", nullptr, p.tank_width, &p.tank_width, nullptr));
  PetscCall(PetscOptionsReal("-tank_height", "Tank wall height [m], > 0", nullptr, p.tank_height, &p.tank_height, nullptr));
  PetscCall(PetscOptionsReal("-water_depth", "Still-water depth of the tank case [m], 0 < depth <= tank_height", nullptr, p.water_depth, &p.water_depth, nullptr));
  PetscCall(PetscOptionsReal("-column_width", "Dam-break water column width [m], 0 < width <= tank_width", nullptr, p.column_width, &p.column_width, nullptr));
  PetscCall(PetscOptionsReal("-column_height", "Dam-break water column height [m], 0 < height <= tank_height", nullptr, p.column_height, &p.column_height, nullptr));
  PetscOptionsEnd();
  if (!check) PetscFunctionReturn(0);
  MPSFLUME_CHECK_RANGE(comm, p.tank_width > 0 && std::isfinite(p.tank_width), "-tank_width", p.tank_width, "tank_width > 0");
  MPSFLUME_CHECK_RANGE(comm, p.tank_height > 0 && std::isfinite(p.tank_height), "-tank_height", p.tank_height, "tank_height > 0");
  if (!dam_break) {
    MPSFLUME_CHECK_RANGE(comm, p.water_depth > 0 && p.water_depth <= p.tank_height, "-water_depth", p.water_depth, "0 < water_depth <= tank_height");
  } else {
    MPSFLUME_CHECK_RANGE(comm, p.column_width > 0 && p.column_width <= p.tank_width, "-column_width", p.column_width, "0 < column_width <= tank_width");
    MPSFLUME_CHECK_RANGE(comm, p.column_height > 0 && p.column_height <= p.tank_height, "-column_height", p.column_height, "0 < column_height <= tank_height");
  }
  PetscFunctionReturn(0);
}

PetscErrorCode read_wall_params(MPI_Comm comm, const MpsParams &mps, WallParams &p) {
  PetscFunctionBeginUser;
  PetscOptionsBegin(comm, nullptr, "Walls", nullptr);
  PetscCall(options_int(PetscOptionsObject, "-wall_dummy_rows", "Dummy rows behind each wall row (0: fill re_density), 0 to 10", nullptr, p.dummy_rows, &p.dummy_rows, nullptr));
  PetscOptionsEnd();
  MPSFLUME_CHECK_RANGE(comm, p.dummy_rows >= 0 && p.dummy_rows <= 10, "-wall_dummy_rows", p.dummy_rows, "0 <= wall_dummy_rows <= 10");
  if (p.dummy_rows == 0) p.dummy_rows = static_cast<PetscInt>(std::ceil(mps.re_density));
  PetscFunctionReturn(0);
}

PetscErrorCode read_decomposition_params(MPI_Comm comm, DecompositionParams &p) {
  PetscFunctionBeginUser;
  // Outside the options block, which is a scope of its own.
  PetscInt weights[3] = {p.weight_fluid, p.weight_wall, p.weight_dummy}, n_weights = 3;
  PetscBool weights_set = PETSC_FALSE;
  PetscOptionsBegin(comm, nullptr, "Domain decomposition", nullptr);
  PetscCall(options_int(PetscOptionsObject, "-block_cells", "Side of a partition block in neighbour cells, 1 to 64", nullptr, p.block_cells, &p.block_cells, nullptr));
  PetscCall(options_int(PetscOptionsObject, "-balance_interval", "Steps between load-imbalance checks, >= 1", nullptr, p.balance_interval, &p.balance_interval, nullptr));
  PetscCall(PetscOptionsReal("-balance_threshold", "Repartition when max/mean work exceeds this [-], > 1", nullptr, p.balance_threshold, &p.balance_threshold, nullptr));
  PetscCall(PetscOptionsIntArray("-balance_weights",
                                 "Work of a fluid, wall and dummy particle for partitioning and the imbalance, "
                                 "3 integers 0 to 1000, fluid >= 1 (default 10,4,1)",
                                 nullptr, weights, &n_weights, &weights_set));
  PetscOptionsEnd();
  PetscCheck(!weights_set || n_weights == 3, comm, PETSC_ERR_ARG_SIZ,
             "Option -balance_weights takes 3 values (fluid,wall,dummy), %d given", static_cast<int>(n_weights));
  MPSFLUME_CHECK_RANGE(comm, weights[0] >= 1 && weights[0] <= 1000, "-balance_weights (fluid)", weights[0], "1 <= fluid <= 1000");
  MPSFLUME_CHECK_RANGE(comm, weights[1] >= 0 && weights[1] <= 1000, "-balance_weights (wall)", weights[1], "0 <= wall <= 1000");
  MPSFLUME_CHECK_RANGE(comm, weights[2] >= 0 && weights[2] <= 1000, "-balance_weights (dummy)", weights[2], "0 <= dummy <= 1000");
  p.weight_fluid = weights[0];
  p.weight_wall = weights[1];
  p.weight_dummy = weights[2];
  MPSFLUME_CHECK_RANGE(comm, p.block_cells >= 1 && p.block_cells <= 64, "-block_cells", p.block_cells, "1 <= block_cells <= 64");
  MPSFLUME_CHECK_RANGE(comm, p.balance_interval >= 1, "-balance_interval", p.balance_interval, "balance_interval >= 1");
  MPSFLUME_CHECK_RANGE(comm, p.balance_threshold > 1, "-balance_threshold", p.balance_threshold, "balance_threshold > 1");
  PetscFunctionReturn(0);
}

PetscErrorCode read_checkpoint_params(MPI_Comm comm, CheckpointParams &p) {
  PetscFunctionBeginUser;
  char path[PETSC_MAX_PATH_LEN] = "";
  PetscBool restart_set = PETSC_FALSE;
  PetscOptionsBegin(comm, nullptr, "Checkpoint and restart", nullptr);
  PetscCall(PetscOptionsReal("-checkpoint_interval", "Simulated time between checkpoints [s], >= 0 (0: off)", nullptr, p.interval, &p.interval, nullptr));
  PetscCall(PetscOptionsReal("-checkpoint_wall_interval", "Wall-clock time between checkpoints [s], >= 0 (0: off)", nullptr, p.wall_interval, &p.wall_interval, nullptr));
  PetscCall(PetscOptionsString("-restart", "Continue the run from this checkpoint file (checkpoint_NNNNNN.h5)", nullptr, path, path, sizeof(path), &restart_set));
  PetscOptionsEnd();
  p.restart = restart_set ? path : "";
  MPSFLUME_CHECK_RANGE(comm, p.interval >= 0 && std::isfinite(p.interval), "-checkpoint_interval", p.interval, "checkpoint_interval >= 0");
  MPSFLUME_CHECK_RANGE(comm, p.wall_interval >= 0 && std::isfinite(p.wall_interval), "-checkpoint_wall_interval", p.wall_interval, "checkpoint_wall_interval >= 0");
  PetscCheck(!restart_set || path[0] != '\0', comm, PETSC_ERR_ARG_WRONG, "Option -restart needs a checkpoint file name");
  PetscFunctionReturn(0);
}

PetscErrorCode check_particle_budget(MPI_Comm comm, const MpsParams &mps, double width, double height, const char *what) {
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
