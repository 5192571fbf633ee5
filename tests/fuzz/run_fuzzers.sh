#!/usr/bin/env bash
# Runs the fuzzers of the fuzz preset one after the other, each for a while, one process at a time.
#   tests/fuzz/run_fuzzers.sh [SECONDS per target, default 1800] [TARGET...]   (default: every target)
# Each fuzzer starts from its seed corpus (tests/fuzz/corpus/<target>/) and its regressions, keeps what it finds
# in build-fuzz/fuzz-corpus/<target>/ (not committed) and writes crashing inputs to build-fuzz/fuzz-findings/<target>/;
# the last lines of its log (cov:, exec/s) are in build-fuzz/fuzz-logs/<target>.log.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
build=${DEXPLAN_FUZZ_BUILD:-$root/build-fuzz}
seconds=${1:-1800}
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(task_file original_folder surface_csv mesh plan_json suite manifest urdf)
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:strict_string_checks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
# Leaks in the libraries' own code on inputs they refuse, which we cannot fix (lsan_libraries.supp says which).
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$here/lsan_libraries.supp:print_suppressions=0}
for t in "${targets[@]}"; do
  exe="$build/bin/fuzz_$t"
  [ -x "$exe" ] || { echo "run_fuzzers: $exe is not built (cmake --workflow --preset fuzz)" >&2; exit 2; }
  mkdir -p "$build/fuzz-corpus/$t" "$build/fuzz-findings/$t" "$build/fuzz-logs"
  echo "run_fuzzers: $t for $seconds s"
  # -fork=1 with -ignore_crashes/-ignore_timeouts/-ignore_ooms: a finding is kept and the fuzzing goes on, so that
  # one known bug does not hide the next.
  "$exe" -fork=1 -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1 -max_total_time="$seconds" -rss_limit_mb=2048 \
    -timeout=10 -max_len=16384 -artifact_prefix="$build/fuzz-findings/$t/" \
    "$build/fuzz-corpus/$t" "$here/corpus/$t" "$here/regressions/$t" >"$build/fuzz-logs/$t.log" 2>&1 || true
  grep -E "cov:|exec/s" "$build/fuzz-logs/$t.log" | tail -n 2 || true
  echo "  findings: $(find "$build/fuzz-findings/$t" -type f | wc -l) file(s) in $build/fuzz-findings/$t"
done
