# The command-line tool `skeletonize` (one translation unit) and its tests.

# The target is mcs_skeletonize (prefixed, as all our targets); the program is still `skeletonize`.
add_executable(mcs_skeletonize skeletonize.cpp)
set_target_properties(mcs_skeletonize PROPERTIES OUTPUT_NAME skeletonize)
target_link_libraries(mcs_skeletonize PRIVATE mcs_tool_support)
# With no INPUT the tool runs on CGAL's elephant, unpacked into the build folder at configure time
# when the tests or the benchmarks are built.
target_compile_definitions(mcs_skeletonize PRIVATE MCS_DEFAULT_MESH="${MCS_MESH_DIR}/elephant.off"
                                                   MCS_VERSION="${PROJECT_VERSION}")
install(TARGETS mcs_skeletonize RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

if(MCS_BUILD_TESTS)
  find_program(MCS_BASH bash REQUIRED)
  find_program(MCS_PYTHON3 python3)
  if(NOT MCS_PYTHON3)
    message(WARNING "python3 not found: the tool's tests are not registered")
  else()
    # Each case generates its input files in its own folder under the build tree at test time.
    set(MCS_TOOL_TEST_CASES
      help usage_errors missing_empty_garbage unknown_extension non_finite output_is_input progress
      tetrahedron cube_quads octahedron hole wrap duplicates unreferenced non_manifold orientation
      zero_area no_repair skip_refinement uniform_proxy full_resolution_contraction node_spacing not_converged scale components round_sphere default_mesh cad_part_tunnels
      structure gltf atomic_outputs fuzz_regressions batch)
    foreach(case IN LISTS MCS_TOOL_TEST_CASES)
      add_test(NAME tool_${case}
               COMMAND ${MCS_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/tests/tool_tests.sh ${case}
                       $<TARGET_FILE:mcs_skeletonize> ${CMAKE_CURRENT_BINARY_DIR}/test_work/${case}
                       ${MCS_PYTHON3} ${MCS_MESH_DIR})
      set_tests_properties(tool_${case} PROPERTIES TIMEOUT 300 LABELS tool)
    endforeach()
    # the glTF case runs the Khronos validator (found by the top-level CMakeLists.txt); 77: skipped
    set_tests_properties(tool_gltf PROPERTIES SKIP_RETURN_CODE 77
                         ENVIRONMENT "MCS_NODE=${MCS_NODE};GLTF_VALIDATOR_DIR=${MCS_GLTF_VALIDATOR_DIR}")
    # `ctest -L quick`: the options, a small and a repaired input, the default mesh and the outputs
    # (the wrap is in test_input_routes's quick suites).
    foreach(case help usage_errors tetrahedron hole default_mesh structure atomic_outputs)
      set_tests_properties(tool_${case} PROPERTIES LABELS "tool;quick")
    endforeach()
  endif()
endif()
