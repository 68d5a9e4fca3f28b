cmake_minimum_required(VERSION 3.16)
project(vtkCSG VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

# Shared modules, as VTK's own, so the later Python wrapping can load them.
set(BUILD_SHARED_LIBS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")
# Installed libraries find each other beside themselves, whatever the prefix.
set(CMAKE_INSTALL_RPATH "$ORIGIN")

# The ParaView plugin builds the same modules again against ParaView 5.11's own VTK 9.2, so
# it is a configure of its own (Scripts/build-paraview-plugin.sh): the two VTKs cannot meet.
option(VTKCSG_BUILD_PARAVIEW_PLUGIN "Build only the ParaView plugin, not the VTK 9.1 modules" OFF)
if (VTKCSG_BUILD_PARAVIEW_PLUGIN)
  include(Wrapping/ParaView/vtkCSGParaViewBuild.cmake)
  return()
endif ()

# The project's own code builds without warnings; the sanitizer build (CI) makes them errors.
# VTK's and the other packages' headers come in as system headers, outside these flags.
option(VTKCSG_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
add_compile_options(-Wall -Wextra -Wshadow $<$<BOOL:${VTKCSG_WARNINGS_AS_ERRORS}>:-Werror>)

find_package(VTK 9.1 REQUIRED
  COMPONENTS
    CommonCore
    CommonDataModel
    CommonMath
    CommonExecutionModel
    FiltersCore
    FiltersSources
    IOCore
    IOGeometry
    IOImage
    IOPLY
    IOXML
    IOXMLParser
    RenderingCore
    RenderingOpenGL2
    glew)

include(CTest)
include(Testing/CMake/vtkCSGTesting.cmake) # labels, skipped tests
include(GNUInstallDirs) # relative install destinations for vtk_module_build
include(CMake/vtkCSGKernel.cmake)

# The VTK-free kernel first: the modules below link it.
add_subdirectory(Filters/Boolean/Kernel)
add_subdirectory(Filters/Boolean/Volumetric)
add_subdirectory(Filters/CSGTree/Kernel)
add_subdirectory(Filters/VisualHull/Kernel)
add_subdirectory(Filters/PointCloud/Kernel)
add_subdirectory(Rendering/CSG/Kernel)
add_subdirectory(Rendering/CSG/Standalone) # the traversal shader on EGL, without VTK
add_subdirectory(Common) # header-only conversions the VTK modules share

option(VTKCSG_BUILD_BENCHMARKS "Build Testing/Benchmarks/csgBenchmark" ON)
if (VTKCSG_BUILD_BENCHMARKS)
  add_subdirectory(Testing/Benchmarks)
endif ()

set(vtkcsg_module_directories
  "${CMAKE_CURRENT_SOURCE_DIR}/Filters"
  "${CMAKE_CURRENT_SOURCE_DIR}/Rendering")
vtk_module_find_modules(vtkcsg_module_files ${vtkcsg_module_directories})
vtk_module_scan(
  MODULE_FILES      ${vtkcsg_module_files}
  REQUEST_MODULES   vtkCSG::FiltersBoolean vtkCSG::FiltersCSGTree vtkCSG::FiltersPointCloud
                    vtkCSG::FiltersVisualHull vtkCSG::RenderingCSG
  PROVIDES_MODULES  vtkcsg_modules
  ENABLE_TESTS      "${BUILD_TESTING}")
vtk_module_build(
  MODULES             ${vtkcsg_modules}
  INSTALL_EXPORT      vtkCSG
  CMAKE_DESTINATION   "${CMAKE_INSTALL_LIBDIR}/cmake/vtkCSG"
  TEST_DIRECTORY_NAME "Testing")

# find_package(vtkCSG) for an outside project: the modules' and kernels' targets
# (vtk_module_build's export), the dependencies their interfaces name, the module properties
# that vtk_module_autoinit reads.
include(CMakePackageConfigHelpers)
set(vtkcsg_cmake_destination "${CMAKE_INSTALL_LIBDIR}/cmake/vtkCSG")
configure_package_config_file(CMake/vtkCSGConfig.cmake.in
  "${CMAKE_BINARY_DIR}/${vtkcsg_cmake_destination}/vtkCSGConfig.cmake"
  INSTALL_DESTINATION "${vtkcsg_cmake_destination}")
write_basic_package_version_file(
  "${CMAKE_BINARY_DIR}/${vtkcsg_cmake_destination}/vtkCSGConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES "${CMAKE_BINARY_DIR}/${vtkcsg_cmake_destination}/vtkCSGConfig.cmake"
  "${CMAKE_BINARY_DIR}/${vtkcsg_cmake_destination}/vtkCSGConfigVersion.cmake"
  DESTINATION "${vtkcsg_cmake_destination}" COMPONENT development)

add_subdirectory(Wrapping/CLI)
option(VTKCSG_WRAP_PYTHON "Wrap the modules for Debian's /usr/bin/python3" ON)
if (VTKCSG_WRAP_PYTHON)
  add_subdirectory(Wrapping/Python)
endif ()
add_subdirectory(Examples/VisualHull)
add_subdirectory(Examples/Mould)
if (BUILD_TESTING)
  add_subdirectory(Testing/Fuzz)
  add_subdirectory(Testing/Install)
  # Every tracked C++ file in the style of .clang-format (Scripts/format.sh applies it).
  find_program(VTKCSG_CLANG_FORMAT clang-format-14)
  if (VTKCSG_CLANG_FORMAT AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/.git")
    add_test(NAME Style.Format COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/Scripts/format.sh" --check)
  else ()
    vtkcsg_add_skipped_test(Style.Format "clang-format-14 or the git checkout not found")
  endif ()
  set_tests_properties(Style.Format PROPERTIES LABELS style)
endif ()
