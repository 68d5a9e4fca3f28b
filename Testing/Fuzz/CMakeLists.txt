# Fuzzing from outside: mutated mesh files, scenes, camera files, images and expressions fed
# to vtkcsg must each be accepted or refused with one error line, never crash or hang.
if (NOT Python3_EXECUTABLE) # Wrapping/Python finds it where the wrapping is built
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
endif ()
add_test(NAME Fuzz.MutateInputs
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/mutate_inputs.py"
    $<TARGET_FILE:vtkcsg> "${CMAKE_CURRENT_BINARY_DIR}/MutateInputs"
    --views "${PROJECT_SOURCE_DIR}/Data/VisualHull/sphere8" --cases 300 --seed 1)
set_tests_properties(Fuzz.MutateInputs PROPERTIES LABELS fuzz)

# libFuzzer targets, one per reader and one for the boolean kernel: Clang only, in the
# sanitizer build (Scripts/build-sanitizers.sh configures build-asan/ with them). Each CTest
# runs a bounded number of inputs from the seed corpus of Testing/Data/Fuzz/<name>;
# Scripts/fuzz.sh runs them for as long as asked.
option(VTKCSG_FUZZING "Build the libFuzzer targets of Testing/Fuzz (needs Clang)" OFF)
if (NOT VTKCSG_FUZZING)
  return ()
endif ()
if (NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "VTKCSG_FUZZING needs Clang's libFuzzer (CMAKE_CXX_COMPILER=clang++-14)")
endif ()
set(VTKCSG_FUZZ_RUNS 20000 CACHE STRING "Inputs each fuzz CTest runs")

set(fuzz_libraries_Expression csgKernel)
set(fuzz_libraries_Boolean csgKernel)
set(fuzz_libraries_SceneJSON csgTreeKernel)
set(fuzz_libraries_OpenSCAD csgTreeKernel)
set(fuzz_libraries_Cameras csgVisualHullKernel)
set(fuzz_libraries_MeshFile vtkcsgFiles vtkCSG::FiltersBoolean)
set(fuzz_libraries_CloudFile vtkcsgFiles vtkCSG::FiltersCSGTree csgTreeKernel)
foreach (name IN ITEMS Expression Boolean SceneJSON OpenSCAD Cameras MeshFile CloudFile)
  add_executable(csgFuzz${name} csgFuzz${name}.cxx)
  target_compile_options(csgFuzz${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(csgFuzz${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(csgFuzz${name} PRIVATE ${fuzz_libraries_${name}})
  set(corpus "${CMAKE_CURRENT_BINARY_DIR}/Corpus/${name}")
  file(MAKE_DIRECTORY "${corpus}")
  # New inputs go to the build's corpus, the committed seeds are read only.
  add_test(NAME Fuzz.${name}
    COMMAND csgFuzz${name} -runs=${VTKCSG_FUZZ_RUNS} -seed=1 -max_len=4096
      "${corpus}" "${PROJECT_SOURCE_DIR}/Testing/Data/Fuzz/${name}"
    WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
  set_tests_properties(Fuzz.${name} PROPERTIES LABELS "fuzz;sanitizer")
endforeach ()
target_include_directories(csgFuzzBoolean PRIVATE "${PROJECT_SOURCE_DIR}/Filters/Boolean/Kernel/Testing")
# VTK's XML readers leak on some malformed files: suppressed by the reader's name, which needs
# full stacks (Testing/Sanitizers/lsan.supp).
set_tests_properties(Fuzz.MeshFile Fuzz.CloudFile PROPERTIES ENVIRONMENT
  "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/Testing/Sanitizers/lsan.supp:fast_unwind_on_malloc=0")
