// SPDX-License-Identifier: BSD-3-Clause
// Kernel arrays into VTK data, for the adapters of every module (the n-ary boolean, CSG tree
// meshing, visual hulls). Header-only: each module links VTK already, and helpers this small
// need no library, export or wrapping of their own.
#ifndef vtkCSGDataConversion_h
#define vtkCSGDataConversion_h

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <cstdint>
#include <initializer_list>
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
}

#endif
