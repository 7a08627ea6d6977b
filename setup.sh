#!/usr/bin/env bash
# One command on a fresh Debian 12 machine: install the packages, build, create the Python
# environment .venv (Debian's h5py, numpy, scipy and matplotlib, nothing downloaded) for the
# scripts under jobs/, and run the default case, the permeable 1/10 slope at a coarse
# spacing (d0 = 1 cm) to t = 3 s, on all local cores.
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
# About 3000 steps of 6000 particles: about 5 minutes on 2 cores.
if ! mpirun -n "$(nproc)" build/mpsflume -options_file_yaml input/slope_permeable.yaml -d0 0.01 -end_time 3 \
    -output_dir output/slope_permeable -output_overwrite; then
  echo "setup.sh: the build is fine, but the permeable-slope run failed; its message is above" >&2
  exit 1
fi
echo "Output in output/slope_permeable; plot it with e.g."
echo "  .venv/bin/python jobs/post/snapshot.py output/slope_permeable --color speed --out slope.png"
