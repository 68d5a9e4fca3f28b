# Conventions of every directory that adds tests.
#
#   vtkcsg_label_tests(<label>...)
#     Appends the labels to every test the calling directory has added so far; a directory
#     calls it once, after its add_test calls. The labels: kernel (VTK-free, no window: the
#     fast part, `ctest -L kernel`), vtk (the VTK modules, the CLI), gl (an OpenGL context:
#     an X server of its own or EGL), python, paraview, fuzz, sanitizer, style.
#
#   vtkcsg_add_skipped_test(<name> <reason>)
#     For a test that cannot run here (a program or a data set is missing): one that CTest
#     reports as skipped, with the reason, instead of one that is not there at all.
#
#   vtkcsg_skip_return_code
#     What a test program returns when what it needs is absent; its test declares it as
#     SKIP_RETURN_CODE.
include_guard(GLOBAL)

set(vtkcsg_skip_return_code 125)

function (vtkcsg_label_tests)
  get_property(tests DIRECTORY PROPERTY TESTS)
  if (tests)
    set_property(TEST ${tests} APPEND PROPERTY LABELS ${ARGN})
  endif ()
endfunction ()

function (vtkcsg_add_skipped_test name reason)
  add_test(NAME ${name} COMMAND "${CMAKE_COMMAND}" -E echo "SKIPPED: ${reason}")
  set_tests_properties(${name} PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED: ")
endfunction ()
