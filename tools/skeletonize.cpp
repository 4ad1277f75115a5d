// Copyright (c) 2026 The Mesh_contraction_skeletonization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// skeletonize: the command-line face of the package. Reads a mesh (OFF, OBJ, PLY, STL) or a point
// cloud and runs the pipeline of mcs/skeletonize_pipeline.h on it: the input route
// (make_skeletonizable_mesh.h), the three steps of Au et al. 2008 (contraction, surgery,
// refinement) and the structure; then writes the results. Every vertex index it writes is a 0-based position in the
// INPUT FILE's vertex order, whatever the repair did. See usage() for the options and exit codes.

#include "mcs/memory_reuse.h"
#include "mcs/progress_reporter.h"
#include "mcs/read_triangle_mesh.h"
#include "mcs/skeletonize_pipeline.h"

#include "mcs/batch_runner.h"

#include <boost/graph/adjacency_list.hpp>

#include <array>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <fcntl.h>
#include <unistd.h>
#include <vector>

#ifndef MCS_DEFAULT_MESH
#define MCS_DEFAULT_MESH "elephant.off"
#endif
#ifndef MCS_VERSION
#define MCS_VERSION "unknown"
#endif

namespace {

using namespace mcs_tool;

enum Exit_code { EXIT_OK = 0, EXIT_OUTPUT_FAILED = 1, EXIT_USAGE = 2, EXIT_BAD_INPUT = 3 };

const char* const program = "skeletonize";

void usage(std::ostream& out)
{
  const Skeletonization_options defaults;
  out << "Usage: " << program << " [INPUT] [options]\n"
      << "       " << program << " --batch DIR_OR_LIST --out-dir OUT [-j N] [--timeout S] [--formats LIST] [options]\n"
      << "\n"
      << "Extracts the curve skeleton of a shape by mesh contraction (Au et al., SIGGRAPH 2008).\n"
      << "INPUT is a mesh (OFF, OBJ, PLY, STL) or a point cloud (XYZ, or OFF/PLY with vertices and no\n"
      << "faces); without it the tool runs on CGAL's elephant:\n"
      << "  " << MCS_DEFAULT_MESH << "\n"
      << "\n"
      << "Outputs (each written to a temporary file in the same folder, then renamed; never over INPUT).\n"
      << "FILE '-' is standard output (one output at most; the progress and the summary are on stderr\n"
      << "anyway). Every FILE's folder is checked before the mesh is read: it must exist and be writable.\n"
      << "  --json FILE            result document: parameters (every option used, defaults included:\n"
      << "                         \"skeletonization\" with the library's options by their names,\n"
      << "                         \"input\" with the input route's, where relative_alpha and\n"
      << "                         relative_offset 0 mean automatic, and skip_refinement), input,\n"
      << "                         contraction, skeleton (nodes with id, position,\n"
      << "                         input vertices and radius; edges), surgery, refinement (seconds and\n"
      << "                         what it changed: merged_spurs, junction_merges,\n"
      << "                         joined_chain_nodes, region_slices,\n"
      << "                         nodes_moved_inside, medially_centred, centred_terminals,\n"
      << "                         merged_branches and their merged_branch_nodes, edge_splits; all 0\n"
      << "                         with --skip-refinement),\n"
      << "                         topology (tunnels = genus, skeleton cycles, homotopic), total_seconds;\n"
      << "                         skeleton.branches (id, nodes, length, volume = sum of r^3,\n"
      << "                         path_volume, is_cycle), skeleton.root, pruning (applied,\n"
      << "                         volume_fraction, max_branches, removed_branches, removed_nodes,\n"
      << "                         total_volume), bone_skeleton (root, angle_degrees, joints with id,\n"
      << "                         node, position, parent: null at the root), structure_seconds\n"
      << "  --obj FILE             skeleton as OBJ 'v' and 'l' lines\n"
      << "  --polylines FILE       skeleton as polylines, one line '2 x1 y1 z1 x2 y2 z2' per edge\n"
      << "  --correspondence FILE  CSV 'vertex,node': the skeleton node of every input vertex\n"
      << "  --contracted FILE      contracted mesh as OFF, with the input's vertex order and faces\n"
      << "  --svg FILE             picture: front, side and top views of the mesh with the skeleton (a\n"
      << "                         mesh of more than " << mcs_tool::svg_max_triangles << " triangles is drawn simplified to about\n"
      << "                         that many by vertex clustering, so that the file stays a few MB)\n"
      << "  --closed-mesh FILE     the closed mesh the skeleton was computed on (the input repaired, its\n"
      << "                         holes filled, or its wrap) as OFF\n"
      << "  --swc FILE             the skeleton (pruned with --prune*) as SWC, for neuron and plant tools:\n"
      << "                         'id type x y z radius parent', a tree from the root by breadth-first\n"
      << "                         search (type 1 at the root, 3 elsewhere); an edge closing a cycle\n"
      << "                         cannot be a parent and is a comment line '# cycle edge A B'\n"
      << "  --bvh FILE             the bone skeleton as a BVH hierarchy in its rest pose (one frame)\n"
      << "  --gltf FILE            binary glTF 2.0 (.glb): the input mesh with a skin on the bone skeleton\n"
      << "                         and per-vertex weights from the vertex-to-node mapping, blended across\n"
      << "                         the boundaries between bones (see the user manual); for a point\n"
      << "                         cloud, the wrap it was skeletonized on\n"
      << "\n"
      << "Parameters:\n"
      << "  --contraction-strength K  kappa in W_L^0 = kappa * area / mean face area (> 0, default "
      << defaults.contraction_strength << ")\n"
      << "  --attraction-weight W     W_H^0, the initial attraction weight (> 0, default " << defaults.attraction_weight << ")\n"
      << "  --max-iterations N        maximum contraction iterations (>= 1, default " << defaults.max_iterations << "); if the volume\n"
      << "                            ratio has not reached 1e-6 by then, the result says\n"
      << "                            \"converged\": false and a warning is printed\n"
      << "  --proxy-vertices N        meshes above 2N vertices are contracted on a topology-preserving\n"
      << "                            proxy of about N vertices (default " << defaults.proxy_vertex_count << "); 0: full resolution\n"
      << "  --uniform-proxy           a proxy that only keeps the input's sampling density (default:\n"
      << "                            parts thinner than 4 proxy edges, such as fingers, also finer)\n"
      << "  --full-resolution-contraction\n"
      << "                            where the surgery runs on a proxy, contract the full mesh anyway\n"
      << "                            (the direct solve: the same skeleton within noise, several times\n"
      << "                            slower; the JSON's \"contraction\" says \"on_proxy\": false)\n"
      << "  --node-spacing S          length of a node's slice along its branch, in local radii\n"
      << "                            (> 0, default " << defaults.node_spacing << "; larger: sparser skeletons)\n"
      << "  --skip-refinement         stop after the connectivity surgery (no embedding refinement)\n"
      << "\n"
      << "Structure (paper, Sections 7 and 8.2; see the user manual, \"The Skeleton's Structure\"):\n"
      << "  The skeleton's branches, its root and its bone skeleton are in every --json. The bone skeleton\n"
      << "  is made of the skeleton pruned at the level in effect (the default level unless one is given),\n"
      << "  whether or not the written skeleton is pruned.\n"
      << "  --prune                   write the skeleton pruned at the default level: terminal branches\n"
      << "                            whose volume (sum of r^3) is below " << CGAL::default_skeleton_pruning_level().volume_fraction << " of the skeleton's\n"
      << "                            are removed, smallest first, and their vertices go to the junction\n"
      << "  --prune-level F           the same at the level F (0 <= F < 1; 0 removes nothing)\n"
      << "  --prune-branches N        remove the smallest terminal branches until at most N branches are\n"
      << "                            left (N >= 1; cycles and a component's last branch always stay);\n"
      << "                            with --prune-level, both apply\n"
      << "  --root NODE               the bone skeleton's root, a node of the written skeleton (default:\n"
      << "                            the node whose region sweeps the largest volume as it contracts)\n"
      << "  --bone-angle A            a node with two neighbours is a joint where its bend is at least A\n"
      << "                            degrees (0 <= A < 180, default 20)\n"
      << "  --svg-bones               draw the bone skeleton in the --svg picture\n"
      << "\n"
      << "Input route (see the user manual, \"Input routes\"):\n"
      << "  --wrap auto|always|never  auto (default): a closed 2-manifold (after the repairs below) is used\n"
      << "                            as it is, an open one gets its holes filled, shells that cross or\n"
      << "                            nest are united into one surface; anything else (non-manifold edges,\n"
      << "                            crossing shells of which one intersects itself, shells closer than\n"
      << "                            alpha, soups that no repair closes, point clouds) is first wrapped\n"
      << "                            into a closed surface by CGAL's alpha wrapping. (One closed shell\n"
      << "                            that intersects itself goes straight: the contraction copes.) After\n"
      << "                            a union or a wrap every input vertex or point is mapped to the mesh\n"
      << "                            vertex nearest to it. always: wrap every input.\n"
      << "                            never: no wrap, no union, no automatic hole filling (an open mesh\n"
      << "                            is an error)\n"
      << "  --wrap-alpha F            the wrap's alpha, the ball that carves the space around the input,\n"
      << "                            as a fraction of the bounding-box diagonal (0 < F < 1; default\n"
      << "                            0.01, and at least 3 point spacings for a point cloud); gaps and\n"
      << "                            tunnels narrower than about alpha are closed over, smaller is finer\n"
      << "                            and slower\n"
      << "  --wrap-offset F           distance of the wrap from the input, as a fraction of the diagonal\n"
      << "                            (0 < F < 1; default alpha / 10)\n"
      << "  --keep-outliers           point clouds: do not drop outliers before the wrap\n"
      << "  A flat input (a sheet, a planar drawing) encloses no volume and is an error.\n"
      << "\n"
      << "Input repair (on by default):\n"
      << "  vertices with identical coordinates on boundary edges are merged (a closed surface that\n"
      << "  touches itself keeps its vertices apart), degenerate and duplicate faces dropped,\n"
      << "  orientation made consistent, non-manifold vertices split, polygons triangulated, zero-area\n"
      << "  faces removed where that keeps the surface closed (kept on a mesh with an edge of\n"
      << "  length 0, where the removal could corrupt the surface). Each repair prints a notice.\n"
      << "  --fill-holes              close the holes of an open mesh even with --wrap never (auto does it\n"
      << "                            by itself); vertices added to fill them belong to no input vertex\n"
      << "                            and appear in no output vertex list\n"
      << "  --no-repair               only triangulate polygons and leave out unreferenced vertices;\n"
      << "                            duplicates, degenerate faces, non-manifold vertices and bad\n"
      << "                            orientation are errors, and so is an open mesh (no automatic\n"
      << "                            hole filling or wrap, unless --wrap always)\n"
      << "  Every input vertex is mapped to exactly one node: a merged duplicate to the node of the\n"
      << "  vertex it was merged with, a vertex removed with a zero-area face to the node of the nearest\n"
      << "  kept vertex, an unreferenced vertex (used by no face) to the nearest node, and after the wrap\n"
      << "  every vertex or point to the node of the wrap vertex nearest to it.\n"
      << "\n"
      << "Batch (many inputs on one machine; every input in a worker process of its own, this program\n"
      << "run on that input with --quiet, the outputs of --formats and every other option given):\n"
      << "  --batch DIR_OR_LIST       the inputs: every file with the extension .off, .obj, .ply, .stl or\n"
      << "                            .xyz (any case) in the folder DIR_OR_LIST and its subfolders, sorted\n"
      << "                            by path (OUT left out); or every file named in the text file\n"
      << "                            DIR_OR_LIST, one path a line, relative to the list's folder (blank\n"
      << "                            lines and lines that start with '#' ignored). No INPUT and no output\n"
      << "                            option (--json ...) with it.\n"
      << "  --out-dir OUT             where the outputs go (created if missing): for a folder, the input's\n"
      << "                            path below it with its extension replaced (subfolders recreated);\n"
      << "                            for a list, the file's name without extension. Two inputs with one\n"
      << "                            output name are a usage error. OUT/summary.csv has one row per\n"
      << "                            input, 'file,status,seconds,nodes,error': status ok, error (the\n"
      << "                            worker failed; error is its last line on stderr), crashed (killed by\n"
      << "                            a signal) or timeout; seconds of wall time; nodes, the skeleton's\n"
      << "                            node count, read from the JSON (empty without json in --formats).\n"
      << "                            It is rewritten after every input, so a killed batch leaves a valid\n"
      << "                            one. Run again, the batch skips every input whose outputs all exist\n"
      << "                            (its row kept), and retries the others.\n"
      << "  --formats LIST            the outputs of every input, comma-separated (default json): json\n"
      << "                            (.json), obj (.obj), polylines (.polylines.txt), correspondence\n"
      << "                            (.csv), contracted (.contracted.off), svg (.svg), closed-mesh\n"
      << "                            (.closed.off), swc (.swc), bvh (.bvh), gltf (.glb)\n"
      << "  -j, --jobs N              run N inputs at a time (1 <= N <= 1024, default 1)\n"
      << "  --timeout S               kill an input still running after S seconds (SIGKILL) and record it\n"
      << "                            as a timeout (S > 0; default: no limit)\n"
      << "  Progress: on a terminal one status line ('batch 12 of 100 done, 1 failed, 2 running'), else\n"
      << "  a line per finished input; nothing with --quiet. Exit status: 0 every input ok; 3 at least\n"
      << "  one is not (see the summary); 1 the summary could not be written; 2 usage error (also: no\n"
      << "  input found, two inputs with one output name, an OUT that cannot be created or written).\n"
      << "\n"
      << "Other:\n"
      << "  --quiet                   no progress lines or repair notices (warnings and errors remain)\n"
      << "  --help                    this text\n"
      << "  --version                 the program's version\n"
      << "\n"
      << "Progress: one line per contraction iteration on stderr.\n"
      << "Exit status: 0 success; 1 an output file could not be written after the work; 2 usage error\n"
      << "(unknown option, bad value, an output equal to INPUT, two outputs on '-', an output whose folder\n"
      << "does not exist or is not writable, or that is a folder); 3 the input cannot be processed (missing, empty,\n"
      << "garbage or truncated file, unknown extension, NaN/infinite coordinates, coordinates above\n"
      << "1e150 in magnitude or a mesh less than 1e-150 across, a flat input, with --wrap never an\n"
      << "open mesh without --fill-holes or an unrepairable surface, solver failure), with a one-line\n"
      << "reason on stderr.\n";
}

// The output file name that means standard output.
const char* const standard_output = "-";

// The pipeline's options (skeletonize_pipeline.h) and the tool's own.
struct Options : Pipeline_options
{
  std::string input = MCS_DEFAULT_MESH;
  std::string json, obj, polylines, correspondence, contracted, svg, closed_mesh, swc, bvh, gltf;
  bool quiet = false, help = false, version = false;
  bool svg_bones = false;
  // --batch and its options (batch_runner.h); `forwarded`: the rest of the command line
  mcs_tool::Batch_options batch;

  // Every output option with its file name (empty when not asked for).
  std::vector<std::pair<const char*, const std::string*> > outputs() const
  {
    return {{"--json", &json}, {"--obj", &obj}, {"--polylines", &polylines}, {"--correspondence", &correspondence},
            {"--contracted", &contracted}, {"--svg", &svg}, {"--closed-mesh", &closed_mesh},
            {"--swc", &swc},           {"--bvh", &bvh},       {"--gltf", &gltf}};
  }
};

double parse_fraction(const std::string& option, const std::string& value)
{
  char* end = nullptr;
  const double d = std::strtod(value.c_str(), &end);
  if(value.empty() || *end != '\0' || !(d > 0.) || !(d < 1.))
    throw Usage_error{option + " needs a fraction of the bounding-box diagonal, 0 < F < 1, got '" + value + "'"};
  return d;
}

// An integer in [smallest, largest].
std::size_t parse_count(const std::string& option, const std::string& value, long long smallest, long long largest)
{
  char* end = nullptr;
  const long long n = std::strtoll(value.c_str(), &end, 10);
  if(value.empty() || *end != '\0' || n < smallest || n > largest)
    throw Usage_error{option + " needs an integer in [" + std::to_string(smallest) + ", " + std::to_string(largest) + "], got '"
                      + value + "'"};
  return static_cast<std::size_t>(n);
}

// A number in [low, high).
double parse_in_range(const std::string& option, const std::string& value, double low, double high, const std::string& what)
{
  char* end = nullptr;
  const double d = std::strtod(value.c_str(), &end);
  if(value.empty() || *end != '\0' || !(d >= low) || !(d < high))
    throw Usage_error{option + " needs " + what + ", got '" + value + "'"};
  return d;
}

double parse_positive(const std::string& option, const std::string& value)
{
  char* end = nullptr;
  const double d = std::strtod(value.c_str(), &end);
  if(value.empty() || *end != '\0' || !std::isfinite(d) || !(d > 0.))
    throw Usage_error{option + " needs a finite number > 0, got '" + value + "'"};
  return d;
}

Options parse(int argc, char** argv)
{
  Options o;
  bool have_input = false, level_given = false, branches_given = false;
  std::string batch_option; // the first batch option other than --batch
  std::vector<bool> batch_only(argc, false); // the arguments the workers do not get
  for(int i = 1; i < argc; ++i)
  {
    std::string arg = argv[i], value;
    bool inline_value = false;
    const int first = i;
    if(arg.size() > 2 && arg.compare(0, 2, "-j") == 0) // -jN, as make takes it
    {
      value = arg.substr(2);
      arg = "-j";
      inline_value = true;
    }
    if(arg.size() > 2 && arg.compare(0, 2, "--") == 0 && arg.find('=') != std::string::npos)
    {
      value = arg.substr(arg.find('=') + 1);
      arg = arg.substr(0, arg.find('='));
      inline_value = true;
    }
    auto next = [&]() -> std::string {
      if(inline_value)
        return value;
      if(i + 1 >= argc)
        throw Usage_error{arg + " needs a value"};
      return argv[++i];
    };
    auto flag = [&]() {
      if(inline_value)
        throw Usage_error{arg + " takes no value"};
      return true;
    };
    // the batch's own options: not forwarded to the workers
    const auto batch = [&](const std::string& v) {
      for(int k = first; k <= i; ++k)
        batch_only[k] = true;
      if(arg != "--batch" && batch_option.empty())
        batch_option = arg;
      return v;
    };
    if(arg == "--batch")
    {
      o.batch.source = batch(next());
      o.batch.enabled = true;
      if(o.batch.source.empty())
        throw Usage_error{"--batch needs a folder or a list file"};
    }
    else if(arg == "--out-dir")
    {
      o.batch.out_dir = batch(next());
      if(o.batch.out_dir.empty())
        throw Usage_error{"--out-dir needs a folder"};
    }
    else if(arg == "-j" || arg == "--jobs") o.batch.jobs = parse_count(arg, batch(next()), 1, 1024);
    else if(arg == "--timeout") o.batch.timeout = parse_positive(arg, batch(next()));
    else if(arg == "--formats") o.batch.formats = mcs_tool::parse_batch_formats(batch(next()));
    else if(arg == "--help" || arg == "-h") o.help = flag();
    else if(arg == "--version") o.version = flag();
    else if(arg == "--quiet" || arg == "-q") o.quiet = flag();
    else if(arg == "--skip-refinement") o.skip_refinement = flag();
    else if(arg == "--uniform-proxy") o.skeletonization.proxy_adapts_to_thickness = !flag();
    else if(arg == "--full-resolution-contraction") o.skeletonization.contract_at_full_resolution = flag();
    else if(arg == "--fill-holes") o.route.fill_holes = flag();
    else if(arg == "--no-repair") o.route.repair = !flag();
    else if(arg == "--keep-outliers") o.route.remove_outliers = !flag();
    else if(arg == "--wrap")
    {
      const std::string v = next();
      if(v == "auto") o.route.wrap = CGAL::Input_wrap_mode::AUTOMATIC;
      else if(v == "always") o.route.wrap = CGAL::Input_wrap_mode::ALWAYS;
      else if(v == "never") o.route.wrap = CGAL::Input_wrap_mode::NEVER;
      else throw Usage_error{"--wrap needs auto, always or never, got '" + v + "'"};
    }
    else if(arg == "--wrap-alpha") o.route.relative_alpha = parse_fraction(arg, next());
    else if(arg == "--wrap-offset") o.route.relative_offset = parse_fraction(arg, next());
    else if(arg == "--json") o.json = next();
    else if(arg == "--obj") o.obj = next();
    else if(arg == "--polylines") o.polylines = next();
    else if(arg == "--correspondence") o.correspondence = next();
    else if(arg == "--contracted") o.contracted = next();
    else if(arg == "--svg") o.svg = next();
    else if(arg == "--closed-mesh") o.closed_mesh = next();
    else if(arg == "--swc") o.swc = next();
    else if(arg == "--bvh") o.bvh = next();
    else if(arg == "--gltf") o.gltf = next();
    else if(arg == "--svg-bones") o.svg_bones = flag();
    else if(arg == "--prune") o.prune = flag();
    else if(arg == "--prune-level")
    {
      o.pruning.volume_fraction = parse_in_range(arg, next(), 0., 1., "a fraction of the skeleton's volume, 0 <= F < 1");
      o.prune = level_given = true;
    }
    else if(arg == "--prune-branches")
    {
      o.pruning.max_branches = parse_count(arg, next(), 1, 100000000);
      o.prune = branches_given = true;
    }
    else if(arg == "--root")
    {
      o.root = parse_count(arg, next(), 0, 1000000000);
      o.root_given = true;
    }
    else if(arg == "--bone-angle") o.bone_angle = parse_in_range(arg, next(), 0., 180., "an angle in degrees, 0 <= A < 180");
    else if(arg == "--contraction-strength") o.skeletonization.contraction_strength = parse_positive(arg, next());
    else if(arg == "--attraction-weight") o.skeletonization.attraction_weight = parse_positive(arg, next());
    else if(arg == "--node-spacing") o.skeletonization.node_spacing = parse_positive(arg, next());
    else if(arg == "--max-iterations") o.skeletonization.max_iterations = parse_count(arg, next(), 1, 100000);
    else if(arg == "--proxy-vertices")
    {
      const std::string v = next();
      char* end = nullptr;
      const long long n = std::strtoll(v.c_str(), &end, 10);
      if(v.empty() || *end != '\0' || (n != 0 && n < 100) || n > 100000000)
        throw Usage_error{"--proxy-vertices needs 0 or an integer in [100, 1e8], got '" + v + "'"};
      o.skeletonization.proxy_vertex_count = static_cast<std::size_t>(n);
    }
    else if(arg.size() > 1 && arg[0] == '-')
      throw Usage_error{"unknown option '" + arg + "'"};
    else if(have_input)
      throw Usage_error{"more than one input file ('" + o.input + "' and '" + arg + "')"};
    else
    {
      o.input = arg;
      have_input = true;
    }
  }
  if(o.batch.enabled)
  {
    if(have_input)
      throw Usage_error{"--batch takes its inputs from " + o.batch.source + "; no INPUT ('" + o.input + "') with it"};
    for(const auto& out : o.outputs())
      if(!out.second->empty())
        throw Usage_error{std::string(out.first) + " cannot be used with --batch (--formats names the outputs)"};
    if(o.batch.out_dir.empty())
      throw Usage_error{"--batch needs --out-dir"};
    o.batch.quiet = o.quiet;
    for(int k = 1; k < argc; ++k)
      if(!batch_only[k])
        o.batch.forwarded.push_back(argv[k]);
  }
  else if(!batch_option.empty())
    throw Usage_error{batch_option + " needs --batch"};
  // A branch count alone asks for that many branches, whatever their volume.
  if(branches_given && !level_given)
    o.pruning.volume_fraction = 0.;
  const char* on_standard_output = nullptr;
  for(const auto& out : o.outputs())
  {
    if(*out.second != standard_output)
      continue;
    if(on_standard_output != nullptr)
      throw Usage_error{std::string(on_standard_output) + " and " + out.first + " both write to standard output ('-')"};
    on_standard_output = out.first;
  }
  return o;
}

// CGAL's PLY reader writes its complaints about a header to std::cerr, whatever it is asked (the OBJ
// and STL readers only when asked to be verbose), and then fails; our reader then throws its own
// error: the user gets one line for one problem, with the program's name.
// While it lives, std::cerr goes into `text`; the tool is single-threaded, so swapping the global
// stream is safe here (the library's reader cannot do it for its callers).
struct Stderr_capture
{
  std::ostringstream text;
  std::streambuf* saved;
  Stderr_capture() : saved(std::cerr.rdbuf(text.rdbuf())) {}
  ~Stderr_capture() { std::cerr.rdbuf(saved); }

  // The captured lines as one: the first, and how many more.
  std::string summary() const
  {
    std::istringstream lines(text.str());
    std::string line, first;
    std::size_t count = 0;
    while(std::getline(lines, line))
      if(line.find_first_not_of(" \t\r") != std::string::npos && count++ == 0)
        first = line;
    if(count == 0)
      return std::string();
    return first + (count > 1 ? " (and " + std::to_string(count - 1) + " more lines)" : std::string());
  }
};

// read_polygon_soup_for_skeletonization() with CGAL's own stderr lines folded into our message: on
// failure, appended to the error; on success, returned as `cgal_output` for a notice.
void read_input(const std::string& input, std::vector<Point>& points, std::vector<std::vector<std::size_t> >& polygons,
                std::string& cgal_output)
{
  Stderr_capture capture;
  try
  {
    CGAL::read_polygon_soup_for_skeletonization(input, points, polygons);
  }
  catch(const CGAL::Mesh_contraction_skeletonization_error& e)
  {
    const std::string said = capture.summary();
    if(said.empty())
      throw;
    throw CGAL::Mesh_contraction_skeletonization_error(e.kind(), std::string(e.what()) + "; CGAL's reader said: " + said);
  }
  cgal_output = capture.summary();
}

// Two names of the same file? Canonical paths catch "./a.off" vs "a.off" and symbolic links;
// equivalent() catches hard links.
bool same_file(const std::string& a, const std::string& b)
{
  namespace fs = std::filesystem;
  std::error_code ec1, ec2;
  const fs::path ca = fs::weakly_canonical(a, ec1), cb = fs::weakly_canonical(b, ec2);
  if(!ec1 && !ec2 && ca == cb)
    return true;
  std::error_code ec;
  return fs::exists(a, ec) && fs::exists(b, ec) && fs::equivalent(a, b, ec);
}

// === Atomic output: write to a temporary name in the target's folder, then rename(2), which
// replaces the target in one step. A signal during the write removes the temporary file.
volatile std::sig_atomic_t writing = 0;
char temporary_name[4096];

extern "C" void on_signal(int sig)
{
  if(writing)
    ::unlink(temporary_name);
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

// Throws a Usage_error when the output `path` of `option` cannot be written: it is a folder, its
// folder does not exist or is not writable. Called before the mesh is read, so that a mistyped
// folder costs no computation. It creates and removes the temporary file that the write will use,
// and touches nothing else: an existing output stays as it is until the work is done.
void check_writable(const char* option, const std::string& path)
{
  namespace fs = std::filesystem;
  const std::string name = std::string(option) + " " + path;
  std::error_code ec;
  if(path.back() == '/' || fs::is_directory(path, ec))
    throw Usage_error{name + ": is a folder"};
  const fs::path folder = folder_of(path);
  if(!fs::exists(folder, ec))
    throw Usage_error{name + ": the folder '" + folder.string() + "' does not exist"};
  if(!fs::is_directory(folder, ec))
    throw Usage_error{name + ": '" + folder.string() + "' is not a folder"};
  const std::string temporary = temporary_path(path);
  if(temporary.size() >= sizeof(temporary_name))
    throw Usage_error{name + ": path too long"};
  // Permissions alone do not say it (a read-only file system, access control lists): try.
  std::snprintf(temporary_name, sizeof(temporary_name), "%s", temporary.c_str());
  writing = 1;
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0600);
  const int open_error = errno;
  if(fd >= 0)
  {
    ::close(fd);
    ::unlink(temporary.c_str());
  }
  writing = 0;
  if(fd < 0 && open_error != EEXIST) // EEXIST: a leftover of a killed run, which the write replaces
    throw Usage_error{name + ": cannot write in the folder '" + folder.string() + "' (" + std::strerror(open_error) + ")"};
}

bool write_atomically(const std::string& path, const std::function<void(std::ostream&)>& write, std::string& error)
{
  const std::string temporary = temporary_path(path);
  if(temporary.size() >= sizeof(temporary_name))
  {
    error = path + ": path too long";
    return false;
  }
  std::snprintf(temporary_name, sizeof(temporary_name), "%s", temporary.c_str());
  writing = 1;
  const bool ok = write_through_temporary(path, temporary, write);
  if(!ok)
    error = path + ": cannot write the file";
  writing = 0;
  return ok;
}

// An output on '-'; not atomic, as a pipe cannot be.
bool write_to_standard_output(const std::function<void(std::ostream&)>& write, std::string& error)
{
  write(std::cout);
  std::cout.flush();
  if(!std::cout)
    error = "standard output: cannot write";
  return static_cast<bool>(std::cout);
}

int run(const Options& o)
{
  const std::vector<std::pair<const char*, const std::string*> > outputs = o.outputs();
  for(std::size_t i = 0; i < outputs.size(); ++i)
  {
    if(outputs[i].second->empty() || *outputs[i].second == standard_output)
      continue;
    if(same_file(*outputs[i].second, o.input))
      throw Usage_error{std::string(outputs[i].first) + " " + *outputs[i].second + " is the input file; refusing to overwrite it"};
    for(std::size_t j = 0; j < i; ++j)
      if(!outputs[j].second->empty() && same_file(*outputs[i].second, *outputs[j].second))
        throw Usage_error{std::string(outputs[i].first) + " and " + outputs[j].first + " name the same file"};
  }
  for(const auto& output : outputs)
    if(!output.second->empty() && *output.second != standard_output)
      check_writable(output.first, *output.second);

  // --- Read, then the whole pipeline (skeletonize_pipeline.h).
  mcs_tool::Progress_reporter progress(program, o.quiet, o.skeletonization.max_iterations);
  Pipeline_result r;
  r.input = o.input;
  std::string cgal_output;
  progress.tool_stage("reading " + o.input, 0.);
  read_input(o.input, r.points, r.polygons, cgal_output);
  if(!o.quiet && !cgal_output.empty())
  {
    progress.finish();
    std::cerr << program << ": notice: " << o.input << ": CGAL's reader said: " << cgal_output << "\n";
  }
  run_pipeline(
    r, o, progress, [&](const std::string& line) { std::cerr << program << ": warning: " << o.input << ": " << line << "\n"; },
    [&](const std::string& line) {
      if(!o.quiet)
        std::cerr << program << ": notice: " << o.input << ": " << line << "\n";
    });
  const std::size_t number_of_nodes = boost::num_vertices(r.skeleton);

  // --- Write.
  progress.tool_stage("writing the outputs", 97.);
  typedef std::function<void(std::ostream&)> Writer;
  std::vector<std::pair<std::string, Writer> > writers;
  const auto add = [&](const std::string& path, Writer writer) {
    if(!path.empty())
      writers.emplace_back(path, std::move(writer));
  };
  add(o.obj, [&](std::ostream& out) { write_skeleton_OBJ(out, r); });
  add(o.polylines, [&](std::ostream& out) { write_skeleton_polylines(out, r); });
  add(o.correspondence, [&](std::ostream& out) { write_correspondence_CSV(out, r); });
  add(o.contracted, [&](std::ostream& out) { write_contracted_OFF(out, r); });
  add(o.closed_mesh, [&](std::ostream& out) { write_closed_mesh_OFF(out, r); });
  add(o.svg, [&](std::ostream& out) { write_skeleton_SVG(out, r, o.svg_bones); });
  add(o.swc, [&](std::ostream& out) { write_SWC(out, r); });
  add(o.bvh, [&](std::ostream& out) { write_BVH(out, r); });
  add(o.gltf, [&](std::ostream& out) { write_skinned_glTF(out, r, o.prune); });
  add(o.json, [&](std::ostream& out) { write_result_JSON(out, r, o); });

  int status = EXIT_OK;
  progress.finish();
  for(const auto& w : writers)
  {
    std::string error;
    if(!(w.first == standard_output ? write_to_standard_output(w.second, error) : write_atomically(w.first, w.second, error)))
    {
      std::cerr << program << ": error: " << error << "\n";
      status = EXIT_OUTPUT_FAILED;
    }
  }
  if(!o.quiet)
    std::cerr << program << ": " << o.input << ": " << number_of_nodes << " nodes, " << r.edges.size() << " edges, "
              << r.iterations << " contraction iterations, " << std::fixed << std::setprecision(2)
              << seconds_since(r.start) << " s\n";
  return status;
}

} // namespace

int main(int argc, char** argv)
{
  // before anything else: huge pages for the allocator (10% of the wall time at 416k vertices), by
  // running the program again with glibc's tunable set where the system needs it (memory_reuse.h)
  CGAL::rerun_with_transparent_huge_pages(argv);
  // before any thread starts: freed arrays are reused instead of faulting in fresh pages (10% of
  // the wall time at 416k vertices, see memory_reuse.h)
  CGAL::keep_freed_memory_for_reuse();
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  std::signal(SIGHUP, on_signal);
  Options options;
  try
  {
    options = parse(argc, argv);
    if(options.help)
    {
      usage(std::cout);
      return EXIT_OK;
    }
    if(options.version)
    {
      std::cout << program << " " << MCS_VERSION << "\n";
      return EXIT_OK;
    }
    if(options.batch.enabled)
      return mcs_tool::run_batch(options.batch, program, mcs_tool::worker_program(argv[0]), write_atomically);
    return run(options);
  }
  catch(const Usage_error& e)
  {
    std::cerr << program << ": " << e.message << " (see --help)\n";
    return EXIT_USAGE;
  }
  catch(const mcs_tool::Batch_usage_error& e)
  {
    std::cerr << program << ": " << e.message << " (see --help)\n";
    return EXIT_USAGE;
  }
  catch(const CGAL::Mesh_contraction_skeletonization_error& e)
  {
    // Messages from the reader start with the file name; the library's own (validation, solver)
    // do not, so name the file here.
    std::string what = e.what();
    const bool named = what.compare(0, options.input.size(), options.input) == 0;
    // The library names its named parameter; a user of the tool needs the option.
    const std::string library_hint = CGAL::Mesh_contraction_internal::open_mesh_hint;
    const std::size_t hint = what.find(library_hint);
    if(hint != std::string::npos)
      what.replace(hint, library_hint.size(), " (--fill-holes closes them)");
    std::cerr << program << ": error: " << (named ? "" : options.input + ": ") << what << "\n";
    return e.kind() == CGAL::Mesh_contraction_skeletonization_error::INVALID_PARAMETER ? EXIT_USAGE : EXIT_BAD_INPUT;
  }
  catch(const std::exception& e)
  {
    std::cerr << program << ": error: " << options.input << ": " << e.what() << "\n";
    return EXIT_BAD_INPUT;
  }
}
