# pvbatch runs the plugin in ParaView's own VTK; its Python package comes from python3-paraview,
# extracted (not installed: it would remove libvtk9-dev) by Scripts/build-paraview-plugin.sh.
find_program(VTKCSG_PVBATCH pvbatch REQUIRED)
find_program(VTKCSG_MPIRUN mpirun REQUIRED)
set(VTKCSG_PARAVIEW_PYTHONPATH "${CMAKE_BINARY_DIR}/python3-paraview/usr/lib/python3/dist-packages"
  CACHE PATH "dist-packages of the extracted python3-paraview")

set(plugin "$<TARGET_FILE:vtkCSG>")
set(script "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestPlugin.py")
set(serial "${CMAKE_CURRENT_BINARY_DIR}/serial.json")
add_test(NAME paraview.TestPlugin
  COMMAND "${VTKCSG_PVBATCH}" "${script}" "${plugin}" "${serial}")
set_tests_properties(paraview.TestPlugin PROPERTIES FIXTURES_SETUP paraview_serial)
# On 2 ranks ParaView asks each rank for its piece; the global result must be the serial one.
add_test(NAME paraview.TestPluginMPI2
  COMMAND "${VTKCSG_MPIRUN}" --allow-run-as-root -np 2
    "${VTKCSG_PVBATCH}" "${script}" "${plugin}" "${CMAKE_CURRENT_BINARY_DIR}/mpi2.json" "${serial}")
set_tests_properties(paraview.TestPluginMPI2 PROPERTIES FIXTURES_REQUIRED paraview_serial PROCESSORS 2)

# The representation draws with OpenGL: under an X server of its own, shared by the ranks.
find_program(VTKCSG_XVFB_RUN xvfb-run REQUIRED)
set(xvfb "${VTKCSG_XVFB_RUN}" -a -s "-noreset -screen 0 1280x1024x24")
set(script "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestRepresentation.py")
set(serial "${CMAKE_CURRENT_BINARY_DIR}/representation-serial.json")
add_test(NAME paraview.TestRepresentation
  COMMAND ${xvfb} "${VTKCSG_PVBATCH}" "${script}" "${plugin}" "${serial}")
set_tests_properties(paraview.TestRepresentation PROPERTIES FIXTURES_SETUP paraview_representation)
# On 2 ranks the composited image must be the serial one.
add_test(NAME paraview.TestRepresentationMPI2
  COMMAND ${xvfb} "${VTKCSG_MPIRUN}" --allow-run-as-root -np 2 "${VTKCSG_PVBATCH}" "${script}"
    "${plugin}" "${CMAKE_CURRENT_BINARY_DIR}/representation-mpi2.json" "${serial}")
set_tests_properties(paraview.TestRepresentationMPI2 PROPERTIES
  FIXTURES_REQUIRED paraview_representation PROCESSORS 2)
# Surface cell selection: the mapper draws the hardware selector's passes.
add_test(NAME paraview.TestRepresentationSelection
  COMMAND ${xvfb} "${VTKCSG_PVBATCH}" "${script}" "${plugin}"
    "${CMAKE_CURRENT_BINARY_DIR}/representation-selection.json" --select)

set_tests_properties(paraview.TestPlugin paraview.TestPluginMPI2 paraview.TestRepresentation
    paraview.TestRepresentationMPI2 paraview.TestRepresentationSelection PROPERTIES
  ENVIRONMENT "PYTHONPATH=${VTKCSG_PARAVIEW_PYTHONPATH}"
  # Errors of any rank (vtkErrorMacro, Python tracebacks) fail the test, as a wrong result does.
  FAIL_REGULAR_EXPRESSION "ERR\\||Traceback"
  TIMEOUT 300)
set_tests_properties(paraview.TestRepresentation paraview.TestRepresentationMPI2
  paraview.TestRepresentationSelection PROPERTIES LABELS gl)
vtkcsg_label_tests(paraview)
