# The ParaView branch of the top-level CMakeLists (VTKCSG_BUILD_PARAVIEW_PLUGIN): the kernels,
# then ParaView 5.11 with the workarounds its Debian CMake package needs, then the plugin.
include(GNUInstallDirs)
include(Testing/CMake/vtkCSGTesting.cmake) # labels of the plugin's tests
include(CMake/vtkCSGKernel.cmake)

# The VTK-free kernels, as in the main build: the modules link them.
add_subdirectory(Filters/Boolean/Kernel)
add_subdirectory(Filters/Boolean/Volumetric)
add_subdirectory(Filters/CSGTree/Kernel)
add_subdirectory(Rendering/CSG/Kernel)
add_subdirectory(Common)

find_path(ParaView_DIR paraview-config.cmake
  PATH_SUFFIXES "lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/paraview-5.11"
  REQUIRED)

# Debian's exported Python targets point at files of python3-paraview, which conflicts with
# python3-vtk9: an export file skips its set when all of its targets exist already.
foreach (export IN ITEMS vtk/VTKPython ParaViewPython ParaViewTools)
  file(STRINGS "${ParaView_DIR}/${export}-targets.cmake" line REGEX "_cmake_expected_target IN ITEMS")
  string(REGEX REPLACE ".* IN ITEMS ([^)]*)\\).*" "\\1" targets "${line}")
  separate_arguments(targets)
  foreach (target IN LISTS targets)
    add_library("${target}" INTERFACE IMPORTED)
  endforeach ()
endforeach ()

# Components keep the config from asking for Qt's development packages.
find_package(ParaView 5.11 REQUIRED COMPONENTS RemotingCore RemotingServerManager RemotingViews)

# paraview-dev ships no wrapping hierarchies, so the client-server wrappers would come out empty:
# VTK 9.1's (libvtk9-dev) describe the classes the two versions share.
file(GLOB vtkcsg_vtk_hierarchies "/usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/vtk/hierarchy/VTK/vtk*-hierarchy.txt")
if (NOT vtkcsg_vtk_hierarchies)
  message(FATAL_ERROR "The plugin needs VTK 9.1's wrapping hierarchies: install libvtk9-dev.")
endif ()
foreach (hierarchy IN LISTS vtkcsg_vtk_hierarchies)
  string(REGEX REPLACE ".*/vtk(.*)-hierarchy\\.txt$" "VTK::\\1" module "${hierarchy}")
  if (TARGET "${module}")
    set_property(TARGET "${module}" PROPERTY INTERFACE_vtk_module_hierarchy "${hierarchy}")
  endif ()
endforeach ()
# ParaView's own modules (and VTK 9.2's new ones) have none at all: they get generated ones,
# empty but for the ParaView classes that the plugin's classes derive from, with the chain of
# their VTK superclasses (a hierarchy file holds its dependencies' too).
set(vtkcsg_hierarchy_directory "${CMAKE_BINARY_DIR}/hierarchy")
set(vtkcsg_empty_hierarchy "")
file(READ "/usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/vtk/hierarchy/VTK/vtkViewsCore-hierarchy.txt"
  vtkcsg_remoting_views_hierarchy)
string(APPEND vtkcsg_remoting_views_hierarchy
  "vtkPVDataRepresentation : vtkDataRepresentation ; vtkPVDataRepresentation.h ; vtkRemotingViews\n")
foreach (hierarchy IN ITEMS remoting_views empty)
  # Written only when changed, so that a reconfigure does not rewrap everything.
  file(WRITE "${vtkcsg_hierarchy_directory}/${hierarchy}.txt.new" "${vtkcsg_${hierarchy}_hierarchy}")
  file(COPY_FILE "${vtkcsg_hierarchy_directory}/${hierarchy}.txt.new"
    "${vtkcsg_hierarchy_directory}/${hierarchy}-hierarchy.txt" ONLY_IF_DIFFERENT)
endforeach ()
file(GLOB vtkcsg_module_properties "${ParaView_DIR}/*-vtk-module-properties.cmake"
  "${ParaView_DIR}/vtk/*-vtk-module-properties.cmake")
foreach (properties IN LISTS vtkcsg_module_properties)
  file(STRINGS "${properties}" lines REGEX "PROPERTY \"INTERFACE_vtk_module_hierarchy\"")
  foreach (line IN LISTS lines)
    string(REGEX REPLACE "^set_property\\(TARGET \"([^\"]+)\".*" "\\1" module "${line}")
    if (NOT TARGET "${module}")
      continue ()
    endif ()
    get_property(hierarchy TARGET "${module}" PROPERTY INTERFACE_vtk_module_hierarchy)
    if (NOT EXISTS "${hierarchy}")
      set(hierarchy "${vtkcsg_hierarchy_directory}/empty-hierarchy.txt")
      if (module STREQUAL "ParaView::RemotingViews")
        set(hierarchy "${vtkcsg_hierarchy_directory}/remoting_views-hierarchy.txt")
      endif ()
      set_property(TARGET "${module}" PROPERTY INTERFACE_vtk_module_hierarchy "${hierarchy}")
    endif ()
  endforeach ()
endforeach ()

# Not include(CTest): BUILD_TESTING stays unset, so the kernels' tests (the main build's) are
# not built again; ctest runs the plugin's pvbatch tests.
enable_testing()

paraview_plugin_scan(
  PLUGIN_FILES      "${CMAKE_CURRENT_LIST_DIR}/paraview.plugin"
  PROVIDES_PLUGINS  vtkcsg_plugins
  ENABLE_BY_DEFAULT ON)
paraview_plugin_build(
  PLUGINS              ${vtkcsg_plugins}
  RUNTIME_DESTINATION  "${CMAKE_INSTALL_BINDIR}"
  LIBRARY_DESTINATION  "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_SUBDIRECTORY "paraview-5.11/plugins")
