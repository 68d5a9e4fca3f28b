set(classes
  vtkNaryBooleanPolyDataFilter)

vtk_module_add_module(vtkCSG::FiltersBoolean
  CLASSES ${classes})
vtk_module_link(vtkCSG::FiltersBoolean
  PRIVATE
    csgKernel
    csgVolumetricKernel
    vtkCSGDataConversion)
