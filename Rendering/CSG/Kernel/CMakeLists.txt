# VTK-free GPU side of the CSG tree kernel: the texel layout that the GLSL traversal reads and
# the top-level BVH over object instances, shared by vtkOpenGLCSGMapper and a standalone (EGL)
# benchmark.
add_library(csgRenderingKernel STATIC csgGpuLayout.cxx csgTopLevelBVH.cxx)
target_include_directories(csgRenderingKernel PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(csgRenderingKernel PUBLIC csgTreeKernel)
set_target_properties(csgRenderingKernel PROPERTIES POSITION_INDEPENDENT_CODE ON)

if (BUILD_TESTING)
  add_subdirectory(Testing)
endif ()
