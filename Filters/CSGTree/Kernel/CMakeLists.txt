# The VTK-free CSG tree kernel: scene model, scene files, ray-primitive intersection and
# the reference single-hit traversal. Plain C++17 + nlohmann-json, one paper concept per file.
file(GLOB csg_tree_kernel_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/csg*.cxx")
vtkcsg_add_kernel(csgTreeKernel CSGTreeKernel ${csg_tree_kernel_sources})
find_package(nlohmann_json 3.10 REQUIRED)
# OpenSCAD's hull() is CGAL's convex_hull_3 (header-only; exact predicates with GMP).
find_package(CGAL REQUIRED)
# OpenSCAD's 2D shapes go through Clipper, the library OpenSCAD itself uses (libpolyclipping-dev).
find_package(PkgConfig REQUIRED)
pkg_check_modules(polyclipping REQUIRED IMPORTED_TARGET polyclipping)
# text() as OpenSCAD lays it out: fonts found by fontconfig, shaped by HarfBuzz, drawn by FreeType.
pkg_check_modules(text_libraries REQUIRED IMPORTED_TARGET harfbuzz freetype2 fontconfig)
# csgTreeToMesh runs the n-ary boolean kernel on the tessellated leaves.
target_link_libraries(csgTreeKernel PUBLIC csgKernel PRIVATE nlohmann_json::nlohmann_json CGAL::CGAL
  PkgConfig::polyclipping PkgConfig::text_libraries)
# minkowski() of non-convex solids decomposes them with CGAL's Nef polyhedra, whose hash maps
# GCC's -O3 flags as maybe uninitialized: a false positive inside CGAL's headers.
set_source_files_properties("${CMAKE_CURRENT_SOURCE_DIR}/csgOpenSCADMinkowski.cxx" PROPERTIES
  COMPILE_OPTIONS "$<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>")

if (BUILD_TESTING)
  add_subdirectory(Testing)
endif ()
