// SPDX-License-Identifier: BSD-3-Clause
// vtkVisualHull on 8 synthetic views of the unit sphere: from the files, from cones made by
// vtkSilhouetteConeSource, and clipped to a box. The hull is closed, contains the sphere
// and is not much larger; the two ways in give the same hull.
#include "vtkVisualHullTestUtilities.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkSilhouetteConeSource.h"
#include "vtkVisualHull.h"

#include "csgTestSolid.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace
{
using namespace vtkVisualHullTest;

double Field(vtkPolyData* output, const char* name)
{
  vtkDataArray* array = output->GetFieldData()->GetArray(name);
  return array ? array->GetComponent(0, 0) : -1;
}
}

int TestVisualHullSphere(int, char*[])
{
  constexpr int Views = 8;
  const csg::Mesh sphere = UnitSphere();
  const double sphereVolume = csg::MeshVolume(sphere);
  const std::string cameraFile = WriteViews(sphere, Views, "sphere8");
  bool ok = true;

  vtkNew<vtkVisualHull> hull;
  hull->SetCameraFileName(cameraFile.c_str());
  hull->SetNearDepth(0.5 * Distance);
  hull->SetFarDepth(2 * Distance);
  hull->SetNumberOfThreads(2);
  hull->Update();
  vtkPolyData* output = hull->GetOutput();
  const double volume = Volume(output);
  std::cout << "8 views: " << output->GetNumberOfPolys() << " triangles, volume ratio "
            << volume / sphereVolume << ", " << Field(output, "ConeFacets") << " cone facets, "
            << Field(output, "TotalSeconds") << " s" << std::endl;
  ok &= Check(output->GetNumberOfPolys() > 0, "the hull is empty");
  ok &= Check(CountOpenEdges(output) == 0, "the hull is not closed");
  // Eight views leave corners: the hull is larger than the sphere, but not by half.
  ok &= Check(volume / sphereVolume > 0.99 && volume / sphereVolume < 1.5,
    "volume ratio " + std::to_string(volume / sphereVolume));
  ok &= Check(Field(output, "Cones") == Views && Field(output, "ConeFacets") > 0 &&
      Field(output, "Errors") == 0 && Field(output, "TotalSeconds") >= 0 &&
      Field(output, "BooleanSeconds") >= 0 && Field(output, "KdVerticesSeconds") >= 0,
    "field data");

  // Every sphere vertex inside, or within 1.5 pixels (outline sampling plus tolerance) at
  // the far side of the sphere.
  const csg::Mesh hullMesh = ToMesh(output);
  const double tolerance = 1.5 * (Distance + 1) / Focal;
  int outside = 0;
  for (int64_t i = 0; i < sphere.GetNumberOfPoints(); ++i)
  {
    const csg::Vec3 p(&sphere.Points[3 * i]);
    outside += csgtest::WindingNumber(hullMesh, p) < 0.5 &&
      csgtest::SurfaceDistance(hullMesh, p) > tolerance;
  }
  ok &= Check(outside == 0, std::to_string(outside) + " sphere vertices outside the hull");

  // The same cones as sources, connected to the filter.
  vtkNew<vtkVisualHull> fromCones;
  for (int i = 0; i < Views; ++i)
  {
    vtkNew<vtkSilhouetteConeSource> cone;
    cone->SetCameraFileName(cameraFile.c_str());
    cone->SetCameraIndex(i);
    cone->SetNearDepth(0.5 * Distance);
    cone->SetFarDepth(2 * Distance);
    fromCones->AddInputConnection(cone->GetOutputPort());
  }
  fromCones->SetNumberOfThreads(2);
  fromCones->Update();
  const double conesVolume = Volume(fromCones->GetOutput());
  ok &= Check(std::abs(conesVolume / volume - 1) < 1e-9,
    "from cones: volume " + std::to_string(conesVolume) + ", from files " + std::to_string(volume));

  // Clipped to a box that cuts the sphere: smaller, still closed.
  vtkNew<vtkVisualHull> boxed;
  boxed->SetCameraFileName(cameraFile.c_str());
  boxed->UseBoundingBoxOn();
  boxed->SetBounds(-1.5, 1.5, -1.5, 1.5, -0.5, 1.5);
  boxed->Update();
  const double boxedVolume = Volume(boxed->GetOutput());
  ok &= Check(CountOpenEdges(boxed->GetOutput()) == 0, "the boxed hull is not closed");
  ok &= Check(boxedVolume > 0.5 * volume && boxedVolume < 0.9 * volume,
    "boxed volume " + std::to_string(boxedVolume) + " of " + std::to_string(volume));

  // ConeIndex: every view carves the boxed hull, and the box's facets (index Views) lie on
  // the one box face that cuts the sphere, z = -0.5.
  vtkPolyData* boxedOutput = boxed->GetOutput();
  vtkDataArray* coneIndex = boxedOutput->GetCellData()->GetArray("ConeIndex");
  ok &= Check(coneIndex && coneIndex->GetNumberOfTuples() == boxedOutput->GetNumberOfCells(),
    "no ConeIndex per cell");
  std::vector<int> facetsOfCone(Views + 1, 0);
  bool offTheBoxFace = false;
  for (vtkIdType c = 0; coneIndex && c < boxedOutput->GetNumberOfCells(); ++c)
  {
    const int cone = static_cast<int>(coneIndex->GetComponent(c, 0));
    if (cone < 0 || cone > Views)
    {
      ok &= Check(false, "ConeIndex " + std::to_string(cone));
      break;
    }
    ++facetsOfCone[cone];
    vtkIdType n;
    const vtkIdType* ids;
    boxedOutput->GetCellPoints(c, n, ids);
    for (vtkIdType k = 0; cone == Views && k < n; ++k)
    {
      offTheBoxFace |= boxedOutput->GetPoint(ids[k])[2] != -0.5;
    }
  }
  ok &= Check(std::count(facetsOfCone.begin(), facetsOfCone.end(), 0) == 0,
    "a view or the box carves nothing");
  ok &= Check(!offTheBoxFace, "a facet of the box off its face z = -0.5");
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
