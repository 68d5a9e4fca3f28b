# The mould example, in C++ and Python; each runs as a test on the shared data's Stanford
# bunny scan (skipped when the data or an X server is not there: the picture needs OpenGL).
add_executable(MouldExample mould.cxx)
target_link_libraries(MouldExample
  PRIVATE
    vtkCSG::FiltersBoolean
    vtkCSG::FiltersPointCloud
    VTK::CommonCore
    VTK::CommonDataModel
    VTK::FiltersCore
    VTK::FiltersSources
    VTK::IOGeometry
    VTK::IOImage
    VTK::RenderingCore
    VTK::RenderingOpenGL2)
vtk_module_autoinit(TARGETS MouldExample MODULES VTK::RenderingOpenGL2)

if (BUILD_TESTING)
  set(scan "${PROJECT_SOURCE_DIR}/../shared/data/meshes/common-3d-test-models/stanford-bunny.obj")
  find_program(XVFB_RUN xvfb-run)
  set(tests Examples.Mould.Cxx)
  if (TARGET vtkCSGFiltersPointCloudPython)
    list(APPEND tests Examples.Mould.Python)
  endif ()
  if (NOT EXISTS "${scan}" OR NOT XVFB_RUN)
    foreach (test IN LISTS tests)
      vtkcsg_add_skipped_test(${test} "the shared data's stanford-bunny.obj or xvfb-run not found")
    endforeach ()
  else ()
    set(xvfb "${XVFB_RUN}" -a -s "-noreset -screen 0 640x480x24")
    add_test(NAME Examples.Mould.Cxx
      COMMAND ${xvfb} $<TARGET_FILE:MouldExample> "${scan}" bunny
      WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
    if (TARGET vtkCSGFiltersPointCloudPython)
      get_directory_property(python_destination
        DIRECTORY "${PROJECT_SOURCE_DIR}/Wrapping/Python" DEFINITION vtkcsg_python_destination)
      add_test(NAME Examples.Mould.Python
        COMMAND ${xvfb} /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/mould.py" "${scan}" bunny-py
        WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
      set_tests_properties(Examples.Mould.Python
        PROPERTIES ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${python_destination}")
    endif ()
  endif ()
  set_tests_properties(Examples.Mould.Cxx PROPERTIES LABELS "vtk;gl")
  if (TARGET vtkCSGFiltersPointCloudPython)
    set_tests_properties(Examples.Mould.Python PROPERTIES LABELS "python;gl")
  endif ()
endif ()
