# The paper's benchmark cases against CGAL corefinement and manifold3d (a program, not a test).
# manifold3d runs from the environment Testing/Benchmarks/setup_peers.sh creates.
find_package(CGAL REQUIRED)
add_executable(csgBenchmark csgBenchmark.cxx)
target_link_libraries(csgBenchmark
  PRIVATE csgKernel csgVolumetricKernel csgVisualHullKernel CGAL::CGAL)
target_compile_definitions(csgBenchmark PRIVATE VTKCSG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The visual hull case: polyhedral hull against OpenVDB voxel carving (a program too).
add_executable(csgVisualHullBenchmark csgVisualHullBenchmark.cxx)
target_include_directories(csgVisualHullBenchmark PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Cxx")
target_link_libraries(csgVisualHullBenchmark PRIVATE csgVisualHullKernel)

# The CSG ray-tracing paper's scenes through the reference traversal, the GLSL traversal and
# OpenCSG (libopencsg-dev, with GLEW and GLX) as the peer (a program too).
find_path(OPENCSG_INCLUDE_DIR opencsg.h REQUIRED)
find_library(OPENCSG_LIBRARY opencsg REQUIRED)
find_package(GLEW REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS OpenGL GLX)
find_package(X11 REQUIRED)
add_executable(csgRayTracingBenchmark
  csgRayTracingBenchmark.cxx csgGlxWindow.cxx csgOpenCSGPeer.cxx csgSumOfProducts.cxx)
target_include_directories(csgRayTracingBenchmark PRIVATE "${OPENCSG_INCLUDE_DIR}")
target_link_libraries(csgRayTracingBenchmark
  PRIVATE csgGLTraversal csgTreeKernel "${OPENCSG_LIBRARY}" GLEW::GLEW OpenGL::GLX OpenGL::OpenGL
    X11::X11 TBB::tbb)

# A tiny smoke run (a few buildings, 64x36, one frame): OpenCSG must cover the pixels the GLSL
# traversal covers, which only holds when both draw the same scene from the same camera; and
# the program must exit 0 (RunChecked.cmake).
find_program(XVFB_RUN xvfb-run)
if (BUILD_TESTING AND XVFB_RUN)
  set(command $<TARGET_FILE:csgRayTracingBenchmark> --size 64x36 --count 40 --frames 1 --budget 1
    city-a)
  string(REPLACE ";" "^^" command "${command}")
  add_test(NAME Benchmarks.RayTracingSmoke
    COMMAND "${XVFB_RUN}" -a -s "-noreset -screen 0 640x480x24" "${CMAKE_COMMAND}"
      "-DCOMMAND=${command}"
      "-DMATCH=opencsg: [0-9]+ products.*coverage = glsl on (0\\.9[5-9]|1\\.000)"
      -P "${PROJECT_SOURCE_DIR}/Testing/CMake/RunChecked.cmake")
elseif (BUILD_TESTING)
  vtkcsg_add_skipped_test(Benchmarks.RayTracingSmoke "xvfb-run not found: GLX needs an X server")
endif ()
vtkcsg_label_tests(gl)

# Point clouds cropped by CSG solids against pcl::CropBox and pcl::CropHull (a program too).
find_path(PCL_INCLUDE_DIR pcl/io/pcd_io.h PATH_SUFFIXES pcl-1.13 REQUIRED)
find_library(PCL_FILTERS_LIBRARY pcl_filters REQUIRED)
find_library(PCL_IO_LIBRARY pcl_io REQUIRED)
find_library(PCL_COMMON_LIBRARY pcl_common REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
add_executable(csgCropBenchmark csgCropBenchmark.cxx)
target_include_directories(csgCropBenchmark SYSTEM PRIVATE "${PCL_INCLUDE_DIR}")
target_include_directories(csgCropBenchmark PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Cxx")
target_link_libraries(csgCropBenchmark PRIVATE csgTreeKernel "${PCL_FILTERS_LIBRARY}"
  "${PCL_IO_LIBRARY}" "${PCL_COMMON_LIBRARY}" Eigen3::Eigen)
target_compile_definitions(csgCropBenchmark PRIVATE VTKCSG_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  VTKCSG_BINARY_DIR="${PROJECT_BINARY_DIR}")

# OpenSCAD's hull() of 10^6 points against CGAL's convex_hull_3 on all of them (a program too).
add_executable(csgHullBenchmark csgHullBenchmark.cxx)
target_link_libraries(csgHullBenchmark PRIVATE csgTreeKernel CGAL::CGAL TBB::tbb)
