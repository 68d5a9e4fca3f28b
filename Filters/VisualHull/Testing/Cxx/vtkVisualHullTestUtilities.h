// SPDX-License-Identifier: BSD-3-Clause
// Synthetic datasets and checks shared by the vtkVisualHull tests.
#ifndef vtkVisualHullTestUtilities_h
#define vtkVisualHullTestUtilities_h

#include "vtkCSGMeshChecks.h"
#include "vtkCSGTestChecks.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCommand.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include "csgPaperCases.h"
#include "csgSyntheticViews.h"

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

namespace vtkVisualHullTest
{
using vtkCSGTesting::Check;
using vtkCSGTesting::ErrorObserver;

constexpr double Distance = 3; // cameras from the origin; the unit sphere fills ~80% of 128 px
constexpr double Focal = 145;
constexpr int Size = 128;

/** Records error events instead of printing them. */

inline csg::Mesh UnitSphere()
{
  const double center[3] = { 0, 0, 0 };
  return csg::MakeUVSphere(center, 1.0, 48, 24);
}

/** `count` views of `object` written to a fresh `folder` (masks and cameras.json); returns
 * the camera file's path. */
inline std::string WriteViews(const csg::Mesh& object, int count, const std::string& folder)
{
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  auto cameras = csg::MakeSphereCameras(count, { 0, 0, 0 }, Distance, Focal, Size, Size);
  std::string error;
  if (!csg::WriteSyntheticViews(object, cameras, folder, &error))
  {
    std::cerr << "cannot write the views: " << error << std::endl;
  }
  return folder + "/cameras.json";
}

inline csg::Mesh ToMesh(vtkPolyData* polyData)
{
  csg::Mesh mesh;
  for (vtkIdType i = 0; i < polyData->GetNumberOfPoints(); ++i)
  {
    double p[3];
    polyData->GetPoint(i, p);
    mesh.AddPoint(p[0], p[1], p[2]);
  }
  vtkIdType npts;
  const vtkIdType* pts;
  auto cells = vtk::TakeSmartPointer(polyData->GetPolys()->NewIterator());
  for (cells->GoToFirstCell(); !cells->IsDoneWithTraversal(); cells->GoToNextCell())
  {
    cells->GetCurrentCell(npts, pts);
    mesh.AddFacet(pts, pts + npts);
  }
  return mesh;
}

using vtkCSGTesting::CountOpenEdges;
using vtkCSGTesting::Volume;

}

#endif
