# VTK-free, no window; csgTestRandom.h (Testing/Cxx) for deterministic draws.
add_executable(RenderingCSGTestGpuLayout TestGpuLayout.cxx)
target_include_directories(RenderingCSGTestGpuLayout PRIVATE
  "${CMAKE_CURRENT_SOURCE_DIR}/../../../../Filters/CSGTree/Kernel/Testing"
  "${CMAKE_CURRENT_SOURCE_DIR}/../../../../Testing/Cxx")
target_link_libraries(RenderingCSGTestGpuLayout PRIVATE csgRenderingKernel)
add_test(NAME RenderingCSG.TestGpuLayout COMMAND RenderingCSGTestGpuLayout)

add_executable(RenderingCSGTestTopLevelBVH TestTopLevelBVH.cxx)
target_include_directories(RenderingCSGTestTopLevelBVH PRIVATE
  "${CMAKE_CURRENT_SOURCE_DIR}/../../../../Testing/Cxx")
target_link_libraries(RenderingCSGTestTopLevelBVH PRIVATE csgRenderingKernel)
add_test(NAME RenderingCSG.TestTopLevelBVH COMMAND RenderingCSGTestTopLevelBVH)

vtkcsg_label_tests(kernel)
