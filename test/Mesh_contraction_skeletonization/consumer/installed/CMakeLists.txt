# A consumer of the installed package: find_package() in a prefix, link the interface target.
cmake_minimum_required(VERSION 3.16)
project(mcs_consumer_installed LANGUAGES CXX)

find_package(Mesh_contraction_skeletonization REQUIRED CONFIG)
add_executable(consumer ../consumer.cpp)
target_link_libraries(consumer PRIVATE CGAL::Mesh_contraction_skeletonization)
