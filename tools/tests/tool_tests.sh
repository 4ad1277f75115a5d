#!/usr/bin/env bash
# Tests of the command-line tool, one case per CTest test (tools/CMakeLists.txt).
# Usage: tool_tests.sh CASE TOOL WORKDIR PYTHON3 MESH_DIR
# Every case generates its inputs (make_meshes.py) in WORKDIR, runs the tool and asserts exit
# status, messages and the properties of the outputs (check_outputs.py).
set -uo pipefail
CASE=$1 TOOL=$2 WORK=$3 PY=$4 MESHES=$5
HERE=$(cd "$(dirname "$0")" && pwd)
rm -rf "$WORK" && mkdir -p "$WORK" && cd "$WORK" || exit 1
"$PY" "$HERE/make_meshes.py" m || exit 1

fail() { echo "FAIL [$CASE]: $*"; exit 1; }

# run EXPECTED_STATUS ARGS...: runs the tool, keeps stderr in err.txt, checks the exit status.
run() {
  local expected=$1; shift
  "$TOOL" "$@" >out.txt 2>err.txt
  local status=$?
  [ "$status" -eq "$expected" ] || { cat err.txt; fail "exit $status, expected $expected: skeletonize $*"; }
}
# stderr_has REGEX: the last run's stderr matches (extended regex).
stderr_has() { grep -Eq -- "$1" err.txt || { cat err.txt; fail "stderr does not match '$1'"; }; }
# one_line: an error is reported as one line.
one_line() { [ "$(grep -c . err.txt)" -eq 1 ] || { cat err.txt; fail "expected a one-line message"; }; }
check() { "$PY" "$HERE/check_outputs.py" "$@" || fail "outputs: check_outputs.py $*"; }
vertices_of() { "$PY" -c "import sys; t=[l.split('#')[0].split() for l in open(sys.argv[1])]; t=[x for x in t if x]; print(t[1][0])" "$1"; }
# route_of JSON: the route and, when wrapped, the wrap's vertex count ("None" without a wrap key).
route_of() { "$PY" -c "import json, sys; i = json.load(open(sys.argv[1]))['input']; print(i['route'], i.get('wrap', {}).get('vertices'))" "$1"; }
faces_of() { "$PY" -c "import sys; t=[l.split('#')[0].split() for l in open(sys.argv[1])]; t=[x for x in t if x]; print(t[1][1])" "$1"; }

case "$CASE" in
help)
  run 0 --help
  for option in --contracted --json --obj --polylines --correspondence --svg --skip-refinement --uniform-proxy --full-resolution-contraction --quiet \
                --help --contraction-strength --attraction-weight --max-iterations --node-spacing --fill-holes --no-repair \
                --wrap --wrap-alpha --wrap-offset --keep-outliers --closed-mesh --version \
                --prune --prune-level --prune-branches --root --bone-angle --svg-bones --swc --bvh --gltf \
                --batch --out-dir --formats --jobs --timeout summary.csv; do
    grep -q -- "$option" out.txt || fail "--help does not document $option"
  done
  grep -q "unreferenced" out.txt || fail "--help does not say where unreferenced vertices go"
  grep -q "FILE '-' is standard output" out.txt || fail "--help does not say what '-' means"
  run 0 --version
  grep -Eqx "skeletonize [0-9]+\.[0-9]+\.[0-9]+" out.txt || fail "--version printed '$(cat out.txt)'"
  [ ! -s err.txt ] || fail "--version wrote on stderr: $(cat err.txt)"
  ;;
usage_errors)
  run 2 --no-such-option; stderr_has "unknown option"; one_line
  run 2 m/tetrahedron.off --json; stderr_has "needs a value"
  run 2 m/tetrahedron.off --contraction-strength abc; stderr_has "contraction-strength"
  run 2 m/tetrahedron.off --contraction-strength -1
  run 2 m/tetrahedron.off --attraction-weight nan
  run 2 m/tetrahedron.off --node-spacing 0; stderr_has "node-spacing"
  run 2 m/tetrahedron.off --node-spacing inf
  run 2 m/tetrahedron.off --max-iterations 0
  run 2 m/tetrahedron.off --max-iterations 2.5
  run 2 m/tetrahedron.off m/cube_quads.off; stderr_has "more than one input"
  run 2 m/tetrahedron.off --quiet=yes
  run 2 m/tetrahedron.off --json a.json --obj a.json; stderr_has "same file"
  run 2 m/tetrahedron.off --json - --obj -; stderr_has "^skeletonize: --json and --obj both write to standard output"; one_line
  run 2 m/tetrahedron.off --svg - --closed-mesh=-; stderr_has "--svg and --closed-mesh both write to standard output"
  run 2 --version=1; stderr_has "takes no value"
  ;;
missing_empty_garbage)
  for f in m/does_not_exist.off m/empty.off m/garbage.off m/garbage_text.off m/truncated.off m/bad_index.off m/no_faces.off; do
    run 3 "$f" --quiet; stderr_has "$f"; one_line
  done
  run 3 m/does_not_exist.off; stderr_has "cannot open"
  run 3 m/empty.off; stderr_has "empty"
  run 3 m/bad_index.off; stderr_has "m/bad_index.off: .*face 3 .*9"
  run 3 m/no_faces.off; stderr_has "m/no_faces.off: the input is flat"
  run 3 m/no_faces.off --wrap never; stderr_has "no faces"
  run 3 m; stderr_has "m: is a folder"
  run 3 m/truncated_binary.off; stderr_has "m/truncated_binary.off: truncated binary OFF"; one_line
  # PLY headers that CGAL 5.5's reader accepts and then crashes on (null pointer; found by fuzzing)
  body='0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n'
  faces='element face 4\nproperty list uchar int vertex_indices\n'
  printf "ply\nformat ascii 1.0\nproperty float x\nelement vertex 4\nproperty float y\nproperty float z\n${faces}end_header\n$body" > early_property.ply
  printf "ply\nformat ascii 1.0\nelement vertex 4\nproperty int x\nproperty int y\nproperty int z\n${faces}end_header\n$body" > int_coordinates.ply
  printf "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n${faces}element halfedge 1\nproperty float source\nproperty float target\nend_header\n${body}0 1\n" > float_halfedge.ply
  run 3 early_property.ply; stderr_has "early_property.ply: not a valid ply mesh \(header line 3: a property before any element\)"; one_line
  run 3 int_coordinates.ply; stderr_has "int_coordinates.ply: .*vertex coordinate x of type int"; one_line
  run 3 float_halfedge.ply; stderr_has "float_halfedge.ply: .*halfedge source of type float"; one_line
  # a face element CGAL cannot read faces from: one line of ours, not CGAL's line on stderr before it
  printf "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\nelement face 4\nproperty list uchar ushort vertex_indices\nend_header\n$body" > ushort_faces.ply
  run 3 ushort_faces.ply; stderr_has "ushort_faces.ply: .*header line 7: a face element without a list of int or uint vertex_indices"; one_line
  # element counts CGAL reads wrongly (-4 as 2^64 - 4) or loops over without reading (found by fuzzing)
  printf "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n${faces}element extra -4\nend_header\n$body" > negative_count.ply
  printf "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n${faces}element extra 99999999999\nend_header\n$body" > huge_count.ply
  run 3 negative_count.ply; stderr_has "negative_count.ply: .*header line 9: element extra with count '-4'"; one_line
  run 3 huge_count.ply; stderr_has "huge_count.ply: .*header line 9: element extra with count '99999999999'"; one_line
  # CGAL's reader writes its own complaint on stderr: it becomes part of our one line
  printf "ply\nformat ascii_or_not 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n${faces}end_header\n$body" > bad_format.ply
  run 3 bad_format.ply; stderr_has "^skeletonize: error: bad_format.ply: not a valid ply mesh .*; CGAL's reader said: Error: unknown file format \"ascii_or_not\""; one_line
  ;;
unknown_extension)
  run 3 m/tetrahedron.dat; stderr_has "m/tetrahedron.dat.*unknown file extension"; one_line
  run 3 m/tetrahedron_noext; stderr_has "unknown file extension"
  ;;
non_finite)
  run 3 m/nan.off; stderr_has "m/nan.off: vertex 2 has a non-finite coordinate"; one_line
  run 3 m/inf.off; stderr_has "m/inf.off: vertex 3 has a non-finite coordinate"
  run 3 m/nan.obj; stderr_has "m/nan.obj: vertex 1 has a non-finite coordinate"
  run 3 m/nan.stl; stderr_has "m/nan.stl: vertex 3 has a non-finite coordinate"
  ;;
output_is_input)
  cp m/tetrahedron.off in.off
  before=$(cksum < in.off)
  for opt in --json --obj --polylines --correspondence --contracted --svg; do
    run 2 in.off $opt in.off; stderr_has "input file"
    run 2 in.off $opt ./in.off
    run 2 in.off $opt "$PWD/m/../in.off"
  done
  ln -s in.off link.off
  run 2 in.off --contracted link.off
  ln in.off hard.off
  run 2 in.off --contracted hard.off
  [ "$(cksum < in.off)" = "$before" ] || fail "the input file changed"
  ;;
tetrahedron)
  # A tiny mesh in every supported format: a valid skeleton (a node or a short path).
  for f in tetrahedron.off tetrahedron_binary.off tetrahedron.obj tetrahedron.ply tetrahedron.stl; do
    run 0 m/$f --json t.json --correspondence t.csv --obj t.obj --polylines t.txt --contracted c.off --svg t.svg
    stderr_has "contraction iteration 1, volume ratio"
    check t.json 4 --components 1 --cycles 0 --csv t.csv --obj t.obj --polylines t.txt --contracted c.off 4 --svg t.svg
  done
  ;;
cube_quads)
  run 0 m/cube_quads.off --json c.json --correspondence c.csv --contracted c.off
  stderr_has "6 faces with more than 3 vertices triangulated"
  check c.json 8 --components 1 --cycles 0 --csv c.csv --contracted c.off 6
  ;;
octahedron)
  run 0 m/octahedron.off --json o.json --svg o.svg
  check o.json 6 --components 1 --cycles 0 --svg o.svg
  grep -q "simplified" o.svg && fail "the SVG of an octahedron says it is simplified"
  # '-' is standard output: the JSON alone there, parseable; progress and summary on stderr; no
  # file named '-'
  run 0 m/octahedron.off --json - --obj o.obj
  check out.txt 6 --components 1 --cycles 0 --obj o.obj
  stderr_has "contraction iteration 1"
  stderr_has "^skeletonize: m/octahedron.off: [0-9]+ nodes, [0-9]+ edges"
  [ ! -e ./- ] || fail "a file named '-' was written"
  for opt in --obj --polylines --correspondence --contracted --svg --closed-mesh; do
    run 0 m/octahedron.off --quiet --json o.json $opt -
    [ -s out.txt ] || fail "$opt -: nothing on standard output"
    [ ! -e ./- ] || fail "$opt -: a file named '-' was written"
  done
  run 0 m/octahedron.off --quiet --svg -
  check o.json 6 --svg out.txt
  run 0 m/octahedron.off --quiet --correspondence -
  cmp -s out.txt <("$TOOL" m/octahedron.off --quiet --correspondence o.csv 2>/dev/null; cat o.csv) \
    || fail "--correspondence - differs from the file"
  if [ -w /dev/full ]; then # standard output that cannot be written: status 1
    "$TOOL" m/octahedron.off --quiet --json - >/dev/full 2>err.txt; status=$?
    [ $status -eq 1 ] || fail "--json - on a full device: exit $status"
    stderr_has "standard output: cannot write"
  fi
  # The JSON's parameters: every option as given, the others at their defaults.
  run 0 m/octahedron.off --json p.json --contraction-strength 0.004 --attraction-weight 2 --max-iterations 20 \
    --proxy-vertices 0 --uniform-proxy --node-spacing 1.5 --skip-refinement --fill-holes --no-repair
  check p.json 6 --parameter skeletonization.contraction_strength 0.004 --parameter skeletonization.attraction_weight 2 \
    --parameter skeletonization.max_iterations 20 --parameter skeletonization.proxy_vertex_count 0 \
    --parameter skeletonization.proxy_adapts_to_thickness false --parameter skeletonization.node_spacing 1.5 \
    --parameter skeletonization.contract_at_full_resolution false --parameter skeletonization.volume_ratio_threshold 1e-6 \
    --parameter skip_refinement true --parameter input.fill_holes true --parameter input.repair false \
    --parameter input.wrap auto --parameter input.relative_alpha 0 --parameter input.remove_outliers true
  check o.json 6 --parameter skeletonization.contraction_strength 2e-3 --parameter skeletonization.node_spacing 0.75 \
    --parameter skeletonization.max_iterations 30 --parameter skeletonization.proxy_vertex_count 20000 \
    --parameter skeletonization.proxy_adapts_to_thickness true --parameter skip_refinement false \
    --parameter input.repair true
  run 0 m/octahedron.off --json w.json --wrap always --wrap-alpha 0.05 --wrap-offset 0.002 --keep-outliers \
    --full-resolution-contraction
  check w.json 6 --parameter input.wrap always --parameter input.relative_alpha 0.05 \
    --parameter input.relative_offset 0.002 --parameter input.remove_outliers false \
    --parameter skeletonization.contract_at_full_resolution true
  # A large mesh is drawn simplified: the picture stays a few MB (47,680 triangles: 13.6 MB before).
  "$PY" "$HERE/make_meshes.py" m --large || exit 1
  run 0 m/ellipsoid_large.off --quiet --proxy-vertices 1000 --skip-refinement --json l.json --svg l.svg
  check l.json "$(vertices_of m/ellipsoid_large.off)" --components 1 --svg l.svg
  size=$(stat -c %s l.svg)
  [ "$size" -lt 5000000 ] || fail "the SVG of a mesh of 47,680 triangles has $size bytes"
  polygons=$(grep -c "<polygon" l.svg)
  [ "$polygons" -le 45000 ] || fail "the SVG draws $polygons polygons (3 views of at most 15000)"
  grep -q "mesh drawn simplified: [0-9]* of 47680 triangles" l.svg || fail "the SVG does not say it is simplified"
  ;;
hole)
  # --wrap never: an open mesh is an error unless --fill-holes; the default fills the holes itself.
  run 3 m/cube_open1.off --wrap never; stderr_has "m/cube_open1.off: .*1 boundary loop \\(--fill-holes closes them\\)"; one_line
  run 3 m/cube_open2.off --wrap never; stderr_has "2 boundary loops"
  run 0 m/cube_open1.off --wrap never --fill-holes --json h.json --correspondence h.csv
  stderr_has "holes filled"
  check h.json 8 --components 1 --cycles 0 --csv h.csv
  run 0 m/cube_open1.off --json h1.json
  stderr_has "holes filled"
  check h1.json 8 --components 1 --cycles 0
  route_of h1.json | grep -qx "holes_filled None" || fail "cube_open1: route $(route_of h1.json)"
  run 0 m/cube_open2.off --json h2.json
  check h2.json 8 --components 1
  run 3 m/flat.off --fill-holes --wrap never; stderr_has "m/flat.off: .*encloses no volume"; one_line
  run 3 m/flat.off; stderr_has "m/flat.off: the input is flat .*encloses no volume"; one_line
  ;;
wrap)
  # Point clouds in every format: wrapped, every point in one node.
  n=$(vertices_of m/ellipsoid_cloud.off)
  for f in ellipsoid_cloud.xyz ellipsoid_cloud.off ellipsoid_cloud.ply; do
    run 0 m/$f --json c.json --correspondence c.csv --closed-mesh c.off
    stderr_has "wrapped \(a point set\)"
    check c.json "$n" --components 1 --cycles 0 --csv c.csv
    route_of c.json | grep -q "^wrapped [0-9]" || fail "$f: route $(route_of c.json)"
    "$PY" - c.json c.off <<'EOF' || fail "$f: the JSON's wrap record or the closed mesh is wrong"
import json, sys
w = json.load(open(sys.argv[1]))["input"]["wrap"]
assert w["reason"] == "a point set" and w["alpha"] > 0 and w["offset"] > 0 and w["seconds"] >= 0, w
t = [l.split() for l in open(sys.argv[2]) if l.strip() and not l.startswith("#")]
assert t[0][0] == "OFF" and int(t[1][0]) == w["vertices"] and int(t[1][1]) == w["faces"], (t[1], w)
EOF
  done
  # A closed mesh goes straight (no "wrap" key), unless the wrap is asked for.
  run 0 m/ellipsoid.off --json d.json
  route_of d.json | grep -qx "as_given None" || fail "ellipsoid: route $(route_of d.json)"
  run 0 m/ellipsoid.off --wrap always --wrap-alpha 0.05 --wrap-offset 0.002 --json a.json
  check a.json "$(vertices_of m/ellipsoid.off)" --components 1 --cycles 0
  "$PY" - <<'EOF' || fail "--wrap-alpha / --wrap-offset not applied as fractions of the diagonal"
import json, math
w = json.load(open("a.json"))["input"]["wrap"]
d = math.sqrt(6 ** 2 + 2 ** 2 + 2 ** 2)  # the ellipsoid's box: 6 x 2 x 2
assert abs(w["alpha"] - 0.05 * d) < 1e-6 * d and abs(w["offset"] - 0.002 * d) < 1e-6 * d, w
EOF
  # Crossing shells are one object, united; a non-manifold fin is wrapped away.
  run 0 m/plus_shells.off --json p.json --correspondence p.csv
  stderr_has "its 2 shells cross or nest \(shells 0 and 1\): united"
  route_of p.json | grep -qx "shells_united None" || fail "plus_shells: route $(route_of p.json)"
  check p.json "$(vertices_of m/plus_shells.off)" --components 1 --cycles 0 --csv p.csv
  run 0 m/plus_shells.off --wrap never --json p2.json
  check p2.json "$(vertices_of m/plus_shells.off)" --components 2
  run 0 m/octahedron_fin.off --json fin.json --correspondence fin.csv
  check fin.json 7 --components 1 --csv fin.csv
  route_of fin.json | grep -q "^wrapped [0-9]" || fail "octahedron_fin: route $(route_of fin.json)"
  # Usage errors.
  run 2 m/ellipsoid.off --wrap sometimes; stderr_has "--wrap needs auto, always or never"; one_line
  run 2 m/ellipsoid.off --wrap-alpha 0; stderr_has "--wrap-alpha needs a fraction"
  run 2 m/ellipsoid.off --wrap-alpha 1.5
  run 2 m/ellipsoid.off --wrap-offset abc
  ;;
duplicates)
  # 24 vertices, each cube corner 3 times: every copy in the correspondence, in its twin's node.
  run 0 m/cube_soup.off --json d.json --correspondence d.csv --contracted d.off
  stderr_has "16 duplicate vertices merged"
  check d.json 24 --components 1 --cycles 0 --csv d.csv --contracted d.off 6 \
    --same-node 0 8 --same-node 0 16 --same-node 1 12
  run 0 m/octahedron_duplicate.off --json d2.json --correspondence d2.csv
  check d2.json 7 --components 1 --csv d2.csv --same-node 4 6
  # CGAL's diplodocus.off is closed and manifold, with two pairs of distinct vertices at one position
  # (the surface touches itself): they are not merged (merging opened the surface: "not closed").
  [ -f "$MESHES/diplodocus.off" ] || fail "CGAL's data set is missing ($MESHES/diplodocus.off)"
  run 0 "$MESHES/diplodocus.off" --json d3.json
  grep -q "duplicate vertices merged" err.txt && fail "diplodocus: coincident vertices of a closed surface merged"
  check d3.json "$(vertices_of "$MESHES/diplodocus.off")" --components 1 --cycles 0 --tunnels 0
  ;;
unreferenced)
  run 0 m/tetrahedron_unreferenced.off --json u.json --correspondence u.csv --contracted u.off
  stderr_has "2 unreferenced vertices"
  check u.json 6 --components 1 --csv u.csv --contracted u.off 4
  ;;
non_manifold)
  # two tetrahedra that touch at a vertex: split apart by the repair; their exact union is still two
  # solids that share a point, so they are wrapped into one
  run 0 m/bowtie.off --json b.json --correspondence b.csv
  stderr_has "non-manifold vertices split"
  stderr_has "wrapped \(its 2 shells cross or nest \(shells 0 and 1\) and, united, its 2 shells cross or nest"
  check b.json 7 --components 1 --cycles 0 --csv b.csv
  run 0 m/bowtie.off --wrap never --json b2.json --correspondence b2.csv
  check b2.json 7 --components 2 --cycles 0 --csv b2.csv
  run 3 m/bowtie.off --no-repair; stderr_has "m/bowtie.off: .*manifold"; one_line
  ;;
orientation)
  run 0 m/octahedron_flipped.off --json f.json
  stderr_has "faces reversed"
  check f.json 6 --components 1 --cycles 0
  ;;
zero_area)
  run 0 m/zero_area.off --json z.json --correspondence z.csv
  stderr_has "1 zero-area faces (repaired|kept)"
  check z.json 7 --components 1 --cycles 0 --csv z.csv
  ;;
no_repair)
  run 3 m/cube_soup.off --no-repair; stderr_has "m/cube_soup.off"; one_line
  run 0 m/cube_quads.off --no-repair --json q.json
  check q.json 8
  ;;
skip_refinement)
  run 0 m/ellipsoid.off --skip-refinement --json s.json --obj s.obj
  check s.json "$(vertices_of m/ellipsoid.off)" --components 1 --cycles 0 --refined false --obj s.obj
  run 0 m/ellipsoid.off --json r.json
  check r.json "$(vertices_of m/ellipsoid.off)" --components 1 --cycles 0 --refined true --unrefined s.json
  ;;
progress)
  # In a log (stderr not a terminal): one plain line per contraction iteration, per quarter of the
  # surgery and per refinement stage (the tool's own stages only on a terminal: a bad input gets
  # its one-line error and nothing else).
  run 0 m/ellipsoid.off --json p.json
  for line in "contraction iteration 1, volume ratio" "surgery 25% of the faces collapsed" \
              "surgery 100% of the faces collapsed" "refinement stage 1 of [0-9]+: "; do
    stderr_has "^skeletonize: $line"
  done
  ! grep -q "reading m/ellipsoid.off" err.txt || fail "a tool stage in a log"
  ! grep -q $'\r' err.txt || fail "terminal control characters in a log"
  n=$(grep -c "refinement stage" err.txt)
  stderr_has "refinement stage $n of $n: radii"
  # On a terminal: one status line that rewrites itself, with a percentage, cleared before the
  # summary (script(1) gives the tool a terminal).
  if command -v script >/dev/null; then
    script -qec "'$TOOL' m/ellipsoid.off --json t.json" /dev/null >tty.txt </dev/null || fail "the run on a terminal failed"
    grep -Eq $'\r\033\\[Kskeletonize: +[0-9]+% surgery' tty.txt || fail "no status line with a percentage on a terminal: $(od -c tty.txt | head)"
    for stage in "reading m/ellipsoid.off" "checking the mesh" "contraction iteration 1" "refinement stage 1 of" \
                 "writing the outputs"; do
      grep -Eq "skeletonize: +[0-9]+% $stage" tty.txt || fail "no status '$stage' on a terminal"
    done
    grep -Eq "skeletonize: m/ellipsoid.off: [0-9]+ nodes" tty.txt || fail "no summary after the status line"
  fi
  # --quiet: nothing.
  run 0 m/ellipsoid.off --quiet --json q.json
  [ ! -s err.txt ] || fail "--quiet printed: $(cat err.txt)"
  ;;
not_converged)
  run 0 m/ellipsoid.off --max-iterations 1 --json n.json
  stderr_has "warning: .*did not converge in 1 iterations"
  check n.json "$(vertices_of m/ellipsoid.off)" --converged false --components 1
  # --quiet keeps the warning, drops the progress lines.
  run 0 m/ellipsoid.off --max-iterations 1 --quiet
  stderr_has "did not converge"
  ! grep -q "contraction iteration" err.txt || fail "--quiet printed progress"
  ;;
scale)
  # Same skeleton (up to the scale) at 1e-120, 1e-9, 1, 1e9 and 1e120; a clear error where squared
  # lengths would overflow or underflow (1e155 crashed with SIGFPE inside CGAL's exact predicates).
  run 3 m/ellipsoid_1e155.off; stderr_has "m/ellipsoid_1e155.off: a vertex coordinate has magnitude 3e\\+155, above 1e150"; one_line
  run 3 m/ellipsoid_1e-160.off; stderr_has "m/ellipsoid_1e-160.off: the mesh is 6.* across .*less than 1e-150"; one_line
  n=$(vertices_of m/ellipsoid.off)
  for s in "" _1e-9 _1e9 _1e-120 _1e120; do
    run 0 m/ellipsoid$s.off --quiet --json e$s.json
    check e$s.json "$n" --components 1 --cycles 0
  done
  "$PY" - <<'EOF' || fail "skeletons differ across scales"
import json, math
ref = json.load(open("e.json"))["skeleton"]
for name, s in (("e_1e-9.json", 1e-9), ("e_1e9.json", 1e9), ("e_1e-120.json", 1e-120), ("e_1e120.json", 1e120)):
    sk = json.load(open(name))["skeleton"]
    assert len(sk["nodes"]) == len(ref["nodes"]), (name, len(sk["nodes"]), len(ref["nodes"]))
    assert sorted(map(sorted, sk["edges"])) == sorted(map(sorted, ref["edges"])), name
    for a, b in zip(sk["nodes"], ref["nodes"]):
        assert sorted(a["vertices"]) == sorted(b["vertices"]), name
        d = math.dist([x / s for x in a["position"]], b["position"])
        assert d < 1e-3 * 6, (name, d)  # 6: the ellipsoid's diameter; measured: 7e-5 of it
        assert abs(a["radius"] / s - b["radius"]) < 1e-6, name
    # the structure too: the root and the path volumes (in units of the diagonal cubed) at any scale
    assert sk["root"] == ref["root"], (name, sk["root"], ref["root"])
    for a, b in zip(sk["branches"], ref["branches"]):
        assert a["nodes"] == b["nodes"] and abs(a["path_volume"] - b["path_volume"]) < 1e-9, name
EOF
  ;;
components)
  # Two disjoint closed meshes in one file: one skeleton component each.
  "$PY" - <<'EOF'
v = [l for l in open("m/octahedron.off").read().split("\n")[2:8]]
f = [l for l in open("m/octahedron.off").read().split("\n")[8:16]]
w = ["%g %g %g" % (float(a) + 5, float(b), float(c)) for a, b, c in (x.split() for x in v)]
g = ["3 " + " ".join(str(int(i) + 6) for i in x.split()[1:]) for x in f]
open("two.off", "w").write("OFF\n12 16 0\n" + "\n".join(v + w + f + g) + "\n")
EOF
  run 0 two.off --json two.json --correspondence two.csv
  check two.json 12 --components 2 --cycles 0 --csv two.csv
  ;;
uniform_proxy)
  # A proxy forced on CGAL's elephant (2775 vertices, proxy of 1000): the default keeps thin parts
  # finer, --uniform-proxy does not. Both keep the topology; they are different proxies, so the
  # skeletons differ.
  [ -f "$MESHES/elephant.off" ] || fail "CGAL's data set is missing ($MESHES/elephant.off)"
  run 0 "$MESHES/elephant.off" --proxy-vertices 1000 --json a.json --obj a.obj
  check a.json "$(vertices_of "$MESHES/elephant.off")" --components 1 --cycles 3 --obj a.obj
  run 0 "$MESHES/elephant.off" --proxy-vertices 1000 --uniform-proxy --json u.json --obj u.obj
  check u.json "$(vertices_of "$MESHES/elephant.off")" --components 1 --cycles 3 --obj u.obj
  cmp -s a.obj u.obj && fail "--uniform-proxy gave the same skeleton"
  run 2 "$MESHES/elephant.off" --uniform-proxy=1
  stderr_has "takes no value"
  ;;
full_resolution_contraction)
  # --full-resolution-contraction: on a proxy forced on CGAL's elephant, the contraction runs on all
  # 2775 vertices and the surgery on the proxy; the JSON says which step ran where. The contracted
  # mesh then has as many distinct positions as the input has vertices (on the proxy, the vertices
  # collapsed into one proxy vertex share its position), and the skeleton keeps the topology.
  [ -f "$MESHES/elephant.off" ] || fail "CGAL's data set is missing ($MESHES/elephant.off)"
  n=$(vertices_of "$MESHES/elephant.off")
  on_proxy() { "$PY" -c "import json, sys; d = json.load(open(sys.argv[1])); print(d['contraction']['on_proxy'], d['surgery']['on_proxy'])" "$1"; }
  distinct() { "$PY" -c "import sys; t=[l.split() for l in open(sys.argv[1])]; t=[x for x in t if x]; n=int(t[1][0]); print(len(set(tuple(r) for r in t[2:2 + n])))" "$1"; }
  run 0 "$MESHES/elephant.off" --proxy-vertices 1000 --json p.json --contracted p.off
  [ "$(on_proxy p.json)" = "True True" ] || fail "proxy: on_proxy is $(on_proxy p.json)"
  run 0 "$MESHES/elephant.off" --proxy-vertices 1000 --full-resolution-contraction --json f.json --obj f.obj --contracted f.off
  [ "$(on_proxy f.json)" = "False True" ] || fail "--full-resolution-contraction: on_proxy is $(on_proxy f.json)"
  check f.json "$n" --components 1 --cycles 3 --obj f.obj
  [ "$(distinct p.off)" -le 1000 ] || fail "proxy: $(distinct p.off) distinct contracted positions"
  [ "$(distinct f.off)" -gt 2700 ] || fail "--full-resolution-contraction: only $(distinct f.off) distinct contracted positions"
  run 0 "$MESHES/elephant.off" --proxy-vertices 0 --json d.json
  [ "$(on_proxy d.json)" = "False False" ] || fail "--proxy-vertices 0: on_proxy is $(on_proxy d.json)"
  run 2 "$MESHES/elephant.off" --full-resolution-contraction=yes
  stderr_has "takes no value"
  ;;
node_spacing)
  # --node-spacing sets how long a node's slice of a branch is: on CGAL's elephant, slices of 2 local
  # radii give fewer nodes than the default 0.75, and 0.4 more, with the same cycles (genus 3).
  [ -f "$MESHES/elephant.off" ] || fail "CGAL's data set is missing ($MESHES/elephant.off)"
  n=$(vertices_of "$MESHES/elephant.off")
  run 0 "$MESHES/elephant.off" --json d.json
  check d.json "$n" --components 1 --cycles 3
  run 0 "$MESHES/elephant.off" --node-spacing 2 --json sparse.json
  check sparse.json "$n" --components 1 --cycles 3
  run 0 "$MESHES/elephant.off" --node-spacing 0.4 --json dense.json
  check dense.json "$n" --components 1 --cycles 3
  nodes() { "$PY" -c "import json, sys; print(len(json.load(open(sys.argv[1]))['skeleton']['nodes']))" "$1"; }
  [ "$(nodes sparse.json)" -lt "$(nodes d.json)" ] || fail "--node-spacing 2: $(nodes sparse.json) nodes, default $(nodes d.json)"
  [ "$(nodes dense.json)" -gt "$(nodes d.json)" ] || fail "--node-spacing 0.4: $(nodes dense.json) nodes, default $(nodes d.json)"
  ;;
round_sphere)
  # CGAL's UV sphere: its medial axis is its centre, so the skeleton is one node there, with no edge
  # (every output written, the correspondence complete), the sphere's radius as its radius.
  [ -f "$MESHES/sphere966.off" ] || fail "CGAL's data set is missing ($MESHES/sphere966.off)"
  run 0 "$MESHES/sphere966.off" --json s.json --correspondence s.csv --obj s.obj --polylines s.txt \
    --contracted s.off --svg s.svg
  check s.json "$(vertices_of "$MESHES/sphere966.off")" --components 1 --cycles 0 --csv s.csv --obj s.obj \
    --polylines s.txt --contracted s.off "$(faces_of "$MESHES/sphere966.off")" --svg s.svg
  "$PY" - "$MESHES/sphere966.off" s.json <<'PYEOF' || fail "the sphere's skeleton is not one node at its centre"
import json, math, sys
t = [l.split('#')[0].split() for l in open(sys.argv[1])]
t = [x for x in t if x]
n = int(t[1][0])
points = [[float(c) for c in t[2 + i][:3]] for i in range(n)]
centre = [sum(p[k] for p in points) / n for k in range(3)]
radius = sum(math.dist(p, centre) for p in points) / n
nodes = json.load(open(sys.argv[2]))["skeleton"]["nodes"]
ok = len(nodes) == 1 and math.dist(nodes[0]["position"], centre) < 0.05 * radius \
     and abs(nodes[0]["radius"] - radius) < 0.05 * radius
print("%d nodes, %s from the centre, radius %s against %s" % (len(nodes), nodes and math.dist(nodes[0]["position"], centre), nodes and nodes[0]["radius"], radius))
sys.exit(0 if ok else 1)
PYEOF
  ;;
default_mesh)
  # No INPUT: CGAL's elephant (genus 3: three cycles).
  [ -f "$MESHES/elephant.off" ] || fail "CGAL's data set is missing ($MESHES/elephant.off)"
  run 0 --json e.json --correspondence e.csv --obj e.obj --polylines e.txt --contracted e.off --svg e.svg
  stderr_has "contraction iteration"
  stderr_has "elephant.off"
  check e.json "$(vertices_of "$MESHES/elephant.off")" --components 1 --cycles 3 --converged true --csv e.csv \
    --obj e.obj --polylines e.txt --contracted e.off "$(faces_of "$MESHES/elephant.off")" --svg e.svg \
    --tunnels 3 --homotopic true
  grep -q "not homotopic" err.txt && fail "warning about topology on the elephant"
  # the refinement's counts account for its nodes (the elephant has merges, slices, centred terminals)
  run 0 --skip-refinement --json u.json
  check e.json "$(vertices_of "$MESHES/elephant.off")" --unrefined u.json
  ;;
cad_part_tunnels)
  # CGAL's joint.off (a CAD part, genus 2: one large and one small hole through thick walls) is
  # where the paper's local tunnel rule closed tunnels; the exact count keeps both (user manual,
  # "Topology"): "homotopic": true, and no warning.
  [ -f "$MESHES/joint.off" ] || fail "CGAL's data set is missing ($MESHES/joint.off)"
  run 0 "$MESHES/joint.off" --json j.json
  check j.json "$(vertices_of "$MESHES/joint.off")" --components 1 --cycles 2 --tunnels 2 --homotopic true
  grep -q "not homotopic" err.txt && fail "warning about topology on joint.off"
  ;;
structure)
  # The plus: two crossing boxes, united into a skeleton with a centre and four arms, two of them
  # short (4% of the volume each) and two long (21%).
  nv=$(vertices_of m/plus_shells.off)
  run 0 m/plus_shells.off --quiet --json p.json --svg p.svg --svg-bones
  check p.json "$nv" --branches 4 --removed-branches 0 --joints 5 --svg p.svg
  run 0 m/plus_shells.off --quiet --prune --json p.json
  check p.json "$nv" --branches 4 --removed-branches 0 --joints 5
  # one number: the smallest arm goes first; two short arms below 5% of the volume
  run 0 m/plus_shells.off --quiet --prune-branches 3 --json p.json
  check p.json "$nv" --branches 3 --removed-branches 1
  run 0 m/plus_shells.off --quiet --prune-level 0.05 --json p.json
  check p.json "$nv" --branches 1 --removed-branches 2 --joints 3
  # a root the user picks: the first bone-skeleton joint
  run 0 m/plus_shells.off --quiet --root 0 --json p.json
  check p.json "$nv" --root 0
  # an ellipsoid is one branch; its bone skeleton goes from the middle to both ends
  run 0 m/ellipsoid.off --quiet --json e.json
  check e.json "$(vertices_of m/ellipsoid.off)" --branches 1 --joints 3
  # the exports, read back: SWC (a tree from the root plus the cycle edges), BVH (the joints)
  run 0 m/plus_shells.off --quiet --json p.json --swc p.swc --bvh p.bvh
  check p.json "$nv" --swc p.swc --bvh p.bvh
  run 0 --quiet --prune --json e.json --swc e.swc --bvh e.bvh
  check e.json "$(vertices_of "$MESHES/elephant.off")" --swc e.swc --bvh e.bvh --cycles 3
  run 2 m/plus_shells.off --prune-level 1; stderr_has "prune-level needs a fraction"; one_line
  run 2 m/plus_shells.off --prune-level -0.1
  run 2 m/plus_shells.off --prune-branches 0; stderr_has "prune-branches needs an integer"
  run 2 m/plus_shells.off --bone-angle 180; stderr_has "bone-angle needs an angle"
  run 2 m/plus_shells.off --root x
  run 2 m/plus_shells.off --quiet --root 100000 --json p.json; stderr_has "--root 100000 is not a node: the skeleton has"; one_line
  [ ! -e p.json ] || [ p.json -ot err.txt ] || fail "a failed run wrote its JSON"
  ;;
gltf)
  # Binary glTF with the mesh and its skin, through the Khronos validator: a mesh, a mesh of quads,
  # and a point cloud (skinned on its wrap). Skipped (77) without node or the validator.
  [ -n "${MCS_NODE:-}" ] && [ -n "${GLTF_VALIDATOR_DIR:-}" ] && [ -d "${GLTF_VALIDATOR_DIR:-}" ] || {
    echo "SKIPPED: node or the Khronos glTF validator (npm gltf-validator) is not installed; run scripts/install_dependencies.sh and reconfigure"
    exit 77
  }
  for input in m/plus_shells.off m/cube_quads.off m/ellipsoid_cloud.xyz "$MESHES/elephant.off"; do
    run 0 "$input" --quiet --prune --gltf g.glb
    "$MCS_NODE" "$HERE/validate_gltf.mjs" --validator "$GLTF_VALIDATOR_DIR" g.glb || fail "the validator rejects the glTF of $input"
  done
  ;;
atomic_outputs)
  # Outputs replace existing files in one step; no temporary file is left behind, also when a
  # write fails.
  echo old > o.json
  run 0 m/tetrahedron.off --json o.json --obj o.obj
  check o.json 4
  # An output that cannot be written is a usage error found before the mesh is read: no output is
  # written, existing ones stay as they are.
  mkdir ro && chmod 555 ro
  if [ "$(id -u)" != 0 ]; then
    run 2 m/tetrahedron.off --json ro/x.json --obj o2.obj
    stderr_has "^skeletonize: --json ro/x.json: cannot write in the folder 'ro' \(Permission denied\)"; one_line
    [ ! -e o2.obj ] || fail "an output was written although another one cannot be"
  fi
  run 2 m/tetrahedron.off --obj o.obj --json no_such_dir/x.json
  stderr_has "^skeletonize: --json no_such_dir/x.json: the folder 'no_such_dir' does not exist \(see --help\)$"; one_line
  [ "$(head -c 1 o.obj)" = "#" ] && [ "$(cat o.json | head -c 1)" = "{" ] || fail "an existing output changed"
  mkdir folder
  run 2 m/tetrahedron.off --svg folder; stderr_has "^skeletonize: --svg folder: is a folder"; one_line
  run 2 m/tetrahedron.off --svg folder/; stderr_has "is a folder"
  run 2 m/tetrahedron.off --contracted o.json/x.off; stderr_has "--contracted o.json/x.off: 'o.json' is not a folder"
  # The mesh is not read: a missing input, or a large one, still reports the output problem at once.
  run 2 m/does_not_exist.off --json no_such_dir/x.json; stderr_has "the folder 'no_such_dir' does not exist"; one_line
  start=$(date +%s%N)
  run 2 "$MESHES/elephant.off" --closed-mesh no_such_dir/x.off
  elapsed=$(( ($(date +%s%N) - start) / 1000000 ))
  ! grep -q "contraction iteration" err.txt || fail "the contraction ran before the output check"
  [ "$elapsed" -lt 2000 ] || fail "the output check took $elapsed ms"
  chmod 755 ro
  leftovers=$(find . -name '.*.tmp-*' | wc -l)
  [ "$leftovers" -eq 0 ] || fail "temporary files left: $(find . -name '.*.tmp-*')"
  # An interrupted run leaves the previous output intact (never a half-written file).
  cp "$MESHES/elephant.off" big.off
  echo previous > keep.json
  "$TOOL" big.off --json keep.json --quiet & pid=$!
  sleep 1; kill -TERM $pid; wait $pid
  [ "$(cat keep.json)" = previous ] || "$PY" -c "import json; json.load(open('keep.json'))" \
    || fail "interrupted run left a broken keep.json"
  [ "$(find . -name '.*.tmp-*' | wc -l)" -eq 0 ] || fail "interrupted run left a temporary file"
  ;;
batch)
  # --batch (issue 44): every input in a worker process of its own; a bad input is a row of the
  # summary and the batch goes on; a rerun skips what is done. Tiny meshes only: a few seconds.
  mkdir -p in/sub empty
  cp m/tetrahedron.off m/octahedron.off m/cube_quads.off m/garbage.off in/
  cp m/tetrahedron.obj in/sub/
  echo "not a mesh" > in/notes.txt # no mesh extension: not an input
  # summary OUT ROWS [FOLDER]: the summary has its header and ROWS rows, with valid statuses and
  # seconds, an error exactly where the status is not ok, and the node counts of the JSONs (named
  # by the path below FOLDER, or for a list by the file's stem). Its rows go to OUT.rows, tab-separated,
  # for status_of and error_of (one Python start per summary: a pyenv shim takes half a second).
  summary() {
    "$PY" - "$1" "$2" "${3:-}" <<'EOF' || fail "$1/summary.csv: $(cat "$1/summary.csv")"
import csv, json, os, sys
out, n, folder = sys.argv[1], int(sys.argv[2]), sys.argv[3]
rows = list(csv.reader(open(os.path.join(out, "summary.csv"), newline="")))
assert rows[0] == ["file", "status", "seconds", "nodes", "error"], rows[0]
assert len(rows) == n + 1, (len(rows), n)
for file, status, seconds, nodes, error in rows[1:]:
    assert status in ("ok", "error", "crashed", "timeout"), status
    assert (status == "ok") == (error == ""), (file, status, error)
    assert seconds == "" or float(seconds) >= 0, seconds
    if status == "ok" and nodes:
        name = os.path.relpath(file, folder) if folder else os.path.basename(file)
        doc = json.load(open(os.path.join(out, os.path.splitext(name)[0] + ".json")))
        assert int(nodes) == len(doc["skeleton"]["nodes"]), (file, nodes)
with open(out + ".rows", "w") as f:
    for row in rows[1:]:
        f.write("\t".join(row) + "\n")
EOF
  }
  status_of() { awk -F'\t' -v f="$2" '$1 == f { print $2 }' "$1.rows"; } # OUT FILE, after summary OUT
  error_of() { awk -F'\t' -v f="$2" '$1 == f { print $5 }' "$1.rows"; }
  run 3 --batch in --out-dir out -j 2 --formats json,swc
  summary out 5 in
  for f in in/tetrahedron.off in/octahedron.off in/cube_quads.off in/sub/tetrahedron.obj; do
    [ "$(status_of out $f)" = ok ] || fail "$f: status '$(status_of out $f)'"
  done
  [ "$(status_of out in/garbage.off)" = error ] || fail "garbage.off: status '$(status_of out in/garbage.off)'"
  error_of out in/garbage.off | grep -q "in/garbage.off: not an OFF file" || fail "garbage.off: error '$(error_of out in/garbage.off)'"
  check out/tetrahedron.json 4 --components 1 --swc out/tetrahedron.swc
  check out/octahedron.json 6 --components 1 --swc out/octahedron.swc
  check out/cube_quads.json 8 --components 1 --swc out/cube_quads.swc
  check out/sub/tetrahedron.json 4 --components 1 --swc out/sub/tetrahedron.swc # the subfolder mirrored
  [ ! -e out/garbage.json ] && [ ! -e out/garbage.swc ] || fail "the corrupt input has outputs"
  [ "$(find out -name '.*' | wc -l)" -eq 0 ] || fail "temporary files left: $(find out -name '.*')"
  # in a log: one line per finished input, then the totals
  stderr_has "^skeletonize: batch [1-5] of 5: in/garbage.off: error, [0-9.]+ s: skeletonize: error: in/garbage.off"
  stderr_has "^skeletonize: batch [1-5] of 5: in/sub/tetrahedron.obj: ok, [0-9.]+ s, [0-9]+ nodes$"
  stderr_has "^skeletonize: batch: 5 inputs, 4 ok, 1 failed; summary in out/summary.csv$"
  # Rerun (-jN as make takes it): the four done are not run again (their files untouched, their rows
  # kept), the corrupt one is retried.
  stat -c '%n %i %y' out/*.json out/*.swc out/sub/* > before.txt
  grep -v garbage out/summary.csv > rows_before.txt
  run 3 --batch in --out-dir out -j2 --formats json,swc
  stat -c '%n %i %y' out/*.json out/*.swc out/sub/* | cmp -s before.txt - || fail "a rerun rewrote done outputs"
  summary out 5 in
  grep -v garbage out/summary.csv | cmp -s rows_before.txt - || fail "a rerun changed the rows of done inputs"
  stderr_has "^skeletonize: batch [1-5] of 5: in/octahedron.off: skipped, its outputs exist$"
  stderr_has "in/garbage.off: error"
  stderr_has "5 inputs, 4 ok \(4 skipped: their outputs exist\), 1 failed"
  # a missing output is made again; --quiet: nothing on stderr
  rm out/octahedron.swc
  run 3 --batch in --out-dir out --formats json,swc --quiet
  [ ! -s err.txt ] || fail "--quiet printed: $(cat err.txt)"
  [ -s out/octahedron.swc ] || fail "a missing output was not made again"
  # every other option goes to the workers unchanged
  run 3 --batch in --out-dir opts --skip-refinement --node-spacing=1.5
  check opts/octahedron.json 6 --parameter skip_refinement true --parameter skeletonization.node_spacing 1.5
  # On a terminal: one status line that rewrites itself (script(1) gives the tool a terminal).
  if command -v script >/dev/null; then
    script -qec "'$TOOL' --batch in --out-dir tty -j 2" /dev/null >tty.txt </dev/null
    grep -Eq $'\r\033\\[Kskeletonize: batch [0-9] of 5 done, [01] failed, [0-2] running' tty.txt \
      || fail "no status line on a terminal: $(od -c tty.txt | head)"
  fi
  # A list: one path a line, relative to the list's folder; a FIFO blocks its reader forever: the
  # time limit kills it and the batch finishes.
  mkdir lists && mkfifo lists/hang.off
  printf '# two inputs\n\n../m/tetrahedron.off\nhang.off\n' > lists/inputs.txt
  start=$(date +%s%N)
  run 3 --batch lists/inputs.txt --out-dir lo -j 2 --timeout 2
  elapsed=$(( ($(date +%s%N) - start) / 1000000 ))
  [ "$elapsed" -lt 10000 ] || fail "the batch with --timeout 2 took $elapsed ms"
  summary lo 2
  [ "$(status_of lo lists/../m/tetrahedron.off)" = ok ] || fail "list: tetrahedron: '$(status_of lo lists/../m/tetrahedron.off)'"
  [ "$(status_of lo lists/hang.off)" = timeout ] || fail "list: hang.off: '$(status_of lo lists/hang.off)'"
  [ "$(error_of lo lists/hang.off)" = "timed out after 2 s" ] || fail "list: hang.off: '$(error_of lo lists/hang.off)'"
  check lo/tetrahedron.json 4 # named by the file's stem
  # A worker killed by a signal is recorded as crashed: SIGABRT sent to one blocked on the FIFO
  # (not SIGSEGV, which AddressSanitizer would catch and turn into a report; no core file). An
  # interrupted batch takes its workers with it.
  if command -v pgrep >/dev/null; then
    printf 'hang.off\n' > lists/hang.txt
    worker_of() { # PARENT: the pid of its worker, once it runs
      local w= i
      for i in $(seq 100); do w=$(pgrep -P "$1") && break; sleep 0.05; done
      echo "$w"
    }
    (ulimit -c 0; exec "$TOOL" --batch lists/hang.txt --out-dir co 2>err.txt) & parent=$!
    worker=$(worker_of $parent)
    [ -n "$worker" ] || fail "no worker process"
    kill -ABRT "$worker"; wait $parent; status=$?
    [ $status -eq 3 ] || fail "a crashed worker: exit $status"
    summary co 1
    [ "$(status_of co lists/hang.off)" = crashed ] || fail "crash: status '$(status_of co lists/hang.off)'"
    [ "$(error_of co lists/hang.off)" = "killed by signal 6 (SIGABRT)" ] || fail "crash: '$(error_of co lists/hang.off)'"
    "$TOOL" --batch lists/hang.txt --out-dir co 2>err.txt & parent=$!
    worker=$(worker_of $parent)
    [ -n "$worker" ] || fail "no worker process"
    kill -TERM $parent; wait $parent
    for i in $(seq 40); do kill -0 "$worker" 2>/dev/null || break; sleep 0.05; done
    ! kill -0 "$worker" 2>/dev/null || { kill -KILL "$worker"; fail "a worker outlived its interrupted batch"; }
  fi
  # All good: exit 0; every format.
  run 0 --batch in/sub --out-dir good --formats json,obj,polylines,correspondence,contracted,svg,closed-mesh,swc,bvh
  summary good 1 in/sub
  for e in json obj polylines.txt csv contracted.off svg closed.off swc bvh; do
    [ -s good/tetrahedron.$e ] || fail "--formats: no good/tetrahedron.$e"
  done
  # Usage errors: found before any worker starts or OUT is made.
  mkdir dup && cp m/tetrahedron.off m/tetrahedron.obj dup/
  : > empty.txt
  run 2 --batch in; stderr_has "^skeletonize: --batch needs --out-dir \(see --help\)$"; one_line
  run 2 --batch in --out-dir o m/tetrahedron.off; stderr_has "no INPUT \('m/tetrahedron.off'\) with it"; one_line
  run 2 --batch in --out-dir o --json x.json; stderr_has "--json cannot be used with --batch"
  run 2 --batch in --out-dir o -j 0; stderr_has "^skeletonize: -j needs an integer in \[1, 1024\], got '0'"; one_line
  run 2 --batch in --out-dir o --jobs 1025; stderr_has "--jobs needs an integer"
  run 2 --batch in --out-dir o -j two
  run 2 --batch in --out-dir o --timeout 0; stderr_has "--timeout needs a finite number > 0"
  run 2 --batch in --out-dir o --timeout inf
  run 2 --batch in --out-dir o --formats json,png; stderr_has "--formats needs a comma-separated list of json, obj"
  run 2 --batch in --out-dir o --formats ''
  run 2 --batch in --out-dir o --contraction-strength -1; stderr_has "contraction-strength"
  run 2 --out-dir o m/tetrahedron.off; stderr_has "--out-dir needs --batch"
  run 2 m/tetrahedron.off -j 2; stderr_has "-j needs --batch"
  run 2 --batch empty --out-dir o; stderr_has "^skeletonize: --batch empty: no file with the extension .off"; one_line
  run 2 --batch empty.txt --out-dir o; stderr_has "--batch empty.txt: the list names no file"
  run 2 --batch no_such --out-dir o; stderr_has "--batch no_such: no such file or folder"
  run 2 --batch dup --out-dir o; stderr_has "dup/tetrahedron.obj and dup/tetrahedron.off would both write o/tetrahedron.json"; one_line
  run 2 --batch in --out-dir m/tetrahedron.off; stderr_has "--out-dir m/tetrahedron.off: is not a folder"
  run 2 --batch in --out-dir m/tetrahedron.off/o; stderr_has "--out-dir m/tetrahedron.off/o: cannot create the folder"
  [ ! -e o ] || fail "a usage error made the folder OUT"
  ;;
fuzz_regressions)
  # Inputs that once crashed the fuzzer, and the fuzzer's seeds: a clean exit (0 or 3), never a crash.
  shopt -s nullglob
  files=("$HERE"/../../test/Mesh_contraction_skeletonization/fuzz/regressions/* m/*.off)
  [ ${#files[@]} -gt 0 ] || fail "no regression inputs"
  for f in "${files[@]}"; do
    input=in.${f##*.} # the extension picks the reader (off, obj, ply, stl)
    cp "$f" "$input"
    timeout 60 "$TOOL" "$input" --quiet --max-iterations 10 --fill-holes --json r.json >/dev/null 2>err.txt
    status=$?
    [ $status -ne 124 ] || fail "$f: no answer within 60 s (a hang)"
    [ $status -eq 0 ] || [ $status -eq 3 ] || { cat err.txt; fail "$f: exit status $status"; }
    if [ $status -eq 0 ]; then
      "$PY" -c "import json; json.load(open('r.json'))" || fail "$f: invalid JSON"
    else
      one_line
    fi
  done
  ;;
*)
  fail "unknown case"
  ;;
esac
echo "PASS [$CASE]"
