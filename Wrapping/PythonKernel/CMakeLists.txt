# The Python package of the VTK-free kernels, built by scikit-build-core from pyproject.toml
# (pip install <checkout>): no VTK, so one wheel serves any VTK and PyVista. The boolean, CSG
# tree and visual hull kernels are static inside the one extension module, vtkcsg._kernel
# (nanobind); the visual hull takes masks as arrays (OpenCV's core and imgproc, no image files).
cmake_minimum_required(VERSION 3.18)
project(vtkcsgPython LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if (NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif ()

set(vtkcsg_root "${CMAKE_CURRENT_SOURCE_DIR}/../..")
set(VTKCSG_KERNELS_STATIC ON)
set(VTKCSG_VISUAL_HULL_FROM_ARRAYS ON)
include(GNUInstallDirs)
include("${vtkcsg_root}/CMake/vtkCSGKernel.cmake")
add_subdirectory("${vtkcsg_root}/Filters/Boolean/Kernel" kernel)
add_subdirectory("${vtkcsg_root}/Filters/CSGTree/Kernel" tree-kernel)
add_subdirectory("${vtkcsg_root}/Filters/VisualHull/Kernel" visual-hull-kernel)

find_package(Python 3.10 REQUIRED COMPONENTS Interpreter Development.Module)
execute_process(COMMAND "${Python_EXECUTABLE}" -m nanobind --cmake_dir
  OUTPUT_STRIP_TRAILING_WHITESPACE OUTPUT_VARIABLE nanobind_ROOT COMMAND_ERROR_IS_FATAL ANY)
find_package(nanobind CONFIG REQUIRED)
nanobind_add_module(_kernel NB_STATIC csgPythonKernel.cxx csgPythonScene.cxx
  csgPythonVisualHull.cxx)
target_link_libraries(_kernel PRIVATE csgKernel csgTreeKernel csgVisualHullKernel)
install(TARGETS _kernel LIBRARY DESTINATION vtkcsg)
