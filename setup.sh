#!/usr/bin/env bash
# Installs everything dexplan needs to build and test, from Debian 12 packages.
# Idempotent: packages already installed are left alone, and nothing is downloaded when all are present.
# Usage: ./setup.sh            (as root, or as a user with sudo)
set -euo pipefail

packages=(
  build-essential cmake pkg-config        # compiler and build
  libeigen3-dev                           # linear algebra
  libfcl-dev                              # collision checks
  libassimp-dev                           # meshes
  liburdfdom-dev                          # URDF robot models
  libboost1.74-dev libboost-filesystem1.74-dev libboost-system1.74-dev   # Boost.DLL plugin loading
  libceres-dev                            # Level-3 optimiser
  libyaml-cpp-dev                         # task files
  libgtest-dev libgmock-dev               # tests and the plugin conformance checker
  libcli11-dev                            # command line
  libspdlog-dev libfmt-dev                # logging
  nlohmann-json3-dev                      # plan.json, manifests
  libglpk-dev                             # LP reference in the solver property tests
  parallel                                # GNU parallel: the batch test spreads a manifest over it
  libbenchmark-dev                        # dexplan's micro-benchmarks
)

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
  [ "$status" = "install ok installed" ] || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages are installed"
  exit 0
fi

sudo=""
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "setup: run as root or install sudo (missing: ${missing[*]})" >&2; exit 1; }
  sudo="sudo"
fi
echo "setup: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -q
$sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
echo "setup: done"
