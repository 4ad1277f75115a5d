# Benchmarks: quality against CGAL's Mean_curvature_flow_skeletonization (issue 4) and the scaling
# series (issue 5). They are run by run_benchmarks.sh, which writes RESULTS.md; CTest only runs a
# smoke test of the quality program (no timings are checked anywhere).

# CGAL's MCF needs CGAL_EIGEN3_ENABLED, which CGAL::Eigen3_support defines.
include(CGAL_Eigen3_support)
if(NOT TARGET CGAL::Eigen3_support)
  message(WARNING "CGAL::Eigen3_support is missing: the benchmarks are not built")
  return()
endif()

add_executable(mcs_quality_evaluation quality_evaluation.cpp)
target_link_libraries(mcs_quality_evaluation PRIVATE CGAL::Mesh_contraction_skeletonization CGAL::Eigen3_support)

add_executable(mcs_scaling_benchmark scaling_benchmark.cpp)
target_link_libraries(mcs_scaling_benchmark PRIVATE CGAL::Mesh_contraction_skeletonization CGAL::Eigen3_support)
target_include_directories(mcs_scaling_benchmark PRIVATE ${PROJECT_SOURCE_DIR}/tools/include)

# Keeps the quality program working: it must run on the elephant, exit 0 and print its tables.
if(MCS_BUILD_TESTS)
  add_test(NAME benchmark_quality_evaluation_smoke
           COMMAND ${CMAKE_COMMAND}
                   -DPROGRAM=$<TARGET_FILE:mcs_quality_evaluation>
                   -DMESH=${MCS_MESH_DIR}/elephant.off
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/quality_smoke_test.cmake)
  # Keeps the scaling curve's script working on the report it is drawn from (it fails when it finds
  # no row with numbers).
  find_program(MCS_PYTHON3 python3)
  if(MCS_PYTHON3)
    add_test(NAME benchmark_plot_scaling
             COMMAND ${MCS_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/plot_scaling.py
                     ${CMAKE_CURRENT_SOURCE_DIR}/RESULTS.md ${CMAKE_CURRENT_BINARY_DIR}/scaling_test.svg)
  endif()
endif()
