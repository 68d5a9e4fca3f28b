# One executable per kernel test (Test<Stage>.cxx), no VTK, no window. Targets carry the
# CSGTree prefix because target names are global and other modules have Test* files too.
file(GLOB csg_tree_kernel_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/Test*.cxx")
foreach (test_source IN LISTS csg_tree_kernel_tests)
  get_filename_component(test_name "${test_source}" NAME_WE)
  add_executable(CSGTree${test_name} "${test_source}")
  # csgTestCheck.h is shared with the boolean kernel's tests, csgTestRandom.h with all tests.
  target_include_directories(CSGTree${test_name} PRIVATE
    "${CMAKE_CURRENT_SOURCE_DIR}/../../../Boolean/Kernel/Testing"
    "${CMAKE_CURRENT_SOURCE_DIR}/../../../../Testing/Cxx")
  target_link_libraries(CSGTree${test_name} PRIVATE csgTreeKernel)
  add_test(NAME CSGTree.${test_name} COMMAND CSGTree${test_name})
endforeach ()
# The real exports of the shared data (or VTKCSG_DATA): a test of their own, skipped without them.
target_compile_definitions(CSGTreeTestSceneOpenSCAD
  PRIVATE CSG_TEST_SKIP_RETURN_CODE=${vtkcsg_skip_return_code})
add_test(NAME CSGTree.TestSceneOpenSCADSharedData COMMAND CSGTreeTestSceneOpenSCAD shared-data)
set_tests_properties(CSGTree.TestSceneOpenSCADSharedData
  PROPERTIES SKIP_RETURN_CODE ${vtkcsg_skip_return_code})
vtkcsg_label_tests(kernel)
# The hull's throw-away is checked against CGAL's hull of all the points.
target_link_libraries(CSGTreeTestHullCandidates PRIVATE CGAL::CGAL)
