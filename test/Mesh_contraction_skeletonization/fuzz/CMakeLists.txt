# libFuzzer target over the reader, the repair and the whole pipeline (issue 6). Built only with
# -DMCS_FUZZ=ON and clang (libFuzzer is part of clang); tools/tests/run_fuzz.sh drives it.
option(MCS_FUZZ "Build the libFuzzer target (needs clang++)" OFF)
if(NOT MCS_FUZZ)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(WARNING "MCS_FUZZ needs clang++ (libFuzzer); the fuzzer is not built with ${CMAKE_CXX_COMPILER_ID}")
  return()
endif()

add_executable(fuzz_skeletonization fuzz_skeletonization.cpp)
target_link_libraries(fuzz_skeletonization PRIVATE CGAL::Mesh_contraction_skeletonization)
# -O1 keeps the build and the runs fast while the sanitizers stay precise.
target_compile_options(fuzz_skeletonization PRIVATE -g -O1 -fsanitize=fuzzer,address,undefined
                       -fno-sanitize-recover=all -fno-omit-frame-pointer)
target_link_options(fuzz_skeletonization PRIVATE -fsanitize=fuzzer,address,undefined)
