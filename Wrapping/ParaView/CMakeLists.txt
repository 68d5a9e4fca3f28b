# The plugin only maps: the classes are the vtkCSG modules, built here against ParaView's VTK.
paraview_add_plugin(vtkCSG
  REQUIRED_ON_SERVER
  VERSION            "1.0"
  MODULES            vtkCSG::FiltersBoolean vtkCSG::FiltersCSGTree vtkCSG::RenderingCSG
                     vtkCSG::ParaViewRepresentation
  MODULE_FILES       "${PROJECT_SOURCE_DIR}/Filters/Boolean/vtk.module"
                     "${PROJECT_SOURCE_DIR}/Filters/CSGTree/vtk.module"
                     "${PROJECT_SOURCE_DIR}/Rendering/CSG/vtk.module"
                     # ParaView-only: the render view's representation of vtkCSGTree.
                     "${CMAKE_CURRENT_SOURCE_DIR}/Representation/vtk.module"
  SERVER_MANAGER_XML vtkCSG.xml
  # The modules' C++ tests run in the main build.
  MODULE_ARGS        TEST_DIRECTORY_NAME NONE
  # Its documentation step needs Qt's xmlpatterns, which the build does not otherwise need.
  XML_DOCUMENTATION  OFF)

add_subdirectory(Testing)
