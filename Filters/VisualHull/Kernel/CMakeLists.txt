# The VTK-free visual hull kernel (QuickCSG §9.1, issue 6): calibrated cameras, OpenCV
# silhouettes, polyhedral viewing cones and their one-pass n-ary intersection by csgKernel.
file(GLOB csg_visual_hull_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/csg*.cxx")
vtkcsg_add_kernel(csgVisualHullKernel VisualHullKernel ${csg_visual_hull_sources})
# cv::Mat appears in the silhouette and rasterizer headers, so OpenCV is public.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(nlohmann_json 3.10 REQUIRED)
# OpenVDB only for the voxel carving baseline (csgVoxelCarving); Debian ships its
# FindOpenVDB.cmake outside CMake's module path.
list(APPEND CMAKE_MODULE_PATH "/usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/OpenVDB")
find_package(OpenVDB REQUIRED)
target_link_libraries(csgVisualHullKernel
  PUBLIC csgKernel opencv_core opencv_imgproc opencv_imgcodecs
  PRIVATE nlohmann_json::nlohmann_json OpenVDB::openvdb)

if (BUILD_TESTING)
  add_subdirectory(Testing)
endif ()
