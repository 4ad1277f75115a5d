// The one-call interface: reads a closed triangle mesh into a Surface_mesh, extracts its curve
// skeleton with extract_mesh_contraction_skeleton(), and writes the skeleton's edges as polylines
// ("2 x1 y1 z1 x2 y2 z2", one line per edge, the format of CGAL's skeletonization examples).
//
// Usage: simple_skeleton_example [mesh.off [polylines.txt]]   (polylines go to stdout by default)

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Mesh_contraction_skeletonization.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <boost/graph/adjacency_list.hpp>

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>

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
    // All parameters have defaults; two of them are spelled out here to show the syntax.
    CGAL::extract_mesh_contraction_skeleton(
      mesh, skeleton, CGAL::parameters::contraction_strength(2e-3).number_of_iterations(30));
  }
  catch(const CGAL::Mesh_contraction_skeletonization_error& e)
  {
    // open, non-manifold or non-triangle input, or a failed solve
    std::cerr << input << ": " << e.what() << "\n";
    return EXIT_FAILURE;
  }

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
  std::ostream& polylines = argc > 2 ? static_cast<std::ostream&>(file) : std::cout;
  // keep stdout clean for the polylines when they go there
  std::ostream& info = argc > 2 ? std::cout : std::cerr;

  info << input << ": " << boost::num_vertices(skeleton) << " nodes, " << boost::num_edges(skeleton)
       << " edges\n";

  polylines.precision(17);
  for(const auto e : CGAL::make_range(boost::edges(skeleton)))
  {
    const Kernel::Point_3& a = skeleton[boost::source(e, skeleton)].point;
    const Kernel::Point_3& b = skeleton[boost::target(e, skeleton)].point;
    polylines << "2 " << a << " " << b << "\n";
  }
  return polylines ? EXIT_SUCCESS : EXIT_FAILURE;
}
