cmake_minimum_required(VERSION 3.16)
project(Mesh_contraction_skeletonization VERSION 0.1.0 LANGUAGES CXX)

# Header-only CGAL package: curve skeletons by mesh contraction (Au et al., SIGGRAPH 2008).
# Users can add_subdirectory() this folder or find_package(Mesh_contraction_skeletonization) after
# `cmake --install`; both give the interface target CGAL::Mesh_contraction_skeletonization.

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(MCS_BUILD_TESTS "Build the tests" ON)
option(MCS_BUILD_EXAMPLES "Build the examples" ON)
option(MCS_BUILD_TOOLS "Build the command-line tool" ON)
option(MCS_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(MCS_BUILD_DOC "Add the 'doc' target (Doxygen, warnings are errors)" ON)
option(MCS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

find_package(CGAL REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost REQUIRED)
# the refinement's search tree is built on a second thread while the contraction runs
find_package(Threads REQUIRED)

add_library(Mesh_contraction_skeletonization INTERFACE)
add_library(CGAL::Mesh_contraction_skeletonization ALIAS Mesh_contraction_skeletonization)
target_include_directories(Mesh_contraction_skeletonization INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(Mesh_contraction_skeletonization INTERFACE CGAL::CGAL Eigen3::Eigen Threads::Threads)
target_compile_features(Mesh_contraction_skeletonization INTERFACE cxx_std_17)

if(MCS_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

# Everything we build lands in build/bin.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# CGAL's data set (Debian package libcgal-demo) is unpacked into the build folder, never into git.
set(MCS_CGAL_DATA_ARCHIVE "/usr/share/doc/libcgal-dev/data.tar.gz" CACHE FILEPATH "CGAL's data.tar.gz")
set(MCS_DATA_DIR "${CMAKE_BINARY_DIR}/data" CACHE PATH "Where CGAL's data set is unpacked")
if(EXISTS "${MCS_CGAL_DATA_ARCHIVE}" AND NOT EXISTS "${MCS_DATA_DIR}/meshes/elephant.off")
  file(MAKE_DIRECTORY "${CMAKE_BINARY_DIR}")
  execute_process(COMMAND ${CMAKE_COMMAND} -E tar xzf "${MCS_CGAL_DATA_ARCHIVE}"
                  WORKING_DIRECTORY "${CMAKE_BINARY_DIR}" RESULT_VARIABLE MCS_UNTAR)
  if(NOT MCS_UNTAR EQUAL 0)
    message(WARNING "could not unpack ${MCS_CGAL_DATA_ARCHIVE}")
  endif()
endif()
if(NOT EXISTS "${MCS_DATA_DIR}/meshes/elephant.off")
  message(WARNING "CGAL's data set is missing (install libcgal-demo): tests on real meshes will fail")
endif()
set(MCS_MESH_DIR "${MCS_DATA_DIR}/meshes")

if(MCS_BUILD_TESTS)
  enable_testing()
endif()
if(MCS_BUILD_TOOLS)
  add_subdirectory(tools)
endif()
if(MCS_BUILD_EXAMPLES)
  add_subdirectory(examples/Mesh_contraction_skeletonization)
endif()
if(MCS_BUILD_TESTS)
  add_subdirectory(test/Mesh_contraction_skeletonization)
endif()
if(MCS_BUILD_BENCHMARKS)
  add_subdirectory(benchmark/Mesh_contraction_skeletonization)
endif()
if(MCS_BUILD_DOC)
  add_subdirectory(doc)
endif()

# Installation and package configuration for find_package().
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS Mesh_contraction_skeletonization EXPORT Mesh_contraction_skeletonizationTargets)
install(EXPORT Mesh_contraction_skeletonizationTargets NAMESPACE CGAL::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Mesh_contraction_skeletonization)
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/Mesh_contraction_skeletonizationConfig.cmake.in" [=[
@PACKAGE_INIT@
include(CMakeFindDependencyMacro)
find_dependency(CGAL)
find_dependency(Eigen3 3.3 NO_MODULE)
find_dependency(Threads)
include("${CMAKE_CURRENT_LIST_DIR}/Mesh_contraction_skeletonizationTargets.cmake")
]=])
configure_package_config_file("${CMAKE_CURRENT_BINARY_DIR}/Mesh_contraction_skeletonizationConfig.cmake.in"
  "${CMAKE_CURRENT_BINARY_DIR}/Mesh_contraction_skeletonizationConfig.cmake"
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Mesh_contraction_skeletonization)
write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/Mesh_contraction_skeletonizationConfigVersion.cmake"
  COMPATIBILITY SameMajorVersion)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/Mesh_contraction_skeletonizationConfig.cmake"
              "${CMAKE_CURRENT_BINARY_DIR}/Mesh_contraction_skeletonizationConfigVersion.cmake"
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Mesh_contraction_skeletonization)
