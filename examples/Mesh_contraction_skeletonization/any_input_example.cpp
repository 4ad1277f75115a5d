// Any input, not only closed meshes: reads a mesh or a point cloud as it is in the file (open,
// multi-shell, non-manifold, a soup, an .xyz cloud), turns it into a closed mesh with
// make_skeletonizable_mesh() (as given, holes filled, or CGAL's alpha wrap), extracts the skeleton
// and prints, for each node, how many of the FILE's vertices or points it stands for.
//
// Usage: any_input_example [file]   (default: CGAL's elephant.off)

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/IO/read_points.h>
#include <CGAL/Mesh_contraction_skeletonization.h>
#include <CGAL/Mesh_contraction_skeletonization/make_skeletonizable_mesh.h>
#include <CGAL/Surface_mesh.h>

#include <boost/graph/adjacency_list.hpp>

#include <cstdlib>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;
typedef CGAL::Mesh_contraction_skeletonization<Mesh>::Skeleton Skeleton;

int main(int argc, char* argv[])
{
  const std::string input = argc > 1 ? argv[1] : MCS_DEFAULT_MESH;
  try
  {
    std::vector<Point> points;                     // the file's vertices or points, in its order
    std::vector<std::vector<std::size_t> > faces;  // empty for a point cloud
    // CGAL's readers: a point cloud (.xyz) as points, anything else (OFF, OBJ, PLY, STL ...) as a soup
    const bool cloud = input.size() > 4 && input.compare(input.size() - 4, 4, ".xyz") == 0;
    if(!(cloud ? CGAL::IO::read_points(input, std::back_inserter(points))
               : CGAL::IO::read_polygon_soup(input, points, faces)))
    {
      std::cerr << input << ": cannot read the file\n";
      return EXIT_FAILURE;
    }

    Mesh mesh;                               // the closed mesh the skeleton is computed on
    CGAL::Triangle_mesh_repair_report maps;  // file vertex -> mesh vertex
    CGAL::Skeletonizable_mesh_options options; // automatic route and wrap size
    const CGAL::Input_wrap_report route = CGAL::make_skeletonizable_mesh(points, faces, mesh, maps, input, options);
    if(route.route == CGAL::Input_route::WRAPPED)
      std::cout << input << ": wrapped (" << route.reason << "): alpha " << route.alpha << ", "
                << route.vertices << " vertices in " << route.seconds << " s\n";
    else
      std::cout << input << ": " << (route.route == CGAL::Input_route::HOLES_FILLED ? "holes filled" : "closed")
                << ", " << mesh.number_of_vertices() << " vertices\n";

    Skeleton skeleton;
    CGAL::extract_mesh_contraction_skeleton(mesh, skeleton);

    // Each file vertex to exactly one node.
    const std::vector<std::size_t> node_of = CGAL::nodes_of_input_vertices(skeleton, maps, points);
    std::vector<std::size_t> count(boost::num_vertices(skeleton), 0);
    for(std::size_t node : node_of)
      ++count[node];
    for(std::size_t k = 0; k < count.size(); ++k)
      std::cout << "node " << k << " at " << skeleton[k].point << ": " << count[k] << " input vertices\n";
  }
  catch(const CGAL::Mesh_contraction_skeletonization_error& e)
  {
    std::cerr << e.what() << "\n";
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
