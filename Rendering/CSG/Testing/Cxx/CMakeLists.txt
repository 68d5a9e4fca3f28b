# One driver for the module's tests. They need an OpenGL context: each runs under its own
# X server (xvfb-run) with a small window.
set(tests
  TestCSGHardwareSelection
  TestCSGMapperBoxProxy
  TestCSGMapperDepthCompositing
  TestCSGMapperLongTraversal
  TestCSGMapperReference
  TestCSGMapperSatellites
  TestCSGMapperShadows
  TestCSGMapperTooDeep)

vtkcsg_add_test_driver(vtkCSGRenderingCSGCxxTests ${tests})
# The reference side builds scenes with the kernel and reuses its random scenes.
target_include_directories(vtkCSGRenderingCSGCxxTests
  PRIVATE
    "${CMAKE_CURRENT_SOURCE_DIR}/../../../../Filters/CSGTree/Kernel/Testing")
target_link_libraries(vtkCSGRenderingCSGCxxTests
  PRIVATE
    vtkCSG::RenderingCSG
    vtkCSG::FiltersCSGTree
    csgTreeKernel
    VTK::CommonCore
    VTK::CommonDataModel
    VTK::CommonMath
    VTK::FiltersSources
    VTK::RenderingCore
    VTK::RenderingOpenGL2)

# The object factory overrides (vtkRenderWindow -> vtkXOpenGLRenderWindow, ...).
vtk_module_autoinit(TARGETS vtkCSGRenderingCSGCxxTests MODULES VTK::RenderingOpenGL2)

find_program(XVFB_RUN xvfb-run)
foreach (test IN LISTS tests)
  if (XVFB_RUN)
    add_test(NAME RenderingCSG.${test}
      COMMAND "${XVFB_RUN}" -a -s "-noreset -screen 0 1280x1024x24"
        $<TARGET_FILE:vtkCSGRenderingCSGCxxTests> ${test})
  else ()
    vtkcsg_add_skipped_test(RenderingCSG.${test} "xvfb-run not found: OpenGL needs an X server")
  endif ()
endforeach ()
vtkcsg_label_tests(vtk gl)
