#!/bin/sh
# Issue 5's end-to-end figure: `densecorr map` on a generated pair of
# ~100k-vertex meshes with 30 landmarks and one closed path; prints the
# per-stage times and the peak memory.
# usage: Testing/Benchmarks/benchmark-map.sh BUILD_DIR [vertices]
set -eu
build="$1"
vertices="${2:-100000}"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$build/bin/BenchmarkMapPair" "$work" "$vertices"
/usr/bin/time -f "peak memory: %M KB, wall %e s" \
  "$build/bin/densecorr" map "$work/source.off" "$work/target.off" \
  --landmarks "$work/pair.landmarks.json" --output "$work/map" 2>&1 | grep -v "%$"
