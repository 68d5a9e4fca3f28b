# `vtkcsg`: the command line, one source file per subcommand.
find_package(nlohmann_json 3 REQUIRED)
# `view`'s interactor style reaches VTK::mpi (through FiltersExtraction and ParallelDIY), whose
# MPI::MPI_C must be visible where the top level imported VTK: hence GLOBAL.
find_package(MPI REQUIRED COMPONENTS C GLOBAL)

# Mesh and point cloud files in and out, checked before VTK's and PCL's readers trust them,
# and the messages: also linked by the file fuzz targets (Testing/Fuzz).
# PCL's headers and its common and io libraries only: its full config looks for every
# optional dependency of every component.
find_path(PCL_INCLUDE_DIR pcl/io/pcd_io.h PATH_SUFFIXES pcl-1.13 REQUIRED)
find_library(PCL_COMMON_LIBRARY pcl_common REQUIRED)
find_library(PCL_IO_LIBRARY pcl_io REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(Boost REQUIRED)
add_library(vtkcsgFiles STATIC
  vtkcsgCloudIO.cxx vtkcsgMeshFileCheck.cxx vtkcsgMeshIO.cxx vtkcsgMessages.cxx
  vtkcsgPCDFileCheck.cxx vtkcsgVTPFileCheck.cxx)
target_include_directories(vtkcsgFiles PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_include_directories(vtkcsgFiles SYSTEM PRIVATE "${PCL_INCLUDE_DIR}")
target_link_libraries(vtkcsgFiles
  PUBLIC csgKernel VTK::CommonCore VTK::CommonDataModel
  PRIVATE VTK::FiltersCore VTK::IOGeometry VTK::IOLegacy VTK::IOPLY VTK::IOXML VTK::IOXMLParser
    "${PCL_IO_LIBRARY}" "${PCL_COMMON_LIBRARY}" Eigen3::Eigen Boost::headers)

add_executable(vtkcsg
  vtkcsg.cxx
  vtkcsgBoolean.cxx
  vtkcsgCrop.cxx
  vtkcsgGLScene.cxx
  vtkcsgMesh.cxx
  vtkcsgOffscreenMasks.cxx
  vtkcsgOptimize.cxx
  vtkcsgRender.cxx
  vtkcsgScene.cxx
  vtkcsgSceneIO.cxx
  vtkcsgSurface.cxx
  vtkcsgViews.cxx
  vtkcsgView.cxx
  vtkcsgVisualHull.cxx)
# RequireDisplay opens the X display itself: VTK's X window aborts without one.
find_package(X11 REQUIRED)
target_link_libraries(vtkcsg
  PRIVATE
    vtkcsgFiles
    vtkCSG::FiltersBoolean
    vtkCSG::FiltersCSGTree
    vtkCSG::FiltersPointCloud
    vtkCSG::FiltersVisualHull
    vtkCSG::RenderingCSG
    csgKernel
    csgTreeKernel
    csgVisualHullKernel
    nlohmann_json::nlohmann_json
    VTK::CommonCore
    VTK::CommonDataModel
    VTK::FiltersCore
    VTK::IOGeometry
    VTK::IOImage
    VTK::IOPLY
    VTK::IOXML
    VTK::RenderingCore
    VTK::RenderingOpenGL2
    VTK::InteractionStyle
    VTK::RenderingUI
    VTK::glew
    X11::X11)
# The factory overrides that make vtkRenderWindow an OpenGL window (views renders masks, render
# and view draw scenes) and vtkRenderWindowInteractor an X one (view).
vtk_module_autoinit(TARGETS vtkcsg MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle VTK::RenderingUI)
if (BUILD_TESTING)
  add_subdirectory(Testing)
endif ()
