# One driver for the module's tests, as VTK's modules do; none compares images. The tests
# make their synthetic views with the kernel (csgSyntheticViews) and check containment with
# its brute-force helpers (csgTestSolid.h).
set(tests
  TestSilhouetteConeSource
  TestVisualHullBadInputs
  TestVisualHullSphere)

vtkcsg_add_test_driver(vtkCSGFiltersVisualHullCxxTests ${tests})
target_include_directories(vtkCSGFiltersVisualHullCxxTests
  PRIVATE
    "${CMAKE_CURRENT_SOURCE_DIR}/../../Kernel/Testing")
target_link_libraries(vtkCSGFiltersVisualHullCxxTests
  PRIVATE
    vtkCSG::FiltersVisualHull
    csgVisualHullKernel
    VTK::CommonCore
    VTK::CommonDataModel
    VTK::FiltersCore
    VTK::IOImage)

foreach (test IN LISTS tests)
  add_test(NAME FiltersVisualHull.${test} COMMAND vtkCSGFiltersVisualHullCxxTests ${test}
    WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
endforeach ()
vtkcsg_label_tests(vtk)
