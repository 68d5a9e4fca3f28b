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
  set_tests_properties(Install.Wheel PROPERTIES LABELS install ENVIRONMENT
    "PATH=${vtkcsg_pip_path}:$ENV{PATH}")
else ()
  vtkcsg_add_skipped_test(Install.PipPackage "no python3 on PATH")
  vtkcsg_add_skipped_test(Install.Wheel "no python3 on PATH")
endif ()
