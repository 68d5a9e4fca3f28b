// SPDX-License-Identifier: BSD-3-Clause
// Through an installed vtkCSG: the union of two unit cubes overlapping in an eighth of one
// (volume 1.875) with vtkNaryBooleanPolyDataFilter, closed; and a scene of the CSG tree
// kernel held by a vtkCSGTree, whose csg::Scene answers point membership.
#include "vtkCSGTree.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkNaryBooleanPolyDataFilter.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include "csgScene.h"

#include <cmath>
#include <cstdio>
#include <map>
#include <utility>

namespace
{
vtkSmartPointer<vtkPolyData> Cube(double x, double y, double z)
{
  auto cube = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (int k = 0; k < 8; ++k)
  {
    points->InsertNextPoint(x + (k & 1), y + ((k >> 1) & 1), z + ((k >> 2) & 1));
  }
  const vtkIdType faces[6][4] = { { 0, 2, 3, 1 }, { 4, 5, 7, 6 }, { 0, 1, 5, 4 }, { 2, 6, 7, 3 },
    { 0, 4, 6, 2 }, { 1, 3, 7, 5 } };
  vtkNew<vtkCellArray> polygons;
  for (const auto& face : faces)
  {
    polygons->InsertNextCell(4, face);
  }
  cube->SetPoints(points);
  cube->SetPolys(polygons);
  return cube;
}

/** The enclosed volume (divergence theorem over each polygon's fan) and whether every edge
 * is walked once each way. */
double Volume(vtkPolyData* mesh, bool& closed)
{
  double volume = 0;
  std::map<std::pair<vtkIdType, vtkIdType>, int> walks;
  auto polygons = vtk::TakeSmartPointer(mesh->GetPolys()->NewIterator());
  for (polygons->GoToFirstCell(); !polygons->IsDoneWithTraversal(); polygons->GoToNextCell())
  {
    vtkIdType n;
    const vtkIdType* ids;
    polygons->GetCurrentCell(n, ids);
    double a[3], b[3], c[3];
    mesh->GetPoint(ids[0], a);
    for (vtkIdType k = 1; k + 1 < n; ++k)
    {
      mesh->GetPoint(ids[k], b);
      mesh->GetPoint(ids[k + 1], c);
      volume += (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
                  a[2] * (b[0] * c[1] - b[1] * c[0])) /
        6;
    }
    for (vtkIdType k = 0; k < n; ++k)
    {
      ++walks[{ ids[k], ids[(k + 1) % n] }];
    }
  }
  closed = !walks.empty();
  for (const auto& walk : walks)
  {
    const auto back = walks.find({ walk.first.second, walk.first.first });
    closed = closed && back != walks.end() && back->second == walk.second;
  }
  return volume;
}
}

int main()
{
  vtkNew<vtkNaryBooleanPolyDataFilter> boolean;
  boolean->AddInputData(Cube(0, 0, 0));
  boolean->AddInputData(Cube(0.5, 0.5, 0.5));
  boolean->SetExpression("0 | 1");
  boolean->Update();
  bool closed = false;
  const double volume = Volume(boolean->GetOutput(), closed);
  std::printf("union of two cubes: volume %.15g, %s\n", volume, closed ? "closed" : "open");

  csg::Scene scene;
  scene.AddLeaf(scene.AddPrimitive(csg::MakeBox(csg::Vec3(0, 0, 0), csg::Vec3(1, 2, 3))));
  scene.Root = 0;
  vtkNew<vtkCSGTree> tree;
  const bool finalized = scene.Finalize();
  tree->SetScene(std::move(scene));
  const bool contains =
    tree->GetScene().Contains(tree->GetScene().Root, csg::Vec3(0.5, 1.9, 2.9)) &&
    !tree->GetScene().Contains(tree->GetScene().Root, csg::Vec3(0.5, 2.1, 2.9));
  std::printf("scene of one box: %s\n", finalized && contains ? "membership right" : "WRONG");
  return closed && std::fabs(volume - 1.875) < 1e-12 && finalized && contains ? 0 : 1;
}
