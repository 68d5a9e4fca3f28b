# Scan to solid against the surfaces the points were sampled from (CGAL reads and measures the
# shared data's scan), and its result through the exact boolean.
add_executable(TestPoissonSurface TestPoissonSurface.cxx)
target_include_directories(TestPoissonSurface PRIVATE
  "${PROJECT_SOURCE_DIR}/Filters/Boolean/Kernel/Testing"
  "${PROJECT_SOURCE_DIR}/Testing/Cxx")
target_link_libraries(TestPoissonSurface PRIVATE csgPointCloudKernel CGAL::CGAL)
add_test(NAME Kernel.TestPoissonSurface COMMAND TestPoissonSurface)
vtkcsg_label_tests(kernel)
