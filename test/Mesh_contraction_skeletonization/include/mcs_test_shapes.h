// Copyright (c) 2026 The Mesh_contraction_skeletonization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// === Test meshes with known answers, and the transformations the invariance tests apply
//
// Everything here builds closed, 2-manifold triangle meshes into CGAL::Surface_mesh:
//   - parametric shapes whose skeleton we know: torus (genus 1), surfaces of revolution (sphere,
//     capsule of known radius);
//   - CGAL's own data set, read from MCS_MESH_DIR (set by CMake);
//   - transformations: rotation, uniform scaling, translation, vertex/face shuffling, Loop
//     subdivision, Gaussian noise along the normals, and degenerate (zero-area) triangles.
// Shapes that need an implicit surface mesher (double torus, k-armed star, C-shaped tube) are in
// mcs_test_implicit_shapes.h, so that only the test that uses them pays for compiling CGAL's mesher.

#ifndef MCS_TEST_SHAPES_H
#define MCS_TEST_SHAPES_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Mesh_contraction_skeletonization/internal/Indexed_mesh.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/subdivision_method_3.h>

#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <functional>
#include <map>
#include <numeric>
#include <ostream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#ifndef MCS_MESH_DIR
#error "MCS_MESH_DIR must name the folder that holds CGAL's data set (set by the test's CMakeLists.txt)"
#endif

namespace mcs_test {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef K::Vector_3 Vector;
typedef CGAL::Surface_mesh<Point> Mesh;
typedef Mesh::Vertex_index Vertex;
typedef Mesh::Face_index Face;

constexpr double pi = 3.14159265358979323846;

// === Reading CGAL's data set

inline std::string mesh_path(const std::string& name) { return std::string(MCS_MESH_DIR) + "/" + name; }

/// Reads `name` (e.g. "elephant.off") from MCS_MESH_DIR; throws if it cannot be read or is empty.
inline Mesh read_mesh(const std::string& name)
{
  Mesh mesh;
  if(!CGAL::IO::read_polygon_mesh(mesh_path(name), mesh) || mesh.number_of_faces() == 0)
    throw std::runtime_error("cannot read test mesh " + mesh_path(name) + " (is libcgal-demo's data set unpacked?)");
  return mesh;
}

// === Building meshes from arrays

typedef std::array<std::size_t, 3> Index_triangle;

/// Builds a Surface_mesh from positions and oriented triangles; throws if Surface_mesh refuses a
/// face (which would mean the generator produced a non-manifold soup: a bug in the test).
inline Mesh mesh_from_arrays(const std::vector<Point>& points, const std::vector<Index_triangle>& triangles)
{
  Mesh mesh;
  std::vector<Vertex> v;
  v.reserve(points.size());
  for(const Point& p : points)
    v.push_back(mesh.add_vertex(p));
  for(const Index_triangle& t : triangles)
    if(mesh.add_face(v[t[0]], v[t[1]], v[t[2]]) == Mesh::null_face())
      throw std::logic_error("test mesh generator produced a non-manifold face");
  return mesh;
}

/// Positions and triangles of `mesh`, vertices numbered by their index in `mesh`.
inline void mesh_to_arrays(const Mesh& mesh, std::vector<Point>& points, std::vector<Index_triangle>& triangles)
{
  points.clear();
  triangles.clear();
  std::map<Vertex, std::size_t> index;
  for(Vertex v : mesh.vertices())
  {
    index.emplace(v, points.size());
    points.push_back(mesh.point(v));
  }
  for(Face f : mesh.faces())
  {
    Index_triangle t;
    std::size_t k = 0;
    for(Vertex v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
      t[k++ % 3] = index.at(v);
    triangles.push_back(t);
  }
}

// === Parametric shapes

/// Torus around the z axis: tube of radius `r` around a circle of radius `R` (genus 1), sampled
/// with `nu` segments along the big circle and `nv` around the tube.
inline Mesh make_torus(double R, double r, std::size_t nu, std::size_t nv)
{
  std::vector<Point> points;
  std::vector<Index_triangle> triangles;
  for(std::size_t i = 0; i < nu; ++i)
    for(std::size_t j = 0; j < nv; ++j)
    {
      const double u = 2. * pi * double(i) / double(nu), w = 2. * pi * double(j) / double(nv);
      points.emplace_back((R + r * std::cos(w)) * std::cos(u), (R + r * std::cos(w)) * std::sin(u), r * std::sin(w));
    }
  const auto id = [nu, nv](std::size_t i, std::size_t j) { return (i % nu) * nv + (j % nv); };
  for(std::size_t i = 0; i < nu; ++i)
    for(std::size_t j = 0; j < nv; ++j)
    {
      // outward orientation: (d/du) x (d/dw) points away from the tube's core circle
      triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return mesh_from_arrays(points, triangles);
}

/// A helical tube (a coiled vessel): a tube of radius `r` around the helix (R cos t, R sin t, pitch t)
/// for t in [0, 2 pi turns], with `rings` rings of `n_around` vertices each (ring frames by parallel
/// transport) and each end closed by a fan around a pole one radius beyond the last ring.
inline Mesh make_helical_tube(double R, double pitch, double r, double turns, std::size_t rings, std::size_t n_around)
{
  std::vector<Point> points;
  std::vector<Index_triangle> triangles;
  const auto unit = [](const Vector& v) { return v / std::sqrt(v.squared_length()); };
  const auto parameter = [&](std::size_t k) { return 2. * pi * turns * double(k) / double(rings - 1); };
  const auto centre = [&](std::size_t k) {
    const double t = parameter(k);
    return Point(R * std::cos(t), R * std::sin(t), pitch * t);
  };
  const auto tangent = [&](std::size_t k) {
    const double t = parameter(k);
    return unit(Vector(-R * std::sin(t), R * std::cos(t), pitch));
  };
  Vector normal = unit(CGAL::cross_product(tangent(0), Vector(0.3, 0.5, 0.8)));
  for(std::size_t k = 0; k < rings; ++k)
  {
    const Vector t = tangent(k);
    normal = unit(normal - (normal * t) * t);
    const Vector binormal = CGAL::cross_product(t, normal);
    for(std::size_t j = 0; j < n_around; ++j)
    {
      const double a = 2. * pi * double(j) / double(n_around);
      points.push_back(centre(k) + r * (std::cos(a) * normal + std::sin(a) * binormal));
    }
  }
  const auto id = [n_around](std::size_t k, std::size_t j) { return k * n_around + j % n_around; };
  for(std::size_t k = 0; k + 1 < rings; ++k)
    for(std::size_t j = 0; j < n_around; ++j)
    {
      triangles.push_back({id(k, j), id(k, j + 1), id(k + 1, j + 1)});
      triangles.push_back({id(k, j), id(k + 1, j + 1), id(k + 1, j)});
    }
  const std::size_t south = points.size(), north = south + 1;
  points.push_back(centre(0) - r * tangent(0));
  points.push_back(centre(rings - 1) + r * tangent(rings - 1));
  for(std::size_t j = 0; j < n_around; ++j)
  {
    triangles.push_back({south, id(0, j + 1), id(0, j)});
    triangles.push_back({north, id(rings - 1, j), id(rings - 1, j + 1)});
  }
  return mesh_from_arrays(points, triangles);
}

/// Surface of revolution around the z axis of the profile `(rho_k, z_k)`, k = 0..m-1, from the
/// south pole (rho_0 = 0) to the north pole (rho_{m-1} = 0), with `n_around` vertices per ring.
inline Mesh make_revolution(const std::vector<std::pair<double, double> >& profile, std::size_t n_around)
{
  const std::size_t rings = profile.size() - 2; // without the two poles
  std::vector<Point> points;
  std::vector<Index_triangle> triangles;
  points.emplace_back(0., 0., profile.front().second);
  for(std::size_t k = 1; k + 1 < profile.size(); ++k)
    for(std::size_t j = 0; j < n_around; ++j)
    {
      const double a = 2. * pi * double(j) / double(n_around);
      points.emplace_back(profile[k].first * std::cos(a), profile[k].first * std::sin(a), profile[k].second);
    }
  points.emplace_back(0., 0., profile.back().second);
  const std::size_t south = 0, north = points.size() - 1;
  const auto id = [n_around](std::size_t ring, std::size_t j) { return 1 + ring * n_around + (j % n_around); };
  for(std::size_t j = 0; j < n_around; ++j)
  {
    triangles.push_back({south, id(0, j + 1), id(0, j)});
    triangles.push_back({north, id(rings - 1, j), id(rings - 1, j + 1)});
  }
  for(std::size_t k = 0; k + 1 < rings; ++k)
    for(std::size_t j = 0; j < n_around; ++j)
    {
      triangles.push_back({id(k, j), id(k, j + 1), id(k + 1, j + 1)});
      triangles.push_back({id(k, j), id(k + 1, j + 1), id(k + 1, j)});
    }
  return mesh_from_arrays(points, triangles);
}

/// UV sphere of radius `radius` centred at the origin.
inline Mesh make_sphere(double radius, std::size_t n_around, std::size_t n_rings)
{
  std::vector<std::pair<double, double> > profile;
  for(std::size_t k = 0; k <= n_rings; ++k)
  {
    const double t = -0.5 * pi + pi * double(k) / double(n_rings);
    profile.emplace_back(k == 0 || k == n_rings ? 0. : radius * std::cos(t), radius * std::sin(t));
  }
  return make_revolution(profile, n_around);
}

/// Capsule along the z axis: a cylinder of radius `radius` and length `length` (z in
/// [-length/2, length/2]) closed by two hemispheres. Ring spacing is about the arc length between
/// two vertices of a ring, so the triangles are close to isotropic; a nonzero `body_rings` cuts the
/// cylinder into that many bands instead (stretched triangles where it is small).
inline Mesh make_capsule(double radius, double length, std::size_t n_around, std::size_t body_rings = 0)
{
  const double h = 2. * pi * radius / double(n_around);
  const std::size_t cap_rings = std::max<std::size_t>(2, std::size_t(std::ceil(0.5 * pi * radius / h)));
  if(body_rings == 0)
    body_rings = std::max<std::size_t>(1, std::size_t(std::ceil(length / h)));
  std::vector<std::pair<double, double> > profile;
  for(std::size_t k = 0; k <= cap_rings; ++k) // south cap, pole to equator
  {
    const double t = -0.5 * pi + 0.5 * pi * double(k) / double(cap_rings);
    profile.emplace_back(k == 0 ? 0. : radius * std::cos(t), -0.5 * length + radius * std::sin(t));
  }
  for(std::size_t k = 1; k < body_rings; ++k)
    profile.emplace_back(radius, -0.5 * length + length * double(k) / double(body_rings));
  for(std::size_t k = 0; k <= cap_rings; ++k) // north cap, equator to pole
  {
    const double t = 0.5 * pi * double(k) / double(cap_rings);
    profile.emplace_back(k == cap_rings ? 0. : radius * std::cos(t), 0.5 * length + radius * std::sin(t));
  }
  return make_revolution(profile, n_around);
}

// === Measurements of meshes

inline double bbox_diagonal(const Mesh& mesh)
{
  const CGAL::Bbox_3 b = CGAL::Polygon_mesh_processing::bbox(mesh);
  return std::sqrt(CGAL::square(b.xmax() - b.xmin()) + CGAL::square(b.ymax() - b.ymin())
                   + CGAL::square(b.zmax() - b.zmin()));
}

inline double mean_edge_length(const Mesh& mesh)
{
  double sum = 0.;
  for(auto e : mesh.edges())
    sum += std::sqrt(CGAL::to_double(CGAL::squared_distance(mesh.point(mesh.vertex(e, 0)), mesh.point(mesh.vertex(e, 1)))));
  return sum / double(mesh.number_of_edges());
}

inline std::size_t number_of_components(const Mesh& mesh)
{
  std::map<Face, std::size_t> component;
  return CGAL::Polygon_mesh_processing::connected_components(mesh, boost::make_assoc_property_map(component));
}

/// The package's Indexed_mesh (canonical order) of a Surface_mesh.
inline CGAL::Mesh_contraction_internal::Indexed_mesh indexed_mesh(const Mesh& mesh)
{
  std::vector<Point> points;
  std::vector<Index_triangle> triangles;
  mesh_to_arrays(mesh, points, triangles);
  std::vector<std::array<double, 3> > xyz;
  for(const Point& p : points)
    xyz.push_back({p.x(), p.y(), p.z()});
  std::vector<CGAL::Mesh_contraction_internal::Triangle> faces;
  for(const Index_triangle& t : triangles)
    faces.push_back({int(t[0]), int(t[1]), int(t[2])});
  return CGAL::Mesh_contraction_internal::make_canonical_indexed_mesh(xyz, faces);
}

/// Total genus of a closed orientable mesh: sum over its C components of g_c, from the Euler
/// characteristic V - E + F = sum_c (2 - 2 g_c) = 2C - 2g. This is also the number of independent
/// cycles a homotopy-equivalent skeleton must have.
inline std::size_t total_genus(const Mesh& mesh)
{
  std::size_t vertices = 0;
  for(Vertex v : mesh.vertices())
    if(mesh.halfedge(v) != Mesh::null_halfedge())
      ++vertices;
  const long chi = long(vertices) - long(mesh.number_of_edges()) + long(mesh.number_of_faces());
  const long twice_genus = 2 * long(number_of_components(mesh)) - chi;
  if(twice_genus < 0 || twice_genus % 2 != 0)
    throw std::logic_error("total_genus: not a closed orientable mesh");
  return std::size_t(twice_genus / 2);
}

// === Rigid and similarity transformations

/// p -> scale * R p + t. `inverse()` undoes it.
struct Similarity
{
  std::array<double, 9> rotation = {1., 0., 0., 0., 1., 0., 0., 0., 1.}; // row-major
  double scale = 1.;
  std::array<double, 3> translation = {0., 0., 0.};
  std::string name = "identity";

  Point operator()(const Point& p) const
  {
    const double x = p.x(), y = p.y(), z = p.z();
    const auto& r = rotation;
    return Point(scale * (r[0] * x + r[1] * y + r[2] * z) + translation[0],
                 scale * (r[3] * x + r[4] * y + r[5] * z) + translation[1],
                 scale * (r[6] * x + r[7] * y + r[8] * z) + translation[2]);
  }
  /// Whether the map is a mirror image (the rotation part has determinant -1).
  bool is_reflection() const
  {
    const auto& r = rotation;
    return r[0] * (r[4] * r[8] - r[5] * r[7]) - r[1] * (r[3] * r[8] - r[5] * r[6]) + r[2] * (r[3] * r[7] - r[4] * r[6]) < 0.;
  }
  Point inverse(const Point& q) const
  {
    const double x = (q.x() - translation[0]) / scale, y = (q.y() - translation[1]) / scale,
                 z = (q.z() - translation[2]) / scale;
    const auto& r = rotation; // R^-1 = R^T
    return Point(r[0] * x + r[3] * y + r[6] * z, r[1] * x + r[4] * y + r[7] * z, r[2] * x + r[5] * y + r[8] * z);
  }
};

inline std::ostream& operator<<(std::ostream& out, const Similarity& t) { return out << t.name; }

/// Similarity scaling by `s` about the origin.
inline Similarity uniform_scaling(double s)
{
  Similarity t;
  t.scale = s;
  std::ostringstream name;
  name << "scale " << s;
  t.name = name.str();
  return t;
}

inline Similarity translation(double x, double y, double z)
{
  Similarity t;
  t.translation = {x, y, z};
  t.name = "translation";
  return t;
}

/// A rotation drawn uniformly (a unit quaternion from four Gaussians), reproducible from `seed`.
inline Similarity random_rotation(unsigned seed)
{
  std::mt19937 rng(seed);
  std::normal_distribution<double> gauss(0., 1.);
  double q[4];
  double norm = 0.;
  do
  {
    norm = 0.;
    for(double& c : q)
    {
      c = gauss(rng);
      norm += c * c;
    }
  } while(norm < 1e-6);
  norm = std::sqrt(norm);
  const double w = q[0] / norm, x = q[1] / norm, y = q[2] / norm, z = q[3] / norm;
  Similarity t;
  t.rotation = {1 - 2 * (y * y + z * z), 2 * (x * y - w * z),     2 * (x * z + w * y),
                2 * (x * y + w * z),     1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
                2 * (x * z - w * y),     2 * (y * z + w * x),     1 - 2 * (x * x + y * y)};
  t.name = "random rotation (seed " + std::to_string(seed) + ")";
  return t;
}

/// A mirror image: x -> -x, then the rotation of `random_rotation(seed)` (an orthogonal map of
/// determinant -1). A mesh mapped by it faces inwards until its faces are reversed.
inline Similarity random_reflection(unsigned seed)
{
  Similarity t = random_rotation(seed);
  for(int row = 0; row < 3; ++row)
    t.rotation[static_cast<std::size_t>(3 * row)] = -t.rotation[static_cast<std::size_t>(3 * row)]; // R diag(-1, 1, 1)
  t.name = "mirror image (seed " + std::to_string(seed) + ")";
  return t;
}

/// Copy of `mesh` with every vertex moved by `t`; same vertex and face indices.
inline Mesh transformed(const Mesh& mesh, const std::function<Point(const Point&)>& t)
{
  Mesh result = mesh;
  for(Vertex v : result.vertices())
    result.point(v) = t(result.point(v));
  return result;
}

// === Reordering

/// A mesh rebuilt with its vertices and faces in a random order (and each face's vertex cycle
/// rotated at random, orientation kept), plus the input vertex of each new vertex.
struct Shuffled_mesh
{
  Mesh mesh;
  std::map<Vertex, Vertex> original_of; // vertex of `mesh` -> vertex of the input mesh
};

inline Shuffled_mesh shuffled(const Mesh& input, unsigned seed)
{
  std::mt19937 rng(seed);
  std::vector<Vertex> old_vertices(input.vertices().begin(), input.vertices().end());
  std::shuffle(old_vertices.begin(), old_vertices.end(), rng);
  Shuffled_mesh result;
  std::map<Vertex, Vertex> new_of;
  for(Vertex v : old_vertices)
  {
    const Vertex n = result.mesh.add_vertex(input.point(v));
    new_of.emplace(v, n);
    result.original_of.emplace(n, v);
  }
  std::vector<Face> old_faces(input.faces().begin(), input.faces().end());
  std::shuffle(old_faces.begin(), old_faces.end(), rng);
  for(Face f : old_faces)
  {
    std::vector<Vertex> cycle;
    for(Vertex v : CGAL::vertices_around_face(input.halfedge(f), input))
      cycle.push_back(new_of.at(v));
    std::rotate(cycle.begin(), cycle.begin() + std::uniform_int_distribution<std::size_t>(0, cycle.size() - 1)(rng),
                cycle.end());
    if(result.mesh.add_face(cycle) == Mesh::null_face())
      throw std::logic_error("shuffled(): Surface_mesh refused a face of a valid mesh");
  }
  return result;
}

// === Refinement, noise, degeneracies

/// `mesh` after `steps` steps of Loop subdivision. The vertices of `mesh` keep their indices (at
/// smoothed positions); each step multiplies the number of faces by 4.
inline Mesh loop_subdivided(const Mesh& mesh, unsigned steps)
{
  Mesh result = mesh;
  CGAL::Subdivision_method_3::Loop_subdivision(result, CGAL::parameters::number_of_iterations(int(steps)));
  return result;
}

/// Every vertex moved along its normal by a Gaussian of standard deviation
/// `sigma_in_edge_lengths` times the mean edge length (the paper's noise-insensitivity claim).
inline Mesh with_normal_noise(const Mesh& mesh, double sigma_in_edge_lengths, unsigned seed)
{
  Mesh result = mesh;
  auto normals = result.add_property_map<Vertex, Vector>("v:mcs_test_normal", CGAL::NULL_VECTOR).first;
  CGAL::Polygon_mesh_processing::compute_vertex_normals(result, normals);
  std::mt19937 rng(seed);
  std::normal_distribution<double> gauss(0., sigma_in_edge_lengths * mean_edge_length(mesh));
  for(Vertex v : result.vertices())
    result.point(v) = result.point(v) + gauss(rng) * normals[v];
  result.remove_property_map(normals);
  return result;
}

/// `mesh` with degenerate triangles inserted at up to `count` edges (a, b), spread over the mesh:
/// a new vertex m is put on the edge and the two faces (a, b, c), (b, a, d) are replaced by
///   (a, m, b) + (a, b, c)   and   (b, m, d) + (m, a, d).
/// (a, m, b) has zero area. At even-numbered edges m is the midpoint of (a, b) (a collinear
/// "cap"), at odd-numbered ones m is a copy of a (a zero-length edge, so (m, a, d) is degenerate
/// too). The result is still closed and 2-manifold, with the same genus.
inline Mesh with_degenerate_triangles(const Mesh& mesh, std::size_t count)
{
  std::vector<Point> points;
  std::vector<Index_triangle> triangles;
  mesh_to_arrays(mesh, points, triangles);
  // directed edge (a, b) -> face that has it
  std::map<std::pair<std::size_t, std::size_t>, std::size_t> face_of;
  for(std::size_t f = 0; f < triangles.size(); ++f)
    for(int k = 0; k < 3; ++k)
      face_of[{triangles[f][k], triangles[f][(k + 1) % 3]}] = f;

  std::vector<char> touched(triangles.size(), 0);
  std::vector<Index_triangle> extra;
  const std::size_t stride = std::max<std::size_t>(1, triangles.size() / (count + 1));
  std::size_t done = 0;
  for(std::size_t f1 = 0; f1 < triangles.size() && done < count; f1 += stride)
  {
    const std::size_t a = triangles[f1][0], b = triangles[f1][1], c = triangles[f1][2];
    const std::size_t f2 = face_of.at({b, a});
    if(touched[f1] || touched[f2])
      continue;
    touched[f1] = touched[f2] = 1;
    std::size_t d = 0;
    for(std::size_t x : triangles[f2])
      if(x != a && x != b)
        d = x;
    const std::size_t m = points.size();
    points.push_back(done % 2 == 0 ? CGAL::midpoint(points[a], points[b]) : points[a]);
    triangles[f1] = {a, m, b};
    extra.push_back({a, b, c});
    triangles[f2] = {b, m, d};
    extra.push_back({m, a, d});
    ++done;
  }
  triangles.insert(triangles.end(), extra.begin(), extra.end());
  return mesh_from_arrays(points, triangles);
}

/// Changes the options of a skeletonization `s` (anything with `options()` and `set_options()`):
/// `change(o)` edits a copy, which is then set.
template <class Skeletonization, class Change>
void change_options(Skeletonization& s, Change change)
{
  auto options = s.options();
  change(options);
  s.set_options(options);
}

} // namespace mcs_test

#endif // MCS_TEST_SHAPES_H
