# The VTK-free QuickCSG kernel: plain C++17 + oneTBB, one paper concept per file.
file(GLOB csg_kernel_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/csg*.cxx")
vtkcsg_add_kernel(csgKernel BooleanKernel ${csg_kernel_sources})
find_package(TBB REQUIRED)
# The exact triangulation is CGAL's constrained Delaunay triangulation, and the search for an
# input's self-crossings CGAL's box intersection and triangle tests (header-only, GMP for the
# exact fallback). Their interval filters need -frounding-math, which those files get:
# CGAL::CGAL would give it to every file of the kernel.
find_package(CGAL REQUIRED)
set_source_files_properties(csgExactTriangulation.cxx csgInputShells.cxx
  PROPERTIES COMPILE_OPTIONS -frounding-math)
target_link_libraries(csgKernel PUBLIC TBB::tbb TBB::tbbmalloc
  PRIVATE ${MPFR_LIBRARIES} ${GMP_LIBRARIES})

if (BUILD_TESTING)
  add_subdirectory(Testing)
endif ()
