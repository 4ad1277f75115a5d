// Copyright (c) 2026 The Mesh_contraction_skeletonization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// === Inside test and "move back inside" for skeleton nodes (our addition to Section 6)
//
// The paper's refinement moves a node to the centre of mass of its region, which lies outside the
// shape for C-shaped cross-sections. We detect such nodes by ray parity and move each one to the
// middle of the chord through the surface at its closest point: from the closest surface point c, shoot a ray along the inward normal of c's face; the first hit h
// bounds the local cross-section, and (c + h) / 2 is the centre of the largest inscribed segment in
// that direction, inside the shape whenever the surface is closed and consistently oriented.

#ifndef CGAL_MESH_CONTRACTION_SKELETONIZATION_INTERNAL_INSIDE_ORACLE_H
#define CGAL_MESH_CONTRACTION_SKELETONIZATION_INTERNAL_INSIDE_ORACLE_H

#include <CGAL/Mesh_contraction_skeletonization/internal/Indexed_mesh.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <future>
#include <iterator>
#include <limits>
#include <memory>
#include <system_error>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_contraction_internal {

class Inside_oracle
{
  typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
  typedef K::Point_3 Point;
  typedef CGAL::Surface_mesh<Point> Mesh;
  typedef CGAL::AABB_face_graph_triangle_primitive<Mesh> Primitive;
  typedef CGAL::AABB_traits<K, Primitive> Traits;
  typedef CGAL::AABB_tree<Traits> Tree;

public:
  /// `distance_queries`: whether `distance_to_surface()` and `inside_point_near()` will be called (they
  /// need a k-d tree on top of the hierarchy; ray queries alone do not).
  explicit Inside_oracle(const Indexed_mesh& mesh, bool distance_queries = true)
  {
    std::vector<Mesh::Vertex_index> vertices;
    vertices.reserve(mesh.number_of_vertices());
    for(Eigen::Index i = 0; i < mesh.points.rows(); ++i)
      vertices.push_back(mesh_.add_vertex(Point(mesh.points(i, 0), mesh.points(i, 1), mesh.points(i, 2))));
    for(const Triangle& t : mesh.faces)
      mesh_.add_face(vertices[static_cast<std::size_t>(t[0])], vertices[static_cast<std::size_t>(t[1])],
                     vertices[static_cast<std::size_t>(t[2])]);
    // a face that Surface_mesh refuses (non-manifold input) only weakens the inside test; the
    // validation in front of the pipeline rejects such meshes before we get here
    // Zero-area faces (a repaired scan may keep some) stay out of the tree: they bound no volume, so
    // the parity does not need them, and CGAL's ray-triangle test requires a non-degenerate triangle.
    std::vector<Mesh::Face_index> proper_faces;
    for(Mesh::Face_index f : faces(mesh_))
    {
      const Mesh::Halfedge_index h = halfedge(f, mesh_);
      if(!CGAL::collinear(mesh_.point(source(h, mesh_)), mesh_.point(target(h, mesh_)),
                          mesh_.point(target(next(h, mesh_), mesh_))))
        proper_faces.push_back(f);
    }
    tree_ = std::make_unique<Tree>(proper_faces.begin(), proper_faces.end(), mesh_);
    if(!tree_->empty())
    {
      // CGAL builds the hierarchy lazily, at the first query; build it here, so that it is built on
      // the thread that constructs the oracle (the second one, during the contraction) and not in
      // the refinement (0.9 s at 416k vertices). The k-d tree first: it takes the primitives in their
      // current order, which build() then permutes, and that order breaks ties between equally
      // close points, so it is part of the result (swapped, femur.off's skeleton changes).
      if(distance_queries)
        tree_->accelerate_distance_queries();
      tree_->build();
    }
    inward_sign_ = signed_volume(mesh.faces, mesh.points) >= 0. ? -1. : 1.;
    box_diagonal_ = bounding_box_diagonal(mesh.points);
    tolerance_ = 1e-9 * box_diagonal_;
    if(mesh.points.rows() > 0)
    {
      box_min_ = mesh.points.colwise().minCoeff();
      box_max_ = mesh.points.colwise().maxCoeff();
    }
  }

  /// Strictly inside: a node on the surface is not centred either, so it counts as outside.
  ///
  /// Ray parity with a bounded number of rays. CGAL::Side_of_triangle_mesh retries random rays until
  /// one misses every edge and vertex, and never returned on a degenerate hole-filled tube the fuzzer
  /// found; here a ray that grazes an edge, a vertex or a face's plane is discarded and the next of
  /// seven fixed directions is tried; if all graze, the point counts as outside (the caller then
  /// looks for another candidate). Each ray walks the tree with our own tests in double precision
  /// (`Ray_crossings`) instead of CGAL's listing query, which runs an exact filtered predicate on
  /// every box and face it visits; a face that our test finds fragile is settled by CGAL's exact
  /// segment-triangle test. On a self-intersecting copy of CGAL's cheese.off, whose refinement is
  /// mostly inside tests, this walk with the rays taken shortest way out first refines in 8.2 s
  /// against 21 s with CGAL's ray query, to the same skeleton.
  bool is_inside(const Eigen::RowVector3d& p) const
  {
    constexpr int ray_count = 7;
    static const double directions[ray_count][3] = {{0.5773, 0.5774, 0.5773}, {-0.8017, 0.2673, 0.5345},
                                                    {0.1961, -0.9806, 0.0123}, {0.3015, 0.3015, -0.9045},
                                                    {-0.4082, -0.8165, -0.4082}, {0.9487, 0.0012, -0.3162},
                                                    {-0.2357, 0.9428, -0.2357}};
    if(tree_->empty() || !p.allFinite())
      return false;
    // the rays in the order of their way out of the bounding box, shortest first: a ray's cost grows
    // with the boxes it passes, and the majority of all seven does not depend on the order
    std::array<std::pair<double, int>, ray_count> order;
    for(int r = 0; r < ray_count; ++r)
    {
      double exit = std::numeric_limits<double>::infinity();
      for(int axis = 0; axis < 3; ++axis)
      {
        const double bound = directions[r][axis] > 0. ? box_max_(axis) : box_min_(axis);
        exit = std::min(exit, std::max(0., (bound - p(axis)) / directions[r][axis]));
      }
      order[static_cast<std::size_t>(r)] = {exit, r};
    }
    std::sort(order.begin(), order.end());
    int inside_votes = 0, outside_votes = 0;
    for(int r = 0; r < ray_count; ++r)
    {
      // stop once the rays left cannot change the majority: the answer is the one all seven
      // would give, with 4 rays instead of 7 where they agree (most points)
      const int rays_left = ray_count - r;
      if(inside_votes > outside_votes + rays_left || outside_votes >= inside_votes + rays_left)
        break;
      const double* dir = directions[order[static_cast<std::size_t>(r)].second];
      Ray_crossings ray(*this, p, Eigen::RowVector3d(dir[0], dir[1], dir[2]).normalized());
      tree_->traversal(0, ray);
      if(ray.fragile)
        continue;
      const std::size_t crossings = ray.crossings;
      if(crossings % 2 == 1)
        ++inside_votes;
      else
        ++outside_votes;
    }
    // every usable ray votes: on a mesh with self-intersections (common in scans and in CGAL's man)
    // single rays disagree, and a majority is the robust answer
    return inside_votes > outside_votes;
  }

  /// Distance from `p` to the surface (infinite for an empty mesh).
  double distance_to_surface(const Eigen::RowVector3d& p) const
  {
    if(tree_->empty())
      return std::numeric_limits<double>::infinity();
    return std::sqrt(tree_->squared_distance(Point(p(0), p(1), p(2))));
  }

  /// The point of the surface closest to `p` (false for an empty mesh).
  bool closest_surface_point(const Eigen::RowVector3d& p, Eigen::RowVector3d& c) const
  {
    if(tree_->empty())
      return false;
    const Point q = tree_->closest_point(Point(p(0), p(1), p(2)));
    c = Eigen::RowVector3d(q.x(), q.y(), q.z());
    return true;
  }

  /// Where the segment [a, b] crosses the surface: the parameters t in (0, 1) of the points
  /// a + t (b - a) on a face's interior, in increasing order, in `crossings`. Between two crossings the
  /// segment stays on one side, so one inside test and the crossings tell the side of every point of
  /// the segment (one query for the whole segment instead of one inside test per point, tests that
  /// would be most of the refinement's time at 1.12M vertices or on a self-intersecting mesh with
  /// thousands of nodes). False if a crossing is fragile (near an edge or a vertex of the mesh, or the
  /// segment near-parallel to a face): the caller then tests each point it needs.
  bool surface_crossings(const Eigen::RowVector3d& a, const Eigen::RowVector3d& b, std::vector<double>& crossings) const
  {
    crossings.clear();
    const double length = (b - a).norm();
    if(tree_->empty() || !(length > 0.))
      return true;
    const Eigen::RowVector3d d = (b - a) / length;
    std::vector<Mesh::Face_index> hits;
    tree_->all_intersected_primitives(K::Segment_3(Point(a(0), a(1), a(2)), Point(b(0), b(1), b(2))),
                                      std::back_inserter(hits));
    for(Mesh::Face_index f : hits)
    {
      double t = 0.;
      const int hit = line_hits_face(a, d, f, t);
      if(hit < 0)
        return false;
      if(hit == 1 && t > 0. && t < length)
        crossings.push_back(t / length);
    }
    std::sort(crossings.begin(), crossings.end());
    return true;
  }

  /// Middle of the inward chord at the surface point closest to `p`; false if no chord is found.
  bool inside_point_near(const Eigen::RowVector3d& p, Eigen::RowVector3d& q) const
  {
    if(tree_->empty())
      return false;
    const auto closest = tree_->closest_point_and_primitive(Point(p(0), p(1), p(2)));
    K::Vector_3 n;
    if(!inward_normal(closest.second, n))
      return false;
    const auto skip = [&closest](Mesh::Face_index f) { return f == closest.second; };
    return chord_midpoint(closest.first, n, skip, q);
  }

  /// Middle of the chord from input vertex `v` along its inward vertex normal (area-weighted face
  /// normals); false if there is none.
  bool inside_point_from_vertex(int v, Eigen::RowVector3d& q) const
  {
    const Mesh::Vertex_index vd(static_cast<Mesh::size_type>(v));
    K::Vector_3 sum(0., 0., 0.);
    for(Mesh::Face_index f : faces_around_target(halfedge(vd, mesh_), mesh_))
    {
      K::Vector_3 n;
      if(f != Mesh::null_face() && inward_normal(f, n))
        sum = sum + n;
    }
    const double length = std::sqrt(CGAL::to_double(sum.squared_length()));
    if(!(length > 0.))
      return false;
    const auto skip = [this, vd](Mesh::Face_index f) {
      for(Mesh::Vertex_index w : vertices_around_face(halfedge(f, mesh_), mesh_))
        if(w == vd)
          return true;
      return false;
    };
    return chord_midpoint(mesh_.point(vd), sum / length, skip, q);
  }

private:
  // Traversal traits for `AABB_tree::traversal()` (public, though marked internal in CGAL 5.5; CGAL's
  // own listing and counting queries are built on it): counts the faces that the ray p + t d (t > 0)
  // crosses, or stops at the first fragile one. Boxes are tested by slabs in double, enlarged by 1e-9
  // of the mesh's diagonal so that rounding never drops a box the ray meets; faces by
  // `line_hits_face()`.
  struct Ray_crossings
  {
    const Inside_oracle& oracle;
    Eigen::RowVector3d p, d;
    std::size_t crossings = 0;
    bool fragile = false;

    Ray_crossings(const Inside_oracle& o, const Eigen::RowVector3d& from, const Eigen::RowVector3d& direction)
      : oracle(o), p(from), d(direction)
    {}
    bool go_further() const { return !fragile; }
    template <class Query>
    void intersection(const Query&, const Primitive& primitive)
    {
      double t = 0.;
      const int hit = oracle.line_hits_face(p, d, primitive.id(), t);
      if(hit == 0 || (hit == 1 && t < -oracle.tolerance_))
        return; // misses, or crosses the line behind p
      if(hit == 1 && t > oracle.tolerance_)
      {
        ++crossings;
        return;
      }
      // too close to call in double: only a face that the ray meets (CGAL's exact
      // segment-triangle test, to beyond the bounding box) makes the ray fragile
      fragile = oracle.exactly_meets(p, d, primitive.id());
    }
    template <class Query, class Node>
    bool do_intersect(const Query&, const Node& node) const
    {
      const CGAL::Bbox_3& box = node.bbox();
      const double margin = oracle.tolerance_;
      double entry = 0., exit = std::numeric_limits<double>::infinity();
      for(int axis = 0; axis < 3; ++axis)
      {
        const double lo = box.min(axis) - margin, hi = box.max(axis) + margin;
        if(d(axis) == 0.)
        {
          if(p(axis) < lo || p(axis) > hi)
            return false;
          continue;
        }
        double t0 = (lo - p(axis)) / d(axis), t1 = (hi - p(axis)) / d(axis);
        if(t0 > t1)
          std::swap(t0, t1);
        entry = std::max(entry, t0);
        exit = std::min(exit, t1);
        if(entry > exit)
          return false;
      }
      return true;
    }
  };

  // Whether the segment from p along d to beyond the bounding box meets face f (CGAL's exact test).
  bool exactly_meets(const Eigen::RowVector3d& p, const Eigen::RowVector3d& d, Mesh::Face_index f) const
  {
    const Eigen::RowVector3d far = p + ((p - 0.5 * (box_min_ + box_max_)).norm() + box_diagonal_) * d;
    const auto h = halfedge(f, mesh_);
    const K::Triangle_3 triangle(mesh_.point(source(h, mesh_)), mesh_.point(target(h, mesh_)),
                                 mesh_.point(target(next(h, mesh_), mesh_)));
    return CGAL::do_intersect(K::Segment_3(Point(p(0), p(1), p(2)), Point(far(0), far(1), far(2))), triangle);
  }

  // The line p + t d (d of unit length) against face f: 1 if it crosses the face's interior, at t;
  // 0 if it misses; -1 if the answer is fragile (near an edge or vertex, or near-parallel).
  int line_hits_face(const Eigen::RowVector3d& p, const Eigen::RowVector3d& d, Mesh::Face_index f, double& t) const
  {
    const auto h = halfedge(f, mesh_);
    const Point& pa = mesh_.point(source(h, mesh_));
    const Point& pb = mesh_.point(target(h, mesh_));
    const Point& pc = mesh_.point(target(next(h, mesh_), mesh_));
    const Eigen::RowVector3d a(pa.x(), pa.y(), pa.z()), b(pb.x(), pb.y(), pb.z()), c(pc.x(), pc.y(), pc.z());
    const Eigen::RowVector3d e1 = b - a, e2 = c - a;
    const Eigen::RowVector3d q = d.cross(e2);
    const double det = e1.dot(q);
    const double scale = e1.norm() * e2.norm();
    if(!(std::abs(det) > 1e-9 * scale))
      return -1;
    const Eigen::RowVector3d s = p - a;
    const double u = s.dot(q) / det;
    const Eigen::RowVector3d r = s.cross(e1);
    const double v = d.dot(r) / det;
    t = e2.dot(r) / det;
    const double margin = 1e-7;
    if(u < -margin || v < -margin || u + v > 1. + margin)
      return 0;
    if(u < margin || v < margin || u + v > 1. - margin)
      return -1;
    return 1;
  }

  bool inward_normal(Mesh::Face_index f, K::Vector_3& n) const
  {
    const auto h = halfedge(f, mesh_);
    const Point a = mesh_.point(source(h, mesh_)), b = mesh_.point(target(h, mesh_)),
                d = mesh_.point(target(next(h, mesh_), mesh_));
    n = CGAL::cross_product(b - a, d - a);
    const double length = std::sqrt(CGAL::to_double(n.squared_length()));
    if(!(length > 0.))
      return false;
    n = n * (inward_sign_ / length);
    return true;
  }

  template <class Skip>
  bool chord_midpoint(const Point& c, const K::Vector_3& n, const Skip& skip, Eigen::RowVector3d& q) const
  {
    if(tree_->empty())
      return false;
    const K::Ray_3 ray(c + n * tolerance_, n);
    const auto hit = tree_->first_intersection(ray, skip);
    if(!hit)
      return false;
    const Point* h_point = boost::get<Point>(&(hit->first));
    if(!h_point)
      return false;
    q = Eigen::RowVector3d(0.5 * (c.x() + h_point->x()), 0.5 * (c.y() + h_point->y()), 0.5 * (c.z() + h_point->z()));
    return true;
  }

  Mesh mesh_;
  std::unique_ptr<Tree> tree_;
  double inward_sign_ = -1.;
  double tolerance_ = 0.;
  double box_diagonal_ = 0.;
  Eigen::RowVector3d box_min_ = Eigen::RowVector3d::Zero(), box_max_ = Eigen::RowVector3d::Zero();
};

/// The refinement's inside test needs a search tree over the input's faces (1 s at 832k faces). It
/// depends on the input alone, so a second thread builds it while the contraction runs; the result
/// is the same with one thread or two. The thread works on its own copy of the mesh (the owner may
/// be moved meanwhile). If no thread can be started, `get()` builds it.
class Inside_oracle_builder
{
public:
  /// Starts building the oracle of `mesh` on a second thread, unless it is built or being built.
  void start(const Indexed_mesh& mesh)
  {
    if(oracle_ || pending_.valid())
      return;
    try
    {
      pending_ = std::async(std::launch::async, [mesh]() { return std::make_unique<Inside_oracle>(mesh); });
    }
    catch(const std::system_error&)
    {
    }
  }

  /// The oracle of `mesh` (the mesh given to `start()`, if it was called).
  const Inside_oracle& get(const Indexed_mesh& mesh)
  {
    if(!oracle_)
      oracle_ = pending_.valid() ? pending_.get() : std::make_unique<Inside_oracle>(mesh);
    return *oracle_;
  }

private:
  std::unique_ptr<Inside_oracle> oracle_;
  std::future<std::unique_ptr<Inside_oracle> > pending_;
};

} // namespace Mesh_contraction_internal
} // namespace CGAL

#endif // CGAL_MESH_CONTRACTION_SKELETONIZATION_INTERNAL_INSIDE_ORACLE_H
