// Copyright (c) 2026 The Mesh_contraction_skeletonization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// skeletonize: the command-line face of the package. Reads a mesh (OFF, OBJ, PLY, STL), repairs it
// (mcs/read_triangle_mesh.h, then repair_triangle_mesh.h), runs the three steps of Au et al. 2008 (contraction, surgery,
// refinement) and writes the results. Every vertex index it writes is a 0-based position in the
// INPUT FILE's vertex order, whatever the repair did. See usage() for the options and exit codes.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

// (the class's header includes it once it moves onto the options struct)
#include <CGAL/Mesh_contraction_skeletonization.h>
#include <CGAL/Mesh_contraction_skeletonization/make_skeletonizable_mesh.h>
#include <CGAL/Mesh_contraction_skeletonization/skeleton_export.h>
#include <CGAL/Mesh_contraction_skeletonization/skeleton_structure.h>

#include "mcs/memory_reuse.h"
#include "mcs/read_triangle_mesh.h"
#include "progress_reporter.h"
#include "svg_writer.h"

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

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;
typedef CGAL::Mesh_contraction_skeletonization<Mesh> Skeletonization;
typedef Skeletonization::Skeleton Skeleton;
typedef CGAL::Triangle_mesh_repair_report Report;
typedef CGAL::Mesh_contraction_skeletonization_options Skeletonization_options;

enum Exit_code { EXIT_OK = 0, EXIT_OUTPUT_FAILED = 1, EXIT_USAGE = 2, EXIT_BAD_INPUT = 3 };

const char* const program = "skeletonize";

void usage(std::ostream& out)
{
  const Skeletonization_options defaults;
  out << "Usage: " << program << " [INPUT] [options]\n"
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

struct Usage_error
{
  std::string message;
};

// The output file name that means standard output.
const char* const standard_output = "-";

struct Options
{
  std::string input = MCS_DEFAULT_MESH;
  std::string json, obj, polylines, correspondence, contracted, svg, closed_mesh, swc, bvh, gltf;
  // The library's options, filled from the command line (the defaults are the library's).
  Skeletonization_options skeletonization;
  // The input route's, with fill_holes and repair.
  CGAL::Skeletonizable_mesh_options route;
  bool skip_refinement = false, quiet = false, help = false, version = false;
  // The structure (skeleton_structure.h): the pruning level in effect always prunes the skeleton the
  // bones are made of; `prune` also prunes the skeleton that is written.
  bool prune = false, svg_bones = false;
  CGAL::Skeleton_pruning_level pruning = CGAL::default_skeleton_pruning_level();
  bool root_given = false;
  std::size_t root = 0; // a node of the written skeleton
  double bone_angle = 20.;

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
  for(int i = 1; i < argc; ++i)
  {
    std::string arg = argv[i], value;
    bool inline_value = false;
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
    if(arg == "--help" || arg == "-h") o.help = flag();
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

// The folder of an output and the temporary file beside it that the write goes to.
std::filesystem::path folder_of(const std::string& path)
{
  const std::filesystem::path target(path);
  return target.has_parent_path() ? target.parent_path() : std::filesystem::path(".");
}

std::string temporary_path(const std::string& path)
{
  const std::filesystem::path target(path);
  return (folder_of(path) / ("." + target.filename().string() + ".tmp-" + std::to_string(::getpid()))).string();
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
  bool ok;
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    ok = static_cast<bool>(out);
    if(ok)
    {
      write(out);
      out.flush();
      ok = static_cast<bool>(out);
    }
  }
  if(ok)
    ok = std::rename(temporary.c_str(), path.c_str()) == 0;
  if(!ok)
  {
    std::remove(temporary.c_str());
    error = path + ": cannot write the file";
  }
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

std::string json_string(const std::string& s)
{
  std::string out = "\"";
  for(unsigned char c : s)
  {
    if(c == '"' || c == '\\')
      out += '\\', out += static_cast<char>(c);
    else if(c < 0x20)
    {
      char buffer[8];
      std::snprintf(buffer, sizeof(buffer), "\\u%04x", c);
      out += buffer;
    }
    else
      out += static_cast<char>(c);
  }
  return out + "\"";
}

// JSON has no NaN or infinity; the library never produces them, but a number that is not finite
// must not make the document unreadable.
std::string json_number(double x)
{
  if(!std::isfinite(x))
    return "null";
  std::ostringstream s;
  s << std::setprecision(17) << x;
  return s.str();
}

// For the parameters, which a person reads: the shortest of 15 to 17 digits that reads back as x
// (0.1, not 0.10000000000000001).
std::string json_short_number(double x)
{
  if(!std::isfinite(x))
    return "null";
  char buffer[32];
  for(int precision = 15; precision <= 17; ++precision)
  {
    std::snprintf(buffer, sizeof(buffer), "%.*g", precision, x);
    if(std::strtod(buffer, nullptr) == x)
      break;
  }
  return buffer;
}

double seconds_since(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

struct Result
{
  std::size_t iterations = 0;
  double volume_ratio = 1.;
  bool converged = false;
  bool contraction_on_proxy = false, surgery_on_proxy = false;
  double contraction_seconds = 0., surgery_seconds = 0., refinement_seconds = 0., total_seconds = 0.;
  // what the refinement changed, in its order (all 0 with --skip-refinement)
  CGAL::Mesh_contraction_skeletonization_statistics statistics; // the refinement's counts: 0 when skipped
  std::size_t tunnels = 0, cycles = 0;
  std::vector<std::vector<std::size_t> > node_input_vertices; // per node, input vertex indices
  std::vector<std::size_t> node_of_input;                     // per input vertex
};

// The JSON's "parameters": every option the run used, by the library's names (every field of
// Mesh_contraction_skeletonization_options and of Skeletonizable_mesh_options; a field added there
// belongs here too, check_outputs.py lists them), in the units the command line takes.
void write_parameters(std::ostream& out, const Options& o)
{
  const Skeletonization_options& s = o.skeletonization;
  const auto boolean = [](bool b) { return b ? "true" : "false"; };
  out << "  \"parameters\": {\n    \"skeletonization\": {"
      << "\"attraction_weight\": " << json_short_number(s.attraction_weight)
      << ", \"contraction_strength\": " << json_short_number(s.contraction_strength)
      << ", \"initial_contraction_weight\": " << json_short_number(s.initial_contraction_weight)
      << ", \"contraction_weight_growth\": " << json_short_number(s.contraction_weight_growth)
      << ", \"volume_ratio_threshold\": " << json_short_number(s.volume_ratio_threshold)
      << ", \"max_iterations\": " << s.max_iterations
      << ",\n      \"proxy_vertex_count\": " << s.proxy_vertex_count
      << ", \"proxy_adapts_to_thickness\": " << boolean(s.proxy_adapts_to_thickness)
      << ", \"contract_at_full_resolution\": " << boolean(s.contract_at_full_resolution)
      << ",\n      \"shape_weight\": " << json_short_number(s.shape_weight)
      << ", \"sampling_weight\": " << json_short_number(s.sampling_weight)
      << ",\n      \"junction_merge_ratio\": " << json_short_number(s.junction_merge_ratio)
      << ", \"centre_at_boundary_loops\": " << boolean(s.centre_at_boundary_loops)
      << ", \"split_edges_leaving_the_mesh\": " << boolean(s.split_edges_leaving_the_mesh)
      << ", \"slice_long_regions\": " << boolean(s.slice_long_regions)
      << ", \"node_spacing\": " << json_short_number(s.node_spacing)
      << ",\n      \"merge_small_terminal_nodes\": " << boolean(s.merge_small_terminal_nodes)
      << ", \"centre_terminal_nodes\": " << boolean(s.centre_terminal_nodes)
      << ", \"centre_nodes_on_medial_axis\": " << boolean(s.centre_nodes_on_medial_axis)
      << ",\n      \"merge_branches_inside_junction_balls\": " << boolean(s.merge_branches_inside_junction_balls)
      << ", \"merge_flush_branches\": " << boolean(s.merge_flush_branches)
      << ", \"merge_round_ends\": " << boolean(s.merge_round_ends)
      << ", \"collapse_round_components\": " << boolean(s.collapse_round_components)
      << ", \"parallel\": " << boolean(s.parallel) << "},\n";
  const CGAL::Skeletonizable_mesh_options& r = o.route;
  out << "    \"input\": {\"wrap\": \""
      << (r.wrap == CGAL::Input_wrap_mode::ALWAYS ? "always" : r.wrap == CGAL::Input_wrap_mode::NEVER ? "never" : "auto")
      << "\", \"relative_alpha\": " << json_short_number(r.relative_alpha)
      << ", \"relative_offset\": " << json_short_number(r.relative_offset)
      << ", \"remove_outliers\": " << boolean(r.remove_outliers) << ", \"fill_holes\": " << boolean(r.fill_holes)
      << ", \"repair\": " << boolean(r.repair) << "},\n"
      << "    \"skip_refinement\": " << boolean(o.skip_refinement) << "\n  },\n";
}

int run(const Options& o)
{
  const auto start = std::chrono::steady_clock::now();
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

  // --- Read and repair.
  mcs_tool::Progress_reporter progress(program, o.quiet, o.skeletonization.max_iterations);
  std::vector<Point> points;
  std::vector<std::vector<std::size_t> > polygons;
  Mesh mesh;
  Report report;
  std::string cgal_output;
  progress.tool_stage("reading " + o.input, 0.);
  read_input(o.input, points, polygons, cgal_output);
  progress.tool_stage("making a closed 2-manifold of the input", 2.);
  const CGAL::Input_wrap_report route = CGAL::make_skeletonizable_mesh(points, polygons, mesh, report, o.input, o.route);
  progress.finish();
  if(!o.quiet)
  {
    if(!cgal_output.empty())
      std::cerr << program << ": notice: " << o.input << ": CGAL's reader said: " << cgal_output << "\n";
    for(const std::string& line : report.notices)
      std::cerr << program << ": notice: " << o.input << ": " << line << "\n";
  }

  // --- The three steps.
  progress.tool_stage("checking the mesh", 4.);
  Skeletonization skeletonization(mesh, o.skeletonization);

  Result r;
  auto step_start = std::chrono::steady_clock::now();
  skeletonization.contract_until_convergence(progress);
  r.contraction_seconds = seconds_since(step_start);
  r.iterations = skeletonization.iterations();
  r.volume_ratio = skeletonization.volume_ratio();
  r.converged = skeletonization.is_converged();
  r.surgery_on_proxy = skeletonization.uses_proxy();
  r.contraction_on_proxy = r.surgery_on_proxy && !skeletonization.options().contract_at_full_resolution;
  if(!r.converged)
  {
    progress.finish();
    std::cerr << program << ": warning: " << o.input << ": the contraction did not converge in "
              << r.iterations << " iterations (volume ratio " << r.volume_ratio
              << "); the skeleton may be poor (try a larger --max-iterations or --contraction-strength)\n";
  }

  Skeleton skeleton;
  step_start = std::chrono::steady_clock::now();
  skeletonization.connectivity_surgery(skeleton, progress);
  r.surgery_seconds = seconds_since(step_start);
  if(!o.skip_refinement)
  {
    step_start = std::chrono::steady_clock::now();
    skeletonization.refine_embedding(skeleton, progress);
    r.refinement_seconds = seconds_since(step_start);
  }
  r.statistics = skeletonization.statistics();

  // --- Topology: the surgery can close a tunnel (see the user manual); never let that pass silently.
  r.tunnels = skeletonization.number_of_tunnels();
  r.cycles = CGAL::number_of_independent_cycles(skeleton);
  progress.finish();
  if(r.cycles != r.tunnels)
    std::cerr << program << ": warning: " << o.input << ": the skeleton has " << r.cycles
              << " independent cycle(s) but the mesh has " << r.tunnels
              << " tunnel(s) (its genus): the skeleton is not homotopic to the shape (known to happen on "
                 "CAD parts with holes through thin walls; see the user manual, \"Step 2: Connectivity Surgery\")\n";

  // --- The structure (paper, Sections 7 and 8.2): the skeleton pruned at the level in effect, its
  // root and bone skeleton; the written skeleton is the pruned one with --prune*, else the full one.
  step_start = std::chrono::steady_clock::now();
  const auto path_volumes = CGAL::contraction_path_volumes(mesh, skeletonization);
  Skeleton pruned = skeleton;
  const CGAL::Skeleton_pruning_result pruning = CGAL::prune_skeleton(pruned, o.pruning);
  const std::size_t none = (std::numeric_limits<std::size_t>::max)();
  std::vector<std::size_t> written_of_pruned(boost::num_vertices(pruned)); // node ids in the written skeleton
  for(std::size_t k = 0; k < pruning.new_index.size(); ++k)
    if(pruning.new_index[k] != none)
      written_of_pruned[pruning.new_index[k]] = o.prune ? pruning.new_index[k] : k;
  if(o.prune)
    skeleton = pruned;
  std::size_t pruned_root;
  if(o.root_given)
  {
    if(o.root >= boost::num_vertices(skeleton))
      throw Usage_error{"--root " + std::to_string(o.root) + " is not a node: the skeleton has "
                        + std::to_string(boost::num_vertices(skeleton)) + " nodes (0 to "
                        + std::to_string(boost::num_vertices(skeleton) - 1) + ")"};
    pruned_root = o.prune ? o.root : pruning.new_index[o.root];
    if(pruned_root == none)
      throw Usage_error{"--root " + std::to_string(o.root) + " lies on a branch that the pruning level removes, "
                        "so the bone skeleton has no joint there; pick a node that --prune keeps"};
  }
  else
    pruned_root = CGAL::skeleton_root(pruned, path_volumes);
  const std::size_t root = written_of_pruned[pruned_root];
  const auto bones = CGAL::bone_skeleton(pruned, pruned_root, o.bone_angle);
  const std::vector<CGAL::Skeleton_branch> branches = CGAL::skeleton_branches(skeleton, path_volumes);
  const double structure_seconds = seconds_since(step_start);

  // --- Map the skeleton back to the input file's vertices (an unreferenced one to the nearest node).
  const std::size_t number_of_nodes = boost::num_vertices(skeleton);
  const std::vector<std::size_t> node_of_input = CGAL::nodes_of_input_vertices(skeleton, report, points);
  r.node_of_input.assign(node_of_input.begin(), node_of_input.end());
  r.node_input_vertices.assign(number_of_nodes, {});
  for(std::size_t i = 0; i < points.size(); ++i)
    if(node_of_input[i] < number_of_nodes)
      r.node_input_vertices[node_of_input[i]].push_back(i);

  std::vector<std::pair<std::size_t, std::size_t> > edges;
  for(auto e : CGAL::make_range(boost::edges(skeleton)))
  {
    std::size_t a = boost::source(e, skeleton), b = boost::target(e, skeleton);
    if(a > b)
      std::swap(a, b);
    edges.emplace_back(a, b);
  }
  std::sort(edges.begin(), edges.end());

  // --- Write.
  progress.tool_stage("writing the outputs", 97.);
  std::vector<std::pair<std::string, std::function<void(std::ostream&)> > > writers;
  if(!o.obj.empty())
    writers.emplace_back(o.obj, [&](std::ostream& out) {
      out << std::setprecision(17) << "# skeleton of " << o.input << ": " << number_of_nodes << " nodes, "
          << edges.size() << " edges\n";
      for(std::size_t k = 0; k < number_of_nodes; ++k)
        out << "v " << skeleton[k].point.x() << ' ' << skeleton[k].point.y() << ' ' << skeleton[k].point.z() << '\n';
      for(const auto& e : edges)
        out << "l " << e.first + 1 << ' ' << e.second + 1 << '\n';
    });
  if(!o.polylines.empty())
    writers.emplace_back(o.polylines, [&](std::ostream& out) {
      out << std::setprecision(17);
      for(const auto& e : edges)
        out << "2 " << skeleton[e.first].point << ' ' << skeleton[e.second].point << '\n';
    });
  if(!o.correspondence.empty())
    writers.emplace_back(o.correspondence, [&](std::ostream& out) {
      out << "vertex,node\n";
      for(std::size_t i = 0; i < r.node_of_input.size(); ++i)
        out << i << ',' << r.node_of_input[i] << '\n';
    });
  if(!o.contracted.empty())
    writers.emplace_back(o.contracted, [&](std::ostream& out) {
      out << std::setprecision(17) << "OFF\n" << points.size() << ' ' << polygons.size() << " 0\n";
      for(std::size_t i = 0; i < points.size(); ++i)
      {
        const std::size_t m = report.input_to_mesh[i];
        // A vertex that is on no face does not move.
        const Point p = m == Report::npos ? points[i]
                                          : skeletonization.contracted_point(Mesh::Vertex_index(static_cast<Mesh::size_type>(m)));
        out << p << '\n';
      }
      for(const auto& polygon : polygons)
      {
        out << polygon.size();
        for(std::size_t v : polygon)
          out << ' ' << v;
        out << '\n';
      }
    });
  if(!o.closed_mesh.empty())
    writers.emplace_back(o.closed_mesh, [&](std::ostream& out) {
      out << std::setprecision(17);
      CGAL::IO::write_OFF(out, mesh);
    });
  if(!o.svg.empty())
    writers.emplace_back(o.svg, [&](std::ostream& out) {
      mcs_tool::Svg_scene scene;
      for(Mesh::Vertex_index v : mesh.vertices())
        scene.mesh_points.push_back({mesh.point(v).x(), mesh.point(v).y(), mesh.point(v).z()});
      for(Mesh::Face_index f : mesh.faces())
      {
        std::array<std::size_t, 3> t;
        std::size_t c = 0;
        for(Mesh::Vertex_index v : vertices_around_face(mesh.halfedge(f), mesh))
          if(c < 3)
            t[c++] = static_cast<std::size_t>(v);
        scene.triangles.push_back(t);
      }
      for(std::size_t k = 0; k < number_of_nodes; ++k)
      {
        scene.node_points.push_back({skeleton[k].point.x(), skeleton[k].point.y(), skeleton[k].point.z()});
        scene.node_radii.push_back(skeleton[k].radius);
      }
      scene.edges = edges;
      std::map<std::pair<std::size_t, std::size_t>, std::size_t> branch_of_edge;
      for(std::size_t b = 0; b < branches.size(); ++b)
        for(std::size_t i = 0; i + 1 < branches[b].nodes.size(); ++i)
          branch_of_edge[std::minmax(branches[b].nodes[i], branches[b].nodes[i + 1])] = b;
      for(const auto& e : edges)
        scene.edge_branch.push_back(branch_of_edge[e]);
      scene.root = root;
      if(o.svg_bones)
        for(const auto& joint : bones.joints)
        {
          scene.joint_points.push_back({joint.position.x(), joint.position.y(), joint.position.z()});
          scene.joint_parents.push_back(joint.parent);
        }
      scene.title = std::filesystem::path(o.input).filename().string() + ": " + std::to_string(number_of_nodes)
                    + " nodes, " + std::to_string(edges.size()) + " edges, " + std::to_string(branches.size())
                    + " branches" + (o.svg_bones ? ", " + std::to_string(bones.joints.size()) + " joints" : std::string());
      mcs_tool::write_svg(out, scene);
    });

  if(!o.swc.empty())
    writers.emplace_back(o.swc, [&](std::ostream& out) { CGAL::write_skeleton_SWC(out, skeleton, root); });
  if(!o.bvh.empty())
    writers.emplace_back(o.bvh, [&](std::ostream& out) { CGAL::write_bone_skeleton_BVH(out, bones); });
  if(!o.gltf.empty())
    writers.emplace_back(o.gltf, [&](std::ostream& out) {
      if(!polygons.empty())
      {
        // each input vertex's joint: the bone it moves with
        std::vector<std::size_t> joint_of_input(points.size(), none);
        const std::vector<std::size_t> pruned_node_of_input = o.prune ? node_of_input : CGAL::nodes_of_input_vertices(pruned, report, points);
        for(std::size_t i = 0; i < points.size(); ++i)
          if(pruned_node_of_input[i] < bones.joint_of_node.size())
            joint_of_input[i] = bones.joint_of_node[pruned_node_of_input[i]];
        const CGAL::Skinning_weights weights = CGAL::skinning_weights(points, polygons, bones, joint_of_input);
        CGAL::write_skinned_mesh_glTF(out, points, polygons, bones, weights);
        return;
      }
      // A point cloud has no surface to skin: the wrap it was skeletonized on stands in for it.
      std::vector<Point> wrap_points;
      std::vector<std::vector<std::size_t> > wrap_faces;
      std::vector<std::size_t> index_of(mesh.num_vertices(), none); // also right where the mesh has garbage
      for(Mesh::Vertex_index v : mesh.vertices())
      {
        index_of[static_cast<std::size_t>(v)] = wrap_points.size();
        wrap_points.push_back(mesh.point(v));
      }
      std::vector<std::size_t> joint_of_wrap_vertex(wrap_points.size(), none);
      for(Mesh::Face_index f : mesh.faces())
      {
        wrap_faces.emplace_back();
        for(Mesh::Vertex_index v : vertices_around_face(mesh.halfedge(f), mesh))
          wrap_faces.back().push_back(index_of[static_cast<std::size_t>(v)]);
      }
      for(const auto& vertex_and_joint : CGAL::bone_of_each_vertex(pruned, bones))
        if(index_of[static_cast<std::size_t>(vertex_and_joint.first)] != none)
          joint_of_wrap_vertex[index_of[static_cast<std::size_t>(vertex_and_joint.first)]] = vertex_and_joint.second;
      const CGAL::Skinning_weights weights = CGAL::skinning_weights(wrap_points, wrap_faces, bones, joint_of_wrap_vertex);
      CGAL::write_skinned_mesh_glTF(out, wrap_points, wrap_faces, bones, weights);
    });

  r.total_seconds = seconds_since(start);
  if(!o.json.empty())
    writers.emplace_back(o.json, [&](std::ostream& out) {
      out << "{\n";
      write_parameters(out, o);
      out << "  \"input\": {\"path\": " << json_string(o.input) << ", \"vertices\": " << report.number_of_input_vertices
          << ", \"faces\": " << report.number_of_input_faces << ", \"route\": \""
          << (route.route == CGAL::Input_route::WRAPPED         ? "wrapped"
              : route.route == CGAL::Input_route::SHELLS_UNITED ? "shells_united"
              : route.route == CGAL::Input_route::HOLES_FILLED  ? "holes_filled"
                                                                : "as_given")
          << "\", \"filled_holes\": " << report.filled_holes;
      if(route.route == CGAL::Input_route::WRAPPED)
        out << ", \"wrap\": {\"reason\": " << json_string(route.reason) << ", \"alpha\": " << json_number(route.alpha)
            << ", \"offset\": " << json_number(route.offset) << ", \"vertices\": " << route.vertices
            << ", \"faces\": " << route.faces << ", \"removed_outliers\": " << route.removed_outliers
            << ", \"dropped_components\": " << route.dropped_components
            << ", \"dropped_cavities\": " << route.dropped_cavities
            << ", \"largest_mapping_distance\": " << json_number(route.largest_mapping_distance)
            << ", \"seconds\": " << json_number(route.seconds) << "}";
      out << "},\n"
          << "  \"contraction\": {\"iterations\": " << r.iterations << ", \"volume_ratio\": " << json_number(r.volume_ratio)
          << ", \"converged\": " << (r.converged ? "true" : "false") << ", \"on_proxy\": " << (r.contraction_on_proxy ? "true" : "false")
          << ", \"seconds\": " << json_number(r.contraction_seconds)
          << "},\n  \"skeleton\": {\n    \"nodes\": [";
      for(std::size_t k = 0; k < number_of_nodes; ++k)
      {
        const Point& p = skeleton[k].point;
        out << (k ? ",\n" : "\n") << "      {\"id\": " << k << ", \"position\": [" << json_number(p.x()) << ", "
            << json_number(p.y()) << ", " << json_number(p.z()) << "], \"vertices\": [";
        const auto& vs = r.node_input_vertices[k];
        for(std::size_t j = 0; j < vs.size(); ++j)
          out << (j ? ", " : "") << vs[j];
        out << "], \"radius\": " << json_number(skeleton[k].radius) << "}";
      }
      out << "\n    ],\n    \"edges\": [";
      for(std::size_t j = 0; j < edges.size(); ++j)
        out << (j ? ", " : "") << '[' << edges[j].first << ", " << edges[j].second << ']';
      out << "],\n    \"branches\": [";
      for(std::size_t b = 0; b < branches.size(); ++b)
      {
        out << (b ? ",\n" : "\n") << "      {\"id\": " << b << ", \"nodes\": [";
        for(std::size_t i = 0; i < branches[b].nodes.size(); ++i)
          out << (i ? ", " : "") << branches[b].nodes[i];
        out << "], \"length\": " << json_number(branches[b].length) << ", \"volume\": " << json_number(branches[b].volume)
            << ", \"path_volume\": " << json_number(branches[b].path_volume)
            << ", \"is_cycle\": " << (branches[b].is_cycle ? "true" : "false") << "}";
      }
      out << "\n    ],\n    \"root\": " << root << "\n  },\n";
      std::size_t removed_nodes = 0;
      for(const auto& removed : pruning.removed)
        removed_nodes += removed.nodes.size() - 1;
      out << "  \"pruning\": {\"applied\": " << (o.prune ? "true" : "false")
          << ", \"volume_fraction\": " << json_short_number(o.pruning.volume_fraction) << ", \"max_branches\": "
          << (o.pruning.max_branches == none ? std::string("null") : std::to_string(o.pruning.max_branches))
          << ", \"removed_branches\": " << pruning.removed.size() << ", \"removed_nodes\": " << removed_nodes
          << ", \"total_volume\": " << json_number(pruning.total_volume) << "},\n";
      out << "  \"bone_skeleton\": {\"root\": " << bones.root << ", \"angle_degrees\": " << json_short_number(o.bone_angle)
          << ", \"joints\": [";
      for(std::size_t j = 0; j < bones.joints.size(); ++j)
      {
        const auto& joint = bones.joints[j];
        out << (j ? ",\n" : "\n") << "      {\"id\": " << j << ", \"node\": " << written_of_pruned[joint.node]
            << ", \"position\": [" << json_number(joint.position.x()) << ", " << json_number(joint.position.y()) << ", "
            << json_number(joint.position.z()) << "], \"parent\": "
            << (joint.parent < 0 ? std::string("null") : std::to_string(joint.parent)) << "}";
      }
      out << "\n    ]},\n  \"surgery\": {\"on_proxy\": " << (r.surgery_on_proxy ? "true" : "false")
          << ", \"seconds\": " << json_number(r.surgery_seconds) << "},\n"
          << "  \"refinement\": {\"seconds\": " << json_number(r.refinement_seconds)
          << ", \"merged_spurs\": " << r.statistics.merged_terminal_nodes << ", \"junction_merges\": " << r.statistics.junction_merges
          << ", \"joined_chain_nodes\": " << r.statistics.joined_chain_nodes << ", \"region_slices\": " << r.statistics.region_slices
          << ", \"nodes_moved_inside\": " << r.statistics.nodes_moved_inside
          << ", \"medially_centred\": " << r.statistics.medially_centred_nodes << ", \"centred_terminals\": " << r.statistics.centred_terminal_nodes
          << ", \"merged_branches\": " << r.statistics.merged_branches
          << ", \"merged_branch_nodes\": " << r.statistics.merged_branch_nodes << ", \"edge_splits\": " << r.statistics.edge_splits
          << "},\n"
          << "  \"topology\": {\"tunnels\": " << r.tunnels << ", \"cycles\": " << r.cycles
          << ", \"homotopic\": " << (r.cycles == r.tunnels ? "true" : "false") << "},\n"
          << "  \"structure_seconds\": " << json_number(structure_seconds) << ",\n"
          << "  \"total_seconds\": " << json_number(seconds_since(start)) << "\n}\n";
    });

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
    std::cerr << program << ": " << o.input << ": " << number_of_nodes << " nodes, " << edges.size() << " edges, "
              << r.iterations << " contraction iterations, " << std::fixed << std::setprecision(2)
              << seconds_since(start) << " s\n";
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
    return run(options);
  }
  catch(const Usage_error& e)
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
