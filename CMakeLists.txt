cmake_minimum_required(VERSION 3.16)
project(Mesh_contraction_skeletonization VERSION 0.1.0 LANGUAGES CXX)

# Header-only CGAL package: curve skeletons by mesh contraction (Au et al., SIGGRAPH 2008).
# Users can add_subdirectory() this folder or find_package(Mesh_contraction_skeletonization) after
# `cmake --install`; both give the interface target CGAL::Mesh_contraction_skeletonization.
#
# As a subproject (add_subdirectory), only that target is defined by default: the tests, examples,
# benchmarks, the tool, the docs and CGAL's data set are off, the build type is the parent's, and
# every other target is named mcs_... so that it cannot clash with the parent's.

# PROJECT_IS_TOP_LEVEL needs CMake 3.21; this test gives the same answer on older ones.
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(MCS_TOP_LEVEL ON)
else()
  set(MCS_TOP_LEVEL OFF)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(MCS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(MCS_BUILD_TESTS "Build the tests" ${MCS_TOP_LEVEL})
option(MCS_BUILD_EXAMPLES "Build the examples" ${MCS_TOP_LEVEL})
option(MCS_BUILD_TOOLS "Build the command-line tool" ${MCS_TOP_LEVEL})
option(MCS_BUILD_BENCHMARKS "Build the benchmarks" ${MCS_TOP_LEVEL})
option(MCS_BUILD_PYTHON "Build the Python module (pybind11)" ${MCS_TOP_LEVEL})
option(MCS_BUILD_DOC "Add the 'mcs_doc' target (Doxygen, warnings are errors)" ${MCS_TOP_LEVEL})
option(MCS_SANITIZE "Build our targets with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

find_package(CGAL REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost REQUIRED)
# the refinement's search tree is built on a second thread while the contraction runs
find_package(Threads REQUIRED)

# The real target has a prefixed name; users see the alias, and the export names it the same way.
add_library(mcs_mesh_contraction_skeletonization INTERFACE)
add_library(CGAL::Mesh_contraction_skeletonization ALIAS mcs_mesh_contraction_skeletonization)
set_target_properties(mcs_mesh_contraction_skeletonization PROPERTIES EXPORT_NAME Mesh_contraction_skeletonization)
target_include_directories(mcs_mesh_contraction_skeletonization INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(mcs_mesh_contraction_skeletonization INTERFACE CGAL::CGAL Eigen3::Eigen Threads::Threads)
target_compile_features(mcs_mesh_contraction_skeletonization INTERFACE cxx_std_17)

# What the tool, the tests, the fuzz targets and the benchmarks share but the library does not ship
# (the mesh reader, the allocator switch). Not installed.
add_library(mcs_tool_support INTERFACE)
target_include_directories(mcs_tool_support INTERFACE ${PROJECT_SOURCE_DIR}/tools/include)
target_link_libraries(mcs_tool_support INTERFACE CGAL::Mesh_contraction_skeletonization)

# Directory options: they reach the targets of this folder and its subfolders only, never the
# parent's (nor the interface target, so a parent linking it is not instrumented).
if(MCS_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

# Everything we build lands in bin/ of our build folder (build/bin at top level).
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

include(GNUInstallDirs)

# CGAL's data set (Debian package libcgal-demo) is unpacked into the build folder, never into git,
# and only for the tests and the benchmarks (the tool and the examples only name its elephant as
# their default input).
set(MCS_CGAL_DATA_ARCHIVE "/usr/share/doc/libcgal-dev/data.tar.gz" CACHE FILEPATH "CGAL's data.tar.gz")
set(MCS_DATA_DIR "${PROJECT_BINARY_DIR}/data" CACHE PATH "Where CGAL's data set is unpacked")
if(MCS_BUILD_TESTS OR MCS_BUILD_BENCHMARKS)
  if(EXISTS "${MCS_CGAL_DATA_ARCHIVE}" AND NOT EXISTS "${MCS_DATA_DIR}/meshes/elephant.off")
    file(MAKE_DIRECTORY "${PROJECT_BINARY_DIR}")
    execute_process(COMMAND ${CMAKE_COMMAND} -E tar xzf "${MCS_CGAL_DATA_ARCHIVE}"
                    WORKING_DIRECTORY "${PROJECT_BINARY_DIR}" RESULT_VARIABLE MCS_UNTAR)
    if(NOT MCS_UNTAR EQUAL 0)
      message(WARNING "could not unpack ${MCS_CGAL_DATA_ARCHIVE}")
    endif()
  endif()
  if(NOT EXISTS "${MCS_DATA_DIR}/meshes/elephant.off")
    message(WARNING "CGAL's data set is missing (install libcgal-demo): tests on real meshes will fail")
  endif()
endif()
set(MCS_MESH_DIR "${MCS_DATA_DIR}/meshes")

if(MCS_BUILD_TESTS)
  enable_testing()
  # The Khronos glTF validator (npm package gltf-validator, installed outside git by
  # scripts/install_dependencies.sh, or `npm install --prefix build/node gltf-validator`), for the
  # tests of the exports and of the tool's --gltf.
  find_program(MCS_NODE node)
  find_program(MCS_NPM npm)
  set(MCS_NPM_GLOBAL_ROOT "")
  if(MCS_NPM)
    execute_process(COMMAND ${MCS_NPM} root -g OUTPUT_VARIABLE MCS_NPM_GLOBAL_ROOT OUTPUT_STRIP_TRAILING_WHITESPACE
                    ERROR_QUIET TIMEOUT 30)
  endif()
  find_path(MCS_GLTF_VALIDATOR_DIR package.json
            PATHS "${PROJECT_BINARY_DIR}/node/node_modules/gltf-validator"
                  "${PROJECT_SOURCE_DIR}/build/node/node_modules/gltf-validator"
                  "${MCS_NPM_GLOBAL_ROOT}/gltf-validator"
                  /usr/lib/node_modules/gltf-validator /usr/local/lib/node_modules/gltf-validator
            NO_DEFAULT_PATH
            DOC "Folder of the npm package gltf-validator (the Khronos glTF validator)")
endif()
if(MCS_BUILD_TOOLS)
  add_subdirectory(tools)
endif()
if(MCS_BUILD_PYTHON)
  add_subdirectory(python)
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

# Installation and package configuration for find_package(); the tool installs itself into bin/
# (tools/CMakeLists.txt).
include(CMakePackageConfigHelpers)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS mcs_mesh_contraction_skeletonization EXPORT Mesh_contraction_skeletonizationTargets)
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
