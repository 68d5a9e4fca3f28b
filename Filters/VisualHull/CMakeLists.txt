set(classes
  vtkSilhouetteAlgorithm
  vtkSilhouetteConeSource
  vtkVisualHull)

vtk_module_add_module(vtkCSG::FiltersVisualHull
  CLASSES ${classes}
  SOURCES vtkVisualHullConversion.cxx
  PRIVATE_HEADERS vtkVisualHullConversion.h)
# The kernel (and OpenCV, OpenVDB behind it) stays out of the public headers.
vtk_module_link(vtkCSG::FiltersVisualHull
  PRIVATE
    csgVisualHullKernel
    vtkCSGDataConversion)
