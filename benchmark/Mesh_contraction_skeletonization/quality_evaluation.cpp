// Copyright (c) 2026 The Mesh_contraction_skeletonization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Quality evaluation: runs our mesh-contraction
// pipeline and CGAL's Mean_curvature_flow_skeletonization (defaults) on the same meshes in the same
// process and prints Markdown tables of
//   - time, nodes, terminals, junctions, cycles, components (and the mesh genus to compare with);
//   - the fraction of skeleton samples inside the mesh (nodes plus S points per edge, S = 20 by
//     default; CGAL::Side_of_triangle_mesh, ON_BOUNDARY counts as inside);
//   - centredness: per node k, c_k = d(p_k, surface) / r_k where r_k is the mean distance from p_k to
//     the input positions of the vertices of its region Pi_k and d the distance to the closest point
//     of the surface (AABB tree); c_k = 0 for a node outside the mesh. c_k is in [0, 1] because every
//     vertex lies on the surface (d <= min distance <= mean distance). HIGHER IS BETTER: 1 means the
//     node is as far from the surface as from its own vertices, i.e. at the centre of a round
//     cross-section. The score of a skeleton is the mean over its nodes that have a region;
//     "centredness per vertex" is the mean over the input vertices of their node's c_k, i.e. each node
//     weighted by its region's size: the per-node mean depends on how many nodes a method puts in thin
//     and in thick parts (more nodes in a thick part raise it), the per-vertex mean much less;
//   - robustness: the change of the skeleton under a random rotation, uniform scaling by 1e-3 and 1e3,
//     a random vertex and face order, coordinates rounded to single precision (what an STL or a
//     float PLY file stores: a relative change of at most 6e-8), the rotated mesh with its coordinates
//     written with 6 significant digits (what `%g` and C++ streams write by default: a user who rotates
//     a mesh and saves it gets this; a relative change of at most 5e-6), a translation by 1000
//     bounding-box diagonals (a scan in georeferenced coordinates: its coordinates keep about 1e-13 of
//     the shape's size), the mirror image (x -> -x, the faces reversed so that they face out; what a
//     rigger who mirrors a character gets), and Gaussian noise (standard
//     deviation 0.5 mean edge length) along the vertex normals, on several copies with their own
//     noise (--noise-copies). Change = symmetric Hausdorff distance between the sampled edges of
//     the two skeletons (each sample to the closest point of the other skeleton's segments) after the
//     transformation is undone, divided by the bounding-box diagonal of the input mesh.
// and a summary of issue 4's targets.
//
// Usage: mcs_quality_evaluation [options] mesh.off [mesh.off ...]
//   --no-mcf               do not run CGAL's MCF
//   --no-robustness        skip the transformed runs
//   --no-mcf-robustness    transformed runs for our skeleton only
//   --samples-per-edge S   interior samples per skeleton edge (default 20)
//   --seed N               seed of the rotation, shuffle and noise (default 1)
//   --noise-copies K       noisy copies per mesh (default 3): the first with the noise of seed N (the
//                          noise column), the others with their own; one copy's change depends on
//                          where its noise happened to create or remove a branch, so the table also
//                          gives the mean and the range over the copies, and the target is judged on
//                          the worst copy
//   --csv FILE             also write one CSV row per mesh and method
//   --unrefined            evaluate our skeleton as the surgery leaves it, before the embedding
//                          refinement (to see which step a difference comes from)
//   --proxy-vertex-count N our proxy size (meshes above 2N vertices are contracted on a proxy of N);
//                          0: no proxy, the direct solve on the input mesh
//   --uniform-proxy        a proxy without the thin-part stage (default: thin parts kept finer)
//   --full-resolution-contraction
//                          where the surgery runs on a proxy, the contraction still runs on the
//                          input mesh (the direct solve with the proxy's surgery: the
//                          comparison of the fast contraction with the direct one)
//   --perturb S            evaluate each mesh with Gaussian noise of S mean edge lengths along its
//                          vertex normals (seed N + 100) instead of the mesh itself: copies of a
//                          mesh under invisible noise (S = 0.02) tell how much a figure varies by
//                          chance, the yardstick of "the same figures within noise"
//   --skeleton-dir DIR     write every skeleton compared (ours and MCF, input and transformed runs,
//                          the latter mapped back to the input's frame) as an OBJ polyline file
//                          DIR/MESH_METHOD[_TRANSFORMATION].obj, to look at where two differ
// Exit status: 0 when every mesh was read and our pipeline ran on it, 1 otherwise, 2 on bad usage.
// Targets that are missed are reported, not turned into a failure: this is a measurement.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Mesh_contraction_skeletonization.h>
#include <CGAL/Mean_curvature_flow_skeletonization.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <boost/graph/adjacency_list.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <numeric>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;
typedef boost::graph_traits<Mesh>::vertex_descriptor vertex_descriptor;
typedef CGAL::Mesh_contraction_skeletonization<Mesh> Mcs;
typedef CGAL::Mean_curvature_flow_skeletonization<Mesh> Mcf;
typedef CGAL::Side_of_triangle_mesh<Mesh, K> Side_of_mesh;
typedef Side_of_mesh::AABB_tree Tree;

typedef std::array<double, 3> Vec3;

Vec3 operator-(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec3 operator+(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
Vec3 operator*(double s, const Vec3& a) { return {s * a[0], s * a[1], s * a[2]}; }
double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }
Vec3 to_vec(const Point& p) { return {p.x(), p.y(), p.z()}; }
Point to_point(const Vec3& v) { return Point(v[0], v[1], v[2]); }

// === A skeleton reduced to what the metrics need, for both methods.
struct Graph
{
  std::vector<Vec3> nodes;
  std::vector<std::pair<std::size_t, std::size_t> > edges;
  std::vector<std::vector<std::size_t> > regions; // input vertex indices per node
};

// Both skeleton types are boost::adjacency_list with `point` and `vertices` node members.
template <class Skeleton>
Graph to_graph(const Skeleton& skeleton)
{
  Graph g;
  for(auto v : CGAL::make_range(vertices(skeleton)))
  {
    g.nodes.push_back(to_vec(skeleton[v].point));
    std::vector<std::size_t> region;
    for(vertex_descriptor mv : skeleton[v].vertices)
      region.push_back(static_cast<std::size_t>(mv.idx()));
    g.regions.push_back(std::move(region));
  }
  for(auto e : CGAL::make_range(edges(skeleton)))
    g.edges.emplace_back(static_cast<std::size_t>(source(e, skeleton)), static_cast<std::size_t>(target(e, skeleton)));
  return g;
}

std::size_t find_root(std::vector<std::size_t>& parent, std::size_t i)
{
  while(parent[i] != i)
    i = parent[i] = parent[parent[i]];
  return i;
}

struct Topology
{
  std::size_t nodes = 0, edges = 0, terminals = 0, junctions = 0, components = 0, cycles = 0;
};

Topology topology(const Graph& g)
{
  Topology t;
  t.nodes = g.nodes.size();
  t.edges = g.edges.size();
  std::vector<std::size_t> degree(t.nodes, 0), parent(t.nodes);
  std::iota(parent.begin(), parent.end(), std::size_t(0));
  for(const auto& e : g.edges)
  {
    ++degree[e.first];
    ++degree[e.second];
    parent[find_root(parent, e.first)] = find_root(parent, e.second);
  }
  for(std::size_t i = 0; i < t.nodes; ++i)
  {
    t.terminals += degree[i] == 1;
    t.junctions += degree[i] >= 3;
    t.components += find_root(parent, i) == i;
  }
  // First Betti number of a graph: E - V + C (independent cycles).
  t.cycles = t.edges + t.components - t.nodes;
  return t;
}

// Nodes, then `per_edge` interior points of every edge at parameters k / (per_edge + 1).
std::vector<Vec3> sample(const Graph& g, std::size_t per_edge)
{
  std::vector<Vec3> samples = g.nodes;
  for(const auto& e : g.edges)
  {
    const Vec3& a = g.nodes[e.first];
    const Vec3& b = g.nodes[e.second];
    for(std::size_t k = 1; k <= per_edge; ++k)
    {
      const double t = double(k) / double(per_edge + 1);
      samples.push_back(a + t * (b - a));
    }
  }
  return samples;
}

double point_segment_distance(const Vec3& p, const Vec3& a, const Vec3& b)
{
  const Vec3 ab = b - a;
  const double l2 = dot(ab, ab);
  const double t = l2 > 0. ? std::clamp(dot(p - a, ab) / l2, 0., 1.) : 0.;
  return norm(p - (a + t * ab));
}

// Distances from the samples of `from` to the closest point of the segments of `to` (an isolated
// node of `to` counts as a degenerate segment, so skeletons without edges are compared too).
std::vector<double> sample_distances(const Graph& from, const Graph& to, std::size_t per_edge)
{
  std::vector<std::pair<Vec3, Vec3> > segments;
  std::vector<bool> has_edge(to.nodes.size(), false);
  for(const auto& e : to.edges)
  {
    segments.emplace_back(to.nodes[e.first], to.nodes[e.second]);
    has_edge[e.first] = has_edge[e.second] = true;
  }
  for(std::size_t i = 0; i < to.nodes.size(); ++i)
    if(!has_edge[i])
      segments.emplace_back(to.nodes[i], to.nodes[i]);
  std::vector<double> result;
  for(const Vec3& p : sample(from, per_edge))
  {
    double best = std::numeric_limits<double>::infinity();
    for(const auto& s : segments)
      best = std::min(best, point_segment_distance(p, s.first, s.second));
    result.push_back(best);
  }
  return result;
}

// Change between two skeletons: the symmetric Hausdorff distance (the measure of the targets) and,
// to tell a local difference (one branch more or less) from a global drift, the mean of the sample
// distances in both directions. `nodes` is the transformed skeleton's node count.
struct Change
{
  double hausdorff = std::numeric_limits<double>::infinity();
  double mean = std::numeric_limits<double>::infinity();
  std::size_t nodes = 0;
  bool ok = false;
  std::string error; // why the transformed run failed
};

Change compare(const Graph& reference, const Graph& other, std::size_t per_edge, double diagonal)
{
  Change c;
  std::vector<double> d = sample_distances(reference, other, per_edge);
  const std::vector<double> back = sample_distances(other, reference, per_edge);
  d.insert(d.end(), back.begin(), back.end());
  c.nodes = other.nodes.size();
  if(d.empty())
    return c;
  c.hausdorff = *std::max_element(d.begin(), d.end()) / diagonal;
  c.mean = std::accumulate(d.begin(), d.end(), 0.) / double(d.size()) / diagonal;
  c.ok = true;
  return c;
}

// === Quality of a skeleton of `mesh` (inside fraction and centredness, see the file comment).
struct Quality
{
  double inside_fraction = 0.;
  double centredness = 0.;
  double vertex_centredness = 0.; // the mean of c_k over the input vertices (each counts its node's c_k)
  std::size_t nodes_without_region = 0;
};

Quality quality(const Graph& g, const Mesh& mesh, const Tree& tree, std::size_t per_edge)
{
  Quality q;
  Side_of_mesh side(tree);
  const std::vector<Vec3> samples = sample(g, per_edge);
  std::size_t inside = 0;
  for(const Vec3& s : samples)
    inside += side(to_point(s)) != CGAL::ON_UNBOUNDED_SIDE;
  q.inside_fraction = samples.empty() ? 0. : double(inside) / double(samples.size());

  double sum = 0., vertex_sum = 0.;
  std::size_t counted = 0, vertices_counted = 0;
  for(std::size_t k = 0; k < g.nodes.size(); ++k)
  {
    if(g.regions[k].empty())
    {
      ++q.nodes_without_region;
      continue;
    }
    double mean_distance = 0.;
    for(std::size_t v : g.regions[k])
      mean_distance += norm(to_vec(mesh.point(vertex_descriptor(static_cast<Mesh::size_type>(v)))) - g.nodes[k]);
    mean_distance /= double(g.regions[k].size());
    const Point p = to_point(g.nodes[k]);
    double c = 0.;
    if(mean_distance > 0. && side(p) != CGAL::ON_UNBOUNDED_SIDE)
      c = std::min(1., std::sqrt(tree.squared_distance(p)) / mean_distance);
    sum += c;
    ++counted;
    vertex_sum += c * double(g.regions[k].size());
    vertices_counted += g.regions[k].size();
  }
  q.centredness = counted == 0 ? 0. : sum / double(counted);
  q.vertex_centredness = vertices_counted == 0 ? 0. : vertex_sum / double(vertices_counted);
  return q;
}

// === The two methods, each returning the skeleton in the input mesh's frame.
struct Run
{
  bool ok = false;
  std::string error;
  double seconds = 0.;
  std::size_t iterations = 0;
  bool converged = false;
  Graph graph;
};

double seconds_since(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

Run run_ours(const Mesh& mesh, bool unrefined, std::size_t proxy_vertex_count, bool uniform_proxy, bool full_resolution_contraction)
{
  Run r;
  try
  {
    const auto start = std::chrono::steady_clock::now();
    Mcs::Options options;
    if(proxy_vertex_count != std::size_t(-1))
      options.proxy_vertex_count = proxy_vertex_count;
    options.proxy_adapts_to_thickness = !uniform_proxy;
    options.contract_at_full_resolution = full_resolution_contraction;
    Mcs skeletonization(mesh, options);
    Mcs::Skeleton skeleton;
    skeletonization(skeleton);
    r.seconds = seconds_since(start);
    if(unrefined)
      skeletonization.unrefined_skeleton(skeleton);
    r.iterations = skeletonization.iterations();
    r.converged = skeletonization.is_converged();
    r.graph = to_graph(skeleton);
    r.ok = true;
  }
  catch(const std::exception& e)
  {
    r.error = e.what();
  }
  return r;
}

Run run_mcf(const Mesh& mesh)
{
  Run r;
  try
  {
    const auto start = std::chrono::steady_clock::now();
    Mcf skeletonization(mesh);
    skeletonization.contract_until_convergence();
    Mcf::Skeleton skeleton;
    skeletonization.convert_to_skeleton(skeleton);
    r.seconds = seconds_since(start);
    r.converged = true;
    r.graph = to_graph(skeleton);
    r.ok = true;
  }
  catch(const std::exception& e)
  {
    r.error = e.what();
  }
  return r;
}

// === Transformations of the input and their inverses on a skeleton.
struct Rotation
{
  std::array<Vec3, 3> rows;
  Vec3 apply(const Vec3& p) const { return {dot(rows[0], p), dot(rows[1], p), dot(rows[2], p)}; }
  Vec3 apply_inverse(const Vec3& p) const // R^T p
  {
    return {rows[0][0] * p[0] + rows[1][0] * p[1] + rows[2][0] * p[2],
            rows[0][1] * p[0] + rows[1][1] * p[1] + rows[2][1] * p[2],
            rows[0][2] * p[0] + rows[1][2] * p[1] + rows[2][2] * p[2]};
  }
};

// Uniformly distributed rotation: a normalised quaternion of four standard normal numbers.
Rotation random_rotation(std::mt19937& rng)
{
  std::normal_distribution<double> normal(0., 1.);
  double w = normal(rng), x = normal(rng), y = normal(rng), z = normal(rng);
  const double n = std::sqrt(w * w + x * x + y * y + z * z);
  w /= n; x /= n; y /= n; z /= n;
  Rotation r;
  r.rows[0] = {1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)};
  r.rows[1] = {2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)};
  r.rows[2] = {2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)};
  return r;
}

template <class F>
Mesh map_points(const Mesh& mesh, F f)
{
  Mesh result = mesh;
  for(vertex_descriptor v : vertices(result))
    result.point(v) = to_point(f(to_vec(result.point(v))));
  return result;
}

template <class F>
Graph map_nodes(Graph g, F f)
{
  for(Vec3& p : g.nodes)
    p = f(p);
  return g;
}

// Same surface, vertices and faces stored in a random order, each face starting at a random corner
// (the cyclic order, hence the orientation, is kept).
Mesh shuffled(const Mesh& mesh, std::mt19937& rng)
{
  std::vector<vertex_descriptor> old_vertices(vertices(mesh).begin(), vertices(mesh).end());
  std::shuffle(old_vertices.begin(), old_vertices.end(), rng);
  Mesh result;
  std::vector<vertex_descriptor> new_of_old(num_vertices(mesh));
  for(vertex_descriptor v : old_vertices)
    new_of_old[v.idx()] = result.add_vertex(mesh.point(v));
  std::vector<Mesh::Face_index> old_faces(faces(mesh).begin(), faces(mesh).end());
  std::shuffle(old_faces.begin(), old_faces.end(), rng);
  std::uniform_int_distribution<int> corner(0, 2);
  for(Mesh::Face_index f : old_faces)
  {
    std::vector<vertex_descriptor> corners;
    for(vertex_descriptor v : CGAL::vertices_around_face(halfedge(f, mesh), mesh))
      corners.push_back(new_of_old[v.idx()]);
    std::rotate(corners.begin(), corners.begin() + corner(rng) % corners.size(), corners.end());
    result.add_face(corners);
  }
  return result;
}

double mean_edge_length(const Mesh& mesh)
{
  double sum = 0.;
  for(auto e : edges(mesh))
    sum += std::sqrt(CGAL::squared_distance(mesh.point(source(e, mesh)), mesh.point(target(e, mesh))));
  return num_edges(mesh) == 0 ? 0. : sum / double(num_edges(mesh));
}

Mesh noisy(const Mesh& mesh, double sigma, std::mt19937& rng)
{
  std::vector<Vec3> normals;
  for(vertex_descriptor v : vertices(mesh))
    normals.push_back(to_vec(Point(CGAL::ORIGIN) + CGAL::Polygon_mesh_processing::compute_vertex_normal(v, mesh)));
  std::normal_distribution<double> normal(0., sigma);
  Mesh result = mesh;
  for(vertex_descriptor v : vertices(result))
    result.point(v) = to_point(to_vec(result.point(v)) + normal(rng) * normals[v.idx()]);
  return result;
}

// === Per-mesh results.
struct Method_result
{
  Run run;
  Topology topo;
  Quality qual;
  // Changes in units of the bounding-box diagonal; empty when not measured.
  std::optional<Change> rotation, scale_small, scale_large, order, float_rounding, rotation_6_digits, far_translation, mirror, noise;
  std::vector<Change> noise_copies; // noise first, then the other copies (--noise-copies)
};

// Hausdorff distances of the noisy copies: mean, smallest and largest (infinite if a run failed).
struct Copies_summary
{
  double mean = 0., smallest = 0., largest = 0., mean_sample_distance = 0.;
};

Copies_summary summarize(const std::vector<Change>& copies)
{
  Copies_summary s;
  if(copies.empty())
    return s;
  s.smallest = std::numeric_limits<double>::infinity();
  for(const Change& c : copies)
  {
    s.mean += c.hausdorff;
    s.mean_sample_distance += c.mean;
    s.smallest = std::min(s.smallest, c.hausdorff);
    s.largest = std::max(s.largest, c.hausdorff);
  }
  s.mean /= static_cast<double>(copies.size());
  s.mean_sample_distance /= static_cast<double>(copies.size());
  return s;
}

struct Mesh_result
{
  std::string name;
  std::string error; // the mesh could not be used at all
  std::size_t vertices = 0, faces = 0, mesh_components = 0;
  long genus = 0;
  double diagonal = 0.;
  Method_result ours, mcf;
  bool mcf_run = false;
};

std::string base_name(const std::string& path)
{
  std::string name = path.substr(path.find_last_of("/\\") + 1);
  const std::size_t dot = name.find_last_of('.');
  return dot == std::string::npos ? name : name.substr(0, dot);
}

std::string fixed(double v, int digits)
{
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << v;
  return s.str();
}

std::string percent(double v, int digits = 3)
{
  return std::isfinite(v) ? fixed(100. * v, digits) : std::string("inf");
}

// "Hausdorff (mean)" in % of the diagonal, plus the node count when it differs from the reference's.
std::string change_cell(const std::optional<Change>& c, std::size_t reference_nodes)
{
  if(!c)
    return "-";
  if(!c->ok)
    return "failed";
  std::string cell = percent(c->hausdorff) + " (" + percent(c->mean) + ")";
  if(c->nodes != reference_nodes)
    cell += " n=" + std::to_string(c->nodes);
  return cell;
}

// The noisy copies' Hausdorff distances: "mean (smallest-largest)" in % of the diagonal.
std::string copies_cell(const std::vector<Change>& copies)
{
  if(copies.empty())
    return "-";
  const Copies_summary s = summarize(copies);
  return percent(s.mean) + " (" + percent(s.smallest) + "-" + percent(s.largest) + ")";
}

struct Options
{
  bool mcf = true, robustness = true, mcf_robustness = true, unrefined = false, uniform_proxy = false,
       full_resolution_contraction = false;
  std::size_t per_edge = 20;
  std::size_t noise_copies = 3;
  double perturb = 0.; // > 0: noise of that many mean edge lengths on the input before everything
  std::size_t proxy_vertex_count = std::size_t(-1); // the package's default; 0: no proxy
  unsigned seed = 1;
  std::string csv;
  std::string skeleton_dir; // empty: write no skeletons
  std::vector<std::string> meshes;
};

// OBJ polylines: a vertex per node, a line per edge (1-based), a comment per node with its region size.
void write_obj(const Graph& g, const std::string& path)
{
  std::ofstream out(path);
  out << std::setprecision(17);
  for(std::size_t k = 0; k < g.nodes.size(); ++k)
    out << "v " << g.nodes[k][0] << ' ' << g.nodes[k][1] << ' ' << g.nodes[k][2] << "  # region "
        << (k < g.regions.size() ? g.regions[k].size() : 0) << '\n';
  for(const auto& e : g.edges)
    out << "l " << e.first + 1 << ' ' << e.second + 1 << '\n';
  if(!out)
    std::cerr << "cannot write " << path << std::endl;
}

void write_skeleton(const Options& options, const std::string& stem, const Graph& g)
{
  if(!options.skeleton_dir.empty())
    write_obj(g, options.skeleton_dir + "/" + stem + ".obj");
}

template <class Runner>
void measure_robustness(const Mesh& mesh, const Graph& reference, double diagonal, const Options& options,
                        const std::string& stem, Runner runner, Method_result& out)
{
  // Each transformation gets its own generator so that adding or skipping one changes no other.
  const auto change = [&](const char* name, const Run& r, auto undo) -> std::optional<Change> {
    if(!r.ok)
    {
      Change failed; // infinitely changed
      failed.error = r.error;
      return failed;
    }
    const Graph back = map_nodes(r.graph, undo);
    write_skeleton(options, stem + "_" + std::string(name), back);
    return compare(reference, back, options.per_edge, diagonal);
  };
  std::mt19937 rotation_rng(options.seed);
  const Rotation rotation = random_rotation(rotation_rng);
  out.rotation = change("rotation", runner(map_points(mesh, [&](const Vec3& p) { return rotation.apply(p); })),
                        [&](const Vec3& p) { return rotation.apply_inverse(p); });
  for(double s : {1e-3, 1e3})
  {
    const std::optional<Change> c = change(s < 1. ? "scale_1e-3" : "scale_1e3",
                                           runner(map_points(mesh, [s](const Vec3& p) { return s * p; })),
                                           [s](const Vec3& p) { return (1. / s) * p; });
    (s < 1. ? out.scale_small : out.scale_large) = c;
  }
  std::mt19937 shuffle_rng(options.seed + 1);
  out.order = change("order", runner(shuffled(mesh, shuffle_rng)), [](const Vec3& p) { return p; });
  out.float_rounding = change("float", runner(map_points(mesh, [](const Vec3& p) {
                                return Vec3{double(float(p[0])), double(float(p[1])), double(float(p[2]))};
                              })),
                              [](const Vec3& p) { return p; });
  // the same rotation, then each coordinate as `%.6g` writes it (a text file's round trip)
  const auto six_digits = [](double x) {
    char text[32];
    std::snprintf(text, sizeof text, "%.6g", x);
    return std::strtod(text, nullptr);
  };
  out.rotation_6_digits = change("rotation_6_digits", runner(map_points(mesh, [&](const Vec3& p) {
                                   const Vec3 q = rotation.apply(p);
                                   return Vec3{six_digits(q[0]), six_digits(q[1]), six_digits(q[2])};
                                 })),
                                 [&](const Vec3& p) { return rotation.apply_inverse(p); });
  // 1000 diagonals away, along a fixed unit vector (0.6, -0.48, 0.64): a scan in georeferenced
  // coordinates, whose doubles keep about 1e-13 of the shape's size
  const Vec3 far{600. * diagonal, -480. * diagonal, 640. * diagonal};
  out.far_translation = change("translation", runner(map_points(mesh, [&](const Vec3& p) {
                                 return Vec3{p[0] + far[0], p[1] + far[1], p[2] + far[2]};
                               })),
                               [&](const Vec3& p) { return Vec3{p[0] - far[0], p[1] - far[1], p[2] - far[2]}; });
  // the mirror image in the plane x = 0, its faces reversed so that they still face out
  const auto mirror_x = [](const Vec3& p) { return Vec3{-p[0], p[1], p[2]}; };
  Mesh mirrored = map_points(mesh, mirror_x);
  CGAL::Polygon_mesh_processing::reverse_face_orientations(mirrored);
  out.mirror = change("mirror", runner(mirrored), mirror_x);
  std::mt19937 noise_rng(options.seed + 2);
  const double noise_sigma = 0.5 * mean_edge_length(mesh);
  out.noise = change("noise", runner(noisy(mesh, noise_sigma, noise_rng)), [](const Vec3& p) { return p; });
  out.noise_copies.assign(1, *out.noise);
  for(std::size_t c = 1; c < options.noise_copies; ++c)
  {
    std::mt19937 copy_rng(options.seed + 2 + 1000 * static_cast<unsigned>(c));
    const std::string name = "noise_" + std::to_string(c + 1);
    out.noise_copies.push_back(*change(name.c_str(), runner(noisy(mesh, noise_sigma, copy_rng)), [](const Vec3& p) { return p; }));
  }
}

Mesh_result evaluate(const std::string& path, const Options& options)
{
  Mesh_result result;
  result.name = base_name(path);
  Mesh mesh;
  if(!CGAL::IO::read_polygon_mesh(path, mesh) || is_empty(mesh))
  {
    result.error = "cannot read " + path;
    return result;
  }
  if(!CGAL::is_triangle_mesh(mesh))
    CGAL::Polygon_mesh_processing::triangulate_faces(mesh);
  if(!CGAL::is_closed(mesh))
  {
    result.error = path + " is not closed";
    return result;
  }
  if(options.perturb > 0.)
  {
    std::mt19937 perturb_rng(options.seed + 100);
    mesh = noisy(mesh, options.perturb * mean_edge_length(mesh), perturb_rng);
  }
  result.vertices = num_vertices(mesh);
  result.faces = num_faces(mesh);
  {
    auto fcc = mesh.add_property_map<Mesh::Face_index, std::size_t>("f:cc").first;
    result.mesh_components = CGAL::Polygon_mesh_processing::connected_components(mesh, fcc);
    mesh.remove_property_map(fcc);
  }
  // Closed orientable surfaces: V - E + F = 2 (C - g).
  const long euler = long(num_vertices(mesh)) - long(num_edges(mesh)) + long(num_faces(mesh));
  result.genus = (2 * long(result.mesh_components) - euler) / 2;
  const CGAL::Bbox_3 box = CGAL::Polygon_mesh_processing::bbox(mesh);
  result.diagonal = std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin())
                              + CGAL::square(box.zmax() - box.zmin()));
  Tree tree(faces(mesh).first, faces(mesh).second, mesh);
  tree.accelerate_distance_queries();

  std::cerr << result.name << " (" << result.vertices << " vertices): ours" << std::flush;
  const auto ours = [&options](const Mesh& m) { return run_ours(m, options.unrefined, options.proxy_vertex_count, options.uniform_proxy,
                                                                   options.full_resolution_contraction); };
  result.ours.run = ours(mesh);
  if(!result.ours.run.ok)
  {
    std::cerr << " (failed: " << result.ours.run.error << ")" << std::flush;
  }
  else
  {
    result.ours.topo = topology(result.ours.run.graph);
    result.ours.qual = quality(result.ours.run.graph, mesh, tree, options.per_edge);
    write_skeleton(options, result.name + "_ours", result.ours.run.graph);
    if(options.robustness)
    {
      std::cerr << ", ours transformed" << std::flush;
      measure_robustness(mesh, result.ours.run.graph, result.diagonal, options, result.name + "_ours", ours, result.ours);
    }
  }

  // CGAL's MCF requires exactly one connected component (its documented precondition).
  if(options.mcf && result.mesh_components == 1)
  {
    result.mcf_run = true;
    std::cerr << ", MCF" << std::flush;
    result.mcf.run = run_mcf(mesh);
    if(result.mcf.run.ok)
    {
      result.mcf.topo = topology(result.mcf.run.graph);
      result.mcf.qual = quality(result.mcf.run.graph, mesh, tree, options.per_edge);
      write_skeleton(options, result.name + "_mcf", result.mcf.run.graph);
      if(options.robustness && options.mcf_robustness)
      {
        std::cerr << ", MCF transformed" << std::flush;
        measure_robustness(mesh, result.mcf.run.graph, result.diagonal, options, result.name + "_mcf", run_mcf, result.mcf);
      }
    }
  }
  std::cerr << std::endl;
  return result;
}

// === Reports.
void print_tables(const std::vector<Mesh_result>& results, const Options& options, std::ostream& out)
{
  out << "### Skeletons" << (options.unrefined ? " (ours: unrefined, as the surgery leaves it)" : "") << "\n\n"
      << "| mesh | vertices | genus | method | time (s) | iterations | nodes | terminals | junctions | cycles "
         "| components | samples inside (%) | centredness | centredness per vertex |\n"
      << "|---|---:|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for(const Mesh_result& r : results)
  {
    if(!r.error.empty())
    {
      out << "| " << r.name << " | - | - | - | " << r.error << " | | | | | | | | | |\n";
      continue;
    }
    const auto row = [&](const char* method, const Method_result& m) {
      out << "| " << r.name << " | " << r.vertices << " | " << r.genus << " | " << method << " | ";
      if(!m.run.ok)
      {
        out << "failed: " << m.run.error << " | | | | | | | | | |\n";
        return;
      }
      out << fixed(m.run.seconds, 2) << " | " << (method[0] == 'o' ? std::to_string(m.run.iterations) + (m.run.converged ? "" : " (not converged)") : "-")
          << " | " << m.topo.nodes << " | " << m.topo.terminals << " | " << m.topo.junctions << " | "
          << m.topo.cycles << " | " << m.topo.components << " | " << fixed(100. * m.qual.inside_fraction, 2)
          << " | " << fixed(m.qual.centredness, 3) << " | " << fixed(m.qual.vertex_centredness, 3) << " |\n";
    };
    row("ours", r.ours);
    if(r.mcf_run)
      row("MCF", r.mcf);
    else if(options.mcf)
      out << "| " << r.name << " | " << r.vertices << " | " << r.genus << " | MCF | not run: "
          << r.mesh_components << " components (MCF needs one) | | | | | | | | | |\n";
  }

  if(options.robustness)
  {
    out << "\n### Robustness: skeleton change in % of the bounding-box diagonal\n\n"
        << "Each cell: symmetric Hausdorff distance (mean sample distance in parentheses); n = the transformed "
           "run's node count where it differs.\n\n"
        << "| mesh | method | rotation | scale x1e-3 | scale x1e3 | vertex order | float coordinates | rotation, 6 digits "
           "| translation by 1000 diagonals | mirror image | noise 0.5 edge | noise, " << options.noise_copies << " copies: mean (smallest-largest) |\n"
        << "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    for(const Mesh_result& r : results)
    {
      if(!r.error.empty())
        continue;
      const auto row = [&](const char* method, const Method_result& m) {
        if(!m.rotation)
          return;
        const std::size_t n = m.topo.nodes;
        out << "| " << r.name << " | " << method << " | " << change_cell(m.rotation, n) << " | "
            << change_cell(m.scale_small, n) << " | " << change_cell(m.scale_large, n) << " | "
            << change_cell(m.order, n) << " | " << change_cell(m.float_rounding, n) << " | "
            << change_cell(m.rotation_6_digits, n) << " | " << change_cell(m.far_translation, n) << " | "
            << change_cell(m.mirror, n) << " | "
            << change_cell(m.noise, n) << " | " << copies_cell(m.noise_copies)
            << " |\n";
      };
      row("ours", r.ours);
      if(r.mcf_run)
        row("MCF", r.mcf);
    }
    std::string failures;
    for(const Mesh_result& r : results)
      for(const auto& method : {std::make_pair("ours", &r.ours), std::make_pair("MCF", &r.mcf)})
      {
        for(const auto& t : {std::make_pair("rotation", &method.second->rotation),
                             std::make_pair("scale x1e-3", &method.second->scale_small),
                             std::make_pair("scale x1e3", &method.second->scale_large),
                             std::make_pair("vertex order", &method.second->order),
                             std::make_pair("float coordinates", &method.second->float_rounding),
                             std::make_pair("rotation, 6 digits", &method.second->rotation_6_digits),
                             std::make_pair("translation by 1000 diagonals", &method.second->far_translation),
                             std::make_pair("mirror image", &method.second->mirror),
                             std::make_pair("noise", &method.second->noise)})
          if(*t.second && !(*t.second)->ok)
            failures += std::string("- ") + r.name + ", " + method.first + ", " + t.first + ": " + (*t.second)->error + "\n";
        for(std::size_t c = 1; c < method.second->noise_copies.size(); ++c) // copy 1 is "noise" above
          if(!method.second->noise_copies[c].ok)
            failures += std::string("- ") + r.name + ", " + method.first + ", noise copy " + std::to_string(c + 1) + ": "
                      + method.second->noise_copies[c].error + "\n";
      }
    if(!failures.empty())
      out << "\nFailed transformed runs:\n\n" << failures;
  }

  // === Issue 4's targets.
  double inside_sum = 0., centred_ours = 0., centred_mcf = 0.;
  std::size_t counted = 0, counted_pairs = 0;
  double worst_inside = 1.;
  std::string worst_inside_mesh, below_95, centred_worse;
  double noise_mean_sum = 0.;
  std::size_t noise_meshes = 0;
  std::string failed_runs;
  // one change against its target, over the meshes: the largest finite one, the failed runs, the
  // meshes that miss it
  struct Tally
  {
    double largest = 0.;
    std::size_t failed = 0;
    std::string missing;
    void add(const std::string& mesh, double change, double target)
    {
      if(std::isfinite(change))
        largest = std::max(largest, change);
      else
        ++failed;
      if(!(change < target))
        missing += " " + mesh + (std::isfinite(change) ? " (" + percent(change) + "%)" : std::string(" (run failed)"));
    }
  };
  Tally rigid, noise;
  // the exact transformations that are not in the issue, each against the same 0.5%
  struct Extra_target
  {
    const char* label;
    std::optional<Change> Method_result::*change;
    Tally tally;
  };
  std::vector<Extra_target> extra_targets{
    {"the same rotation written with 6 digits, change < 0.5% (not in the issue: what a saved copy gives)",
     &Method_result::rotation_6_digits, {}},
    {"translation by 1000 diagonals, change < 0.5% (not in the issue: a scan in georeferenced coordinates)",
     &Method_result::far_translation, {}},
    {"mirror image, change < 0.5% (not in the issue: a mirrored character)", &Method_result::mirror, {}}};
  for(const Mesh_result& r : results)
  {
    if(!r.error.empty())
      continue;
    if(!r.ours.run.ok)
    {
      failed_runs += " " + r.name;
      continue;
    }
    ++counted;
    const double in = r.ours.qual.inside_fraction;
    inside_sum += in;
    if(in < worst_inside || worst_inside_mesh.empty())
    {
      worst_inside = in;
      worst_inside_mesh = r.name;
    }
    if(in < 0.95)
      below_95 += " " + r.name + " (" + fixed(100. * in, 2) + "%)";
    if(r.mcf_run && r.mcf.run.ok)
    {
      ++counted_pairs;
      centred_ours += r.ours.qual.centredness;
      centred_mcf += r.mcf.qual.centredness;
      if(r.ours.qual.centredness < r.mcf.qual.centredness)
        centred_worse += " " + r.name;
    }
    if(r.ours.rotation)
    {
      rigid.add(r.name, std::max({r.ours.rotation->hausdorff, r.ours.scale_small->hausdorff, r.ours.scale_large->hausdorff,
                                  r.ours.order->hausdorff}),
                0.005);
      const Copies_summary copies = summarize(r.ours.noise_copies);
      noise.add(r.name, copies.largest, 0.02);
      noise_mean_sum += copies.mean;
      ++noise_meshes;
      for(Extra_target& t : extra_targets)
        t.tally.add(r.name, (r.ours.*t.change)->hausdorff, 0.005);
    }
  }
  const auto verdict = [](bool ok) { return ok ? "met" : "**MISSED**"; };
  const auto none = [](const std::string& s) { return s.empty() ? std::string("none") : s.substr(1); };
  out << "\n### Targets (issue 4), our skeleton\n\n| target | measured | status | meshes that miss it |\n|---|---|---|---|\n";
  if(counted > 0)
  {
    const double mean_inside = inside_sum / double(counted);
    out << "| samples inside, mean over meshes >= 99% | " << fixed(100. * mean_inside, 2) << "% | "
        << verdict(mean_inside >= 0.99) << " | |\n";
    out << "| samples inside, every mesh >= 95% | worst " << fixed(100. * worst_inside, 2) << "% (" << worst_inside_mesh
        << ") | " << verdict(below_95.empty()) << " | " << none(below_95) << " |\n";
  }
  if(counted_pairs > 0)
  {
    out << "| centredness, mean >= CGAL MCF's mean (same meshes) | ours " << fixed(centred_ours / double(counted_pairs), 3)
        << ", MCF " << fixed(centred_mcf / double(counted_pairs), 3) << " | "
        << verdict(centred_ours >= centred_mcf) << " | lower than MCF on: " << none(centred_worse) << " |\n";
  }
  if(options.robustness && counted > 0)
  {
    // "| label | max X%[, n failed runs][note] | verdict | meshes |"
    const auto target_row = [&](const std::string& label, const Tally& t, const std::string& note) {
      const std::string failed =
        t.failed == 0 ? std::string() : ", " + std::to_string(t.failed) + " failed run" + (t.failed > 1 ? "s" : "");
      out << "| " << label << " | max " << percent(t.largest) << "%" << failed << note << " | "
          << verdict(t.missing.empty()) << " | " << none(t.missing) << " |\n";
    };
    target_row("rotation, scaling, vertex order change < 0.5%", rigid, "");
    for(const Extra_target& t : extra_targets)
      target_row(t.label, t.tally, "");
    target_row("noise (0.5 mean edge length) change < 2%, the worst of " + std::to_string(options.noise_copies) + " copies",
               noise,
               " (mean over meshes and copies " + percent(noise_meshes > 0 ? noise_mean_sum / double(noise_meshes) : 0.) + "%)");
  }
  if(!failed_runs.empty())
    out << "| pipeline runs on every mesh | failed on" << failed_runs << " | **MISSED** | " << failed_runs.substr(1) << " |\n";
  out << "\nSamples: every node plus " << options.per_edge
      << " interior points per edge. Centredness: mean over nodes of d(node, surface) / mean distance from the node "
         "to its region's vertices, 0 for a node outside; in [0, 1], higher is better. Centredness per vertex: the "
         "same ratios averaged over the input vertices (each node weighted by its region's size).\n" << std::flush;
}

void write_csv(const std::vector<Mesh_result>& results, const std::string& file)
{
  std::ofstream out(file);
  out << "mesh,vertices,genus,method,ok,seconds,iterations,converged,nodes,terminals,junctions,cycles,components,"
         "inside_fraction,centredness,vertex_centredness";
  for(const char* t : {"rotation", "scale_1e-3", "scale_1e3", "order", "float", "rotation_6_digits", "translation", "mirror", "noise"})
    out << ",hausdorff_" << t << ",mean_change_" << t << ",nodes_" << t;
  out << ",noise_copies,hausdorff_noise_copies_mean,hausdorff_noise_copies_max,mean_change_noise_copies_mean\n";
  const auto copies_csv = [](const std::vector<Change>& copies) {
    std::ostringstream s;
    if(!copies.empty())
    {
      const Copies_summary c = summarize(copies);
      s << std::setprecision(9) << c.mean << ',' << c.largest << ',' << c.mean_sample_distance;
    }
    else
      s << ",,";
    return s.str();
  };
  const auto opt = [](const std::optional<Change>& c) {
    std::ostringstream s;
    if(c)
      s << std::setprecision(9) << c->hausdorff << ',' << c->mean << ',' << c->nodes;
    else
      s << ",,";
    return s.str();
  };
  for(const Mesh_result& r : results)
  {
    if(!r.error.empty())
      continue;
    const auto row = [&](const char* method, const Method_result& m) {
      out << r.name << ',' << r.vertices << ',' << r.genus << ',' << method << ',' << m.run.ok << ','
          << std::setprecision(6) << m.run.seconds << ',' << m.run.iterations << ',' << m.run.converged << ','
          << m.topo.nodes << ',' << m.topo.terminals << ',' << m.topo.junctions << ',' << m.topo.cycles << ','
          << m.topo.components << ',' << std::setprecision(9) << m.qual.inside_fraction << ',' << m.qual.centredness
          << ',' << m.qual.vertex_centredness << ',' << opt(m.rotation) << ',' << opt(m.scale_small) << ',' << opt(m.scale_large) << ',' << opt(m.order)
          << ',' << opt(m.float_rounding) << ',' << opt(m.rotation_6_digits) << ',' << opt(m.far_translation) << ',' << opt(m.mirror) << ','
          << opt(m.noise) << ','
          << m.noise_copies.size() << ',' << copies_csv(m.noise_copies) << '\n';
    };
    row("ours", r.ours);
    if(r.mcf_run)
      row("MCF", r.mcf);
  }
}

int usage(const char* program)
{
  std::cerr << "usage: " << program
            << " [--no-mcf] [--no-robustness] [--no-mcf-robustness] [--samples-per-edge S] [--seed N] [--noise-copies K] [--csv FILE]"
               " [--unrefined] [--proxy-vertex-count N] [--uniform-proxy] [--full-resolution-contraction] [--perturb S] [--skeleton-dir DIR]"
               " mesh.off [mesh.off ...]\n";
  return 2;
}

} // namespace

int main(int argc, char** argv)
{
  Options options;
  for(int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    if(a == "--no-mcf") options.mcf = false;
    else if(a == "--no-robustness") options.robustness = false;
    else if(a == "--no-mcf-robustness") options.mcf_robustness = false;
    else if(a == "--samples-per-edge" && has_value) options.per_edge = std::stoul(argv[++i]);
    else if(a == "--seed" && has_value) options.seed = static_cast<unsigned>(std::stoul(argv[++i]));
    else if(a == "--noise-copies" && has_value)
    {
      options.noise_copies = std::stoul(argv[++i]);
      if(options.noise_copies < 1)
        return usage(argv[0]);
    }
    else if(a == "--csv" && has_value) options.csv = argv[++i];
    else if(a == "--unrefined") options.unrefined = true;
    else if(a == "--proxy-vertex-count" && has_value) options.proxy_vertex_count = std::stoul(argv[++i]);
    else if(a == "--uniform-proxy") options.uniform_proxy = true;
    else if(a == "--full-resolution-contraction") options.full_resolution_contraction = true;
    else if(a == "--perturb" && has_value)
    {
      char* end = nullptr;
      options.perturb = std::strtod(argv[++i], &end);
      if(*end != '\0' || !(options.perturb >= 0. && options.perturb < 1e3))
        return usage(argv[0]);
    }
    else if(a == "--skeleton-dir" && has_value) options.skeleton_dir = argv[++i];
    else if(!a.empty() && a[0] == '-') return usage(argv[0]);
    else options.meshes.push_back(a);
  }
  if(options.meshes.empty())
    return usage(argv[0]);

  std::vector<Mesh_result> results;
  for(const std::string& path : options.meshes)
    results.push_back(evaluate(path, options));
  print_tables(results, options, std::cout);
  if(!options.csv.empty())
    write_csv(results, options.csv);

  const bool all_ran = std::all_of(results.begin(), results.end(),
                                   [](const Mesh_result& r) { return r.error.empty() && r.ours.run.ok; });
  return all_ran ? EXIT_SUCCESS : EXIT_FAILURE;
}
