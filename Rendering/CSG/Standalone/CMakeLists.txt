# csgEglBenchmark: vtkOpenGLCSGMapper's GLSL traversal on a headless EGL context, without VTK.
# Part of the project's build, or alone on a machine without VTK (a GPU box):
#   cmake -S Rendering/CSG/Standalone -B build-egl && cmake --build build-egl
# It needs EGL and GLVND's libOpenGL, TBB and nlohmann-json (the kernels'), a C++17
# compiler. The shaders are the files of ../glsl, encoded at build time.
cmake_minimum_required(VERSION 3.16)
if (NOT TARGET csgRenderingKernel)
  project(csgStandalone LANGUAGES C CXX)
  set(CMAKE_CXX_STANDARD 17)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
  endif ()
  include(CTest)
  # The VTK-free kernels it links, built here without their tests.
  set(csg_source_dir "${CMAKE_CURRENT_SOURCE_DIR}/../../..")
  set(BUILD_TESTING_SAVED ${BUILD_TESTING})
  set(BUILD_TESTING OFF)
  add_subdirectory("${csg_source_dir}/Filters/Boolean/Kernel" Kernel/Boolean)
  add_subdirectory("${csg_source_dir}/Filters/CSGTree/Kernel" Kernel/CSGTree)
  add_subdirectory("${csg_source_dir}/Rendering/CSG/Kernel" Kernel/Rendering)
  set(BUILD_TESTING ${BUILD_TESTING_SAVED})
endif ()

find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
include("${CMAKE_CURRENT_SOURCE_DIR}/../../../Testing/CMake/vtkCSGTesting.cmake")

set(glsl_dir "${CMAKE_CURRENT_SOURCE_DIR}/../glsl")
set(glsl_files "${glsl_dir}/vtkCSGTraversalFS.glsl" "${glsl_dir}/vtkCSGPrimitives.glsl"
  "${glsl_dir}/vtkCSGMeshLeaf.glsl")
set(shader_header "${CMAKE_CURRENT_BINARY_DIR}/csgStandaloneShaders.h")
string(REPLACE ";" "^^" glsl_inputs "${glsl_files}")
add_custom_command(
  OUTPUT "${shader_header}"
  COMMAND "${CMAKE_COMMAND}" "-DOUTPUT=${shader_header}" "-DINPUTS=${glsl_inputs}"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/EncodeGlsl.cmake"
  DEPENDS ${glsl_files} "${CMAKE_CURRENT_SOURCE_DIR}/EncodeGlsl.cmake"
  COMMENT "Encoding the CSG traversal shaders")

# The traversal for any current GL context; csgRayTracingBenchmark draws with it under GLX.
add_library(csgGLTraversal STATIC csgGLTraversal.cxx csgViewCamera.cxx "${shader_header}")
target_include_directories(csgGLTraversal
  PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}" PRIVATE "${CMAKE_CURRENT_BINARY_DIR}")
target_link_libraries(csgGLTraversal PUBLIC csgRenderingKernel csgTreeKernel OpenGL::OpenGL)

add_executable(csgEglBenchmark csgEglBenchmark.cxx csgEglContext.cxx)
target_link_libraries(csgEglBenchmark PRIVATE csgGLTraversal OpenGL::EGL)

# A tiny frame against the reference traversal, headless (Mesa's llvmpipe here).
if (BUILD_TESTING)
  add_test(NAME RenderingCSG.EglBenchmarkCheck
    COMMAND csgEglBenchmark --paper cheese --count 40 --size 64x48 --check)
  # Unoptimized, thousands of steps on some rays: llvmpipe's 65535 loop iterations per
  # fragment (all loops together) must outlast them (csgEnterBox in vtkCSGTraversalFS.glsl).
  add_test(NAME RenderingCSG.EglBenchmarkCheckLongTraversal
    COMMAND csgEglBenchmark --paper cheese --count 300 --no-optimize --size 96x72 --check)
  # The paper's City, its trees as generated (boxes and cylinders, windows subtracted).
  add_test(NAME RenderingCSG.EglBenchmarkCheckCity
    COMMAND csgEglBenchmark --paper city --count 1000 --no-optimize --size 96x72 --check)
  # Satellites mode after two animated frames against the flattened scene at that time. The
  # satellites are a few pixels each (under 1% of the frame): 320x240 and 1000 of them for
  # about 80 pixels on them, where the check requires 90% agreement too, which stale or
  # ignored instance transforms fail (0%) though the whole frame still agrees over 99.7%.
  add_test(NAME RenderingCSG.EglBenchmarkCheckSatellites
    COMMAND csgEglBenchmark --paper satellites --count 1000 --size 320x240 --frames 2 --check)
  # A scene file with the primitives the paper scenes lack: a torus and a cone, a cylinder cut.
  set(scene "${CMAKE_CURRENT_BINARY_DIR}/standalone.csg.json")
  file(WRITE "${scene}"
    "{\"format\": \"vtkcsg-scene\", \"version\": 1, \"primitives\": [\n"
    " {\"type\": \"torus\", \"center\": [0, 0, 0], \"axis\": [0, 0.3, 1], \"major\": 1, \"minor\": 0.3},\n"
    " {\"type\": \"cone\", \"p0\": [0, 0, -1], \"p1\": [0, 0, 1.2], \"r0\": 0.8, \"r1\": 0.1},\n"
    " {\"type\": \"cylinder\", \"p0\": [-1.5, 0, 0], \"p1\": [1.5, 0, 0], \"radius\": 0.25}],\n"
    " \"nodes\": [{\"prim\": 0}, {\"prim\": 1}, {\"prim\": 2},\n"
    "  {\"op\": \"union\", \"children\": [0, 1]}, {\"op\": \"difference\", \"children\": [3, 2]}],\n"
    " \"root\": 4}\n")
  add_test(NAME RenderingCSG.EglBenchmarkCheckSceneFile
    COMMAND csgEglBenchmark "${scene}" --size 64x48 --check)
  # The timing mode: it names the renderer, times 3 frames and exits 0 (RunChecked.cmake).
  add_test(NAME RenderingCSG.EglBenchmarkFrames
    COMMAND "${CMAKE_COMMAND}"
      "-DCOMMAND=$<TARGET_FILE:csgEglBenchmark>^^--paper^^city^^--count^^400^^--size^^96x54^^--frames^^3"
      "-DMATCH=gl_renderer +[^ ]^^ms_per_frame +[0-9.]+ \\(mean of 3 frames"
      -P "${CMAKE_CURRENT_SOURCE_DIR}/../../../Testing/CMake/RunChecked.cmake")
  vtkcsg_label_tests(gl)
endif ()
