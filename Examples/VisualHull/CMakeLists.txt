# The visual hull example, in C++ and Python; each runs as a smoke test on Data/VisualHull.
add_executable(VisualHullExample visual_hull.cxx)
target_link_libraries(VisualHullExample
  PRIVATE
    vtkCSG::FiltersVisualHull
    VTK::CommonCore
    VTK::CommonDataModel
    VTK::FiltersCore
    VTK::IOGeometry)

if (BUILD_TESTING)
  set(torus8 "${PROJECT_SOURCE_DIR}/Data/VisualHull/torus8/cameras.json")
  add_test(NAME Examples.VisualHull.Cxx
    COMMAND VisualHullExample "${torus8}" torus8-hull.stl
    WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
  set_tests_properties(Examples.VisualHull.Cxx PROPERTIES LABELS vtk)
  # Where Wrapping/Python put the package, when it is built.
  if (TARGET vtkCSGFiltersVisualHullPython)
    get_directory_property(python_destination
      DIRECTORY "${PROJECT_SOURCE_DIR}/Wrapping/Python" DEFINITION vtkcsg_python_destination)
    add_test(NAME Examples.VisualHull.Python
      COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/visual_hull.py" "${torus8}"
        torus8-hull-py.stl
      WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
    set_tests_properties(Examples.VisualHull.Python
      PROPERTIES ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${python_destination}" LABELS python)
  endif ()
endif ()
