# One driver for the module's tests, as VTK's modules do; none compares images.
set(tests
  TestNaryBooleanBadInputs
  TestNaryBooleanThreads
  TestNaryBooleanVolume)

set(test_sources)
foreach (test IN LISTS tests)
  list(APPEND test_sources "${test}.cxx")
endforeach ()
create_test_sourcelist(driver_sources vtkCSGFiltersBooleanCxxTests.cxx ${test_sources})
add_executable(vtkCSGFiltersBooleanCxxTests ${driver_sources})
# ErrorObserver and Check, shared by every module's tests.
target_include_directories(vtkCSGFiltersBooleanCxxTests PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Cxx")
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
