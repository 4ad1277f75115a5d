# The consumer_project test: a small user project builds against the package both ways.
#   cmake -DMCS_SOURCE_DIR=<package> -DWORK_DIR=<scratch folder> [-DCXX_COMPILER=...] [-DGENERATOR=...]
#         -P consumer_project_test.cmake
# (a) `cmake --install` of the package (library only) into WORK_DIR/prefix, then installed/ does
#     find_package(Mesh_contraction_skeletonization) and runs its program;
# (b) parent/ add_subdirectory()s the package beside its own `doc` target and tests; the build must
#     create none of our programs and unpack no data set, and the parent's ctest runs only its test.
# Each way compiles one translation unit (about two minutes).

foreach(var MCS_SOURCE_DIR WORK_DIR)
  if(NOT ${var})
    message(FATAL_ERROR "consumer_project_test.cmake: pass -D${var}=...")
  endif()
endforeach()
set(HERE "${CMAKE_CURRENT_LIST_DIR}")
set(CONFIGURE_ARGS)
if(CXX_COMPILER)
  list(APPEND CONFIGURE_ARGS "-DCMAKE_CXX_COMPILER=${CXX_COMPILER}")
endif()
if(GENERATOR)
  list(APPEND CONFIGURE_ARGS -G "${GENERATOR}")
endif()

# run(<what> <command...>): runs the command, fails the test with its output if it fails.
function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "consumer_project: ${what} failed (${status}):\n${out}")
  endif()
  message(STATUS "consumer_project: ${what}: ok")
  set(RUN_OUTPUT "${out}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")

# === (a) find_package after cmake --install
set(PREFIX "${WORK_DIR}/prefix")
run("configure the package (library only)"
    ${CMAKE_COMMAND} -S "${MCS_SOURCE_DIR}" -B "${WORK_DIR}/package" ${CONFIGURE_ARGS}
    -DMCS_BUILD_TESTS=OFF -DMCS_BUILD_EXAMPLES=OFF -DMCS_BUILD_TOOLS=OFF -DMCS_BUILD_BENCHMARKS=OFF
    -DMCS_BUILD_DOC=OFF -DMCS_BUILD_PYTHON=OFF "-DCMAKE_INSTALL_PREFIX=${PREFIX}")
run("install the package" ${CMAKE_COMMAND} --install "${WORK_DIR}/package")
foreach(file include/CGAL/Mesh_contraction_skeletonization.h)
  if(NOT EXISTS "${PREFIX}/${file}")
    message(FATAL_ERROR "consumer_project: ${PREFIX}/${file} was not installed")
  endif()
endforeach()
file(GLOB_RECURSE config "${PREFIX}/*/Mesh_contraction_skeletonizationConfig.cmake")
if(NOT config)
  message(FATAL_ERROR "consumer_project: no Mesh_contraction_skeletonizationConfig.cmake under ${PREFIX}")
endif()
run("configure the installed consumer"
    ${CMAKE_COMMAND} -S "${HERE}/installed" -B "${WORK_DIR}/installed" ${CONFIGURE_ARGS}
    "-DCMAKE_PREFIX_PATH=${PREFIX}")
run("build the installed consumer" ${CMAKE_COMMAND} --build "${WORK_DIR}/installed")
file(GLOB_RECURSE program LIST_DIRECTORIES false "${WORK_DIR}/installed/consumer")
if(NOT program)
  message(FATAL_ERROR "consumer_project: the installed consumer's program was not built")
endif()
list(GET program 0 program)
run("run the installed consumer" "${program}")
message(STATUS "${RUN_OUTPUT}")

# === (b) add_subdirectory in a parent with its own doc target and tests
set(PARENT "${WORK_DIR}/parent")
run("configure the parent project"
    ${CMAKE_COMMAND} -S "${HERE}/parent" -B "${PARENT}" ${CONFIGURE_ARGS} "-DMCS_SOURCE_DIR=${MCS_SOURCE_DIR}")
# the package must leave the parent's build type alone (the parent set none)
file(STRINGS "${PARENT}/CMakeCache.txt" build_type REGEX "^CMAKE_BUILD_TYPE:")
if(build_type MATCHES "Release")
  message(FATAL_ERROR "consumer_project: the package set the parent's build type (${build_type})")
endif()
run("build the parent project (ALL)" ${CMAKE_COMMAND} --build "${PARENT}")
run("build the parent's doc target" ${CMAKE_COMMAND} --build "${PARENT}" --target doc)
if(NOT RUN_OUTPUT MATCHES "the parent's own doc target")
  message(FATAL_ERROR "consumer_project: the parent's doc target did not run:\n${RUN_OUTPUT}")
endif()

# None of our programs may have been built, and CGAL's data set must not have been unpacked.
set(ours skeletonize test_contraction test_skeleton test_input_routes fuzz_skeletonization
    fuzz_mesh_formats mcs_quality_evaluation mcs_scaling_benchmark simple_skeleton_example
    step_by_step_example polyhedron_example correspondence_example branch_thickness_example
    any_input_example)
foreach(name IN LISTS ours)
  file(GLOB_RECURSE found LIST_DIRECTORIES false "${PARENT}/${name}" "${PARENT}/${name}.exe")
  if(found)
    message(FATAL_ERROR "consumer_project: the parent's build made our ${found}")
  endif()
endforeach()
file(GLOB_RECURSE data LIST_DIRECTORIES false "${PARENT}/elephant.off")
if(data OR EXISTS "${PARENT}/data" OR EXISTS "${PARENT}/mcs/data")
  message(FATAL_ERROR "consumer_project: CGAL's data set was unpacked into the parent's build")
endif()
if(EXISTS "${PARENT}/mcs/doc/html" OR EXISTS "${PARENT}/doc/html")
  message(FATAL_ERROR "consumer_project: our documentation was built in the parent's build")
endif()

# The parent's ctest knows its own test only, and it passes.
run("list the parent's tests" ${CMAKE_CTEST_COMMAND} -N --test-dir "${PARENT}")
if(NOT RUN_OUTPUT MATCHES "Total Tests: 1\n")
  message(FATAL_ERROR "consumer_project: the parent has tests other than its own:\n${RUN_OUTPUT}")
endif()
run("run the parent's test" ${CMAKE_CTEST_COMMAND} --output-on-failure --test-dir "${PARENT}")
message(STATUS "consumer_project: both ways passed")
