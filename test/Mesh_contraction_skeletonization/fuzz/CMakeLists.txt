# libFuzzer targets over the readers, the repair and the whole pipeline (issue 6). Added by the parent
# folder only with -DMCS_FUZZ=ON, built only with clang (libFuzzer is part of clang);
# tools/tests/run_fuzz.sh drives them.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(WARNING "MCS_FUZZ needs clang++ (libFuzzer); the fuzzer is not built with ${CMAKE_CXX_COMPILER_ID}")
  return()
endif()

# fuzz_skeletonization: OFF input; fuzz_mesh_formats: OBJ, PLY and STL input (first byte picks).
# Targets mcs_<name>, programs <name>.
foreach(fuzzer fuzz_skeletonization fuzz_mesh_formats)
  add_executable(mcs_${fuzzer} ${fuzzer}.cpp)
  set_target_properties(mcs_${fuzzer} PROPERTIES OUTPUT_NAME ${fuzzer})
  target_link_libraries(mcs_${fuzzer} PRIVATE mcs_tool_support)
  # -O1 keeps the build and the runs fast while the sanitizers stay precise.
  target_compile_options(mcs_${fuzzer} PRIVATE -g -O1 -fsanitize=fuzzer,address,undefined
                         -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(mcs_${fuzzer} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
