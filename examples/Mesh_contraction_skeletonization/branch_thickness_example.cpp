// Local thickness along the skeleton's branches: the first steps of the segmentation of the paper's
// Section 8.1. A branch is a chain of regular nodes (two neighbours) between two non-regular nodes
// (junctions or terminals), or a closed chain of regular nodes. The branches are ordered by their
// approximate volume sum r_i^3 over their nodes (junctions excluded, they are shared), and in each
// branch the regular node s with the smallest 1D Laplacian of the thickness, 2 r_s - r_t1 - r_t2, is
// where the paper would cut: the most concave place along the branch.
//
// Usage: branch_thickness_example [mesh.off]

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Mesh_contraction_skeletonization.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <boost/graph/adjacency_list.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <iostream>
#include <set>
#include <string>
#include <utility>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef CGAL::Surface_mesh<Kernel::Point_3> Mesh;
typedef CGAL::Mesh_contraction_skeletonization<Mesh>::Skeleton Skeleton;
typedef boost::graph_traits<Skeleton>::vertex_descriptor Node;

struct Branch
{
  std::vector<Node> nodes; // in order along the branch, both ends included
  double length = 0.;
  double volume = 0.;      // sum of r^3 over the branch's regular and terminal nodes
  std::size_t vertices = 0; // input vertices of those nodes: the surface part the branch stands for
};

// Follows the branch that leaves `start` through its neighbour `next`, marking the edges it uses.
Branch walk(const Skeleton& s, Node start, Node next, std::set<std::pair<Node, Node> >& used)
{
  Branch branch;
  branch.nodes.push_back(start);
  Node previous = start, current = next;
  for(;;)
  {
    used.insert(std::minmax(previous, current));
    branch.length += std::sqrt(CGAL::to_double(CGAL::squared_distance(s[previous].point, s[current].point)));
    branch.nodes.push_back(current);
    if(boost::degree(current, s) != 2 || current == start)
      break;
    for(const Node n : CGAL::make_range(boost::adjacent_vertices(current, s)))
      if(n != previous)
      {
        previous = current;
        current = n;
        break;
      }
  }
  const bool closed = branch.nodes.front() == branch.nodes.back();
  for(std::size_t i = 0; i + (closed ? 1 : 0) < branch.nodes.size(); ++i)
  {
    const Node n = branch.nodes[i];
    if(boost::degree(n, s) <= 2)
    {
      branch.volume += std::pow(s[n].radius, 3);
      branch.vertices += s[n].vertices.size();
    }
  }
  return branch;
}

int main(int argc, char* argv[])
{
  const std::string input = argc > 1 ? argv[1] : MCS_DEFAULT_MESH;
  Mesh mesh;
  if(!CGAL::IO::read_polygon_mesh(input, mesh))
  {
    std::cerr << "cannot read a mesh from " << input << "\n";
    return EXIT_FAILURE;
  }
  Skeleton s;
  try
  {
    CGAL::extract_mesh_contraction_skeleton(mesh, s);
  }
  catch(const CGAL::Mesh_contraction_skeletonization_error& e)
  {
    std::cerr << input << ": " << e.what() << "\n";
    return EXIT_FAILURE;
  }

  // Branches start at junctions and terminals; what is left afterwards are closed chains.
  std::vector<Branch> branches;
  std::set<std::pair<Node, Node> > used;
  for(int pass = 0; pass < 2; ++pass)
    for(const Node u : CGAL::make_range(boost::vertices(s)))
      if((pass == 0) == (boost::degree(u, s) != 2))
        for(const Node w : CGAL::make_range(boost::adjacent_vertices(u, s)))
          if(!used.count(std::minmax(u, w)))
            branches.push_back(walk(s, u, w, used));

  std::sort(branches.begin(), branches.end(),
            [](const Branch& a, const Branch& b) { return a.volume > b.volume; });

  std::cout << input << ": " << boost::num_vertices(s) << " nodes, " << branches.size()
            << " branches, thickest first\n";
  for(std::size_t b = 0; b < branches.size(); ++b)
  {
    const Branch& branch = branches[b];
    std::cout << "branch " << b << ": " << branch.nodes.size() << " nodes, length " << branch.length
              << ", volume ~ " << branch.volume << ", " << branch.vertices << " input vertices";
    // cutting node of Section 8.1: the regular node with the smallest 2 r_s - r_t1 - r_t2
    double best = 0.;
    std::size_t cut = 0;
    for(std::size_t i = 1; i + 1 < branch.nodes.size(); ++i)
    {
      const double delta = 2. * s[branch.nodes[i]].radius - s[branch.nodes[i - 1]].radius
                         - s[branch.nodes[i + 1]].radius;
      if(cut == 0 || delta < best)
      {
        best = delta;
        cut = i;
      }
    }
    if(cut > 0)
      std::cout << ", cut at node " << branch.nodes[cut] << " (radius " << s[branch.nodes[cut]].radius
                << ", thickness Laplacian " << best << ")";
    std::cout << "\n";
  }
  return EXIT_SUCCESS;
}
