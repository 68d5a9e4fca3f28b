# vtkcsg_add_kernel(TARGET EXPORT_NAME SOURCES...): one of the VTK-free kernels, a shared
# library of its own that the modules, the CLI and the tests all link (one copy in a process),
# installed with its headers beside the modules' and exported as vtkCSG::<EXPORT_NAME>. The
# ParaView plugin's build makes the same kernels for itself and installs none of them.
# With VTKCSG_KERNELS_STATIC (the Python wheel's build) they are static, inside the one
# extension module, and installed nowhere.
function (vtkcsg_add_kernel target export_name)
  if (VTKCSG_KERNELS_STATIC)
    add_library(${target} STATIC ${ARGN})
    set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  else ()
    add_library(${target} SHARED ${ARGN})
  endif ()
  target_include_directories(${target} PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>"
    "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
  target_compile_features(${target} PUBLIC cxx_std_17)
  set_target_properties(${target} PROPERTIES
    EXPORT_NAME ${export_name}
    OUTPUT_NAME vtkCSG${export_name})
  if (NOT VTKCSG_BUILD_PARAVIEW_PLUGIN AND NOT VTKCSG_KERNELS_STATIC)
    install(TARGETS ${target} EXPORT vtkCSG
      LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}" COMPONENT runtime)
    file(GLOB headers "${CMAKE_CURRENT_SOURCE_DIR}/csg*.h")
    install(FILES ${headers} DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}" COMPONENT development)
  endif ()
endfunction ()
