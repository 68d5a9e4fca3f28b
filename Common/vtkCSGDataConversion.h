// SPDX-License-Identifier: BSD-3-Clause
// Kernel arrays into VTK data and polygon meshes into kernel meshes, for the adapters of every
// module (the n-ary boolean, CSG tree meshing, visual hulls). Header-only: each module links VTK
// already, and helpers this small need no library, export or wrapping of their own. Also how
// each adapter ends on its kernel's answer (KernelSucceeded).
#ifndef vtkCSGDataConversion_h
#define vtkCSGDataConversion_h

#include "vtkAlgorithm.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include "csgMesh.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

namespace vtkCSGDataConversion
{
/** Points (x0 y0 z0 x1 ...) in double precision and polygons (`offsets` into `vertices`, the
 * kernel's layout and vtkCellArray's) as `output`'s points and polys. */
inline void SetPolygons(const std::vector<double>& points, const std::vector<int64_t>& offsets,
  const std::vector<int64_t>& vertices, vtkPolyData* output)
{
  vtkNew<vtkPoints> coordinates;
  coordinates->SetDataTypeToDouble();
  coordinates->SetNumberOfPoints(static_cast<vtkIdType>(points.size() / 3));
  std::copy(points.begin(), points.end(),
    vtkDoubleArray::SafeDownCast(coordinates->GetData())->GetPointer(0));
  vtkNew<vtkIdTypeArray> cellOffsets, connectivity;
  cellOffsets->SetNumberOfValues(static_cast<vtkIdType>(offsets.size()));
  std::copy(offsets.begin(), offsets.end(), cellOffsets->GetPointer(0));
  connectivity->SetNumberOfValues(static_cast<vtkIdType>(vertices.size()));
  std::copy(vertices.begin(), vertices.end(), connectivity->GetPointer(0));
  vtkNew<vtkCellArray> polys;
  polys->SetData(cellOffsets, connectivity);
  output->SetPoints(coordinates);
  output->SetPolys(polys);
}

/** A cell data array `name` of one value per cell. */
template <class ArrayType, class Values>
void AddCellArray(vtkCellData* cellData, const char* name, const Values& values)
{
  vtkNew<ArrayType> array;
  array->SetName(name);
  array->SetNumberOfValues(static_cast<vtkIdType>(values.size()));
  std::copy(values.begin(), values.end(), array->GetPointer(0));
  cellData->AddArray(array);
}

/** A field data array `name` of a few values (a statistic, a count per vertex order). */
template <class ArrayType>
void AddFieldArray(vtkFieldData* fieldData, const char* name,
  std::initializer_list<typename ArrayType::ValueType> values)
{
  vtkNew<ArrayType> array;
  array->SetName(name);
  array->SetNumberOfValues(static_cast<vtkIdType>(values.size()));
  std::copy(values.begin(), values.end(), array->GetPointer(0));
  fieldData->AddArray(array);
}

// The VTK cell id of each kernel facet, left empty where facet f is cell f
// (triangle strips become several facets).
using FacetCells = std::vector<vtkIdType>;

inline bool CopyPoints(vtkPolyData* input, csg::Mesh& mesh, std::ostream& why)
{
  const vtkIdType numberOfPoints = input->GetNumberOfPoints();
  mesh.Points.resize(3 * static_cast<size_t>(numberOfPoints));
  for (vtkIdType i = 0; i < numberOfPoints; ++i)
  {
    double* p = mesh.Points.data() + 3 * i;
    input->GetPoint(i, p);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
    {
      why << "point " << i << " has a non-finite coordinate (" << p[0] << ", " << p[1] << ", "
          << p[2] << ")";
      return false;
    }
  }
  return true;
}

inline bool CopyFacets(
  vtkPolyData* input, csg::Mesh& mesh, FacetCells& facetCells, std::ostream& why)
{
  const vtkIdType numberOfPoints = input->GetNumberOfPoints();
  const vtkIdType numberOfPolys = input->GetNumberOfPolys();
  const bool hasStrips = input->GetNumberOfStrips() > 0;
  mesh.FacetOffsets.reserve(numberOfPolys + 1);
  mesh.FacetVertices.reserve(input->GetPolys()->GetNumberOfConnectivityIds());

  auto validIds = [&](vtkIdType cellId, vtkIdType npts, const vtkIdType* pts) {
    if (npts < 3)
    {
      why << "cell " << cellId << " has " << npts << " points; polygons need at least 3";
      return false;
    }
    for (vtkIdType k = 0; k < npts; ++k)
    {
      if (pts[k] < 0 || pts[k] >= numberOfPoints)
      {
        why << "cell " << cellId << " refers to point " << pts[k] << " of " << numberOfPoints;
        return false;
      }
    }
    return true;
  };

  vtkIdType npts;
  const vtkIdType* pts;
  auto polys = vtk::TakeSmartPointer(input->GetPolys()->NewIterator());
  for (polys->GoToFirstCell(); !polys->IsDoneWithTraversal(); polys->GoToNextCell())
  {
    polys->GetCurrentCell(npts, pts);
    const vtkIdType cellId = polys->GetCurrentCellId();
    if (!validIds(cellId, npts, pts))
    {
      return false;
    }
    mesh.AddFacet(pts, pts + npts);
    if (hasStrips)
    {
      facetCells.push_back(cellId);
    }
  }

  // Strip triangle k is (k, k+1, k+2) with every other one reversed to keep the
  // strip's orientation; the repeated-point triangles strips use to turn are dropped.
  auto strips = vtk::TakeSmartPointer(input->GetStrips()->NewIterator());
  for (strips->GoToFirstCell(); !strips->IsDoneWithTraversal(); strips->GoToNextCell())
  {
    strips->GetCurrentCell(npts, pts);
    const vtkIdType cellId = numberOfPolys + strips->GetCurrentCellId();
    if (!validIds(cellId, npts, pts))
    {
      return false;
    }
    for (vtkIdType k = 0; k + 2 < npts; ++k)
    {
      const vtkIdType a = pts[k], b = pts[k + 1], c = pts[k + 2];
      if (a == b || b == c || a == c)
      {
        continue;
      }
      if (k % 2 == 0)
      {
        mesh.AddFacet({ a, b, c });
      }
      else
      {
        mesh.AddFacet({ b, a, c });
      }
      facetCells.push_back(cellId);
    }
  }
  return true;
}

/** Fills `mesh` from the polygons and strips of `input`, or says in `why` what makes it
 * unusable as a solid (empty, vertex or line cells, ids out of range, non-finite points). */
inline bool MeshFromPolyData(
  vtkPolyData* input, csg::Mesh& mesh, FacetCells& facetCells, std::ostream& why)
{
  if (!input || input->GetNumberOfCells() == 0)
  {
    why << "is empty";
    return false;
  }
  if (input->GetNumberOfVerts() > 0 || input->GetNumberOfLines() > 0)
  {
    why << "has " << input->GetNumberOfVerts() << " vertex and " << input->GetNumberOfLines()
        << " line cells; only polygons and triangle strips bound a solid";
    return false;
  }
  std::ostringstream detail;
  if (!CopyPoints(input, mesh, detail) || !CopyFacets(input, mesh, facetCells, detail))
  {
    why << "is invalid: " << detail.str();
    return false;
  }
  return true; // closedness and orientation: the kernel's topology pass checks them
}

/**
 * Whether an adapter goes on to convert its kernel's answer: not when it was aborted (the
 * output left empty, no error: the user asked) nor when the kernel failed (its message the
 * algorithm's one error event, the output left empty).
 */
inline bool KernelSucceeded(vtkAlgorithm* algorithm, bool ok, const std::string& error)
{
  if (algorithm->GetAbortExecute())
  {
    vtkDebugWithObjectMacro(algorithm, "Aborted.");
    return false;
  }
  if (!ok)
  {
    vtkErrorWithObjectMacro(algorithm, << error);
    return false;
  }
  return true;
}
}

#endif
