// Copyright (c) 2026 The Mesh_contraction_skeletonization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Tests of the skeleton: connectivity surgery (paper, Section 5) and embedding refinement
// (Section 6) on CGAL's meshes and on generated shapes with known answers: the mapping of input
// vertices to nodes, topology (components, cycles = genus, terminals), determinism, invariance,
// nodes inside the shape, thickness, and the agreement of the free function with the step API.

#define BOOST_TEST_MODULE Mesh_contraction_skeletonization skeleton
#include <boost/test/data/monomorphic.hpp>
#include <boost/test/data/test_case.hpp>
#include <boost/test/unit_test.hpp>

#include "mcs_test_compare.h"
#include "mcs_test_implicit_shapes.h"
#include "mcs_test_shapes.h"

#include <CGAL/Mesh_contraction_skeletonization.h>
#include <CGAL/Mesh_contraction_skeletonization/internal/Inside_oracle.h>
#include <CGAL/Mesh_contraction_skeletonization/internal/branch_merging.h>
#include <CGAL/Mesh_contraction_skeletonization/internal/embedding_refinement.h>
#include <CGAL/Mesh_contraction_skeletonization/internal/node_placement.h>
#include <CGAL/Mesh_contraction_skeletonization/internal/region_slicing.h>
#include <CGAL/Mesh_contraction_skeletonization/skeleton_structure.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Side_of_triangle_mesh.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <numeric>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace bdata = boost::unit_test::data;
using namespace mcs_test;
namespace internal = CGAL::Mesh_contraction_internal;

namespace {

typedef Skeletonization::Edge_collapse Edge_collapse;

/// Everything the step API produces for one mesh.
struct Pipeline
{
  std::unique_ptr<Mesh> mesh; // the skeletonization refers to it: keep its address stable
  std::unique_ptr<Skeletonization> skeletonization;
  Skeleton unrefined, refined;
  std::vector<Edge_collapse> collapses;
};

std::unique_ptr<Pipeline> run_pipeline(const Mesh& mesh)
{
  auto p = std::make_unique<Pipeline>();
  p->mesh = std::make_unique<Mesh>(mesh);
  p->skeletonization = std::make_unique<Skeletonization>(*p->mesh);
  p->skeletonization->contract_until_convergence();
  p->skeletonization->connectivity_surgery(p->unrefined);
  p->collapses = p->skeletonization->edge_collapses();
  p->skeletonization->refine_embedding(p->refined);
  return p;
}

double capsule_radius() { return 0.5; }
double capsule_length() { return 5.; }

/// CGAL's meshes (file names) and generated shapes ("gen:...") run once per process.
const Pipeline& pipeline(const std::string& name)
{
  static std::map<std::string, std::unique_ptr<Pipeline> > cache;
  auto it = cache.find(name);
  if(it != cache.end())
    return *it->second;
  Mesh mesh;
  if(name == "gen:torus")
    mesh = make_torus(2., 0.5, 64, 20);
  else if(name == "gen:double_torus")
    mesh = make_double_torus();
  else if(name == "gen:star3")
    mesh = make_star(3);
  else if(name == "gen:star5")
    mesh = make_star(5);
  else if(name == "gen:capsule")
    mesh = make_capsule(capsule_radius(), capsule_length(), 32);
  else if(name == "gen:c_shape")
    mesh = make_c_shape();
  else
    mesh = read_mesh(name);
  return *cache.emplace(name, run_pipeline(mesh)).first->second;
}

const std::vector<std::string> real_meshes = {"elephant.off", "eight.off", "knot.off", "elk.off", "bones.off", "femur.off", "homer.off",
                                              "hand.off", "dino.off", "camel.off", "man.off", "armadillo.off", "rotor.off"};
const std::vector<std::string> generated = {"gen:torus", "gen:double_torus", "gen:star3", "gen:star5", "gen:capsule",
                                            "gen:c_shape"};

std::vector<std::string> all_meshes()
{
  std::vector<std::string> all = real_meshes;
  all.insert(all.end(), generated.begin(), generated.end());
  return all;
}

/// Genus stated by issue 3 for CGAL's meshes (a check that our reading of the data is right).
const std::map<std::string, std::size_t> stated_genus = {{"eight.off", 2}, {"knot.off", 1}, {"elk.off", 1},
                                                         {"elephant.off", 3}, {"gen:torus", 1}, {"gen:double_torus", 2}};

/// Same nodes in the same order with the same vertices and edges, positions and radii within
/// `tolerance` ("" if so, else the first difference in words).
std::string same_up_to_rounding(const Skeleton& a, const Skeleton& b, double tolerance)
{
  if(num_vertices(a) != num_vertices(b) || num_edges(a) != num_edges(b))
    return "sizes differ: " + invariants(a).str() + " vs " + invariants(b).str();
  for(std::size_t k = 0; k < num_vertices(a); ++k)
  {
    const double d = std::sqrt(CGAL::squared_distance(a[k].point, b[k].point));
    if(!(d <= tolerance))
      return "node " + std::to_string(k) + " moved by " + std::to_string(d);
    if(a[k].vertices != b[k].vertices)
      return "node " + std::to_string(k) + " has different vertices";
    if(!(std::abs(a[k].radius - b[k].radius) <= tolerance))
      return "node " + std::to_string(k) + " has a different radius";
  }
  std::set<std::pair<std::size_t, std::size_t> > ea, eb;
  for(auto e : CGAL::make_range(boost::edges(a)))
    ea.insert(std::minmax(source(e, a), target(e, a)));
  for(auto e : CGAL::make_range(boost::edges(b)))
    eb.insert(std::minmax(source(e, b), target(e, b)));
  return ea == eb ? std::string() : std::string("edge sets differ");
}

/// Exact comparison: same nodes in the same order, same edges, same regions and radii.
std::string identical(const Skeleton& a, const Skeleton& b) { return same_up_to_rounding(a, b, 0.); }

/// Whether the regions of a hand-made skeleton hold each of the vertices 0, ..., count - 1 exactly once.
bool regions_hold_each_vertex_once(const internal::Index_skeleton& skeleton, int count)
{
  std::vector<int> all;
  for(const auto& r : skeleton.regions)
    all.insert(all.end(), r.begin(), r.end());
  std::sort(all.begin(), all.end());
  std::vector<int> expected(static_cast<std::size_t>(count));
  std::iota(expected.begin(), expected.end(), 0);
  return all == expected;
}

} // namespace

// =====================================================================================================
BOOST_AUTO_TEST_SUITE(real_meshes)

// Issue 3: every input vertex belongs to exactly one node, before and after refinement (junction
// merging must keep the mapping exact).
BOOST_DATA_TEST_CASE(every_vertex_mapped_exactly_once, bdata::make(all_meshes()), name)
{
  const Pipeline& p = pipeline(name);
  BOOST_TEST(check_partition(p.unrefined, *p.mesh) == "", name << " (unrefined)");
  BOOST_TEST(check_partition(p.refined, *p.mesh) == "", name << " (refined)");
}

// One skeleton component per mesh component (bones.off has 26).
BOOST_DATA_TEST_CASE(components_equal_mesh_components, bdata::make(all_meshes()), name)
{
  const Pipeline& p = pipeline(name);
  const std::size_t expected = number_of_components(*p.mesh);
  if(name == "bones.off")
    BOOST_TEST(expected == 26u);
  BOOST_TEST(invariants(p.unrefined).components == expected, name << ": unrefined " << invariants(p.unrefined).str());
  BOOST_TEST(invariants(p.refined).components == expected, name << ": refined " << invariants(p.refined).str());
}

// Homotopy (the tunnel rule of Section 5): independent cycles E - V + C = genus.
BOOST_DATA_TEST_CASE(cycles_equal_genus, bdata::make(all_meshes()), name)
{
  const Pipeline& p = pipeline(name);
  const std::size_t genus = total_genus(*p.mesh);
  const auto stated = stated_genus.find(name);
  if(stated != stated_genus.end())
    BOOST_TEST(genus == stated->second, name << ": the mesh's Euler characteristic gives genus " << genus);
  BOOST_TEST(invariants(p.unrefined).cycles == long(genus), name << ": unrefined " << invariants(p.unrefined).str());
  BOOST_TEST(invariants(p.refined).cycles == long(genus), name << ": refined " << invariants(p.refined).str());
  BOOST_TEST(p.skeletonization->statistics().forced_collapses == 0u);
  // the class's own genus count and cycle count, which the command-line tool's warning relies on
  BOOST_TEST(p.skeletonization->number_of_tunnels() == genus, name);
  BOOST_TEST(CGAL::number_of_independent_cycles(p.refined) == std::size_t(invariants(p.refined).cycles), name);
  BOOST_TEST(CGAL::number_of_independent_cycles(p.unrefined) == std::size_t(invariants(p.unrefined).cycles), name);
}

// CAD parts with holes through thick walls are where the local tunnel rule alone closes tunnels
// (CGAL's joint.off, genus 2, gave 1 cycle; cheese.off 41 of 133): the exact count of
// Tunnel_cocycles.h must step in there, and the whole pipeline must keep cycles = genus.
const std::vector<std::string> cad_parts = {"joint.off", "helmet.off", "couplingdown.off", "turbine.off", "cheese.off", "femur.off"};

BOOST_DATA_TEST_CASE(cad_parts_keep_their_tunnels, bdata::make(cad_parts), name)
{
  const Pipeline& p = pipeline(name);
  const std::size_t genus = total_genus(*p.mesh);
  const std::map<std::string, std::size_t> expected = {{"joint.off", 2}, {"helmet.off", 3}, {"couplingdown.off", 9},
                                                       {"turbine.off", 11}, {"cheese.off", 133}, {"femur.off", 2}};
  BOOST_TEST(genus == expected.at(name));
  BOOST_TEST(p.skeletonization->number_of_tunnels() == genus);
  BOOST_TEST(invariants(p.unrefined).cycles == long(genus), name << ": unrefined " << invariants(p.unrefined).str());
  BOOST_TEST(invariants(p.refined).cycles == long(genus), name << ": refined " << invariants(p.refined).str());
  BOOST_TEST(invariants(p.refined).components == 1u, name);
  BOOST_TEST(p.skeletonization->statistics().forced_collapses == 0u, name);
  // the count did the work: the local rule alone would have closed tunnels on these meshes
  BOOST_TEST(p.skeletonization->statistics().collapses_refused_to_keep_tunnels > 0u, name);
  BOOST_TEST(check_partition(p.refined, *p.mesh) == "", name);
}

// The surgery keeps cycles = genus whatever the positions it is given, because the count of
// Tunnel_cocycles.h does not rely on geometry: on the input positions (no contraction at all: the
// local rule alone closed joint.off's two tunnels this way), on jittered ones, and on uniformly
// random points, where nothing is short and the local rule has nothing to go on.
BOOST_DATA_TEST_CASE(surgery_keeps_the_genus_for_any_positions,
                     bdata::make(std::vector<std::string>{"gen:torus", "gen:double_torus", "eight.off", "knot.off",
                                                          "elephant.off", "joint.off", "helmet.off", "bones.off"})
                       * bdata::make(std::vector<int>{0, 1, 2}),
                     name, positions)
{
  const Pipeline& p = pipeline(name);
  const internal::Indexed_mesh m = indexed_mesh(*p.mesh);
  internal::Positions points = m.points;
  std::mt19937 random(7u);
  std::uniform_real_distribution<double> uniform(-1., 1.);
  const double diagonal = internal::bounding_box_diagonal(points);
  for(Eigen::Index i = 0; i < points.rows(); ++i)
    for(Eigen::Index c = 0; c < 3; ++c)
    {
      if(positions == 1)
        points(i, c) += 0.01 * diagonal * uniform(random);
      else if(positions == 2)
        points(i, c) = uniform(random);
    }
  internal::Connectivity_surgery surgery(m.faces, points, internal::Surgery_parameters());
  const internal::Surgery_result r = surgery.run();

  std::vector<int> parent(points.rows());
  for(std::size_t v = 0; v < parent.size(); ++v)
    parent[v] = int(v);
  for(const auto& e : r.edges)
    parent[std::size_t(internal::collapse_root(parent, e.first))] = internal::collapse_root(parent, e.second);
  long components = 0;
  for(int v : r.survivors)
    components += internal::collapse_root(parent, v) == v ? 1 : 0;
  const long cycles = long(r.edges.size()) - long(r.survivors.size()) + components;
  BOOST_TEST(cycles == long(total_genus(*p.mesh)), name << " positions " << positions << ": " << r.survivors.size()
                                                         << " nodes, " << r.edges.size() << " edges");
  BOOST_TEST(components == long(number_of_components(*p.mesh)), name << " positions " << positions);
  BOOST_TEST(r.forced_collapses == 0u, name << " positions " << positions);
  BOOST_TEST(r.killed_cycles == total_genus(*p.mesh), name << " positions " << positions);
  for(int v : r.node_of_vertex)
    BOOST_TEST(std::binary_search(r.survivors.begin(), r.survivors.end(), v));
}

BOOST_DATA_TEST_CASE(no_self_loops_or_parallel_edges, bdata::make(all_meshes()), name)
{
  const Pipeline& p = pipeline(name);
  for(const Skeleton* s : {&p.unrefined, &p.refined})
  {
    const Skeleton_invariants i = invariants(*s);
    BOOST_TEST(i.self_loops == 0u, name << ": " << i.str());
    BOOST_TEST(i.parallel_edges == 0u, name << ": " << i.str());
  }
}

// The recorded collapses replay the surgery: every vertex that is not a node's survivor is the
// source of exactly one collapse, no survivor ever is, each target is still alive when used, and
// following the collapses from any vertex ends at the node that lists it. Returns what is wrong ("":
// nothing).
std::string check_collapse_replay(const Mesh& mesh, const Skeletonization& skeletonization, const Skeleton& unrefined,
                                  const std::vector<Edge_collapse>& collapses)
{
  std::ostringstream problems;
  // the survivor of an unrefined node is the vertex whose contracted position is the node's
  std::map<Vertex, std::size_t> node_of;
  std::map<Vertex, std::size_t> survivor_node;
  for(std::size_t k = 0; k < num_vertices(unrefined); ++k)
    for(Vertex v : unrefined[k].vertices)
    {
      node_of[v] = k;
      if(skeletonization.contracted_point(v) == unrefined[k].point)
        survivor_node[v] = k;
    }
  std::map<Vertex, std::size_t> as_source;
  std::set<Vertex> removed;
  std::map<Vertex, Vertex> merged_into;
  std::size_t dead_targets = 0;
  for(const Edge_collapse& c : collapses)
  {
    ++as_source[c.source];
    if(removed.count(c.target))
      ++dead_targets;
    removed.insert(c.source);
    merged_into[c.source] = c.target;
  }
  if(dead_targets != 0)
    problems << dead_targets << " collapses into an already removed vertex; ";
  if(collapses.size() != mesh.number_of_vertices() - num_vertices(unrefined))
    problems << collapses.size() << " collapses for " << mesh.number_of_vertices() << " vertices and "
             << num_vertices(unrefined) << " nodes; ";
  std::size_t wrong = 0, twice = 0;
  for(Vertex v : mesh.vertices())
  {
    const auto s = as_source.find(v);
    const std::size_t times = s == as_source.end() ? 0 : s->second;
    if(times > 1)
      ++twice;
    Vertex end = v;
    for(auto m = merged_into.find(end); m != merged_into.end(); m = merged_into.find(end))
      end = m->second;
    if(removed.count(end) || !node_of.count(v) || node_of.at(v) != node_of.at(end)
       || unrefined[node_of.at(v)].point != skeletonization.contracted_point(end))
      ++wrong;
  }
  if(twice != 0)
    problems << twice << " vertices collapsed more than once; ";
  if(wrong != 0)
    problems << "for " << wrong << " vertices the collapses do not lead to their node's survivor; ";
  if(survivor_node.size() < num_vertices(unrefined))
    problems << survivor_node.size() << " survivors for " << num_vertices(unrefined) << " nodes; ";
  return problems.str();
}

BOOST_DATA_TEST_CASE(edge_collapses_cover_every_non_surviving_vertex, bdata::make(all_meshes()), name)
{
  const Pipeline& p = pipeline(name);
  BOOST_TEST(check_collapse_replay(*p.mesh, *p.skeletonization, p.unrefined, p.collapses) == "", name);
}

// Junction merging (Section 6), the merging of small terminals and of branches inside their
// junction's ball only unite whole regions: with the edge splits and the slices off, each refined
// node's vertices are the union of some unrefined nodes' vertices, and the node count drops by the
// number of nodes merged away. With them on (the default), each split and each slice adds one node,
// and each regular node joined into its chain's first node before the slicing removes one.
BOOST_DATA_TEST_CASE(junction_merging_keeps_regions_whole, bdata::make(all_meshes()), name)
{
  const Pipeline& p = pipeline(name);
  Skeletonization& s = *p.skeletonization;
  const std::size_t splits = s.statistics().edge_splits, slices = s.statistics().region_slices;
  const std::size_t spurs = s.statistics().merged_terminal_nodes + s.statistics().merged_branch_nodes;
  BOOST_TEST(s.statistics().merged_branch_nodes >= s.statistics().merged_branches);
  BOOST_TEST(num_vertices(p.refined) + s.statistics().junction_merges + spurs + s.statistics().joined_chain_nodes
                 == num_vertices(p.unrefined) + splits + slices,
             name);
  mcs_test::change_options(s, [&](CGAL::Mesh_contraction_skeletonization_options& o) { o.split_edges_leaving_the_mesh = false; });
  mcs_test::change_options(s, [&](CGAL::Mesh_contraction_skeletonization_options& o) { o.slice_long_regions = false; });
  Skeleton merged_only;
  s.refine_embedding(merged_only);
  mcs_test::change_options(s, [&](CGAL::Mesh_contraction_skeletonization_options& o) { o.split_edges_leaving_the_mesh = true; });
  mcs_test::change_options(s, [&](CGAL::Mesh_contraction_skeletonization_options& o) { o.slice_long_regions = true; });
  std::map<Vertex, std::size_t> unrefined_node;
  for(std::size_t k = 0; k < num_vertices(p.unrefined); ++k)
    for(Vertex v : p.unrefined[k].vertices)
      unrefined_node[v] = k;
  std::map<std::size_t, std::size_t> refined_of_unrefined;
  std::size_t split = 0;
  for(std::size_t k = 0; k < num_vertices(merged_only); ++k)
    for(Vertex v : merged_only[k].vertices)
    {
      const auto inserted = refined_of_unrefined.emplace(unrefined_node.at(v), k);
      if(!inserted.second && inserted.first->second != k)
        ++split;
    }
  BOOST_TEST(split == 0u, name << ": an unrefined region is split between refined nodes");
  BOOST_TEST(s.statistics().edge_splits == 0u);
  BOOST_TEST(num_vertices(merged_only) + s.statistics().junction_merges + s.statistics().merged_terminal_nodes
                 + s.statistics().merged_branch_nodes == num_vertices(p.unrefined),
             name << ": " << num_vertices(p.unrefined) << " nodes, " << s.statistics().junction_merges
                  << " merges, " << s.statistics().merged_terminal_nodes << " small terminals merged, "
                  << s.statistics().merged_branch_nodes << " branch nodes merged, " << num_vertices(merged_only)
                  << " refined nodes");
  // refining again with the splits gives the pipeline's skeleton back
  Skeleton again;
  s.refine_embedding(again);
  BOOST_TEST(identical(again, p.refined) == "", name);
  BOOST_TEST(s.statistics().edge_splits == splits);
  BOOST_TEST(s.statistics().region_slices == slices);
  BOOST_TEST(s.statistics().joined_chain_nodes + s.statistics().junction_merges + spurs <= num_vertices(p.unrefined));
}

// Issue 4: the refined skeleton lies inside the shape: every node (CGAL::Side_of_triangle_mesh),
// and >= 98% of points sampled along the edges on every mesh (edges that leave the mesh are split:
// split_edges_leaving_the_mesh()).
BOOST_DATA_TEST_CASE(refined_skeleton_inside_the_mesh, bdata::make(all_meshes()), name)
{
  const Pipeline& p = pipeline(name);
  const CGAL::Side_of_triangle_mesh<Mesh, K> side(*p.mesh);
  std::size_t outside_nodes = 0;
  for(auto n : CGAL::make_range(boost::vertices(p.refined)))
    if(side(p.refined[n].point) == CGAL::ON_UNBOUNDED_SIDE)
      ++outside_nodes;
  BOOST_TEST(outside_nodes == 0u, name << ": " << outside_nodes << " of " << num_vertices(p.refined) << " nodes outside");
  const std::vector<Point> samples = sample_skeleton(p.refined, 0.002 * bbox_diagonal(*p.mesh));
  std::size_t inside = 0;
  for(const Point& q : samples)
    if(side(q) != CGAL::ON_UNBOUNDED_SIDE)
      ++inside;
  const double fraction = double(inside) / double(samples.size());
  BOOST_TEST(fraction >= 0.98, name << ": " << 100. * fraction << "% of " << samples.size() << " edge samples inside");
  BOOST_TEST_MESSAGE(name << ": " << 100. * fraction << "% of edge samples inside");
}

// Thickness r_k (Section 8.1) is positive and finite for every node.
BOOST_DATA_TEST_CASE(radii_positive, bdata::make(all_meshes()), name)
{
  const Pipeline& p = pipeline(name);
  std::size_t bad = 0;
  for(auto n : CGAL::make_range(boost::vertices(p.refined)))
    if(!(p.refined[n].radius > 0.) || !std::isfinite(p.refined[n].radius))
      ++bad;
  BOOST_TEST(bad == 0u, name << ": " << bad << " nodes with a radius that is not a positive number");
}

BOOST_AUTO_TEST_SUITE_END()

// =====================================================================================================
BOOST_AUTO_TEST_SUITE(generated)

// Issue 3: a k-armed star has exactly k terminal nodes (and is a tree).
BOOST_DATA_TEST_CASE(star_has_k_terminals, bdata::make(std::vector<std::size_t>{3, 5}), k)
{
  const Pipeline& p = pipeline("gen:star" + std::to_string(k));
  for(const Skeleton* s : {&p.unrefined, &p.refined})
  {
    const Skeleton_invariants i = invariants(*s);
    BOOST_TEST(i.terminals == k, "star with " << k << " arms: " << i.str());
    BOOST_TEST(i.cycles == 0);
    BOOST_TEST(i.components == 1u);
  }
}

// A ball with 24 thin arms (a soma with its neurites, or a vessel tree's junction): the arms
// collapse long before the ball. Every arm ends in a terminal near its tip, no terminal region is
// too small to enclose a volume (a spur: see small_terminal_regions_are_merged), few terminals are
// left over, and the skeleton is a tree. (The mesher's output depends on the order of memory
// addresses, so the mesh differs slightly with what ran before: in a process of its own it has 20698
// vertices, 15 spurs merged and 2 branches inside their junction's ball, 41 -> 24 terminals; after
// the other generated shapes 20725 and none.)
BOOST_AUTO_TEST_CASE(thin_arms_on_a_ball_end_in_terminals)
{
  const std::size_t k = 24;
  const double arm_radius = 0.06, arm_length = 3.;
  const Mesh mesh = make_ball_with_thin_arms(k, arm_radius, arm_length, 0.04);
  Skeletonization s(mesh);
  Skeleton skeleton;
  s(skeleton);
  const Skeleton_invariants i = invariants(skeleton);
  BOOST_TEST(i.cycles == 0);
  BOOST_TEST(i.components == 1u);
  std::vector<Point> terminals;
  for(std::size_t n = 0; n < num_vertices(skeleton); ++n)
    if(degree(n, skeleton) == 1)
    {
      terminals.push_back(skeleton[n].point);
      BOOST_TEST(skeleton[n].vertices.size() >= 4u, "terminal " << n << " holds " << skeleton[n].vertices.size() << " vertices");
    }
  for(const Point& tip : thin_arm_tips(k, arm_length))
  {
    double nearest = std::numeric_limits<double>::infinity();
    for(const Point& t : terminals)
      nearest = std::min(nearest, std::sqrt(CGAL::squared_distance(t, tip)));
    BOOST_TEST(nearest < 4. * arm_radius, "arm tip " << tip << ": nearest terminal at " << nearest);
  }
  BOOST_TEST(terminals.size() <= k + k / 4, i.str());
}

// A vessel tree (four levels of bifurcating capsules, each level 0.6 times as thick as the one before:
// radii 0.15 down to 0.032, 18k vertices), a shape with a known answer: one terminal at each of the 8
// leaf ends and at the root's end, one junction at each of the 7 bifurcations, no cycle. Checked at
// full resolution and through a proxy of 4000 vertices (the fast path of a large mesh), where the
// leaves are 4 proxy edges across: a proxy that lost the thin end of a branch would lose terminals,
// and one that merged two bifurcations would lose a junction.
BOOST_AUTO_TEST_CASE(vessel_tree_has_a_node_at_every_bifurcation_and_end)
{
  const std::vector<Tree_branch> branches = vessel_tree_branches(4);
  const Mesh mesh = make_vessel_tree(branches, 0.012);
  std::vector<std::pair<Point, double> > ends{{branches.front().start, branches.front().radius}}, forks;
  for(const Tree_branch& b : branches)
  {
    bool leaf = true;
    for(const Tree_branch& c : branches)
      leaf = leaf && !(c.start == b.end);
    (leaf ? ends : forks).emplace_back(b.end, b.radius);
  }
  BOOST_TEST_REQUIRE(ends.size() == 9u);
  BOOST_TEST_REQUIRE(forks.size() == 7u);
  for(const std::size_t proxy : {std::size_t(0), std::size_t(4000)})
  {
    Skeletonization s(mesh);
    mcs_test::change_options(s, [&](CGAL::Mesh_contraction_skeletonization_options& o) { o.proxy_vertex_count = proxy; });
    BOOST_TEST(s.uses_proxy() == (proxy > 0));
    Skeleton skeleton;
    s(skeleton);
    const Skeleton_invariants i = invariants(skeleton);
    BOOST_TEST(i.terminals == ends.size(), "proxy " << proxy << ": " << i.str());
    BOOST_TEST(i.junctions == forks.size(), "proxy " << proxy << ": " << i.str());
    BOOST_TEST(i.cycles == 0);
    BOOST_TEST(i.components == 1u);
    BOOST_TEST(check_partition(skeleton, mesh) == "");
    // each end has a terminal, and each bifurcation a junction, within two radii of its branch
    const auto nearest = [&](const Point& p, bool terminal) {
      double best = std::numeric_limits<double>::infinity();
      for(std::size_t n = 0; n < num_vertices(skeleton); ++n)
        if(terminal ? degree(n, skeleton) == 1 : degree(n, skeleton) >= 3)
          best = std::min(best, std::sqrt(CGAL::squared_distance(skeleton[n].point, p)));
      return best;
    };
    for(const auto& e : ends)
      BOOST_TEST(nearest(e.first, true) < 2. * e.second, "proxy " << proxy << ": end " << e.first << ", nearest terminal at " << nearest(e.first, true));
    for(const auto& f : forks)
      BOOST_TEST(nearest(f.first, false) < 2. * f.second, "proxy " << proxy << ": fork " << f.first << ", nearest junction at " << nearest(f.first, false));
  }
}

// The rule itself, on a hand-made skeleton: a terminal node of fewer than 4 vertices goes into its
// neighbour (here a spur of one vertex on the centre, and a chain of two small nodes that goes
// away node by node); a terminal of 4 or more stays, and so does a component of two nodes.
BOOST_AUTO_TEST_CASE(small_terminal_regions_are_merged)
{
  internal::Index_skeleton skeleton;
  const std::vector<std::size_t> sizes = {10, 20, 4, 1, 2, 1, 1, 2};
  int next_vertex = 0;
  for(std::size_t k = 0; k < sizes.size(); ++k)
  {
    std::vector<int> region;
    for(std::size_t j = 0; j < sizes[k]; ++j)
      region.push_back(next_vertex++);
    skeleton.add_node(Eigen::RowVector3d(double(k), 0., 0.), region);
  }
  // 2 - 1 - 0 - 3, 0 - 4 - 5, and the separate pair 6 - 7
  skeleton.edges = {{0, 1}, {0, 3}, {0, 4}, {1, 2}, {4, 5}, {6, 7}};
  const std::size_t merged = internal::merge_small_terminals(skeleton);
  BOOST_TEST(merged == 3u);
  BOOST_TEST_REQUIRE(skeleton.number_of_nodes() == 5u);
  // the survivors keep their order and positions: old nodes 0, 1, 2, 6, 7
  const std::vector<double> x = {0., 1., 2., 6., 7.};
  for(std::size_t k = 0; k < 5; ++k)
    BOOST_TEST(skeleton.positions(static_cast<Eigen::Index>(k), 0) == x[k]);
  BOOST_TEST(skeleton.regions[0].size() == 10u + 1u + 2u + 1u);
  BOOST_TEST(skeleton.regions[2].size() == 4u);
  BOOST_TEST(skeleton.regions[3].size() == 1u);
  const std::vector<std::pair<int, int> > edges = {{0, 1}, {1, 2}, {3, 4}};
  BOOST_TEST((skeleton.edges == edges));
  BOOST_TEST(regions_hold_each_vertex_once(skeleton, next_vertex));
}

// A protrusion leaves the largest ball centred at its junction that fits in the shape: after the
// refinement no terminal branch (the nodes from a terminal to the first junction) stays inside its
// junction's ball (merge_branches_inside_junction_balls()), on every mesh.
BOOST_DATA_TEST_CASE(no_terminal_branch_inside_its_junction_ball, bdata::make(all_meshes()), name)
{
  const Pipeline& p = pipeline(name);
  const Skeleton& s = p.refined;
  const internal::Indexed_mesh indexed = indexed_mesh(*p.mesh);
  const internal::Inside_oracle oracle(indexed);
  const auto position = [&](std::size_t n) {
    return Eigen::RowVector3d(s[n].point.x(), s[n].point.y(), s[n].point.z());
  };
  std::size_t branches = 0;
  for(std::size_t t = 0; t < num_vertices(s); ++t)
  {
    if(degree(t, s) != 1)
      continue;
    std::vector<std::size_t> path(1, t);
    std::size_t previous = t, current = *boost::adjacent_vertices(t, s).first;
    while(degree(current, s) == 2)
    {
      path.push_back(current);
      auto a = boost::adjacent_vertices(current, s).first;
      const std::size_t next = *a != previous ? *a : *std::next(a);
      previous = current;
      current = next;
    }
    if(degree(current, s) < 3 || !oracle.is_inside(position(current)))
      continue;
    const double ball = oracle.distance_to_surface(position(current));
    double reach = 0.;
    for(std::size_t k : path)
      reach = std::max(reach, (position(k) - position(current)).norm());
    BOOST_TEST(reach >= (1. - 1e-9) * ball, name << ": the branch of terminal " << t << " reaches " << reach
                                                  << " from junction " << current << ", whose ball has radius " << ball);
    ++branches;
  }
  BOOST_TEST_MESSAGE(name << ": " << branches << " terminal branches checked");
}

// The rule itself, on a hand-made skeleton with a made-up shape: a ball of radius 10 at the origin
// and a thin arm of radius 2 where z > 25. From junction 0 at the origin: a branch that leaves the
// ball (kept), a nub inside it (merged, two nodes), and the arm to junction 7; from junction 7 two nubs
// inside the arm's ball: the shorter merges, then 7 has two edges left and the other nub is the arm's
// end (its branch now reaches back to the origin). A junction outside the shape merges nothing, nor
// does a path without a junction.
BOOST_AUTO_TEST_CASE(branches_inside_their_junction_ball_are_merged)
{
  struct Made_up_shape
  {
    bool is_inside(const Eigen::RowVector3d& p) const { return p(1) > -50.; }
    double distance_to_surface(const Eigen::RowVector3d& p) const { return p(2) > 25. ? 2. : std::max(0., 10. - p.norm()); }
  };
  const std::vector<Eigen::RowVector3d> positions = {
    {0, 0, 0},                                             // 0: junction
    {3, 0, 0}, {6, 0, 0}, {12, 0, 0},                      // 1-3: leaves the ball
    {0, 2, 0}, {0, 4, 0},                                  // 4-5: nub
    {0, 0, 15}, {0, 0, 30},                                // 6, 7: the arm, junction 7
    {1, 0, 30}, {0, 1.5, 30},                              // 8, 9: nubs of 7
    {0, -60, 0}, {0.1, -60, 0}, {-0.1, -60, 0}, {0, -60.1, 0}, // 10-13: junction outside, nubs
    {5, 5, 5}, {5.1, 5, 5}};                               // 14-15: a path
  internal::Index_skeleton skeleton;
  int next_vertex = 0;
  for(const Eigen::RowVector3d& p : positions)
  {
    std::vector<int> region;
    for(int j = 0; j < 5; ++j)
      region.push_back(next_vertex++);
    skeleton.add_node(p, region);
  }
  skeleton.edges = {{0, 1}, {0, 4}, {0, 6}, {1, 2}, {2, 3}, {4, 5}, {6, 7}, {7, 8}, {7, 9}, {10, 11}, {10, 12}, {10, 13}, {14, 15}};
  std::size_t nodes_removed = 0;
  const std::size_t merged = internal::merge_branches_inside_junction_balls(skeleton, Made_up_shape(), nodes_removed);
  BOOST_TEST(merged == 2u);
  BOOST_TEST(nodes_removed == 3u);
  // survivors in their order (old 0-3, 6, 7, 9-15), at their positions
  const std::vector<int> kept = {0, 1, 2, 3, 6, 7, 9, 10, 11, 12, 13, 14, 15};
  BOOST_TEST_REQUIRE(skeleton.number_of_nodes() == kept.size());
  for(std::size_t k = 0; k < kept.size(); ++k)
    BOOST_TEST((skeleton.positions.row(static_cast<Eigen::Index>(k)) == positions[static_cast<std::size_t>(kept[k])]), "node " << k);
  BOOST_TEST(skeleton.regions[0].size() == 15u); // the junction took the nub's two regions
  BOOST_TEST(skeleton.regions[5].size() == 10u); // junction 7 took one nub
  BOOST_TEST(skeleton.regions[6].size() == 5u);  // the other nub is the arm's end
  const std::vector<std::pair<int, int> > edges = {{0, 1}, {0, 4}, {1, 2}, {2, 3}, {4, 5}, {5, 6}, {7, 8}, {7, 9}, {7, 10}, {11, 12}};
  BOOST_TEST((skeleton.edges == edges));
  BOOST_TEST(regions_hold_each_vertex_once(skeleton, next_vertex));
}

// Flush branches, on a hand-made skeleton with a made-up shape: a ball of radius 10 at the origin
// (junction 0) and three terminal branches that leave it. Branch 1 maps to the middle of a flat 5 x 5
// grid of surface points at z = 10.5: flush with the grid around it (its points are no farther from
// the junction than their surroundings), merged. Branch 2 maps to a bump (its 3 x 3 points raised by
// 3, the middle one by 5) in a grid at z = -10.5: kept, also under noise along z of 0.1. Branch 3 is
// an arm whose points have no mesh neighbours outside it: kept. One point of the flat grid raised
// by 2 (0.2 ball radii, a spike of noise) does not make branch 1 a protrusion: the distances are
// averaged over one rings first.
BOOST_AUTO_TEST_CASE(branches_flush_with_the_surface_around_them_are_merged)
{
  struct Made_up_shape
  {
    bool is_inside(const Eigen::RowVector3d&) const { return true; }
    double distance_to_surface(const Eigen::RowVector3d& p) const { return std::max(0.5, 10. - p.norm()); }
  };
  const auto run = [](double bump_noise, double spike) {
    internal::Positions points(2 * 25 + 3, 3);
    std::vector<internal::Triangle> faces;
    // grid g (0: flat at z = 10.5, 1: bump at z = -10.5), point (i, j) at index 25 g + 5 i + j
    std::mt19937 random(7);
    std::normal_distribution<double> noise(0., 1.);
    for(int g = 0; g < 2; ++g)
      for(int i = 0; i < 5; ++i)
        for(int j = 0; j < 5; ++j)
        {
          const bool middle = i >= 1 && i <= 3 && j >= 1 && j <= 3;
          const double height = g == 1 && middle ? (i == 2 && j == 2 ? 5. : 3.) : 0.;
          double z = g == 0 ? 10.5 : -10.5 - height - bump_noise * noise(random);
          if(g == 0 && i == 2 && j == 2)
            z += spike;
          points.row(25 * g + 5 * i + j) = Eigen::RowVector3d(2. * (i - 2), 2. * (j - 2), z);
          if(i < 4 && j < 4)
          {
            const int a = 25 * g + 5 * i + j;
            faces.push_back({a, a + 5, a + 6});
            faces.push_back({a, a + 6, a + 1});
          }
        }
    for(int k = 0; k < 3; ++k)
      points.row(50 + k) = Eigen::RowVector3d(0., 40. + k, 0.);
    const internal::Vertex_adjacency mesh_adjacency(faces, static_cast<std::size_t>(points.rows()));
    std::vector<int> flat_middle, bump_middle, rest;
    for(int g = 0; g < 2; ++g)
      for(int i = 0; i < 5; ++i)
        for(int j = 0; j < 5; ++j)
          (i >= 1 && i <= 3 && j >= 1 && j <= 3 ? (g == 0 ? flat_middle : bump_middle) : rest).push_back(25 * g + 5 * i + j);
    internal::Index_skeleton skeleton;
    skeleton.add_node(Eigen::RowVector3d(0, 0, 0), rest);                   // 0: the junction
    skeleton.add_node(Eigen::RowVector3d(0, 0, 10.2), flat_middle);         // 1: flush
    skeleton.add_node(Eigen::RowVector3d(0, 0, -11), bump_middle);          // 2: the bump
    skeleton.add_node(Eigen::RowVector3d(0, 38, 0), std::vector<int>{50, 51, 52}); // 3: an arm
    skeleton.edges = {{0, 1}, {0, 2}, {0, 3}};
    std::size_t nodes_removed = 0;
    const std::size_t merged = internal::merge_flush_branches(skeleton, Made_up_shape(), points, mesh_adjacency,
                                                              internal::flush_branch_height, nodes_removed);
    BOOST_TEST(regions_hold_each_vertex_once(skeleton, 53));
    return std::make_pair(merged, skeleton);
  };
  for(double bump_noise : {0., 0.1})
  {
    const auto result = run(bump_noise, 0.);
    BOOST_TEST(result.first == 1u, "bump noise " << bump_noise);
    BOOST_TEST_REQUIRE(result.second.number_of_nodes() == 3u);
    BOOST_TEST((result.second.positions.row(1) == Eigen::RowVector3d(0, 0, -11))); // the bump's node is kept
    BOOST_TEST(result.second.regions[0].size() == 32u + 9u);                      // the flush branch joined 0
    const std::vector<std::pair<int, int> > edges = {{0, 1}, {0, 2}};
    BOOST_TEST((result.second.edges == edges));
  }
  BOOST_TEST(run(0., 2.).first == 1u); // one point raised by 0.2 ball radii (a spike of noise): still flush
}

// Round ends, on a hand-made skeleton with a made-up shape: a ball of radius 10 at the origin with an
// arm of radius 2 along +x from x = 10 to 40. A path 0-1-2-3 from the arm's end (x = 38) through the
// ball's centre (node 2) to the ball's far side (node 3, x = -9), each region 5 points at its node's
// own spot on the surface. Node 3's surface lies inside node 2's ball: merged into 2, which becomes
// the end. The arm's end (node 0) lies 8 from node 1 (ball radius 2): kept.
BOOST_AUTO_TEST_CASE(round_ends_inside_an_inner_ball_are_merged)
{
  struct Made_up_shape
  {
    bool is_inside(const Eigen::RowVector3d&) const { return true; }
    double distance_to_surface(const Eigen::RowVector3d& p) const { return p(0) > 10. ? 2. : std::max(0., 10. - p.norm()); }
  };
  const std::vector<Eigen::RowVector3d> positions = {{38, 0, 0}, {30, 0, 0}, {0, 0, 0}, {-9, 0, 0}};
  // the surface points of each region: the arm's end cap, a band of the arm, the ball's equator,
  // the ball's far cap
  const std::vector<std::vector<Eigen::RowVector3d> > surface = {
    {{40, 0, 0}, {38, 2, 0}, {38, -2, 0}, {38, 0, 2}, {38, 0, -2}},
    {{30, 2, 0}, {30, -2, 0}, {30, 0, 2}, {30, 0, -2}, {31, 2, 0}},
    {{0, 10, 0}, {0, -10, 0}, {0, 0, 10}, {0, 0, -10}, {6, 8, 0}},
    {{-10, 0, 0}, {-9.5, 3, 0}, {-9.5, -3, 0}, {-9.5, 0, 3}, {-9.5, 0, -3}}};
  internal::Index_skeleton skeleton;
  internal::Positions points(20, 3);
  int next_vertex = 0;
  for(std::size_t k = 0; k < positions.size(); ++k)
  {
    std::vector<int> region;
    for(const Eigen::RowVector3d& q : surface[k])
    {
      points.row(next_vertex) = q;
      region.push_back(next_vertex++);
    }
    skeleton.add_node(positions[k], region);
  }
  skeleton.edges = {{0, 1}, {1, 2}, {2, 3}};
  std::size_t nodes_removed = 0;
  const std::size_t merged =
    internal::merge_ends_inside_inner_balls(skeleton, Made_up_shape(), points, internal::round_end_tolerance, nodes_removed);
  BOOST_TEST(merged == 1u);
  BOOST_TEST(nodes_removed == 1u);
  BOOST_TEST_REQUIRE(skeleton.number_of_nodes() == 3u);
  for(std::size_t k = 0; k < 3; ++k)
    BOOST_TEST((skeleton.positions.row(static_cast<Eigen::Index>(k)) == positions[k]), "node " << k);
  BOOST_TEST(skeleton.regions[2].size() == 10u);
  const std::vector<std::pair<int, int> > edges = {{0, 1}, {1, 2}};
  BOOST_TEST((skeleton.edges == edges));
  BOOST_TEST(regions_hold_each_vertex_once(skeleton, next_vertex));
}

// The skeleton of a torus is its core circle: every node and edge sample near it (within a quarter
// of the tube radius), and the circle covered (every point of the circle near the skeleton).
BOOST_AUTO_TEST_CASE(torus_skeleton_is_the_core_circle)
{
  const double R = 2., r = 0.5;
  const Pipeline& p = pipeline("gen:torus");
  double worst = 0.;
  for(const Point& q : sample_skeleton(p.refined, 0.01))
  {
    const double rho = std::sqrt(q.x() * q.x() + q.y() * q.y());
    worst = std::max(worst, std::sqrt((rho - R) * (rho - R) + q.z() * q.z()));
  }
  BOOST_TEST(worst <= 0.25 * r, "a skeleton point is " << worst / r << " tube radii from the core circle");
  const std::vector<Point> samples = sample_skeleton(p.refined, 0.01);
  double gap = 0.;
  for(int i = 0; i < 360; ++i)
  {
    const Point c(R * std::cos(i * pi / 180.), R * std::sin(i * pi / 180.), 0.);
    double best = 1e300;
    for(const Point& q : samples)
      best = std::min(best, std::sqrt(CGAL::squared_distance(c, q)));
    gap = std::max(gap, best);
  }
  BOOST_TEST(gap <= 0.25 * r, "a point of the core circle is " << gap / r << " tube radii from the skeleton");
}

// Radius on a capsule of known radius r: positive everywhere, and r within 10% at the nodes of the
// cylindrical part (away from the caps by more than r). A node's region there is a band of the
// cylinder of height ~ the node spacing s, so the mean distance is about sqrt(r^2 + s^2 / 12): for
// the spacing of this mesh (s < r) within 4% of r; 10% leaves room for a node slightly off the axis.
BOOST_AUTO_TEST_CASE(capsule_radius_is_the_tube_radius)
{
  const double r = capsule_radius(), half = 0.5 * capsule_length();
  const Pipeline& p = pipeline("gen:capsule");
  std::size_t checked = 0;
  for(auto n : CGAL::make_range(boost::vertices(p.refined)))
  {
    const Point& q = p.refined[n].point;
    const double radius = p.refined[n].radius;
    BOOST_TEST(radius > 0.);
    const double axis_distance = std::sqrt(q.x() * q.x() + q.y() * q.y());
    BOOST_TEST(axis_distance <= 0.05 * r, "node at " << q << " is " << axis_distance / r << " radii off the axis");
    if(std::abs(q.z()) < half - r)
    {
      ++checked;
      BOOST_TEST(std::abs(radius - r) <= 0.1 * r, "node at z = " << q.z() << ": radius " << radius << ", tube radius " << r);
    }
  }
  BOOST_TEST(checked >= 3u, "only " << checked << " nodes on the cylindrical part");
}

// A sphere's medial axis is its centre. A UV sphere's contraction runs towards its polar axis, and
// without the two round-part rules the skeleton was a line from pole to pole (the UV sphere of CGAL's
// data set: 14 nodes, the farthest 0.9 radii from the centre). With them it is one node at the
// centre, and so it stays under noise of 0.5 mean edge lengths along the normals (before: a line in
// a direction the noise decided, 12-26% of the diagonal from the clean skeleton on the data set's
// spheres). The round-end rule alone already keeps every node near this sphere's centre. A prolate
// spheroid 1.5 : 1 : 1 is no ball: it keeps a line along its long axis (its medial segment reaches
// 0.83 minor radii from the centre). A capsule keeps both ends (the ball at a cap's centre holds the
// cap, but the tube behind it is as thick: no bulb): a terminal in each cap, between its centre and
// its pole.
BOOST_AUTO_TEST_CASE(a_sphere_shrinks_to_its_centre_and_a_capsule_keeps_its_ends)
{
  const double R = 1.;
  const auto farthest_from_centre = [](const Skeleton& g) {
    double d = 0.;
    for(auto n : CGAL::make_range(boost::vertices(g)))
      d = std::max(d, std::sqrt(CGAL::to_double((g[n].point - CGAL::ORIGIN).squared_length())));
    return d;
  };
  const Mesh sphere = make_sphere(R, 48, 24);
  const std::unique_ptr<Pipeline> p = run_pipeline(sphere);
  BOOST_TEST(num_vertices(p->refined) == 1u);
  BOOST_TEST(farthest_from_centre(p->refined) <= 0.02 * R);
  BOOST_TEST(p->refined[0].vertices.size() == num_vertices(sphere));
  BOOST_TEST(std::abs(p->refined[0].radius - R) <= 0.02 * R);
  Skeletonization& s = *p->skeletonization;
  mcs_test::change_options(s, [&](CGAL::Mesh_contraction_skeletonization_options& o) { o.collapse_round_components = false; });
  Skeleton round_ends_only;
  s.refine_embedding(round_ends_only);
  mcs_test::change_options(s, [&](CGAL::Mesh_contraction_skeletonization_options& o) { o.merge_round_ends = false; });
  Skeleton without;
  s.refine_embedding(without);
  mcs_test::change_options(s, [&](CGAL::Mesh_contraction_skeletonization_options& o) { o.merge_round_ends = true; });
  mcs_test::change_options(s, [&](CGAL::Mesh_contraction_skeletonization_options& o) { o.collapse_round_components = true; });
  BOOST_TEST(farthest_from_centre(round_ends_only) <= 0.15 * R, num_vertices(round_ends_only) << " nodes");
  BOOST_TEST(farthest_from_centre(without) > 0.5 * R, "without the rules: " << num_vertices(without) << " nodes");
  for(unsigned seed : {1u, 2u, 3u})
  {
    const std::unique_ptr<Pipeline> noisy = run_pipeline(with_normal_noise(sphere, 0.5, seed));
    BOOST_TEST(num_vertices(noisy->refined) == 1u, "noise seed " << seed);
    BOOST_TEST(farthest_from_centre(noisy->refined) <= 0.05 * R, "noise seed " << seed);
  }
  const std::unique_ptr<Pipeline> spheroid =
    run_pipeline(transformed(sphere, [](const Point& q) { return Point(q.x(), q.y(), 1.5 * q.z()); }));
  double z_low = 0., z_high = 0.;
  for(auto n : CGAL::make_range(boost::vertices(spheroid->refined)))
  {
    z_low = std::min(z_low, spheroid->refined[n].point.z());
    z_high = std::max(z_high, spheroid->refined[n].point.z());
  }
  BOOST_TEST(num_vertices(spheroid->refined) >= 2u);
  BOOST_TEST((z_low <= -0.4 * R && z_high >= 0.4 * R), "the spheroid's skeleton spans z in [" << z_low << ", " << z_high << "]");

  const double r = capsule_radius(), half = 0.5 * capsule_length();
  const Skeleton& capsule = pipeline("gen:capsule").refined;
  std::vector<double> ends;
  for(auto n : CGAL::make_range(boost::vertices(capsule)))
    if(degree(n, capsule) == 1)
      ends.push_back(capsule[n].point.z());
  BOOST_TEST_REQUIRE(ends.size() == 2u);
  std::sort(ends.begin(), ends.end());
  BOOST_TEST((ends[0] <= -half && ends[0] >= -half - r), "south end at z = " << ends[0]);
  BOOST_TEST((ends[1] >= half && ends[1] <= half + r), "north end at z = " << ends[1]);
}

// Two linked rings in one file (a chain's links, a vessel looping through another): two components
// of genus 1 each, 1 tube diameter apart where they pass through each other. The skeleton is two
// loops, one per ring: every sample within a quarter tube radius of its ring's core circle, every
// point of both core circles near the skeleton, and every input vertex mapped to a node of its own
// ring's loop (the surgery and the merges never join the components). Run in a random frame, since
// the rings' own axes are the coordinate axes.
BOOST_AUTO_TEST_CASE(linked_rings_give_one_loop_each)
{
  const double R = 2., r = 0.5;
  std::vector<Point> points, second_points;
  std::vector<Index_triangle> triangles, second_triangles;
  const Mesh ring = make_torus(R, r, 64, 20);
  mesh_to_arrays(ring, points, triangles);
  // the second ring: core circle in the xz plane through the first ring's hole, centred at (R, 0, 0)
  mesh_to_arrays(transformed(ring, [R](const Point& q) { return Point(q.x() + R, q.z(), q.y()); }),
                 second_points, second_triangles);
  const std::size_t first_size = points.size();
  points.insert(points.end(), second_points.begin(), second_points.end());
  for(const Index_triangle& t : second_triangles)
    triangles.push_back({t[0] + first_size, t[2] + first_size, t[1] + first_size}); // y <-> z mirrors: reverse
  const Similarity frame = random_rotation(7);
  const std::unique_ptr<Pipeline> p = run_pipeline(transformed(mesh_from_arrays(points, triangles), frame));
  const Skeleton& g = p->refined;
  const Skeleton_invariants i = invariants(g);
  BOOST_TEST(i.components == 2u, i.str());
  BOOST_TEST(i.cycles == 2, i.str());
  BOOST_TEST(i.terminals == 0u, i.str());
  // distance from q (input frame) to the core circle of ring 0 or 1
  const auto core_distance = [R](const Point& q, int ring) {
    const double a = ring == 0 ? q.x() : q.x() - R, b = ring == 0 ? q.y() : q.z(), off = ring == 0 ? q.z() : q.y();
    const double rho = std::sqrt(a * a + b * b);
    return std::sqrt((rho - R) * (rho - R) + off * off);
  };
  const std::vector<Point> samples = sample_skeleton(g, 0.01);
  double worst = 0.;
  for(const Point& q : samples)
  {
    const Point back = frame.inverse(q);
    worst = std::max(worst, std::min(core_distance(back, 0), core_distance(back, 1)));
  }
  BOOST_TEST(worst <= 0.25 * r, "a skeleton point is " << worst / r << " tube radii from both core circles");
  double gap = 0.;
  for(int ring = 0; ring < 2; ++ring)
    for(int k = 0; k < 360; ++k)
    {
      const double c = R * std::cos(k * pi / 180.), s = R * std::sin(k * pi / 180.);
      const Point on_core = frame(ring == 0 ? Point(c, s, 0.) : Point(R + c, 0., s));
      double best = 1e300;
      for(const Point& q : samples)
        best = std::min(best, std::sqrt(CGAL::squared_distance(on_core, q)));
      gap = std::max(gap, best);
    }
  BOOST_TEST(gap <= 0.25 * r, "a point of a core circle is " << gap / r << " tube radii from the skeleton");
  std::vector<std::size_t> component(num_vertices(g));
  boost::connected_components(g, component.data());
  std::set<std::size_t> ring_components[2];
  std::size_t mapped = 0;
  for(auto n : CGAL::make_range(boost::vertices(g)))
    for(auto v : g[n].vertices)
    {
      ring_components[static_cast<std::size_t>(v) < first_size ? 0 : 1].insert(component[n]);
      ++mapped;
    }
  BOOST_TEST(mapped == points.size());
  BOOST_TEST(ring_components[0].size() == 1u);
  BOOST_TEST(ring_components[1].size() == 1u);
  BOOST_TEST(*ring_components[0].begin() != *ring_components[1].begin());
}

// A needle: a capsule 250 diameters long whose triangles are 8 times longer along it than across
// (cylinders from CAD, hair, a vessel segment). One path from one end to the other in a random
// frame: no cycle, two terminals, every sample within a tenth of a radius of the axis, and the ends
// within a radius of the cap centres (the capsule above: between the centre and the pole).
BOOST_AUTO_TEST_CASE(a_needle_is_one_path_along_its_axis)
{
  const double r = 0.01, length = 5.;
  const Mesh needle = make_capsule(r, length, 16, 160); // bands 0.031 long, 0.0039 around
  const Similarity frame = random_rotation(11);
  const std::unique_ptr<Pipeline> p = run_pipeline(transformed(needle, frame));
  const Skeleton& g = p->refined;
  const Skeleton_invariants i = invariants(g);
  BOOST_TEST(i.components == 1u, i.str());
  BOOST_TEST(i.cycles == 0, i.str());
  BOOST_TEST(i.terminals == 2u, i.str());
  BOOST_TEST(i.junctions == 0u, i.str());
  double worst = 0.;
  for(const Point& q : sample_skeleton(g, 0.01))
  {
    const Point back = frame.inverse(q);
    worst = std::max(worst, std::sqrt(back.x() * back.x() + back.y() * back.y()));
  }
  BOOST_TEST(worst <= 0.1 * r, "a skeleton point is " << worst / r << " radii off the axis");
  std::vector<double> ends;
  for(auto n : CGAL::make_range(boost::vertices(g)))
    if(degree(n, g) == 1)
      ends.push_back(frame.inverse(g[n].point).z());
  BOOST_TEST_REQUIRE(ends.size() == 2u);
  std::sort(ends.begin(), ends.end());
  const double half = 0.5 * length;
  BOOST_TEST((ends[0] <= -half + r && ends[0] >= -half - r), "south end at z = " << ends[0]);
  BOOST_TEST((ends[1] >= half - r && ends[1] <= half + r), "north end at z = " << ends[1]);
}

BOOST_AUTO_TEST_SUITE_END()

// =====================================================================================================
BOOST_AUTO_TEST_SUITE(invariance)

// Issue 3: deterministic: the same input gives bit-identical output (node order included) twice.
BOOST_DATA_TEST_CASE(same_output_twice, bdata::make(std::vector<std::string>{"elephant.off", "bones.off", "gen:star5"}), name)
{
  const Pipeline& first = pipeline(name);
  const std::unique_ptr<Pipeline> second = run_pipeline(*first.mesh);
  BOOST_TEST(identical(first.unrefined, second->unrefined) == "", name << " (unrefined)");
  BOOST_TEST(identical(first.refined, second->refined) == "", name << " (refined)");
  bool same_collapses = first.collapses.size() == second->collapses.size();
  for(std::size_t i = 0; same_collapses && i < first.collapses.size(); ++i)
  {
    // the copy of the mesh has the same vertex indices
    same_collapses = first.collapses[i].source == second->collapses[i].source
                     && first.collapses[i].target == second->collapses[i].target;
  }
  BOOST_TEST(same_collapses, name << ": the collapse sequences differ");
}

// Issue 3: a shuffled vertex and face order gives the identical skeleton up to relabelling: node
// positions equal bit for bit, edges equal through their end positions, regions through the input
// positions of their vertices. CGAL's cow.off has two vertices at the same position: their order
// must not come from the file either.
BOOST_DATA_TEST_CASE(identical_skeleton_for_shuffled_order,
                     bdata::make(std::vector<std::string>{"elephant.off", "bones.off", "gen:torus", "cow.off"})
                       * bdata::make(std::vector<unsigned>{1u, 2u}),
                     name, seed)
{
  const Pipeline& reference = pipeline(name);
  const Shuffled_mesh shuffle = shuffled(*reference.mesh, seed);
  const std::unique_ptr<Pipeline> p = run_pipeline(shuffle.mesh);
  const Canonical_skeleton a = canonical(reference.unrefined, *reference.mesh), b = canonical(p->unrefined, *p->mesh);
  BOOST_TEST((a == b), name << " shuffled (seed " << seed << "), unrefined: " << first_difference(a, b));
  const Canonical_skeleton c = canonical(reference.refined, *reference.mesh), d = canonical(p->refined, *p->mesh);
  BOOST_TEST((c == d), name << " shuffled (seed " << seed << "), refined: " << first_difference(c, d));
}

Similarity in_diagonals(Similarity similarity, double diagonal)
{
  for(double& c : similarity.translation) // translations are given in diagonals
    c *= diagonal;
  return similarity;
}

// Issue 4: rotation, uniform scaling and translation change nothing but rounding. Every step runs in
// the shape's own frame (internal/Canonical_frame.h), so a similar copy gives the same skeleton: the
// same nodes in the same order, the same regions and edges, and positions and radii that differ only
// by the rounding of the transformation and its inverse (1e-9 of the diagonal here; without the
// frame, elephant's rotated skeleton moved by 0.89% and femur's by 4.2%). CGAL's pipe.off has several
// farthest vertices within rounding of each other: the frame is then the candidate whose sorted
// canonical coordinates come first (without that rule, a rotated pipe's skeleton moved by 27% of the
// diagonal). A copy 1000 diagonals from the origin (a georeferenced scan) too: with the frame's origin
// a plain mean of the vertices, its rounding moved the nodes of the dino and homer (by less than 1e-6 of
// the diagonal) and of the femur (0.16%), and took a node from pipe.off's skeleton. And a mirror image
// (its faces reversed, so that they face out): its skeleton is the mirror image of the original's,
// since the frame takes the handedness whose canonical coordinates come first (with a right-handed
// frame always, the mirrored femur's skeleton was 4.9% of the diagonal off).
BOOST_DATA_TEST_CASE(skeleton_under_similarity,
                     bdata::make(std::vector<std::string>{"elephant.off", "dino.off", "homer.off", "femur.off", "pipe.off"})
                       * bdata::make(std::vector<Similarity>{uniform_scaling(1e-3), uniform_scaling(1e3), uniform_scaling(1e-120),
                                                             uniform_scaling(1e120), random_rotation(1),
                                                             random_rotation(7), translation(2.5, -1.5, 4.),
                                                             translation(1e3, -2e3, 1.5e3), random_reflection(3)}),
                     name, transform)
{
  const Pipeline& reference = pipeline(name);
  const double diagonal = bbox_diagonal(*reference.mesh);
  const Similarity similarity = in_diagonals(transform, diagonal);
  Mesh moved = transformed(*reference.mesh, similarity);
  if(similarity.is_reflection())
    CGAL::Polygon_mesh_processing::reverse_face_orientations(moved);
  const std::unique_ptr<Pipeline> p = run_pipeline(moved);
  const auto back = [&similarity](Skeleton s) {
    for(auto v : CGAL::make_range(boost::vertices(s)))
    {
      s[v].point = similarity.inverse(s[v].point);
      s[v].radius /= similarity.scale;
    }
    return s;
  };
  const std::string refined = same_up_to_rounding(reference.refined, back(p->refined), 1e-9 * diagonal);
  const std::string unrefined = same_up_to_rounding(reference.unrefined, back(p->unrefined), 1e-9 * diagonal);
  BOOST_TEST(refined == "", name << ", " << transform << " (refined): " << refined);
  BOOST_TEST(unrefined == "", name << ", " << transform << " (unrefined): " << unrefined);
}

// A shape with symmetries has no well-defined frame (its farthest vertex is not unique: the generated
// torus has many), so a rotated copy can be computed in another frame and differs by floating-point
// amplification (Canonical_frame.h). The topology must still not change, and the geometry little:
// regression guard at 2% of the diagonal.
BOOST_DATA_TEST_CASE(symmetric_shape_under_similarity,
                     bdata::make(std::vector<Similarity>{uniform_scaling(1e-3), random_rotation(1), translation(2.5, -1.5, 4.)}),
                     transform)
{
  const Pipeline& reference = pipeline("gen:torus");
  const double diagonal = bbox_diagonal(*reference.mesh);
  const Similarity similarity = in_diagonals(transform, diagonal);
  const std::unique_ptr<Pipeline> p = run_pipeline(transformed(*reference.mesh, similarity));
  const Skeleton refined = map_positions(p->refined, [&similarity](const Point& q) { return similarity.inverse(q); });
  const Hausdorff_result h = skeleton_hausdorff(reference.refined, refined, 1e-3 * diagonal);
  BOOST_TEST(h.distance < 2e-2 * diagonal, transform << ": " << h.explain(diagonal));
  BOOST_TEST(invariants(refined).cycles == invariants(reference.refined).cycles);
  BOOST_TEST(invariants(refined).components == invariants(reference.refined).components);
}

// Noise insensitivity (the paper's claim): Gaussian noise of 0.5 mean edge lengths along the normals
// keeps the topology, and moves the skeleton little. Issue 4's target (< 2% of the diagonal) is
// measured by the benchmark (RESULTS.md) and is NOT met yet: parts only a few noise amplitudes
// thick (in one noisy copy of the elephant, a tusk) disappear and junctions rearrange, while the mean
// distance stays below 1% on most meshes. This test is the regression guard at 6% of the diagonal.
BOOST_DATA_TEST_CASE(skeleton_under_normal_noise, bdata::make(std::vector<std::string>{"elephant.off", "dino.off"}), name)
{
  const Pipeline& reference = pipeline(name);
  const double diagonal = bbox_diagonal(*reference.mesh);
  const std::unique_ptr<Pipeline> p = run_pipeline(with_normal_noise(*reference.mesh, 0.5, 2026));
  const Hausdorff_result h = skeleton_hausdorff(reference.refined, p->refined, 1e-3 * diagonal);
  BOOST_TEST(invariants(p->refined).cycles == invariants(reference.refined).cycles);
  BOOST_TEST(invariants(p->refined).components == invariants(reference.refined).components);
  BOOST_TEST(h.distance < 6e-2 * diagonal, name << " with noise: " << h.explain(diagonal) << "; skeletons "
                                                << invariants(reference.refined).str() << " and "
                                                << invariants(p->refined).str());
}

BOOST_AUTO_TEST_SUITE_END()

// =====================================================================================================
BOOST_AUTO_TEST_SUITE(refinement)

// The refinement's inside test (ray parity, each ray walking the AABB tree with our own tests in double
// precision) gives CGAL's exact Side_of_triangle_mesh answer on meshes that do not intersect
// themselves: at points just inside and just outside every vertex (along its normal, a tenth of its
// shortest edge away), where rays pass close to many faces, and at points spread over the bounding box.
BOOST_DATA_TEST_CASE(inside_test_agrees_with_side_of_triangle_mesh,
                     bdata::make(std::vector<std::string>{"elephant.off", "eight.off", "knot.off", "rotor.off", "gen:torus",
                                                          "gen:c_shape", "gen:star5"}),
                     name)
{
  const Mesh& mesh = *pipeline(name).mesh;
  const internal::Inside_oracle oracle(indexed_mesh(mesh));
  const CGAL::Side_of_triangle_mesh<Mesh, K> side(mesh);
  std::vector<Point> points;
  for(Vertex v : mesh.vertices())
  {
    const Vector normal = CGAL::Polygon_mesh_processing::compute_vertex_normal(v, mesh);
    if(normal == CGAL::NULL_VECTOR)
      continue;
    double shortest = std::numeric_limits<double>::infinity();
    for(auto h : CGAL::halfedges_around_target(mesh.halfedge(v), mesh))
      shortest = std::min(shortest, std::sqrt(CGAL::squared_distance(mesh.point(v), mesh.point(mesh.source(h)))));
    for(double sign : {-1., 1.})
      points.push_back(mesh.point(v) + normal * (sign * 0.1 * shortest));
  }
  const CGAL::Bbox_3 box = CGAL::Polygon_mesh_processing::bbox(mesh);
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(0., 1.);
  for(int k = 0; k < 2000; ++k)
    points.emplace_back(box.xmin() + unit(random) * (box.xmax() - box.xmin()), box.ymin() + unit(random) * (box.ymax() - box.ymin()),
                        box.zmin() + unit(random) * (box.zmax() - box.zmin()));
  std::size_t compared = 0, inside = 0, disagreements = 0;
  for(const Point& q : points)
  {
    const CGAL::Bounded_side exact = side(q);
    if(exact == CGAL::ON_BOUNDARY)
      continue;
    const bool ours = oracle.is_inside(Eigen::RowVector3d(q.x(), q.y(), q.z()));
    ++compared;
    inside += ours ? 1 : 0;
    if(ours != (exact == CGAL::ON_BOUNDED_SIDE) && ++disagreements <= 3)
      BOOST_TEST_MESSAGE(name << ": at " << q << " ours says " << (ours ? "inside" : "outside"));
  }
  BOOST_TEST_MESSAGE(name << ": " << compared << " points, " << inside << " inside, " << disagreements << " disagreements");
  BOOST_TEST(disagreements == 0u, name << ": " << disagreements << " of " << compared << " points on the other side");
  // both sides are represented, so the comparison says something
  BOOST_TEST(inside > compared / 10, name << ": " << inside << " of " << compared << " inside");
  BOOST_TEST(compared - inside > compared / 10, name << ": " << compared - inside << " of " << compared << " outside");
}

// The paper admits that centring a node at its region's boundary displacements can leave it outside
// a C-shaped cross-section; ours moves such a node back inside. Forced case: one node whose region
// is the whole C-shaped tube, placed at the region's centre of mass, which is outside the tube.
BOOST_AUTO_TEST_CASE(node_outside_a_c_shape_is_moved_inside)
{
  const double tube_radius = 0.3;
  const Mesh mesh = make_c_shape(tube_radius);
  const internal::Indexed_mesh indexed = indexed_mesh(mesh);

  internal::Index_skeleton skeleton;
  skeleton.regions.resize(1);
  for(int i = 0; i < int(indexed.number_of_vertices()); ++i)
    skeleton.regions[0].push_back(i);
  skeleton.positions = indexed.points.colwise().mean();
  const CGAL::Side_of_triangle_mesh<Mesh, K> side(mesh);
  const auto as_point = [](const Eigen::RowVector3d& q) { return Point(q(0), q(1), q(2)); };
  BOOST_TEST_REQUIRE(side(as_point(skeleton.positions.row(0))) == CGAL::ON_UNBOUNDED_SIDE); // the premise

  const internal::Inside_oracle oracle(indexed);
  const std::size_t moved = internal::move_nodes_inside(skeleton, oracle, indexed.points);
  BOOST_TEST(moved == 1u);
  const Point q = as_point(skeleton.positions.row(0));
  BOOST_TEST(side(q) == CGAL::ON_BOUNDED_SIDE, "the node was moved to " << q << ", not strictly inside");
  BOOST_TEST(std::isfinite(q.x()));

  // nodes already inside stay where they are
  const Eigen::RowVector3d inside_point(1., 0., 0.);
  internal::Index_skeleton kept = skeleton;
  kept.positions.row(0) = inside_point;
  BOOST_TEST(internal::move_nodes_inside(kept, oracle, indexed.points) == 0u);
  BOOST_TEST(kept.positions.row(0) == inside_point);

  // the crossings that let the edge check test one sample instead of each: from the outside mean
  // to an inside point, the side of each of 31 points along the segment, told by the side of the
  // first and the crossings between, is CGAL's; a segment shorter than the depth of its end, and a
  // point, cross nothing
  const Eigen::RowVector3d outside_mean = indexed.points.colwise().mean();
  std::vector<double> crossings;
  BOOST_TEST_REQUIRE(oracle.surface_crossings(outside_mean, inside_point, crossings));
  BOOST_TEST(crossings.size() % 2 == 1u); // from outside to inside
  BOOST_TEST(std::is_sorted(crossings.begin(), crossings.end()));
  for(int s = 1; s <= 31; ++s)
  {
    const double t = s / 32.;
    const bool flipped = (std::lower_bound(crossings.begin(), crossings.end(), t) - crossings.begin()) % 2 == 1;
    const Point x = as_point(outside_mean + t * (inside_point - outside_mean));
    BOOST_TEST((side(x) == CGAL::ON_BOUNDED_SIDE) == flipped, "point " << s << " of 31: " << x);
  }
  const double depth = oracle.distance_to_surface(inside_point);
  BOOST_TEST_REQUIRE(depth > 0.);
  BOOST_TEST(oracle.surface_crossings(inside_point, inside_point + Eigen::RowVector3d(0., 0., 0.5 * depth), crossings));
  BOOST_TEST(crossings.empty());
  BOOST_TEST(oracle.surface_crossings(inside_point, inside_point, crossings)); // a point crosses nothing
  BOOST_TEST(crossings.empty());

  // and the whole pipeline on the C shape keeps every node inside
  const Pipeline& p = pipeline("gen:c_shape");
  std::size_t outside = 0;
  for(auto n : CGAL::make_range(boost::vertices(p.refined)))
    if(side(p.refined[n].point) == CGAL::ON_UNBOUNDED_SIDE)
      ++outside;
  BOOST_TEST(outside == 0u);
}

// Long regions (what a noisy surface or a coarse surgery gives): a capsule of radius 1 and length 12
// (poles at z = -7 and 7) cut at z = -2 and 2 into two terminal regions, each a whole limb, and a
// regular region between them. The paper puts each terminal at its region's mean, about half-way to
// the pole. Cutting the long regions into slices must give a path from pole to pole, nodes on the
// axis, every vertex in exactly one node, end nodes within about one radius of the poles, and a node
// at least every 1.5 radii.
namespace {
// A capsule's regions as the surgery could leave them: node 0 the vertices below -half_body, nodes
// 1..middle_regions slabs of the tube between, the last node the vertices above half_body; each node at
// the mean of its region, in a path.
internal::Index_skeleton capsule_cut_into(const internal::Indexed_mesh& indexed, int middle_regions, double half_body = 4.)
{
  internal::Index_skeleton skeleton;
  const int m = middle_regions + 2;
  skeleton.regions.resize(std::size_t(m));
  for(int v = 0; v < int(indexed.points.rows()); ++v)
  {
    const double z = indexed.points(v, 2);
    const int k = z < -half_body ? 0
                                 : (z > half_body ? m - 1
                                                  : 1 + std::min(middle_regions - 1, int((z + half_body) / (2. * half_body) * middle_regions)));
    skeleton.regions[std::size_t(k)].push_back(v);
  }
  skeleton.positions.resize(m, 3);
  for(int k = 0; k < m; ++k)
  {
    Eigen::RowVector3d mean = Eigen::RowVector3d::Zero();
    for(int v : skeleton.regions[std::size_t(k)])
      mean += indexed.points.row(v);
    skeleton.positions.row(k) = mean / double(skeleton.regions[std::size_t(k)].size());
    if(k > 0)
      skeleton.edges.emplace_back(k - 1, k);
  }
  skeleton.anchors = skeleton.positions;
  return skeleton;
}
} // namespace

BOOST_AUTO_TEST_CASE(long_regions_are_sliced)
{
  const Mesh mesh = make_capsule(1., 12., 32);
  const internal::Indexed_mesh indexed = indexed_mesh(mesh);
  const Eigen::Index n = indexed.points.rows();
  internal::Index_skeleton skeleton = capsule_cut_into(indexed, 1, 2.); // limbs z < -2 and z > 2
  BOOST_TEST_REQUIRE(skeleton.positions(0, 2) > -5.); // the paper's terminal stops half-way

  const internal::Vertex_adjacency adjacency(indexed.faces, indexed.number_of_vertices());
  const std::size_t added = internal::slice_long_regions(skeleton, indexed, adjacency);
  // terminals: 5 = 4 + 1 long from their boundary rings, width 1: 5 slices each; the middle, in slices
  // of 0.75 widths (the default spacing): its two boundary rings are a little less than 4 apart, so
  // 5 slices
  BOOST_TEST(added == 12u);
  BOOST_TEST(skeleton.number_of_nodes() == 3 + added);
  BOOST_TEST(skeleton.edges.size() == skeleton.number_of_nodes() - 1); // a tree ...
  std::vector<int> degree(skeleton.number_of_nodes(), 0), owner(std::size_t(n), -1);
  for(const auto& e : skeleton.edges)
    ++degree[std::size_t(e.first)], ++degree[std::size_t(e.second)];
  BOOST_TEST(std::count(degree.begin(), degree.end(), 1) == 2); // ... that is a path
  std::vector<double> heights;
  for(std::size_t k = 0; k < skeleton.number_of_nodes(); ++k)
  {
    const Eigen::RowVector3d p = skeleton.positions.row(Eigen::Index(k));
    BOOST_TEST(std::hypot(p(0), p(1)) < 0.05, "node " << k << " is off the axis");
    heights.push_back(p(2));
    BOOST_TEST(!skeleton.regions[k].empty());
    for(int v : skeleton.regions[k])
    {
      BOOST_TEST(owner[std::size_t(v)] == -1);
      owner[std::size_t(v)] = int(k);
    }
  }
  BOOST_TEST(std::count(owner.begin(), owner.end(), -1) == 0);
  std::sort(heights.begin(), heights.end());
  BOOST_TEST(heights.front() < -6.);
  BOOST_TEST(heights.back() > 6.);
  for(std::size_t k = 1; k < heights.size(); ++k)
    BOOST_TEST(heights[k] - heights[k - 1] < 1.5, "gap after node at height " << heights[k - 1]);
  // every edge joins nodes that are next to each other along the axis
  for(const auto& e : skeleton.edges)
    BOOST_TEST(std::abs(skeleton.positions(e.first, 2) - skeleton.positions(e.second, 2)) < 1.5);
  // the slices are about 1 (terminal) and 0.75 widths (regular) long: nothing more to cut
  internal::Index_skeleton again = skeleton;
  BOOST_TEST(internal::slice_long_regions(again, indexed, adjacency) == 0u);
}

// Node density (join_regular_chains(), then slice_long_regions()): the surgery leaves a node wherever
// a collapse stopped, so a branch's node count follows the resolution the surgery ran at. A capsule of
// radius 1 and length 12 with two terminal regions (z < -4, z > 4) and the tube between them cut into
// 2 or into 16 regular regions must give the same skeleton: the same number of nodes, a path, nodes on
// the axis about 0.75 radii apart, every vertex in one node. A chain whose vertices are not connected,
// and a cycle of regular nodes (a torus), which has no chain end to measure from, are left as they are.

BOOST_AUTO_TEST_CASE(chains_are_joined_and_cut_again)
{
  const Mesh mesh = make_capsule(1., 12., 32);
  const internal::Indexed_mesh indexed = indexed_mesh(mesh);
  const internal::Vertex_adjacency adjacency(indexed.faces, indexed.number_of_vertices());
  std::vector<std::size_t> node_counts;
  for(int middle : {2, 16})
  {
    internal::Index_skeleton skeleton = capsule_cut_into(indexed, middle);
    BOOST_TEST(internal::join_regular_chains(skeleton, adjacency) == std::size_t(middle - 1));
    BOOST_TEST_REQUIRE(skeleton.number_of_nodes() == 3u);
    BOOST_TEST(skeleton.edges.size() == 2u);
    internal::slice_long_regions(skeleton, indexed, adjacency);
    node_counts.push_back(skeleton.number_of_nodes());
    std::vector<int> degree(skeleton.number_of_nodes(), 0), owner(indexed.number_of_vertices(), -1);
    for(const auto& e : skeleton.edges)
      ++degree[std::size_t(e.first)], ++degree[std::size_t(e.second)];
    BOOST_TEST(skeleton.edges.size() == skeleton.number_of_nodes() - 1);
    BOOST_TEST(std::count(degree.begin(), degree.end(), 1) == 2, middle << " regions: not a path");
    std::vector<double> heights;
    for(std::size_t k = 0; k < skeleton.number_of_nodes(); ++k)
    {
      const Eigen::RowVector3d p = skeleton.positions.row(Eigen::Index(k));
      BOOST_TEST(std::hypot(p(0), p(1)) < 0.05, "node " << k << " is off the axis");
      if(std::abs(p(2)) < 4.)
        heights.push_back(p(2));
      for(int v : skeleton.regions[k])
      {
        BOOST_TEST(owner[std::size_t(v)] == -1);
        owner[std::size_t(v)] = int(k);
      }
    }
    BOOST_TEST(std::count(owner.begin(), owner.end(), -1) == 0);
    std::sort(heights.begin(), heights.end());
    for(std::size_t k = 1; k < heights.size(); ++k)
    {
      BOOST_TEST(heights[k] - heights[k - 1] > 0.5, middle << " regions: nodes at " << heights[k - 1] << " and " << heights[k]);
      BOOST_TEST(heights[k] - heights[k - 1] < 1., middle << " regions: nodes at " << heights[k - 1] << " and " << heights[k]);
    }
  }
  BOOST_TEST(node_counts[0] == node_counts[1]);

  // a chain whose vertices are not connected (the band -1 < z < 1 given to the first terminal) is
  // not joined: the slicing could not cut it, and one node would stand for the whole tube
  internal::Index_skeleton gap = capsule_cut_into(indexed, 2);
  std::vector<int> kept[2];
  for(int k = 1; k <= 2; ++k)
    for(int v : gap.regions[std::size_t(k)])
      (std::abs(indexed.points(v, 2)) < 1. ? gap.regions[0] : kept[k - 1]).push_back(v);
  gap.regions[1] = kept[0];
  gap.regions[2] = kept[1];
  std::sort(gap.regions[0].begin(), gap.regions[0].end());
  BOOST_TEST(internal::join_regular_chains(gap, adjacency) == 0u);
  BOOST_TEST(gap.number_of_nodes() == 4u);

  // a torus cut into 12 regular regions in a cycle: nothing to join
  const Mesh torus = make_torus(3., 1., 48, 16);
  const internal::Indexed_mesh ring = indexed_mesh(torus);
  internal::Index_skeleton cycle;
  cycle.regions.resize(12);
  for(int v = 0; v < int(ring.points.rows()); ++v)
  {
    const double angle = std::atan2(ring.points(v, 1), ring.points(v, 0)) + CGAL_PI;
    cycle.regions[std::min<std::size_t>(11, std::size_t(angle / (2. * CGAL_PI) * 12.))].push_back(v);
  }
  cycle.positions = internal::Positions::Zero(12, 3);
  for(int k = 0; k < 12; ++k)
    cycle.edges.emplace_back(std::min(k, (k + 1) % 12), std::max(k, (k + 1) % 12));
  std::sort(cycle.edges.begin(), cycle.edges.end());
  cycle.anchors = cycle.positions;
  const internal::Index_skeleton before = cycle;
  const internal::Vertex_adjacency ring_adjacency(ring.faces, ring.number_of_vertices());
  BOOST_TEST(internal::join_regular_chains(cycle, ring_adjacency) == 0u);
  BOOST_TEST(cycle.edges == before.edges);
  BOOST_TEST(cycle.regions == before.regions);
}

// A long tube (a vessel, a neurite) keeps the node spacing of a short one: a capsule of radius 1 and
// length 400 whose body is one regular region gets a node every 0.5 to 1 radius along it, about
// 390 / 0.75 of them (a fixed cap of 256 slices spaced them 1.5 radii apart); a region gets more than
// 256 slices only up to one per 8 vertices.
BOOST_AUTO_TEST_CASE(long_tubes_keep_their_node_spacing)
{
  const Mesh mesh = make_capsule(1., 400., 12);
  const internal::Indexed_mesh indexed = indexed_mesh(mesh);
  const internal::Vertex_adjacency adjacency(indexed.faces, indexed.number_of_vertices());
  internal::Index_skeleton skeleton = capsule_cut_into(indexed, 1, 196.);
  const std::size_t added = internal::slice_long_regions(skeleton, indexed, adjacency);
  BOOST_TEST(added > 400u);
  std::vector<double> heights;
  std::vector<std::size_t> sizes;
  for(std::size_t k = 0; k < skeleton.number_of_nodes(); ++k)
  {
    const Eigen::RowVector3d p = skeleton.positions.row(Eigen::Index(k));
    BOOST_TEST(std::hypot(p(0), p(1)) < 0.05, "node " << k << " is off the axis");
    if(std::abs(p(2)) < 195.)
    {
      heights.push_back(p(2));
      sizes.push_back(skeleton.regions[k].size());
    }
  }
  std::sort(heights.begin(), heights.end());
  BOOST_TEST_REQUIRE(heights.size() > 2u);
  for(std::size_t k = 1; k < heights.size(); ++k)
  {
    BOOST_TEST(heights[k] - heights[k - 1] > 0.5, "nodes at " << heights[k - 1] << " and " << heights[k]);
    BOOST_TEST(heights[k] - heights[k - 1] < 1., "nodes at " << heights[k - 1] << " and " << heights[k]);
  }
  BOOST_TEST(*std::min_element(sizes.begin(), sizes.end()) >= 8u);

  // a tube 1000 radii long with 4 vertices around, about 2500 in the body: the spacing asks for about
  // 1300 slices, one per 8 vertices allows about 310 (more than 256)
  const Mesh coarse = make_capsule(1., 1000., 4);
  const internal::Indexed_mesh coarse_indexed = indexed_mesh(coarse);
  const internal::Vertex_adjacency coarse_adjacency(coarse_indexed.faces, coarse_indexed.number_of_vertices());
  internal::Index_skeleton sparse = capsule_cut_into(coarse_indexed, 1, 496.);
  const std::size_t most = sparse.regions[1].size() / 8;
  BOOST_TEST_REQUIRE(most > 256u);
  internal::slice_long_regions(sparse, coarse_indexed, coarse_adjacency);
  std::size_t body_nodes = 0;
  for(std::size_t k = 0; k < sparse.number_of_nodes(); ++k)
    body_nodes += std::abs(sparse.positions(Eigen::Index(k), 2)) < 495. ? 1 : 0;
  BOOST_TEST(body_nodes <= most);
  BOOST_TEST(body_nodes + 3 >= most);
}

// Terminal nodes (centre_terminal_nodes()): a two-node skeleton of a tube of radius 1, the end
// node at the mean of its end region, the other in the middle. The end node must go to the centre of
// the largest inside ball that touches the end: one radius in from a flat end, the cap's centre of a
// round end; an end that tapers slowly (a cone of half-angle 14 degrees) is left where it is, since
// its inside distance grows at less than half the speed of a move along the axis.
namespace {
struct Terminal_move
{
  double before_z, after_z, axis_distance, distance_before, distance_after;
  std::size_t moved;
};

// the profile (rho, z) of a tube of radius 1 from z = -4 to 4 with flat ends, from the south pole up
std::vector<std::pair<double, double> > flat_ended_tube_profile()
{
  std::vector<std::pair<double, double> > flat = {{0., -4.}, {0.25, -4.}, {0.5, -4.}, {0.75, -4.}};
  for(int k = 0; k <= 40; ++k)
    flat.emplace_back(1., -4. + 0.2 * k);
  for(double rho : {0.75, 0.5, 0.25, 0.})
    flat.emplace_back(rho, 4.);
  return flat;
}

// node 0: every vertex below `end_below`, at their mean; node 1: the other vertices, at the origin
internal::Index_skeleton two_node_end_skeleton(const internal::Indexed_mesh& indexed, double end_below)
{
  internal::Index_skeleton skeleton;
  skeleton.regions.resize(2);
  for(int v = 0; v < int(indexed.points.rows()); ++v)
    skeleton.regions[indexed.points(v, 2) < end_below ? 0 : 1].push_back(v);
  skeleton.positions = Eigen::MatrixXd::Zero(2, 3);
  for(int v : skeleton.regions[0])
    skeleton.positions.row(0) += indexed.points.row(v);
  skeleton.positions.row(0) /= double(skeleton.regions[0].size());
  skeleton.anchors = skeleton.positions;
  skeleton.edges = {{0, 1}};
  return skeleton;
}

// profile: (rho, z) from the south pole (the end) to the north pole; the end region is every vertex
// below `end_below`
Terminal_move move_terminal(const std::vector<std::pair<double, double> >& profile, double end_below)
{
  const Mesh mesh = make_revolution(profile, 32);
  const internal::Indexed_mesh indexed = indexed_mesh(mesh);
  const internal::Inside_oracle oracle(indexed);
  internal::Index_skeleton skeleton = two_node_end_skeleton(indexed, end_below);
  Terminal_move m;
  m.before_z = skeleton.positions(0, 2);
  m.distance_before = oracle.distance_to_surface(skeleton.positions.row(0));
  const internal::Vertex_adjacency adjacency(indexed.faces, indexed.number_of_vertices());
  m.moved = internal::centre_terminal_nodes(skeleton, indexed, adjacency, oracle);
  m.after_z = skeleton.positions(0, 2);
  m.axis_distance = std::hypot(skeleton.positions(0, 0), skeleton.positions(0, 1));
  m.distance_after = oracle.distance_to_surface(skeleton.positions.row(0));
  BOOST_TEST(skeleton.positions.row(1).norm() == 0.); // the other node stays
  return m;
}
} // namespace

BOOST_AUTO_TEST_CASE(terminal_node_goes_to_the_ball_at_its_limb_end)
{
  // flat end at z = -4: a disc, then the tube up to z = 4 and a flat top
  const Terminal_move f = move_terminal(flat_ended_tube_profile(), -2.9);
  BOOST_TEST(f.distance_before < 0.5); // the region's mean is near the flat end
  BOOST_TEST(f.moved == 1u);
  BOOST_TEST(std::abs(f.after_z - (-3.)) < 0.1, "flat end: node at z = " << f.after_z << ", expected -3");
  BOOST_TEST(f.axis_distance < 1e-9);
  BOOST_TEST(f.distance_after > 0.9);

  // round end: a hemisphere of centre (0, 0, -4) from z = -5
  std::vector<std::pair<double, double> > round;
  for(int k = 0; k <= 16; ++k)
  {
    const double t = -0.5 * pi + 0.5 * pi * k / 16.;
    round.emplace_back(k == 0 ? 0. : std::cos(t), -4. + std::sin(t));
  }
  for(int k = 1; k <= 40; ++k)
    round.emplace_back(1., -4. + 0.2 * k);
  for(double rho : {0.75, 0.5, 0.25, 0.})
    round.emplace_back(rho, 4.);
  const Terminal_move r = move_terminal(round, -3.5);
  BOOST_TEST(r.before_z < -4.2); // the cap's mean is below its centre
  BOOST_TEST(r.moved == 1u);
  BOOST_TEST(std::abs(r.after_z - (-4.)) < 0.1, "round end: node at z = " << r.after_z << ", expected -4");
  BOOST_TEST(r.distance_after > 0.9);

  // slowly tapering end: a cone from its tip at z = -6 to radius 1 at z = -2
  std::vector<std::pair<double, double> > cone = {{0., -6.}};
  for(int k = 1; k <= 20; ++k)
    cone.emplace_back(0.05 * k, -6. + 0.2 * k);
  for(int k = 1; k <= 30; ++k)
    cone.emplace_back(1., -2. + 0.2 * k);
  for(double rho : {0.75, 0.5, 0.25, 0.})
    cone.emplace_back(rho, 4.);
  const Terminal_move c = move_terminal(cone, -3.);
  BOOST_TEST(c.moved == 0u, "cone end: moved from z = " << c.before_z << " to " << c.after_z);
  BOOST_TEST(c.after_z == c.before_z);
}

// Terminal centring moves continuously with the input: where the score d(q) - s/2 along the edge has
// two peaks of nearly the same height, the first maximum jumped from one to the other when the input's
// rounding changed (a rotated triceratops.off written with 6 digits: 2.3% of the diagonal). A mock
// distance along the flat-ended tube of the test above: s/2 plus two flat-topped bumps of heights h1
// (near the end) and h2 (deeper), so the score is the bumps alone.
namespace {
struct Two_bump_distance
{
  double z0, h1, h2;
  static double bump(double s, double centre) { return std::min(1., std::max(0., (0.1 - std::abs(s - centre)) / 0.05)); }
  bool is_inside(const Eigen::RowVector3d&) const { return true; }
  double distance_to_surface(const Eigen::RowVector3d& q) const
  {
    const double s = q(2) - z0;
    return 0.5 * s + h1 * bump(s, 0.25) + h2 * bump(s, 0.75);
  }
};

double terminal_move_along_bumps(double h1, double h2)
{
  const Mesh mesh = make_revolution(flat_ended_tube_profile(), 32);
  const internal::Indexed_mesh indexed = indexed_mesh(mesh);
  internal::Index_skeleton skeleton = two_node_end_skeleton(indexed, -2.9);
  const double z0 = skeleton.positions(0, 2); // the neighbour is at the origin: the move goes along +z
  const internal::Vertex_adjacency adjacency(indexed.faces, indexed.number_of_vertices());
  internal::centre_terminal_nodes(skeleton, indexed, adjacency, Two_bump_distance{z0, h1, h2});
  return skeleton.positions(0, 2) - z0;
}
} // namespace

BOOST_AUTO_TEST_CASE(terminal_centring_is_continuous_at_a_tie)
{
  // a clear peak: the node goes to it (the first sample of its flat top, within one sample step)
  const double near_end = terminal_move_along_bumps(1., 0.5);
  const double deeper = terminal_move_along_bumps(0.5, 1.);
  BOOST_TEST(std::abs(near_end - 0.2) < 0.04, "clear first peak: moved " << near_end);
  BOOST_TEST(std::abs(deeper - 0.7) < 0.04, "clear second peak: moved " << deeper);
  // a tie broken either way by 1e-9: the two results agree, between the peaks (the first maximum
  // gave the near peak on one side and the deep one on the other, 0.5 apart)
  const double first_ahead = terminal_move_along_bumps(1. + 1e-9, 1.);
  const double second_ahead = terminal_move_along_bumps(1., 1. + 1e-9);
  BOOST_TEST(std::abs(first_ahead - second_ahead) < 1e-6, "tie: " << first_ahead << " against " << second_ahead);
  BOOST_TEST(first_ahead > near_end + 0.1);
  BOOST_TEST(first_ahead < deeper - 0.1);
}

// Medial centring (centre_nodes_on_medial_axis()), on shapes whose skeleton is known. In tubes of
// revolution around the z axis a regular node off the axis goes to the axis within its plane (its z
// stays), and so does a junction, which does not slide towards the wide end of a tube that widens
// slowly; a junction in a ball goes to the ball's centre; terminals are left alone. (The slope 1/2 that
// holds junctions back matters where d's ridge is not a line: without it, measured on CGAL's meshes,
// the junctions of hand.off and fandisk.off moved into thicker parts and each lost a finger or a
// corner to its larger ball; see the user manual, "Medial centring".)
namespace {
// a tube from z = -4 to 4 whose radius goes linearly from r0 to r1, with flat ends
Mesh widening_tube(double r0, double r1)
{
  std::vector<std::pair<double, double> > profile = {{0., -4.}, {0.5 * r0, -4.}};
  for(int k = 0; k <= 40; ++k)
    profile.emplace_back(r0 + (r1 - r0) * k / 40., -4. + 0.2 * k);
  profile.emplace_back(0.5 * r1, 4.);
  profile.emplace_back(0., 4.);
  return make_revolution(profile, 48);
}

// a path of three nodes: (0, 0, -3), `middle` and (0, 0, 3), with the vertices below z = -2 in the
// first, above 2 in the last, the others in the middle one; the middle node gets `extra` more
// neighbours (terminals of one vertex each, on the axis at z = -3.5 and 3.5)
internal::Index_skeleton three_nodes(const internal::Indexed_mesh& mesh, const Eigen::RowVector3d& middle, std::size_t extra)
{
  internal::Index_skeleton skeleton;
  skeleton.positions.resize(3 + static_cast<Eigen::Index>(extra), 3);
  skeleton.positions.row(0) = Eigen::RowVector3d(0., 0., -3.);
  skeleton.positions.row(1) = middle;
  skeleton.positions.row(2) = Eigen::RowVector3d(0., 0., 3.);
  skeleton.regions.resize(3 + extra);
  for(int v = 0; v < int(mesh.points.rows()); ++v)
    skeleton.regions[mesh.points(v, 2) < -2. ? 0 : mesh.points(v, 2) > 2. ? 2 : 1].push_back(v);
  skeleton.edges = {{0, 1}, {1, 2}};
  for(std::size_t e = 0; e < extra; ++e)
  {
    const int n = 3 + static_cast<int>(e);
    skeleton.positions.row(n) = Eigen::RowVector3d(0., 0., e % 2 ? 3.5 : -3.5);
    skeleton.regions[static_cast<std::size_t>(n)].push_back(skeleton.regions[e % 2 ? 2 : 0].back());
    skeleton.regions[e % 2 ? 2 : 0].pop_back();
    skeleton.edges.emplace_back(1, n);
  }
  std::sort(skeleton.edges.begin(), skeleton.edges.end());
  skeleton.anchors = skeleton.positions;
  return skeleton;
}
} // namespace

BOOST_AUTO_TEST_CASE(nodes_climb_to_the_medial_axis)
{
  const Eigen::RowVector3d off_axis(0.45, 0.3, 0.25);
  // a round tube of radius 1: the regular node goes to the axis, in the plane z = 0.25
  {
    const internal::Indexed_mesh tube = indexed_mesh(widening_tube(1., 1.));
    const internal::Inside_oracle oracle(tube);
    internal::Index_skeleton skeleton = three_nodes(tube, off_axis, 0);
    const internal::Positions before = skeleton.positions;
    BOOST_TEST(internal::centre_nodes_on_medial_axis(skeleton, oracle, tube.points) == 1u);
    const Eigen::RowVector3d p = skeleton.positions.row(1);
    BOOST_TEST(std::hypot(p(0), p(1)) < 0.02, "regular node at " << p << ", the axis is x = y = 0");
    BOOST_TEST(std::abs(p(2) - off_axis(2)) < 1e-12); // moved in its plane only
    BOOST_TEST(oracle.distance_to_surface(p) > 0.97);
    // the terminals stay (centre_terminal_nodes() moves them), regions and edges too
    BOOST_TEST((skeleton.positions.row(0) - before.row(0)).norm() == 0.);
    BOOST_TEST((skeleton.positions.row(2) - before.row(2)).norm() == 0.);
    BOOST_TEST(regions_hold_each_vertex_once(skeleton, int(tube.points.rows())));
  }
  // a tube widening from radius 1 to 1.4 (a cone of half-angle 2.9 degrees): as a regular node the
  // same; as a junction (two more edges) it also goes to the axis, and does not slide towards the
  // wide end, where d grows at 0.05 per unit of move along the axis
  {
    const internal::Indexed_mesh cone = indexed_mesh(widening_tube(1., 1.4));
    const internal::Inside_oracle oracle(cone);
    for(std::size_t extra : {std::size_t(0), std::size_t(2)})
    {
      internal::Index_skeleton skeleton = three_nodes(cone, off_axis, extra);
      internal::centre_nodes_on_medial_axis(skeleton, oracle, cone.points);
      const Eigen::RowVector3d p = skeleton.positions.row(1);
      BOOST_TEST(std::hypot(p(0), p(1)) < 0.05, (extra ? "junction" : "regular node") << " at " << p);
      BOOST_TEST(std::abs(p(2) - off_axis(2)) < 0.05, (extra ? "junction" : "regular node") << " at " << p);
      for(std::size_t n = 3; n < 3 + extra; ++n) // the other ends of its edges are terminals: they stay
        BOOST_TEST(skeleton.positions(static_cast<Eigen::Index>(n), 0) == 0.);
    }
  }
  // a junction in the ball of a three-armed star goes to the centre of the ball (radius 1)
  {
    const internal::Indexed_mesh star = indexed_mesh(make_star(3));
    const internal::Inside_oracle oracle(star);
    internal::Index_skeleton skeleton;
    skeleton.positions.resize(4, 3);
    skeleton.positions.row(0) = Eigen::RowVector3d(0.3, -0.35, 0.4);
    skeleton.regions.resize(4);
    for(int v = 0; v < int(star.points.rows()); ++v)
    {
      const Eigen::RowVector3d p = star.points.row(v);
      const double angle = std::atan2(p(1), p(0)) - 0.1; // the arms are at 0.1 + 2 pi i / 3
      const int arm = int(std::lround(angle / (2. * pi / 3.)) + 3) % 3;
      skeleton.regions[p.norm() < 1.2 ? 0 : std::size_t(arm + 1)].push_back(v);
    }
    for(int arm = 0; arm < 3; ++arm)
    {
      const double a = 0.1 + 2. * pi * arm / 3.;
      skeleton.positions.row(arm + 1) = Eigen::RowVector3d(2. * std::cos(a), 2. * std::sin(a), 0.);
      skeleton.edges.emplace_back(0, arm + 1);
    }
    skeleton.anchors = skeleton.positions;
    const double before = oracle.distance_to_surface(skeleton.positions.row(0));
    BOOST_TEST(internal::centre_nodes_on_medial_axis(skeleton, oracle, star.points) == 1u);
    const Eigen::RowVector3d p = skeleton.positions.row(0);
    BOOST_TEST(p.norm() < 0.1, "junction at " << p << " (distance to the surface " << before << " before, "
                                              << oracle.distance_to_surface(p) << " after)");
    BOOST_TEST(oracle.distance_to_surface(p) > 0.9);
  }
}

namespace {
// the quality evaluation's centredness per vertex: each input vertex counts its node's distance to
// the surface over the node's mean distance to its region's vertices (0 for a node outside)
double centredness_per_vertex(const Skeleton& skeleton, const Mesh& mesh, const internal::Inside_oracle& oracle,
                              std::size_t& outside)
{
  double sum = 0.;
  std::size_t count = 0;
  for(std::size_t k = 0; k < num_vertices(skeleton); ++k)
  {
    if(skeleton[k].vertices.empty())
      continue;
    double mean = 0.;
    for(auto v : skeleton[k].vertices)
      mean += std::sqrt(CGAL::squared_distance(mesh.point(v), skeleton[k].point));
    mean /= double(skeleton[k].vertices.size());
    const Eigen::RowVector3d q(skeleton[k].point.x(), skeleton[k].point.y(), skeleton[k].point.z());
    const bool inside = oracle.is_inside(q);
    outside += inside ? 0 : 1;
    const double c = inside && mean > 0. ? oracle.distance_to_surface(q) / mean : 0.;
    sum += c * double(skeleton[k].vertices.size());
    count += skeleton[k].vertices.size();
  }
  return sum / double(count);
}
} // namespace

// In the pipeline, on every mesh: with medial centring the skeleton is at least as centred (centredness
// per vertex), no more nodes are outside, and nodes do move (except on the torus and the capsule, whose
// surgery already leaves them on the axis).
BOOST_DATA_TEST_CASE(medial_centring_centres_the_skeleton, bdata::make(all_meshes()), name)
{
  const Pipeline& p = pipeline(name);
  Skeletonization& s = *p.skeletonization;
  const internal::Indexed_mesh indexed = indexed_mesh(*p.mesh);
  const internal::Inside_oracle oracle(indexed);
  BOOST_TEST(s.options().centre_nodes_on_medial_axis);
  std::size_t outside = 0, outside_without = 0;
  const double with = centredness_per_vertex(p.refined, *p.mesh, oracle, outside);
  const std::size_t moved = s.statistics().medially_centred_nodes;
  mcs_test::change_options(s, [&](CGAL::Mesh_contraction_skeletonization_options& o) { o.centre_nodes_on_medial_axis = false; });
  Skeleton without;
  s.refine_embedding(without);
  mcs_test::change_options(s, [&](CGAL::Mesh_contraction_skeletonization_options& o) { o.centre_nodes_on_medial_axis = true; });
  BOOST_TEST(s.statistics().medially_centred_nodes == 0u);
  const double without_centring = centredness_per_vertex(without, *p.mesh, oracle, outside_without);
  BOOST_TEST_MESSAGE(name << ": centredness per vertex " << without_centring << " without, " << with << " with ("
                          << moved << " nodes moved)");
  BOOST_TEST(with >= without_centring - 1e-3,
             name << ": centredness per vertex " << without_centring << " without, " << with << " with");
  BOOST_TEST(outside <= outside_without, name << ": " << outside << " nodes outside with, " << outside_without << " without");
  if(name != "gen:torus" && name != "gen:capsule")
    BOOST_TEST(moved > 0u, name);
  // switched back on, the same skeleton as before (and the object's counts are the pipeline's again)
  Skeleton again;
  s.refine_embedding(again);
  BOOST_TEST(identical(again, p.refined) == "", name);
  BOOST_TEST(s.statistics().medially_centred_nodes == moved);
}

// Two inside nodes can be joined by an edge that leaves the shape. Forced case: the two tips of the
// C shape, one node each (every vertex in the region of the nearer tip), joined straight across the
// C's opening. split_edges_leaving_the_mesh() must turn that edge into a path that leaves the shape
// less, keep every vertex in exactly one node, and give every new node a vertex.
BOOST_AUTO_TEST_CASE(edge_leaving_a_c_shape_is_split_inside)
{
  const Mesh mesh = make_c_shape(0.3);
  const internal::Indexed_mesh indexed = indexed_mesh(mesh);
  const internal::Inside_oracle oracle(indexed);
  const CGAL::Side_of_triangle_mesh<Mesh, K> side(mesh);
  const auto as_point = [](const Eigen::RowVector3d& q) { return Point(q(0), q(1), q(2)); };
  const auto outside_samples = [&](const internal::Index_skeleton& s) {
    std::size_t outside = 0;
    for(const auto& e : s.edges)
      for(int t = 0; t <= 20; ++t)
        if(side(as_point(s.positions.row(e.first) + (s.positions.row(e.second) - s.positions.row(e.first)) * (t / 20.)))
           == CGAL::ON_UNBOUNDED_SIDE)
          ++outside;
    return outside;
  };

  // the tips: the two vertices farthest apart, moved inside along their inward chords
  const Eigen::Index n = indexed.points.rows();
  Eigen::Index tip_a = 0, tip_b = 0;
  double farthest = -1.;
  for(Eigen::Index i = 0; i < n; ++i)
    for(Eigen::Index j = i + 1; j < n; ++j)
      if((indexed.points.row(i) - indexed.points.row(j)).squaredNorm() > farthest)
      {
        farthest = (indexed.points.row(i) - indexed.points.row(j)).squaredNorm();
        tip_a = i;
        tip_b = j;
      }
  internal::Index_skeleton skeleton;
  skeleton.positions.resize(2, 3);
  Eigen::RowVector3d q;
  BOOST_TEST_REQUIRE(oracle.inside_point_from_vertex(int(tip_a), q));
  skeleton.positions.row(0) = q;
  BOOST_TEST_REQUIRE(oracle.inside_point_from_vertex(int(tip_b), q));
  skeleton.positions.row(1) = q;
  skeleton.anchors = skeleton.positions;
  skeleton.regions.resize(2);
  for(int v = 0; v < int(n); ++v)
    skeleton.regions[(indexed.points.row(v) - skeleton.positions.row(0)).squaredNorm()
                     <= (indexed.points.row(v) - skeleton.positions.row(1)).squaredNorm() ? 0 : 1].push_back(v);
  skeleton.edges = {{0, 1}};
  const std::size_t before = outside_samples(skeleton);
  BOOST_TEST_REQUIRE(before > 0u); // the premise: the straight edge leaves the C

  // An edge across the whole opening is the worst case, and a known limit: the path would have to go
  // round the C, and the splits (at most 16 per edge) only shorten the outside part (14 -> 12 samples
  // out of 21 on this mesh). What must hold: fewer samples outside, every new node inside, the
  // mapping exact and the path a path.
  const std::size_t splits = internal::split_edges_leaving_the_mesh(skeleton, oracle, indexed.points);
  BOOST_TEST(splits >= 1u);
  const std::size_t after = outside_samples(skeleton);
  BOOST_TEST(after < before, after << " outside samples after the splits, " << before << " before");
  for(Eigen::Index k = 2; k < skeleton.positions.rows(); ++k)
    BOOST_TEST(side(as_point(skeleton.positions.row(k))) == CGAL::ON_BOUNDED_SIDE, "new node " << k << " is not inside");
  BOOST_TEST_MESSAGE("C shape: " << before << " outside samples before the splits, " << after << " after, "
                     << splits << " splits");
  BOOST_TEST(skeleton.number_of_nodes() == 2u + splits);
  BOOST_TEST(skeleton.edges.size() == skeleton.number_of_nodes() - 1u); // still a path: a tree on the nodes
  std::vector<int> owner(static_cast<std::size_t>(n), -1);
  for(std::size_t k = 0; k < skeleton.number_of_nodes(); ++k)
  {
    BOOST_TEST(!skeleton.regions[k].empty(), "node " << k << " has no vertex");
    for(int v : skeleton.regions[k])
    {
      BOOST_TEST(owner[static_cast<std::size_t>(v)] == -1);
      owner[static_cast<std::size_t>(v)] = int(k);
    }
  }
  BOOST_TEST(std::count(owner.begin(), owner.end(), -1) == 0);
}

// Equation 9 moves a node by its boundary loops' mean displacement, which centres it only if the
// loops' contracted vertices sit where the node is. A tube of 6 rings, three nodes of two rings each;
// every vertex contracted exactly onto the axis, but the middle node (the contracted position of its
// surviving vertex, as in a part the contraction left thick) 0.6 radii off the axis. Centred at its
// boundary loops (our default), the node goes to the axis; by equation 9 as written it stays off.
BOOST_AUTO_TEST_CASE(regular_node_is_centred_at_its_boundary_loops)
{
  const auto tube_with_off_axis_node = [](internal::Indexed_mesh& tube, internal::Positions& contracted) {
    const int rings = 6, per_ring = 8;
    tube = internal::Indexed_mesh();
    tube.points.resize(rings * per_ring, 3);
    contracted.resize(rings * per_ring, 3);
    for(int r = 0; r < rings; ++r)
      for(int v = 0; v < per_ring; ++v)
      {
        const double angle = 2. * CGAL_PI * v / per_ring;
        tube.points.row(r * per_ring + v) = Eigen::RowVector3d(std::cos(angle), std::sin(angle), double(r));
        contracted.row(r * per_ring + v) = Eigen::RowVector3d(0., 0., double(r));
      }
    for(int r = 0; r + 1 < rings; ++r)
      for(int v = 0; v < per_ring; ++v)
      {
        const int a = r * per_ring + v, b = r * per_ring + (v + 1) % per_ring;
        tube.faces.push_back({a, b, b + per_ring});
        tube.faces.push_back({a, b + per_ring, a + per_ring});
      }
    internal::Index_skeleton skeleton;
    skeleton.positions.resize(3, 3);
    skeleton.positions.row(0) = Eigen::RowVector3d(0., 0., 0.5);
    skeleton.positions.row(1) = Eigen::RowVector3d(0.6, 0., 2.5);
    skeleton.positions.row(2) = Eigen::RowVector3d(0., 0., 4.5);
    skeleton.anchors = skeleton.positions;
    skeleton.regions.resize(3);
    for(int i = 0; i < rings * per_ring; ++i)
      skeleton.regions[static_cast<std::size_t>(i / (2 * per_ring))].push_back(i);
    skeleton.edges = {{0, 1}, {1, 2}};
    return skeleton;
  };
  internal::Indexed_mesh tube;
  internal::Positions contracted;
  internal::Index_skeleton ours = tube_with_off_axis_node(tube, contracted);
  const internal::Vertex_adjacency adjacency(tube.faces, tube.number_of_vertices());
  internal::centre_nodes(ours, tube, adjacency, contracted);
  // the middle of its boundary rings 2 and 3
  BOOST_TEST((ours.positions.row(1) - Eigen::RowVector3d(0., 0., 2.5)).norm() < 1e-12);
  // the terminals: minus their regions' mean displacement, 0 here
  BOOST_TEST((ours.positions.row(0) - Eigen::RowVector3d(0., 0., 0.5)).norm() < 1e-12);
  BOOST_TEST((ours.positions.row(2) - Eigen::RowVector3d(0., 0., 4.5)).norm() < 1e-12);

  internal::Index_skeleton paper = tube_with_off_axis_node(tube, contracted);
  internal::centre_nodes(paper, tube, adjacency, contracted, false);
  BOOST_TEST((paper.positions.row(1) - Eigen::RowVector3d(0.6, 0., 2.5)).norm() < 1e-12);

  // the class option reaches the step: on the elephant the two give different skeletons
  const Pipeline& p = pipeline("elephant.off");
  BOOST_TEST(p.skeletonization->options().centre_at_boundary_loops);
  Skeletonization s(*p.mesh);
  mcs_test::change_options(s, [&](CGAL::Mesh_contraction_skeletonization_options& o) { o.centre_at_boundary_loops = false; });
  Skeleton by_equation_9;
  s(by_equation_9);
  BOOST_TEST(identical(by_equation_9, p.refined) != "");
}

// The split point must lie near the edge it splits. An inward chord can run along a limb, and its
// middle far from both ends (armadillo_loop1 on the proxy: a node 27 units from an edge of length 8
// between nodes of thickness 3; it got one vertex and a thickness of 26). An oracle that puts the
// chord's middle a given offset away from the outside stretch: far, the edge stays as it is; near,
// it is split there.
BOOST_AUTO_TEST_CASE(edge_split_point_stays_near_the_edge)
{
  struct Offset_chord_oracle
  {
    Eigen::RowVector3d offset;
    // the edge from (0,0,0) to (1,0,0) is outside between x = 0.3 and 0.7; everything else is inside
    bool is_inside(const Eigen::RowVector3d& x) const
    {
      return !(std::abs(x(0) - 0.5) < 0.2 && std::abs(x(1)) < 1e-9 && std::abs(x(2)) < 1e-9);
    }
    double distance_to_surface(const Eigen::RowVector3d&) const { return 0.1; }
    // no crossings known: every sample is tested
    bool surface_crossings(const Eigen::RowVector3d&, const Eigen::RowVector3d&, std::vector<double>&) const { return false; }
    bool inside_point_near(const Eigen::RowVector3d& p, Eigen::RowVector3d& q) const
    {
      q = p + offset;
      return true;
    }
  };
  const auto splits_with_chord_offset = [](const Eigen::RowVector3d& offset, internal::Index_skeleton& skeleton) {
    // two nodes of thickness 0.2, each with a ring of 8 vertices round it
    internal::Positions points(16, 3);
    for(int k = 0; k < 2; ++k)
      for(int v = 0; v < 8; ++v)
        points.row(8 * k + v) = Eigen::RowVector3d(k, 0.2 * std::cos(v * CGAL_PI / 4.), 0.2 * std::sin(v * CGAL_PI / 4.));
    skeleton = internal::Index_skeleton();
    skeleton.positions.resize(2, 3);
    skeleton.positions.row(0) = Eigen::RowVector3d(0., 0., 0.);
    skeleton.positions.row(1) = Eigen::RowVector3d(1., 0., 0.);
    skeleton.anchors = skeleton.positions;
    skeleton.regions = {{0, 1, 2, 3, 4, 5, 6, 7}, {8, 9, 10, 11, 12, 13, 14, 15}};
    skeleton.edges = {{0, 1}};
    return internal::split_edges_leaving_the_mesh(skeleton, Offset_chord_oracle{offset}, points);
  };
  internal::Index_skeleton skeleton;
  // near: 0.3 from the edge (reach: deepest 0.1 + 2 x thickness 0.2 = 0.5)
  BOOST_TEST(splits_with_chord_offset(Eigen::RowVector3d(0., 0.3, 0.), skeleton) == 1u);
  BOOST_TEST_REQUIRE(skeleton.number_of_nodes() == 3u);
  BOOST_TEST(std::abs(skeleton.positions(2, 1) - 0.3) < 1e-12);
  BOOST_TEST(skeleton.edges.size() == 2u);
  // far: 5 edge lengths away, the split is refused and the graph unchanged
  BOOST_TEST(splits_with_chord_offset(Eigen::RowVector3d(0., 5., 0.), skeleton) == 0u);
  BOOST_TEST(skeleton.number_of_nodes() == 2u);
  BOOST_TEST(skeleton.edges.size() == 1u);
  BOOST_TEST(skeleton.regions[0].size() == 8u);
  BOOST_TEST(skeleton.regions[1].size() == 8u);
}

// unrefined_skeleton() gives back the surgery's output, and refinement with merging disabled keeps
// the graph (same nodes, same edges), only moving the nodes.
BOOST_AUTO_TEST_CASE(unrefined_skeleton_is_kept)
{
  const Pipeline& p = pipeline("elephant.off");
  Skeleton again;
  p.skeletonization->unrefined_skeleton(again);
  BOOST_TEST(identical(again, p.unrefined) == "");

  Skeletonization s(*p.mesh);
  mcs_test::change_options(s, [&](CGAL::Mesh_contraction_skeletonization_options& o) { o.junction_merge_ratio = 0.; });
  mcs_test::change_options(s, [&](CGAL::Mesh_contraction_skeletonization_options& o) { o.split_edges_leaving_the_mesh = false; });
  mcs_test::change_options(s, [&](CGAL::Mesh_contraction_skeletonization_options& o) { o.slice_long_regions = false; });
  Skeleton unrefined, refined;
  s.connectivity_surgery(unrefined);
  s.refine_embedding(refined);
  BOOST_TEST(s.statistics().junction_merges == 0u);
  BOOST_TEST(num_vertices(refined) == num_vertices(unrefined));
  BOOST_TEST(num_edges(refined) == num_edges(unrefined));
  for(std::size_t k = 0; k < num_vertices(refined); ++k)
    BOOST_TEST_REQUIRE(refined[k].vertices == unrefined[k].vertices);
}

// Refinement centres the nodes (the purpose of Section 6): the mean centredness sigma_k (standard
// deviation of the distances from node k to its region's input vertices, relative to the mean
// distance) must not get worse on average.
// Mean over the nodes of the standard deviation of their distances to their regions' vertices,
// relative to the mean distance (a free function: a lambda capturing the Pipeline, which lives in an
// anonymous namespace, made GCC warn -Wsubobject-linkage in the data test case's template).
double mean_relative_sigma(const Skeleton& s, const Mesh& mesh)
{
  double total = 0.;
  for(auto n : CGAL::make_range(boost::vertices(s)))
  {
    double sum = 0., sum2 = 0.;
    for(Vertex v : s[n].vertices)
    {
      const double d = std::sqrt(CGAL::squared_distance(s[n].point, mesh.point(v)));
      sum += d;
      sum2 += d * d;
    }
    const double m = double(s[n].vertices.size());
    const double mean = sum / m;
    total += std::sqrt(std::max(0., sum2 / m - mean * mean)) / mean;
  }
  return total / double(num_vertices(s));
}

BOOST_DATA_TEST_CASE(refinement_improves_centredness, bdata::make(std::vector<std::string>{"elephant.off", "dino.off", "camel.off", "gen:c_shape"}), name)
{
  const Pipeline& p = pipeline(name);
  const double before = mean_relative_sigma(p.unrefined, *p.mesh), after = mean_relative_sigma(p.refined, *p.mesh);
  BOOST_TEST(after <= before, name << ": mean relative sigma " << before << " before refinement, " << after << " after");
}

// Terminal centring in the pipeline (centre_terminal_nodes()): on real meshes, the terminal nodes'
// depth relative to their thickness (distance to the surface / radius, the quality evaluation's
// centredness) is higher on average than without it, and no terminal leaves the mesh.
double mean_terminal_depth(const Skeleton& s, const CGAL::Mesh_contraction_internal::Inside_oracle& oracle, std::size_t& outside)
{
  double total = 0.;
  std::size_t terminals = 0;
  for(auto n : CGAL::make_range(boost::vertices(s)))
    if(boost::degree(n, s) == 1)
    {
      const Eigen::RowVector3d p(s[n].point.x(), s[n].point.y(), s[n].point.z());
      outside += oracle.is_inside(p) ? 0 : 1;
      total += oracle.distance_to_surface(p) / s[n].radius;
      ++terminals;
    }
  return total / double(terminals);
}

BOOST_DATA_TEST_CASE(terminal_centring_makes_terminals_deeper, bdata::make(std::vector<std::string>{"elephant.off", "dino.off", "camel.off"}), name)
{
  const Pipeline& p = pipeline(name);
  Skeletonization& s = *p.skeletonization;
  const internal::Indexed_mesh indexed = indexed_mesh(*p.mesh);
  const internal::Inside_oracle oracle(indexed);
  BOOST_TEST(s.statistics().centred_terminal_nodes > 0u);
  std::size_t outside = 0, outside_before = 0;
  const double with_centring = mean_terminal_depth(p.refined, oracle, outside);
  // without centring other terminals could stay inside their junction's ball: compare the same nodes
  BOOST_TEST_REQUIRE(s.statistics().merged_branches == 0u, name << ": the comparison needs a skeleton without branch merges");
  mcs_test::change_options(s, [&](CGAL::Mesh_contraction_skeletonization_options& o) { o.centre_terminal_nodes = false; });
  mcs_test::change_options(s, [&](CGAL::Mesh_contraction_skeletonization_options& o) { o.merge_branches_inside_junction_balls = false; });
  mcs_test::change_options(s, [&](CGAL::Mesh_contraction_skeletonization_options& o) { o.merge_round_ends = false; });
  Skeleton without;
  s.refine_embedding(without);
  mcs_test::change_options(s, [&](CGAL::Mesh_contraction_skeletonization_options& o) { o.centre_terminal_nodes = true; });
  mcs_test::change_options(s, [&](CGAL::Mesh_contraction_skeletonization_options& o) { o.merge_branches_inside_junction_balls = true; });
  mcs_test::change_options(s, [&](CGAL::Mesh_contraction_skeletonization_options& o) { o.merge_round_ends = true; });
  BOOST_TEST(s.statistics().centred_terminal_nodes == 0u);
  const double without_centring = mean_terminal_depth(without, oracle, outside_before);
  BOOST_TEST(with_centring > without_centring, name << ": terminal depth / radius " << without_centring << " without, " << with_centring << " with");
  BOOST_TEST(outside == 0u);
  // the same nodes and regions: only terminal positions differ
  BOOST_TEST_REQUIRE(num_vertices(without) == num_vertices(p.refined));
  for(std::size_t k = 0; k < num_vertices(without); ++k)
    BOOST_TEST(without[k].vertices == p.refined[k].vertices);
}

BOOST_AUTO_TEST_SUITE_END()

// =====================================================================================================
BOOST_AUTO_TEST_SUITE(api)

// The free function runs the same three steps as operator() and the step API: identical results.
BOOST_DATA_TEST_CASE(free_function_and_step_api_agree, bdata::make(std::vector<std::string>{"elephant.off", "gen:star3"}), name)
{
  const Pipeline& p = pipeline(name);
  Skeleton from_function;
  CGAL::extract_mesh_contraction_skeleton(*p.mesh, from_function);
  BOOST_TEST(identical(from_function, p.refined) == "", name << ": free function vs steps");
  Skeleton from_operator;
  Skeletonization s(*p.mesh);
  s(from_operator);
  BOOST_TEST(identical(from_operator, p.refined) == "", name << ": operator() vs steps");
}

// Named parameters reach the algorithm: the same as the corresponding setters.
BOOST_AUTO_TEST_CASE(named_parameters_match_setters)
{
  const Mesh& mesh = *pipeline("elephant.off").mesh;
  Skeleton from_function;
  CGAL::extract_mesh_contraction_skeleton(
    mesh, from_function,
    CGAL::parameters::contraction_strength(3e-3, CGAL::parameters::sampling_weight(0.2, CGAL::parameters::junction_merge_ratio(0.5)))
      .number_of_iterations(20));
  Skeletonization s(mesh);
  mcs_test::change_options(s, [&](CGAL::Mesh_contraction_skeletonization_options& o) { o.contraction_strength = 3e-3; });
  mcs_test::change_options(s, [&](CGAL::Mesh_contraction_skeletonization_options& o) { o.sampling_weight = 0.2; });
  mcs_test::change_options(s, [&](CGAL::Mesh_contraction_skeletonization_options& o) { o.junction_merge_ratio = 0.5; });
  mcs_test::change_options(s, [&](CGAL::Mesh_contraction_skeletonization_options& o) { o.max_iterations = 20; });
  Skeleton from_setters;
  s(from_setters);
  BOOST_TEST(identical(from_function, from_setters) == "");
  // and they do change something: the defaults give another skeleton
  BOOST_TEST(identical(from_function, pipeline("elephant.off").refined) != "");
}

// connectivity_surgery() on a fresh object contracts first; the node positions of the surgery are
// contracted positions of vertices.
// Issue 5: large meshes are contracted on a simplified proxy. Forced here on CGAL's elephant (2775
// vertices), eight (315), turbine (9210, genus 11) and cheese (8629, genus 133: its proxy keeps 133
// tunnels in 2876 vertices) with a proxy of a third of their vertices: the proxy must keep the
// topology (cycles = genus, one component), every input vertex must land in exactly one node, and
// the nodes must be inside the mesh. The geometry is not the direct solve's: a proxy this coarse
// changes the contraction's sampling (the Hausdorff distance to the direct skeleton is printed; the
// quality at real sizes, 20k-vertex proxies of 44k-416k meshes, is compared in benchmark/RESULTS.md).
BOOST_DATA_TEST_CASE(proxy_keeps_topology_and_mapping,
                     bdata::make(std::vector<std::string>{"elephant.off", "eight.off", "turbine.off", "cheese.off"}), name)
{
  const Pipeline& direct = pipeline(name);
  Skeletonization skeletonization(*direct.mesh);
  const std::size_t proxy_size = std::max<std::size_t>(100, direct.mesh->number_of_vertices() / 3);
  mcs_test::change_options(skeletonization, [proxy_size](CGAL::Mesh_contraction_skeletonization_options& o) { o.proxy_vertex_count = proxy_size; });
  BOOST_TEST(skeletonization.uses_proxy());
  Skeleton skeleton;
  skeletonization(skeleton);
  const Skeleton_invariants s = invariants(skeleton), d = invariants(direct.refined);
  BOOST_TEST(s.components == 1u, name << ": " << s.str());
  BOOST_TEST(s.cycles == long(total_genus(*direct.mesh)), name << ": " << s.str());
  BOOST_TEST(check_partition(skeleton, *direct.mesh) == "", name);
  const CGAL::Side_of_triangle_mesh<Mesh, K> side(*direct.mesh);
  std::size_t outside_nodes = 0;
  for(auto n : CGAL::make_range(boost::vertices(skeleton)))
    if(side(skeleton[n].point) == CGAL::ON_UNBOUNDED_SIDE)
      ++outside_nodes;
  BOOST_TEST(outside_nodes == 0u, name << ": " << outside_nodes << " nodes outside");
  const double diagonal = bbox_diagonal(*direct.mesh);
  const Hausdorff_result h = skeleton_hausdorff(skeleton, direct.refined, 0.005 * diagonal);
  BOOST_TEST_MESSAGE(name << ": proxy " << s.str() << ", direct " << d.str() << ", Hausdorff "
                          << h.distance / diagonal * 100. << "% of the diagonal");
}

// Issue 5: with contract_at_full_resolution(), the contraction is the direct solve's, bit for bit
// (every vertex at the position the direct solve gives it), and only the surgery runs on the proxy,
// each proxy vertex at the contracted position of the input vertex it is. Forced on CGAL's
// elephant (genus 3) and eight (genus 2) with a proxy of a third of their vertices: the topology is
// kept, every vertex lands in one node, and the recorded collapses (the proxy's, then the
// surgery's) replay the surgery onto those contracted positions.
BOOST_DATA_TEST_CASE(full_resolution_contraction_under_a_proxy_surgery,
                     bdata::make(std::vector<std::string>{"elephant.off", "eight.off"}), name)
{
  const Pipeline& direct = pipeline(name);
  Skeletonization skeletonization(*direct.mesh);
  const std::size_t proxy_size = std::max<std::size_t>(100, direct.mesh->number_of_vertices() / 3);
  mcs_test::change_options(skeletonization, [proxy_size](CGAL::Mesh_contraction_skeletonization_options& o) { o.proxy_vertex_count = proxy_size; });
  mcs_test::change_options(skeletonization, [&](CGAL::Mesh_contraction_skeletonization_options& o) { o.contract_at_full_resolution = true; });
  BOOST_TEST(skeletonization.uses_proxy());
  BOOST_TEST(skeletonization.options().contract_at_full_resolution);
  skeletonization.contract_until_convergence();
  BOOST_TEST(skeletonization.iterations() == direct.skeletonization->iterations());
  std::size_t moved = 0;
  for(Vertex v : direct.mesh->vertices())
    moved += skeletonization.contracted_point(v) == direct.skeletonization->contracted_point(v) ? 0 : 1;
  BOOST_TEST(moved == 0u, name << ": " << moved << " vertices contracted elsewhere than by the direct solve");
  Skeleton unrefined, refined;
  skeletonization.connectivity_surgery(unrefined);
  BOOST_TEST(real_meshes::check_collapse_replay(*direct.mesh, skeletonization, unrefined, skeletonization.edge_collapses()) == "", name);
  skeletonization.refine_embedding(refined);
  const Skeleton_invariants s = invariants(refined);
  BOOST_TEST(s.components == 1u, name << ": " << s.str());
  BOOST_TEST(s.cycles == long(total_genus(*direct.mesh)), name << ": " << s.str());
  BOOST_TEST(check_partition(refined, *direct.mesh) == "", name);
  // the named parameter reaches it
  Skeleton from_function;
  CGAL::extract_mesh_contraction_skeleton(
    *direct.mesh, from_function,
    CGAL::parameters::proxy_vertex_count(skeletonization.options().proxy_vertex_count,
                                         CGAL::parameters::contract_at_full_resolution(true)));
  BOOST_TEST(identical(from_function, refined) == "", name);
}

// Issue 5: the proxy must keep the branches the direct solve finds. A uniform proxy whose edges
// are as long as a finger is thick loses the finger (man x4 on a 20000-vertex proxy: 15-16
// terminals against 27-30). Forced here at a quarter of the vertices on CGAL's man (fingers) and
// armadillo (fingers, toes, ears): a terminal of the direct solve is kept if the proxy's skeleton has
// a terminal within 3% of the diagonal. Both proxies must keep at least 85% of them, the
// thickness-aware one (the default) at least as many as the other, and both the topology. Measured
// with the squared edge length as the cost: thickness-aware man 22 of 25 against 19, armadillo 18
// of 18 against 15. With the cost relative to the input's spacing (proxy_simplification.h), the
// input's finer sampling of hands and feet is kept, and both keep man 23 of 25, armadillo 17 of 18.
BOOST_DATA_TEST_CASE(thickness_aware_proxy_keeps_thin_branches, bdata::make(std::vector<std::string>{"man.off", "armadillo.off"}), name)
{
  const Pipeline& direct = pipeline(name);
  const double diagonal = bbox_diagonal(*direct.mesh);
  const auto terminals = [](const Skeleton& g) {
    std::vector<Point> points;
    for(auto n : CGAL::make_range(boost::vertices(g)))
      if(boost::out_degree(n, g) == 1)
        points.push_back(g[n].point);
    return points;
  };
  const std::vector<Point> reference = terminals(direct.refined);
  BOOST_REQUIRE(reference.size() >= 10u);
  const auto kept = [&](const Skeleton& g) {
    const std::vector<Point> found = terminals(g);
    std::size_t count = 0;
    for(const Point& r : reference)
    {
      double nearest = std::numeric_limits<double>::infinity();
      for(const Point& f : found)
        nearest = std::min(nearest, std::sqrt(CGAL::squared_distance(r, f)));
      if(nearest < 0.03 * diagonal)
        ++count;
    }
    return count;
  };
  std::size_t kept_by[2] = {0, 0};
  for(bool adapt : {false, true})
  {
    Skeletonization skeletonization(*direct.mesh);
    const std::size_t proxy_size = direct.mesh->number_of_vertices() / 4;
    mcs_test::change_options(skeletonization, [proxy_size](CGAL::Mesh_contraction_skeletonization_options& o) { o.proxy_vertex_count = proxy_size; });
    mcs_test::change_options(skeletonization, [&](CGAL::Mesh_contraction_skeletonization_options& o) { o.proxy_adapts_to_thickness = adapt; });
    BOOST_TEST(skeletonization.uses_proxy());
    Skeleton skeleton;
    skeletonization(skeleton);
    const Skeleton_invariants s = invariants(skeleton);
    BOOST_TEST(s.components == 1u, name << ": " << s.str());
    BOOST_TEST(s.cycles == 0, name << ": " << s.str());
    BOOST_TEST(check_partition(skeleton, *direct.mesh) == "", name);
    kept_by[adapt] = kept(skeleton);
    BOOST_TEST_MESSAGE(name << (adapt ? ": thickness-aware proxy keeps " : ": proxy without the thin-part stage keeps ") << kept_by[adapt]
                            << " of the direct solve's " << reference.size() << " terminals, " << s.str());
  }
  for(bool adapt : {false, true})
    BOOST_TEST(double(kept_by[adapt]) >= 0.85 * double(reference.size()),
               name << (adapt ? ": thickness-aware " : ": without the thin-part stage ") << kept_by[adapt] << " of " << reference.size());
  BOOST_TEST(kept_by[1] >= kept_by[0], name << ": thickness-aware " << kept_by[1] << ", without the stage " << kept_by[0]);
}

// Issue 5: the proxy of a long thin tube must stay a mesh the contraction can use. A helical tube of
// radius 0.4 (coil radius 5, 10 turns, 16 vertices around and 2000 rings, 32002 vertices) on a
// 5000-vertex proxy: collapses along the tube made slivers up to 10 long (10% of the proxy's faces
// had an angle above 150 degrees, a vertex had 65 neighbours), the first iteration contracted the
// tube 20 times less than on a good proxy, and the skeleton of this one tube got 10 terminals and 8
// junctions. It must be a path.
BOOST_AUTO_TEST_CASE(proxy_of_a_long_tube_has_no_slivers)
{
  const Mesh mesh = make_helical_tube(5., 0.5, 0.4, 10., 2000, 16);
  BOOST_TEST_REQUIRE(CGAL::is_closed(mesh));
  const internal::Indexed_mesh indexed = indexed_mesh(mesh);
  internal::Proxy_simplification simplification(indexed, 5000, true);
  const internal::Proxy_mesh proxy = simplification.run();
  BOOST_TEST(proxy.mesh.number_of_vertices() <= 5000u);
  std::size_t obtuse = 0;
  std::vector<std::size_t> valence(proxy.mesh.number_of_vertices(), 0);
  for(const internal::Triangle& t : proxy.mesh.faces)
    for(int k = 0; k < 3; ++k)
    {
      ++valence[std::size_t(t[std::size_t(k)])];
      const Eigen::RowVector3d a = proxy.mesh.points.row(t[std::size_t(k)]);
      const Eigen::RowVector3d u = proxy.mesh.points.row(t[std::size_t((k + 1) % 3)]) - a;
      const Eigen::RowVector3d v = proxy.mesh.points.row(t[std::size_t((k + 2) % 3)]) - a;
      obtuse += u.dot(v) < std::cos(150. / 180. * CGAL_PI) * u.norm() * v.norm() ? 1 : 0;
    }
  BOOST_TEST(double(obtuse) < 0.01 * double(proxy.mesh.number_of_faces()), obtuse << " faces with an angle above 150 degrees");
  BOOST_TEST(*std::max_element(valence.begin(), valence.end()) <= 20u);

  Skeletonization skeletonization(mesh);
  mcs_test::change_options(skeletonization, [&](CGAL::Mesh_contraction_skeletonization_options& o) { o.proxy_vertex_count = 5000; });
  BOOST_TEST(skeletonization.uses_proxy());
  Skeleton skeleton;
  skeletonization(skeleton);
  const Skeleton_invariants s = invariants(skeleton);
  BOOST_TEST(s.terminals == 2u, s.str());
  BOOST_TEST(s.junctions == 0u, s.str());
  BOOST_TEST(s.components == 1u, s.str());
  BOOST_TEST(check_partition(skeleton, mesh) == "");
}

// Issue 5: the proxy keeps the input's sampling density, coarsened by the same factor everywhere, so
// that a part the input sampled finely (a hand or a face modelled finer than the torso) keeps its
// share of the vertices. Two spheres of the same size, one sampled 4 times finer than the other, on a
// proxy of a quarter of their vertices: each must keep about a quarter of its own. With the squared
// edge length alone as the cost, the fine sphere gave up vertices until its edges were as long as the
// coarse one's: the ratio of their vertex counts fell from 17 to below 4.
BOOST_AUTO_TEST_CASE(proxy_keeps_the_input_sampling_density)
{
  std::vector<Point> points, coarse_points;
  std::vector<Index_triangle> triangles, coarse_triangles;
  mesh_to_arrays(make_sphere(1., 64, 32), points, triangles);
  mesh_to_arrays(make_sphere(1., 16, 8), coarse_points, coarse_triangles);
  const std::size_t fine_count = points.size(), coarse_count = coarse_points.size();
  for(const Point& p : coarse_points)
    points.push_back(p + Vector(3., 0., 0.));
  for(Index_triangle t : coarse_triangles)
  {
    for(std::size_t& v : t)
      v += fine_count;
    triangles.push_back(t);
  }
  const Mesh mesh = mesh_from_arrays(points, triangles);
  const internal::Indexed_mesh indexed = indexed_mesh(mesh);
  const std::size_t target = (fine_count + coarse_count) / 4;
  for(bool thickness_aware : {false, true})
  {
    internal::Proxy_simplification simplification(indexed, target, thickness_aware);
    const internal::Proxy_mesh proxy = simplification.run();
    std::size_t fine_kept = 0, coarse_kept = 0;
    for(Eigen::Index i = 0; i < proxy.mesh.points.rows(); ++i)
      (proxy.mesh.points(i, 0) < 1.5 ? fine_kept : coarse_kept) += 1;
    BOOST_TEST_REQUIRE(coarse_kept > 0u);
    const double input_ratio = double(fine_count) / double(coarse_count);
    const double proxy_ratio = double(fine_kept) / double(coarse_kept);
    BOOST_TEST_MESSAGE("thickness-aware " << thickness_aware << ": fine sphere " << fine_count << " -> " << fine_kept
                       << " vertices, coarse sphere " << coarse_count << " -> " << coarse_kept);
    BOOST_TEST(proxy.mesh.number_of_vertices() <= target);
    BOOST_TEST(proxy_ratio > 0.7 * input_ratio, "ratio " << proxy_ratio << " against " << input_ratio);
    BOOST_TEST(proxy_ratio < 1.3 * input_ratio, "ratio " << proxy_ratio << " against " << input_ratio);
  }
}

// Issue 5: the second thread (inside-test tree built during the contraction) changes nothing.
BOOST_AUTO_TEST_CASE(same_result_with_one_or_two_threads)
{
  const Pipeline& two = pipeline("elephant.off");
  BOOST_TEST(two.skeletonization->options().parallel);
  Skeletonization sequential(*two.mesh);
  mcs_test::change_options(sequential, [&](CGAL::Mesh_contraction_skeletonization_options& o) { o.parallel = false; });
  Skeleton skeleton;
  sequential(skeleton);
  BOOST_TEST(identical(two.refined, skeleton) == "");
}

BOOST_AUTO_TEST_CASE(surgery_contracts_first)
{
  const Pipeline& p = pipeline("eight.off");
  Skeletonization s(*p.mesh);
  Skeleton skeleton;
  s.connectivity_surgery(skeleton);
  BOOST_TEST(s.is_converged());
  BOOST_TEST(identical(skeleton, p.unrefined) == "");
}

BOOST_AUTO_TEST_SUITE_END()

// =====================================================================================================
// The skeleton's structure (paper, Sections 7, 8.1 and 8.2; issue 47): branches, the volume hierarchy
// and pruning, the root, the bone skeleton.
BOOST_AUTO_TEST_SUITE(structure)

namespace {

const std::size_t removed_node = (std::numeric_limits<std::size_t>::max)();

/// A hand-made skeleton: node k at points[k] with radius radii[k] and input vertex k.
Skeleton graph_of(const std::vector<Point>& points, const std::vector<std::pair<std::size_t, std::size_t> >& edges,
                  const std::vector<double>& radii)
{
  Skeleton g;
  for(std::size_t k = 0; k < points.size(); ++k)
  {
    const Node n = add_vertex(g);
    g[n].point = points[k];
    g[n].radius = radii[k];
    g[n].vertices = {Vertex(static_cast<Mesh::size_type>(k))};
  }
  for(const auto& e : edges)
    add_edge(e.first, e.second, g);
  return g;
}

/// Whether the nodes hold each of the vertices 0, ..., count - 1 exactly once ("" if so).
std::string hand_made_partition(const Skeleton& g, std::size_t count)
{
  std::vector<int> seen(count, 0);
  for(std::size_t k = 0; k < num_vertices(g); ++k)
    for(Vertex v : g[k].vertices)
    {
      if(std::size_t(v.idx()) >= count)
        return "unknown vertex " + std::to_string(v.idx());
      ++seen[v.idx()];
    }
  for(std::size_t i = 0; i < count; ++i)
    if(seen[i] != 1)
      return "vertex " + std::to_string(i) + " is in " + std::to_string(seen[i]) + " nodes";
  return "";
}

/// A star by hand: centre 0 (radius 1) and arms of `arm_nodes[a]` nodes of radius `arm_radii[a]`,
/// spaced by 1 along the direction of angle 2 pi a / k in the xy plane.
Skeleton hand_made_star(const std::vector<std::size_t>& arm_nodes, const std::vector<double>& arm_radii)
{
  std::vector<Point> points{Point(0, 0, 0)};
  std::vector<double> radii{1.};
  std::vector<std::pair<std::size_t, std::size_t> > edges;
  for(std::size_t a = 0; a < arm_nodes.size(); ++a)
  {
    const double t = 2. * pi * double(a) / double(arm_nodes.size());
    std::size_t previous = 0;
    for(std::size_t i = 1; i <= arm_nodes[a]; ++i)
    {
      points.emplace_back(double(i) * std::cos(t), double(i) * std::sin(t), 0.);
      radii.push_back(arm_radii[a]);
      edges.emplace_back(previous, points.size() - 1);
      previous = points.size() - 1;
    }
  }
  return graph_of(points, edges, radii);
}

std::size_t terminal_count(const Skeleton& g)
{
  std::size_t t = 0;
  for(std::size_t k = 0; k < num_vertices(g); ++k)
    t += (out_degree(k, g) == 1) ? 1 : 0;
  return t;
}

/// Checks a bone skeleton: joints in breadth-first order (parent before child), every parent chain
/// reaches the root, every node of the root's component maps to a joint ("" if all holds).
template <class Bones>
std::string check_bones(const Bones& bones, const Skeleton& g)
{
  if(bones.joints.empty() || bones.root != 0 || bones.joints[0].parent != -1)
    return "no root joint 0 without parent";
  for(std::size_t j = 1; j < bones.joints.size(); ++j)
  {
    if(!(bones.joints[j].parent >= 0 && std::size_t(bones.joints[j].parent) < j))
      return "joint " + std::to_string(j) + " has parent " + std::to_string(bones.joints[j].parent);
    std::size_t steps = 0, k = j;
    while(bones.joints[k].parent != -1 && steps <= bones.joints.size())
    {
      k = std::size_t(bones.joints[k].parent);
      ++steps;
    }
    if(k != bones.root)
      return "the parent chain of joint " + std::to_string(j) + " does not reach the root";
  }
  for(std::size_t j = 0; j < bones.joints.size(); ++j)
    if(bones.joint_of_node[bones.joints[j].node] != j)
      return "the node of joint " + std::to_string(j) + " maps to another joint";
  for(std::size_t k = 0; k < num_vertices(g); ++k)
    if(bones.joint_of_node[k] == removed_node)
      return "node " + std::to_string(k) + " has no joint";
  return "";
}

double distance_between(const Point& a, const Point& b) { return std::sqrt(CGAL::squared_distance(a, b)); }

/// An L-shaped tube (radius 0.3): from (-2.5, 0, 0) to the origin, then to (0, 2.5, 0), round at the bend.
Mesh make_bent_tube()
{
  const Point a(-2.5, 0., 0.), b(0., 0., 0.), c(0., 2.5, 0.);
  const auto f = [a, b, c](const Point& p) {
    return smooth_min(distance_to_segment(p, a, b), distance_to_segment(p, b, c), 0.05) - 0.3;
  };
  return mesh_implicit(f, b, 3., 0.07, 0.007);
}

const Pipeline& bent_tube_pipeline()
{
  static std::unique_ptr<Pipeline> p = run_pipeline(make_bent_tube());
  return *p;
}

/// The terminal node nearest `q`.
std::size_t terminal_nearest(const Skeleton& g, const Point& q)
{
  std::size_t best = num_vertices(g);
  for(std::size_t k = 0; k < num_vertices(g); ++k)
    if(out_degree(k, g) == 1 && (best == num_vertices(g) || CGAL::squared_distance(g[k].point, q) < CGAL::squared_distance(g[best].point, q)))
      best = k;
  return best;
}

} // namespace

// Branches by hand: a star, a cycle without junction, an isolated node, a loop at a junction.
BOOST_AUTO_TEST_CASE(branches_of_hand_made_graphs)
{
  const Skeleton star = hand_made_star({1, 2, 3}, {0.1, 0.2, 0.3});
  const std::vector<CGAL::Skeleton_branch> b = CGAL::skeleton_branches(star);
  BOOST_TEST_REQUIRE(b.size() == 3u);
  for(std::size_t a = 0; a < 3; ++a)
  {
    BOOST_TEST(b[a].nodes.front() == 0u); // from the junction
    BOOST_TEST(b[a].nodes.size() == a + 2);
    BOOST_TEST(!b[a].is_cycle);
    BOOST_TEST(b[a].length == double(a + 1), boost::test_tools::tolerance(1e-12));
    const double r = 0.1 * double(a + 1);
    BOOST_TEST(b[a].volume == double(a + 1) * r * r * r, boost::test_tools::tolerance(1e-12)); // the junction is no branch's
    BOOST_TEST(b[a].vertex_count == a + 1);
  }

  // a square cycle and an isolated node
  const Skeleton ring = graph_of({Point(0, 0, 0), Point(1, 0, 0), Point(1, 1, 0), Point(0, 1, 0), Point(5, 5, 5)},
                                 {{0, 1}, {1, 2}, {2, 3}, {3, 0}}, {1., 1., 1., 1., 2.});
  const std::vector<CGAL::Skeleton_branch> rb = CGAL::skeleton_branches(ring);
  BOOST_TEST_REQUIRE(rb.size() == 2u);
  BOOST_TEST(rb[0].nodes == std::vector<std::size_t>{4}); // isolated nodes first (degree != 2)
  BOOST_TEST(rb[0].volume == 8.);
  BOOST_TEST(rb[0].length == 0.);
  BOOST_TEST(rb[1].is_cycle);
  BOOST_TEST(rb[1].nodes.size() == 5u);
  BOOST_TEST(rb[1].nodes.front() == 0u);
  BOOST_TEST(rb[1].nodes.back() == 0u);
  BOOST_TEST(rb[1].length == 4., boost::test_tools::tolerance(1e-12));
  BOOST_TEST(rb[1].volume == 4.);
  BOOST_TEST(rb[1].vertex_count == 4u);

  // a loop at junction 0 (0-1-2-0) and an arm 0-3-4
  const Skeleton lollipop = graph_of({Point(0, 0, 0), Point(1, 1, 0), Point(1, -1, 0), Point(-1, 0, 0), Point(-2, 0, 0)},
                                     {{0, 1}, {1, 2}, {2, 0}, {0, 3}, {3, 4}}, {1., .5, .5, .1, .1});
  const std::vector<CGAL::Skeleton_branch> lb = CGAL::skeleton_branches(lollipop);
  BOOST_TEST_REQUIRE(lb.size() == 2u);
  std::size_t cycles = 0;
  for(const auto& x : lb)
    if(x.is_cycle)
    {
      ++cycles;
      BOOST_TEST(x.nodes.front() == 0u);
      BOOST_TEST(x.nodes.back() == 0u);
      BOOST_TEST(x.volume == 0.25, boost::test_tools::tolerance(1e-12)); // not the junction's 1
    }
  BOOST_TEST(cycles == 1u);
}

// The hierarchy of Section 7 on a hand-made star with arms of different volumes: the smallest goes
// first, each removal keeps every vertex in one node, and the last arm pair stays as one path.
BOOST_AUTO_TEST_CASE(pruning_removes_the_smallest_terminal_branch_first)
{
  const Skeleton star = hand_made_star({3, 2, 4, 1}, {0.3, 0.2, 0.25, 0.1}); // volumes .081 .016 .0625 .001
  const std::size_t count = num_vertices(star);
  double total = 0.;
  for(std::size_t k = 0; k < count; ++k)
    total += std::pow(star[k].radius, 3);

  // level between the two smallest arms: only the smallest goes
  Skeleton one = star;
  CGAL::Skeleton_pruning_level level;
  level.volume_fraction = 0.01 / total;
  const CGAL::Skeleton_pruning_result r1 = CGAL::prune_skeleton(one, level);
  BOOST_TEST_REQUIRE(r1.removed.size() == 1u);
  BOOST_TEST(r1.removed[0].nodes == (std::vector<std::size_t>{10, 0}));
  BOOST_TEST(r1.removed[0].junction == 0u);
  BOOST_TEST(r1.total_volume == total, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(num_vertices(one) == count - 1);
  BOOST_TEST(terminal_count(one) == 3u);
  BOOST_TEST(hand_made_partition(one, count) == "");
  BOOST_TEST(r1.new_index[10] == removed_node);
  BOOST_TEST(one[r1.new_index[0]].vertices.size() == 2u);

  // the whole hierarchy: arms by volume; once two arms are left the junction is a regular node of
  // one path, which is kept
  Skeleton all = star;
  level = CGAL::Skeleton_pruning_level();
  level.max_branches = 1;
  const CGAL::Skeleton_pruning_result r = CGAL::prune_skeleton(all, level);
  BOOST_TEST_REQUIRE(r.removed.size() == 2u);
  BOOST_TEST(r.removed[0].volume == 0.001, boost::test_tools::tolerance(1e-9));
  BOOST_TEST(r.removed[1].volume == 0.016, boost::test_tools::tolerance(1e-9));
  BOOST_TEST(r.removed[1].vertex_count == 2u);
  BOOST_TEST(CGAL::skeleton_branches(all).size() == 1u);
  BOOST_TEST(terminal_count(all) == 2u);
  BOOST_TEST(hand_made_partition(all, count) == "");

  // a branch count: keep three branches
  Skeleton three = star;
  level.max_branches = 3;
  BOOST_TEST(CGAL::prune_skeleton(three, level).removed.size() == 1u);
  BOOST_TEST(CGAL::skeleton_branches(three).size() == 3u);

  // nothing by default
  Skeleton untouched = star;
  BOOST_TEST(CGAL::prune_skeleton(untouched, CGAL::Skeleton_pruning_level()).removed.empty());
  BOOST_TEST(identical(untouched, star) == "");
}

// No branch on a cycle is removed, even at the largest level: the cycles and components stay.
BOOST_AUTO_TEST_CASE(pruning_keeps_cycles_and_components)
{
  // a loop at junction 0 with two arms, one of them long; a separate path; an isolated node
  const Skeleton g = graph_of({Point(0, 0, 0), Point(1, 1, 0), Point(1, -1, 0), Point(-1, 0, 0), Point(-2, 0, 0),
                               Point(0, 1, 0), Point(9, 0, 0), Point(9, 1, 0), Point(20, 0, 0)},
                              {{0, 1}, {1, 2}, {2, 0}, {0, 3}, {3, 4}, {0, 5}, {6, 7}}, {1., .1, .1, .2, .2, .3, .1, .1, .1});
  Skeleton pruned = g;
  CGAL::Skeleton_pruning_level level;
  level.volume_fraction = 0.999;
  level.max_branches = 0;
  const CGAL::Skeleton_pruning_result r = CGAL::prune_skeleton(pruned, level);
  BOOST_TEST(r.removed.size() == 2u); // both arms, never the loop
  BOOST_TEST(CGAL::number_of_independent_cycles(pruned) == CGAL::number_of_independent_cycles(g));
  BOOST_TEST(invariants(pruned).components == invariants(g).components);
  BOOST_TEST(hand_made_partition(pruned, num_vertices(g)) == "");
  const std::vector<CGAL::Skeleton_branch> b = CGAL::skeleton_branches(pruned);
  BOOST_TEST(b.size() == 3u); // the isolated node, the path, the loop (a cycle now: its junction has degree 2)
  BOOST_TEST(std::count_if(b.begin(), b.end(), [](const CGAL::Skeleton_branch& x) { return x.is_cycle; }) == 1);
}

// A k-armed star (generated, contracted, refined): k arms at a small level and at the default level,
// the smallest lost first as the level grows (each level's removals extend the previous one's),
// every vertex in one node.
BOOST_DATA_TEST_CASE(star_pruning_sequence, bdata::make(std::vector<std::size_t>{3, 5}), k)
{
  const Pipeline& p = pipeline("gen:star" + std::to_string(k));
  BOOST_TEST_REQUIRE(terminal_count(p.refined) == k);
  std::vector<CGAL::Skeleton_removed_branch> previous;
  std::size_t previous_terminals = k;
  for(double fraction : {0., 0.005, 0.02, 0.05, 0.1, 0.2, 0.5, 0.9})
  {
    Skeleton s = p.refined;
    CGAL::Skeleton_pruning_level level;
    level.volume_fraction = fraction;
    const CGAL::Skeleton_pruning_result r = CGAL::prune_skeleton(s, level);
    BOOST_TEST(check_partition(s, *p.mesh) == "", "level " << fraction);
    BOOST_TEST(invariants(s).cycles == 0);
    BOOST_TEST(invariants(s).components == 1u);
    if(fraction <= 0.005)
      BOOST_TEST(terminal_count(s) == k, "level " << fraction << ": " << invariants(s).str());
    BOOST_TEST(terminal_count(s) <= previous_terminals);
    BOOST_TEST(terminal_count(s) >= 2u);
    previous_terminals = terminal_count(s);
    BOOST_TEST_REQUIRE(r.removed.size() >= previous.size());
    for(std::size_t i = 0; i < previous.size(); ++i)
      BOOST_TEST(r.removed[i].nodes == previous[i].nodes, "level " << fraction << ": removal " << i << " changed");
    for(std::size_t i = 1; i < r.removed.size(); ++i)
      BOOST_TEST(r.removed[i - 1].volume <= r.removed[i].volume);
    BOOST_TEST_MESSAGE("star " << k << ", level " << fraction << ": " << r.removed.size() << " removed, "
                                << CGAL::skeleton_branches(s).size() << " branches, " << terminal_count(s) << " terminals");
    previous = r.removed;
  }
  // the default level keeps every arm: an arm is a limb, not noise
  Skeleton s = p.refined;
  const CGAL::Skeleton_pruning_result r = CGAL::prune_skeleton(s, CGAL::default_skeleton_pruning_level());
  BOOST_TEST(r.removed.empty());
  BOOST_TEST(terminal_count(s) == k);
}

// Section 8.2: the root of a star, by the contraction paths' volumes, is at its centre (the ball of
// radius 1 at the origin); a user's root that is not a node is refused.
BOOST_DATA_TEST_CASE(root_of_a_star_is_its_centre, bdata::make(std::vector<std::size_t>{3, 5}), k)
{
  const Pipeline& p = pipeline("gen:star" + std::to_string(k));
  const auto volumes = CGAL::contraction_path_volumes(*p.mesh, *p.skeletonization);
  BOOST_TEST(volumes.size() == p.mesh->number_of_vertices());
  double sum = 0.;
  for(const auto& v : volumes)
  {
    BOOST_TEST(v.second >= 0.);
    sum += v.second;
  }
  // the paths fill the volume roughly: the star's volume is about 4/3 pi + k * pi 0.25^2 * 1.5, in
  // units of the bounding-box diagonal cubed
  const CGAL::Bbox_3 box = CGAL::Polygon_mesh_processing::bbox(*p.mesh);
  const double diagonal = std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin())
                                    + CGAL::square(box.zmax() - box.zmin()));
  const double expected = (4. / 3. * pi + double(k) * pi * 0.0625 * 1.5) / (diagonal * diagonal * diagonal);
  BOOST_TEST(sum > 0.3 * expected, "summed path volumes " << sum << " vs the star's " << expected);
  BOOST_TEST(sum < 3. * expected, "summed path volumes " << sum << " vs the star's " << expected);
  const std::size_t root = CGAL::skeleton_root(p.refined, volumes);
  BOOST_TEST(distance_between(p.refined[root].point, Point(0, 0, 0)) < 0.6, "root at " << p.refined[root].point);
  // each arm's share of the path volumes is a few percent of the star's, and the branches' shares
  // add up to at most the whole (the junctions belong to no branch)
  double branches_sum = 0.;
  for(const CGAL::Skeleton_branch& b : CGAL::skeleton_branches(p.refined, volumes))
  {
    branches_sum += b.path_volume;
    if(out_degree(b.nodes.front(), p.refined) == 1 || out_degree(b.nodes.back(), p.refined) == 1)
    {
      BOOST_TEST(b.path_volume > 0.005 * sum);
      BOOST_TEST(b.path_volume < 0.5 * sum);
    }
  }
  BOOST_TEST(branches_sum <= sum * (1. + 1e-12));
  const auto bones = CGAL::bone_skeleton(p.refined, root);
  BOOST_TEST(check_bones(bones, p.refined) == "");
  std::size_t leaves = 0;
  for(std::size_t j = 0; j < bones.joints.size(); ++j)
    leaves += std::none_of(bones.joints.begin(), bones.joints.end(),
                           [j](const CGAL::Bone_skeleton_joint<Point>& x) { return x.parent == std::ptrdiff_t(j); }) ? 1 : 0;
  BOOST_TEST(leaves == k);
}

// A straight capsule rooted at an end is one bone; rooted at the largest region it is at most two
// collinear bones (the root is always a joint). (The regions of a uniform tube have about the same
// volume: the root of Section 8.2 may be anywhere along it, here near an end.)
BOOST_AUTO_TEST_CASE(bone_skeleton_of_a_capsule_is_one_bone)
{
  const Pipeline& p = pipeline("gen:capsule");
  const std::size_t end = terminal_nearest(p.refined, Point(0, 0, -0.5 * capsule_length()));
  const auto bones = CGAL::bone_skeleton(p.refined, end);
  BOOST_TEST(check_bones(bones, p.refined) == "");
  BOOST_TEST(bones.joints.size() == 2u, bones.joints.size() << " joints from " << num_vertices(p.refined) << " nodes");
  const auto mapped = CGAL::bone_of_each_vertex(p.refined, bones);
  BOOST_TEST(mapped.size() == p.mesh->number_of_vertices());
  const std::size_t root = CGAL::skeleton_root(p.refined, CGAL::contraction_path_volumes(*p.mesh, *p.skeletonization));
  BOOST_TEST_MESSAGE("capsule: root node " << root << " at " << p.refined[root].point);
  const auto from_middle = CGAL::bone_skeleton(p.refined, root);
  BOOST_TEST(check_bones(from_middle, p.refined) == "");
  BOOST_TEST(from_middle.joints.size() <= 3u);
}

// A bent tube gets a joint at the bend: by hand (an L of nodes 0.25 apart, with a little zigzag
// that the threshold removes) and generated (an L-shaped tube through the whole pipeline).
BOOST_AUTO_TEST_CASE(bent_tube_gets_a_joint_at_the_bend)
{
  std::vector<Point> points;
  std::vector<std::pair<std::size_t, std::size_t> > edges;
  for(int i = -10; i <= 10; ++i)
  {
    const double wiggle = (i % 2 == 0) ? 0. : 0.02;
    points.push_back(i <= 0 ? Point(0.25 * i, wiggle, 0.) : Point(wiggle, 0.25 * i, 0.));
    if(points.size() > 1)
      edges.emplace_back(points.size() - 2, points.size() - 1);
  }
  const Skeleton l = graph_of(points, edges, std::vector<double>(points.size(), 0.3));
  const auto bones = CGAL::bone_skeleton(l, 0);
  BOOST_TEST(check_bones(bones, l) == "");
  BOOST_TEST_REQUIRE(bones.joints.size() == 3u);
  BOOST_TEST(bones.joints[1].node == 10u); // the corner
  BOOST_TEST(bones.joints[2].node == 20u);
  BOOST_TEST(bones.joints[2].parent == 1);
  // every node before the corner is on the corner's bone, every node after it on the end's
  for(std::size_t k = 1; k <= 10; ++k)
    BOOST_TEST(bones.joint_of_node[k] == 1u);
  for(std::size_t k = 11; k <= 20; ++k)
    BOOST_TEST(bones.joint_of_node[k] == 2u);
  BOOST_TEST(bones.joint_of_node[0] == 0u);
  // a threshold of 0 keeps every node; one above the corner's 90 degrees makes one bone
  BOOST_TEST(CGAL::bone_skeleton(l, 0, 0.).joints.size() == points.size());
  BOOST_TEST(CGAL::bone_skeleton(l, 0, 91.).joints.size() == 2u);

  // the generated tube can have a spur at the outside of the bend (the mesher's output depends on
  // what ran before in the process; seen: 2 nodes, 3.4% of the volume, against 40% and 50% for the
  // two arms): the pruning removes it
  const Pipeline& p = bent_tube_pipeline();
  Skeleton s = p.refined;
  CGAL::Skeleton_pruning_level level;
  level.volume_fraction = 0.1;
  const CGAL::Skeleton_pruning_result pruning = CGAL::prune_skeleton(s, level);
  for(const auto& r : pruning.removed)
    BOOST_TEST_MESSAGE("bent tube: removed a branch of " << r.nodes.size() - 1 << " nodes, volume "
                                                         << r.volume / pruning.total_volume << " of the total");
  for(const auto& b : CGAL::skeleton_branches(p.refined))
    BOOST_TEST_MESSAGE("bent tube: branch " << b.nodes.size() << " nodes from " << p.refined[b.nodes.front()].point << " to "
                       << p.refined[b.nodes.back()].point << ", volume " << b.volume / pruning.total_volume << ", length " << b.length);
  BOOST_TEST_REQUIRE(terminal_count(s) == 2u, invariants(p.refined).str());
  const std::size_t end = terminal_nearest(s, Point(-2.5, 0, 0));
  const auto tube = CGAL::bone_skeleton(s, end);
  BOOST_TEST(check_bones(tube, s) == "");
  BOOST_TEST(tube.joints.size() >= 3u);
  BOOST_TEST(tube.joints.size() <= 5u);
  double nearest_to_bend = std::numeric_limits<double>::infinity();
  for(std::size_t j = 1; j + 1 < tube.joints.size(); ++j)
  {
    const double d = distance_between(tube.joints[j].position, Point(0, 0, 0));
    nearest_to_bend = (std::min)(nearest_to_bend, d);
    BOOST_TEST(d < 1., "inner joint " << j << " at " << tube.joints[j].position);
  }
  BOOST_TEST(nearest_to_bend < 0.6);
  BOOST_TEST(CGAL::bone_of_each_vertex(s, tube).size() == p.mesh->number_of_vertices());
  BOOST_TEST_MESSAGE("bent tube: " << num_vertices(s) << " nodes, " << tube.joints.size() << " joints");
}

// A cycle is cut where the search fronts meet: a hexagonal ring rooted at node 0 loses an edge
// next to the node opposite the root (3-4 of 0-1-2-3-4-5-0), and the result is a tree.
BOOST_AUTO_TEST_CASE(bone_skeleton_cuts_a_cycle)
{
  std::vector<Point> points;
  std::vector<std::pair<std::size_t, std::size_t> > edges;
  for(std::size_t i = 0; i < 6; ++i)
  {
    points.emplace_back(std::cos(pi * double(i) / 3.), std::sin(pi * double(i) / 3.), 0.);
    edges.emplace_back(i, (i + 1) % 6);
  }
  const Skeleton ring = graph_of(points, edges, std::vector<double>(6, 0.1));
  const auto bones = CGAL::bone_skeleton(ring, 0, 0.);
  BOOST_TEST(check_bones(bones, ring) == "");
  BOOST_TEST_REQUIRE(bones.joints.size() == 6u);
  // the BFS tree: 0 -> 1 -> 2 and 0 -> 5 -> 4 -> 3 (or 0 -> 1 -> 2 -> 3): edge 2-3 or 3-4 is cut
  std::size_t bones_at_3 = 0;
  for(const auto& j : bones.joints)
    if(j.parent >= 0 && (j.node == 3 || bones.joints[std::size_t(j.parent)].node == 3))
      ++bones_at_3;
  BOOST_TEST(bones_at_3 == 1u); // node 3 (opposite the root) is a leaf
  // on the elephant (3 cycles), the bone skeleton is a tree over every node, every vertex on a bone
  const Pipeline& p = pipeline("elephant.off");
  Skeleton s = p.refined;
  CGAL::Skeleton_pruning_level level;
  level.volume_fraction = 0.01;
  CGAL::prune_skeleton(s, level);
  const std::size_t root = CGAL::skeleton_root(s, CGAL::contraction_path_volumes(*p.mesh, *p.skeletonization));
  const auto elephant = CGAL::bone_skeleton(s, root);
  BOOST_TEST(check_bones(elephant, s) == "");
  BOOST_TEST(elephant.joints.size() <= num_vertices(s));
  BOOST_TEST(CGAL::bone_of_each_vertex(s, elephant).size() == p.mesh->number_of_vertices());
  BOOST_TEST_MESSAGE("elephant: " << num_vertices(s) << " nodes at level 0.01, " << elephant.joints.size()
                                  << " joints, root at " << s[root].point);
}

// CGAL's elephant at every level: each vertex in one node, cycles (3) and components (1) kept, the
// removed volumes in increasing order.
BOOST_AUTO_TEST_CASE(elephant_pruning_keeps_the_mapping_and_the_cycles)
{
  const Pipeline& p = pipeline("elephant.off");
  const std::size_t cycles = CGAL::number_of_independent_cycles(p.refined);
  BOOST_TEST(cycles == 3u);
  std::size_t previous_nodes = num_vertices(p.refined) + 1;
  for(double fraction : {0., 0.001, 0.01, 0.05, 0.2, 0.5, 0.99})
    for(std::size_t max_branches : {(std::numeric_limits<std::size_t>::max)(), std::size_t(1)})
    {
      Skeleton s = p.refined;
      CGAL::Skeleton_pruning_level level;
      level.volume_fraction = fraction;
      level.max_branches = max_branches;
      const CGAL::Skeleton_pruning_result r = CGAL::prune_skeleton(s, level);
      BOOST_TEST(check_partition(s, *p.mesh) == "", "level " << fraction << ", " << max_branches);
      BOOST_TEST(CGAL::number_of_independent_cycles(s) == cycles);
      BOOST_TEST(invariants(s).components == 1u);
      for(std::size_t i = 1; i < r.removed.size(); ++i)
        BOOST_TEST(r.removed[i - 1].volume <= r.removed[i].volume);
      std::size_t kept = 0;
      for(std::size_t k = 0; k < r.new_index.size(); ++k)
        kept += r.new_index[k] != removed_node ? 1 : 0;
      BOOST_TEST(kept == num_vertices(s));
      if(max_branches != 1)
      {
        BOOST_TEST(num_vertices(s) <= previous_nodes);
        previous_nodes = num_vertices(s);
      }
      else // the whole hierarchy: only the cycles' branches and what joins them are left
        for(const CGAL::Skeleton_branch& b : CGAL::skeleton_branches(s))
          BOOST_TEST(!(out_degree(b.nodes.front(), s) == 1 || out_degree(b.nodes.back(), s) == 1));
      BOOST_TEST_MESSAGE("elephant, level " << fraction << ", max " << max_branches << ": " << r.removed.size()
                                            << " removed, " << CGAL::skeleton_branches(s).size() << " branches");
    }
}

// Bad values are usage errors with a message.
BOOST_AUTO_TEST_CASE(bad_values_throw)
{
  const Skeleton star = hand_made_star({2, 2, 2}, {0.1, 0.1, 0.1});
  const auto kind_is_invalid = [](const CGAL::Mesh_contraction_skeletonization_error& e) {
    return e.kind() == CGAL::Mesh_contraction_skeletonization_error::INVALID_PARAMETER && std::string(e.what()).size() > 20;
  };
  for(double fraction : {-0.1, 1., 2., std::numeric_limits<double>::quiet_NaN()})
  {
    Skeleton s = star;
    CGAL::Skeleton_pruning_level level;
    level.volume_fraction = fraction;
    BOOST_CHECK_EXCEPTION(CGAL::prune_skeleton(s, level), CGAL::Mesh_contraction_skeletonization_error, kind_is_invalid);
  }
  BOOST_CHECK_EXCEPTION(CGAL::bone_skeleton(star, num_vertices(star)), CGAL::Mesh_contraction_skeletonization_error,
                        kind_is_invalid);
  for(double angle : {-1., 180., 400., std::numeric_limits<double>::quiet_NaN()})
    BOOST_CHECK_EXCEPTION(CGAL::bone_skeleton(star, 0, angle), CGAL::Mesh_contraction_skeletonization_error, kind_is_invalid);
  BOOST_CHECK_EXCEPTION(CGAL::skeleton_root(Skeleton(), [](Vertex) { return 1.; }), CGAL::Mesh_contraction_skeletonization_error,
                        kind_is_invalid);
  BOOST_CHECK_NO_THROW(CGAL::bone_skeleton(star, 0, 0.));
}

BOOST_AUTO_TEST_SUITE_END()
