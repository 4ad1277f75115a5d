# The command-line tool `skeletonize` (one translation unit) and its tests.

add_executable(skeletonize skeletonize.cpp)
target_link_libraries(skeletonize PRIVATE CGAL::Mesh_contraction_skeletonization)
target_include_directories(skeletonize PRIVATE ${PROJECT_SOURCE_DIR}/tools/include)
# With no INPUT the tool runs on CGAL's elephant, unpacked into the build folder at configure time.
target_compile_definitions(skeletonize PRIVATE MCS_DEFAULT_MESH="${MCS_MESH_DIR}/elephant.off")

if(MCS_BUILD_TESTS)
  find_program(MCS_BASH bash REQUIRED)
  find_program(MCS_PYTHON3 python3)
  if(NOT MCS_PYTHON3)
    message(WARNING "python3 not found: the tool's tests are not registered")
  else()
    # Each case generates its input files in its own folder under the build tree at test time.
    set(MCS_TOOL_TEST_CASES
      help usage_errors missing_empty_garbage unknown_extension non_finite output_is_input
      tetrahedron cube_quads octahedron hole wrap duplicates unreferenced non_manifold orientation
      zero_area no_repair skip_refinement uniform_proxy full_resolution_contraction node_spacing not_converged scale components round_sphere default_mesh cad_part_tunnels
      atomic_outputs fuzz_regressions)
    foreach(case IN LISTS MCS_TOOL_TEST_CASES)
      add_test(NAME tool_${case}
               COMMAND ${MCS_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/tests/tool_tests.sh ${case}
                       $<TARGET_FILE:skeletonize> ${CMAKE_CURRENT_BINARY_DIR}/test_work/${case}
                       ${MCS_PYTHON3} ${MCS_MESH_DIR})
      set_tests_properties(tool_${case} PROPERTIES TIMEOUT 300 LABELS tool)
    endforeach()
  endif()
endif()
