// SPDX-License-Identifier: BSD-3-Clause
// Inputs and checks shared by the vtkNaryBooleanPolyDataFilter tests.
#ifndef vtkNaryBooleanTestUtilities_h
#define vtkNaryBooleanTestUtilities_h

#include "vtkCSGMeshChecks.h"
#include "vtkCSGTestChecks.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCleanPolyData.h"
#include "vtkCommand.h"
#include "vtkCubeSource.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"
#include "vtkTriangleFilter.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <string>
#include <vector>

namespace vtkNaryBooleanTest
{
using vtkCSGTesting::Check;
using vtkCSGTesting::ErrorObserver;

/** A closed triangulated box with shared points, faces outward. */
inline vtkSmartPointer<vtkPolyData> MakeBox(
  double x0, double x1, double y0, double y1, double z0, double z1)
{
  vtkNew<vtkCubeSource> cube;
  cube->SetBounds(x0, x1, y0, y1, z0, z1);
  cube->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  // vtkCubeSource gives each face its own points (for normals); merge them.
  vtkNew<vtkCleanPolyData> clean;
  clean->SetInputConnection(cube->GetOutputPort());
  clean->PointMergingOn();
  clean->SetTolerance(0.0);
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(clean->GetOutputPort());
  triangles->Update();
  vtkSmartPointer<vtkPolyData> box = triangles->GetOutput();
  box->GetPointData()->Initialize();
  return box;
}

inline vtkSmartPointer<vtkPolyData> MakeSphere(double cx, double cy, double cz, double radius)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetCenter(cx, cy, cz);
  sphere->SetRadius(radius);
  sphere->SetThetaResolution(24);
  sphere->SetPhiResolution(16);
  sphere->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  sphere->Update();
  vtkSmartPointer<vtkPolyData> mesh = sphere->GetOutput();
  mesh->GetPointData()->Initialize();
  return mesh;
}

using vtkCSGTesting::CountOpenEdges;
using vtkCSGTesting::Volume;

/** Whether no two points have the same coordinates. */
inline bool PointsAreUnique(vtkPolyData* mesh)
{
  std::vector<std::array<double, 3>> points(mesh->GetNumberOfPoints());
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    mesh->GetPoint(i, points[i].data());
  }
  std::sort(points.begin(), points.end());
  return std::adjacent_find(points.begin(), points.end()) == points.end();
}

/** V - E + F of a polygon mesh, counting each undirected edge once. */
inline vtkIdType EulerCharacteristic(vtkPolyData* mesh)
{
  std::vector<std::pair<vtkIdType, vtkIdType>> edges;
  vtkIdType npts;
  const vtkIdType* pts;
  auto cells = vtk::TakeSmartPointer(mesh->GetPolys()->NewIterator());
  for (cells->GoToFirstCell(); !cells->IsDoneWithTraversal(); cells->GoToNextCell())
  {
    cells->GetCurrentCell(npts, pts);
    for (vtkIdType k = 0; k < npts; ++k)
    {
      const vtkIdType a = pts[k], b = pts[(k + 1) % npts];
      edges.emplace_back(std::min(a, b), std::max(a, b));
    }
  }
  std::sort(edges.begin(), edges.end());
  const vtkIdType numberOfEdges = std::unique(edges.begin(), edges.end()) - edges.begin();
  return mesh->GetNumberOfPoints() - numberOfEdges + mesh->GetNumberOfPolys();
}

/** Prints `what` and returns false when `condition` fails. */
}

#endif
