# Python: every vtkCSG module as a module of the package `vtkcsg`, which Debian's
# /usr/bin/python3 imports next to `vtkmodules`. Build tree:
#   PYTHONPATH=<build>/lib/python3/dist-packages /usr/bin/python3
# Debian's interpreter, the one with vtkmodules: another python3 may come first on PATH.
set(Python3_EXECUTABLE "/usr/bin/python3" CACHE FILEPATH "Python interpreter that has vtkmodules")
find_package(VTK REQUIRED COMPONENTS Python WrappingPythonCore)
# VTK::Python, imported at the top level, links Python's targets found here: make them seen.
foreach (target IN ITEMS Python3::Module Python3::Python)
  if (TARGET ${target})
    set_target_properties(${target} PROPERTIES IMPORTED_GLOBAL TRUE)
  endif ()
endforeach ()

vtk_module_python_default_destination(vtkcsg_python_destination)
vtk_module_wrap_python(
  MODULES             ${vtkcsg_modules}
  TARGET              vtkCSG::vtkcsgpython
  WRAPPED_MODULES     vtkcsg_wrapped_modules
  PYTHON_PACKAGE      vtkcsg
  MODULE_DESTINATION  "${vtkcsg_python_destination}"
  # A RUNPATH from the package to the libraries, relative, so any install prefix works.
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  CMAKE_DESTINATION   "${CMAKE_INSTALL_LIBDIR}/cmake/vtkCSG"
  BUILD_STATIC        OFF)

# _vtk_classes.py imports every wrapped module's classes; __init__.py is the pip package's
# (Wrapping/PythonKernel), which imports them where present, so that both packages named vtkcsg
# share one name: either alone, or both on sys.path as one package.
set(vtkcsg_python_imports "")
foreach (module IN LISTS vtkcsg_wrapped_modules)
  vtk_module_get_property("${module}" PROPERTY INTERFACE_vtk_module_library_name VARIABLE name)
  string(APPEND vtkcsg_python_imports "from .${name} import *\n")
endforeach ()
set(vtkcsg_package "${CMAKE_BINARY_DIR}/${vtkcsg_python_destination}/vtkcsg")
configure_file(vtkcsg/_vtk_classes.py.in "${vtkcsg_package}/_vtk_classes.py" @ONLY)
configure_file("${PROJECT_SOURCE_DIR}/Wrapping/PythonKernel/vtkcsg/__init__.py"
  "${vtkcsg_package}/__init__.py" COPYONLY)
install(FILES "${vtkcsg_package}/__init__.py" "${vtkcsg_package}/_vtk_classes.py"
  DESTINATION "${vtkcsg_python_destination}/vtkcsg"
  COMPONENT   python)

if (BUILD_TESTING)
  add_subdirectory(Testing)
  add_subdirectory("${PROJECT_SOURCE_DIR}/Examples/Python" "${CMAKE_BINARY_DIR}/Examples/Python")
endif ()
