# VTK-free GPU side of the CSG tree kernel: the texel layout that the GLSL traversal reads and
# the top-level BVH over object instances, shared by vtkOpenGLCSGMapper and a standalone (EGL)
# benchmark.
vtkcsg_add_kernel(csgRenderingKernel RenderingKernel csgGpuLayout.cxx csgTopLevelBVH.cxx)
target_link_libraries(csgRenderingKernel PUBLIC csgTreeKernel)

if (BUILD_TESTING)
  add_subdirectory(Testing)
endif ()
