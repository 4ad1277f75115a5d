#!/usr/bin/env bash
# Bounded fuzzing run (issue 6): configures build-fuzz with clang++ and -DMCS_FUZZ=ON, builds the two
# libFuzzer targets of test/Mesh_contraction_skeletonization/fuzz (fuzz_skeletonization: OFF input;
# fuzz_mesh_formats: OBJ, PLY and STL input, the first byte of an input picks the format), generates
# seed corpora of small meshes (good and broken), replays the committed regressions, then fuzzes each
# target. Exit status 1 if a fuzzer found a crash: its input is copied to the regressions folder (as a
# plain .obj/.ply/.stl file for the second target), which the tool_fuzz_regressions test replays, so
# that the crash becomes a regression test once it is fixed and the file committed.
#
# The default run is reproducible, so that the test command gives the same verdict on every
# machine: a fixed seed (FUZZ_SEED, default 1), a fixed number of inputs (FUZZ_RUNS, default 60000,
# about two minutes; FUZZ_FORMAT_RUNS for the second target, default 60000, about one minute) and a
# fresh corpus. (A time-bounded random run in CI found a new crash on one run and not on the next.)
# To explore, pass a new seed and a time budget, e.g.
#   FUZZ_SEED=0 FUZZ_RUNS=-1 FUZZ_SECONDS=3600 tools/tests/run_fuzz.sh    (seed 0: random)
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
BUILD=${FUZZ_BUILD_DIR:-$ROOT/build-fuzz}
SECONDS_TO_RUN=${FUZZ_SECONDS:-600}
RUNS=${FUZZ_RUNS:-60000}
FORMAT_RUNS=${FUZZ_FORMAT_RUNS:-60000}
SEED=${FUZZ_SEED:-1}
REGRESSIONS=$ROOT/test/Mesh_contraction_skeletonization/fuzz/regressions

command -v clang++ >/dev/null || { echo "run_fuzz.sh: clang++ is required (apt-get install clang)"; exit 1; }
# The fuzz targets sit in the tests' folder (MCS_BUILD_TESTS=ON); CGAL's data set, which they do
# not read, is the one build/ already unpacked, if any, rather than a second copy.
DATA=()
[ -f "$ROOT/build/data/meshes/elephant.off" ] && DATA=(-DMCS_DATA_DIR="$ROOT/build/data")
cmake -S "$ROOT" -B "$BUILD" -DCMAKE_CXX_COMPILER=clang++ -DMCS_FUZZ=ON -DMCS_BUILD_TESTS=ON \
      -DMCS_BUILD_TOOLS=OFF -DMCS_BUILD_EXAMPLES=OFF -DMCS_BUILD_BENCHMARKS=OFF -DMCS_BUILD_DOC=OFF \
      "${DATA[@]}" >/dev/null
cmake --build "$BUILD" --target mcs_fuzz_skeletonization mcs_fuzz_mesh_formats -j "${FUZZ_JOBS:-2}"
fuzzer_path() {
  local path
  path=$(find "$BUILD" -type f -name "$1" -perm -u+x | head -n 1)
  [ -n "$path" ] || { echo "run_fuzz.sh: $1 was not built" >&2; exit 1; }
  echo "$path"
}
OFF_FUZZER=$(fuzzer_path fuzz_skeletonization)
FORMAT_FUZZER=$(fuzzer_path fuzz_mesh_formats)
shopt -s nullglob

# Seeds: the tool tests' small meshes (tetrahedron, cube with quads, octahedron, open, duplicated,
# non-manifold, zero-area, NaN, truncated, garbage ...), plus the known regressions. The second
# target's seeds and regressions get their format's letter in front.
MESHES=$BUILD/fuzz_meshes OFF_SEEDS=$BUILD/fuzz_seeds FORMAT_SEEDS=$BUILD/fuzz_format_seeds
OFF_REGRESSIONS=$BUILD/fuzz_regressions FORMAT_REGRESSIONS=$BUILD/fuzz_format_regressions
rm -rf "$MESHES" "$OFF_SEEDS" "$FORMAT_SEEDS" "$OFF_REGRESSIONS" "$FORMAT_REGRESSIONS"
mkdir -p "$OFF_SEEDS" "$FORMAT_SEEDS" "$OFF_REGRESSIONS" "$FORMAT_REGRESSIONS"
python3 "$ROOT/tools/tests/make_meshes.py" "$MESHES" >/dev/null
format_letter() { case "$1" in *.obj) echo o ;; *.ply) echo p ;; *.stl) echo s ;; esac; }
find "$MESHES" -name '*.off' -size -4k -exec cp {} "$OFF_SEEDS" \;
for f in "$REGRESSIONS"/*.off; do cp "$f" "$OFF_SEEDS/" && cp "$f" "$OFF_REGRESSIONS/"; done
for f in $(find "$MESHES" \( -name '*.obj' -o -name '*.ply' -o -name '*.stl' \) -size -4k) "$REGRESSIONS"/*.obj "$REGRESSIONS"/*.ply "$REGRESSIONS"/*.stl; do
  { printf '%s' "$(format_letter "$f")"; cat "$f"; } > "$FORMAT_SEEDS/$(basename "$f")"
done
for f in "$REGRESSIONS"/*.obj "$REGRESSIONS"/*.ply "$REGRESSIONS"/*.stl; do
  cp "$FORMAT_SEEDS/$(basename "$f")" "$FORMAT_REGRESSIONS/"
done
rm -rf "$MESHES"

# fuzz NAME FUZZER RUNS SEEDS REGRESSION_INPUTS: replays the regressions (each must run cleanly), then
# fuzzes from a fresh corpus; sets found=1 and saves the crash inputs on a problem.
found=0
fuzz() {
  local name=$1 fuzzer=$2 runs=$3 seeds=$4 replay=$5
  local corpus=$BUILD/${name}_corpus artifacts=$BUILD/${name}_artifacts log=$BUILD/${name}.log
  rm -rf "$corpus" "$artifacts" && mkdir -p "$corpus" "$artifacts"
  local inputs=("$replay"/*)
  if [ ${#inputs[@]} -gt 0 ]; then
    "$fuzzer" -runs=0 "${inputs[@]}" 2>&1 | tail -n 3
  fi
  set +e
  "$fuzzer" "$corpus" "$seeds" -seed="$SEED" -runs="$runs" -max_total_time="$SECONDS_TO_RUN" -max_len=4096 -timeout=20 \
    -rss_limit_mb=4096 -artifact_prefix="$artifacts/" -print_final_stats=1 2>"$log"
  local status=$?
  set -e
  echo "== $name" && tail -n 15 "$log"
  local crashes=("$artifacts"/*)
  if [ "$status" -ne 0 ] || [ ${#crashes[@]} -gt 0 ]; then
    for f in "${crashes[@]}"; do
      local saved=$REGRESSIONS/$(basename "$f")
      if [ "$name" = fuzz_format ]; then
        # the first byte is the format's letter: save the file itself, with its extension
        case "$(head -c 1 "$f")" in o) saved=$saved.obj ;; p) saved=$saved.ply ;; s) saved=$saved.stl ;; *) saved=$saved.bin ;; esac
        tail -c +2 "$f" > "$saved"
      else
        cp "$f" "$saved"
      fi
      echo "run_fuzz.sh: crash input saved as $saved"
    done
    echo "run_fuzz.sh: $name found a problem (status $status); see $log"
    found=1
  fi
}
fuzz fuzz "$OFF_FUZZER" "$RUNS" "$OFF_SEEDS" "$OFF_REGRESSIONS"
fuzz fuzz_format "$FORMAT_FUZZER" "$FORMAT_RUNS" "$FORMAT_SEEDS" "$FORMAT_REGRESSIONS"
[ "$found" -eq 0 ] || exit 1
echo "run_fuzz.sh: no crash (seed $SEED, $RUNS OFF and $FORMAT_RUNS OBJ/PLY/STL runs at most, ${SECONDS_TO_RUN} s at most each)"
