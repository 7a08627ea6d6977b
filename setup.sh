#!/usr/bin/env bash
# One command on a fresh Debian 12 machine: install the packages, build, create the Python
# environment .venv (Debian's h5py, numpy, scipy and matplotlib, nothing downloaded) for the
# scripts under jobs/, and run the default case: the permeable 1/10 slope and, beside it for
# the comparison the paper makes, the impermeable one, both at a coarse spacing (d0 = 1 cm)
# to t = 3.8 s, so that the first wave has broken and run up; then report both breakers and draw them.
set -euo pipefail
cd "$(dirname "$0")"
SUDO=""
if [ "$(id -u)" != 0 ]; then SUDO=sudo; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update
$SUDO apt-get install -y --no-install-recommends $(cat .ci/packages.txt)
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build -j "$(nproc)"
# The post-processing, campaign and scaling scripts run with .venv/bin/python; the system
# site packages give it Debian's python3-h5py, python3-numpy, python3-scipy and python3-matplotlib.
if [ ! -x .venv/bin/python ]; then /usr/bin/python3 -m venv --system-site-packages .venv; fi
.venv/bin/python -c "import h5py, numpy, scipy, matplotlib" ||
  { echo "setup.sh: .venv cannot import h5py, numpy, scipy and matplotlib" >&2; exit 1; }
if [ "$(id -u)" = 0 ]; then export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1; fi
# Each run holds about 6000 particles for 3800 steps: together about 1.5 minutes on 2 cores.
# t = 3.8 s takes the first wave past its breaking (about 3.1 s) and its maximum runup (the
# impermeable one peaks at 3.66-3.75 s: at 3.6 s it was still rising, 3.2 cm of 4.9); the
# 0.02 s outputs put a snapshot within 0.01 s of the breaker.
NP=$(( $(nproc) / 2 )); [ $NP -ge 1 ] || NP=1
# Each mpirun would bind its ranks to cores counted from core 0: both runs on the same cores.
export OMPI_MCA_hwloc_base_binding_policy=none
mkdir -p output
declare -A PIDS
for c in slope_permeable slope_impermeable; do
  mpirun -n "$NP" build/mpsflume -options_file_yaml "input/$c.yaml" -d0 0.01 -end_time 3.8 -output_interval 0.02 \
    -output_dir "output/$c" -output_overwrite > "output/$c.log" 2>&1 &
  PIDS[$c]=$!
done
echo "Running input/slope_permeable.yaml and input/slope_impermeable.yaml at d0 = 1 cm to t = 3.8 s," \
  "$NP rank(s) each (about 1.5 minutes on 2 cores); logs in output/slope_permeable.log and output/slope_impermeable.log"
FAILED=""
for c in slope_permeable slope_impermeable; do
  if ! wait "${PIDS[$c]}"; then FAILED="$FAILED $c"; fi
done
for c in $FAILED; do
  echo "setup.sh: the build is fine, but the $c run failed; the end of output/$c.log:" >&2
  tail -n 20 "output/$c.log" >&2
done
[ -z "$FAILED" ] || exit 1
.venv/bin/python jobs/post/breaker_report.py output/slope_permeable output/slope_impermeable --out output/breaker.png
echo
echo "Output in output/slope_permeable and output/slope_impermeable; the two breakers are drawn in"
echo "output/breaker.png. At d0 = 1 cm both crests steepen and curl, the impermeable one more; whether the"
echo "detector counts an overhang depends on round-off at this spacing. At the paper's spacing"
echo "(jobs/paper/run_cases.sh) both plunge. Redraw the figure, or plot a snapshot, with e.g."
echo "  .venv/bin/python jobs/post/breaker_report.py output/slope_permeable output/slope_impermeable --out breaker.png"
echo "  .venv/bin/python jobs/post/snapshot.py output/slope_permeable --time 3.3 --color speed --out slope.png"
