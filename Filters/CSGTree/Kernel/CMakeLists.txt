# The VTK-free CSG tree kernel: scene model, scene files, ray-primitive intersection and
# the reference single-hit traversal. Plain C++17 + nlohmann-json, one paper concept per file.
file(GLOB csg_tree_kernel_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/csg*.cxx")
vtkcsg_add_kernel(csgTreeKernel CSGTreeKernel ${csg_tree_kernel_sources})
find_package(nlohmann_json 3.10 REQUIRED)
# csgTreeToMesh runs the n-ary boolean kernel on the tessellated leaves.
target_link_libraries(csgTreeKernel PUBLIC csgKernel PRIVATE nlohmann_json::nlohmann_json)

if (BUILD_TESTING)
  add_subdirectory(Testing)
endif ()
