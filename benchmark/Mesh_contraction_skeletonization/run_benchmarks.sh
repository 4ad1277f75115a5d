#!/usr/bin/env bash
# Builds the benchmark programs, runs the quality evaluation (ours vs CGAL's MCF, issue 4), the
# scaling series (issue 5), the input routes benchmark (issue 45), the structure benchmark
# (issue 47: the pruned skeleton under perturbation, the default pruning level) and the Python
# benchmark (issue 44: the Python module's overhead, batch throughput on Dask), and writes
# benchmark/Mesh_contraction_skeletonization/RESULTS.md: per section a short definition of every
# column, then the current tables, with the machine, the compiler and flags, the code and the date.
# The report is generated whole (no hand-written part): what the figures imply belongs in the user
# manual, and earlier results are in git's history of RESULTS.md.
#
# usage: run_benchmarks.sh [--build DIR] [--full] [--max-vertices N]
#                          [--quality-only | --scaling-only | --fast-path-only | --input-routes-only
#                           | --structure-only | --python-only | --report-only]
#                          [--meshes "elephant armadillo ..."] [--time-limit S] [--output FILE]
#   --build DIR        build folder (default: build/ at the repository root; configured if needed)
#   --full             scaling series up to 1.12M vertices (default: up to 104k). Slow: CGAL's MCF
#                      alone takes ~66 s and 1.7 GB at 416k, ~121 s and 3.2 GB at 711k; the input
#                      routes benchmark with --large (the 416k armadillo with holes, 1M points)
#   --max-vertices N   scaling series up to N vertices
#   --quality-only / --scaling-only
#                      run one part (the scaling part includes the fast-path comparison); the
#                      other part of RESULTS.md is taken from the last run's raw output in
#                      DIR/benchmark_results/ (if any); each section says which code it measured
#   --fast-path-only   only the fast path against the direct solve (needs the scaling series'
#                      meshes in DIR/benchmark_cache/ from an earlier run)
#   --input-routes-only
#                      only input_routes_benchmark.py (open meshes, shells, soups, point clouds
#                      through the command-line tool; its corpus in DIR/input_routes/); the
#                      other sections are taken from the last raw outputs
#   --structure-only   only structure_benchmark.py (the stability of the pruned skeleton under a
#                      6-digit rotation and noise, the scan of pruning levels, the time of the
#                      structure steps, through the command-line tool; its copies of the meshes in
#                      DIR/structure_benchmark/); the other sections are taken from the last raw
#                      outputs
#   --python-only      only python_benchmark.py (the Python module's call against the tool's, batches
#                      of 100 meshes through the tool's --batch, mcs.batch() on Dask and one
#                      process; its corpus in DIR/python_benchmark/); builds the module; the other
#                      sections are taken from the last raw outputs
#   --report-only      run nothing: rewrite the report from the last raw outputs
#   --meshes "..."     quality meshes (names in the CGAL data set, or paths to .off files)
#   --time-limit S     kill a scaling run after S seconds (default: none)
#   --output FILE      where to write the report (default: RESULTS.md beside this script)
# Environment: MCS_BENCHMARK_CODE_LABEL names the code measured when the tree is no git checkout.
# Raw outputs (Markdown and CSV) stay in DIR/benchmark_results/; generated meshes in
# DIR/benchmark_cache/, DIR/input_routes/, DIR/structure_benchmark/ and DIR/python_benchmark/ (never
# in git). The input routes, structure and Python sections lie between markers (<!-- input routes
# begin/end -->, <!-- structure begin/end -->, <!-- python begin/end -->): their scripts with --output
# RESULTS.md write them there too, and a rerun keeps each unless its raw output in
# DIR/benchmark_results/ is newer.
set -euo pipefail

here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
build="$root/build"
scaling_args=()
run_quality=1
run_scaling=1
run_fast_path=1
run_input_routes=1
input_routes_args=()
run_structure=1
run_python=1
meshes="elephant armadillo camel man dino elk hand bull cow homer knot eight bones fandisk triceratops femur"
time_limit=0
output="$here/RESULTS.md"

while [ $# -gt 0 ]; do
  case "$1" in
    --build) build="$(realpath -m "$2")"; shift 2 ;;
    --full) scaling_args+=(--full); input_routes_args+=(--large); shift ;;
    --max-vertices) scaling_args+=(--max-vertices "$2"); shift 2 ;;
    --quality-only) run_scaling=0; run_fast_path=0; run_input_routes=0; run_structure=0; run_python=0; shift ;;
    --scaling-only) run_quality=0; run_input_routes=0; run_structure=0; run_python=0; shift ;;
    --fast-path-only) run_quality=0; run_scaling=0; run_input_routes=0; run_structure=0; run_python=0; shift ;;
    --input-routes-only) run_quality=0; run_scaling=0; run_fast_path=0; run_structure=0; run_python=0; shift ;;
    --structure-only) run_quality=0; run_scaling=0; run_fast_path=0; run_input_routes=0; run_python=0; shift ;;
    --python-only) run_quality=0; run_scaling=0; run_fast_path=0; run_input_routes=0; run_structure=0; shift ;;
    --report-only)
      run_quality=0; run_scaling=0; run_fast_path=0; run_input_routes=0; run_structure=0; run_python=0; shift ;;
    --meshes) meshes="$2"; shift 2 ;;
    --time-limit) time_limit="$2"; shift 2 ;;
    --output) output="$(realpath -m "$2")"; shift 2 ;;
    -h|--help) sed -n '2,49p' "$0"; exit 0 ;;
    *) echo "run_benchmarks.sh: unknown option $1 (see --help)" >&2; exit 2 ;;
  esac
done

# === Build (Release unless the folder was configured otherwise: the report states the flags).
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release
fi
# the topology survey runs the command-line tool: make sure the folder builds it
cmake "$build" -DMCS_BUILD_TOOLS=ON -DMCS_BUILD_BENCHMARKS=ON > /dev/null
cmake --build "$build" --target mcs_quality_evaluation mcs_scaling_benchmark mcs_skeletonize -j "$(nproc)"

cache_value() { sed -n "s/^$1:[A-Z]*=//p" "$build/CMakeCache.txt" | head -n 1; }
mesh_dir="$(cache_value MCS_DATA_DIR)/meshes"
build_type="$(cache_value CMAKE_BUILD_TYPE)"
compiler="$(cache_value CMAKE_CXX_COMPILER)"
# The flags the benchmark programs were really compiled with (CMake's and CGAL's, e.g. -frounding-math).
flags_file="$build/benchmark/Mesh_contraction_skeletonization/CMakeFiles/mcs_quality_evaluation.dir/flags.make"
flags="$(sed -n 's/^CXX_FLAGS = //p' "$flags_file" 2>/dev/null)"
if [ -z "$flags" ]; then
  flags="$(cache_value CMAKE_CXX_FLAGS) $(cache_value "CMAKE_CXX_FLAGS_$(echo "$build_type" | tr '[:lower:]' '[:upper:]')")"
fi
bin="$build/bin"
results="$build/benchmark_results"
mkdir -p "$results"

commit="commit $(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo unknown)"
if [ -n "$(git -C "$root" status --porcelain -- include 2>/dev/null)" ]; then
  commit="$commit + uncommitted changes in include/"
fi
# For a run on an exported tree (git archive), which is no git checkout.
commit="${MCS_BENCHMARK_CODE_LABEL:-$commit}"
# the line under each section's heading: when, on which code, and how loaded the machine was
stamp() { echo "$(date -u '+%Y-%m-%d %H:%M UTC') on $commit, load average before the run: $1"; }

# === Quality (issue 4). The program exits 1 when our pipeline fails on a mesh: that is a result to
# report, so the run goes on.
if [ "$run_quality" = 1 ]; then
  files=()
  for m in $meshes; do
    case "$m" in
      */*|*.off) files+=("$m") ;;
      *) files+=("$mesh_dir/$m.off") ;;
    esac
  done
  echo "== quality evaluation on ${#files[@]} meshes" >&2
  load="$(cut -d ' ' -f 1-3 /proc/loadavg)"
  status=0
  "$bin/mcs_quality_evaluation" --csv "$results/quality.csv" "${files[@]}" > "$results/quality.md.partial" || status=$?
  if [ "$status" -gt 1 ]; then
    echo "mcs_quality_evaluation failed (exit $status)" >&2
    exit "$status"
  fi
  mv "$results/quality.md.partial" "$results/quality.md"
  stamp "$load" > "$results/quality.date"

  # Topology survey (issue 3): every closed manifold triangle mesh of the data set, through the tool.
  echo "== topology survey" >&2
  load="$(cut -d ' ' -f 1-3 /proc/loadavg)"
  python3 "$here/topology_survey.py" "$bin/skeletonize" "$mesh_dir" > "$results/topology.md.partial"
  mv "$results/topology.md.partial" "$results/topology.md"
  stamp "$load" > "$results/topology.date"
  # the same meshes with noise of 0.5 mean edge lengths along the normals (the quality table's noise)
  echo "== topology survey under noise" >&2
  load="$(cut -d ' ' -f 1-3 /proc/loadavg)"
  python3 "$here/topology_survey.py" "$bin/skeletonize" "$mesh_dir" --noise 0.5 --seed 1 > "$results/topology_noisy.md.partial"
  mv "$results/topology_noisy.md.partial" "$results/topology_noisy.md"
  stamp "$load" > "$results/topology_noisy.date"
  # the same meshes through the fast path (issue 5): a proxy of a third of each mesh's vertices
  echo "== topology survey on proxies" >&2
  load="$(cut -d ' ' -f 1-3 /proc/loadavg)"
  python3 "$here/topology_survey.py" "$bin/skeletonize" "$mesh_dir" --proxy-third > "$results/topology_proxy.md.partial"
  mv "$results/topology_proxy.md.partial" "$results/topology_proxy.md"
  stamp "$load" > "$results/topology_proxy.date"
fi

# === Scaling (issue 5).
if [ "$run_scaling" = 1 ]; then
  echo "== scaling series" >&2
  load="$(cut -d ' ' -f 1-3 /proc/loadavg)"
  status=0
  "$bin/mcs_scaling_benchmark" --mesh-dir "$mesh_dir" --cache "$build/benchmark_cache" --time-limit "$time_limit" \
    --csv "$results/scaling.csv" "${scaling_args[@]}" > "$results/scaling.md.partial" || status=$?
  if [ "$status" -gt 1 ]; then
    echo "mcs_scaling_benchmark failed (exit $status)" >&2
    exit "$status"
  fi
  mv "$results/scaling.md.partial" "$results/scaling.md"
  stamp "$load" > "$results/scaling.date"
fi

# === Fast path vs direct solve (issue 5): the quality evaluation of our pipeline on the series'
# meshes that are large enough for the proxy (above 40k vertices) and small enough for a direct
# solve: with the default proxy, without its thin-part stage (--uniform-proxy), with the direct solve
# under the proxy's surgery (--full-resolution-contraction: the contraction alone changes) and with
# no proxy at all (--proxy-vertex-count 0: the surgery at full resolution too).
if [ "$run_fast_path" = 1 ]; then
  proxy_meshes=()
  for m in elephant_loop2 man_loop1 armadillo_loop1; do
    [ -f "$build/benchmark_cache/$m.off" ] && proxy_meshes+=("$build/benchmark_cache/$m.off")
  done
  if [ ${#proxy_meshes[@]} -gt 0 ]; then
    echo "== proxy vs direct solve on ${#proxy_meshes[@]} meshes" >&2
    load="$(cut -d ' ' -f 1-3 /proc/loadavg)"
    # the skeleton table of the evaluation with these options on the meshes
    skeleton_table() {
      "$bin/mcs_quality_evaluation" --no-mcf --no-robustness "$@" "${proxy_meshes[@]}" | sed -n '/^### Skeletons/,/^### /p' | sed '1d;$d'
    }
    # one copy under invisible noise (seed $seed) with these options, as spread_MODE_SEED.csv
    spread_csv() {
      local mode=$1; shift
      "$bin/mcs_quality_evaluation" --no-mcf --no-robustness --perturb 0.02 --seed "$seed" "$@" \
        --csv "$results/spread_${mode}_$seed.csv" "${proxy_meshes[@]}" > /dev/null
    }
    {
      echo "#### With the proxy (default: contraction and surgery on a 20000-vertex proxy, thin parts kept finer)"
      skeleton_table
      echo "#### Without the thin-part stage (--uniform-proxy: the proxy only keeps the input's sampling density)"
      skeleton_table --uniform-proxy
      echo "#### Direct solve, surgery on the proxy (--full-resolution-contraction: the contraction on every vertex, the surgery on the 20000-vertex proxy's connectivity)"
      skeleton_table --full-resolution-contraction
      echo "#### Direct solve at full resolution (--proxy-vertex-count 0: contraction and surgery on every vertex)"
      skeleton_table --proxy-vertex-count 0
      # "The same figures within noise": how much each figure varies by chance, from copies of each
      # mesh under noise too small to see, with the proxy, with the direct solve under the proxy's
      # surgery and with the direct solve at full resolution.
      echo "#### Within noise: 5 copies under invisible noise (0.02 mean edge lengths along the normals, seeds 1-5)"
      echo
      echo "Each cell: the mean over the 5 copies, in parentheses the smallest and largest value."
      echo
      rm -f "$results"/spread_*.csv
      for seed in 1 2 3 4 5; do
        spread_csv proxy
        spread_csv direct --full-resolution-contraction
        spread_csv full --proxy-vertex-count 0
      done
      echo "| mesh | method | nodes | terminals | junctions | samples inside (%) | centredness | centredness per vertex |"
      echo "|---|---|---:|---:|---:|---:|---:|---:|"
      # one row per mesh and method, sorted by mesh, then method
      awk -F, '
        FNR == 1 { next }
        $4 != "ours" { next }
        {
          mode = FILENAME ~ /spread_direct_/ ? "direct solve, surgery on the proxy" : (FILENAME ~ /spread_full_/ ? "direct solve, surgery at full resolution" : "proxy")
          key = $1 SUBSEP mode
          count[key]++
          split("9 10 11 14 15 16", columns, " ")
          for(c = 1; c <= 6; c++) {
            v = $(columns[c]) + 0
            if(columns[c] == 14) v *= 100
            sum[key, c] += v
            if(count[key] == 1 || v < low[key, c]) low[key, c] = v
            if(count[key] == 1 || v > high[key, c]) high[key, c] = v
          }
        }
        END {
          for(key in count) {
            split(key, part, SUBSEP)
            line = "| " part[1] " | " part[2]
            for(c = 1; c <= 6; c++) {
              f = c <= 3 ? "%.1f (%d-%d)" : (c == 4 ? "%.2f (%.2f-%.2f)" : "%.3f (%.3f-%.3f)")
              line = line " | " sprintf(f, sum[key, c] / count[key], low[key, c], high[key, c])
            }
            print line " |"
          }
        }' "$results"/spread_proxy_*.csv "$results"/spread_direct_*.csv "$results"/spread_full_*.csv | LC_ALL=C sort
    } > "$results/proxy.md.partial" || true
    mv "$results/proxy.md.partial" "$results/proxy.md"
    stamp "$load" > "$results/proxy.date"
  else
    echo "run_benchmarks.sh: no scaling meshes in $build/benchmark_cache: run the scaling series first" >&2
  fi
fi

# The Python scripts and the scorer they call need NumPy and SciPy: Debian's interpreter with Debian's
# packages (installed here if missing); sets python_with_numpy.
use_python_with_numpy() {
  local package sudo_cmd=""
  [ "$(id -u)" -ne 0 ] && sudo_cmd="sudo"
  for package in python3-numpy python3-scipy; do
    dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" && continue
    $sudo_cmd apt-get update -qq && DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq "$package" >/dev/null
  done
  python_with_numpy=/usr/bin/python3
  [ -x "$python_with_numpy" ] || python_with_numpy=python3
}

# === Input routes (issue 45): the command-line tool on open meshes, crossing shells, cracks, soups
# and point clouds (a corpus generated in DIR/input_routes/ from the data set, and the data set's own
# open and point-set files). The script prints the whole section, with its own date line. It needs
# numpy and scipy: Debian's interpreter, which has them.
if [ "$run_input_routes" = 1 ]; then
  echo "== input routes" >&2
  use_python_with_numpy
  "$python_with_numpy" "$here/input_routes_benchmark.py" --tool "$bin/skeletonize" --quality "$bin/mcs_quality_evaluation" \
    --data "$(cache_value MCS_DATA_DIR)" --work "$build/input_routes" "${input_routes_args[@]}" > "$results/input_routes.md.partial"
  mv "$results/input_routes.md.partial" "$results/input_routes.md"
fi

# === Structure (issue 47): the pruned skeleton of each quality mesh against the unpruned skeleton of
# its perturbed copies (a rotation written with 6 digits, 3 noisy copies) and the other way round, at
# the tool's default pruning level and at each level of a scan, beside the unpruned and MCF
# Hausdorff distances, and the time of the structure steps. The script prints the whole section, with
# its own date line; it needs NumPy and SciPy (Debian's interpreter).
if [ "$run_structure" = 1 ]; then
  echo "== structure" >&2
  use_python_with_numpy
  structure_meshes=()
  for m in $meshes; do
    case "$m" in
      */*|*.off) structure_meshes+=("$m") ;;
      *) structure_meshes+=("$mesh_dir/$m.off") ;;
    esac
  done
  "$python_with_numpy" "$here/structure_benchmark.py" --tool "$bin/skeletonize" --quality "$bin/mcs_quality_evaluation" \
    --data "$(cache_value MCS_DATA_DIR)" --work "$build/structure_benchmark" --meshes "${structure_meshes[*]}" \
    > "$results/structure.md.partial"
  mv "$results/structure.md.partial" "$results/structure.md"
fi

# === Python (issue 44): the Python module's call against the tool's on the armadillo and the
# elephant, and batches of 100 meshes (the tool's --batch, mcs.batch() on a local Dask cluster of 1
# and 2 workers, one Python process). The script prints the whole section, with its own date line;
# it needs the module (built here: pybind11 and Python's headers), NumPy and dask.distributed
# (Debian's interpreter; install_dependencies.sh installs them).
if [ "$run_python" = 1 ]; then
  echo "== python" >&2
  use_python_with_numpy
  if cmake --build "$build" --target mcs_python_module mcs_python_sources -j "$(nproc)"; then
    "$python_with_numpy" "$here/python_benchmark.py" --build "$build" > "$results/python.md.partial"
    mv "$results/python.md.partial" "$results/python.md"
  else
    echo "run_benchmarks.sh: the Python module does not build (pybind11, python3-dev: see install_dependencies.sh):" \
      "the Python section is not measured" >&2
  fi
fi

# === Report.
cpu="$(lscpu | sed -n 's/^Model name:[[:space:]]*//p' | head -n 1)"
cores="$(nproc)"
memory="$(free -g | awk '/^Mem:/ { print $2 " GiB" }')"
compiler_version="$("$compiler" --version | head -n 1)"
cgal_version="$(sed -n 's/^#define CGAL_VERSION \(.*\)/\1/p' /usr/include/CGAL/version.h 2>/dev/null | head -n 1)"
eigen_version="$(awk '/#define EIGEN_(WORLD|MAJOR|MINOR)_VERSION/ { v = v (v ? "." : "") $3 } END { print v }' /usr/include/eigen3/Eigen/src/Core/util/Macros.h 2>/dev/null)"
section() { # file date-file
  if [ -f "$1" ]; then
    [ -f "$2" ] && echo "Measured $(cat "$2")." && echo
    cat "$1"
  else
    echo "_Not measured yet: run \`run_benchmarks.sh\`._"
  fi
}

# A section between its markers (the input routes, the structure, Python): the one already in the
# report (written by its script's --output or by an earlier run) unless the raw output of this run
# or of the last one is newer, or the report has none.
# usage: marked_section NAME RAW_MARKDOWN TITLE OPTION
marked_section() {
  local begin="<!-- $1 begin -->" end="<!-- $1 end -->" section=""
  [ -f "$output" ] && section="$(sed -n "/^$begin\$/,/^$end\$/p" "$output")"
  if [ -f "$2" ] && { [ -z "$section" ] || [ "$2" -nt "$output" ]; }; then
    section="$(printf '%s\n' "$begin"; cat "$2"; printf '%s' "$end")"
  elif [ -z "$section" ]; then
    section="$(printf '%s\n%s\n\n%s\n%s' "$begin" "$3" "_Not measured yet: run \`run_benchmarks.sh $4\`._" "$end")"
  fi
  printf '%s' "$section"
}
input_routes="$(marked_section "input routes" "$results/input_routes.md" \
  '## Input routes: open, multi-shell, soups and point clouds' --input-routes-only)"
structure="$(marked_section structure "$results/structure.md" \
  '## Structure: the pruned skeleton under perturbation, and the default pruning level' --structure-only)"
python_section="$(marked_section python "$results/python.md" \
  '## Python module: the overhead of a call, and batch throughput' --python-only)"

# The scaling curve (issue 5: "show the curve"), an SVG next to the report, drawn from the table.
scaling_figure=""
if [ -f "$results/scaling.md" ] && python3 "$here/plot_scaling.py" "$results/scaling.md" "$(dirname "$output")/scaling.svg"; then
  scaling_figure='![The scaling series: seconds, microseconds per vertex and peak memory against the number of vertices, ours and MCF (log scales)](scaling.svg)'
fi

tmp="$output.partial"
{
  cat <<EOF
# Benchmark results

Generated by \`benchmark/Mesh_contraction_skeletonization/run_benchmarks.sh\` on $(date -u '+%Y-%m-%d'); do not
edit by hand, rerun the script (\`--help\` for its options). This file holds the current tables and
what their columns mean; the user manual (chapter "Performance" and "Limits") says what they imply,
and earlier results are in git's history of this file.

- Machine: $cpu, $cores cores, $memory memory
- Compiler: $compiler_version; build type $build_type, flags \`$(echo $flags)\`
- Libraries: CGAL ${cgal_version:-?}, Eigen ${eigen_version:-?}; ours with its default options and solver traits
- Code: $commit in this run; the line under each section's heading names the code it measured
- The machine may be shared: the load average before each run is given with its date (on 2 cores,
  a load above 1 means other processes competed for the CPU and wall times are inflated; the
  scaling table's CPU column is less affected).

## Quality: ours vs CGAL's Mean_curvature_flow_skeletonization

Both methods with their default parameters, on the same \`Surface_mesh\` in the same process
(\`mcs_quality_evaluation\`, built with the flags above), on meshes of CGAL's data set.

Definitions:
- **vertices**, **genus**: of the input mesh (genus summed over its components). **time (s)**:
  wall-clock seconds of the whole skeletonization, mesh already in memory. **iterations**: our
  contraction iterations (MCF's are not counted: "-").
- **nodes**, **terminals** (nodes of degree 1), **junctions** (degree >= 3), **components** of the
  skeleton graph; **cycles**: its independent cycles, E - V + C; for a closed mesh it should equal
  the genus.
- **samples inside** (%): every node plus 20 evenly spaced interior points on every edge, tested with
  \`CGAL::Side_of_triangle_mesh\` (on the boundary counts as inside).
- **centredness** (higher is better, in [0, 1]): per node k, c_k = d(p_k, surface) / r_k, where d is
  the distance from the node to the closest point of the mesh (AABB tree) and r_k the mean distance
  from the node to the input vertices of its region (the vertices the skeleton maps to it); c_k = 0 for
  a node outside the mesh. Since every vertex lies on the surface, d <= r_k, and c_k = 1 only for a
  node as far from the surface as from all its vertices (the centre of a round cross-section). The
  score is the mean of c_k over the nodes. **Centredness per vertex**: the mean of c_k over the input
  vertices (each vertex counts its node's c_k, so each node weighs as much as its region). The mean over
  nodes rises with the number of nodes a method puts in thick parts, where c_k is high (short regions
  of a wide tube); the mean over vertices depends much less on the node density, which depends on the
  mesh's resolution (our direct solve) and differs between the methods.
- **robustness** (each cell, in % of the input's bounding-box diagonal): the skeleton of the
  transformed mesh, mapped back by the inverse transformation, against the skeleton of the input:
  symmetric Hausdorff distance between the two sampled skeletons (each sample to the nearest point
  of the other skeleton's edges); in parentheses the mean sample distance, which tells one moved
  branch from a global drift; n = the transformed run's node count where it differs.
  Transformations: a random rotation (seeded), uniform scaling by 1e-3 and 1e3, a random
  order of vertices and faces, the coordinates rounded to single precision (what an STL file or a
  float PLY file keeps: a relative change of at most 6e-8), the rotated mesh with its coordinates
  written with 6 significant digits (what \`%g\` and C++ streams write by default, so what a user who
  rotates a mesh and saves it gets: a relative change of at most 5e-6), a translation by 1000
  bounding-box diagonals (a scan in georeferenced coordinates, whose doubles keep about 1e-13 of the
  shape's size), the mirror image (x -> -x, its faces reversed so that they face out: a mirrored
  character), Gaussian noise of standard deviation 0.5 x mean edge length along the vertex normals.
  The noise is drawn for 3 copies of each mesh: the noise column is the first copy, the next column
  the mean and the range of the Hausdorff distances over the 3; one copy's change depends on where
  its noise happened to make or remove a branch, so the target is judged on the worst copy. CGAL's
  MCF gives different skeletons from one run to the next on the same input, so its robustness
  numbers vary between runs of the script.
- **targets**: the goals set for our skeleton, each with the measured value and the meshes that
  miss it.

$(section "$results/quality.md" "$results/quality.date")

## Topology: skeleton cycles against the genus

\`topology_survey.py\` runs the command-line tool (\`skeletonize\`, built with the flags above) on
every closed, 2-manifold, triangulated OFF mesh of CGAL's data set and compares, per component, the
skeleton's independent cycles with the genus it computes from the file (Euler characteristic).

Definitions: one row per mesh where they differ (none: the table is empty). **vertices**: of the
file; **genus** and **skeleton cycles**: one number per component; **tool**: whether the tool warned,
as it must ("homotopic": false in the JSON and a warning on stderr). The line under the table counts
the meshes and lists those with tunnels (genus per component in brackets).

$(section "$results/topology.md" "$results/topology.date")

The same survey on copies of the meshes with Gaussian noise of 0.5 mean edge lengths along the
vertex normals (\`topology_survey.py --noise 0.5 --seed 1\`; the genus is that of the file), with the
tool's wall-clock time and node count on each clean mesh and its noisy copy: **clean (s)** and
**noisy (s)** are wall-clock seconds of one run of the tool (reading and writing included), the
table lists the 8 meshes whose time grew most.

$(section "$results/topology_noisy.md" "$results/topology_noisy.date")

The same survey through the fast path for large meshes: every mesh of at least 300
vertices contracted on a proxy of a third of its vertices (\`topology_survey.py --proxy-third\`, the
tool's \`--proxy-vertices\`). The data set's meshes with many tunnels are all below the default proxy
threshold (40000 vertices), so this is where the proxy meets them.

$(section "$results/topology_proxy.md" "$results/topology_proxy.date")

## Scaling: whole pipeline on Loop-subdivided meshes

Each run is a separate process (\`mcs_scaling_benchmark --run\`, built with the flags above): read the
OFF file, skeletonize, write the skeleton (polylines) and the vertex correspondence. Both methods run
with the allocator settings of the command-line tool (\`keep_freed_memory_for_reuse()\`, transparent
huge pages). Series: elephant at Loop levels 0-4, armadillo at levels 0-2 (level 3 has 1.66M
vertices: \`--max-vertices 1700000\`), man at level 3 (1.12M); default up to 104k vertices, \`--full\`
for all up to 1.12M.

Definitions (times in wall-clock seconds):
- **read (s)**: ours, the checked reader and repair that the command-line tool runs; MCF, CGAL's
  \`read_polygon_mesh()\`. **contraction (s)**: ours, input validation, setup, the proxy
  simplification (above 40000 vertices) and all iterations; MCF, \`contract_until_convergence()\`
  (with its remeshing). **surgery (s)**: ours, the connectivity surgery; MCF,
  \`convert_to_skeleton()\`. **refinement (s)**: ours, the embedding refinement (MCF has none: "-").
  **write (s)**: the polylines and the correspondence. **total (s)**: the whole run.
- **CPU (s)**: user + system time of the run's process (less sensitive to other load on the machine;
  above total where a second thread ran). **total / vertex (us)**: total over the vertex count, in
  microseconds. **contraction / vertex / iteration (us)**: contraction time over vertices and
  iterations.
- **peak memory (MiB)**: \`ru_maxrss\` of the run's own process (\`wait4\`). **iterations**, **nodes**:
  of the run. **MCF time / ours**: MCF's total over ours (> 1: ours is faster); **ours memory / MCF**:
  our peak memory over MCF's.

$(section "$results/scaling.md" "$results/scaling.date")

$scaling_figure

## Fast path vs direct solve

Our pipeline on the scaling series' meshes above the proxy threshold (40000 vertices), evaluated as
in the quality section: with the default proxy (contraction and surgery on a 20000-vertex proxy,
thin parts kept finer), without its thin-part stage (\`--uniform-proxy\`), with the direct solve
under the proxy's surgery (\`--full-resolution-contraction\`: the contraction runs on every vertex,
the surgery on the proxy's connectivity, so that only the contraction differs from the default)
and with the direct solve at full resolution (\`--proxy-vertex-count 0\`: the surgery on every
vertex too, where its result depends on the resolution). Then the spread of each figure over copies
of each mesh under noise too small to see (\`mcs_quality_evaluation --perturb 0.02\`), the yardstick
for "the same figures within noise".

Definitions: the columns of the four skeleton tables are those of the quality section (time: the
whole skeletonization, mesh in memory). In the last table each cell is the mean over the 5 copies,
in parentheses the smallest and largest value; **method** names the mode: "proxy" (the default),
"direct solve, surgery on the proxy" (\`--full-resolution-contraction\`), "direct solve, surgery at
full resolution" (\`--proxy-vertex-count 0\`).

$(section "$results/proxy.md" "$results/proxy.date")

$input_routes

$structure

$python_section
EOF
} > "$tmp"
mv "$tmp" "$output"
echo "wrote $output" >&2
