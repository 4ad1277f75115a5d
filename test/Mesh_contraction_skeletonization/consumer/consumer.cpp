// A user's program, built by consumer_project_test.cmake against this package found both ways
// (find_package after `cmake --install`, and add_subdirectory): one include, one call.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Mesh_contraction_skeletonization.h>
#include <CGAL/Surface_mesh.h>

#include <boost/graph/adjacency_list.hpp>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef CGAL::Surface_mesh<Kernel::Point_3> Mesh;
typedef Mesh::Vertex_index Vertex;
typedef CGAL::Mesh_contraction_skeletonization<Mesh>::Skeleton Skeleton;

// A closed, outward-oriented ellipsoid with semi-axes 3, 1, 1 along x: rings of constant x between
// two poles. Its skeleton is a segment along the x axis.
static Mesh make_ellipsoid(int rings, int segments)
{
  const double pi = std::acos(-1.);
  Mesh mesh;
  const Vertex top = mesh.add_vertex(Kernel::Point_3(3, 0, 0));
  const Vertex bottom = mesh.add_vertex(Kernel::Point_3(-3, 0, 0));
  std::vector<std::vector<Vertex>> ring(rings + 1, std::vector<Vertex>(segments));
  for(int i = 1; i < rings; ++i)
    for(int j = 0; j < segments; ++j)
    {
      const double theta = pi * i / rings, phi = 2 * pi * j / segments;
      ring[i][j] = mesh.add_vertex(Kernel::Point_3(3 * std::cos(theta), std::sin(theta) * std::cos(phi),
                                                   std::sin(theta) * std::sin(phi)));
    }
  for(int j = 0; j < segments; ++j)
  {
    const int k = (j + 1) % segments;
    mesh.add_face(top, ring[1][j], ring[1][k]);
    for(int i = 1; i + 1 < rings; ++i)
    {
      mesh.add_face(ring[i][j], ring[i + 1][j], ring[i + 1][k]);
      mesh.add_face(ring[i][j], ring[i + 1][k], ring[i][k]);
    }
    mesh.add_face(ring[rings - 1][j], bottom, ring[rings - 1][k]);
  }
  return mesh;
}

int main()
{
  const Mesh mesh = make_ellipsoid(24, 32);
  if(!CGAL::is_closed(mesh) || !CGAL::is_triangle_mesh(mesh))
  {
    std::cerr << "consumer: the generated mesh is not a closed triangle mesh\n";
    return EXIT_FAILURE;
  }
  Skeleton skeleton;
  CGAL::extract_mesh_contraction_skeleton(mesh, skeleton);
  std::cout << "consumer: " << num_vertices(mesh) << " mesh vertices, skeleton of "
            << boost::num_vertices(skeleton) << " nodes and " << boost::num_edges(skeleton) << " edges\n";
  if(boost::num_vertices(skeleton) < 2 || boost::num_edges(skeleton) < 1)
  {
    std::cerr << "consumer: the skeleton is empty\n";
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
