#!/usr/bin/env bash
# Installs every Debian package osvp needs (build, tests, benchmarks, fuzzing, figures).
# Idempotent: packages already installed are skipped, and apt-get is not touched when none is missing.
set -euo pipefail

packages=(
  # build
  build-essential cmake pkg-config
  # libraries (see DEVELOPERS.md for what each is used for)
  coinor-libipopt-dev coinor-libcbc-dev libnlopt-cxx-dev libsuitesparse-dev libeigen3-dev
  liboctomap-dev libassimp-dev libgtest-dev libcli11-dev nlohmann-json3-dev libpng-dev
  libembree-dev libstb-dev libcadical-dev
  # the Python module (import osvp) and its tests
  pybind11-dev python3-dev python3-numpy python3-pytest python3-yaml python3-scipy
  python3-pandas
  # independent solvers the tests run on exported files
  coinor-cbc glpk-utils
  # the independent SSIM the tests compare with (scikit-image)
  python3 python3-numpy python3-skimage
  # fuzzing and sanitizers, formatting
  clang-14 libclang-rt-14-dev clang-format
  # function lengths for code review (scripts/longest-functions.sh)
  universal-ctags
  # paper figures
  gnuplot-nox
  # fetching the public meshes (apt-get download, dpkg -x, tar, sha256sum)
  dpkg tar coreutils ca-certificates
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages already installed"
  exit 0
fi

as_root=()
if [ "$(id -u)" -ne 0 ]; then as_root=(sudo); fi
echo "setup: installing ${missing[*]}"
"${as_root[@]}" apt-get update -qq
"${as_root[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
