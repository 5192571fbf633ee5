#!/usr/bin/env bash
# The soak of issue 13: dexplan bench over every suite of configs/suites with many seeds (10,450 planning runs in
# all: 100 seeds of each task of env, hidex and hidex-robots, 200 of each of robots and inhand (more_seeds.yaml
# holds seeds 101 to 200), and 550 random problems of each of the in-hand protocol's 11 objects), then
# soak_report.py over the results.
#   tests/soak/run_soak.sh OUT [JOBS [BUDGET]]
# OUT: a folder for the bench outputs (an existing one is resumed); JOBS: worker processes (default 2); BUDGET:
# every run's time budget in seconds (default: each task's own, 5 or 10 s; 1 s makes the soak about 3 times
# shorter and ends many more runs on their deadline).
# The hidex suites need ../shared beside the repository; without it they are left out (and said so).
# Environment: DEXPLAN (default: build/bin/dexplan of this checkout).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
out=${1:?usage: run_soak.sh OUT [JOBS [BUDGET]]}
jobs=${2:-2}
budget=()
[ -z "${3:-}" ] || budget=(--time-budget "$3")
dexplan=${DEXPLAN:-$root/build/bin/dexplan}
mkdir -p "$out"
run() {  # suite (a path, or a file of configs/suites) seeds
  local suite=$1 seeds=$2 name
  name=$(basename "$suite" .yaml)
  [[ "$suite" == */* ]] || suite="$root/configs/suites/$suite"
  echo "soak: $name, $seeds seeds per task, $(date -u +%T)"
  "$dexplan" bench "$suite" --seeds "$seeds" --jobs "$jobs" "${budget[@]}" --out "$out/$name" >"$out/$name.log" 2>&1 ||
    echo "soak: $name ended with exit $? (see $out/$name.log)"
}
for suite in env.yaml robots.yaml inhand.yaml; do run "$suite" 100; done
if [ -d "$root/../shared/hidex-tasks" ]; then
  for suite in hidex.yaml hidex-robots.yaml; do run "$suite" 100; done
else
  echo "soak: ../shared is absent: hidex.yaml and hidex-robots.yaml left out"
fi
run "$here/more_seeds.yaml" 100
run inhand-protocol.yaml 550
python3 "$here/soak_report.py" "$out"/*/
