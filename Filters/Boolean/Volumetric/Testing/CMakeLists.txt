# The volumetric boolean against the exact kernel on the same solids (tessellations from the
# CSG tree kernel), and on inputs only it takes.
add_executable(TestVolumetricBoolean TestVolumetricBoolean.cxx)
target_include_directories(TestVolumetricBoolean PRIVATE
  "${CMAKE_CURRENT_SOURCE_DIR}/../../Kernel/Testing")
find_package(CGAL REQUIRED)
target_link_libraries(TestVolumetricBoolean PRIVATE csgVolumetricKernel csgTreeKernel CGAL::CGAL)
add_test(NAME Kernel.TestVolumetricBoolean COMMAND TestVolumetricBoolean)
vtkcsg_label_tests(kernel)
