# cmake -DPYTHON=/usr/bin/python3 -DWHEELHOUSE=<Install.Wheel's> -DPACKAGES=<build's
#   lib/python3/dist-packages> -DVENV=<new venv> -P Coexist.cmake
# The pip wheel in a venv of Debian's python3 (its VTK and numpy seen), then coexist.py with the
# CMake build's package before and after it on sys.path.
include("${CMAKE_CURRENT_LIST_DIR}/RunStep.cmake")

file(REMOVE_RECURSE "${VENV}")
file(GLOB wheel "${WHEELHOUSE}/vtkcsg-*manylinux*.whl")
if (NOT wheel)
  message(FATAL_ERROR "no wheel in ${WHEELHOUSE}: Install.Wheel makes it")
endif ()
run("venv" "${PYTHON}" -m venv --system-site-packages "${VENV}")
run("pip install of the wheel" "${VENV}/bin/python" -m pip --disable-pip-version-check install
  --quiet --no-index --no-deps "${wheel}")
foreach (order IN ITEMS first last)
  run("coexist.py, the build's package ${order}" "${CMAKE_COMMAND}" -E chdir "${VENV}"
    "${VENV}/bin/python" "${CMAKE_CURRENT_LIST_DIR}/coexist.py" "${PACKAGES}" ${order})
  message(STATUS "${out}")
endforeach ()
