#!/usr/bin/env bash
# Builds densecorr with AddressSanitizer and UndefinedBehaviorSanitizer
# (-DDENSECORR_SANITIZE=address,undefined) and runs the whole test suite.
#
#   Scripts/sanitize.sh [--core-only] [CTEST_ARGS...]
#
# --core-only: only the VTK-free Core and its tests (what CI runs; a few
# minutes). Otherwise everything: C++ tests with leak checks, the Python and
# pvbatch tests with the sanitizer runtimes preloaded and leak checks off
# (Testing/CMakeLists.txt). Any ASan/UBSan/LSan report fails its test; exits
# non-zero when a test fails.
#
# Environment: SANITIZE_BUILD (build directory, default build-asan, or
# build-asan-core with --core-only), SANITIZE_JOBS (parallelism, default 2),
# SANITIZE (the sanitizer list, default address,undefined), CC/CXX (default gcc).
set -euo pipefail
cd "$(dirname "$0")/.."

core_only=OFF
if [ "${1:-}" = "--core-only" ]; then
  core_only=ON
  shift
fi
if [ "$core_only" = ON ]; then
  build=${SANITIZE_BUILD:-build-asan-core}
else
  build=${SANITIZE_BUILD:-build-asan}
fi
jobs=${SANITIZE_JOBS:-2}
sanitize=${SANITIZE:-address,undefined}

start=$(date +%s)
# RelWithDebInfo: optimised like the release build (ASan's cost is ~2x on top),
# with line numbers in the reports.
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DDENSECORR_SANITIZE="$sanitize" -DDENSECORR_CORE_ONLY="$core_only" \
  -DDENSECORR_BUILD_BENCHMARKS=OFF
cmake --build "$build" -j"$jobs"
built=$(date +%s)

set +e
ctest --test-dir "$build" --output-on-failure -j"$jobs" "$@"
rc=$?
set -e
end=$(date +%s)

echo
echo "== Sanitizers $sanitize, core only: $core_only, build $build"
echo "   build $((built - start)) s, tests $((end - built)) s"
if [ "$rc" -eq 0 ]; then
  echo "   all tests passed with no sanitizer report"
else
  echo "   FAILED (ctest exit $rc): see the output above and $build/Testing/Temporary/LastTestsFailed.log"
  # The sanitizer reports among the failures, to show at a glance.
  grep -h -E '^==[0-9]+==ERROR|runtime error:|SUMMARY: (Address|Leak|UndefinedBehavior)Sanitizer' \
    "$build"/Testing/Temporary/LastTest*.log 2>/dev/null | sort | uniq -c | head -20 || true
fi
exit "$rc"
