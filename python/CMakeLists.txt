# The Python module mesh_contraction_skeletonization (issue 44): a package of pure-Python files and
# one compiled extension (pybind11, Debian's python3-pybind11), built for the interpreter that
# MCS_PYTHON names (default: Debian's /usr/bin/python3, which has NumPy and Dask; the python3 first
# on PATH may be another one). The build tree's python/ folder is importable as it is (the tests run
# from it); `cmake --install` puts the package into that interpreter's site-packages path relative
# to the install prefix, so that the default prefix puts it where the interpreter finds it.

set(PYBIND11_FINDPYTHON ON)
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python 3.7 COMPONENTS Interpreter Development.Module)
if(Python_FOUND)
  find_package(pybind11 2.6 CONFIG QUIET HINTS "${Python_SITEARCH}/pybind11/share/cmake/pybind11"
               /usr/lib/python3/dist-packages/pybind11/share/cmake/pybind11)
endif()
if(NOT Python_FOUND OR NOT pybind11_FOUND)
  message(WARNING "pybind11 or Python's headers not found (Debian: python3-pybind11 python3-dev): "
                  "the Python module is not built")
  return()
endif()

set(MCS_PYTHON_PACKAGE_DIR "${PROJECT_BINARY_DIR}/python/mesh_contraction_skeletonization")
# NO_EXTRAS: no link-time optimisation (minutes of serial linking of CGAL code for no measurable gain)
pybind11_add_module(mcs_python_module MODULE NO_EXTRAS src/module.cpp)
set_target_properties(mcs_python_module PROPERTIES OUTPUT_NAME _mesh_contraction_skeletonization
                                                   LIBRARY_OUTPUT_DIRECTORY "${MCS_PYTHON_PACKAGE_DIR}")
target_link_libraries(mcs_python_module PRIVATE mcs_tool_support)

# The pure-Python files next to the extension, copied at build time so that an edit is picked up.
set(MCS_PYTHON_SOURCES __init__.py __main__.py _batch.py)
set(MCS_PYTHON_COPIES "")
foreach(file IN LISTS MCS_PYTHON_SOURCES)
  add_custom_command(OUTPUT "${MCS_PYTHON_PACKAGE_DIR}/${file}"
                     COMMAND ${CMAKE_COMMAND} -E copy "${CMAKE_CURRENT_SOURCE_DIR}/mesh_contraction_skeletonization/${file}"
                             "${MCS_PYTHON_PACKAGE_DIR}/${file}"
                     DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/mesh_contraction_skeletonization/${file}")
  list(APPEND MCS_PYTHON_COPIES "${MCS_PYTHON_PACKAGE_DIR}/${file}")
endforeach()
add_custom_target(mcs_python_sources ALL DEPENDS ${MCS_PYTHON_COPIES})
add_dependencies(mcs_python_module mcs_python_sources)

execute_process(COMMAND "${Python_EXECUTABLE}" -c
                        "import os, sysconfig; print(os.path.relpath(sysconfig.get_path('platlib'), sysconfig.get_path('data')))"
                OUTPUT_VARIABLE MCS_PYTHON_SITE_RELATIVE OUTPUT_STRIP_TRAILING_WHITESPACE)
set(MCS_PYTHON_INSTALL_DIR "${MCS_PYTHON_SITE_RELATIVE}" CACHE STRING
    "Where `cmake --install` puts the Python package, relative to the install prefix")
install(TARGETS mcs_python_module LIBRARY DESTINATION "${MCS_PYTHON_INSTALL_DIR}/mesh_contraction_skeletonization"
        COMPONENT python)
install(FILES ${MCS_PYTHON_COPIES} DESTINATION "${MCS_PYTHON_INSTALL_DIR}/mesh_contraction_skeletonization"
        COMPONENT python)

if(MCS_BUILD_TESTS AND TARGET mcs_skeletonize)
  # Debian's python3-pytest, on the build tree's package; the tool for the comparison with the CLI.
  add_test(NAME python_tests
           COMMAND "${Python_EXECUTABLE}" -m pytest -q -p no:cacheprovider "${CMAKE_CURRENT_SOURCE_DIR}/tests")
  set_tests_properties(python_tests PROPERTIES TIMEOUT 600 LABELS python
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;MCS_BUILD_DIR=${PROJECT_BINARY_DIR};MCS_PYTHON_INSTALL_DIR=${MCS_PYTHON_INSTALL_DIR};MCS_SKELETONIZE=$<TARGET_FILE:mcs_skeletonize>;MCS_MESH_DIR=${MCS_MESH_DIR};MCS_TEST_WORK=${CMAKE_CURRENT_BINARY_DIR}/test_work")
endif()
