# Runs `vtkcsg` through RunVtkcsg.cmake, which checks the exit code, that a
# failure says so in one line on stderr, the statistics JSON, and what stdout says.
#
#   vtkcsg_add_cli_test(<name> ARGS <arg>... [FAIL <stderr substring>]
#     [STATS <file> [VOLUME <min> <max>] [KEYS <key>...]] [FILES <output>...]
#     [STDOUT <regex>...] [BUFFERS <test.vti> <reference.vti>] [BASELINE <image> <png>]
#     [DISPLAY] [SETUP <fixture>] [REQUIRES <fixture>...])
#
# BUFFERS compares the id buffers of two renders (PrimitiveId on 99.5% of the pixels, Depth
# to 1e-4 relative), BASELINE an image with a committed one of Data/Baseline (vtkImageDifference),
# both with vtkcsgCompareImages. DISPLAY runs under its own X server (xvfb-run).
set(vtkcsg_cli_work "${CMAKE_CURRENT_BINARY_DIR}/Work")
file(MAKE_DIRECTORY "${vtkcsg_cli_work}")

add_executable(vtkcsgCompareImages vtkcsgCompareImages.cxx)
target_link_libraries(vtkcsgCompareImages
  PRIVATE VTK::CommonCore VTK::CommonDataModel VTK::IOImage VTK::IOXML VTK::ImagingCore)
find_program(XVFB_RUN xvfb-run)

function (vtkcsg_add_cli_test name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "DISPLAY" "FAIL;STATS;SETUP"
    "ARGS;VOLUME;KEYS;FILES;STDOUT;BUFFERS;BASELINE;REQUIRES")
  if (arg_DISPLAY AND NOT XVFB_RUN)
    vtkcsg_add_skipped_test(CLI.${name} "xvfb-run not found: OpenGL needs an X server of its own")
    set_tests_properties(CLI.${name} PROPERTIES LABELS gl)
    return ()
  endif ()
  if (arg_BASELINE)
    list(GET arg_BASELINE 1 baseline)
    list(REMOVE_AT arg_BASELINE 1)
    list(APPEND arg_BASELINE "${CMAKE_CURRENT_SOURCE_DIR}/Data/Baseline/${baseline}")
  endif ()
  # A CMake list would be split into separate -D arguments; "^^" survives.
  foreach (list IN ITEMS ARGS VOLUME KEYS FILES STDOUT BUFFERS BASELINE)
    string(REPLACE ";" "^^" ${list} "${arg_${list}}")
  endforeach ()
  set(launcher)
  if (arg_DISPLAY)
    set(launcher "${XVFB_RUN}" -a -s "-noreset -screen 0 640x480x24")
  endif ()
  add_test(
    NAME CLI.${name}
    COMMAND ${launcher} "${CMAKE_COMMAND}"
      "-DVTKCSG=$<TARGET_FILE:vtkcsg>"
      "-DCOMPARE=$<TARGET_FILE:vtkcsgCompareImages>"
      "-DARGS=${ARGS}"
      "-DFAIL=${arg_FAIL}"
      "-DSTATS=${arg_STATS}"
      "-DVOLUME=${VOLUME}"
      "-DKEYS=${KEYS}"
      "-DFILES=${FILES}"
      "-DSTDOUT=${STDOUT}"
      "-DBUFFERS=${BUFFERS}"
      "-DBASELINE=${BASELINE}"
      -P "${CMAKE_CURRENT_SOURCE_DIR}/RunVtkcsg.cmake"
    WORKING_DIRECTORY "${vtkcsg_cli_work}")
  if (arg_DISPLAY)
    set_tests_properties(CLI.${name} PROPERTIES LABELS gl)
  endif ()
  if (arg_SETUP)
    set_tests_properties(CLI.${name} PROPERTIES FIXTURES_SETUP ${arg_SETUP})
  endif ()
  if (arg_REQUIRES)
    set_tests_properties(CLI.${name} PROPERTIES FIXTURES_REQUIRED "${arg_REQUIRES}")
  endif ()
endfunction ()

# Small inputs written at configure time: a unit tetrahedron (volume 1/6), and the
# same with one face missing.
set(tetrahedron_points "0 0 0\n1 0 0\n0 1 0\n0 0 1\n")
file(WRITE "${vtkcsg_cli_work}/tetrahedron.off"
  "OFF\n# unit tetrahedron, outward faces\n4 4 0\n${tetrahedron_points}3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n")
file(WRITE "${vtkcsg_cli_work}/open.off"
  "OFF\n4 3 0\n${tetrahedron_points}3 0 2 1\n3 0 1 3\n3 0 3 2\n")

vtkcsg_add_cli_test(Help ARGS --help)
vtkcsg_add_cli_test(BooleanHelp ARGS boolean --help)
vtkcsg_add_cli_test(UnknownOption ARGS boolean --case t1 --frobnicate FAIL "unknown option")
vtkcsg_add_cli_test(UnknownCase ARGS boolean --case t0 FAIL "unknown case")
# The floating-point kernel is gone: its options are unknown now.
vtkcsg_add_cli_test(FloatKernelGone ARGS boolean --case sphere-sphere --float FAIL "unknown option")
vtkcsg_add_cli_test(BadExpression
  ARGS boolean --case sphere-sphere -e "0 |" -o bad.stl FAIL "column")
vtkcsg_add_cli_test(ExpressionNamesMissingInput
  ARGS boolean -e "0 | 1" -o bad.off tetrahedron.off FAIL "over 1 input,")
vtkcsg_add_cli_test(MissingFile ARGS boolean -e 0 -o bad.off missing.off FAIL "missing.off")
vtkcsg_add_cli_test(OpenInput ARGS boolean -e 0 -o bad.off open.off FAIL "not closed")
vtkcsg_add_cli_test(OpenInputNamesVolumetric
  ARGS boolean -e 0 -o bad.off open.off FAIL "--volumetric")
# The volumetric boolean on the sphere-sphere case: the exact kernel's volume (1.99051) within
# 2 %, the voxel and the error estimate in the figures.
vtkcsg_add_cli_test(VolumetricSphereSphere
  ARGS boolean --case sphere-sphere --volumetric auto -o sphere-sphere-volumetric.ply
    --stats sphere-sphere-volumetric.json
  STATS sphere-sphere-volumetric.json VOLUME 1.9507 2.0303 KEYS voxel_size error_estimate
  FILES sphere-sphere-volumetric.ply)
vtkcsg_add_cli_test(VolumetricBadVoxel
  ARGS boolean --case sphere-sphere --volumetric -1 FAIL "positive voxel size")

vtkcsg_add_cli_test(Tetrahedron
  ARGS boolean -e 0 -o tetrahedron.ply --stats tetrahedron.json tetrahedron.off
  STATS tetrahedron.json VOLUME 0.16666666 0.16666667)
# OBJ corners with normals (v//vn) and texture coordinates (v/vt), which vtkOBJReader gives
# points of their own: still one closed tetrahedron.
file(WRITE "${vtkcsg_cli_work}/tetrahedron-normals.obj"
  "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nvn 0 0 -1\nvn 0 -1 0\nvn -1 0 0\nvn 1 1 1\n"
  "f 1//1 3//1 2//1\nf 1//2 2//2 4//2\nf 1//3 4//3 3//3\nf 2//4 3//4 4//4\n")
file(WRITE "${vtkcsg_cli_work}/tetrahedron-texture.obj"
  "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nvt 0 0\nvt 1 0\nvt 0 1\n"
  "f 1/1 3/3 2/2\nf 1/1 2/2 4/3\nf 1/1 4/3 3/2\nf 2/1 3/2 4/3\n")
vtkcsg_add_cli_test(TetrahedronObjCorners
  ARGS boolean -e "0 & 1" -o tetrahedron-obj.ply --stats tetrahedron-obj.json
    tetrahedron-normals.obj tetrahedron-texture.obj
  STATS tetrahedron-obj.json VOLUME 0.16666666 0.16666667)
vtkcsg_add_cli_test(SphereSphere
  ARGS boolean --case sphere-sphere --threads 2 -o sphere-sphere.off --stats sphere-sphere.json
  STATS sphere-sphere.json SETUP sphere-sphere)
vtkcsg_add_cli_test(SphereSpherePolygonsSTL
  ARGS boolean --case sphere-sphere --polygons -o sphere-sphere.stl --stats polygons.json
  STATS polygons.json)
# The exact predicates: the polyhedra's volume, the filter's figures printed.
vtkcsg_add_cli_test(SphereSphereExact
  ARGS boolean --case sphere-sphere -o sphere-sphere-exact.vtp --stats exact.json
  STATS exact.json VOLUME 1.99051448 1.99051449 STDOUT "exact_fallbacks +[0-9]+ of [0-9]+ predicates")
# An exact result as an exact input: the City scene's first tower (cylinder | cone), which
# has edges of 7.6e-13, under the next grid's step; the snap merges their ends.
vtkcsg_add_cli_test(ExactResultReadBack
  ARGS boolean -e 0 -o exact-tower.vtp --stats exact-tower.json
    "${CMAKE_CURRENT_SOURCE_DIR}/Data/exact-tower.off"
  STATS exact-tower.json VOLUME 1236.6285521 1236.6285522)
# The result read back (OFF) is itself a valid closed input.
vtkcsg_add_cli_test(ReadBack
  ARGS boolean -e 0 -o read-back.vtp --stats read-back.json sphere-sphere.off
  STATS read-back.json REQUIRES sphere-sphere)
# T1's union of 50 tori read back: its slivers are within a step of the next boolean's grid,
# whose snap makes some cross (refused as crossing itself until the snap's crossings were
# told from the input's): the same volume.
vtkcsg_add_cli_test(T1
  ARGS boolean --case t1 -o t1.off --stats t1.json STATS t1.json VOLUME 4.8902598 4.8902600
  SETUP t1)
vtkcsg_add_cli_test(T1ReadBack
  ARGS boolean -e 0 -o t1-read-back.vtp --stats t1-read-back.json t1.off
  STATS t1-read-back.json VOLUME 4.8902598 4.8902600 STDOUT "snap_crossings" REQUIRES t1)

# CSG scenes: a box minus a sphere, and the same as an OpenSCAD export.
file(WRITE "${vtkcsg_cli_work}/tiny.csg.json"
  "{\"format\": \"vtkcsg-scene\", \"version\": 1,\n"
  " \"primitives\": [{\"type\": \"box\", \"min\": [0, 0, 0], \"max\": [1, 1, 1]},\n"
  "  {\"type\": \"sphere\", \"center\": [1, 1, 1], \"radius\": 0.6}],\n"
  " \"nodes\": [{\"prim\": 0}, {\"prim\": 1}, {\"op\": \"difference\", \"children\": [0, 1]}],\n"
  " \"root\": 2}\n")
file(WRITE "${vtkcsg_cli_work}/tiny.csg"
  "difference() {\n  cube(size = [1, 1, 1], center = false);\n"
  "  multmatrix([[1, 0, 0, 1], [0, 1, 0, 1], [0, 0, 1, 1], [0, 0, 0, 1]]) sphere(r = 0.6);\n}\n")
file(WRITE "${vtkcsg_cli_work}/broken.csg.json" "{\"format\": \"vtkcsg-scene\", \"version\": 1, \"primitives\": [")
file(WRITE "${vtkcsg_cli_work}/surface.csg" "surface(file = \"heights.dat\");\n")

vtkcsg_add_cli_test(OptimizeHelp ARGS optimize --help)
vtkcsg_add_cli_test(RenderHelp ARGS render --help)
vtkcsg_add_cli_test(Optimize
  ARGS optimize tiny.csg.json -o tiny-optimized.csg.json --stats tiny-optimize.json
  STATS tiny-optimize.json
  KEYS nodes_before nodes_after height_before height_after sah_before sah_after duplicated_leaves time_s
  FILES tiny-optimized.csg.json tiny-optimize.json
  SETUP tiny-optimized)
vtkcsg_add_cli_test(OptimizeOpenSCAD
  ARGS optimize tiny.csg -o tiny-scad.csg.json --no-height FILES tiny-scad.csg.json)
vtkcsg_add_cli_test(OptimizeNoOutput ARGS optimize tiny.csg.json FAIL "-o OUT.csg.json")
vtkcsg_add_cli_test(OptimizeBadOutput ARGS optimize tiny.csg.json -o tiny.stl FAIL ".csg.json")
vtkcsg_add_cli_test(Render
  ARGS render tiny.csg.json -o tiny.png --backend cpu --size 48x32 --buffers tiny.vti
    --stats tiny-render.json
  STATS tiny-render.json
  KEYS ms_per_frame mean_steps_per_pixel width height hit_pixels "camera;position;2"
  FILES tiny.png tiny.vti tiny-render.json SETUP tiny-cpu)
vtkcsg_add_cli_test(RenderCamera
  ARGS render tiny-optimized.csg.json -o tiny-camera.png --backend cpu --no-optimize --size 40x40
    --camera 3,2,4,0.5,0.5,0.5,0,1,0,30 --buffers tiny-camera.vti --stats tiny-camera.json
  STATS tiny-camera.json KEYS ms_per_frame mean_steps_per_pixel
  FILES tiny-camera.png tiny-camera.vti REQUIRES tiny-optimized SETUP tiny-camera-cpu)
vtkcsg_add_cli_test(RenderOpenSCAD
  ARGS render tiny.csg -o tiny-scad.png --backend cpu --size 32x24 FILES tiny-scad.png)
vtkcsg_add_cli_test(RenderUnknownBackend
  ARGS render tiny.csg.json -o bad.png --backend gpu FAIL "unknown backend 'gpu'")
vtkcsg_add_cli_test(RenderBadSize ARGS render tiny.csg.json -o bad.png --size 48 FAIL "WxH")
vtkcsg_add_cli_test(RenderBadCamera
  ARGS render tiny.csg.json -o bad.png --camera 1,2,3 FAIL "10 numbers")
vtkcsg_add_cli_test(RenderNotPNG ARGS render tiny.csg.json -o bad.jpg FAIL ".png")
vtkcsg_add_cli_test(RenderMissingScene ARGS render missing.csg.json -o bad.png FAIL "missing.csg.json")
vtkcsg_add_cli_test(RenderBrokenScene ARGS render broken.csg.json -o bad.png FAIL "broken.csg.json")
vtkcsg_add_cli_test(RenderUnsupportedOpenSCAD
  ARGS render surface.csg -o bad.png FAIL "unsupported construct 'surface'")
vtkcsg_add_cli_test(RenderUnknownSceneType ARGS render tiny.off -o bad.png FAIL "unknown scene extension")

vtkcsg_add_cli_test(SceneHelp ARGS scene --help)
vtkcsg_add_cli_test(SceneCheese
  ARGS scene cheese --size 50 --seed 3 -o cheese.csg.json FILES cheese.csg.json SETUP cheese)
vtkcsg_add_cli_test(SceneCity ARGS scene city --size 300 -o city.csg.json FILES city.csg.json)
vtkcsg_add_cli_test(SceneSatellites
  ARGS scene satellites --size 20 --time 0.5 -o satellites.csg.json FILES satellites.csg.json)
vtkcsg_add_cli_test(RenderCheese
  ARGS render cheese.csg.json -o cheese.png --backend cpu --size 64x48 --buffers cheese.vti
    --stats cheese-render.json
  STATS cheese-render.json KEYS ms_per_frame mean_steps_per_pixel optimize_time_s
  FILES cheese.png cheese.vti REQUIRES cheese SETUP cheese-cpu)

# The OpenGL backend (vtkOpenGLCSGMapper) against the CPU reference, from the command line:
# the same camera, framed or given, and the same buffers; a clear error without a display.
set(gl_keys ms_per_frame ms_first_frame frames gl_renderer hit_pixels camera)
vtkcsg_add_cli_test(RenderGL DISPLAY
  ARGS render tiny.csg.json -o tiny-gl.png --size 48x32 --buffers tiny-gl.vti --stats tiny-gl.json
  STATS tiny-gl.json KEYS ${gl_keys} FILES tiny-gl.png tiny-gl.vti
  STDOUT "gl_renderer +[A-Za-z]" "ms_per_frame +[0-9.e+-]+ \\(mean of 1 frame\\)"
  BUFFERS tiny-gl.vti tiny.vti REQUIRES tiny-cpu)
vtkcsg_add_cli_test(RenderGLCamera DISPLAY
  ARGS render tiny-optimized.csg.json -o tiny-camera-gl.png --no-optimize --size 40x40
    --camera 3,2,4,0.5,0.5,0.5,0,1,0,30 --buffers tiny-camera-gl.vti
  FILES tiny-camera-gl.png BUFFERS tiny-camera-gl.vti tiny-camera.vti
  REQUIRES tiny-optimized tiny-camera-cpu)
vtkcsg_add_cli_test(RenderGLCheeseFrames DISPLAY
  ARGS render cheese.csg.json -o cheese-gl.png --size 64x48 --frames 5 --buffers cheese-gl.vti
    --stats cheese-gl.json
  STATS cheese-gl.json KEYS ${gl_keys} optimize_time_s
  STDOUT "ms_per_frame +[0-9.e+-]+ \\(mean of 5 frames\\)"
  BUFFERS cheese-gl.vti cheese.vti REQUIRES cheese cheese-cpu)
# Mesh leaves on the GPU: a hull, cut by a twisted extrusion of text, against the CPU
# reference's buffers (a ray looping on through a mesh it has crossed, as a difference does).
file(WRITE "${vtkcsg_cli_work}/mesh-leaves.csg"
  "difference() {\n  hull() {\n    cube(size = [2, 2, 1], center = true);\n"
  "    multmatrix([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 1.5], [0, 0, 0, 1]]) sphere(r = 0.5, $fn = 16);\n"
  "  }\n  multmatrix([[1, 0, 0, -0.5], [0, 1, 0, -0.5], [0, 0, 1, 0.2], [0, 0, 0, 1]])\n"
  "    linear_extrude(height = 2, twist = 90, slices = 8) text(text = \"S\", size = 1.2);\n}\n")
set(mesh_leaves_camera --size 160x120 --camera 3,-5,4,0,0,0.6,0,0,1,30)
vtkcsg_add_cli_test(RenderMeshLeavesCPU
  ARGS render mesh-leaves.csg -o mesh-leaves.png --backend cpu ${mesh_leaves_camera}
    --buffers mesh-leaves.vti
  FILES mesh-leaves.png mesh-leaves.vti SETUP mesh-leaves-cpu)
vtkcsg_add_cli_test(RenderMeshLeavesGL DISPLAY
  ARGS render mesh-leaves.csg -o mesh-leaves-gl.png ${mesh_leaves_camera}
    --buffers mesh-leaves-gl.vti
  FILES mesh-leaves-gl.png BUFFERS mesh-leaves-gl.vti mesh-leaves.vti REQUIRES mesh-leaves-cpu)
add_test(NAME CLI.RenderGLNoDisplay
  COMMAND "${CMAKE_COMMAND}" -E env DISPLAY= "${CMAKE_COMMAND}"
    "-DVTKCSG=$<TARGET_FILE:vtkcsg>" "-DARGS=render^^tiny.csg.json^^-o^^bad.png" "-DFAIL=X display"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/RunVtkcsg.cmake"
  WORKING_DIRECTORY "${vtkcsg_cli_work}")
vtkcsg_add_cli_test(RenderGLFramesCPU
  ARGS render tiny.csg.json -o bad.png --backend cpu --frames 3 FAIL "gl backend only")
vtkcsg_add_cli_test(ViewHelp ARGS view --help)
vtkcsg_add_cli_test(ViewMissingScene ARGS view missing.csg.json FAIL "missing.csg.json")

# Regression images (vtkTesting, baselines drawn by vtkcsg itself): both backends, and the
# interactive window of `view`, which must draw what the off-screen gl render draws.
vtkcsg_add_cli_test(RegressionGLTiny DISPLAY
  ARGS render tiny.csg.json -o regression-gl-tiny.png --size 200x150
  BASELINE regression-gl-tiny.png RenderGLTiny.png)
vtkcsg_add_cli_test(RegressionGLCheese DISPLAY
  ARGS render cheese.csg.json -o regression-gl-cheese.png --size 200x150
  BASELINE regression-gl-cheese.png RenderGLCheese.png REQUIRES cheese)
vtkcsg_add_cli_test(RegressionCPUCheese
  ARGS render cheese.csg.json -o regression-cpu-cheese.png --backend cpu --size 200x150
  BASELINE regression-cpu-cheese.png RenderCPUCheese.png REQUIRES cheese)
vtkcsg_add_cli_test(ViewScreenshot DISPLAY
  ARGS view cheese.csg.json --size 200x150 --screenshot view-cheese.png
  STDOUT "tree height" "wrote view-cheese.png"
  BASELINE view-cheese.png RenderGLCheese.png REQUIRES cheese)
vtkcsg_add_cli_test(SceneUnknown ARGS scene moon --size 5 -o moon.csg.json FAIL "unknown scene 'moon'")
vtkcsg_add_cli_test(SceneNoSize ARGS scene city -o city.csg.json FAIL "--size N or --variant")
vtkcsg_add_cli_test(SceneBadVariant ARGS scene city --variant d -o city.csg.json FAIL "a, b or c")

# Meshing: the box minus a sphere octant of radius 0.6, whose volume is 1 - 0.036 pi; the
# sphere's inscribed facets cut off less (OpenSCAD's defaults give it only 5 segments).
vtkcsg_add_cli_test(MeshHelp ARGS mesh --help)
vtkcsg_add_cli_test(Mesh
  ARGS mesh tiny.csg.json -o tiny-mesh.stl --resolution 64 --stats tiny-mesh.json
  STATS tiny-mesh.json VOLUME 0.8869 0.8880
  KEYS primitives booleans errors time_s output_triangles volume
  FILES tiny-mesh.stl tiny-mesh.json)
vtkcsg_add_cli_test(MeshOpenSCAD
  ARGS mesh tiny.csg -o tiny-scad-mesh.ply --grouping 2 --stats tiny-scad-mesh.json
  STATS tiny-scad-mesh.json VOLUME 0.8869 0.999 KEYS openscad_facets
  FILES tiny-scad-mesh.ply)
vtkcsg_add_cli_test(MeshCheese
  ARGS mesh cheese.csg.json -o cheese.off --grouping 0 --resolution 12 --threads 2
  FILES cheese.off REQUIRES cheese)
vtkcsg_add_cli_test(MeshNoOutput ARGS mesh tiny.csg.json FAIL "-o OUT.stl")
vtkcsg_add_cli_test(MeshBadOutput ARGS mesh tiny.csg.json -o tiny.png FAIL "unknown mesh extension")
vtkcsg_add_cli_test(MeshBadGrouping
  ARGS mesh tiny.csg.json -o bad.stl --grouping -1 FAIL "--grouping needs an integer")
vtkcsg_add_cli_test(MeshUnsupportedOpenSCAD
  ARGS mesh surface.csg -o bad.stl FAIL "unsupported construct 'surface'")

# Visual hulls: a dataset written by `vtkcsg views`, and the committed ones in Data/.
set(visual_hull_keys cones cone_facets time_s stages output_triangles output_points volume errors)
set(visual_hull_data "${PROJECT_SOURCE_DIR}/Data/VisualHull")
vtkcsg_add_cli_test(ViewsHelp ARGS views --help)
vtkcsg_add_cli_test(VisualHullHelp ARGS visualhull --help)
vtkcsg_add_cli_test(Views
  ARGS views knot --count 6 --size 96x80 --rasterizer software -o views-knot
  FILES views-knot/cameras.json views-knot/view005.png SETUP views-knot)
# Masks drawn by VTK off screen (the default; under Xvfb): the hull of their silhouettes must
# contain the sphere (volume 4.15 as tessellated, less a pixel of outline simplification) and,
# from 8 views, exceed it by under 11%, which a wrong camera mapping would not give.
if (XVFB_RUN)
  add_test(NAME CLI.ViewsOffscreen
    COMMAND "${XVFB_RUN}" -a -s "-noreset -screen 0 640x480x24" $<TARGET_FILE:vtkcsg>
      views sphere --count 8 --size 128x128 -o views-vtk
    WORKING_DIRECTORY "${vtkcsg_cli_work}")
else ()
  vtkcsg_add_skipped_test(CLI.ViewsOffscreen "xvfb-run not found: OpenGL needs an X server of its own")
endif ()
set_tests_properties(CLI.ViewsOffscreen PROPERTIES FIXTURES_SETUP views-vtk LABELS gl)
vtkcsg_add_cli_test(VisualHullOffscreenViews
  ARGS visualhull --images views-vtk --cameras views-vtk/cameras.json -o vtk-hull.stl
    --near 3.3775 --far 7.01481 --stats vtk-hull.json
  STATS vtk-hull.json KEYS ${visual_hull_keys} VOLUME 4.10 4.60 FILES vtk-hull.stl REQUIRES views-vtk)
set_tests_properties(CLI.VisualHullOffscreenViews PROPERTIES LABELS gl) # its views are rendered
vtkcsg_add_cli_test(VisualHullViews
  ARGS visualhull --images views-knot --cameras views-knot/cameras.json -o knot-hull.vtp
    --near 2.5 --far 8 --tolerance 0.5 --threads 2 --stats knot-hull.json
  STATS knot-hull.json KEYS ${visual_hull_keys} FILES knot-hull.vtp REQUIRES views-knot)
vtkcsg_add_cli_test(VisualHullTorusData
  ARGS visualhull --images "${visual_hull_data}/torus8" --cameras "${visual_hull_data}/torus8/cameras.json"
    -o torus8-hull.stl --box -1.045,-1.045,-0.275,1.045,1.045,0.275 --stats torus8-hull.json
  STATS torus8-hull.json KEYS ${visual_hull_keys} FILES torus8-hull.stl)
vtkcsg_add_cli_test(VisualHullSphereData
  ARGS visualhull --images "${visual_hull_data}/sphere8" --cameras "${visual_hull_data}/sphere8/cameras.json"
    -o sphere8-hull.ply --near 3.3775 --far 7.01481 --stats sphere8-hull.json
  STATS sphere8-hull.json KEYS ${visual_hull_keys} VOLUME 4.10 4.60 FILES sphere8-hull.ply)
# The real Middlebury dinoSparseRing (16 calibrated views, black background), when the shared
# data is beside the project: the dataset's own threshold (0.19 of white) and tight box, padded.
set(dino "${PROJECT_SOURCE_DIR}/../shared/data/multiview/dinoSparseRing")
if (EXISTS "${dino}/dinoSR_par.txt")
  vtkcsg_add_cli_test(VisualHullDinoSparseRing
    ARGS visualhull --images "${dino}" --cameras "${dino}/dinoSR_par.txt" -o dino-hull.stl
      --box -0.07,-0.025,-0.065,0.02,0.075,0.022 --threshold 48 --stats dino-hull.json
    STATS dino-hull.json KEYS ${visual_hull_keys} VOLUME 3e-5 3e-4 FILES dino-hull.stl)
else ()
  vtkcsg_add_skipped_test(CLI.VisualHullDinoSparseRing "no dinoSparseRing under ${dino}")
endif ()
# Manifold's regression pairs, exact, against manifold3d (doubles) where CGAL has no reference:
# with the peers' environment (Testing/Benchmarks/setup_peers.sh) and the shared data.
set(peers_python "${PROJECT_SOURCE_DIR}/build/peers-venv/bin/python")
set(shared_data "${PROJECT_SOURCE_DIR}/../shared/data")
if (EXISTS "${peers_python}" AND EXISTS "${shared_data}/meshes/manifold-test-models")
  add_test(NAME CLI.ManifoldPairsAgainstManifold3d
    COMMAND "${peers_python}" "${PROJECT_SOURCE_DIR}/Testing/Benchmarks/manifold_reference.py"
      "$<TARGET_FILE:vtkcsg>" "${shared_data}" "${vtkcsg_cli_work}/manifold-pairs")
  set_tests_properties(CLI.ManifoldPairsAgainstManifold3d PROPERTIES
    LABELS peers SKIP_RETURN_CODE 125 TIMEOUT 900)
else ()
  vtkcsg_add_skipped_test(CLI.ManifoldPairsAgainstManifold3d
    "no ${peers_python} (Testing/Benchmarks/setup_peers.sh) or no shared data")
endif ()
# A model of the shared OpenSCAD corpus through `vtkcsg mesh`: its volume within [min, max]
# (around OpenSCAD 2021's, from float32 STL) and the mesh written; skipped without the data.
function (vtkcsg_add_openscad_model_test name model min max)
  set(path "${shared_data}/scad/${model}")
  if (EXISTS "${path}")
    vtkcsg_add_cli_test(${name} ARGS mesh "${path}" -o ${name}.ply --stats ${name}.json
      STATS ${name}.json VOLUME ${min} ${max} KEYS openscad_facets whole_tree_at_once errors
      FILES ${name}.ply)
  else ()
    vtkcsg_add_skipped_test(CLI.${name} "no ${path}")
  endif ()
endfunction ()
# OpenSCAD's candleStand example, as the shared snapshot exports it: a cascade whose
# coincident sheets leave fins that the sheets' crossings split into polygons of many corners,
# refused by the next boolean as self-intersecting polygons until such pieces were triangulated
# again. OpenSCAD 2021 renders it here in 42 s to 5208.31758 (float32 STL): 1e-5 around that.
vtkcsg_add_openscad_model_test(OpenSCADCandleStand
  openscad-csg/examples/candleStand-expected.csg 5208.265 5208.370)
# Cascades that leave a fin walking its line back and forth (no single edge spans it), or
# along an edge its neighbour walks in pieces: absorbed into the facets across, each taking the
# fin's points on its edge. Refused as "no area on the inputs' common grid" before. OpenSCAD
# 2021's volumes (float32 STL, 38 s and 1.6 s here), 1e-5 around them.
vtkcsg_add_openscad_model_test(OpenSCADMicro8088
  freecad-openscad-workbench/Micro_8088_Case/test1.csg 93563.199 93565.070)
vtkcsg_add_openscad_model_test(OpenSCADMinkowskiErosion
  openscad-csg/tests/minkowski3-erosion-expected.csg 171.9731 171.9765)
# Cascades whose rounded intermediate results the next boolean refuses (a fin flat on its grid;
# 63 inconsistencies in example024's rotated Menger sponge): the whole tree is then meshed as
# one n-ary boolean. OpenSCAD 2021's volumes (float32 STL, 36 s for example024), 1e-4 around.
vtkcsg_add_openscad_model_test(OpenSCADExample024
  openscad-csg/examples/example024-expected.csg 203201.31 203241.96)
vtkcsg_add_openscad_model_test(OpenSCADModuleRecursion
  openscad-csg/tests/module-recursion-expected.csg 0.2253178 0.2253628)
# text() in OpenSCAD's default font (Liberation Sans, which Scripts/setup.sh installs): a sign's
# engraved words and the logo's, through fontconfig, HarfBuzz and FreeType as OpenSCAD lays them
# out. OpenSCAD 2021's volumes (float32 STL; 2.4 s and 106 s here), 1e-5 around them.
vtkcsg_add_openscad_model_test(OpenSCADSignText
  openscad-csg/examples/sign-expected.csg 27653.032 27653.585)
vtkcsg_add_openscad_model_test(OpenSCADLogoAndText
  openscad-csg/examples/logo_and_text-expected.csg 267246.90 267252.25)
# The modular Micro 8088 case: text, hulls, and minkowski() of boxes and cylinders under
# turns and shifts (slots cut through boards: the sum carries its placement once, not once per
# child, which left 13495 mm3 of slots uncut). OpenSCAD 2021's volume (615 s here), 1e-5 around.
vtkcsg_add_openscad_model_test(OpenSCADMicro8088Modular
  freecad-openscad-workbench/Micro_8088_Case/Micro_8088_Case_Modular.csg 1056920.5 1056941.6)
# Without any font, text() is one error naming the node, and nothing is written.
file(WRITE "${vtkcsg_cli_work}/no-fonts.conf"
  "<?xml version=\"1.0\"?>\n<fontconfig><cachedir>${vtkcsg_cli_work}/no-fonts-cache</cachedir></fontconfig>\n")
file(WRITE "${vtkcsg_cli_work}/text.csg" "linear_extrude(height = 1) text(text = \"A\");\n")
vtkcsg_add_cli_test(TextWithoutFonts ARGS mesh text.csg -o text.ply
  FAIL "line 1, column 28: text: no font found" FILES text.ply)
set_tests_properties(CLI.TextWithoutFonts PROPERTIES
  ENVIRONMENT "FONTCONFIG_FILE=${vtkcsg_cli_work}/no-fonts.conf")
vtkcsg_add_cli_test(VisualHullNoDepths
  ARGS visualhull --images views-knot --cameras views-knot/cameras.json -o bad.stl FAIL "--near")
vtkcsg_add_cli_test(VisualHullMissingCameras
  ARGS visualhull --images . --cameras missing.json -o bad.stl --near 1 --far 2 FAIL "missing.json")
vtkcsg_add_cli_test(VisualHullMissingImages
  ARGS visualhull --images . --cameras "${visual_hull_data}/sphere8/cameras.json" -o bad.stl
    --near 3 --far 7 FAIL "view000.png")
vtkcsg_add_cli_test(ViewsUnknownShape
  ARGS views cube --count 4 --size 32x32 -o bad-views FAIL "not a built-in shape")
vtkcsg_add_cli_test(ViewsNoCount ARGS views sphere --size 32x32 -o bad-views FAIL "--count N")

# Files that crashed or hung VTK 9.1's readers or the OFF reader (found by Fuzz.MutateInputs
# and the MeshFile fuzz target: forged counts, truncated bodies, a face element without its
# index list, NUL bytes, a last line without its newline, an element without properties, an
# OBJ texture index without texture coordinates, a VTP array of billions of components, a VTP
# compressed block count beyond the file or a last block of gigabytes (also where the array's
# format attribute is missing or its element misnamed), a VTP array of an unknown type, VTP
# piece and tuple counts of billions in a small file; and, found by the CloudFile target, a
# PCD body PCL would read as a header line): each is refused in one line naming it, and
# nothing is written. Point clouds go through crop, meshes through boolean.
file(GLOB vtkcsg_reader_regressions CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/Testing/Data/Fuzz/Regressions/*")
foreach (file IN LISTS vtkcsg_reader_regressions)
  get_filename_component(name "${file}" NAME_WE)
  if (file MATCHES "[.]pcd$")
    vtkcsg_add_cli_test(Refuses.${name}
      ARGS crop tetrahedron.off --points "${file}" -o "refused-${name}.pcd"
      FAIL "${name}" FILES "refused-${name}.pcd")
  else ()
    vtkcsg_add_cli_test(Refuses.${name}
      ARGS boolean -e "0 | 1" -o "refused-${name}.ply" "${file}" tetrahedron.off
      FAIL "${name}" FILES "refused-${name}.ply")
  endif ()
endforeach ()

# vtk for all; the ones that draw with OpenGL carry gl too (set above).
vtkcsg_label_tests(vtk)
# Point cloud files and the classifier against pcl::CropBox; a real depth frame when the
# shared data is there.
find_library(PCL_FILTERS_LIBRARY pcl_filters REQUIRED)
add_executable(TestCloudFiles TestCloudFiles.cxx)
target_include_directories(TestCloudFiles SYSTEM PRIVATE "${PCL_INCLUDE_DIR}")
target_include_directories(TestCloudFiles PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Cxx")
target_link_libraries(TestCloudFiles PRIVATE vtkcsgFiles vtkCSG::FiltersCSGTree csgTreeKernel
  "${PCL_FILTERS_LIBRARY}" "${PCL_IO_LIBRARY}" "${PCL_COMMON_LIBRARY}" Eigen3::Eigen Boost::headers)
add_test(NAME CLI.CloudFilesAgainstPCLCropBox
  COMMAND TestCloudFiles "${shared_data}/pointclouds/pcl/office1.pcd"
  WORKING_DIRECTORY "${vtkcsg_cli_work}")
# Nothing inside: an empty cloud is written in the kind read (found by UBSan: the .pcd writer
# offset a null pointer), binary and binary_compressed.
file(WRITE "${vtkcsg_cli_work}/far-tetrahedron.off"
  "OFF\n4 4 0\n100 0 0\n101 0 0\n100 1 0\n100 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n")
foreach (kind IN ITEMS binary compressed)
  vtkcsg_add_cli_test(CropNothingInside-${kind}
    ARGS crop far-tetrahedron.off --points made-${kind}.pcd -o nothing-${kind}.pcd
    STDOUT "points_in +0\n" FILES nothing-${kind}.pcd REQUIRES CloudFiles)
endforeach ()
vtkcsg_add_cli_test(CropHelp ARGS crop --help)
vtkcsg_add_cli_test(SurfaceHelp ARGS surface --help)
set(crop_keys points_in points_out points_skipped time_s)
vtkcsg_add_cli_test(CropByScene
  ARGS crop "${PROJECT_SOURCE_DIR}/Testing/Data/Fuzz/SceneJSON/difference.csg.json"
    --points "${vtkcsg_cli_work}/made-binary.pcd" -o cropped.xyz --stats cropped.json
  STATS cropped.json KEYS ${crop_keys} FILES cropped.xyz REQUIRES CloudFiles)
vtkcsg_add_cli_test(CropByMesh
  ARGS crop "${CMAKE_CURRENT_SOURCE_DIR}/Data/exact-tower.off" --points made-compressed.pcd
    -o cropped-mesh.pcd --outside --stats cropped-mesh.json
  STATS cropped-mesh.json KEYS ${crop_keys} FILES cropped-mesh.pcd REQUIRES CloudFiles)
vtkcsg_add_cli_test(CropForgedPCD
  ARGS crop "${CMAKE_CURRENT_SOURCE_DIR}/Data/exact-tower.off" --points forged-points.pcd
    -o never.pcd FAIL "forged-points.pcd" REQUIRES CloudFiles)
vtkcsg_add_cli_test(CropOpenMesh
  ARGS crop open.off --points made-ascii.pcd
    -o never.pcd FAIL "not closed" REQUIRES CloudFiles)
# A .vtp whose PCDData (the DATA kind a .pcd is written back in) has no value, found by the
# CloudFile target: it crashed the .pcd writer; now binary_compressed.
vtkcsg_add_cli_test(CropVTPWithoutPCDDataValue
  ARGS crop tetrahedron.off --points "${CMAKE_CURRENT_SOURCE_DIR}/Data/pcddata-without-tuples.vtp"
    -o pcddata-kept.pcd
  STDOUT "points_in +1" FILES pcddata-kept.pcd)
vtkcsg_add_cli_test(CropNoPoints
  ARGS crop "${CMAKE_CURRENT_SOURCE_DIR}/Data/exact-tower.off" -o never.pcd FAIL "--points")
set_tests_properties(CLI.CloudFilesAgainstPCLCropBox PROPERTIES FIXTURES_SETUP CloudFiles)
# Scan to solid on the sphere points TestCloudFiles writes (radius 1.5: volume 14.137), with
# their normals and without, within 3 %; the solid then moulded: a block of 4 x 4 x 4 about
# it minus the scan (64 - 14.137) through the exact boolean.
set(surface_keys points normals_estimated poisson_triangles removed_components
  removed_triangles filled_holes output_triangles volume time_s)
vtkcsg_add_cli_test(SurfaceWithNormals
  ARGS surface made-scan.pcd -o scan-solid.ply --stats scan-solid.json
  STATS scan-solid.json VOLUME 13.713 14.561 KEYS ${surface_keys} FILES scan-solid.ply
  STDOUT "normals +given" REQUIRES CloudFiles SETUP ScanSolid)
vtkcsg_add_cli_test(SurfaceEstimatedNormals
  ARGS surface made-scan.xyz -o scan-estimated.vtp --depth 7 --stats scan-estimated.json
  STATS scan-estimated.json VOLUME 13.713 14.561 KEYS ${surface_keys} FILES scan-estimated.vtp
  STDOUT "normals +estimated" REQUIRES CloudFiles)
file(WRITE "${vtkcsg_cli_work}/mould-block.off"
  "OFF\n8 6 0\n-1.5 -2 -2\n2.5 -2 -2\n2.5 2 -2\n-1.5 2 -2\n-1.5 -2 2\n2.5 -2 2\n2.5 2 2\n-1.5 2 2\n"
  "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 2 3 7 6\n4 1 2 6 5\n4 0 4 7 3\n")
vtkcsg_add_cli_test(SurfaceMould
  ARGS boolean -e "0 - 1" mould-block.off scan-solid.ply -o mould.ply --stats mould.json
  STATS mould.json VOLUME 49.439 50.287 FILES mould.ply REQUIRES ScanSolid)
vtkcsg_add_cli_test(SurfaceOfMeshFile
  ARGS surface "${CMAKE_CURRENT_SOURCE_DIR}/Data/exact-tower.off" -o never.ply
  FAIL "unknown point cloud extension")
file(WRITE "${vtkcsg_cli_work}/four-points.xyz" "0 0 0\n1 0 0\n0 1 0\n0 0 1\n")
vtkcsg_add_cli_test(SurfaceFourPoints
  ARGS surface four-points.xyz -o never.ply FAIL "too few" FILES never.ply)

