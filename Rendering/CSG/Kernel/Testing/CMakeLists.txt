# VTK-free, no window.
add_executable(RenderingCSGTestGpuLayout TestGpuLayout.cxx)
target_include_directories(RenderingCSGTestGpuLayout PRIVATE
  "${CMAKE_CURRENT_SOURCE_DIR}/../../../../Filters/CSGTree/Kernel/Testing")
target_link_libraries(RenderingCSGTestGpuLayout PRIVATE csgRenderingKernel)
add_test(NAME RenderingCSG.TestGpuLayout COMMAND RenderingCSGTestGpuLayout)

add_executable(RenderingCSGTestTopLevelBVH TestTopLevelBVH.cxx)
target_link_libraries(RenderingCSGTestTopLevelBVH PRIVATE csgRenderingKernel)
add_test(NAME RenderingCSG.TestTopLevelBVH COMMAND RenderingCSGTestTopLevelBVH)
