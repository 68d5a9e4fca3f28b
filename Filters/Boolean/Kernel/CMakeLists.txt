# The VTK-free QuickCSG kernel: plain C++17 + oneTBB, one paper concept per file.
file(GLOB csg_kernel_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/csg*.cxx")
vtkcsg_add_kernel(csgKernel BooleanKernel ${csg_kernel_sources})
find_package(TBB REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS OpenGL)
target_link_libraries(csgKernel PUBLIC TBB::tbb TBB::tbbmalloc PRIVATE OpenGL::GLU)

if (BUILD_TESTING)
  add_subdirectory(Testing)
endif ()
