# `vtkcsg`: the command line, one source file per subcommand.
find_package(nlohmann_json 3 REQUIRED)
# `view`'s interactor style reaches VTK::mpi (through FiltersExtraction and ParallelDIY), whose
# MPI::MPI_C must be visible where the top level imported VTK: hence GLOBAL.
find_package(MPI REQUIRED COMPONENTS C GLOBAL)

# Mesh files in and out, checked before VTK's readers trust them, and the messages: also
# linked by the mesh-file fuzz target (Testing/Fuzz).
add_library(vtkcsgFiles STATIC
  vtkcsgMeshFileCheck.cxx vtkcsgVTPFileCheck.cxx vtkcsgMeshIO.cxx vtkcsgMessages.cxx)
target_include_directories(vtkcsgFiles PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(vtkcsgFiles
  PUBLIC csgKernel VTK::CommonCore VTK::CommonDataModel
  PRIVATE VTK::FiltersCore VTK::IOGeometry VTK::IOPLY VTK::IOXML VTK::IOXMLParser)

add_executable(vtkcsg
  vtkcsg.cxx
  vtkcsgBoolean.cxx
  vtkcsgGLScene.cxx
  vtkcsgMesh.cxx
  vtkcsgOffscreenMasks.cxx
  vtkcsgOptimize.cxx
  vtkcsgRender.cxx
  vtkcsgScene.cxx
  vtkcsgSceneIO.cxx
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
