# The VTK-free scan-to-solid kernel (issue 15, item 2): PCL's normal estimation and Poisson
# reconstruction, then CGAL's polygon mesh processing to make the result one closed shell.
# PCL's headers and the libraries these stages need only: its full config looks for every
# optional dependency of every PCL module.
find_path(PCL_INCLUDE_DIR pcl/surface/poisson.h PATH_SUFFIXES pcl-1.13 REQUIRED)
foreach (library IN ITEMS surface features search kdtree common)
  find_library(PCL_${library}_LIBRARY pcl_${library} REQUIRED)
  list(APPEND csg_pcl_libraries "${PCL_${library}_LIBRARY}")
endforeach ()
find_package(CGAL REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(Boost REQUIRED)
vtkcsg_add_kernel(csgPointCloudKernel PointCloudKernel csgPoissonSurface.cxx csgSolidCleaning.cxx)
target_include_directories(csgPointCloudKernel SYSTEM PRIVATE "${PCL_INCLUDE_DIR}")
target_link_libraries(csgPointCloudKernel
  PUBLIC csgKernel
  PRIVATE ${csg_pcl_libraries} CGAL::CGAL Eigen3::Eigen Boost::headers)

if (BUILD_TESTING)
  add_subdirectory(Testing)
endif ()
