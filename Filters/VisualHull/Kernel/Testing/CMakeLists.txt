# One executable per kernel stage test (Test<Stage>.cxx), no VTK, no window. Targets carry the
# VisualHull prefix because target names are global and other modules have Test* files too.
file(GLOB csg_visual_hull_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/Test*.cxx")
foreach (test_source IN LISTS csg_visual_hull_tests)
  get_filename_component(test_name "${test_source}" NAME_WE)
  add_executable(VisualHull${test_name} "${test_source}")
  # csgTestCheck.h and csgTestTopology.h are shared with the boolean kernel's tests,
  # csgTestRandom.h with all tests.
  target_include_directories(VisualHull${test_name} PRIVATE
    "${CMAKE_CURRENT_SOURCE_DIR}/../../../Boolean/Kernel/Testing"
    "${CMAKE_CURRENT_SOURCE_DIR}/../../../../Testing/Cxx")
  target_link_libraries(VisualHull${test_name} PRIVATE csgVisualHullKernel)
  add_test(NAME VisualHull.${test_name} COMMAND VisualHull${test_name})
endforeach ()
vtkcsg_label_tests(kernel)
