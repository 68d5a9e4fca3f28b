# One executable per kernel stage test (Test<Stage>.cxx), no VTK, no window.
file(GLOB csg_kernel_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/Test*.cxx")
foreach (test_source IN LISTS csg_kernel_tests)
  get_filename_component(test_name "${test_source}" NAME_WE)
  add_executable(${test_name} "${test_source}")
  target_link_libraries(${test_name} PRIVATE csgKernel)
  add_test(NAME Kernel.${test_name} COMMAND ${test_name})
endforeach ()

# The reference for binary operations: CGAL's corefinement (header-only, with GMP/MPFR).
find_package(CGAL REQUIRED)
target_link_libraries(TestCGALAgreement PRIVATE CGAL::CGAL)
# ... and for an input's self-intersections.
target_link_libraries(TestInputShells PRIVATE CGAL::CGAL)

# The reference for the exact predicates: GMP's rationals.
target_link_libraries(TestExactPredicates PRIVATE gmpxx gmp)
# Manifold's regression pairs against CGAL's corefinement (exact constructions). Without the
# shared data beside the project (or VTKCSG_DATA) it says it is skipped.
target_link_libraries(TestDegenerateCorpus PRIVATE CGAL::CGAL)
target_compile_definitions(TestDegenerateCorpus
  PRIVATE CSG_TEST_SKIP_RETURN_CODE=${vtkcsg_skip_return_code})
set_tests_properties(Kernel.TestDegenerateCorpus
  PROPERTIES SKIP_RETURN_CODE ${vtkcsg_skip_return_code})

vtkcsg_label_tests(kernel)
