#!/usr/bin/env bash
# Runs densecorr's libFuzzer harnesses (Testing/Fuzz) for a fixed time each.
#
#   Scripts/fuzz.sh [SECONDS] [TARGET...]
#
# SECONDS: search time per target (default 600). TARGET: some of
# FuzzOFFReader FuzzLandmarks FuzzMeshReader (default: all three).
# Configures build-fuzz with clang-14 (-DDENSECORR_FUZZ=ON: ASan, UBSan and
# libFuzzer coverage on our code), builds the harnesses only, and runs each
# from a working copy of its seed corpus outside the repository
# ($FUZZ_WORK, default /tmp/densecorr-fuzz/<target>), so the checked-in corpus
# does not grow by itself: copy a reproducer into Testing/Fuzz/corpus/<dir>/
# by hand once its bug is fixed. Prints executions, coverage and the crash,
# leak, timeout and out-of-memory files of each target; exits non-zero when
# any target found something.
#
# Environment: FUZZ_BUILD (build directory, default build-fuzz), FUZZ_WORK,
# FUZZ_JOBS (build parallelism, default 2), FUZZ_ARGS (more libFuzzer flags).
set -euo pipefail
cd "$(dirname "$0")/.."
source_dir=$PWD

seconds=${1:-600}
shift || true
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  targets=(FuzzOFFReader FuzzLandmarks FuzzMeshReader)
fi
build=${FUZZ_BUILD:-build-fuzz}
work=${FUZZ_WORK:-/tmp/densecorr-fuzz}
jobs=${FUZZ_JOBS:-2}

corpus_of() {
  case $1 in
    FuzzOFFReader) echo off ;;
    FuzzLandmarks) echo landmarks ;;
    FuzzMeshReader) echo mesh ;;
    *) echo "unknown target $1" >&2; exit 2 ;;
  esac
}

mkdir -p "$work"
echo "== Configuring $build (clang, -DDENSECORR_FUZZ=ON), log $work/configure.log"
CC=${CC:-clang-14} CXX=${CXX:-clang++-14} cmake -S . -B "$build" \
  -DDENSECORR_FUZZ=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DDENSECORR_WRAP_PYTHON=OFF -DDENSECORR_BUILD_BENCHMARKS=OFF >"$work/configure.log" 2>&1 \
  || { cat "$work/configure.log"; exit 1; }
cmake --build "$build" -j"$jobs" --target "${targets[@]}"

# Symbolized reports; leaks are findings (libFuzzer checks them per input).
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:strict_string_checks=1}
# The third-party leaks CMake/lsan.supp names (each with its reason) are not findings.
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$source_dir/CMake/lsan.supp:print_suppressions=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
# Scratch files of FuzzMeshReader: memory-backed where possible.
if [ -z "${TMPDIR:-}" ] && [ -w /dev/shm ]; then export TMPDIR=/dev/shm; fi

status=0
summary=""
for target in "${targets[@]}"; do
  dir=$(corpus_of "$target")
  out="$work/$target"
  rm -rf "$out"
  mkdir -p "$out/corpus" "$out/artifacts"
  # A fresh working copy of the seed corpus: what the search adds stays here.
  cp -r "$source_dir/Testing/Fuzz/corpus/$dir/." "$out/corpus/"
  dict="$source_dir/Testing/Fuzz/$dir.dict"
  dict_args=()
  [ -f "$dict" ] && dict_args=(-dict="$dict")
  binary="$build/bin/$target"
  echo "== $target: ${seconds} s from $(ls "$out/corpus" | wc -l) seeds, log $out/fuzz.log"
  set +e
  # shellcheck disable=SC2086
  "$binary" "$out/corpus" "${dict_args[@]}" \
    -max_total_time="$seconds" -rss_limit_mb=2048 -timeout=60 \
    -artifact_prefix="$out/artifacts/" -print_final_stats=1 ${FUZZ_ARGS:-} \
    >"$out/fuzz.log" 2>&1
  rc=$?
  set -e
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$out/fuzz.log" | tail -1)
  speed=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$out/fuzz.log" | tail -1)
  # The last status line: "#N  DONE  cov: C ft: F corp: K/S ..."
  last=$(grep -E '^#[0-9]+' "$out/fuzz.log" | tail -1 || true)
  cov=$(sed -n 's/.* cov: \([0-9]*\).*/\1/p' <<<"$last")
  ft=$(sed -n 's/.* ft: \([0-9]*\).*/\1/p' <<<"$last")
  corp=$(sed -n 's/.* corp: \([0-9]*\/[0-9a-zA-Z]*\).*/\1/p' <<<"$last")
  findings=$(find "$out/artifacts" -type f \( -name 'crash-*' -o -name 'leak-*' -o -name 'timeout-*' \
    -o -name 'oom-*' -o -name 'slow-unit-*' \) | sort)
  line="$target: ${execs:-?} executions (${speed:-?}/s), cov ${cov:-?}, ft ${ft:-?}, corpus ${corp:-?}, exit $rc"
  report=""
  if [ -n "$findings" ] || [ "$rc" -ne 0 ]; then
    status=1
    line="$line, FINDINGS:"
    for f in $findings; do line="$line"$'\n'"    $f"; done
    [ -z "$findings" ] && line="$line (no artifact; see $out/fuzz.log)"
    # What the first finding is, and the first frames of our code in its stack.
    report=$( {
      grep -m1 -E '^==[0-9]+==(ERROR|WARNING)|runtime error:|^Fuzz[A-Za-z]+: |deadly signal|terminate called|out-of-memory|timeout after' \
        "$out/fuzz.log" || true
      grep -A40 -m1 -E '^==[0-9]+==ERROR|runtime error:|deadly signal' "$out/fuzz.log" \
        | grep -E '^ +#[0-9]+ ' | grep -v -E 'libFuzzer|compiler-rt|sanitizer_common|libc\.so|in abort|in raise' \
        | head -5 || true
    } | sed 's/^/      /')
  else
    line="$line, nothing found"
  fi
  echo "$line"
  [ -n "$report" ] && echo "$report"
  summary="$summary$line"$'\n'
done

echo
echo "== Summary (${seconds} s per target; corpora and logs under $work)"
printf '%s' "$summary"
if [ "$status" -ne 0 ]; then
  echo "Findings: reproduce with $build/bin/<target> <artifact> (or the gcc build's <target> <artifact>)"
fi
exit "$status"
