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
  vtkcsgPCDFileCheck.cxx vtkcsgPLYFileCheck.cxx vtkcsgVTPFileCheck.cxx)
target_include_directories(vtkcsgFiles PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_include_directories(vtkcsgFiles SYSTEM PRIVATE "${PCL_INCLUDE_DIR}")
target_link_libraries(vtkcsgFiles
  PUBLIC csgKernel VTK::CommonCore VTK::CommonDataModel
  PRIVATE VTK::FiltersCore VTK::IOGeometry VTK::IOLegacy VTK::IOPLY VTK::IOXML VTK::IOXMLParser
    "${PCL_IO_LIBRARY}" "${PCL_COMMON_LIBRARY}" Eigen3::Eigen Boost::headers)

# Each command is a module of its own, which `vtkcsg` loads when it is named: a process then
# maps the libraries of one command, not those of all (the visual hull's OpenCV alone brings
# GDAL and 139 libraries), and start-up is mostly the dynamic linker's symbol lookup, which
# grows with the number of libraries mapped.
# The build tree lays them out as the install does (bin/, lib/vtkcsg/), so one path relative
# to the executable serves both.
set(vtkcsg_command_destination "${CMAKE_INSTALL_LIBDIR}/vtkcsg")
file(RELATIVE_PATH vtkcsg_command_path "/prefix/${CMAKE_INSTALL_BINDIR}"
  "/prefix/${vtkcsg_command_destination}")
add_executable(vtkcsg vtkcsg.cxx)
target_compile_definitions(vtkcsg PRIVATE "VTKCSG_COMMAND_PATH=\"${vtkcsg_command_path}\"")
target_link_libraries(vtkcsg PRIVATE ${CMAKE_DL_LIBS})
install(TARGETS vtkcsg RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}" COMPONENT runtime)

# Code more than one command shares.
add_library(vtkcsgSceneFiles STATIC vtkcsgSceneIO.cxx)
target_link_libraries(vtkcsgSceneFiles
  PUBLIC vtkcsgFiles vtkCSG::FiltersCSGTree nlohmann_json::nlohmann_json VTK::CommonCore)
# RequireDisplay opens the X display itself: VTK's X window aborts without one.
find_package(X11 REQUIRED)
add_library(vtkcsgDrawing STATIC vtkcsgGLScene.cxx)
target_link_libraries(vtkcsgDrawing
  PUBLIC vtkcsgSceneFiles vtkCSG::RenderingCSG csgTreeKernel VTK::RenderingCore
    VTK::RenderingOpenGL2 VTK::glew X11::X11)
set_target_properties(vtkcsgFiles vtkcsgSceneFiles vtkcsgDrawing
  PROPERTIES POSITION_INDEPENDENT_CODE ON)

# vtkcsg_add_command(NAME SOURCE [SOURCES more...] LIBRARIES... [AUTOINIT VTK modules...]): the
# module vtkcsg-NAME, whose vtkcsgRunCommand (vtkcsgCommandEntry.cxx) runs the command SOURCE
# defines (vtkcsgCrop.cxx: RunCrop).
function (vtkcsg_add_command name source)
  cmake_parse_arguments(PARSE_ARGV 2 arg "" "" "SOURCES;LIBRARIES;AUTOINIT")
  get_filename_component(stem "${source}" NAME_WE) # vtkcsgVisualHull: RunVisualHull
  string(REPLACE "vtkcsg" "Run" function "${stem}")
  set(target "vtkcsg-${name}")
  add_library(${target} MODULE vtkcsgCommandEntry.cxx ${source} ${arg_SOURCES})
  set_target_properties(${target} PROPERTIES
    PREFIX ""
    LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${vtkcsg_command_destination}"
    INSTALL_RPATH "$ORIGIN/..") # the libraries, one folder up
  target_compile_definitions(${target} PRIVATE "VTKCSG_COMMAND=${function}")
  # Only the libraries the command calls into are mapped.
  target_link_options(${target} PRIVATE "LINKER:--as-needed")
  target_link_libraries(${target} PRIVATE ${arg_LIBRARIES})
  if (arg_AUTOINIT)
    vtk_module_autoinit(TARGETS ${target} MODULES ${arg_AUTOINIT})
  endif ()
  add_dependencies(vtkcsg ${target})
  install(TARGETS ${target}
    LIBRARY DESTINATION "${vtkcsg_command_destination}" COMPONENT runtime)
endfunction ()

vtkcsg_add_command(boolean vtkcsgBoolean.cxx
  LIBRARIES vtkcsgFiles vtkCSG::FiltersBoolean csgKernel nlohmann_json::nlohmann_json
    VTK::FiltersCore)
vtkcsg_add_command(scene vtkcsgScene.cxx LIBRARIES vtkcsgSceneFiles)
vtkcsg_add_command(optimize vtkcsgOptimize.cxx LIBRARIES vtkcsgSceneFiles)
vtkcsg_add_command(mesh vtkcsgMesh.cxx
  LIBRARIES vtkcsgFiles vtkcsgSceneFiles VTK::FiltersCore)
vtkcsg_add_command(crop vtkcsgCrop.cxx
  LIBRARIES vtkcsgFiles vtkcsgSceneFiles)
vtkcsg_add_command(surface vtkcsgSurface.cxx
  LIBRARIES vtkcsgFiles vtkcsgSceneFiles vtkCSG::FiltersPointCloud VTK::FiltersCore)
vtkcsg_add_command(visualhull vtkcsgVisualHull.cxx
  LIBRARIES vtkcsgFiles vtkCSG::FiltersVisualHull nlohmann_json::nlohmann_json
    VTK::FiltersCore)
# The factory overrides that make vtkRenderWindow an OpenGL window (views renders masks, render
# and view draw scenes) and vtkRenderWindowInteractor an X one (view).
vtkcsg_add_command(views vtkcsgViews.cxx SOURCES vtkcsgOffscreenMasks.cxx
  LIBRARIES vtkcsgFiles csgVisualHullKernel csgKernel VTK::RenderingCore VTK::RenderingOpenGL2
    VTK::IOImage
  AUTOINIT VTK::RenderingOpenGL2)
vtkcsg_add_command(render vtkcsgRender.cxx
  LIBRARIES vtkcsgDrawing VTK::IOImage VTK::IOXML
  AUTOINIT VTK::RenderingOpenGL2)
vtkcsg_add_command(view vtkcsgView.cxx
  LIBRARIES vtkcsgDrawing VTK::IOImage VTK::InteractionStyle VTK::RenderingUI
  AUTOINIT VTK::RenderingOpenGL2 VTK::InteractionStyle VTK::RenderingUI)
if (BUILD_TESTING)
  add_subdirectory(Testing)
endif ()
