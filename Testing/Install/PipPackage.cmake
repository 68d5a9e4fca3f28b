# cmake -DPYTHON=<python3> -DSOURCE=<checkout> -DVENV=<new venv> -P PipPackage.cmake
include("${CMAKE_CURRENT_LIST_DIR}/RunStep.cmake")

file(REMOVE_RECURSE "${VENV}")
run("venv" "${PYTHON}" -m venv "${VENV}")
set(pip "${VENV}/bin/python" -m pip --disable-pip-version-check)
run("the test's own packages" ${pip} install --quiet pytest manifold3d numpy)
# PyVista (and the vtk wheel it brings) where pip can get it: its test skips otherwise.
execute_process(COMMAND ${pip} install --quiet pyvista RESULT_VARIABLE pyvista)
message(STATUS "pip install pyvista: ${pyvista}")
run("pip install of the checkout" ${pip} install --quiet "${SOURCE}")
# From the venv, not the checkout: the installed package is the one imported.
run("pytest" "${CMAKE_COMMAND}" -E chdir "${VENV}" "${VENV}/bin/python" -m pytest -q
  -p no:cacheprovider "${SOURCE}/Wrapping/PythonKernel/Testing")
message(STATUS "${out}")
