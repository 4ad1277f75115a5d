# libFuzzer targets over the readers, the repair and the whole pipeline (issue 6). Built only with
# -DMCS_FUZZ=ON and clang (libFuzzer is part of clang); tools/tests/run_fuzz.sh drives it.
option(MCS_FUZZ "Build the libFuzzer targets (need clang++)" OFF)
if(NOT MCS_FUZZ)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(WARNING "MCS_FUZZ needs clang++ (libFuzzer); the fuzzer is not built with ${CMAKE_CXX_COMPILER_ID}")
  return()
endif()

# fuzz_skeletonization: OFF input; fuzz_mesh_formats: OBJ, PLY and STL input (first byte picks).
foreach(target fuzz_skeletonization fuzz_mesh_formats)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE CGAL::Mesh_contraction_skeletonization)
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/tools/include)
  # -O1 keeps the build and the runs fast while the sanitizers stay precise.
  target_compile_options(${target} PRIVATE -g -O1 -fsanitize=fuzzer,address,undefined
                         -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
