# A parent project that embeds the package with add_subdirectory(). It has its own `doc` target and
# its own tests, sets no build type, and must get none of the package's tests, examples, tool, docs
# or data.
cmake_minimum_required(VERSION 3.16)
project(mcs_consumer_parent LANGUAGES CXX)

if(NOT MCS_SOURCE_DIR)
  message(FATAL_ERROR "pass -DMCS_SOURCE_DIR=<the package's source folder>")
endif()

enable_testing()
add_custom_target(doc COMMAND ${CMAKE_COMMAND} -E echo "the parent's own doc target" VERBATIM)

add_subdirectory(${MCS_SOURCE_DIR} mcs)

add_executable(consumer ../consumer.cpp)
target_link_libraries(consumer PRIVATE CGAL::Mesh_contraction_skeletonization)
add_test(NAME parent_consumer COMMAND consumer)
