# Python tests: Debian's interpreter with the build tree's package on its path.
set(vtkcsg_pythonpath "${CMAKE_BINARY_DIR}/${vtkcsg_python_destination}")
foreach (test IN ITEMS TestNaryBooleanSpheres TestSceneToMesh TestReferenceRenderer)
  add_test(NAME Python.${test}
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/${test}.py"
    WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
  set_tests_properties(Python.${test} PROPERTIES ENVIRONMENT "PYTHONPATH=${vtkcsg_pythonpath}")
endforeach ()
# .scad programs through the installed openscad (skipped without it; the shared model when
# the shared data is there).
add_test(NAME Python.TestReadSCAD
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestReadSCAD.py"
    "${PROJECT_SOURCE_DIR}/../shared/data"
  WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
set_tests_properties(Python.TestReadSCAD PROPERTIES ENVIRONMENT "PYTHONPATH=${vtkcsg_pythonpath}"
  SKIP_RETURN_CODE 125)
# The GPU ray tracer needs an OpenGL context: its own X server, a small window.
find_program(XVFB_RUN xvfb-run)
if (XVFB_RUN)
  add_test(NAME Python.TestCSGRenderPass
    COMMAND "${XVFB_RUN}" -a -s "-noreset -screen 0 640x480x24"
      "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestCSGRenderPass.py"
    WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
  set_tests_properties(Python.TestCSGRenderPass
    PROPERTIES ENVIRONMENT "PYTHONPATH=${vtkcsg_pythonpath}" LABELS gl)
else ()
  vtkcsg_add_skipped_test(Python.TestCSGRenderPass "xvfb-run not found: OpenGL needs an X server")
  set_tests_properties(Python.TestCSGRenderPass PROPERTIES LABELS gl)
endif ()
# `cmake --install` into a fresh prefix must give an importable package.
add_test(NAME Python.InstallAndImport
  COMMAND "${CMAKE_COMMAND}" "-DBUILD=${CMAKE_BINARY_DIR}" "-DPREFIX=${CMAKE_CURRENT_BINARY_DIR}/prefix"
    "-DPYTHON=${Python3_EXECUTABLE}" "-DPACKAGES=${vtkcsg_python_destination}"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/InstallAndImport.cmake")
vtkcsg_label_tests(python)
