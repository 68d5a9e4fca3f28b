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
# Kernel types stay out of the public headers (vtkCSGTree forward-declares csg::Scene);
# C++ users of vtkCSGTree::GetScene link csgTreeKernel themselves.
vtk_module_link(vtkCSG::FiltersCSGTree
  PRIVATE
    csgTreeKernel
    vtkCSGDataConversion)
