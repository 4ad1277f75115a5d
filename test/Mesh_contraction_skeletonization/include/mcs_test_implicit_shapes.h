// Copyright (c) 2026 The Mesh_contraction_skeletonization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// === Test shapes defined as implicit surfaces f(p) = 0 (f < 0 inside), meshed by CGAL's
// Surface_mesher with the Manifold_tag, so that the result is a closed 2-manifold triangle mesh
// with well-shaped (Delaunay) triangles:
//   - double torus (genus 2): a tube around a figure-eight curve;
//   - k-armed star: a ball with k capsule-shaped arms (k terminal nodes expected);
//   - C-shaped tube: a thick tube bent along 270 degrees of a circle, whose centre of mass lies
//     outside it (the paper's failure case for the embedding refinement, Section 6);
//   - vessel tree: capsules that bifurcate and thin level by level (a vessel, a plant, a dendrite).

#ifndef MCS_TEST_IMPLICIT_SHAPES_H
#define MCS_TEST_IMPLICIT_SHAPES_H

#include "mcs_test_shapes.h"

#include <CGAL/Complex_2_in_triangulation_3.h>
#include <CGAL/IO/facets_in_complex_2_to_triangle_mesh.h>
#include <CGAL/Implicit_surface_3.h>
#include <CGAL/Surface_mesh_default_triangulation_3.h>
#include <CGAL/make_surface_mesh.h>

#include <algorithm>
#include <cmath>
#include <CGAL/Random.h>

#include <functional>
#include <limits>
#include <stdexcept>
#include <vector>

namespace mcs_test {

/// Meshes {f = 0} inside the ball (`centre`, `radius`); f(centre) must be < 0. `size` bounds the
/// radius of the surface Delaunay balls (about the edge length), `distance` the distance from the
/// triangles' circumcentres to the surface.
inline Mesh mesh_implicit(const std::function<double(const Point&)>& f, const Point& centre, double radius,
                          double size, double distance)
{
  typedef CGAL::Surface_mesh_default_triangulation_3 Tr;
  typedef CGAL::Complex_2_in_triangulation_3<Tr> C2t3;
  typedef Tr::Geom_traits GT;
  typedef CGAL::Implicit_surface_3<GT, std::function<GT::FT(GT::Point_3)> > Surface;
  if(!(f(centre) < 0.))
    throw std::logic_error("mesh_implicit: the centre of the bounding ball must be inside the surface");
  Tr tr;
  C2t3 c2t3(tr);
  // relative error bound of the oracle's bisection: far below the triangle size
  Surface surface([&f](GT::Point_3 p) { return GT::FT(f(Point(p.x(), p.y(), p.z()))); },
                  GT::Sphere_3(GT::Point_3(centre.x(), centre.y(), centre.z()), radius * radius), 1e-6);
  CGAL::Surface_mesh_default_criteria_3<Tr> criteria(25., size, distance);
  // the mesher draws its initial points from CGAL's default random generator, a global whose state
  // depends on what ran before: reseed it. (Its refinement queue also orders ties by cell addresses,
  // so a shape can still come out a few vertices different after other allocations: a ball with 24
  // arms had 20698 vertices in a process of its own and 20725 after the other generated shapes.
  // Tests on these shapes assert properties, not exact counts.)
  CGAL::get_default_random() = CGAL::Random(0);
  CGAL::make_surface_mesh(c2t3, surface, criteria, CGAL::Manifold_tag());
  Mesh mesh;
  CGAL::facets_in_complex_2_to_triangle_mesh(c2t3, mesh);
  if(mesh.is_empty() || !CGAL::is_closed(mesh))
    throw std::logic_error("mesh_implicit: the surface mesher did not produce a closed mesh");
  return mesh;
}

/// Distance from p to the segment [a, b].
inline double distance_to_segment(const Point& p, const Point& a, const Point& b)
{
  const Vector ab = b - a;
  const double t = std::clamp(CGAL::to_double((p - a) * ab / ab.squared_length()), 0., 1.);
  return std::sqrt(CGAL::squared_distance(p, a + t * ab));
}

/// Polynomial smooth minimum (fillet of width ~k where two shapes meet): keeps the union's surface
/// smooth so that the mesher need not resolve a sharp crease.
inline double smooth_min(double a, double b, double k)
{
  const double h = std::max(k - std::abs(a - b), 0.) / k;
  return std::min(a, b) - 0.25 * h * h * k;
}

/// Genus-2 surface (g(x) + y^2)^2 + z^2 = 0.01 with g(x) = x (x - 1)^2 (x - 2): a tube of radius
/// about 0.1 around the figure-eight curve y^2 = -g(x), x in [0, 2], whose two loops meet at
/// (1, 0, 0). Both holes stay open: at their centres (0.5, 0, 0) and (1.5, 0, 0), f = 0.025 > 0.
inline Mesh make_double_torus()
{
  const auto f = [](const Point& p) {
    const double x = p.x(), y = p.y(), z = p.z();
    const double g = x * (x - 1.) * (x - 1.) * (x - 2.);
    return (g + y * y) * (g + y * y) + z * z - 0.01;
  };
  return mesh_implicit(f, Point(1., 0., 0.), 1.3, 0.02, 0.002);
}

/// A ball of radius 1 at the origin united with capsule arms of radius `arm_radius` from the origin to
/// each of `tips` (at most `arm_length` away), with fillets of width `fillet` where they meet;
/// meshed with edges of about `size`.
inline Mesh mesh_ball_with_arms(const std::vector<Point>& tips, double arm_radius, double arm_length,
                                double fillet, double size)
{
  const auto f = [tips, arm_radius, fillet](const Point& p) {
    double d = std::sqrt((p - CGAL::ORIGIN).squared_length()) - 1.;
    for(const Point& t : tips)
      d = smooth_min(d, distance_to_segment(p, CGAL::ORIGIN, t) - arm_radius, fillet);
    return d;
  };
  return mesh_implicit(f, CGAL::ORIGIN, arm_length + arm_radius + 0.2, size, size / 10.);
}

/// A ball of radius 1 with k capsule arms of radius `arm_radius` reaching `arm_length` from the
/// centre, evenly spaced in the xy plane: a skeleton with exactly k terminal nodes.
inline Mesh make_star(std::size_t k, double arm_radius = 0.25, double arm_length = 2.5)
{
  std::vector<Point> tips;
  for(std::size_t i = 0; i < k; ++i)
  {
    const double a = 2. * pi * double(i) / double(k) + 0.1; // off-axis, so no symmetry plane is a grid plane
    tips.emplace_back(arm_length * std::cos(a), arm_length * std::sin(a), 0.);
  }
  return mesh_ball_with_arms(tips, arm_radius, arm_length, 0.15, 0.06);
}

/// Arm ends of `make_ball_with_thin_arms()`: k points at distance `arm_length` from the origin,
/// spread over the sphere (Fibonacci lattice).
inline std::vector<Point> thin_arm_tips(std::size_t k, double arm_length)
{
  std::vector<Point> tips;
  const double golden = pi * (3. - std::sqrt(5.));
  for(std::size_t i = 0; i < k; ++i)
  {
    const double z = 1. - 2. * (double(i) + 0.5) / double(k), ring = std::sqrt(1. - z * z), a = golden * double(i);
    tips.emplace_back(arm_length * ring * std::cos(a), arm_length * ring * std::sin(a), arm_length * z);
  }
  return tips;
}

/// A ball of radius 1 with k thin arms (radius `arm_radius`, from the centre to the points of
/// `thin_arm_tips()`) in all directions: a soma with its neurites, or a vessel junction. The arms
/// collapse long before the ball does. `size`: about the edge length.
inline Mesh make_ball_with_thin_arms(std::size_t k, double arm_radius, double arm_length, double size)
{
  return mesh_ball_with_arms(thin_arm_tips(k, arm_length), arm_radius, arm_length, 0.1, size);
}

/// Tube of radius `tube_radius` around the arc of radius 1 in the xy plane, angles in
/// [-135, 135] degrees, with round ends. Its centre of mass is near (0.3, 0, 0), outside the tube.
inline Mesh make_c_shape(double tube_radius = 0.3)
{
  const double half = 0.75 * pi;
  const Point end_a(std::cos(half), std::sin(half), 0.), end_b(std::cos(half), -std::sin(half), 0.);
  const auto f = [=](const Point& p) {
    const double angle = std::atan2(p.y(), p.x());
    double d;
    if(std::abs(angle) <= half)
    {
      const double rho = std::sqrt(p.x() * p.x() + p.y() * p.y());
      d = std::sqrt((rho - 1.) * (rho - 1.) + p.z() * p.z());
    }
    else
      d = std::sqrt(std::min(CGAL::squared_distance(p, end_a), CGAL::squared_distance(p, end_b)));
    return d - tube_radius;
  };
  return mesh_implicit(f, Point(1., 0., 0.), 2.2 + tube_radius, 0.05, 0.005);
}

/// One branch of `vessel_tree_branches()`: a segment and the radius of the capsule around it.
struct Tree_branch
{
  Point start, end;
  double radius;
};

/// The branches of a vessel tree (or a plant, or a neuron's dendrite): a root of length 1 and radius
/// `root_radius` up the z axis, and at every branch end two children, each `length_ratio` as long and
/// `radius_ratio` as thick, at 34 degrees either side of their parent, in a plane turned by 75
/// degrees at every level (so that the tree has no symmetry plane); `levels` levels in all, so
/// 2^levels - 1 branches, 2^(levels - 1) leaves and 2^(levels - 1) - 1 bifurcations.
inline std::vector<Tree_branch> vessel_tree_branches(int levels, double root_radius = 0.15,
                                                     double radius_ratio = 0.6, double length_ratio = 0.8)
{
  std::vector<Tree_branch> branches;
  const auto unit = [](const Vector& v) { return v / std::sqrt(v.squared_length()); };
  const std::function<void(const Point&, const Vector&, double, double, int, double)> grow =
    [&](const Point& start, const Vector& direction, double length, double radius, int level, double turn) {
      const Point end = start + length * direction;
      branches.push_back({start, end, radius});
      if(level + 1 >= levels)
        return;
      const Vector u = unit(CGAL::cross_product(direction, std::abs(direction.x()) < 0.9 ? Vector(1., 0., 0.) : Vector(0., 1., 0.)));
      const Vector side = std::cos(turn) * u + std::sin(turn) * CGAL::cross_product(direction, u);
      for(const double angle : {-0.6, 0.6})
        grow(end, unit(std::cos(angle) * direction + std::sin(angle) * side), length * length_ratio,
             radius * radius_ratio, level + 1, turn + 1.3);
    };
  grow(Point(0., 0., 0.), Vector(0., 0., 1.), 1., root_radius, 0, 0.);
  return branches;
}

/// The union of the capsules of `vessel_tree_branches()` (fillets of 0.02 where they meet), meshed
/// with edges of about `size`: a tree whose branches thin by `radius_ratio` at every bifurcation.
inline Mesh make_vessel_tree(const std::vector<Tree_branch>& branches, double size)
{
  const auto f = [branches](const Point& p) {
    double d = std::numeric_limits<double>::infinity();
    for(const Tree_branch& b : branches)
      d = smooth_min(d, distance_to_segment(p, b.start, b.end) - b.radius, 0.02);
    return d;
  };
  return mesh_implicit(f, Point(0., 0., 0.5), 3.5, size, size / 10.);
}

} // namespace mcs_test

#endif // MCS_TEST_IMPLICIT_SHAPES_H
