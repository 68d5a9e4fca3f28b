# cmake -DBUILD=<build dir> -DPREFIX=<prefix> -DWORK=<consumer build dir> -DSOURCE=<Consumer>
#   -DGENERATOR=<generator> -DCOMPILER=<c++> -P FindPackage.cmake
include("${CMAKE_CURRENT_LIST_DIR}/RunStep.cmake")

file(REMOVE_RECURSE "${PREFIX}" "${WORK}")
run("cmake --install" "${CMAKE_COMMAND}" --install "${BUILD}" --prefix "${PREFIX}")
foreach (file IN ITEMS lib/cmake/vtkCSG/vtkCSGConfig.cmake lib/cmake/vtkCSG/vtkCSGConfigVersion.cmake
    bin/vtkcsg)
  if (NOT EXISTS "${PREFIX}/${file}")
    message(FATAL_ERROR "the install has no ${file}")
  endif ()
endforeach ()

# Only the prefix: nothing of the build tree may be found or loaded.
run("configuring the outside project" "${CMAKE_COMMAND}" -S "${SOURCE}" -B "${WORK}"
  -G "${GENERATOR}" "-DCMAKE_CXX_COMPILER=${COMPILER}" -DCMAKE_BUILD_TYPE=Release
  "-DCMAKE_PREFIX_PATH=${PREFIX}" "-DvtkCSG_DIR=${PREFIX}/lib/cmake/vtkCSG")
run("building the outside project" "${CMAKE_COMMAND}" --build "${WORK}")
run("ldd" ldd "${WORK}/consumer")
string(FIND "${out}" "${BUILD}/lib/" inBuild)
if (NOT inBuild EQUAL -1)
  message(FATAL_ERROR "the outside project loads libraries of the build tree:\n${out}")
endif ()
run("the outside project" "${WORK}/consumer")
message(STATUS "${out}")

# The installed command line, its modules found from its own place.
run("the installed vtkcsg boolean" "${PREFIX}/bin/vtkcsg" boolean --case sphere-sphere
  -o "${WORK}/union.vtp")
run("the installed vtkcsg crop --help" "${PREFIX}/bin/vtkcsg" crop --help)
if (NOT EXISTS "${WORK}/union.vtp")
  message(FATAL_ERROR "the installed vtkcsg boolean wrote nothing")
endif ()
