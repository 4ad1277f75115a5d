# ctest -P script: runs the quality evaluation on one mesh and checks that it exits 0 and prints the
# skeleton table with one row per method and the targets table. (PASS_REGULAR_EXPRESSION alone would
# ignore the exit status.)
execute_process(COMMAND "${PROGRAM}" --no-mcf-robustness "${MESH}"
                RESULT_VARIABLE status OUTPUT_VARIABLE output ERROR_VARIABLE errors)
message("${output}")
if(NOT status EQUAL 0)
  message(FATAL_ERROR "mcs_quality_evaluation exited with ${status}: ${errors}")
endif()
get_filename_component(name "${MESH}" NAME_WE)
foreach(pattern "\\| ${name} \\| [0-9]+ \\| [0-9]+ \\| ours \\| [0-9.]+ \\|"
                "\\| ${name} \\| [0-9]+ \\| [0-9]+ \\| MCF \\| [0-9.]+ \\|"
                "\\| ${name} \\| ours \\| [0-9.]+ \\([0-9.]+\\)"
                "### Targets")
  if(NOT output MATCHES "${pattern}")
    message(FATAL_ERROR "the output has no line matching '${pattern}'")
  endif()
endforeach()
