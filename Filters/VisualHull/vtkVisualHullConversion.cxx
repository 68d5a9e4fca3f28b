// SPDX-License-Identifier: BSD-3-Clause
#include "vtkVisualHullConversion.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSilhouetteAlgorithm.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>

namespace vtkVisualHullConversion
{
bool PolyDataToMesh(vtkPolyData* input, csg::Mesh& mesh, std::string* error)
{
  if (!input || input->GetNumberOfPolys() == 0 ||
    input->GetNumberOfCells() != input->GetNumberOfPolys())
  {
    *error = "needs polygons only, has " + std::to_string(input ? input->GetNumberOfPolys() : 0) +
      " polygons of " + std::to_string(input ? input->GetNumberOfCells() : 0) + " cells";
    return false;
  }
  mesh.Points.resize(3 * static_cast<size_t>(input->GetNumberOfPoints()));
  for (vtkIdType i = 0; i < input->GetNumberOfPoints(); ++i)
  {
    input->GetPoint(i, mesh.Points.data() + 3 * i);
  }
  vtkIdType npts;
  const vtkIdType* pts;
  auto polys = vtk::TakeSmartPointer(input->GetPolys()->NewIterator());
  for (polys->GoToFirstCell(); !polys->IsDoneWithTraversal(); polys->GoToNextCell())
  {
    polys->GetCurrentCell(npts, pts);
    mesh.AddFacet(pts, pts + npts);
  }
  return true;
}

bool ImageToMat(vtkImageData* image, cv::Mat& mat, std::string* error)
{
  int dimensions[3];
  image->GetDimensions(dimensions);
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  const int components = scalars ? scalars->GetNumberOfComponents() : 0;
  if (dimensions[0] < 1 || dimensions[1] < 1 || dimensions[2] != 1)
  {
    *error = "the image is not 2D (" + std::to_string(dimensions[0]) + "x" +
      std::to_string(dimensions[1]) + "x" + std::to_string(dimensions[2]) + ")";
    return false;
  }
  if (!vtkUnsignedCharArray::SafeDownCast(scalars) || components < 1 || components > 4)
  {
    *error = "the image needs unsigned char scalars of 1 to 4 components";
    return false;
  }
  // A view of VTK's buffer, then copies that convert and flip.
  const cv::Mat wrapped(dimensions[1], dimensions[0], CV_8UC(components),
    vtkUnsignedCharArray::SafeDownCast(scalars)->GetPointer(0));
  cv::Mat converted;
  switch (components)
  {
    case 1:
      converted = wrapped;
      break;
    case 2: // grey and alpha
      cv::extractChannel(wrapped, converted, 0);
      break;
    case 3:
      cv::cvtColor(wrapped, converted, cv::COLOR_RGB2BGR);
      break;
    default:
      cv::cvtColor(wrapped, converted, cv::COLOR_RGBA2BGR);
      break;
  }
  cv::flip(converted, mat, 0);
  return true;
}

csg::SilhouetteOptions SilhouetteOptionsOf(vtkSilhouetteAlgorithm* algorithm)
{
  csg::SilhouetteOptions options;
  options.Threshold = algorithm->GetThreshold();
  options.Invert = algorithm->GetInvert();
  options.OpenSize = algorithm->GetOpenSize();
  options.CloseSize = algorithm->GetCloseSize();
  options.Tolerance = algorithm->GetTolerance();
  options.MinimumArea = algorithm->GetMinimumArea();
  return options;
}

std::string DirectoryOf(const std::string& path)
{
  const size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? "./" : path.substr(0, slash + 1);
}
}
