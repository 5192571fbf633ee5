#!/usr/bin/env bash
# Installs everything dexplan needs to build and test, from Debian 12 packages.
# Idempotent: packages already installed are left alone, and nothing is downloaded when all are present.
# Usage: ./setup.sh            (as root, or as a user with sudo)
#        ./setup.sh --fuzz     also clang-14 and its libFuzzer and sanitizer runtimes, for the fuzz preset
#                              (tests/fuzz/README.md); the normal builds and their tests, which replay the fuzz
#                              corpora, do not need them
set -euo pipefail

fuzz=false
for arg in "$@"; do
  case "$arg" in
    --fuzz) fuzz=true ;;
    *) echo "setup: unknown option '$arg' (usage: ./setup.sh [--fuzz])" >&2; exit 2 ;;
  esac
done

packages=(
  build-essential cmake pkg-config        # compiler and build
  libeigen3-dev                           # linear algebra
  libfcl-dev                              # collision checks
  libassimp-dev                           # meshes
  liburdfdom-dev                          # URDF robot models
  libboost1.74-dev libboost-filesystem1.74-dev libboost-system1.74-dev   # Boost.DLL plugin loading
  libceres-dev                            # Level-3 optimiser
  libompl-dev libboost-serialization1.74-dev   # joint-space relocation paths of URDF hands
  libyaml-cpp-dev                         # task files
  libgtest-dev                            # tests and the plugin conformance checker
  libcli11-dev                            # command line
  nlohmann-json3-dev                      # plan.json, manifests
  libglpk-dev                             # LP reference in the solver property tests
  parallel                                # GNU parallel: the batch test spreads a manifest over it
  libbenchmark-dev                        # dexplan's micro-benchmarks
  python3-dev pybind11-dev python3-numpy  # the Python module (import dexplan)
  python3-pytest python3-matplotlib       # its tests, and the Python examples' plots
  chromium                                # the plan viewer's browser test (headless)
)
if $fuzz; then
  packages+=(clang-14 libclang-rt-14-dev)   # libFuzzer (libclang_rt.fuzzer) and the ASan/UBSan runtimes
fi
# Node.js bundles the plan viewer at build time: Debian's nodejs and npm, unless a Node with npm is installed
# already (from another package source, say).
if ! command -v node >/dev/null || ! command -v npm >/dev/null; then
  packages+=(nodejs npm)
fi

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
  [ "$status" = "install ok installed" ] || missing+=("$p")
done

here=$(cd "$(dirname "$0")" && pwd)
# The viewer's npm packages, exactly as pinned in its package-lock.json, into framework/viewer/node_modules.
install_viewer_packages() {
  local viewer="$here/framework/viewer"
  local stamp="$viewer/node_modules/.package-lock.json"
  if [ -f "$stamp" ] && [ "$stamp" -nt "$viewer/package-lock.json" ]; then
    echo "setup: the viewer's npm packages are installed"
    return
  fi
  echo "setup: installing the viewer's npm packages (npm ci)"
  (cd "$viewer" && npm ci --no-audit --no-fund --loglevel=error)
}

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages are installed"
  install_viewer_packages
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
install_viewer_packages
echo "setup: done"
