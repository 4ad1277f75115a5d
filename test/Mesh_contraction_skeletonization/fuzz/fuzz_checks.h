// Copyright (c) 2026 The Mesh_contraction_skeletonization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What every fuzz target does with a polygon soup its reader accepted: the repair (with hole filling)
// and the three steps of the skeletonization, as the command-line tool runs them. Input the package
// rejects must be rejected with Mesh_contraction_skeletonization_error; anything else (a crash, a
// sanitizer report, another exception, a broken invariant) is a bug. Invariants checked on every
// accepted input: every mesh vertex in exactly one skeleton node, no self-loop, finite positions and
// radii, every input vertex mapped to a mesh vertex or marked unreferenced.

#ifndef MCS_FUZZ_CHECKS_H
#define MCS_FUZZ_CHECKS_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Mesh_contraction_skeletonization.h>

#include "mcs/read_triangle_mesh.h"

#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace mcs_fuzz {

typedef CGAL::Exact_predicates_inexact_constructions_kernel::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;
typedef CGAL::Mesh_contraction_skeletonization<Mesh> Skeletonization;
typedef std::vector<std::vector<std::size_t> > Polygons;

} // namespace mcs_fuzz

// Says which invariant broke before aborting, so that a crash report is readable without a debugger.
#define MCS_FUZZ_REQUIRE(condition)                                                                 \
  do                                                                                                \
  {                                                                                                 \
    if(!(condition))                                                                                \
    {                                                                                               \
      std::fprintf(stderr, "%s:%d: invariant broken: %s\n", __FILE__, __LINE__, #condition);      \
      std::abort();                                                                                 \
    }                                                                                               \
  } while(false)

namespace mcs_fuzz {

/// Repairs and skeletonizes a soup that a reader accepted, checking the invariants above.
inline void repair_and_skeletonize(const std::vector<Point>& points, const Polygons& polygons, const std::string& name)
{
  // Keep each run short: large inputs explore nothing that small ones do not.
  if(points.size() > 500 || polygons.size() > 1000)
    return;
  Mesh mesh;
  CGAL::Triangle_mesh_repair_report report;
  try
  {
    CGAL::repair_triangle_mesh(points, polygons, mesh, report, name, CGAL::parameters::fill_holes(true));
  }
  catch(const CGAL::Mesh_contraction_skeletonization_error&)
  {
    return;
  }
  MCS_FUZZ_REQUIRE(report.input_to_mesh.size() == points.size());
  MCS_FUZZ_REQUIRE(report.mesh_to_input.size() == mesh.number_of_vertices());
  for(std::size_t m : report.input_to_mesh)
    MCS_FUZZ_REQUIRE(m == CGAL::Triangle_mesh_repair_report::npos || m < mesh.number_of_vertices());

  try
  {
    Skeletonization::Options options;
    options.max_iterations = 8;
    Skeletonization skeletonization(mesh, options);
    Skeletonization::Skeleton skeleton;
    skeletonization(skeleton);
    std::vector<int> count(mesh.number_of_vertices(), 0);
    for(std::size_t k = 0; k < boost::num_vertices(skeleton); ++k)
    {
      const Point& p = skeleton[k].point;
      MCS_FUZZ_REQUIRE(std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z()));
      MCS_FUZZ_REQUIRE(std::isfinite(skeleton[k].radius) && skeleton[k].radius >= 0.);
      for(Mesh::Vertex_index v : skeleton[k].vertices)
        ++count[static_cast<std::size_t>(v)];
    }
    for(int c : count)
      MCS_FUZZ_REQUIRE(c == 1);
    for(auto e : CGAL::make_range(boost::edges(skeleton)))
      MCS_FUZZ_REQUIRE(boost::source(e, skeleton) != boost::target(e, skeleton));
  }
  catch(const CGAL::Mesh_contraction_skeletonization_error&)
  {
    // The library may still reject a repaired mesh (e.g. a solver failure on a degenerate one).
  }
}

} // namespace mcs_fuzz

#endif // MCS_FUZZ_CHECKS_H
