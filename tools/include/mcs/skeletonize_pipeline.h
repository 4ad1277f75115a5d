// Copyright (c) 2026 The Mesh_contraction_skeletonization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The whole run behind the command-line tool and the Python module, so that both give the same
// skeleton and the same documents: the input route (make_skeletonizable_mesh.h), the three steps of
// Au et al. 2008, the structure (skeleton_structure.h), the mapping back to the input's vertices,
// and one writer per output format (the JSON document, OBJ, polylines, the correspondence CSV, the
// contracted and the closed mesh as OFF, SVG, SWC, BVH, skinned glTF). Every vertex index written is
// a 0-based position in the input's vertex order.

#ifndef MCS_TOOLS_SKELETONIZE_PIPELINE_H
#define MCS_TOOLS_SKELETONIZE_PIPELINE_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Mesh_contraction_skeletonization.h>
#include <CGAL/Mesh_contraction_skeletonization/make_skeletonizable_mesh.h>
#include <CGAL/Mesh_contraction_skeletonization/skeleton_export.h>
#include <CGAL/Mesh_contraction_skeletonization/skeleton_structure.h>

#include "mcs/read_triangle_mesh.h"
#include "mcs/svg_writer.h"

#include <boost/graph/adjacency_list.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <limits>
#include <map>
#include <ostream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <unistd.h>

namespace mcs_tool {

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;
typedef CGAL::Mesh_contraction_skeletonization<Mesh> Skeletonization;
typedef Skeletonization::Skeleton Skeleton;
typedef CGAL::Triangle_mesh_repair_report Report;
typedef CGAL::Mesh_contraction_skeletonization_options Skeletonization_options;

/// A value the user gave that does not fit this input (the tool: exit status 2).
struct Usage_error
{
  std::string message;
};

/// Everything that decides the skeleton and its structure (the tool's parameters, the Python
/// module's keywords); the defaults are the library's.
struct Pipeline_options
{
  Skeletonization_options skeletonization;
  CGAL::Skeletonizable_mesh_options route;
  bool skip_refinement = false;
  // The pruning level in effect always prunes the skeleton the bones are made of; `prune` also
  // prunes the skeleton that is returned and written.
  bool prune = false;
  CGAL::Skeleton_pruning_level pruning = CGAL::default_skeleton_pruning_level();
  bool root_given = false;
  std::size_t root = 0; // a node of the returned skeleton
  double bone_angle = 20.;
};

inline std::string json_string(const std::string& s)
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
inline std::string json_number(double x)
{
  if(!std::isfinite(x))
    return "null";
  std::ostringstream s;
  s << std::setprecision(17) << x;
  return s.str();
}

// For the parameters, which a person reads: the shortest of 15 to 17 digits that reads back as x
// (0.1, not 0.10000000000000001).
inline std::string json_short_number(double x)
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

// The JSON's "parameters": every option the run used, by the library's names (every field of
// Mesh_contraction_skeletonization_options and of Skeletonizable_mesh_options; a field added there
// belongs here too, check_outputs.py lists them), in the units the command line takes.
inline void write_parameters(std::ostream& out, const Pipeline_options& o)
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

inline double seconds_since(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// One run: its input, the closed mesh it was skeletonized on, the skeleton and its structure.
struct Pipeline_result
{
  // --- the input, as read (set by the caller before run_pipeline())
  std::string input; // the file's path, for the documents; may be empty
  std::vector<Point> points;
  std::vector<std::vector<std::size_t> > polygons;

  // --- the route to a closed mesh
  Mesh mesh;
  Report report;
  CGAL::Input_wrap_report route;

  // --- the three steps
  std::size_t iterations = 0;
  double volume_ratio = 1.;
  bool converged = false;
  bool contraction_on_proxy = false, surgery_on_proxy = false;
  double contraction_seconds = 0., surgery_seconds = 0., refinement_seconds = 0.;
  CGAL::Mesh_contraction_skeletonization_statistics statistics; // the refinement's counts: 0 when skipped
  std::size_t tunnels = 0, cycles = 0;
  std::vector<Point> contracted_points; // per input vertex; a vertex on no face does not move

  // --- the skeleton (pruned when Pipeline_options::prune), its structure, and the mapping
  Skeleton skeleton;
  Skeleton pruned; // at the level in effect: the bones are made of it
  CGAL::Skeleton_pruning_result pruning;
  std::vector<std::size_t> written_of_pruned; // node of `skeleton` for each node of `pruned`
  std::size_t root = 0;                       // a node of `skeleton`
  CGAL::Bone_skeleton<Point> bones;
  std::vector<CGAL::Skeleton_branch> branches; // of `skeleton`
  double structure_seconds = 0.;
  std::vector<std::size_t> node_of_input;                     // per input vertex
  std::vector<std::vector<std::size_t> > node_input_vertices; // per node, input vertex indices
  std::vector<std::pair<std::size_t, std::size_t> > edges;    // sorted, each (smaller, larger)

  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
  double total_seconds = 0.; // until the end of run_pipeline()
};

/// Runs the route, the three steps and the structure on `r.points` and `r.polygons` (no faces: a
/// point cloud), filling the rest of `r`. `progress` is the library's visitor with the tool's
/// stages (Progress_reporter); `warn` receives what the user must hear of even when quiet (no
/// convergence, a skeleton not homotopic to the shape) and `notice` the repairs made.
/// Throws CGAL::Mesh_contraction_skeletonization_error for an input it cannot process and
/// Usage_error for a root that is not a node of this skeleton.
template <class Progress>
void run_pipeline(Pipeline_result& r, const Pipeline_options& o, Progress& progress,
                  const std::function<void(const std::string&)>& warn,
                  const std::function<void(const std::string&)>& notice)
{
  progress.tool_stage("making a closed 2-manifold of the input", 2.);
  r.route = CGAL::make_skeletonizable_mesh(r.points, r.polygons, r.mesh, r.report, r.input, o.route);
  progress.finish();
  for(const std::string& line : r.report.notices)
    notice(line);

  // --- The three steps.
  progress.tool_stage("checking the mesh", 4.);
  Skeletonization skeletonization(r.mesh, o.skeletonization);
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
    std::ostringstream s;
    s << "the contraction did not converge in " << r.iterations << " iterations (volume ratio " << r.volume_ratio
      << "); the skeleton may be poor (try a larger --max-iterations or --contraction-strength)";
    warn(s.str());
  }

  step_start = std::chrono::steady_clock::now();
  skeletonization.connectivity_surgery(r.skeleton, progress);
  r.surgery_seconds = seconds_since(step_start);
  if(!o.skip_refinement)
  {
    step_start = std::chrono::steady_clock::now();
    skeletonization.refine_embedding(r.skeleton, progress);
    r.refinement_seconds = seconds_since(step_start);
  }
  r.statistics = skeletonization.statistics();

  // --- Topology: the surgery can close a tunnel (see the user manual); never let that pass silently.
  r.tunnels = skeletonization.number_of_tunnels();
  r.cycles = CGAL::number_of_independent_cycles(r.skeleton);
  progress.finish();
  if(r.cycles != r.tunnels)
    warn("the skeleton has " + std::to_string(r.cycles) + " independent cycle(s) but the mesh has "
         + std::to_string(r.tunnels)
         + " tunnel(s) (its genus): the skeleton is not homotopic to the shape (known to happen on "
           "CAD parts with holes through thin walls; see the user manual, \"Step 2: Connectivity Surgery\")");

  r.contracted_points.resize(r.points.size());
  for(std::size_t i = 0; i < r.points.size(); ++i)
  {
    const std::size_t m = r.report.input_to_mesh[i];
    r.contracted_points[i] = m == Report::npos ? r.points[i]
                                               : skeletonization.contracted_point(Mesh::Vertex_index(static_cast<Mesh::size_type>(m)));
  }

  // --- The structure (paper, Sections 7 and 8.2): the skeleton pruned at the level in effect, its
  // root and bone skeleton; the returned skeleton is the pruned one with `prune`, else the full one.
  step_start = std::chrono::steady_clock::now();
  const auto path_volumes = CGAL::contraction_path_volumes(r.mesh, skeletonization);
  r.pruned = r.skeleton;
  r.pruning = CGAL::prune_skeleton(r.pruned, o.pruning);
  const std::size_t none = (std::numeric_limits<std::size_t>::max)();
  r.written_of_pruned.assign(boost::num_vertices(r.pruned), none);
  for(std::size_t k = 0; k < r.pruning.new_index.size(); ++k)
    if(r.pruning.new_index[k] != none)
      r.written_of_pruned[r.pruning.new_index[k]] = o.prune ? r.pruning.new_index[k] : k;
  if(o.prune)
    r.skeleton = r.pruned;
  std::size_t pruned_root;
  if(o.root_given)
  {
    const std::size_t n = boost::num_vertices(r.skeleton);
    if(o.root >= n)
      throw Usage_error{"--root " + std::to_string(o.root) + " is not a node: the skeleton has " + std::to_string(n)
                        + " nodes (0 to " + std::to_string(n - 1) + ")"};
    pruned_root = o.prune ? o.root : r.pruning.new_index[o.root];
    if(pruned_root == none)
      throw Usage_error{"--root " + std::to_string(o.root) + " lies on a branch that the pruning level removes, "
                        "so the bone skeleton has no joint there; pick a node that --prune keeps"};
  }
  else
    pruned_root = CGAL::skeleton_root(r.pruned, path_volumes);
  r.root = r.written_of_pruned[pruned_root];
  r.bones = CGAL::bone_skeleton(r.pruned, pruned_root, o.bone_angle);
  r.branches = CGAL::skeleton_branches(r.skeleton, path_volumes);
  r.structure_seconds = seconds_since(step_start);

  // --- Map the skeleton back to the input's vertices (an unreferenced one to the nearest node).
  const std::size_t number_of_nodes = boost::num_vertices(r.skeleton);
  r.node_of_input = CGAL::nodes_of_input_vertices(r.skeleton, r.report, r.points);
  r.node_input_vertices.assign(number_of_nodes, {});
  for(std::size_t i = 0; i < r.points.size(); ++i)
    if(r.node_of_input[i] < number_of_nodes)
      r.node_input_vertices[r.node_of_input[i]].push_back(i);

  r.edges.clear();
  for(auto e : CGAL::make_range(boost::edges(r.skeleton)))
  {
    std::size_t a = boost::source(e, r.skeleton), b = boost::target(e, r.skeleton);
    if(a > b)
      std::swap(a, b);
    r.edges.emplace_back(a, b);
  }
  std::sort(r.edges.begin(), r.edges.end());
  r.total_seconds = seconds_since(r.start);
}

// === Atomic output: every output is written to a temporary file in its folder, then renamed, which
// replaces the target in one step: a reader never sees half a file, and a killed run leaves the
// previous file (a batch's rerun counts an existing output as done).

/// The folder of an output path.
inline std::filesystem::path folder_of(const std::string& path)
{
  const std::filesystem::path target(path);
  return target.has_parent_path() ? target.parent_path() : std::filesystem::path(".");
}

/// The temporary file beside `path` that its write goes to (hidden, named after this process).
inline std::string temporary_path(const std::string& path)
{
  const std::filesystem::path target(path);
  return (folder_of(path) / ("." + target.filename().string() + ".tmp-" + std::to_string(::getpid()))).string();
}

/// Writes what `write` writes into `temporary`, then renames it to `path`; false, and no
/// temporary file left, where either fails.
inline bool write_through_temporary(const std::string& path, const std::string& temporary,
                                    const std::function<void(std::ostream&)>& write)
{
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
    std::remove(temporary.c_str());
  return ok;
}

// === The writers, one per output format.

/// The skeleton as OBJ 'v' and 'l' lines.
inline void write_skeleton_OBJ(std::ostream& out, const Pipeline_result& r)
{
  const std::size_t n = boost::num_vertices(r.skeleton);
  out << std::setprecision(17) << "# skeleton of " << r.input << ": " << n << " nodes, " << r.edges.size() << " edges\n";
  for(std::size_t k = 0; k < n; ++k)
    out << "v " << r.skeleton[k].point.x() << ' ' << r.skeleton[k].point.y() << ' ' << r.skeleton[k].point.z() << '\n';
  for(const auto& e : r.edges)
    out << "l " << e.first + 1 << ' ' << e.second + 1 << '\n';
}

/// One CGAL polyline '2 x1 y1 z1 x2 y2 z2' per edge.
inline void write_skeleton_polylines(std::ostream& out, const Pipeline_result& r)
{
  out << std::setprecision(17);
  for(const auto& e : r.edges)
    out << "2 " << r.skeleton[e.first].point << ' ' << r.skeleton[e.second].point << '\n';
}

/// CSV 'vertex,node'.
inline void write_correspondence_CSV(std::ostream& out, const Pipeline_result& r)
{
  out << "vertex,node\n";
  for(std::size_t i = 0; i < r.node_of_input.size(); ++i)
    out << i << ',' << r.node_of_input[i] << '\n';
}

/// The contracted mesh as OFF, in the input's vertex order with the input's faces.
inline void write_contracted_OFF(std::ostream& out, const Pipeline_result& r)
{
  out << std::setprecision(17) << "OFF\n" << r.points.size() << ' ' << r.polygons.size() << " 0\n";
  for(const Point& p : r.contracted_points)
    out << p << '\n';
  for(const auto& polygon : r.polygons)
  {
    out << polygon.size();
    for(std::size_t v : polygon)
      out << ' ' << v;
    out << '\n';
  }
}

/// The closed mesh the skeleton was computed on, as OFF.
inline void write_closed_mesh_OFF(std::ostream& out, const Pipeline_result& r)
{
  out << std::setprecision(17);
  CGAL::IO::write_OFF(out, r.mesh);
}

/// Front, side and top views of the closed mesh with the skeleton, its branches coloured and its
/// root marked; the bone skeleton too with `bones`.
inline void write_skeleton_SVG(std::ostream& out, const Pipeline_result& r, bool bones)
{
  Svg_scene scene;
  for(Mesh::Vertex_index v : r.mesh.vertices())
    scene.mesh_points.push_back({r.mesh.point(v).x(), r.mesh.point(v).y(), r.mesh.point(v).z()});
  for(Mesh::Face_index f : r.mesh.faces())
  {
    std::array<std::size_t, 3> t;
    std::size_t c = 0;
    for(Mesh::Vertex_index v : vertices_around_face(r.mesh.halfedge(f), r.mesh))
      if(c < 3)
        t[c++] = static_cast<std::size_t>(v);
    scene.triangles.push_back(t);
  }
  const std::size_t n = boost::num_vertices(r.skeleton);
  for(std::size_t k = 0; k < n; ++k)
  {
    scene.node_points.push_back({r.skeleton[k].point.x(), r.skeleton[k].point.y(), r.skeleton[k].point.z()});
    scene.node_radii.push_back(r.skeleton[k].radius);
  }
  scene.edges = r.edges;
  std::map<std::pair<std::size_t, std::size_t>, std::size_t> branch_of_edge;
  for(std::size_t b = 0; b < r.branches.size(); ++b)
    for(std::size_t i = 0; i + 1 < r.branches[b].nodes.size(); ++i)
      branch_of_edge[std::minmax(r.branches[b].nodes[i], r.branches[b].nodes[i + 1])] = b;
  for(const auto& e : r.edges)
    scene.edge_branch.push_back(branch_of_edge[e]);
  scene.root = r.root;
  if(bones)
    for(const auto& joint : r.bones.joints)
    {
      scene.joint_points.push_back({joint.position.x(), joint.position.y(), joint.position.z()});
      scene.joint_parents.push_back(joint.parent);
    }
  scene.title = std::filesystem::path(r.input).filename().string() + ": " + std::to_string(n) + " nodes, "
                + std::to_string(r.edges.size()) + " edges, " + std::to_string(r.branches.size()) + " branches"
                + (bones ? ", " + std::to_string(r.bones.joints.size()) + " joints" : std::string());
  write_svg(out, scene);
}

/// The skeleton as SWC, from its root.
inline void write_SWC(std::ostream& out, const Pipeline_result& r) { CGAL::write_skeleton_SWC(out, r.skeleton, r.root); }

/// The bone skeleton as BVH, in its rest pose.
inline void write_BVH(std::ostream& out, const Pipeline_result& r) { CGAL::write_bone_skeleton_BVH(out, r.bones); }

/// Each input vertex's joint in the bone skeleton: the bone it moves with (none: the largest
/// std::size_t, for a vertex of another component than the root's).
/// `prune`: whether `r.skeleton` is the pruned skeleton (Pipeline_options::prune).
inline std::vector<std::size_t> joints_of_input_vertices(const Pipeline_result& r, bool prune)
{
  std::vector<std::size_t> joint_of_input(r.points.size(), (std::numeric_limits<std::size_t>::max)());
  const std::vector<std::size_t> pruned_node_of_input =
    prune ? r.node_of_input : CGAL::nodes_of_input_vertices(r.pruned, r.report, r.points);
  for(std::size_t i = 0; i < r.points.size(); ++i)
    if(pruned_node_of_input[i] < r.bones.joint_of_node.size())
      joint_of_input[i] = r.bones.joint_of_node[pruned_node_of_input[i]];
  return joint_of_input;
}

/// The input mesh with a skin on the bone skeleton, as binary glTF; a point cloud has no surface
/// to skin, so the wrap it was skeletonized on stands in for it.
/// `prune`: whether `r.skeleton` is the pruned skeleton (Pipeline_options::prune).
inline void write_skinned_glTF(std::ostream& out, const Pipeline_result& r, bool prune)
{
  const std::size_t none = (std::numeric_limits<std::size_t>::max)();
  if(!r.polygons.empty())
  {
    const CGAL::Skinning_weights weights =
      CGAL::skinning_weights(r.points, r.polygons, r.bones, joints_of_input_vertices(r, prune));
    CGAL::write_skinned_mesh_glTF(out, r.points, r.polygons, r.bones, weights);
    return;
  }
  std::vector<Point> wrap_points;
  std::vector<std::vector<std::size_t> > wrap_faces;
  std::vector<std::size_t> index_of(r.mesh.num_vertices(), none); // also right where the mesh has garbage
  for(Mesh::Vertex_index v : r.mesh.vertices())
  {
    index_of[static_cast<std::size_t>(v)] = wrap_points.size();
    wrap_points.push_back(r.mesh.point(v));
  }
  std::vector<std::size_t> joint_of_wrap_vertex(wrap_points.size(), none);
  for(Mesh::Face_index f : r.mesh.faces())
  {
    wrap_faces.emplace_back();
    for(Mesh::Vertex_index v : vertices_around_face(r.mesh.halfedge(f), r.mesh))
      wrap_faces.back().push_back(index_of[static_cast<std::size_t>(v)]);
  }
  for(const auto& vertex_and_joint : CGAL::bone_of_each_vertex(r.pruned, r.bones))
    if(index_of[static_cast<std::size_t>(vertex_and_joint.first)] != none)
      joint_of_wrap_vertex[index_of[static_cast<std::size_t>(vertex_and_joint.first)]] = vertex_and_joint.second;
  const CGAL::Skinning_weights weights = CGAL::skinning_weights(wrap_points, wrap_faces, r.bones, joint_of_wrap_vertex);
  CGAL::write_skinned_mesh_glTF(out, wrap_points, wrap_faces, r.bones, weights);
}

/// The result document (the tool's --json, the Python module's to_json()); the user manual's
/// chapter "The Command-Line Tool" lists its keys.
inline void write_result_JSON(std::ostream& out, const Pipeline_result& r, const Pipeline_options& o)
{
  const std::size_t none = (std::numeric_limits<std::size_t>::max)();
  const std::size_t number_of_nodes = boost::num_vertices(r.skeleton);
  const CGAL::Input_wrap_report& route = r.route;
  out << "{\n";
  write_parameters(out, o);
  out << "  \"input\": {\"path\": " << json_string(r.input) << ", \"vertices\": " << r.report.number_of_input_vertices
      << ", \"faces\": " << r.report.number_of_input_faces << ", \"route\": \""
      << (route.route == CGAL::Input_route::WRAPPED         ? "wrapped"
          : route.route == CGAL::Input_route::SHELLS_UNITED ? "shells_united"
          : route.route == CGAL::Input_route::HOLES_FILLED  ? "holes_filled"
                                                            : "as_given")
      << "\", \"filled_holes\": " << r.report.filled_holes;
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
    const Point& p = r.skeleton[k].point;
    out << (k ? ",\n" : "\n") << "      {\"id\": " << k << ", \"position\": [" << json_number(p.x()) << ", "
        << json_number(p.y()) << ", " << json_number(p.z()) << "], \"vertices\": [";
    const auto& vs = r.node_input_vertices[k];
    for(std::size_t j = 0; j < vs.size(); ++j)
      out << (j ? ", " : "") << vs[j];
    out << "], \"radius\": " << json_number(r.skeleton[k].radius) << "}";
  }
  out << "\n    ],\n    \"edges\": [";
  for(std::size_t j = 0; j < r.edges.size(); ++j)
    out << (j ? ", " : "") << '[' << r.edges[j].first << ", " << r.edges[j].second << ']';
  out << "],\n    \"branches\": [";
  for(std::size_t b = 0; b < r.branches.size(); ++b)
  {
    out << (b ? ",\n" : "\n") << "      {\"id\": " << b << ", \"nodes\": [";
    for(std::size_t i = 0; i < r.branches[b].nodes.size(); ++i)
      out << (i ? ", " : "") << r.branches[b].nodes[i];
    out << "], \"length\": " << json_number(r.branches[b].length) << ", \"volume\": " << json_number(r.branches[b].volume)
        << ", \"path_volume\": " << json_number(r.branches[b].path_volume)
        << ", \"is_cycle\": " << (r.branches[b].is_cycle ? "true" : "false") << "}";
  }
  out << "\n    ],\n    \"root\": " << r.root << "\n  },\n";
  std::size_t removed_nodes = 0;
  for(const auto& removed : r.pruning.removed)
    removed_nodes += removed.nodes.size() - 1;
  out << "  \"pruning\": {\"applied\": " << (o.prune ? "true" : "false")
      << ", \"volume_fraction\": " << json_short_number(o.pruning.volume_fraction) << ", \"max_branches\": "
      << (o.pruning.max_branches == none ? std::string("null") : std::to_string(o.pruning.max_branches))
      << ", \"removed_branches\": " << r.pruning.removed.size() << ", \"removed_nodes\": " << removed_nodes
      << ", \"total_volume\": " << json_number(r.pruning.total_volume) << "},\n";
  out << "  \"bone_skeleton\": {\"root\": " << r.bones.root << ", \"angle_degrees\": " << json_short_number(o.bone_angle)
      << ", \"joints\": [";
  for(std::size_t j = 0; j < r.bones.joints.size(); ++j)
  {
    const auto& joint = r.bones.joints[j];
    out << (j ? ",\n" : "\n") << "      {\"id\": " << j << ", \"node\": " << r.written_of_pruned[joint.node]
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
      << "  \"structure_seconds\": " << json_number(r.structure_seconds) << ",\n"
      << "  \"total_seconds\": " << json_number(seconds_since(r.start)) << "\n}\n";
}

} // namespace mcs_tool

#endif // MCS_TOOLS_SKELETONIZE_PIPELINE_H
