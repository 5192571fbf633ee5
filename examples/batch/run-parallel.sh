#!/usr/bin/env bash
# Runs a suite as a manifest spread over GNU parallel on this machine (or, with parallel's --sshlogin, on several),
# then merges the results into one report.
#
# Usage: examples/batch/run-parallel.sh SUITE OUT [JOBS]
#   SUITE  a suite file, e.g. configs/suites/env.yaml
#   OUT    the output folder: OUT/manifest.jsonl, OUT/runs/<group>/<seed>/, OUT/report.md, report.json, success.svg
#   JOBS   problems at once (default: the number of cores)
# Environment: DEXPLAN, the dexplan executable (default: dexplan on the PATH, else this checkout's build).
# Rerunning it resumes: problems whose result.json exists are not run again.
set -euo pipefail
suite=${1:?usage: run-parallel.sh SUITE OUT [JOBS]}
out=${2:?usage: run-parallel.sh SUITE OUT [JOBS]}
jobs=${3:-$(nproc)}
here=$(cd "$(dirname "$0")" && pwd)
dexplan=${DEXPLAN:-$(command -v dexplan || echo "$here/../../build/bin/dexplan")}

mkdir -p "$out"
# 1. The suite's problems, one JSON line each (their output folders under OUT/runs).
"$dexplan" bench "$suite" --out "$out" --write-manifest "$out/manifest.jsonl"
count=$(grep -c '^{' "$out/manifest.jsonl")
# 2. One `dexplan batch --index k` per problem; each prints its result as one JSON line and writes its files.
seq 0 $((count - 1)) | parallel -j "$jobs" --halt never "$dexplan" batch "$out/manifest.jsonl" --index {} > "$out/batch.jsonl"
# 3. The merge: every result.json under OUT/runs into one report.
"$dexplan" bench --report "$out/runs" --out "$out"
