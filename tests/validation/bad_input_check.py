"""Bad input stops the run before any work, with a message naming the cause.

Each row: extra options, text the error must contain (one string or a list of them) and,
optionally, text it must not contain. Every run must exit non-zero
(not by a signal), print the text without PETSc's configure line, and leave the output directory untouched (it is
never created, or an existing earlier run's files stay as they were).
"""
import os
import shutil
import subprocess
import sys

import run_case

args = run_case.parse_args(__doc__)
case = os.path.join(run_case.ROOT, "input", "dam_break.yaml")
os.makedirs(args.workdir, exist_ok=True)
malformed = os.path.join(args.workdir, "malformed.yaml")
with open(malformed, "w") as f:
    f.write("case: dam_break\nd0: [0.01\n  tank: : 3\n")
# Presets layered on the case file (input/solver/): a broken or missing one must be named, not
# the case file before it, which PETSc read without fault.
broken_layer = os.path.join(args.workdir, "broken_layer.yaml")
with open(broken_layer, "w") as f:
    f.write("ppe_rtol: [1e-8\nd0: 0.01\n")
missing_layer = os.path.join(args.workdir, "no_such_layer.yaml")
if os.path.exists(missing_layer):
    os.remove(missing_layer)
preset = os.path.join(run_case.ROOT, "input", "solver", "fast.yaml")
first_blamed = "(case file %s:" % case
a_file = os.path.join(args.workdir, "a_plain_file")
with open(a_file, "w") as f:
    f.write("not a directory")
bad = [
    (["-bogus_key", "1"], "Unknown option(s): -bogus_key"),
    (["-column_widht", "0.1"], "Unknown option(s): -column_widht (did you mean -column_width or -column_height?)"),
    # The nearest valid keys of the case's own options and of PETSc's; none when nothing is close.
    (["-ksp_rtool", "1e-8"], "-ksp_rtool (did you mean -ksp_rtol or -ksp_atol"),
    (["-bogus_key", "1", "-wave_heigth", "0.1"], "Unknown option(s): -bogus_key; -wave_heigth (did you mean -wave_height?)"),
    (["-dt_max_courant", "0"], "-dt_max_courant = 0. is out of range: allowed dt_max_courant > 0"),
    (["-d0", "-0.01"], "-d0 = -0.01 is out of range"),
    (["-beta", "1.5"], "-beta = 1.5 is out of range"),
    (["-courant", "0"], "-courant = 0. is out of range"),
    (["-column_width", "9"], "-column_width = 9. is out of range"),
    (["-re_laplacian", "0.5"], "-re_laplacian = 0.5 is out of range"),
    (["-sort_interval", "-3"], "-sort_interval = -3. is out of range"),
    (["-ppe_pc_rebuild_growth", "0.5"], "-ppe_pc_rebuild_growth = 0.5 is out of range"),
    (["-ppe_pc_radius", "1.0"], "-ppe_pc_radius = 1. is out of range"),
    (["-ppe_pc_radius", "4.1"], "-ppe_pc_radius = 4.1 is out of range"),
    (["-ppe_mat_type", "hypre", "-pc_type", "jacobi"], "-ppe_mat_type hypre needs -pc_type hypre"),
    (["-ppe_preset", "quick"], "Unknown option quick for -ppe_preset. Available options: fast petsc"),
    (["-checkpoint_interval", "-1"], "-checkpoint_interval = -1. is out of range"),
    (["-checkpoint_wall_interval", "-5"], "-checkpoint_wall_interval = -5. is out of range"),
    (["-balance_weights", "0,4,1"], "-balance_weights (fluid) = 0. is out of range"),
    (["-balance_weights", "10,4"], "-balance_weights takes 3 values (fluid,wall,dummy), 2 given"),
    (["-restart", "/nonexistent/checkpoint_000010.h5"], "-restart /nonexistent/checkpoint_000010.h5: no such checkpoint file"),
    # Wrong types name the key (the compact error handler's rewrite of PETSc's message).
    (["-d0", "abc"], "Option -d0 = abc has the wrong type: allowed a real number"),
    (["-max_steps", "1.5"], "Option -max_steps = 1.5 has the wrong type: allowed an integer"),
    (["-output_overwrite", "maybe"], "Option -output_overwrite = maybe has the wrong type"),
    (["-d0", "nan"], "-d0 = nan. is out of range"),
    (["-dt_min", "0.001"], "-dt_min = 0.001 is out of range: allowed 0 < dt_min <= dt_max"),
    (["-max_particles", "100"], "more than -max_particles 100"),
    (["-perturb_positions", "0.01"], "-perturb_positions = 0.01 is out of range: allowed 0 <= perturb_positions <= 0.25 d0"),
    (["-perturb_seed", "-1"], "-perturb_seed = -1. is out of range"),
    (["-probe_interval", "0"], "-probe_interval = 0. is out of range: allowed probe_interval > 0"),
    (["-pressure_probe", "0.1,0.1,0.2"], "Option -pressure_probe takes pairs of coordinates x1,y1,x2,y2,... [m]; 3 value(s) given"),
    (["-pressure_probe", "0.1,nan"], "Option -pressure_probe: value 2 is nan., not a finite coordinate"),
    (["-pressure_probe", "5,5"], "Option -pressure_probe: point (5., 5.) m is outside the domain"),
    (["-case", "drop", "-drop_radius", "-1"], "-drop_radius = -1. is out of range: allowed drop_radius > 0"),
    (["-case", "drop", "-drop_radius", "0.005"], "-drop_radius = 0.005 is out of range: allowed drop_radius >= 3 d0 = 0.0075 m"),
    (["-case", "drop", "-drop_strain_rate", "-5"], "-drop_strain_rate = -5. is out of range: allowed drop_strain_rate >= 0"),
    (["-case", "standing_wave", "-tank_width", "0.6", "-tank_height", "0.4", "-water_depth", "0.3", "-standing_wave_amplitude", "0.09"],
     "-standing_wave_amplitude = 0.09 is out of range: allowed standing_wave_amplitude <= 0.071 tanh(k h) wavelength"),
    (["-case", "standing_wave", "-tank_width", "0.6", "-tank_height", "0.4", "-water_depth", "0.3", "-standing_wave_amplitude", "0"], "-standing_wave_amplitude = 0. is out of range: allowed standing_wave_amplitude > 0"),
    (["-case", "standing_wave", "-tank_width", "0.6", "-tank_height", "0.4", "-water_depth", "0.3", "-tank_height", "0.31", "-standing_wave_amplitude", "0.02"],
     "allowed standing_wave_amplitude < tank_height - water_depth"),
    (["-case", "standing_wave", "-tank_width", "0.6", "-tank_height", "0.4", "-water_depth", "0.3", "-standing_wave_mode", "0"], "-standing_wave_mode = 0. is out of range: allowed 1 <= standing_wave_mode <= 20"),
    (["-case", "standing_wave", "-tank_width", "0.6", "-tank_height", "0.4", "-water_depth", "0.3", "-gravity", "0"], "the standing_wave case needs gravity > 0"),
    (["-case", "standing_wave", "-tank_width", "0.6", "-tank_height", "0.4", "-water_depth", "0.3", "-gauge_x", "0.001"], "Option -gauge_x: gauge at x = 0.001 m is outside the tank"),
    (["-gauge_x", "0.1"], "Option -gauge_x: gauges need still water to measure from"),
    (["-gauge_window", "1.5"], "-gauge_window = 1.5 is out of range: allowed 2 <= gauge_window <= 10"),
    (["-gauge_reading", "max"], "Unknown option max for -gauge_reading. Available options: fluid_fraction column_volume top_particle all"),
    (["-runup_body_layers", "0"], "-runup_body_layers = 0. is out of range: allowed 1 <= runup_body_layers <= 10"),
    (["-case", "flume", "-tank_height", "1", "-gauge_x", "0.001"], "Option -gauge_x: gauge at x = 0.001 m is outside the flume"),
    (["-wave_order", "3"], "-wave_order"),
    (["-particle_shifting", "lind"], "Unknown option lind for -particle_shifting. Available options: none fickian optimized"),
    (["-particle_shifting_coefficient", "0.5"], "-particle_shifting_coefficient = 0.5 is out of range: allowed 0 < particle_shifting_coefficient <= 0.4"),
    (["-particle_shifting_max", "0"], "-particle_shifting_max = 0. is out of range: allowed 0 < particle_shifting_max <= 0.5"),
    (["-ppe_source", "hs_ec"], "Unknown option hs_ec for -ppe_source. Available options: standard mixed hs hs_ecs"),
    (["-laplacian", "higher"], "Unknown option higher for -laplacian. Available options: standard hl"),
    (["-pressure_gradient", "bogus"], "Unknown option bogus for -pressure_gradient. Available options: min plain symmetric cmps gc"),
    (["-gc_min_eigen_ratio", "1"], "-gc_min_eigen_ratio = 1. is out of range: allowed 0 <= gc_min_eigen_ratio < 1"),
    (["-stabilization", "maybe"], "Unknown option maybe for -stabilization. Available options: collision ds none"),
    (["-ds_distance", "1.5"], "-ds_distance = 1.5 is out of range: allowed 0 < ds_distance <= 1"),
    (["-ds_coefficient", "0"], "-ds_coefficient = 0. is out of range: allowed 0 < ds_coefficient <= 1"),
    (["-ds_reference", "relative"], "Unknown option relative for -ds_reference. Available options: fixed local"),
    (["-free_surface", "flat"], "Unknown option flat for -free_surface. Available options: number_density auxiliary"),
    (["-free_surface_asymmetry", "1.2"], "-free_surface_asymmetry = 1.2 is out of range: allowed 0 < free_surface_asymmetry < 1"),
    (["-free_surface_beta_min", "0"], "-free_surface_beta_min = 0. is out of range: allowed 0 < free_surface_beta_min < 1"),
    (["-free_surface", "auxiliary", "-free_surface_beta_min", "0.98"],
     "-free_surface_beta_min = 0.98 is out of range: allowed free_surface_beta_min <= beta = 0.97 with -free_surface auxiliary"),
    (["-options_file_yaml", "/nonexistent/case.yaml"], "Unable to open YAML option file: /nonexistent/case.yaml"),
    (["-options_file_yaml", malformed], "YAML parser loading error"),
    (["-options_file_yaml", broken_layer],
     ["YAML parser loading error", "(case file %s: check that it exists" % broken_layer, "libyaml: line 2,"],
     first_blamed),
    (["-options_file_yaml", missing_layer],
     ["Unable to open YAML option file", "(case file %s: check that it exists" % missing_layer,
      "it cannot be opened"], first_blamed),
    # Any number of layers, -options_file too: the first that fails, in command-line order.
    (["-options_file_yaml", preset, "-options_file", broken_layer, "-options_file_yaml", missing_layer],
     "(case file %s: check that it exists" % broken_layer, [first_blamed, "(case file %s:" % preset, missing_layer]),
    (["-mps_scheme", "best"], "Unknown option best for -mps_scheme. Available options: paper enhanced shifted"),
    (["-case", "flume", "-tank_height", "1", "-breaker_pocket_probes", "-1"],
     "-breaker_pocket_probes = -1. is out of range: allowed 0 <= breaker_pocket_probes <= 100"),
    (["-escaped_particles", "keep"], "Unknown option keep for -escaped_particles. Available options: stop remove"),
    (["-case", "flume", "-tank_height", "1", "-flume_crest_height", "0.2"],
     "-flume_crest_height = 0.2 is out of range: allowed 0 (no crest) or d0 = 0.0025 m <= flume_crest_height <= flume_runup_height = 0.15 m"),
    (["-case", "flume", "-tank_height", "1", "-flume_crest_height", "-0.05"], "-flume_crest_height = -0.05 is out of range"),
    (["-case", "flume", "-tank_height", "1", "-flume_crest_height", "0.05", "-flume_crest_width", "-0.1"],
     "-flume_crest_width = -0.1 is out of range: allowed flume_crest_width > 0"),
    (["-case", "flume", "-tank_height", "1", "-flume_crest_height", "0.05", "-flume_slope", "0", "-flume_length", "3"],
     "-flume_slope = 0. is out of range: allowed 0 < flume_slope <= 1 with -flume_crest_height > 0"),
    (["-wave_type", "irregular"], "Option -wave_type irregular needs -wave_hm0 > 0"),
    (["-wave_hm0", "-0.01"], "-wave_hm0 = -0.01 is out of range"),
    (["-wave_tp", "0"], "-wave_tp = 0. is out of range: allowed wave_tp > 0"),
    (["-wave_gamma", "0.5"], "-wave_gamma = 0.5 is out of range: allowed 1 <= wave_gamma <= 10"),
    (["-wave_components", "0"], "-wave_components = 0. is out of range: allowed 1 <= wave_components <= 10000"),
    (["-wave_seed", "-2"], "-wave_seed = -2. is out of range: allowed wave_seed >= 0"),
    # PETSc keeps the low 32 bits of a larger integer (4294967297 would run as seed 1).
    (["-wave_seed", "4294967297"], "-wave_seed = 4294967297 is out of range: allowed integers from -2147483648 to 2147483647"),
    (["-max_steps", "3000000000"], "-max_steps = 3000000000 is out of range: allowed integers from -2147483648"),
    (["-perturb_seed", "-2147483649"], "-perturb_seed = -2147483649 is out of range: allowed integers from"),
    (["-wave_spectrum", "bogus"], "Unknown option bogus for -wave_spectrum. Available options: jonswap pm"),
    (["-case", "flume", "-tank_height", "1", "-wave_type", "irregular", "-wave_hm0", "0.2"],
     "-wave_hm0 = 0.2 is out of range: allowed wave_hm0 <= 0.6 flume_depth = 0.15 m (or -wave_allow_breaking)"),
    (["-case", "flume", "-tank_height", "1", "-wave_type", "irregular", "-wave_hm0", "0.02", "-wave_tp", "20"],
     "-wave_tp = 20. is out of range: allowed 0.3 <= kp h <= 6 at flume_depth 0.25 m"),
    (["-case", "flume", "-tank_height", "1", "-wave_type", "irregular", "-wave_hm0", "0.02", "-wave_tp", "1e-300"],
     "Option -wave_tp = 1e-300: no linear wavenumber at flume_depth 0.25 m"),
    (["-case", "flume", "-tank_height", "1", "-wave_type", "irregular", "-wave_hm0", "0.05", "-end_time", "10",
      "-flume_paddle_clearance", "0.01"], ["The irregular paddle moves", "more than -flume_paddle_clearance 0.01 m"]),
    (["-paddle_absorption", "active"], "Unknown option active for -paddle_absorption. Available options: none linear"),
    (["-paddle_absorption_filter_time", "2"],
     "-paddle_absorption_filter_time = 2. is out of range: allowed 0 <= paddle_absorption_filter_time <= 1"),
    (["-paddle_absorption_mean_time", "0.1"],
     "-paddle_absorption_mean_time = 0.1 is out of range: allowed 0 (none) or 0.5 <= paddle_absorption_mean_time <= 1000 s"),
    (["-paddle_absorption_drift_time", "-1"],
     "-paddle_absorption_drift_time = -1. is out of range: allowed 0 (none) or 1 <= paddle_absorption_drift_time <= 1000 s"),
    (["-paddle_absorption_gauge_offset", "0.5"],
     "-paddle_absorption_gauge_offset = 0.5 is out of range: allowed 1 <= paddle_absorption_gauge_offset <= 20"),
    (["-paddle_absorption_gain", "3"],
     "-paddle_absorption_gain = 3. is out of range: allowed 0 <= paddle_absorption_gain <= 2"),
    (["-wave_paddle_gain", "0.2"], "-wave_paddle_gain = 0.2 is out of range: allowed 0.5 <= wave_paddle_gain <= 2"),
    (["-output_dir", a_file], "exists and is not a directory"),
    (["-output_dir", "/proc/mpsflume_cannot_be_here"], "cannot be created"),
]
failures = []
for opts, expected, *absent in bad:
    expected = [expected] if isinstance(expected, str) else expected
    absent = [a for group in absent for a in ([group] if isinstance(group, str) else group)]
    out = os.path.join(args.workdir, "bad_input")
    if os.path.isdir(out):
        shutil.rmtree(out)
    cmd = [args.exe, "-options_file_yaml", case, "-output_dir", out, "-max_steps", "1"] + opts
    res = subprocess.run(cmd, capture_output=True, text=True)
    text = res.stdout + res.stderr
    # Compact errors: PETSc's configure line is not printed.
    names_cause = all(e in text for e in expected) and not any(a in text for a in absent)
    ok = res.returncode > 0 and names_cause and not os.path.exists(out) and "Configure options" not in text
    run_case.check(ok, "%s: exit %d, message names the cause: %s, no output written: %s"
                   % (" ".join(opts), res.returncode, names_cause, not os.path.exists(out)), failures)
    if not names_cause:
        print(text.strip().splitlines()[0] if text.strip() else "(no output)", flush=True)

# An earlier run's output is refused, and left exactly as it was.
out = os.path.join(args.workdir, "earlier_run")
if os.path.isdir(out):
    shutil.rmtree(out)
os.makedirs(out)
marker = os.path.join(out, "step_000000.h5")
with open(marker, "w") as f:
    f.write("earlier")
res = subprocess.run([args.exe, "-options_file_yaml", case, "-output_dir", out, "-max_steps", "1"],
                     capture_output=True, text=True)
kept = open(marker).read() == "earlier" and sorted(os.listdir(out)) == ["step_000000.h5"]
run_case.check(res.returncode > 0 and "-output_overwrite" in res.stdout + res.stderr and kept,
               "non-empty -output_dir refused (exit %d) and left untouched: %s" % (res.returncode, kept), failures)

# -restart from a checkpoint elsewhere does not make another run's directory writable.
ckpt_run = os.path.join(args.workdir, "checkpointing_run")
if os.path.isdir(ckpt_run):
    shutil.rmtree(ckpt_run)
res = subprocess.run([args.exe, "-options_file_yaml", case, "-output_dir", ckpt_run, "-max_steps", "2", "-d0", "0.01",
                      "-checkpoint_interval", "0.0005", "-output_interval", "0"], capture_output=True, text=True)
checkpoint = os.path.join(ckpt_run, "checkpoint_000002.h5")
res = subprocess.run([args.exe, "-options_file_yaml", case, "-output_dir", out, "-max_steps", "3", "-d0", "0.01",
                      "-restart", checkpoint], capture_output=True, text=True)
kept = open(marker).read() == "earlier" and sorted(os.listdir(out)) == ["step_000000.h5"]
run_case.check(os.path.exists(checkpoint) and res.returncode > 0 and "-output_overwrite" in res.stdout + res.stderr
               and kept, "restart into another run's -output_dir refused (exit %d) and left untouched: %s"
               % (res.returncode, kept), failures)
sys.exit(1 if failures else 0)
