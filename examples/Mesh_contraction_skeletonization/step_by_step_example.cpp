// The three steps of the method one at a time, with what each one did:
//   1. geometry contraction (paper, Section 4), with a visitor reporting every iteration,
//   2. connectivity surgery (Section 5),
//   3. embedding refinement (Section 6), with a visitor naming each of its stages.
//
// Usage: step_by_step_example [mesh.off]

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Mesh_contraction_skeletonization.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <boost/graph/adjacency_list.hpp>

#include <cstddef>
#include <cstdlib>
#include <iostream>
#include <string>

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef CGAL::Surface_mesh<Kernel::Point_3> Mesh;
typedef CGAL::Mesh_contraction_skeletonization<Mesh> Skeletonization;
typedef Skeletonization::Skeleton Skeleton;

// A visitor hides the hooks it needs; the others stay the no-ops of the base.
struct Refinement_stage_printer : CGAL::Mesh_contraction_skeletonization_visitor
{
  void refinement_stage(std::size_t stage, std::size_t stages, const char* name)
  {
    std::cout << "  refinement stage " << stage << " of " << stages << ": " << name << "\n";
  }
};

int main(int argc, char* argv[])
{
  const std::string input = argc > 1 ? argv[1] : MCS_DEFAULT_MESH;
  Mesh mesh;
  if(!CGAL::IO::read_polygon_mesh(input, mesh))
  {
    std::cerr << "cannot read a mesh from " << input << "\n";
    return EXIT_FAILURE;
  }
  std::cout << input << ": " << num_vertices(mesh) << " vertices, " << num_faces(mesh) << " faces\n";

  try
  {
    // Every option is a member of one struct (and a named parameter of the free function of the same
    // name); these are the defaults. options.node_spacing = 2., for example, gives sparser nodes.
    Skeletonization::Options options;
    Skeletonization skeletonization(mesh, options); // checks the input: closed, manifold, triangles
    std::cout << "initial contraction weight W_L^0 = " << skeletonization.initial_contraction_weight()
              << " (contraction strength " << skeletonization.options().contraction_strength << ")\n";

    // === Step 1: contract until the volume ratio is below 1e-6 (or 30 iterations)
    skeletonization.contract_until_convergence([](std::size_t iteration, double volume_ratio) {
      std::cout << "  iteration " << iteration << ": volume ratio " << volume_ratio << "\n";
      return true; // returning false would stop the contraction here
    });
    std::cout << "contraction: " << skeletonization.iterations() << " iterations, "
              << (skeletonization.is_converged() ? "converged" : "NOT converged (iteration limit)") << "\n";

    // === Step 2: collapse the contracted mesh into a 1D graph
    Skeleton skeleton;
    skeletonization.connectivity_surgery(skeleton);
    std::cout << "surgery: " << skeletonization.edge_collapses().size() << " edge collapses, "
              << skeletonization.statistics().forced_collapses << " forced; skeleton of "
              << boost::num_vertices(skeleton) << " nodes and " << boost::num_edges(skeleton) << " edges\n";

    // === Step 3: move the nodes to the centres of their mesh regions
    Refinement_stage_printer printer;
    skeletonization.refine_embedding(skeleton, printer);
    const Skeletonization::Statistics& statistics = skeletonization.statistics();
    std::cout << "refinement: " << statistics.merged_terminal_nodes << " spurs merged, "
              << statistics.merged_branches << " terminal branches merged (nubs inside a junction's ball or flush with the surface, round ends), "
              << statistics.junction_merges << " junction merges, "
              << statistics.joined_chain_nodes << " regular nodes joined into their chain, "
              << statistics.nodes_moved_inside << " nodes moved back inside, "
              << statistics.medially_centred_nodes << " moved towards the medial axis, "
              << statistics.centred_terminal_nodes << " terminal nodes centred; nodes added: "
              << statistics.edge_splits << " by edge splits, "
              << statistics.region_slices << " by slicing long regions; "
              << boost::num_vertices(skeleton) << " nodes and " << boost::num_edges(skeleton) << " edges\n";

    // The skeleton-mesh mapping survives every step: each node lists its input vertices.
    std::size_t mapped = 0;
    for(const auto node : CGAL::make_range(boost::vertices(skeleton)))
      mapped += skeleton[node].vertices.size();
    std::cout << mapped << " input vertices mapped to skeleton nodes\n";
  }
  catch(const CGAL::Mesh_contraction_skeletonization_error& e)
  {
    std::cerr << input << ": " << e.what() << "\n";
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
