#!/usr/bin/env bash
# Bounded fuzzing run (issue 6): configures build-fuzz with clang++ and -DMCS_FUZZ=ON, builds the
# libFuzzer target test/Mesh_contraction_skeletonization/fuzz, generates a seed corpus of small OFF
# meshes (good and broken), replays the committed regressions, then fuzzes. Exit status 1 if the
# fuzzer found a crash: its input is copied to the regressions folder, which the
# tool_fuzz_regressions test replays, so that the crash becomes a regression test once it is fixed
# and the file committed.
#
# The default run is reproducible, so that the test command gives the same verdict on every
# machine: a fixed seed (FUZZ_SEED, default 1), a fixed number of inputs (FUZZ_RUNS, default 60000,
# about a minute) and a fresh corpus. (A time-bounded random run in CI found a new crash on one run
# and not on the next.) To explore, pass a new seed and a time budget, e.g.
#   FUZZ_SEED=0 FUZZ_RUNS=-1 FUZZ_SECONDS=3600 tools/tests/run_fuzz.sh    (seed 0: random)
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
BUILD=${FUZZ_BUILD_DIR:-$ROOT/build-fuzz}
SECONDS_TO_RUN=${FUZZ_SECONDS:-600}
RUNS=${FUZZ_RUNS:-60000}
SEED=${FUZZ_SEED:-1}
REGRESSIONS=$ROOT/test/Mesh_contraction_skeletonization/fuzz/regressions

command -v clang++ >/dev/null || { echo "run_fuzz.sh: clang++ is required (apt-get install clang)"; exit 1; }
cmake -S "$ROOT" -B "$BUILD" -DCMAKE_CXX_COMPILER=clang++ -DMCS_FUZZ=ON -DMCS_BUILD_TESTS=ON \
      -DMCS_BUILD_TOOLS=OFF -DMCS_BUILD_EXAMPLES=OFF -DMCS_BUILD_BENCHMARKS=OFF -DMCS_BUILD_DOC=OFF >/dev/null
cmake --build "$BUILD" --target fuzz_skeletonization -j "${FUZZ_JOBS:-2}"
FUZZER=$(find "$BUILD" -type f -name fuzz_skeletonization -perm -u+x | head -n 1)
[ -n "$FUZZER" ] || { echo "run_fuzz.sh: fuzz_skeletonization was not built"; exit 1; }

# Seeds: the tool tests' small meshes (tetrahedron, cube with quads, octahedron, open, duplicated,
# non-manifold, zero-area, NaN, truncated, garbage ...), plus the known regressions.
SEEDS=$BUILD/fuzz_seeds CORPUS=$BUILD/fuzz_corpus ARTIFACTS=$BUILD/fuzz_artifacts
rm -rf "$SEEDS" "$ARTIFACTS" "$CORPUS" && mkdir -p "$SEEDS" "$CORPUS" "$ARTIFACTS"
python3 "$ROOT/tools/tests/make_meshes.py" "$SEEDS/all" >/dev/null
find "$SEEDS/all" -name '*.off' -size -4k -exec cp {} "$SEEDS" \;
rm -rf "$SEEDS/all"
cp "$REGRESSIONS"/* "$SEEDS" 2>/dev/null || true

# Replay the regressions first: each must run cleanly.
if ls "$REGRESSIONS"/* >/dev/null 2>&1; then
  "$FUZZER" -runs=0 "$REGRESSIONS"/* 2>&1 | tail -n 3
fi

set +e
"$FUZZER" "$CORPUS" "$SEEDS" -seed="$SEED" -runs="$RUNS" -max_total_time="$SECONDS_TO_RUN" -max_len=4096 -timeout=20 -rss_limit_mb=4096 \
  -artifact_prefix="$ARTIFACTS/" -print_final_stats=1 2>"$BUILD/fuzz.log"
status=$?
set -e
tail -n 15 "$BUILD/fuzz.log"
found=$(find "$ARTIFACTS" -type f | wc -l)
if [ "$status" -ne 0 ] || [ "$found" -gt 0 ]; then
  for f in "$ARTIFACTS"/*; do
    [ -f "$f" ] && cp "$f" "$REGRESSIONS/" && echo "run_fuzz.sh: crash input saved as $REGRESSIONS/$(basename "$f")"
  done
  echo "run_fuzz.sh: the fuzzer found a problem (status $status); see $BUILD/fuzz.log"
  exit 1
fi
echo "run_fuzz.sh: no crash (seed $SEED, $RUNS runs at most, ${SECONDS_TO_RUN} s at most)"
