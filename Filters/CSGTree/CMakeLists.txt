set(classes
  vtkCSGPointClassifier
  vtkCSGReferenceRenderer
  vtkCSGTree
  vtkCSGTreeAlgorithm
  vtkCSGTreeOptimizer
  vtkCSGTreeReader
  vtkCSGTreeSource
  vtkCSGTreeToPolyData
  vtkCSGTreeWriter)

vtk_module_add_module(vtkCSG::FiltersCSGTree
  CLASSES ${classes})
# vtkCSGTree::GetScene gives the kernel's csg::Scene (forward-declared in vtkCSGTree.h), so a
# user of the module links the kernel too.
vtk_module_link(vtkCSG::FiltersCSGTree
  PUBLIC
    csgTreeKernel
  PRIVATE
    vtkCSGDataConversion)
