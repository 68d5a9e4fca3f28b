# The volumetric boolean on OpenVDB level sets: an answer, with its voxel size stated, for inputs
# the exact kernel refuses (open, self-intersecting). Debian ships FindOpenVDB.cmake outside
# CMake's module path.
list(APPEND CMAKE_MODULE_PATH "/usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/OpenVDB")
find_package(OpenVDB REQUIRED)
vtkcsg_add_kernel(csgVolumetricKernel VolumetricKernel csgVolumetricBoolean.cxx)
target_link_libraries(csgVolumetricKernel PUBLIC csgKernel PRIVATE OpenVDB::openvdb)

if (BUILD_TESTING)
  add_subdirectory(Testing)
endif ()
