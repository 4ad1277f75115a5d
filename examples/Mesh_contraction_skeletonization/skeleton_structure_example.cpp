// The skeleton's structure (paper, Sections 7, 8.1 and 8.2), from a skeleton to a rig:
//   1. its branches, with their length and their two volumes,
//   2. pruning by the volume hierarchy at the default level: terminal branches removed, smallest
//      volume first,
//   3. the root: the node whose region sweeps the largest volume along the contraction paths,
//   4. the bone skeleton: a tree of joints from the root, down-sampled by the bend angle,
//   5. the bone of every input vertex.
//
// Usage: skeleton_structure_example [mesh.off]

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Mesh_contraction_skeletonization.h>
#include <CGAL/Mesh_contraction_skeletonization/skeleton_structure.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <boost/graph/adjacency_list.hpp>

#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef CGAL::Surface_mesh<Kernel::Point_3> Mesh;
typedef CGAL::Mesh_contraction_skeletonization<Mesh> Skeletonization;
typedef Skeletonization::Skeleton Skeleton;

// Number of input vertices over all nodes: equal to the mesh's vertex count when every vertex is in
// exactly one node (a vertex in two nodes or in none would change it).
std::size_t mapped_vertices(const Skeleton& skeleton)
{
  std::size_t count = 0;
  for(std::size_t k = 0; k < boost::num_vertices(skeleton); ++k)
    count += skeleton[k].vertices.size();
  return count;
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
  std::cout.precision(3);
  try
  {
    // The class rather than the free function: the root needs the contraction paths.
    Skeletonization skeletonization(mesh);
    Skeleton skeleton;
    skeletonization(skeleton);
    const std::size_t cycles = CGAL::number_of_independent_cycles(skeleton);
    std::cout << input << ": " << num_vertices(mesh) << " vertices; skeleton of " << boost::num_vertices(skeleton)
              << " nodes, " << boost::num_edges(skeleton) << " edges, " << cycles << " independent cycles\n";

    // === 1. Branches (a branch between two junctions owns no node: its volumes are 0). `volume` (sum of r^3, Section 8.1) orders the pruning; `path_volume` (the
    // contraction paths of Section 8.2, given the vertex volumes) is the one the root uses.
    const auto volumes = CGAL::contraction_path_volumes(mesh, skeletonization);
    double total_volume = 0., total_path_volume = 0.;
    for(std::size_t k = 0; k < boost::num_vertices(skeleton); ++k)
      total_volume += std::pow(skeleton[k].radius, 3);
    for(const auto& v : volumes)
      total_path_volume += v.second;
    const std::vector<CGAL::Skeleton_branch> branches = CGAL::skeleton_branches(skeleton, volumes);
    std::cout << branches.size() << " branches (volumes in % of the totals, sum r^3 = " << total_volume
              << ", sum of the path volumes = " << total_path_volume << "):\n";
    for(std::size_t b = 0; b < branches.size(); ++b)
    {
      const CGAL::Skeleton_branch& branch = branches[b];
      std::cout << "  branch " << b << ": node " << branch.nodes.front() << " to " << branch.nodes.back() << ", "
                << branch.nodes.size() << " nodes, length " << branch.length << ", volume "
                << 100. * branch.volume / total_volume << "%, path volume "
                << 100. * branch.path_volume / total_path_volume << "%, " << branch.vertex_count << " vertices"
                << (branch.is_cycle ? ", a cycle" : "") << "\n";
    }

    // === 2. Pruning at the default level (terminal branches below a fraction of the total volume
    // go, smallest first; their vertices go to the junction they hang from). A branch on a cycle is
    // never removed. Set `volume_fraction` or `max_branches` for another level.
    const CGAL::Skeleton_pruning_level level = CGAL::default_skeleton_pruning_level();
    const CGAL::Skeleton_pruning_result pruning = CGAL::prune_skeleton(skeleton, level);
    std::cout << "pruning at " << 100. * level.volume_fraction << "% of the volume: " << pruning.removed.size()
              << " terminal branches removed, smallest first:";
    for(const CGAL::Skeleton_removed_branch& removed : pruning.removed)
      std::cout << " " << 100. * removed.volume / pruning.total_volume << "%";
    std::cout << "\n  left: " << boost::num_vertices(skeleton) << " nodes, " << CGAL::skeleton_branches(skeleton).size()
              << " branches, " << CGAL::number_of_independent_cycles(skeleton) << " independent cycles\n";
    std::cout << "  every input vertex in exactly one node: "
              << (mapped_vertices(skeleton) == num_vertices(mesh) ? "yes" : "NO") << "\n";
    std::cout << "  cycles kept: " << (CGAL::number_of_independent_cycles(skeleton) == cycles ? "yes" : "NO") << "\n";

    // === 3. The root: the node whose region has the largest path volume (the pruned skeleton's
    // junctions now hold their removed branches' vertices).
    const std::size_t root = CGAL::skeleton_root(skeleton, volumes);
    double root_volume = 0.;
    for(const auto v : skeleton[root].vertices)
      root_volume += volumes.at(v);
    std::cout << "root: node " << root << " at (" << skeleton[root].point << "), degree "
              << boost::degree(root, skeleton) << ", " << 100. * root_volume / total_path_volume
              << "% of the path volume\n";

    // === 4. The bone skeleton: nodes with two neighbours that bend less than 20 degrees go; the
    // cycles are cut where the breadth-first search from the root closes them.
    const auto bones = CGAL::bone_skeleton(skeleton, root, 20.);
    std::cout << "bone skeleton: " << bones.joints.size() << " joints, " << bones.joints.size() - 1
              << " bones, root joint " << bones.root << " (node " << bones.joints[bones.root].node << ")\n"
              << "  joint(node)<-parent, bone length:";
    for(std::size_t j = 0; j < bones.joints.size(); ++j)
    {
      const auto& joint = bones.joints[j];
      if(joint.parent < 0)
        continue; // the root: no bone ends at it
      std::cout << (j % 6 == 1 ? "\n   " : "") << " " << j << "(" << joint.node << ")<-" << joint.parent << " "
                << std::sqrt(CGAL::squared_distance(joint.position, bones.joints[std::size_t(joint.parent)].position));
    }
    std::cout << "\n";

    // === 5. The bone of every input vertex (the joint at the bone's lower end).
    const auto bone_of = CGAL::bone_of_each_vertex(skeleton, bones);
    std::vector<std::size_t> per_bone(bones.joints.size(), 0);
    for(const auto& entry : bone_of)
      ++per_bone[entry.second];
    std::size_t largest = 0;
    for(std::size_t j = 1; j < per_bone.size(); ++j)
      if(per_bone[j] > per_bone[largest])
        largest = j;
    std::cout << "bone of each vertex: " << bone_of.size() << " of " << num_vertices(mesh)
              << " vertices mapped; the most on joint " << largest << " (" << per_bone[largest] << ")\n";
    std::cout << "  every input vertex on one bone: " << (bone_of.size() == num_vertices(mesh) ? "yes" : "NO") << "\n";
  }
  catch(const CGAL::Mesh_contraction_skeletonization_error& e)
  {
    std::cerr << input << ": " << e.what() << "\n";
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
