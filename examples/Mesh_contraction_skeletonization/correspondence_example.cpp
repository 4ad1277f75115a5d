// The skeleton-mesh correspondence: every input vertex belongs to exactly one skeleton node (the
// region Pi_k of the paper). Writes it as CSV, one row per vertex: the vertex's index in the input
// file and the id of its node.
//
// Usage: correspondence_example [mesh.off [correspondence.csv]]   (CSV goes to stdout by default)

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Mesh_contraction_skeletonization.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <boost/graph/adjacency_list.hpp>

#include <cstddef>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef CGAL::Surface_mesh<Kernel::Point_3> Mesh;
typedef CGAL::Mesh_contraction_skeletonization<Mesh>::Skeleton Skeleton;

int main(int argc, char* argv[])
{
  const std::string input = argc > 1 ? argv[1] : MCS_DEFAULT_MESH;
  Mesh mesh;
  if(!CGAL::IO::read_polygon_mesh(input, mesh))
  {
    std::cerr << "cannot read a mesh from " << input << "\n";
    return EXIT_FAILURE;
  }

  Skeleton skeleton;
  try
  {
    CGAL::extract_mesh_contraction_skeleton(mesh, skeleton);
  }
  catch(const CGAL::Mesh_contraction_skeletonization_error& e)
  {
    std::cerr << input << ": " << e.what() << "\n";
    return EXIT_FAILURE;
  }

  // A freshly read Surface_mesh numbers its vertices in file order, so Vertex_index::idx() is the
  // row of the vertex in the input file.
  std::vector<long> node_of_vertex(num_vertices(mesh), -1);
  for(const auto node : CGAL::make_range(boost::vertices(skeleton)))
    for(const Mesh::Vertex_index v : skeleton[node].vertices)
      node_of_vertex[v.idx()] = static_cast<long>(node);

  std::ofstream file;
  if(argc > 2)
  {
    file.open(argv[2]);
    if(!file)
    {
      std::cerr << "cannot write " << argv[2] << "\n";
      return EXIT_FAILURE;
    }
  }
  std::ostream& csv = argc > 2 ? static_cast<std::ostream&>(file) : std::cout;
  csv << "vertex,node\n";
  std::size_t rows = 0;
  for(std::size_t v = 0; v < node_of_vertex.size(); ++v)
    if(node_of_vertex[v] >= 0) // a vertex that no face uses is in no node
    {
      csv << v << "," << node_of_vertex[v] << "\n";
      ++rows;
    }
  (argc > 2 ? std::cout : std::cerr) << rows << " of " << num_vertices(mesh) << " vertices mapped to "
                                     << boost::num_vertices(skeleton) << " skeleton nodes\n";
  return csv ? EXIT_SUCCESS : EXIT_FAILURE;
}
