set(classes
  vtkCSGSurfaceReconstruction)

vtk_module_add_module(vtkCSG::FiltersPointCloud
  CLASSES ${classes})
# The kernel (and PCL, CGAL behind it) stays out of the public headers.
vtk_module_link(vtkCSG::FiltersPointCloud
  PRIVATE
    csgPointCloudKernel
    vtkCSGDataConversion)
