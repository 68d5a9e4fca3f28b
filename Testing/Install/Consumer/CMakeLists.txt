# A project outside vtkCSG, as a user writes one.
cmake_minimum_required(VERSION 3.16)
project(vtkCSGConsumer LANGUAGES CXX)
find_package(vtkCSG 0.1 REQUIRED)
add_executable(consumer consumer.cxx)
target_link_libraries(consumer PRIVATE vtkCSG::FiltersBoolean vtkCSG::FiltersCSGTree)
vtk_module_autoinit(TARGETS consumer MODULES vtkCSG::FiltersBoolean vtkCSG::FiltersCSGTree)
