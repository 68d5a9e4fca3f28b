# The VTK-free visual hull kernel (QuickCSG §9.1, issue 6): calibrated cameras, OpenCV
# silhouettes, polyhedral viewing cones and their one-pass n-ary intersection by csgKernel.
# The pip package (VTKCSG_VISUAL_HULL_FROM_ARRAYS) takes masks as arrays: it leaves out the
# image files (imgcodecs) and the voxel carving baseline (OpenVDB), so that the wheel carries
# OpenCV's core and imgproc only.
set(csg_visual_hull_sources csgCamera.cxx csgSilhouette.cxx csgSilhouetteCone.cxx
  csgSyntheticViews.cxx csgVisualHull.cxx)
set(csg_visual_hull_opencv core imgproc)
if (NOT VTKCSG_VISUAL_HULL_FROM_ARRAYS)
  list(APPEND csg_visual_hull_sources csgSilhouetteImages.cxx csgVoxelCarving.cxx)
  list(APPEND csg_visual_hull_opencv imgcodecs)
endif ()
vtkcsg_add_kernel(csgVisualHullKernel VisualHullKernel ${csg_visual_hull_sources})
# cv::Mat appears in the silhouette and rasterizer headers, so OpenCV is public.
find_package(OpenCV 4 REQUIRED COMPONENTS ${csg_visual_hull_opencv})
find_package(nlohmann_json 3.10 REQUIRED)
list(TRANSFORM csg_visual_hull_opencv PREPEND opencv_)
target_link_libraries(csgVisualHullKernel
  PUBLIC csgKernel ${csg_visual_hull_opencv}
  PRIVATE nlohmann_json::nlohmann_json)
if (NOT VTKCSG_VISUAL_HULL_FROM_ARRAYS)
  # Debian ships its FindOpenVDB.cmake outside CMake's module path.
  list(APPEND CMAKE_MODULE_PATH "/usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/OpenVDB")
  find_package(OpenVDB REQUIRED)
  target_link_libraries(csgVisualHullKernel PRIVATE OpenVDB::openvdb)
endif ()

if (BUILD_TESTING)
  add_subdirectory(Testing)
endif ()
