# Unit tests of the package (Boost.Test, registered with CTest).
#
# Few executables on purpose: every translation unit that includes the package and CGAL takes about a
# minute to compile. Each executable is registered once per test suite, so that `ctest -j` spreads
# the suites over the cores and a failure names its suite.

find_package(Boost REQUIRED COMPONENTS unit_test_framework)

option(MCS_FUZZ "Build the fuzz targets in test/Mesh_contraction_skeletonization/fuzz" OFF)

# mcs_add_boost_test(<name> SOURCES <files...> SUITES <suites...> [QUICK <suites...>])
# Builds the target mcs_<name> (program <name>) from SOURCES against the package, the tool's support
# headers and Boost.Test (shared library), and adds one CTest test <name>.<suite> per suite (all of
# <name> if SUITES is empty). The QUICK suites also get the label `quick` (`ctest -L quick`).
function(mcs_add_boost_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;SUITES;QUICK" ${ARGN})
  add_executable(mcs_${name} ${ARG_SOURCES})
  set_target_properties(mcs_${name} PROPERTIES OUTPUT_NAME ${name})
  target_include_directories(mcs_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(mcs_${name} PRIVATE mcs_tool_support Boost::unit_test_framework)
  target_compile_definitions(mcs_${name} PRIVATE BOOST_TEST_DYN_LINK "MCS_MESH_DIR=\"${MCS_MESH_DIR}\"")
  if(ARG_SUITES)
    foreach(suite IN LISTS ARG_SUITES)
      add_test(NAME ${name}.${suite} COMMAND mcs_${name} --run_test=${suite} --report_level=short)
    endforeach()
    foreach(suite IN LISTS ARG_QUICK)
      set_tests_properties(${name}.${suite} PROPERTIES LABELS quick)
    endforeach()
  else()
    add_test(NAME ${name} COMMAND mcs_${name} --report_level=short)
  endif()
endfunction()

# Section 4: the Laplacian, convergence, invariance, resolution, degeneracies, mesh types, API.
mcs_add_boost_test(test_contraction
  SOURCES test_contraction.cpp
  SUITES laplacian convergence invariance resolution degenerate mesh_types api concepts
  QUICK laplacian convergence invariance resolution degenerate mesh_types api concepts)

# OpenMesh (Debian's libopenmesh-dev, installed by scripts/install_dependencies.sh): the mesh_types
# suite then also checks that an OpenMesh TriMesh gives the Surface_mesh result.
find_package(OpenMesh CONFIG QUIET)
if(TARGET OpenMeshCore)
  target_compile_definitions(mcs_test_contraction PRIVATE MCS_TEST_OPENMESH)
  target_link_libraries(mcs_test_contraction PRIVATE OpenMeshCore)
  message(STATUS "OpenMesh found: test_contraction checks OpenMesh meshes too")
else()
  message(STATUS "OpenMesh not found (apt-get install libopenmesh-dev): OpenMesh is not tested")
endif()

# CHOLMOD (Debian's libsuitesparse-dev, installed by scripts/install_dependencies.sh): the api suite
# then also runs the contraction with CHOLMOD's supernodal factorization plugged in through
# Eigen_normal_equation_solver_traits, as the user manual describes.
find_path(MCS_CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
find_library(MCS_CHOLMOD_LIBRARY cholmod)
if(MCS_CHOLMOD_INCLUDE_DIR AND MCS_CHOLMOD_LIBRARY)
  target_compile_definitions(mcs_test_contraction PRIVATE MCS_TEST_CHOLMOD)
  target_include_directories(mcs_test_contraction PRIVATE ${MCS_CHOLMOD_INCLUDE_DIR})
  target_link_libraries(mcs_test_contraction PRIVATE ${MCS_CHOLMOD_LIBRARY})
  message(STATUS "CHOLMOD found: test_contraction checks it as a solver model")
else()
  message(STATUS "CHOLMOD not found (apt-get install libsuitesparse-dev): CHOLMOD is not tested")
endif()

# Sections 5 and 6: the skeleton's topology, mapping, determinism, refinement and radii; Sections 7
# and 8.2: its branches, pruning, root and bone skeleton (suite structure).
mcs_add_boost_test(test_skeleton
  SOURCES test_skeleton.cpp
  SUITES real_meshes generated invariance refinement api structure
  QUICK real_meshes api structure)

# Any input: holes filled, the alpha wrap of broken meshes and shells, point sets.
mcs_add_boost_test(test_input_routes
  SOURCES test_input_routes.cpp
  SUITES corpus shapes point_sets
  QUICK shapes point_sets)

# The exports (SWC, BVH, skinning weights, glTF) on hand-made skeletons: a small translation unit
# without the pipeline. The gltf suite writes export_work/*.glb for the validator below.
mcs_add_boost_test(test_skeleton_export
  SOURCES test_skeleton_export.cpp
  SUITES swc bvh weights gltf
  QUICK swc bvh weights gltf)
set(MCS_EXPORT_TEST_DIR "${CMAKE_CURRENT_BINARY_DIR}/export_work")
target_compile_definitions(mcs_test_skeleton_export PRIVATE "MCS_EXPORT_TEST_DIR=\"${MCS_EXPORT_TEST_DIR}\"")
set_tests_properties(test_skeleton_export.gltf PROPERTIES FIXTURES_SETUP mcs_export_glb)

# The Khronos glTF validator (npm package gltf-validator, installed outside git by
# scripts/install_dependencies.sh, or `npm install --prefix build/node gltf-validator`) on those GLBs
# (a bent tube; a star whose vertices have 4 joints): no error and no warning. Skipped (exit 77),
# not passed, where node or the validator is missing.
# (MCS_NODE and MCS_GLTF_VALIDATOR_DIR are found by the top-level CMakeLists.txt.)
set(MCS_EXPORT_GLBS bent_tube star)
foreach(glb IN LISTS MCS_EXPORT_GLBS)
  if(MCS_NODE AND MCS_GLTF_VALIDATOR_DIR)
    add_test(NAME skeleton_export_gltf_validator.${glb}
             COMMAND ${MCS_NODE} ${PROJECT_SOURCE_DIR}/tools/tests/validate_gltf.mjs --validator ${MCS_GLTF_VALIDATOR_DIR}
                     ${MCS_EXPORT_TEST_DIR}/${glb}.glb)
  else()
    find_program(MCS_SH sh REQUIRED)
    add_test(NAME skeleton_export_gltf_validator.${glb}
             COMMAND ${MCS_SH} -c "echo 'SKIPPED: node or the Khronos glTF validator (npm gltf-validator) is not installed; run scripts/install_dependencies.sh and reconfigure'; exit 77")
  endif()
  set_tests_properties(skeleton_export_gltf_validator.${glb} PROPERTIES FIXTURES_REQUIRED mcs_export_glb SKIP_RETURN_CODE 77
                                                                        LABELS quick TIMEOUT 120)
endforeach()
if(MCS_NODE AND MCS_GLTF_VALIDATOR_DIR)
  message(STATUS "glTF validator: ${MCS_GLTF_VALIDATOR_DIR}")
else()
  message(STATUS "glTF validator not found (node: ${MCS_NODE}; run scripts/install_dependencies.sh): "
                 "skeleton_export_gltf_validator.* are skipped")
endif()

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/CMakeLists.txt AND MCS_FUZZ)
  add_subdirectory(fuzz)
endif()

# A small user project built against the package both ways: find_package() after `cmake --install`,
# and add_subdirectory() in a parent with its own `doc` target (consumer/consumer_project_test.cmake;
# two translation units, about four minutes).
add_test(NAME consumer_project
         COMMAND ${CMAKE_COMMAND} -DMCS_SOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer_work
                 -DCXX_COMPILER=${CMAKE_CXX_COMPILER} "-DGENERATOR=${CMAKE_GENERATOR}"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/consumer_project_test.cmake)
# The longest test: a high COST makes `ctest -j` start it first, beside the others.
set_tests_properties(consumer_project PROPERTIES TIMEOUT 1800 LABELS consumer COST 600)
