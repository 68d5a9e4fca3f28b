# One driver for the module's tests, as VTK's modules do. The clouds are sampled from VTK's
# sources, whose volume is known; the results are measured by VTK's own filters and go through
# the exact boolean.
set(tests
  TestSurfaceReconstruction)

vtkcsg_add_test_driver(vtkCSGFiltersPointCloudCxxTests ${tests})
target_link_libraries(vtkCSGFiltersPointCloudCxxTests
  PRIVATE
    vtkCSG::FiltersPointCloud
    vtkCSG::FiltersBoolean
    VTK::CommonCore
    VTK::CommonDataModel
    VTK::FiltersCore
    VTK::FiltersSources)

foreach (test IN LISTS tests)
  add_test(NAME FiltersPointCloud.${test} COMMAND vtkCSGFiltersPointCloudCxxTests ${test}
    WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
endforeach ()
vtkcsg_label_tests(vtk)
