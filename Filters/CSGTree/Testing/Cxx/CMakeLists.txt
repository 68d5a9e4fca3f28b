# One driver for the module's tests, as VTK's modules do; none compares images.
# RenderingCore only for vtkCamera and vtkRenderer::ResetCamera, the conventions checked;
# FiltersCore for the volumes of meshes; FiltersModeling and FiltersSources for the point
# classifier's reference (vtkSelectEnclosedPoints) and solids.
set(tests
  TestCSGPointClassifier
  TestCSGReferenceRenderer
  TestCSGTreeDataObject
  TestCSGTreeOptimizer
  TestCSGTreeReader
  TestCSGTreeSource
  TestCSGTreeToPolyData)

vtkcsg_add_test_driver(vtkCSGFiltersCSGTreeCxxTests ${tests})
# The tests build scenes with the kernel and reuse its random scenes (csgRandomScene.h).
target_include_directories(vtkCSGFiltersCSGTreeCxxTests
  PRIVATE
    "${CMAKE_CURRENT_SOURCE_DIR}/../../Kernel/Testing")
target_link_libraries(vtkCSGFiltersCSGTreeCxxTests
  PRIVATE
    vtkCSG::FiltersCSGTree
    csgTreeKernel
    VTK::CommonCore
    VTK::CommonDataModel
    VTK::CommonMath
    VTK::FiltersCore
    VTK::FiltersModeling
    VTK::FiltersSources
    VTK::RenderingCore)

foreach (test IN LISTS tests)
  add_test(NAME FiltersCSGTree.${test} COMMAND vtkCSGFiltersCSGTreeCxxTests ${test}
    WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
endforeach ()
vtkcsg_label_tests(vtk)
