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
#   vtkcsg_add_test_driver(<target> <test>...)
#     One executable for a module's tests, as VTK's modules have (create_test_sourcelist: each
#     <test>.cxx defines int <test>(int, char*[]); `<target> <test>` runs one), with the checks
#     every module's tests share (Testing/Cxx) on its include path.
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

function (vtkcsg_add_test_driver target)
  set(sources)
  foreach (test IN LISTS ARGN)
    list(APPEND sources "${test}.cxx")
  endforeach ()
  create_test_sourcelist(driver_sources ${target}.cxx ${sources})
  add_executable(${target} ${driver_sources})
  target_include_directories(${target} PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Cxx")
endfunction ()
