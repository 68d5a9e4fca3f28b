# One driver for the module's tests, as VTK's modules do; none compares images.
set(tests
  TestNaryBooleanBadInputs
  TestNaryBooleanThreads
  TestNaryBooleanVolume)

vtkcsg_add_test_driver(vtkCSGFiltersBooleanCxxTests ${tests})
target_link_libraries(vtkCSGFiltersBooleanCxxTests
  PRIVATE
    vtkCSG::FiltersBoolean
    VTK::CommonCore
    VTK::CommonDataModel
    VTK::FiltersCore
    VTK::FiltersSources)

foreach (test IN LISTS tests)
  add_test(NAME FiltersBoolean.${test} COMMAND vtkCSGFiltersBooleanCxxTests ${test})
endforeach ()
vtkcsg_label_tests(vtk)
