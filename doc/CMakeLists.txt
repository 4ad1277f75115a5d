# The reference manual and user manual (Doxygen). `cmake --build build --target mcs_doc` writes HTML to
# ${PROJECT_BINARY_DIR}/doc/html and fails on the first Doxygen warning (WARN_AS_ERROR = YES), so an
# undocumented public entity, a wrong \param or a broken \ref breaks the test command.

find_package(Doxygen REQUIRED)

set(MCS_DOC_OUTPUT_DIR "${PROJECT_BINARY_DIR}/doc")
set(MCS_DOC_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
# the package's root: this folder's parent, whatever project includes it
get_filename_component(MCS_DOC_ROOT "${CMAKE_CURRENT_SOURCE_DIR}/.." ABSOLUTE)
set(MCS_DOC_INCLUDE_DIR "${MCS_DOC_ROOT}/include")
set(MCS_DOC_EXAMPLE_DIR "${MCS_DOC_ROOT}/examples")
set(MCS_DOC_VERSION "${PROJECT_VERSION}")
configure_file(Doxyfile.in "${CMAKE_CURRENT_BINARY_DIR}/Doxyfile" @ONLY)

# Runs on every build of the target (a few seconds): a run that stopped on a warning must never
# leave an up-to-date-looking output behind.
add_custom_target(mcs_doc
  COMMAND ${CMAKE_COMMAND} -E make_directory "${MCS_DOC_OUTPUT_DIR}"
  COMMAND ${DOXYGEN_EXECUTABLE} "${CMAKE_CURRENT_BINARY_DIR}/Doxyfile"
  WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}"
  COMMENT "Doxygen: reference and user manual in ${MCS_DOC_OUTPUT_DIR}/html (warnings are errors)"
  VERBATIM)
