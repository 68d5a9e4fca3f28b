# VTK adapters' shared conversions (header-only): linked privately by each module.
add_library(vtkCSGDataConversion INTERFACE)
target_include_directories(vtkCSGDataConversion INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}")
