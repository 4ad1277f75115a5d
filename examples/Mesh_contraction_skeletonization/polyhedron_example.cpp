// The same extraction on a CGAL::Polyhedron_3: the package only needs the BGL interface of the mesh
// (any model of FaceListGraph and HalfedgeListGraph), so the skeleton's nodes refer to the
// polyhedron's own vertex handles.
//
// Usage: polyhedron_example [mesh.off]

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>
#include <CGAL/boost/graph/properties_Polyhedron_3.h>

#include <CGAL/Mesh_contraction_skeletonization.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <boost/graph/adjacency_list.hpp>

#include <cstdlib>
#include <iostream>
#include <string>

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef CGAL::Polyhedron_3<Kernel> Polyhedron;
typedef CGAL::Mesh_contraction_skeletonization<Polyhedron>::Skeleton Skeleton;

int main(int argc, char* argv[])
{
  const std::string input = argc > 1 ? argv[1] : MCS_DEFAULT_MESH;
  Polyhedron polyhedron;
  if(!CGAL::IO::read_polygon_mesh(input, polyhedron))
  {
    std::cerr << "cannot read a mesh from " << input << "\n";
    return EXIT_FAILURE;
  }

  Skeleton skeleton;
  try
  {
    CGAL::extract_mesh_contraction_skeleton(polyhedron, skeleton);
  }
  catch(const CGAL::Mesh_contraction_skeletonization_error& e)
  {
    std::cerr << input << ": " << e.what() << "\n";
    return EXIT_FAILURE;
  }
  std::cout << input << ": " << boost::num_vertices(skeleton) << " nodes, " << boost::num_edges(skeleton)
            << " edges\n";

  // The thickest node, and one of the polyhedron vertices it stands for.
  Skeleton::vertex_descriptor thickest = 0;
  for(const auto node : CGAL::make_range(boost::vertices(skeleton)))
    if(skeleton[node].radius > skeleton[thickest].radius)
      thickest = node;
  const Polyhedron::Vertex_handle v = skeleton[thickest].vertices.front();
  std::cout << "thickest node at (" << skeleton[thickest].point << "), radius " << skeleton[thickest].radius
            << ", " << skeleton[thickest].vertices.size() << " input vertices, e.g. the vertex at ("
            << v->point() << ")\n";
  return EXIT_SUCCESS;
}
