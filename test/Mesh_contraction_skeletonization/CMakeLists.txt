# Unit tests of the package (Boost.Test, registered with CTest).
#
# Few executables on purpose: every translation unit that includes the package and CGAL takes about a
# minute to compile. Each executable is registered once per test suite, so that `ctest -j` spreads
# the suites over the cores and a failure names its suite.

find_package(Boost REQUIRED COMPONENTS unit_test_framework)

option(MCS_FUZZ "Build the fuzz targets in test/Mesh_contraction_skeletonization/fuzz" OFF)

# mcs_add_boost_test(<name> SOURCES <files...> SUITES <suites...>)
# Builds <name> from SOURCES against the package and Boost.Test (shared library), and adds one CTest
# test <name>.<suite> per suite (all of <name> if SUITES is empty).
function(mcs_add_boost_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;SUITES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tools/include)
  target_link_libraries(${name} PRIVATE CGAL::Mesh_contraction_skeletonization Boost::unit_test_framework)
  target_compile_definitions(${name} PRIVATE BOOST_TEST_DYN_LINK "MCS_MESH_DIR=\"${MCS_MESH_DIR}\"")
  if(ARG_SUITES)
    foreach(suite IN LISTS ARG_SUITES)
      add_test(NAME ${name}.${suite} COMMAND ${name} --run_test=${suite} --report_level=short)
    endforeach()
  else()
    add_test(NAME ${name} COMMAND ${name} --report_level=short)
  endif()
endfunction()

# Section 4: the Laplacian, convergence, invariance, resolution, degeneracies, mesh types, API.
mcs_add_boost_test(test_contraction
  SOURCES test_contraction.cpp
  SUITES laplacian convergence invariance resolution degenerate mesh_types api)

# OpenMesh (Debian's libopenmesh-dev, installed by scripts/install_dependencies.sh): the mesh_types
# suite then also checks that an OpenMesh TriMesh gives the Surface_mesh result.
find_package(OpenMesh CONFIG QUIET)
if(TARGET OpenMeshCore)
  target_compile_definitions(test_contraction PRIVATE MCS_TEST_OPENMESH)
  target_link_libraries(test_contraction PRIVATE OpenMeshCore)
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
  target_compile_definitions(test_contraction PRIVATE MCS_TEST_CHOLMOD)
  target_include_directories(test_contraction PRIVATE ${MCS_CHOLMOD_INCLUDE_DIR})
  target_link_libraries(test_contraction PRIVATE ${MCS_CHOLMOD_LIBRARY})
  message(STATUS "CHOLMOD found: test_contraction checks it as a solver model")
else()
  message(STATUS "CHOLMOD not found (apt-get install libsuitesparse-dev): CHOLMOD is not tested")
endif()

# Sections 5 and 6: the skeleton's topology, mapping, determinism, refinement and radii.
mcs_add_boost_test(test_skeleton
  SOURCES test_skeleton.cpp
  SUITES real_meshes generated invariance refinement api)

# Any input: holes filled, the alpha wrap of broken meshes and shells, point sets.
mcs_add_boost_test(test_input_routes
  SOURCES test_input_routes.cpp
  SUITES corpus shapes point_sets)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/CMakeLists.txt AND MCS_FUZZ)
  add_subdirectory(fuzz)
endif()
