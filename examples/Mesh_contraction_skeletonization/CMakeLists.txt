# The package's examples. Each one is a single .cpp that takes the mesh as argv[1] and defaults to
# CGAL's elephant (MCS_DEFAULT_MESH); the tests run each one on ${MCS_MESH_DIR}/elephant.off.

set(MCS_EXAMPLES
  simple_skeleton_example        # extract_mesh_contraction_skeleton() on a Surface_mesh, polylines out
  step_by_step_example           # contraction, surgery, refinement one at a time, with a visitor
  polyhedron_example             # the same on a Polyhedron_3
  correspondence_example         # input vertex -> skeleton node, as CSV
  branch_thickness_example       # local thickness per branch (segmentation, Section 8.1)
  skeleton_structure_example     # branches, pruning, root, bone skeleton (Sections 7, 8.2)
  any_input_example)             # open meshes, shells, soups, point clouds: make_skeletonizable_mesh()

set(MCS_EXAMPLE_MESH "${MCS_MESH_DIR}/elephant.off")

# Target mcs_<example>, program <example>.
foreach(example IN LISTS MCS_EXAMPLES)
  add_executable(mcs_${example} ${example}.cpp)
  set_target_properties(mcs_${example} PROPERTIES OUTPUT_NAME ${example})
  target_link_libraries(mcs_${example} PRIVATE CGAL::Mesh_contraction_skeletonization)
  target_compile_definitions(mcs_${example} PRIVATE MCS_DEFAULT_MESH="${MCS_EXAMPLE_MESH}")
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(mcs_${example} PRIVATE -Wall -Wextra)
  endif()
endforeach()

if(NOT MCS_BUILD_TESTS)
  return()
endif()

# Outputs that the examples write go to the build folder, never next to the sources.
set(MCS_EXAMPLE_OUTPUT "${CMAKE_CURRENT_BINARY_DIR}")
add_test(NAME example_simple_skeleton
         COMMAND mcs_simple_skeleton_example "${MCS_EXAMPLE_MESH}" "${MCS_EXAMPLE_OUTPUT}/elephant_polylines.txt")
add_test(NAME example_step_by_step COMMAND mcs_step_by_step_example "${MCS_EXAMPLE_MESH}")
add_test(NAME example_polyhedron COMMAND mcs_polyhedron_example "${MCS_EXAMPLE_MESH}")
add_test(NAME example_correspondence
         COMMAND mcs_correspondence_example "${MCS_EXAMPLE_MESH}" "${MCS_EXAMPLE_OUTPUT}/elephant_correspondence.csv")
add_test(NAME example_branch_thickness COMMAND mcs_branch_thickness_example "${MCS_EXAMPLE_MESH}")
add_test(NAME example_skeleton_structure COMMAND mcs_skeleton_structure_example "${MCS_EXAMPLE_MESH}")
add_test(NAME example_any_input_open COMMAND mcs_any_input_example "${MCS_MESH_DIR}/elephant-with-holes.off")
add_test(NAME example_any_input_cloud COMMAND mcs_any_input_example "${MCS_DATA_DIR}/points_3/kitten.xyz")
set_tests_properties(example_any_input_open PROPERTIES PASS_REGULAR_EXPRESSION "holes filled")
set_tests_properties(example_any_input_cloud PROPERTIES PASS_REGULAR_EXPRESSION "wrapped \\(a point set\\)")

# The step-by-step example must report a converged contraction (the iteration limit is not an error
# for the library, but on the elephant it would mean a regression).
set_tests_properties(example_step_by_step PROPERTIES FAIL_REGULAR_EXPRESSION "NOT converged")
# The structure example prints "NO" where the mapping or the cycles would be broken.
set_tests_properties(example_skeleton_structure PROPERTIES FAIL_REGULAR_EXPRESSION ": NO")

# All examples are in `ctest -L quick` (a fraction of a second each).
set_tests_properties(example_simple_skeleton example_step_by_step example_polyhedron
  example_correspondence example_branch_thickness example_skeleton_structure example_any_input_open example_any_input_cloud
  PROPERTIES LABELS quick)
