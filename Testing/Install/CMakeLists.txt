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

# `pip install <checkout>` into a fresh venv of the python3 on PATH (not Debian's, which holds
# the VTK wrapping): the kernels' package builds with scikit-build-core and nanobind from PyPI,
# and its pytest suite passes there against manifold3d (and with PyVista where pip gets it).
find_program(VTKCSG_PIP_PYTHON python3 NAMES_PER_DIR)
if (VTKCSG_PIP_PYTHON)
  get_filename_component(vtkcsg_pip_path "${VTKCSG_PIP_PYTHON}" DIRECTORY)
  add_test(NAME Install.PipPackage
    COMMAND "${CMAKE_COMMAND}" "-DPYTHON=${VTKCSG_PIP_PYTHON}" "-DSOURCE=${PROJECT_SOURCE_DIR}"
      "-DVENV=${CMAKE_CURRENT_BINARY_DIR}/pip-venv"
      -P "${CMAKE_CURRENT_SOURCE_DIR}/PipPackage.cmake")
  set_tests_properties(Install.PipPackage PROPERTIES LABELS install)
  # The self-contained wheel (Scripts/build-wheel.sh, auditwheel) alone in a fresh venv.
  add_test(NAME Install.Wheel
    COMMAND "${CMAKE_COMMAND}" "-DSOURCE=${PROJECT_SOURCE_DIR}"
      "-DWORK=${CMAKE_CURRENT_BINARY_DIR}/wheel" -P "${CMAKE_CURRENT_SOURCE_DIR}/Wheel.cmake")
  set_tests_properties(Install.Wheel PROPERTIES LABELS install FIXTURES_SETUP vtkcsg_wheel
    ENVIRONMENT "PATH=${vtkcsg_pip_path}:$ENV{PATH}")
else ()
  vtkcsg_add_skipped_test(Install.PipPackage "no python3 on PATH")
  vtkcsg_add_skipped_test(Install.Wheel "no python3 on PATH")
endif ()

# The two packages named vtkcsg in one interpreter: that wheel in a venv of Debian's python3
# with the build's VTK-wrapped package on sys.path, before and after it (one package, both APIs).
function (vtkcsg_python_version python variable)
  execute_process(COMMAND "${python}" -c "import sys; print(*sys.version_info[:2], sep='.')"
    OUTPUT_VARIABLE version OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(${variable} "${version}" PARENT_SCOPE)
endfunction ()
if (VTKCSG_PIP_PYTHON AND VTKCSG_WRAP_PYTHON)
  vtkcsg_python_version("${VTKCSG_PIP_PYTHON}" vtkcsg_wheel_python)
  vtkcsg_python_version("${Python3_EXECUTABLE}" vtkcsg_debian_python)
endif ()
if (NOT VTKCSG_PIP_PYTHON OR NOT VTKCSG_WRAP_PYTHON)
  vtkcsg_add_skipped_test(Install.Coexist "no python3 on PATH, or VTKCSG_WRAP_PYTHON off")
elseif (NOT vtkcsg_wheel_python STREQUAL vtkcsg_debian_python)
  vtkcsg_add_skipped_test(Install.Coexist
    "the wheel is for Python ${vtkcsg_wheel_python}, ${Python3_EXECUTABLE} is ${vtkcsg_debian_python}")
else ()
  vtk_module_python_default_destination(vtkcsg_python_destination)
  add_test(NAME Install.Coexist
    COMMAND "${CMAKE_COMMAND}" "-DPYTHON=${Python3_EXECUTABLE}"
      "-DWHEELHOUSE=${CMAKE_CURRENT_BINARY_DIR}/wheel/wheelhouse"
      "-DPACKAGES=${CMAKE_BINARY_DIR}/${vtkcsg_python_destination}"
      "-DVENV=${CMAKE_CURRENT_BINARY_DIR}/coexist-venv"
      -P "${CMAKE_CURRENT_SOURCE_DIR}/Coexist.cmake")
  set_tests_properties(Install.Coexist PROPERTIES LABELS "install;python"
    FIXTURES_REQUIRED vtkcsg_wheel)
endif ()
