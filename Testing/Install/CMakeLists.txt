# An outside project against `cmake --install` into a fresh prefix: find_package(vtkCSG) finds
# the modules and kernels, a boolean through vtkNaryBooleanPolyDataFilter and a scene through
# the CSG tree kernel come out right, and the installed vtkcsg runs commands from its modules.
add_test(NAME Install.FindPackage
  COMMAND "${CMAKE_COMMAND}" "-DBUILD=${CMAKE_BINARY_DIR}"
    "-DPREFIX=${CMAKE_CURRENT_BINARY_DIR}/prefix" "-DWORK=${CMAKE_CURRENT_BINARY_DIR}/consumer"
    "-DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/Consumer" "-DGENERATOR=${CMAKE_GENERATOR}"
    "-DCOMPILER=${CMAKE_CXX_COMPILER}"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/FindPackage.cmake")
set_tests_properties(Install.FindPackage PROPERTIES LABELS install)
