// Copyright (c) 2026 The Mesh_contraction_skeletonization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Tests of the exports (skeleton_export.h) on hand-made skeletons and a generated bent tube, without
// the contraction pipeline (a small translation unit): SWC and BVH read back, skinning weights
// (normalised, one joint far from the joints, blended near them, each bone on its own rig joint),
// the GLB container parsed back, and the independence of the bones that leave one joint (the rig of
// one joint per bone, at the bone's head). The CTest test skeleton_export_gltf_validator then runs the Khronos
// validator on the GLBs that the gltf suite writes.

#define BOOST_TEST_MODULE Mesh_contraction_skeletonization export
#include <boost/test/unit_test.hpp>

#include <CGAL/Mesh_contraction_skeletonization/skeleton_export.h>

#include <boost/graph/adjacency_list.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

/// The smallest point type the exports accept.
struct Point
{
  double px = 0., py = 0., pz = 0.;
  Point() = default;
  Point(double x, double y, double z) : px(x), py(y), pz(z) {}
  double x() const { return px; }
  double y() const { return py; }
  double z() const { return pz; }
};

double distance(const Point& a, const Point& b)
{
  return std::sqrt((a.x() - b.x()) * (a.x() - b.x()) + (a.y() - b.y()) * (a.y() - b.y()) + (a.z() - b.z()) * (a.z() - b.z()));
}

/// A skeleton node as `Mesh_contraction_skeletonization::Skeleton` has it.
struct Node
{
  Point point;
  std::vector<std::size_t> vertices;
  double radius = 0.;
};

typedef boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, Node> Skeleton;

const std::size_t unmapped = (std::numeric_limits<std::size_t>::max)();

Skeleton graph_of(const std::vector<Point>& points, const std::vector<std::pair<std::size_t, std::size_t> >& edges,
                  const std::vector<double>& radii)
{
  Skeleton g;
  for(std::size_t k = 0; k < points.size(); ++k)
  {
    const auto n = add_vertex(g);
    g[n].point = points[k];
    g[n].radius = radii[k];
  }
  for(const auto& e : edges)
    add_edge(e.first, e.second, g);
  return g;
}

bool kind_is_invalid(const CGAL::Mesh_contraction_skeletonization_error& e)
{
  return e.kind() == CGAL::Mesh_contraction_skeletonization_error::INVALID_PARAMETER && std::string(e.what()).size() > 20;
}

// === The bent tube: a tube of radius 0.3 around a centre line from (-2.5, 0, 0) along x to
// (-0.5, 0, 0), a quarter circle of radius 0.5 to (0, 0.5, 0), then along y to (0, 2.5, 0); rings of
// `ring_size` vertices about 0.1 apart, quads between rings and one polygon per cap (so that the fan
// triangulation is exercised). The skeleton: the sharp L of nodes every 0.25 from (-2.5, 0, 0) to the
// corner (0, 0, 0) to (0, 2.5, 0), each ring's vertices in the region of the node nearest to the
// ring's centre. Its bone skeleton rooted at node 0: joints 0 (that end), 1 (the corner), 2 (the
// other end). bent_tube(10, shift): rooted at the corner instead (a "V": a root with two child bones)
// and everything moved by shift.
struct Bent_tube
{
  static constexpr std::size_t ring_size = 12;
  std::vector<Point> points;
  std::vector<std::vector<std::size_t> > polygons;
  std::vector<Point> ring_centre; // per vertex
  std::size_t ring_count = 0;     // vertex v is on ring v / ring_size
  Skeleton skeleton;
  CGAL::Bone_skeleton<Point> bones;
  std::vector<std::size_t> joint_of_vertex;
};

Bent_tube bent_tube(std::size_t root = 0, const Point& shift = Point())
{
  const std::size_t ring_size = Bent_tube::ring_size;
  const double radius = 0.3, pi = 3.14159265358979323846;
  Bent_tube t;
  std::vector<std::pair<Point, double> > centres; // centre and the tangent's angle from x
  for(int i = 0; i <= 20; ++i)
    centres.emplace_back(Point(-2.5 + 0.1 * i, 0., 0.), 0.);
  for(int j = 1; j <= 8; ++j)
  {
    const double phi = 0.5 * pi * j / 8.;
    centres.emplace_back(Point(-0.5 + 0.5 * std::sin(phi), 0.5 - 0.5 * std::cos(phi), 0.), phi);
  }
  for(int i = 1; i <= 20; ++i)
    centres.emplace_back(Point(0., 0.5 + 0.1 * i, 0.), 0.5 * pi);
  t.ring_count = centres.size();
  for(const auto& centre : centres)
    for(std::size_t k = 0; k < ring_size; ++k)
    {
      const double a = 2. * pi * double(k) / double(ring_size), c = radius * std::cos(a), s = radius * std::sin(a);
      const Point& o = centre.first;
      const double nx = -std::sin(centre.second), ny = std::cos(centre.second); // the normal in the plane of the bend
      t.points.emplace_back(o.x() + c * nx + shift.x(), o.y() + c * ny + shift.y(), s + shift.z());
      t.ring_centre.push_back(Point(o.x() + shift.x(), o.y() + shift.y(), o.z() + shift.z()));
    }
  for(std::size_t r = 0; r + 1 < centres.size(); ++r)
    for(std::size_t k = 0; k < ring_size; ++k)
    {
      const std::size_t a = r * ring_size + k, b = r * ring_size + (k + 1) % ring_size;
      t.polygons.push_back({a, b, b + ring_size, a + ring_size});
    }
  std::vector<std::size_t> first_cap, last_cap;
  for(std::size_t k = 0; k < ring_size; ++k)
  {
    first_cap.push_back(ring_size - 1 - k);
    last_cap.push_back((centres.size() - 1) * ring_size + k);
  }
  t.polygons.push_back(first_cap);
  t.polygons.push_back(last_cap);

  std::vector<Point> nodes;
  std::vector<std::pair<std::size_t, std::size_t> > edges;
  for(int i = -10; i <= 10; ++i)
  {
    nodes.push_back(i <= 0 ? Point(0.25 * i + shift.x(), shift.y(), shift.z()) : Point(shift.x(), 0.25 * i + shift.y(), shift.z()));
    if(nodes.size() > 1)
      edges.emplace_back(nodes.size() - 2, nodes.size() - 1);
  }
  t.skeleton = graph_of(nodes, edges, std::vector<double>(nodes.size(), radius));
  for(std::size_t v = 0; v < t.points.size(); ++v)
  {
    std::size_t nearest = 0;
    for(std::size_t k = 1; k < nodes.size(); ++k)
      if(distance(nodes[k], t.ring_centre[v]) < distance(nodes[nearest], t.ring_centre[v]))
        nearest = k;
    t.skeleton[nearest].vertices.push_back(v);
  }
  t.bones = CGAL::bone_skeleton(t.skeleton, root);
  t.joint_of_vertex.assign(t.points.size(), unmapped);
  for(const auto& entry : CGAL::bone_of_each_vertex(t.skeleton, t.bones))
    t.joint_of_vertex[entry.first] = entry.second;
  return t;
}

/// A star of 6 arms of 2 nodes around node 0, its bone skeleton rooted at the centre keeping every
/// node; the mesh: a vertex at each node (mapped to the node's joint), triangles between the centre
/// and neighbouring arms, quads between their outer halves.
struct Star_mesh
{
  std::vector<Point> points;
  std::vector<std::vector<std::size_t> > polygons;
  CGAL::Bone_skeleton<Point> bones;
  std::vector<std::size_t> joint_of_vertex;
};

Star_mesh star_mesh()
{
  Star_mesh m;
  std::vector<std::pair<std::size_t, std::size_t> > edges;
  const double pi = 3.14159265358979323846;
  m.points.emplace_back(0., 0., 0.);
  for(std::size_t a = 0; a < 6; ++a)
    for(std::size_t i = 1; i <= 2; ++i)
    {
      m.points.emplace_back(double(i) * std::cos(pi * double(a) / 3.), double(i) * std::sin(pi * double(a) / 3.), 0.1 * double(i));
      edges.emplace_back(i == 1 ? 0 : m.points.size() - 2, m.points.size() - 1);
    }
  const Skeleton g = graph_of(m.points, edges, std::vector<double>(m.points.size(), 0.5));
  m.bones = CGAL::bone_skeleton(g, 0, 0.);
  for(std::size_t a = 0; a < 6; ++a)
  {
    const std::size_t b = (a + 1) % 6;
    m.polygons.push_back({0, 1 + 2 * a, 1 + 2 * b});
    m.polygons.push_back({1 + 2 * a, 2 + 2 * a, 2 + 2 * b, 1 + 2 * b});
  }
  for(std::size_t k = 0; k < m.points.size(); ++k)
    m.joint_of_vertex.push_back(m.bones.joint_of_node[k]);
  return m;
}

/// The weights that `w` gives vertex v, by joint (zero weights left out).
std::map<std::size_t, double> weights_of(const CGAL::Skinning_weights& w, std::size_t v)
{
  std::map<std::size_t, double> result;
  for(std::size_t k = 0; k < 4; ++k)
    if(w.weights[v][k] > 0.f)
      result[w.joints[v][k]] += w.weights[v][k];
  return result;
}

/// Whether every vertex has at most 4 weights in [0, 1], decreasing, summing to 1, on existing
/// joints, no joint twice ("" if so).
std::string check_weights(const CGAL::Skinning_weights& w, std::size_t vertex_count, std::size_t joint_count)
{
  if(w.joints.size() != vertex_count || w.weights.size() != vertex_count)
    return "not one entry per vertex";
  for(std::size_t v = 0; v < vertex_count; ++v)
  {
    float sum = 0.f;
    std::set<std::size_t> used;
    for(std::size_t k = 0; k < 4; ++k)
    {
      const float x = w.weights[v][k];
      if(!(x >= 0.f && x <= 1.f) || w.joints[v][k] >= joint_count)
        return "vertex " + std::to_string(v) + ": weight " + std::to_string(x) + " on joint " + std::to_string(w.joints[v][k]);
      if(k > 0 && x > w.weights[v][k - 1])
        return "vertex " + std::to_string(v) + ": weights not decreasing";
      if(x > 0.f && !used.insert(w.joints[v][k]).second)
        return "vertex " + std::to_string(v) + ": joint " + std::to_string(w.joints[v][k]) + " twice";
      sum += x;
    }
    if(std::abs(sum - 1.f) > 1e-6f)
      return "vertex " + std::to_string(v) + ": weights sum to " + std::to_string(sum);
  }
  return "";
}

// --- Reading SWC back: the samples by id, and the cycle edges of the comments
struct Swc_sample
{
  int type = 0;
  Point point;
  double radius = 0.;
  long parent = 0;
};

struct Swc_file
{
  std::vector<Swc_sample> samples; // samples[id - 1]
  std::vector<std::pair<long, long> > cycle_edges;
  std::string error;
};

Swc_file read_swc(const std::string& text)
{
  Swc_file f;
  std::istringstream in(text);
  std::string line;
  while(std::getline(in, line))
  {
    if(line.empty())
      continue;
    std::istringstream l(line);
    if(line[0] == '#')
    {
      std::string hash, cycle, edge;
      long a = 0, b = 0;
      if(l >> hash >> cycle >> edge >> a >> b && cycle == "cycle" && edge == "edge")
        f.cycle_edges.emplace_back(a, b);
      continue;
    }
    long id = 0;
    double x, y, z;
    Swc_sample s;
    if(!(l >> id >> s.type >> x >> y >> z >> s.radius >> s.parent))
      f.error = "unreadable line: " + line;
    else if(id != long(f.samples.size()) + 1)
      f.error = "id " + std::to_string(id) + " after " + std::to_string(f.samples.size());
    s.point = Point(x, y, z);
    f.samples.push_back(s);
  }
  return f;
}

// --- Reading BVH back: joints with name, parent, offset, end sites, then the motion's values
struct Bvh_joint
{
  std::string name;
  long parent = -1;
  std::array<double, 3> offset{{0., 0., 0.}};
  std::size_t channels = 0;
  bool has_end_site = false;
  std::array<double, 3> end_site{{0., 0., 0.}}; // the End Site's offset
};

struct Bvh_file
{
  std::vector<Bvh_joint> joints; // in file order
  std::size_t frames = 0;
  std::vector<double> values;
  std::string error;
};

Bvh_file read_bvh(const std::string& text)
{
  Bvh_file f;
  std::istringstream in(text);
  std::string token;
  std::vector<long> open; // joints whose braces are open (-1: an end site)
  in >> token;
  if(token != "HIERARCHY")
    f.error = "no HIERARCHY";
  while(f.error.empty() && in >> token && token != "MOTION")
  {
    if(token == "ROOT" || token == "JOINT")
    {
      Bvh_joint j;
      in >> j.name;
      j.parent = open.empty() ? -1 : open.back();
      if((token == "ROOT") != open.empty())
        f.error = token + " " + j.name + " at the wrong depth";
      f.joints.push_back(j);
      in >> token;
      if(token != "{")
        f.error = "no { after " + j.name;
      open.push_back(long(f.joints.size()) - 1);
    }
    else if(token == "End")
    {
      in >> token >> token; // Site {
      if(open.empty() || open.back() < 0)
        f.error = "End Site outside a joint";
      else
        f.joints[std::size_t(open.back())].has_end_site = true;
      open.push_back(-1);
    }
    else if(token == "OFFSET")
    {
      std::array<double, 3> o;
      in >> o[0] >> o[1] >> o[2];
      if(!open.empty() && open.back() >= 0)
        f.joints[std::size_t(open.back())].offset = o;
      else if(open.size() >= 2 && open[open.size() - 2] >= 0)
        f.joints[std::size_t(open[open.size() - 2])].end_site = o;
    }
    else if(token == "CHANNELS")
    {
      std::size_t count = 0;
      in >> count;
      if(open.empty() || open.back() < 0)
        f.error = "CHANNELS outside a joint";
      else
        f.joints[std::size_t(open.back())].channels = count;
      for(std::size_t k = 0; k < count; ++k)
        in >> token;
    }
    else if(token == "}")
    {
      if(open.empty())
        f.error = "unbalanced }";
      else
        open.pop_back();
    }
    else
      f.error = "unexpected token " + token;
  }
  if(f.error.empty() && (token != "MOTION" || !open.empty()))
    f.error = "no MOTION after a closed hierarchy";
  std::string frames, frame, time;
  double frame_time = 0.;
  in >> frames >> f.frames >> frame >> time >> frame_time;
  if(f.error.empty() && (frames != "Frames:" || frame != "Frame" || time != "Time:" || !(frame_time > 0.)))
    f.error = "bad MOTION header";
  double v;
  while(in >> v)
    f.values.push_back(v);
  return f;
}

std::uint32_t read_u32(const std::string& bytes, std::size_t at)
{
  std::uint32_t v = 0;
  for(int k = 3; k >= 0; --k)
    v = (v << 8) | static_cast<unsigned char>(bytes[at + std::size_t(k)]);
  return v;
}

float read_float(const std::string& bytes, std::size_t at)
{
  const std::uint32_t u = read_u32(bytes, at);
  float x;
  std::memcpy(&x, &u, sizeof x);
  return x;
}

/// The JSON and BIN chunks of a GLB (both empty if it is not one).
std::pair<std::string, std::string> glb_chunks(const std::string& glb)
{
  if(glb.size() < 28 || glb.substr(0, 4) != "glTF")
    return {};
  const std::size_t json_length = read_u32(glb, 12), bin_at = 20 + json_length;
  if(bin_at + 8 > glb.size() || bin_at + 8 + read_u32(glb, bin_at) > glb.size())
    return {};
  return {glb.substr(20, json_length), glb.substr(bin_at + 8, read_u32(glb, bin_at))};
}

/// The id j of a rig joint's name (`root`: 0, `bone_<j>`: j), or `unmapped`.
std::size_t rig_id(const std::string& name)
{
  if(name == "root")
    return 0;
  if(name.rfind("bone_", 0) != 0 || name.size() == 5)
    return unmapped;
  return std::stoul(name.substr(5));
}

} // namespace

BOOST_AUTO_TEST_SUITE(swc)

// A graph with a cycle, a tail, a second component with a double edge and an isolated node, rooted
// at a node of the cycle: read back, the samples are a forest in breadth-first order from the root,
// their parents and the cycle edges of the comments are the graph's edges, the radii are the nodes'.
BOOST_AUTO_TEST_CASE(swc_reads_back_as_a_forest_with_the_cycle_edges)
{
  const std::vector<Point> points{Point(0, 0, 0), Point(1, 0, 0), Point(1, 1, 0), Point(0, 1, 0),
                                  Point(2, 2, 0), Point(5, 0, 0), Point(6, 0, 0), Point(9, 9, 9)};
  const std::vector<std::pair<std::size_t, std::size_t> > edges{{0, 1}, {1, 2}, {2, 3}, {3, 0}, {2, 4}, {5, 6}, {6, 5}};
  std::vector<double> radii;
  for(std::size_t k = 0; k < points.size(); ++k)
    radii.push_back(0.1 + 0.01 * double(k));
  const Skeleton g = graph_of(points, edges, radii);
  const std::size_t root = 2;
  std::ostringstream out;
  CGAL::write_skeleton_SWC(out, g, root);
  BOOST_TEST_MESSAGE("SWC:\n" << out.str());
  const Swc_file f = read_swc(out.str());
  BOOST_TEST_REQUIRE(f.error == "");
  BOOST_TEST_REQUIRE(f.samples.size() == points.size());

  // each sample is a node, found by its position; its radius is the node's
  std::vector<std::size_t> node_of_id(f.samples.size() + 1, unmapped);
  std::set<std::size_t> nodes_seen;
  for(std::size_t i = 0; i < f.samples.size(); ++i)
  {
    for(std::size_t k = 0; k < points.size(); ++k)
      if(distance(points[k], f.samples[i].point) < 1e-9)
        node_of_id[i + 1] = k;
    BOOST_TEST_REQUIRE(node_of_id[i + 1] != unmapped);
    nodes_seen.insert(node_of_id[i + 1]);
    BOOST_TEST(std::abs(f.samples[i].radius - radii[node_of_id[i + 1]]) < 1e-9);
    BOOST_TEST(f.samples[i].type == (i == 0 ? 1 : 3));
  }
  BOOST_TEST(nodes_seen.size() == points.size());
  BOOST_TEST(node_of_id[1] == root);

  // a forest: every parent comes before its child; one root per component (3)
  std::size_t roots = 0;
  std::multiset<std::pair<std::size_t, std::size_t> > written;
  for(std::size_t i = 0; i < f.samples.size(); ++i)
  {
    const long parent = f.samples[i].parent;
    BOOST_TEST((parent == -1 || (parent >= 1 && parent <= long(i))), "sample " << i + 1 << " has parent " << parent);
    if(parent == -1)
      ++roots;
    else
      written.insert(std::minmax(node_of_id[std::size_t(parent)], node_of_id[i + 1]));
  }
  BOOST_TEST(roots == 3u);
  // the edges not in the forest: E - V + C = 7 - 8 + 3 = 2 (the square and the double edge), in
  // the comments with A < B
  BOOST_TEST(f.cycle_edges.size() == 2u);
  for(const auto& e : f.cycle_edges)
  {
    BOOST_TEST((e.first >= 1 && e.first < e.second && e.second <= long(f.samples.size())));
    written.insert(std::minmax(node_of_id[std::size_t(e.first)], node_of_id[std::size_t(e.second)]));
  }
  std::multiset<std::pair<std::size_t, std::size_t> > expected;
  for(const auto& e : edges)
    expected.insert(std::minmax(e.first, e.second));
  BOOST_TEST((written == expected));
  // breadth-first from the root: its neighbours 1, 3, 4 come right after it
  std::set<std::size_t> second_layer{node_of_id[2], node_of_id[3], node_of_id[4]};
  BOOST_TEST((second_layer == std::set<std::size_t>{1, 3, 4}));
}

BOOST_AUTO_TEST_CASE(swc_of_a_path_is_one_chain)
{
  const Skeleton g = graph_of({Point(0, 0, 0), Point(1, 0, 0), Point(2, 0, 0)}, {{0, 1}, {1, 2}}, {0.5, 0.5, 0.5});
  std::ostringstream out;
  CGAL::write_skeleton_SWC(out, g, 0);
  const Swc_file f = read_swc(out.str());
  BOOST_TEST_REQUIRE(f.samples.size() == 3u);
  BOOST_TEST(f.samples[0].parent == -1);
  BOOST_TEST(f.samples[1].parent == 1);
  BOOST_TEST(f.samples[2].parent == 2);
  BOOST_TEST(f.cycle_edges.empty());
}

BOOST_AUTO_TEST_CASE(swc_usage_errors)
{
  const Skeleton g = graph_of({Point(0, 0, 0), Point(1, 0, 0)}, {{0, 1}}, {0.5, 0.5});
  std::ostringstream out;
  BOOST_CHECK_EXCEPTION(CGAL::write_skeleton_SWC(out, g, 2), CGAL::Mesh_contraction_skeletonization_error, kind_is_invalid);
  BOOST_CHECK_EXCEPTION(CGAL::write_skeleton_SWC(out, Skeleton(), 0), CGAL::Mesh_contraction_skeletonization_error, kind_is_invalid);
  Skeleton bad = g;
  bad[1].radius = std::numeric_limits<double>::quiet_NaN();
  BOOST_CHECK_THROW(CGAL::write_skeleton_SWC(out, bad, 0), CGAL::Mesh_contraction_skeletonization_error);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(bvh)

// A tree of joints (a root with a chain and a fork): read back, the hierarchy is the bones' (rig
// joint bone_<j> in rig joint parent(j)), names are unique, the root's position channels plus the
// offsets down each chain give each rig joint's head (the position of parent(j)), each bone that ends
// at a leaf has an End Site at its tail (the leaf), and the one frame is the rest pose.
BOOST_AUTO_TEST_CASE(bvh_reads_back_with_the_hierarchy_and_positions)
{
  //        3 - 5
  //  0 - 1 <
  //    \   4
  //     2
  const std::vector<Point> points{Point(1, 1, 1), Point(2, 1, 1), Point(1, 0, 1), Point(3, 2, 1), Point(3, 0, 1), Point(4, 2, 2)};
  const Skeleton g = graph_of(points, {{0, 1}, {0, 2}, {1, 3}, {1, 4}, {3, 5}}, std::vector<double>(6, 0.1));
  const CGAL::Bone_skeleton<Point> bones = CGAL::bone_skeleton(g, 0, 0.);
  BOOST_TEST_REQUIRE(bones.joints.size() == 6u);
  std::ostringstream out;
  CGAL::write_bone_skeleton_BVH(out, bones);
  BOOST_TEST_MESSAGE("BVH:\n" << out.str());
  const Bvh_file f = read_bvh(out.str());
  BOOST_TEST_REQUIRE(f.error == "");
  BOOST_TEST_REQUIRE(f.joints.size() == bones.joints.size());

  std::map<std::string, std::size_t> index_of_name;
  for(std::size_t i = 0; i < f.joints.size(); ++i)
    BOOST_TEST(index_of_name.emplace(f.joints[i].name, i).second, "name " << f.joints[i].name << " twice");
  BOOST_TEST_REQUIRE(f.values.size() == 6u + 3u * (bones.joints.size() - 1));
  BOOST_TEST(f.frames == 1u);
  const std::array<double, 3> root_position{{f.values[0], f.values[1], f.values[2]}};
  for(std::size_t k = 3; k < f.values.size(); ++k)
    BOOST_TEST(f.values[k] == 0.); // rest pose
  for(std::size_t i = 0; i < f.joints.size(); ++i)
  {
    const Bvh_joint& j = f.joints[i];
    const std::size_t id = rig_id(j.name);
    BOOST_TEST_REQUIRE(id < bones.joints.size(), "name " << j.name);
    BOOST_TEST((id == 0) == (j.name == "root"));
    BOOST_TEST(j.channels == (id == 0 ? 6u : 3u));
    // the file's parent is the bones' parent
    const long expected_parent = bones.joints[id].parent;
    BOOST_TEST((j.parent == -1 ? -1 : long(rig_id(f.joints[std::size_t(j.parent)].name))) == expected_parent);
    // the root's channels plus the offsets from the root down to the rig joint give its head, the
    // position of parent(id) (the root's for the root)
    std::array<double, 3> p = root_position;
    for(long k = long(i); k != -1; k = f.joints[std::size_t(k)].parent)
      for(std::size_t c = 0; c < 3; ++c)
        p[c] += f.joints[std::size_t(k)].offset[c];
    const Point& head = bones.joints[id == 0 ? 0 : std::size_t(bones.joints[id].parent)].position;
    BOOST_TEST(distance(Point(p[0], p[1], p[2]), head) < 1e-9, "rig joint " << id << " at " << p[0] << " " << p[1] << " " << p[2]);
    // an End Site exactly at the bones that end at a leaf, at the leaf (the bone's tail)
    bool has_child = false;
    for(const auto& other : bones.joints)
      has_child = has_child || other.parent == long(id);
    BOOST_TEST(j.has_end_site == !has_child);
    if(j.has_end_site)
    {
      const Point tail(p[0] + j.end_site[0], p[1] + j.end_site[1], p[2] + j.end_site[2]);
      BOOST_TEST(distance(tail, bones.joints[id].position) < 1e-9, "the End Site of rig joint " << id);
    }
  }
  BOOST_TEST((f.joints[0].offset == std::array<double, 3>{{0., 0., 0.}}));
  // the bones that leave the root (1 and 2) have their heads at the root: offset 0
  for(std::size_t i = 0; i < f.joints.size(); ++i)
    if(f.joints[i].parent == 0)
      BOOST_TEST((f.joints[i].offset == std::array<double, 3>{{0., 0., 0.}}), f.joints[i].name);
}

BOOST_AUTO_TEST_CASE(bvh_of_a_single_joint_and_usage_errors)
{
  CGAL::Bone_skeleton<Point> one;
  one.joints.resize(1);
  one.joints[0].position = Point(1, 2, 3);
  std::ostringstream out;
  CGAL::write_bone_skeleton_BVH(out, one);
  const Bvh_file f = read_bvh(out.str());
  BOOST_TEST_REQUIRE(f.error == "");
  BOOST_TEST(f.joints.size() == 1u);
  BOOST_TEST(f.joints[0].name == "root");
  BOOST_TEST(f.joints[0].has_end_site);
  BOOST_TEST((f.joints[0].end_site == std::array<double, 3>{{0., 0., 0.}}));
  BOOST_TEST((f.values == std::vector<double>{1, 2, 3, 0, 0, 0}));

  BOOST_CHECK_EXCEPTION(CGAL::write_bone_skeleton_BVH(out, CGAL::Bone_skeleton<Point>()), CGAL::Mesh_contraction_skeletonization_error,
                        kind_is_invalid);
  CGAL::Bone_skeleton<Point> child_first = one;
  child_first.joints.resize(2);
  child_first.joints[1].parent = 1;
  BOOST_CHECK_EXCEPTION(CGAL::write_bone_skeleton_BVH(out, child_first), CGAL::Mesh_contraction_skeletonization_error, kind_is_invalid);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(weights)

// The bent tube rooted at the end of its first arm. Each vertex goes with its own bone's rig joint:
// the root's two rings (the cap) with rig joint 0, the first arm (joint 1's bone, from the end to the
// corner) with rig joint 1, the second arm (joint 2's bone) with rig joint 2. Far from a boundary one
// joint, near it both: about half and half on the two rings next to each boundary (the cap and the
// bend), and smooth along the tube.
BOOST_AUTO_TEST_CASE(bent_tube_weights_follow_the_bone_and_blend_at_the_bend)
{
  const Bent_tube t = bent_tube();
  const std::size_t ring_size = Bent_tube::ring_size;
  BOOST_TEST_REQUIRE(t.bones.joints.size() == 3u);
  BOOST_TEST_REQUIRE(distance(t.bones.joints[1].position, Point(0, 0, 0)) < 1e-12);
  const CGAL::Skinning_weights w = CGAL::skinning_weights(t.points, t.polygons, t.bones, t.joint_of_vertex);
  const CGAL::Skinning_weights hard = CGAL::skinning_weights(t.points, t.polygons, t.bones, t.joint_of_vertex, 0.);
  BOOST_TEST_REQUIRE(check_weights(w, t.points.size(), 3) == "");
  BOOST_TEST_REQUIRE(check_weights(hard, t.points.size(), 3) == "");

  // without blending: each vertex on its bone's rig joint, ring by ring: rings of the root, then of
  // joint 1, then of joint 2; the boundary between the arms in the bend
  std::size_t root_rings = 0, boundary = 0; // the number of rings with rig joint 0, the last ring with rig joint 1
  for(std::size_t r = 0; r < t.ring_count; ++r)
    for(std::size_t k = 0; k < ring_size; ++k)
    {
      const std::size_t v = r * ring_size + k;
      BOOST_TEST_REQUIRE(weights_of(hard, v).size() == 1u);
      BOOST_TEST(hard.joints[v][0] == t.joint_of_vertex[v], "vertex " << v);
      if(hard.joints[v][0] == 0)
        root_rings = (std::max)(root_rings, r + 1);
      if(hard.joints[v][0] == 1)
        boundary = (std::max)(boundary, r);
    }
  BOOST_TEST_REQUIRE((root_rings >= 1 && root_rings < 5), root_rings << " rings of the root");
  for(std::size_t v = 0; v < t.points.size(); ++v)
    BOOST_TEST(hard.joints[v][0] == (v / ring_size < root_rings ? 0u : v / ring_size <= boundary ? 1u : 2u),
               "vertex " << v << ": two boundaries");
  const Point& last_first_arm_ring = t.ring_centre[boundary * ring_size];
  BOOST_TEST((last_first_arm_ring.x() > -0.5 && last_first_arm_ring.y() < 0.5),
             "boundary after the ring at " << last_first_arm_ring.x() << " " << last_first_arm_ring.y());

  std::size_t blended = 0;
  for(std::size_t v = 0; v < t.points.size(); ++v)
  {
    const std::map<std::size_t, double> m = weights_of(w, v);
    const Point& c = t.ring_centre[v];
    BOOST_TEST(w.joints[v][0] == t.joint_of_vertex[v], "vertex " << v << ": its own bone weighs most");
    if(c.x() < -1. && c.x() > -2.)
      BOOST_TEST((m == std::map<std::size_t, double>{{1, 1.}}), "vertex " << v << " of the first arm");
    if(c.y() > 1.)
      BOOST_TEST((m == std::map<std::size_t, double>{{2, 1.}}), "vertex " << v << " of the second arm");
    blended += m.size() > 1 ? 1 : 0;
    const std::size_t r = v / ring_size;
    if(r == boundary || r == boundary + 1)
    {
      BOOST_TEST_REQUIRE((m.size() == 2u && m.count(1) && m.count(2)), "vertex " << v << " next to the bend's boundary");
      BOOST_TEST((m.at(1) > 0.3 && m.at(1) < 0.7), "vertex " << v << " next to the boundary has weight " << m.at(1) << " on bone 1");
      BOOST_TEST((r == boundary) == (m.at(1) > 0.5), "vertex " << v << ": its own bone weighs more");
    }
    if(r + 1 == root_rings || r == root_rings)
    {
      BOOST_TEST_REQUIRE((m.size() == 2u && m.count(0) && m.count(1)), "vertex " << v << " next to the cap's boundary");
      BOOST_TEST((m.at(0) > 0.3 && m.at(0) < 0.7), "vertex " << v << " next to the cap has root weight " << m.at(0));
    }
  }
  BOOST_TEST(blended >= 6 * ring_size);

  // smooth along the tube: from ring to ring, no joint's weight changes by 0.4 or more (by 1 without
  // blending; the edges on the bend's outside are 0.16 long, half the band's half-width)
  double largest_step = 0.;
  std::size_t largest_step_at = 0;
  for(std::size_t v = 0; v + ring_size < t.points.size(); ++v)
    for(std::size_t joint = 0; joint < 3; ++joint)
    {
      const double step = std::abs(weights_of(w, v)[joint] - weights_of(w, v + ring_size)[joint]);
      if(step > largest_step)
      {
        largest_step = step;
        largest_step_at = v;
      }
    }
  BOOST_TEST_MESSAGE("largest step from vertex " << largest_step_at << " at " << t.points[largest_step_at].x() << " "
                     << t.points[largest_step_at].y() << " " << t.points[largest_step_at].z() << " (ring " << largest_step_at / ring_size
                     << ", boundaries after rings " << root_rings - 1 << " and " << boundary << ")");
  BOOST_TEST(largest_step < 0.4);

  // a wider band blends more vertices
  const CGAL::Skinning_weights wide = CGAL::skinning_weights(t.points, t.polygons, t.bones, t.joint_of_vertex, 3.);
  BOOST_TEST(check_weights(wide, t.points.size(), 3) == "");
  std::size_t blended_wide = 0;
  for(std::size_t v = 0; v < t.points.size(); ++v)
    blended_wide += weights_of(wide, v).size() > 1 ? 1 : 0;
  BOOST_TEST(blended_wide > blended);
  BOOST_TEST_MESSAGE("bent tube: " << blended << " of " << t.points.size() << " vertices blended (width 1), " << blended_wide
                                   << " (width 3); largest step of a joint's weight between rings " << largest_step);
}

// Unmapped vertices take their nearest mapped neighbour's bone (here the second arm's: rig joint 2);
// with nothing mapped, the root's.
BOOST_AUTO_TEST_CASE(unmapped_vertices_take_their_neighbours_bone)
{
  const Bent_tube t = bent_tube();
  std::vector<std::size_t> partial = t.joint_of_vertex;
  std::vector<std::size_t> removed;
  for(std::size_t v = 0; v < partial.size(); ++v)
    if(t.ring_centre[v].y() > 1.5 && v % 3 == 0)
    {
      partial[v] = unmapped;
      removed.push_back(v);
    }
  const CGAL::Skinning_weights w = CGAL::skinning_weights(t.points, t.polygons, t.bones, partial);
  BOOST_TEST_REQUIRE(check_weights(w, t.points.size(), 3) == "");
  for(std::size_t v : removed)
    BOOST_TEST((weights_of(w, v) == std::map<std::size_t, double>{{2, 1.}}), "vertex " << v);
  const CGAL::Skinning_weights none = CGAL::skinning_weights(t.points, t.polygons, t.bones, std::vector<std::size_t>(t.points.size(), unmapped));
  for(std::size_t v = 0; v < t.points.size(); ++v)
    BOOST_TEST((weights_of(none, v) == std::map<std::size_t, double>{{0, 1.}}));
}

// Four bones meeting at a junction blend into at most 4 weights, normalised.
BOOST_AUTO_TEST_CASE(a_junction_keeps_at_most_four_weights)
{
  const Star_mesh star = star_mesh();
  const CGAL::Skinning_weights w = CGAL::skinning_weights(star.points, star.polygons, star.bones, star.joint_of_vertex, 10.);
  BOOST_TEST(check_weights(w, star.points.size(), star.bones.joints.size()) == "");
  std::size_t full = 0;
  for(std::size_t v = 0; v < star.points.size(); ++v)
    full += weights_of(w, v).size() == 4 ? 1 : 0;
  BOOST_TEST(full > 0u); // the band is wide enough for more than 4 candidates: the cap applies
}

BOOST_AUTO_TEST_CASE(weights_usage_errors)
{
  const Bent_tube t = bent_tube();
  const auto call = [&](const std::vector<std::vector<std::size_t> >& polygons, const std::vector<std::size_t>& joint_of_vertex,
                        double width) { return CGAL::skinning_weights(t.points, polygons, t.bones, joint_of_vertex, width); };
  BOOST_CHECK_EXCEPTION(call(t.polygons, std::vector<std::size_t>(3, 0), 1.), CGAL::Mesh_contraction_skeletonization_error, kind_is_invalid);
  std::vector<std::size_t> wrong_joint = t.joint_of_vertex;
  wrong_joint[5] = 3;
  BOOST_CHECK_EXCEPTION(call(t.polygons, wrong_joint, 1.), CGAL::Mesh_contraction_skeletonization_error, kind_is_invalid);
  for(double width : {-1., std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()})
    BOOST_CHECK_EXCEPTION(call(t.polygons, t.joint_of_vertex, width), CGAL::Mesh_contraction_skeletonization_error, kind_is_invalid);
  BOOST_CHECK_EXCEPTION(call({{0, 1, t.points.size()}}, t.joint_of_vertex, 1.), CGAL::Mesh_contraction_skeletonization_error,
                        kind_is_invalid);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(gltf)

// The bent tube as GLB, written where the CTest test skeleton_export_gltf_validator validates it:
// the container (magic, version 2, lengths, chunk types and padding) and the binary data read back.
BOOST_AUTO_TEST_CASE(bent_tube_glb_reads_back)
{
  const Bent_tube t = bent_tube();
  const CGAL::Skinning_weights w = CGAL::skinning_weights(t.points, t.polygons, t.bones, t.joint_of_vertex);
  std::filesystem::create_directories(MCS_EXPORT_TEST_DIR);
  const std::string path = std::string(MCS_EXPORT_TEST_DIR) + "/bent_tube.glb";
  {
    std::ofstream file(path, std::ios::binary);
    CGAL::write_skinned_mesh_glTF(file, t.points, t.polygons, t.bones, w);
    BOOST_TEST_REQUIRE(bool(file));
  }
  std::ifstream file(path, std::ios::binary);
  const std::string glb((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  BOOST_TEST_REQUIRE(glb.size() >= 28u);
  BOOST_TEST(glb.substr(0, 4) == "glTF");
  BOOST_TEST(read_u32(glb, 4) == 2u);
  BOOST_TEST(read_u32(glb, 8) == glb.size());
  const std::uint32_t json_length = read_u32(glb, 12);
  BOOST_TEST(json_length % 4 == 0u);
  BOOST_TEST(glb.substr(16, 4) == "JSON");
  BOOST_TEST_REQUIRE(20u + json_length + 8u <= glb.size());
  const std::string json = glb.substr(20, json_length);
  const std::size_t bin_at = 20 + json_length;
  const std::uint32_t bin_length = read_u32(glb, bin_at);
  BOOST_TEST(bin_length % 4 == 0u);
  BOOST_TEST(glb.substr(bin_at + 4, 4) == std::string("BIN\0", 4));
  BOOST_TEST(bin_at + 8 + bin_length == glb.size());
  BOOST_TEST_MESSAGE("GLB: " << glb.size() << " bytes, JSON " << json_length << ", BIN " << bin_length);

  // the JSON: the skin's joints are nodes 0 .. 2, the scene has the rig's root and the mesh node; the
  // rig: the root at the root's position, bone 1 (end -> corner) at its head, the root, bone 2
  // (corner -> other end) at its head, the corner, 2.5 from bone 1's head
  BOOST_TEST(json.find("\"joints\":[0,1,2]") != std::string::npos);
  BOOST_TEST(json.find("\"scenes\":[{\"nodes\":[0,3]}]") != std::string::npos);
  BOOST_TEST(json.find("{\"name\":\"root\",\"translation\":[-2.5,0,0],\"children\":[1]}") != std::string::npos, json);
  BOOST_TEST(json.find("{\"name\":\"bone_1\",\"translation\":[0,0,0],\"children\":[2]}") != std::string::npos, json);
  BOOST_TEST(json.find("{\"name\":\"bone_2\",\"translation\":[2.5,0,0]}") != std::string::npos, json);

  // the binary data: positions first, then indices (the fan of each quad: 2 triangles, of each cap:
  // ring_size - 2), joints, weights, inverse bind matrices
  const std::string bin = glb.substr(bin_at + 8, bin_length);
  const std::size_t n = t.points.size();
  std::size_t triangles = 0;
  for(const auto& p : t.polygons)
    triangles += p.size() - 2;
  const std::size_t joints_at = 12 * n + 12 * triangles, weights_at = joints_at + 8 * n, matrices_at = weights_at + 16 * n;
  BOOST_TEST_REQUIRE(bin.size() >= matrices_at + 64 * 3);
  BOOST_TEST(read_float(bin, 12 * 7 + 4) == float(t.points[7].y()));
  BOOST_TEST(read_u32(bin, 12 * n) == t.polygons[0][0]);
  for(std::size_t v = 0; v < n; v += 37)
    for(std::size_t k = 0; k < 4; ++k)
    {
      BOOST_TEST((read_u32(bin, joints_at + 8 * v + 2 * k) & 0xFFFFu) == w.joints[v][k]);
      BOOST_TEST(read_float(bin, weights_at + 16 * v + 4 * k) == w.weights[v][k]);
    }
  // each rig joint's inverse bind matrix translates by minus its head: the root's position for rig
  // joints 0 and 1, the corner (0) for rig joint 2
  BOOST_TEST(read_float(bin, matrices_at + 64 * 0 + 4 * 12) == 2.5f);
  BOOST_TEST(read_float(bin, matrices_at + 64 * 1 + 4 * 12) == 2.5f);
  BOOST_TEST(read_float(bin, matrices_at + 64 * 2 + 4 * 12) == 0.f);
  BOOST_TEST(read_float(bin, matrices_at + 64 * 2 + 4 * 13) == 0.f);
  BOOST_TEST(read_float(bin, matrices_at + 64 * 1 + 4 * 15) == 1.f);
}

// A junction with every vertex on 4 joints (and unused slots elsewhere): the validator's other case.
BOOST_AUTO_TEST_CASE(star_glb_is_written)
{
  const Star_mesh star = star_mesh();
  const CGAL::Skinning_weights w = CGAL::skinning_weights(star.points, star.polygons, star.bones, star.joint_of_vertex, 10.);
  std::filesystem::create_directories(MCS_EXPORT_TEST_DIR);
  std::ofstream file(std::string(MCS_EXPORT_TEST_DIR) + "/star.glb", std::ios::binary);
  CGAL::write_skinned_mesh_glTF(file, star.points, star.polygons, star.bones, w);
  BOOST_TEST(bool(file));
}

BOOST_AUTO_TEST_CASE(gltf_usage_errors)
{
  const Bent_tube t = bent_tube();
  const CGAL::Skinning_weights w = CGAL::skinning_weights(t.points, t.polygons, t.bones, t.joint_of_vertex);
  std::ostringstream out;
  BOOST_CHECK_EXCEPTION(CGAL::write_skinned_mesh_glTF(out, std::vector<Point>(), t.polygons, t.bones, w),
                        CGAL::Mesh_contraction_skeletonization_error, kind_is_invalid);
  CGAL::Skinning_weights short_weights = w;
  short_weights.joints.pop_back();
  BOOST_CHECK_EXCEPTION(CGAL::write_skinned_mesh_glTF(out, t.points, t.polygons, t.bones, short_weights),
                        CGAL::Mesh_contraction_skeletonization_error, kind_is_invalid);
  CGAL::Skinning_weights wrong_joint = w;
  wrong_joint.joints[0][0] = 7;
  BOOST_CHECK_EXCEPTION(CGAL::write_skinned_mesh_glTF(out, t.points, t.polygons, t.bones, wrong_joint),
                        CGAL::Mesh_contraction_skeletonization_error, kind_is_invalid);
  BOOST_CHECK_EXCEPTION(CGAL::write_skinned_mesh_glTF(out, t.points, {{0, 1}, {2, 2, 2}}, t.bones, w),
                        CGAL::Mesh_contraction_skeletonization_error, kind_is_invalid);
  BOOST_CHECK_EXCEPTION(CGAL::write_skinned_mesh_glTF(out, t.points, {{0, 1, t.points.size()}}, t.bones, w),
                        CGAL::Mesh_contraction_skeletonization_error, kind_is_invalid);
}

// The rig (one rig joint per bone, at the bone's head) and its point. The bent tube rooted at its corner (moved to (1, 2, 3)) is a
// "V", a root with two child bones, as an animal's legs leave the hips. With one node per skeleton
// joint both arms would turn about the root's node, together; here the two arms' vertices are on two
// different rig joints, which are both children of the root, both at the root's position (the bones'
// common head), in the BVH (offset 0, the arms' tips as End Sites) and in glTF (translation 0, inverse
// bind matrix the translation by minus the root's position): each arm turns on its own.
BOOST_AUTO_TEST_CASE(two_bones_leaving_the_root_turn_independently)
{
  const Point shift(1, 2, 3);
  const Bent_tube t = bent_tube(10, shift);
  const std::vector<CGAL::Bone_skeleton_joint<Point> >& joints = t.bones.joints;
  BOOST_TEST_REQUIRE(joints.size() == 3u);
  BOOST_TEST_REQUIRE(distance(joints[0].position, shift) < 1e-12);
  BOOST_TEST_REQUIRE((joints[1].parent == 0 && joints[2].parent == 0));
  // which child bone is which arm
  const std::size_t first_arm = joints[1].position.x() < shift.x() ? 1 : 2, second_arm = 3 - first_arm;
  BOOST_TEST_REQUIRE(distance(joints[first_arm].position, Point(-1.5, 2, 3)) < 1e-12);
  BOOST_TEST_REQUIRE(distance(joints[second_arm].position, Point(1, 4.5, 3)) < 1e-12);

  // the weights: every vertex weighs most on its own bone's rig joint; each arm away from the bend on
  // its bone's rig joint alone, the two arms on two different rig joints
  const CGAL::Skinning_weights w = CGAL::skinning_weights(t.points, t.polygons, t.bones, t.joint_of_vertex);
  BOOST_TEST_REQUIRE(check_weights(w, t.points.size(), 3) == "");
  std::size_t on_first = 0, on_second = 0, blended = 0;
  for(std::size_t v = 0; v < t.points.size(); ++v)
  {
    BOOST_TEST(w.joints[v][0] == t.joint_of_vertex[v], "vertex " << v);
    on_first += w.joints[v][0] == first_arm ? 1 : 0;
    on_second += w.joints[v][0] == second_arm ? 1 : 0;
    const std::map<std::size_t, double> m = weights_of(w, v);
    blended += m.size() > 1 ? 1 : 0;
    const Point& c = t.ring_centre[v];
    if(c.x() < shift.x() - 0.8)
      BOOST_TEST((m == std::map<std::size_t, double>{{first_arm, 1.}}), "vertex " << v << " of the first arm");
    if(c.y() > shift.y() + 0.8)
      BOOST_TEST((m == std::map<std::size_t, double>{{second_arm, 1.}}), "vertex " << v << " of the second arm");
  }
  BOOST_TEST_MESSAGE("V: " << on_first << " vertices mostly on rig joint " << first_arm << ", " << on_second << " on rig joint "
                           << second_arm << ", " << t.points.size() - on_first - on_second << " on the root; " << blended << " blended");
  BOOST_TEST(on_first > t.points.size() / 3);
  BOOST_TEST(on_second > t.points.size() / 3);
  BOOST_TEST(blended > 0u); // the two arms blend into each other at the bend

  // BVH: root, then the two bones as its children, at its position (offset 0), each ending with an
  // End Site at its arm's tip
  std::ostringstream bvh;
  CGAL::write_bone_skeleton_BVH(bvh, t.bones);
  BOOST_TEST_MESSAGE("BVH of the V:\n" << bvh.str());
  const Bvh_file f = read_bvh(bvh.str());
  BOOST_TEST_REQUIRE(f.error == "");
  BOOST_TEST_REQUIRE(f.joints.size() == 3u);
  BOOST_TEST_REQUIRE(f.values.size() == 12u);
  BOOST_TEST((f.joints[0].name == "root" && f.joints[0].parent == -1 && !f.joints[0].has_end_site));
  BOOST_TEST((f.values[0] == 1. && f.values[1] == 2. && f.values[2] == 3.));
  std::set<std::size_t> bones_seen;
  for(std::size_t i = 1; i < 3; ++i)
  {
    const Bvh_joint& j = f.joints[i];
    const std::size_t id = rig_id(j.name);
    BOOST_TEST_REQUIRE((id == 1 || id == 2), j.name);
    bones_seen.insert(id);
    BOOST_TEST(j.parent == 0);
    BOOST_TEST((j.offset == std::array<double, 3>{{0., 0., 0.}}), j.name << " is at the root");
    BOOST_TEST(j.has_end_site);
    const Point tip(f.values[0] + j.end_site[0], f.values[1] + j.end_site[1], f.values[2] + j.end_site[2]);
    BOOST_TEST(distance(tip, joints[id].position) < 1e-9, "the End Site of " << j.name << " is its arm's tip");
  }
  BOOST_TEST(bones_seen.size() == 2u);

  // glTF: nodes 1 and 2 are children of node 0, with translation 0, and bind at the root's position
  std::ostringstream out;
  CGAL::write_skinned_mesh_glTF(out, t.points, t.polygons, t.bones, w);
  const std::pair<std::string, std::string> chunks = glb_chunks(out.str());
  const std::string &json = chunks.first, &bin = chunks.second;
  BOOST_TEST_REQUIRE(!json.empty());
  BOOST_TEST(json.find("{\"name\":\"root\",\"translation\":[1,2,3],\"children\":[1,2]}") != std::string::npos, json);
  BOOST_TEST(json.find("{\"name\":\"bone_1\",\"translation\":[0,0,0]}") != std::string::npos, json);
  BOOST_TEST(json.find("{\"name\":\"bone_2\",\"translation\":[0,0,0]}") != std::string::npos, json);
  BOOST_TEST(json.find("\"joints\":[0,1,2]") != std::string::npos);
  BOOST_TEST_REQUIRE(bin.size() >= 64u * 3u);
  const std::size_t matrices_at = bin.size() - 64 * 3;
  for(std::size_t j = 0; j < 3; ++j)
    for(std::size_t c = 0; c < 3; ++c)
      BOOST_TEST(read_float(bin, matrices_at + 64 * j + 4 * (12 + c)) == -float(c + 1), "inverse bind matrix " << j);
}

// The star's six arms all leave the root: their first bones are six rig joints, children of the
// root, at the root's position, and each arm's inner vertex goes with its own.
BOOST_AUTO_TEST_CASE(the_arms_of_a_star_are_six_rig_joints)
{
  const Star_mesh star = star_mesh();
  const CGAL::Skinning_weights hard = CGAL::skinning_weights(star.points, star.polygons, star.bones, star.joint_of_vertex, 0.);
  std::set<std::size_t> inner;
  for(std::size_t a = 0; a < 6; ++a)
  {
    const std::size_t v = 1 + 2 * a, j = hard.joints[v][0];
    BOOST_TEST((weights_of(hard, v) == std::map<std::size_t, double>{{j, 1.}}));
    BOOST_TEST(j == star.joint_of_vertex[v]);
    BOOST_TEST_REQUIRE(j < star.bones.joints.size());
    BOOST_TEST(star.bones.joints[j].parent == 0);
    inner.insert(j);
  }
  BOOST_TEST(inner.size() == 6u);
  std::ostringstream bvh;
  CGAL::write_bone_skeleton_BVH(bvh, star.bones);
  const Bvh_file f = read_bvh(bvh.str());
  BOOST_TEST_REQUIRE(f.error == "");
  std::size_t at_root = 0, end_sites = 0;
  for(const Bvh_joint& j : f.joints)
  {
    if(j.parent == 0 && inner.count(rig_id(j.name)) && j.offset == std::array<double, 3>{{0., 0., 0.}})
      ++at_root;
    end_sites += j.has_end_site ? 1 : 0;
  }
  BOOST_TEST(at_root == 6u);
  BOOST_TEST(end_sites == 6u); // the six tips
}

BOOST_AUTO_TEST_SUITE_END()
