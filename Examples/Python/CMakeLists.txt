# Each example runs as a smoke test (exit 0, output written), so they stay runnable.
set(vtkcsg_pythonpath "${CMAKE_BINARY_DIR}/${vtkcsg_python_destination}")
foreach (example_output IN ITEMS
    nary_boolean_spheres:spheres.stl paper_t1:t1.vtp scene_render:cheese.png scene_mesh:cheese.stl)
  string(REPLACE ":" ";" example_output "${example_output}")
  list(GET example_output 0 example)
  list(GET example_output 1 output)
  add_test(NAME Examples.Python.${example}
    COMMAND "${CMAKE_COMMAND}" "-DPYTHON=${Python3_EXECUTABLE}"
      "-DSCRIPT=${CMAKE_CURRENT_SOURCE_DIR}/${example}.py" "-DOUTPUT=${output}"
      -P "${CMAKE_CURRENT_SOURCE_DIR}/RunExample.cmake"
    WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
  set_tests_properties(Examples.Python.${example}
    PROPERTIES ENVIRONMENT "PYTHONPATH=${vtkcsg_pythonpath}")
endforeach ()
# The GPU example draws off screen, which still needs an X server here.
find_program(XVFB_RUN xvfb-run)
if (XVFB_RUN)
  add_test(NAME Examples.Python.scene_gl
    COMMAND "${XVFB_RUN}" -a -s "-noreset -screen 0 640x480x24" "${CMAKE_COMMAND}"
      "-DPYTHON=${Python3_EXECUTABLE}" "-DSCRIPT=${CMAKE_CURRENT_SOURCE_DIR}/scene_gl.py"
      "-DOUTPUT=cheese_gl.png" -P "${CMAKE_CURRENT_SOURCE_DIR}/RunExample.cmake"
    WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
  set_tests_properties(Examples.Python.scene_gl
    PROPERTIES ENVIRONMENT "PYTHONPATH=${vtkcsg_pythonpath}" LABELS gl)
else ()
  vtkcsg_add_skipped_test(Examples.Python.scene_gl "xvfb-run not found: OpenGL needs an X server")
  set_tests_properties(Examples.Python.scene_gl PROPERTIES LABELS gl)
endif ()
vtkcsg_label_tests(python)
