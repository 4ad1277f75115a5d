// Copyright (c) 2026 The Mesh_contraction_skeletonization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// === Any input to a skeleton: make_skeletonizable_mesh() (holes filled, alpha wrap, point sets)
//
// A corpus of the inputs people have, generated from CGAL's meshes and from shapes with known
// axes: holes, cracks, flipped and duplicate faces, non-manifold edges, crossing and nested shells,
// triangle soups, small meshes, point clouds with noise and outliers; plus CGAL's own open meshes
// and point sets. Every input gives a skeleton or a clear error, and every input vertex or point
// lands in exactly one node. Suites: corpus, shapes, point_sets.

#define BOOST_TEST_MODULE input_routes
#include <boost/test/unit_test.hpp>

#include "mcs_test_compare.h"
#include "mcs_test_implicit_shapes.h"
#include "mcs_test_shapes.h"
#include "mcs/read_triangle_mesh.h"

#include <CGAL/Mesh_contraction_skeletonization.h>
#include <CGAL/Mesh_contraction_skeletonization/make_skeletonizable_mesh.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <set>
#include <string>
#include <vector>

using namespace mcs_test;

namespace {

typedef std::vector<std::vector<std::size_t> > Polygons;

struct Soup
{
  std::vector<Point> points;
  Polygons polygons;
};

Soup soup_of(const Mesh& mesh)
{
  Soup s;
  std::vector<Index_triangle> triangles;
  mesh_to_arrays(mesh, s.points, triangles);
  for(const Index_triangle& t : triangles)
    s.polygons.push_back({std::size_t(t[0]), std::size_t(t[1]), std::size_t(t[2])});
  return s;
}

Soup merged(const Soup& a, const Soup& b)
{
  Soup s = a;
  for(const Point& p : b.points)
    s.points.push_back(p);
  for(std::vector<std::size_t> f : b.polygons)
  {
    for(std::size_t& v : f)
      v += a.points.size();
    s.polygons.push_back(f);
  }
  return s;
}

Point centroid(const Soup& s, const std::vector<std::size_t>& f)
{
  double x = 0., y = 0., z = 0.;
  for(std::size_t v : f)
    x += s.points[v].x(), y += s.points[v].y(), z += s.points[v].z();
  return Point(x / f.size(), y / f.size(), z / f.size());
}

double diagonal_of(const std::vector<Point>& points)
{
  const CGAL::Bbox_3 b = CGAL::bbox_3(points.begin(), points.end());
  return std::sqrt(CGAL::square(b.xmax() - b.xmin()) + CGAL::square(b.ymax() - b.ymin()) + CGAL::square(b.zmax() - b.zmin()));
}

// The faces whose centroid lies in one of `count` balls of radius `radius` around random vertices
// removed: a scan's holes, a neck left open.
Soup with_holes(const Soup& s, std::size_t count, double radius, unsigned seed)
{
  std::mt19937 rng(seed);
  std::vector<Point> centres;
  for(std::size_t k = 0; k < count; ++k)
    centres.push_back(s.points[rng() % s.points.size()]);
  Soup out;
  out.points = s.points;
  for(const auto& f : s.polygons)
  {
    const Point c = centroid(s, f);
    if(std::none_of(centres.begin(), centres.end(), [&](const Point& q) { return CGAL::squared_distance(c, q) < radius * radius; }))
      out.polygons.push_back(f);
  }
  return out;
}

// A crack: the faces on one side of a plane no longer share the vertices they had with the other
// side (each such vertex duplicated, moved by `gap` along the plane's normal).
Soup with_crack(const Soup& s, double gap)
{
  Soup out = s;
  const CGAL::Bbox_3 b = CGAL::bbox_3(s.points.begin(), s.points.end());
  const double cut = 0.5 * (b.xmin() + b.xmax());
  std::vector<std::size_t> copy(s.points.size(), std::size_t(-1));
  for(auto& f : out.polygons)
  {
    if(centroid(s, f).x() < cut)
      continue;
    for(std::size_t& v : f)
    {
      if(copy[v] == std::size_t(-1))
      {
        copy[v] = out.points.size();
        out.points.push_back(s.points[v] + Vector(gap, 0., 0.));
      }
      v = copy[v];
    }
  }
  return out;
}

Mesh placed_capsule(const Point& a, const Point& b, double radius, std::size_t n_around, std::size_t body_rings)
{
  const Vector axis = b - a;
  const double length = std::sqrt(axis.squared_length());
  const Mesh capsule = make_capsule(radius, length, n_around, body_rings);
  const Vector w = axis / length;
  const Vector helper = std::abs(w.x()) < 0.9 ? Vector(1., 0., 0.) : Vector(0., 1., 0.);
  Vector u = CGAL::cross_product(w, helper);
  u = u / std::sqrt(u.squared_length());
  const Vector v = CGAL::cross_product(w, u);
  const Point mid = a + 0.5 * axis;
  return transformed(capsule, [&](const Point& p) { return mid + p.x() * u + p.y() * v + p.z() * w; });
}

// === Running the route and the pipeline

struct Outcome
{
  CGAL::Input_wrap_report route;
  Skeleton skeleton;
  std::vector<std::size_t> node_of_input;
  Skeleton_invariants invariants;
  std::size_t tunnels = 0;
};

Outcome skeletonize(const Soup& s, const CGAL::Skeletonizable_mesh_options& options = CGAL::Skeletonizable_mesh_options())
{
  Outcome o;
  Mesh mesh;
  CGAL::Triangle_mesh_repair_report report;
  o.route = CGAL::make_skeletonizable_mesh(s.points, s.polygons, mesh, report, "input", options);
  BOOST_REQUIRE(CGAL::is_closed(mesh) && CGAL::is_triangle_mesh(mesh));
  Skeletonization mcs(mesh);
  mcs.contract_until_convergence();
  mcs.connectivity_surgery(o.skeleton);
  mcs.refine_embedding(o.skeleton);
  o.tunnels = mcs.number_of_tunnels();
  o.node_of_input = CGAL::nodes_of_input_vertices(o.skeleton, report, s.points);
  o.invariants = invariants(o.skeleton);
  return o;
}

// Every input vertex in exactly one node (a node may stand for wrap vertices only, where no input
// vertex is nearest to them).
void check_mapping(const Outcome& o, const Soup& s)
{
  BOOST_REQUIRE_EQUAL(o.node_of_input.size(), s.points.size());
  for(std::size_t i = 0; i < s.points.size(); ++i)
    BOOST_REQUIRE_MESSAGE(o.node_of_input[i] < num_vertices(o.skeleton), "input vertex " << i << " has no node");
}

const char* route_name(CGAL::Input_route r)
{
  return r == CGAL::Input_route::WRAPPED         ? "wrapped"
         : r == CGAL::Input_route::SHELLS_UNITED ? "shells united"
         : r == CGAL::Input_route::HOLES_FILLED  ? "holes filled"
                                                 : "as given";
}

// Mean distance from the samples of `a` to those of `b` (brute force; a few thousand samples).
double mean_distance(const std::vector<Point>& a, const std::vector<Point>& b)
{
  double sum = 0.;
  for(const Point& p : a)
  {
    double best = std::numeric_limits<double>::infinity();
    for(const Point& q : b)
      best = (std::min)(best, CGAL::squared_distance(p, q));
    sum += std::sqrt(best);
  }
  return sum / double(a.size());
}

// The mean symmetric distance of skelcompare.py: samples 0.2% of the diagonal apart.
double mean_symmetric_distance(const Skeleton& a, const Skeleton& b, double diagonal)
{
  const std::vector<Point> sa = sample_skeleton(a, 0.002 * diagonal), sb = sample_skeleton(b, 0.002 * diagonal);
  return 0.5 * (mean_distance(sa, sb) + mean_distance(sb, sa));
}

Soup sampled_points(const Mesh& mesh, std::size_t n, double noise, double outlier_fraction, unsigned seed)
{
  std::vector<Point> points;
  std::vector<Index_triangle> triangles;
  mesh_to_arrays(mesh, points, triangles);
  std::vector<double> area;
  for(const Index_triangle& t : triangles)
    area.push_back(std::sqrt(CGAL::squared_area(points[t[0]], points[t[1]], points[t[2]])));
  std::mt19937 rng(seed);
  std::discrete_distribution<std::size_t> pick(area.begin(), area.end());
  std::uniform_real_distribution<double> unit(0., 1.);
  const double diagonal = diagonal_of(points);
  std::normal_distribution<double> gauss(0., noise * diagonal);
  Soup s;
  for(std::size_t k = 0; k < n; ++k)
  {
    const Index_triangle& t = triangles[pick(rng)];
    double u = unit(rng), v = unit(rng);
    if(u + v > 1.)
      u = 1. - u, v = 1. - v;
    const Point& a = points[t[0]];
    const Point p = a + u * (points[t[1]] - a) + v * (points[t[2]] - a);
    s.points.push_back(noise > 0. ? p + Vector(gauss(rng), gauss(rng), gauss(rng)) : p);
  }
  const CGAL::Bbox_3 b = CGAL::bbox_3(points.begin(), points.end());
  for(std::size_t k = 0; k < std::size_t(outlier_fraction * n); ++k)
    s.points.push_back(Point(b.xmin() + unit(rng) * (b.xmax() - b.xmin()), b.ymin() + unit(rng) * (b.ymax() - b.ymin()),
                             b.zmin() + unit(rng) * (b.zmax() - b.zmin())));
  return s;
}

} // namespace

// =================================================================================================
BOOST_AUTO_TEST_SUITE(corpus)

// Broken copies of CGAL's elephant (one object, genus 3): each gives one connected skeleton, with
// every input vertex in one node, by the route that its defect calls for.
BOOST_AUTO_TEST_CASE(broken_elephants_give_one_skeleton_each)
{
  const Mesh elephant = read_mesh("elephant.off");
  const Soup clean = soup_of(elephant);
  const double diagonal = bbox_diagonal(elephant);
  struct Case
  {
    std::string name;
    Soup soup;
    CGAL::Input_route route;
  };
  std::vector<Case> cases;
  cases.push_back({"five holes", with_holes(clean, 5, 0.03 * diagonal, 1), CGAL::Input_route::HOLES_FILLED});
  cases.push_back({"a crack of coincident vertices", with_crack(clean, 0.), CGAL::Input_route::AS_GIVEN});
  // its two sides, filled, cross where the fills meet: united
  cases.push_back({"a crack 1e-4 diagonals wide", with_crack(clean, 1e-4 * diagonal), CGAL::Input_route::SHELLS_UNITED});
  {
    Soup flipped = clean;
    for(std::size_t f = 0; f < flipped.polygons.size(); f += 7)
      std::reverse(flipped.polygons[f].begin(), flipped.polygons[f].end());
    cases.push_back({"every 7th face flipped", flipped, CGAL::Input_route::AS_GIVEN});
  }
  {
    Soup duplicated = clean;
    for(std::size_t f = 0; f < clean.polygons.size(); f += 11)
      duplicated.polygons.push_back(clean.polygons[f]);
    cases.push_back({"every 11th face twice", duplicated, CGAL::Input_route::AS_GIVEN});
  }
  {
    // a triangle soup in a shuffled order: every face with vertices of its own
    Soup soup;
    std::vector<std::size_t> order(clean.polygons.size());
    std::iota(order.begin(), order.end(), std::size_t(0));
    std::shuffle(order.begin(), order.end(), std::mt19937(3));
    for(std::size_t f : order)
    {
      soup.polygons.push_back({});
      for(std::size_t v : clean.polygons[f])
      {
        soup.polygons.back().push_back(soup.points.size());
        soup.points.push_back(clean.points[v]);
      }
    }
    cases.push_back({"a shuffled triangle soup", soup, CGAL::Input_route::AS_GIVEN});
  }
  {
    // a fin: a triangle on an edge of the surface makes the edge non-manifold (three faces)
    Soup fin = clean;
    const auto& f = clean.polygons[0];
    fin.points.push_back(centroid(clean, f) + Vector(0., 0., 0.05 * diagonal));
    fin.polygons.push_back({f[0], f[1], fin.points.size() - 1});
    cases.push_back({"a fin on an edge", fin, CGAL::Input_route::WRAPPED});
  }
  {
    // a part pushed through the rest: the trunk's vertices moved into the head
    Soup pushed = clean;
    const Point centre = CGAL::centroid(clean.points.begin(), clean.points.end());
    for(Point& p : pushed.points)
      if(p.x() > centre.x() + 0.25 * diagonal)
        p = p + Vector(-0.1 * diagonal, 0., 0.);
    cases.push_back({"a self-intersection", pushed, CGAL::Input_route::AS_GIVEN});
  }
  for(const Case& c : cases)
  {
    BOOST_TEST_CONTEXT(c.name)
    {
      const Outcome o = skeletonize(c.soup);
      BOOST_TEST_MESSAGE(c.name << ": " << route_name(o.route.route) << ", " << o.invariants.str());
      BOOST_TEST(route_name(o.route.route) == route_name(c.route));
      BOOST_TEST(o.invariants.components == 1u);
      check_mapping(o, c.soup);
    }
  }
}

// Shells that cross or nest are one object: united into one skeleton. Shells apart stay apart.
BOOST_AUTO_TEST_CASE(crossing_and_nested_shells_are_one_object)
{
  const Soup bar = soup_of(placed_capsule(Point(-2., 0., 0.), Point(2., 0., 0.), 0.4, 24, 0));
  const Soup cross = merged(bar, soup_of(placed_capsule(Point(0., -2., 0.), Point(0., 2., 0.), 0.4, 24, 0)));
  const Outcome crossing = skeletonize(cross);
  BOOST_TEST(route_name(crossing.route.route) == "shells united");
  BOOST_TEST(crossing.route.reason.find("cross or nest") != std::string::npos, crossing.route.reason);
  BOOST_TEST(crossing.invariants.components == 1u);
  BOOST_TEST(crossing.invariants.terminals == 4u, crossing.invariants.str());
  BOOST_TEST(crossing.invariants.cycles == 0);
  check_mapping(crossing, cross);

  // an eye in its head: a small sphere inside a larger one
  const Soup eye = merged(soup_of(make_sphere(1., 32, 16)), soup_of(transformed(make_sphere(0.2, 16, 8), [](const Point& p) {
                                                                 return p + Vector(0.5, 0., 0.);
                                                               })));
  const Outcome head = skeletonize(eye);
  BOOST_TEST(route_name(head.route.route) == "shells united");
  BOOST_TEST(head.invariants.components == 1u);
  check_mapping(head, eye);

  // two capsules a diameter apart are two objects
  const Soup apart = merged(bar, soup_of(placed_capsule(Point(-2., 1.6, 0.), Point(2., 1.6, 0.), 0.4, 24, 0)));
  const Outcome two = skeletonize(apart);
  BOOST_TEST(route_name(two.route.route) == "as given");
  BOOST_TEST(two.invariants.components == 2u);
}

// A closed mesh never pays for the wrap; asked for, the wrap gives the same skeleton within 1% of
// the diagonal and the same cycles.
BOOST_AUTO_TEST_CASE(wrapped_closed_meshes_agree_with_the_direct_route)
{
  for(const std::string name : {"elephant.off", "bull.off", "dino.off"})
  {
    BOOST_TEST_CONTEXT(name)
    {
      const Soup s = soup_of(read_mesh(name));
      const Outcome direct = skeletonize(s);
      BOOST_TEST(route_name(direct.route.route) == "as given");
      CGAL::Skeletonizable_mesh_options always;
      always.wrap = CGAL::Input_wrap_mode::ALWAYS;
      const Outcome wrapped = skeletonize(s, always);
      BOOST_TEST(route_name(wrapped.route.route) == "wrapped");
      check_mapping(wrapped, s);
      const double diagonal = diagonal_of(s.points);
      const double distance = mean_symmetric_distance(direct.skeleton, wrapped.skeleton, diagonal) / diagonal;
      BOOST_TEST_MESSAGE(name << ": wrapped " << wrapped.route.vertices << " vertices in " << wrapped.route.seconds
                              << " s, mean symmetric distance " << 100. * distance << "% of the diagonal");
      BOOST_TEST(distance < 0.01);
      BOOST_TEST(wrapped.invariants.cycles == direct.invariants.cycles);
    }
  }
}

// CGAL's own open meshes and point sets, read as a user's files are: a skeleton or a clear error.
BOOST_AUTO_TEST_CASE(cgal_open_meshes_and_point_sets)
{
  const std::string data = std::string(MCS_MESH_DIR) + "/..";
  for(const std::string name : {"/meshes/elephant-with-holes.off", "/meshes/mesh_with_border.off", "/meshes/cube-ouvert.off",
                                "/meshes/blobby_3cc.off", "/meshes/hedra_open.off", "/meshes/quads_to_stitch.off",
                                "/meshes/tetra_intersected_by_triangle.off", "/points_3/kitten.xyz",
                                "/points_3/sphere_20k.xyz", "/points_3/oni.ply"})
  {
    BOOST_TEST_CONTEXT(name)
    {
      Soup s;
      CGAL::read_polygon_soup_for_skeletonization(data + name, s.points, s.polygons);
      try
      {
        const Outcome o = skeletonize(s);
        BOOST_TEST_MESSAGE(name << ": " << route_name(o.route.route) << " " << o.route.reason << ", " << o.invariants.str());
        check_mapping(o, s);
        BOOST_TEST(o.invariants.cycles == long(o.tunnels));
      }
      catch(const CGAL::Mesh_contraction_skeletonization_error& e)
      {
        // a clear error is fine, a flat input is the only one expected here
        BOOST_TEST_MESSAGE(name << ": " << e.what());
        BOOST_TEST(std::string(e.what()).find("flat") != std::string::npos, e.what());
      }
    }
  }
}

// Inputs with no volume or no data: clear errors, never a skeleton of nothing.
BOOST_AUTO_TEST_CASE(flat_and_empty_inputs_are_clear_errors)
{
  typedef CGAL::Mesh_contraction_skeletonization_error Error;
  Soup sheet;
  for(int i = 0; i < 10; ++i)
    for(int j = 0; j < 10; ++j)
      sheet.points.push_back(Point(i, j, 0.));
  for(int i = 0; i < 9; ++i)
    for(int j = 0; j < 9; ++j)
    {
      sheet.polygons.push_back({std::size_t(10 * i + j), std::size_t(10 * (i + 1) + j), std::size_t(10 * i + j + 1)});
      sheet.polygons.push_back({std::size_t(10 * (i + 1) + j), std::size_t(10 * (i + 1) + j + 1), std::size_t(10 * i + j + 1)});
    }
  Mesh mesh;
  CGAL::Triangle_mesh_repair_report report;
  auto fails_with = [&](const Soup& s, const std::string& words, const CGAL::Skeletonizable_mesh_options& o) {
    try
    {
      CGAL::make_skeletonizable_mesh(s.points, s.polygons, mesh, report, "input", o);
    }
    catch(const Error& e)
    {
      BOOST_TEST(std::string(e.what()).find(words) != std::string::npos, e.what());
      return;
    }
    BOOST_ERROR("no error, expected '" << words << "'");
  };
  CGAL::Skeletonizable_mesh_options defaults, never, bad;
  never.wrap = CGAL::Input_wrap_mode::NEVER;
  fails_with(sheet, "flat", defaults);
  Soup cloud = sheet;
  cloud.polygons.clear();
  fails_with(cloud, "flat", defaults);
  fails_with(cloud, "no faces", never);
  fails_with(Soup(), "no vertices", defaults);
  bad.relative_alpha = -1.;
  fails_with(soup_of(make_sphere(1., 16, 8)), "alpha", bad);
}

BOOST_AUTO_TEST_SUITE_END()

// =================================================================================================
BOOST_AUTO_TEST_SUITE(shapes)

// A tree whose twigs are 0.2% of its diagonal across, built as overlapping capsules (one shell per
// branch, as modellers and neuron tracers write them) and opened with holes: every branch survives,
// near its axis, and no cycle appears.
BOOST_AUTO_TEST_CASE(thin_branches_survive)
{
  const std::vector<Tree_branch> branches = vessel_tree_branches(6, 0.1, 0.5, 0.75);
  Soup tree, opened;
  std::mt19937 rng(5);
  for(const Tree_branch& b : branches)
  {
    const double length = std::sqrt(CGAL::squared_distance(b.start, b.end));
    const Soup capsule = soup_of(placed_capsule(b.start, b.end, b.radius, 12, std::min<std::size_t>(40, std::size_t(length / b.radius) + 2)));
    tree = merged(tree, capsule);
    // a hole in every branch, half as wide as the branch (a hole, not a cut)
    opened = merged(opened, with_holes(capsule, 1, 0.5 * b.radius, unsigned(rng())));
  }
  const double diagonal = diagonal_of(tree.points);
  const double thinnest = 2. * branches.back().radius / diagonal;
  BOOST_TEST_MESSAGE("tree: " << branches.size() << " branches, " << tree.points.size() << " vertices, thinnest "
                              << 100. * thinnest << "% of the diagonal");
  BOOST_TEST(thinnest < 0.0025);
  BOOST_REQUIRE(opened.polygons.size() < tree.polygons.size());
  std::vector<Point> axes;
  for(const Tree_branch& b : branches)
  {
    const std::size_t pieces = std::size_t(std::ceil(std::sqrt(CGAL::squared_distance(b.start, b.end)) / (0.002 * diagonal)));
    for(std::size_t k = 0; k <= pieces; ++k)
      axes.push_back(b.start + (double(k) / pieces) * (b.end - b.start));
  }
  // closed shells (united), and the same opened (its holes filled, then united or wrapped)
  for(const Soup* input : {&tree, &opened})
  {
    BOOST_TEST_CONTEXT((input == &tree ? "closed shells" : "opened"))
    {
      const Outcome o = skeletonize(*input);
      BOOST_TEST_MESSAGE("route " << route_name(o.route.route) << " (" << o.route.reason << "), " << o.invariants.str());
      if(input == &tree)
        BOOST_TEST(route_name(o.route.route) == "shells united");
      check_mapping(o, *input);
      BOOST_TEST(o.invariants.components == 1u);
      BOOST_TEST(o.invariants.cycles == 0);
      const std::vector<Point> samples = sample_skeleton(o.skeleton, 0.002 * diagonal);
      const double axes_to_skeleton = mean_distance(axes, samples) / diagonal;
      const double skeleton_to_axes = mean_distance(samples, axes) / diagonal;
      BOOST_TEST_MESSAGE("axes to skeleton " << 100. * axes_to_skeleton << "%, skeleton to axes " << 100. * skeleton_to_axes << "%");
      BOOST_TEST(axes_to_skeleton < 0.01);
      BOOST_TEST(skeleton_to_axes < 0.005);
      BOOST_TEST(o.invariants.terminals >= 30u, o.invariants.str()); // 32 twigs and the root
    }
  }
}

// Two fingers side by side, wider apart than alpha: the wrap keeps them apart, and no vertex of one
// is given to a node of the other.
BOOST_AUTO_TEST_CASE(no_vertex_crosses_a_gap)
{
  const Soup a = soup_of(placed_capsule(Point(0., 0., 0.), Point(0., 0., 4.), 0.3, 24, 0));
  const Soup b = soup_of(placed_capsule(Point(0.75, 0., 0.), Point(0.75, 0., 4.), 0.3, 24, 0));
  Soup hand = merged(merged(a, b), soup_of(make_sphere(1.2, 32, 16))); // a palm joins the fingers
  CGAL::Skeletonizable_mesh_options always;
  always.wrap = CGAL::Input_wrap_mode::ALWAYS;
  const Outcome o = skeletonize(hand, always);
  check_mapping(o, hand);
  BOOST_TEST(o.invariants.components == 1u);
  std::size_t crossed = 0;
  for(std::size_t i = 0; i < a.points.size() + b.points.size(); ++i)
  {
    const Point& p = hand.points[i];
    if(p.z() < 2.)
      continue; // the fingers' tips only: their bases are in the palm
    const Point& node = o.skeleton[o.node_of_input[i]].point;
    const bool in_a = i < a.points.size();
    // the node of a vertex of finger a lies nearer a's axis (x = 0) than b's (x = 0.75)
    if((node.x() < 0.375) != in_a)
      ++crossed;
  }
  BOOST_TEST(crossed == 0u);
}

BOOST_AUTO_TEST_SUITE_END()

// =================================================================================================
BOOST_AUTO_TEST_SUITE(point_sets)

// 20,000 points on a closed mesh give its skeleton: within 1.5% of the diagonal, the same cycles
// where the tunnels are wide; with noise of 0.2% of the diagonal and 1% outliers, within 2%.
BOOST_AUTO_TEST_CASE(clouds_give_the_mesh_skeleton)
{
  for(const std::string name : {"eight.off", "armadillo.off"})
  {
    BOOST_TEST_CONTEXT(name)
    {
      const Mesh mesh = read_mesh(name);
      const Outcome reference = skeletonize(soup_of(mesh));
      const double diagonal = bbox_diagonal(mesh);
      for(const double noise : {0., 0.002})
      {
        const Soup cloud = sampled_points(mesh, 20000, noise, noise > 0. ? 0.01 : 0., 7);
        const Outcome o = skeletonize(cloud);
        check_mapping(o, cloud);
        const double distance = mean_symmetric_distance(reference.skeleton, o.skeleton, diagonal) / diagonal;
        BOOST_TEST_MESSAGE(name << " cloud, noise " << noise << ": alpha " << o.route.alpha / diagonal << " diagonals, "
                                << o.route.removed_outliers << " outliers removed, " << o.invariants.str()
                                << ", distance " << 100. * distance << "%");
        BOOST_TEST(o.invariants.components == 1u);
        BOOST_TEST(o.invariants.cycles == reference.invariants.cycles);
        BOOST_TEST(distance < (noise > 0. ? 0.02 : 0.015));
      }
    }
  }
}

BOOST_AUTO_TEST_SUITE_END()
