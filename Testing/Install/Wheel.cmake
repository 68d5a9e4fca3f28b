# cmake -DSOURCE=<checkout> -DWORK=<folder> -P Wheel.cmake
# Scripts/build-wheel.sh, then the repaired wheel alone (no build tree, no compiler step) into a
# fresh venv, where the package's pytest suite runs.
include("${CMAKE_CURRENT_LIST_DIR}/RunStep.cmake")

file(REMOVE_RECURSE "${WORK}/wheelhouse" "${WORK}/venv")
run("Scripts/build-wheel.sh" "${CMAKE_COMMAND}" -E env "WHEEL_VENV=${WORK}/tools"
  bash "${SOURCE}/Scripts/build-wheel.sh" "${WORK}/wheelhouse")
string(STRIP "${out}" wheel)
if (NOT wheel MATCHES "manylinux_[0-9_]+x86_64[.]whl$")
  message(FATAL_ERROR "no manylinux wheel: '${wheel}'")
endif ()
run("venv" python3 -m venv "${WORK}/venv")
set(pip "${WORK}/venv/bin/python" -m pip --disable-pip-version-check)
run("the test's own packages" ${pip} install --quiet pytest manifold3d numpy)
execute_process(COMMAND ${pip} install --quiet pyvista RESULT_VARIABLE pyvista)
message(STATUS "pip install pyvista: ${pyvista}")
run("pip install of the wheel" ${pip} install --quiet --no-index --no-deps "${wheel}")
run("pytest" "${CMAKE_COMMAND}" -E chdir "${WORK}/venv" "${WORK}/venv/bin/python" -m pytest -q
  -p no:cacheprovider "${SOURCE}/Wrapping/PythonKernel/Testing")
message(STATUS "${out}")
