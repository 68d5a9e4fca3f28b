// SPDX-License-Identifier: BSD-3-Clause
#include "vtkCSGSurfaceReconstruction.h"

#include "vtkCSGDataConversion.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPolyData.h"

#include "csgPoissonSurface.h"

#include <algorithm>

vtkStandardNewMacro(vtkCSGSurfaceReconstruction);

vtkCSGSurfaceReconstruction::vtkCSGSurfaceReconstruction()
{
  const csg::PoissonSurfaceOptions defaults;
  this->Depth = defaults.Depth;
  this->NormalNeighbours = defaults.NormalNeighbours;
  this->UseViewpoint = defaults.ViewpointSet;
  std::copy(defaults.Viewpoint.begin(), defaults.Viewpoint.end(), this->Viewpoint);
  this->NumberOfThreads = defaults.NumberOfThreads;
}

int vtkCSGSurfaceReconstruction::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPointSet");
  return 1;
}

int vtkCSGSurfaceReconstruction::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPointSet* input = vtkPointSet::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  csg::OrientedCloud cloud;
  const vtkIdType count = input->GetNumberOfPoints();
  cloud.Points.resize(3 * static_cast<size_t>(count));
  for (vtkIdType i = 0; i < count; ++i)
  {
    input->GetPoint(i, &cloud.Points[3 * i]);
  }
  vtkPointData* pointData = input->GetPointData();
  vtkDataArray* normals = pointData->GetNormals();
  if (!normals)
  {
    normals = pointData->GetArray("Normals");
  }
  if (normals && normals->GetNumberOfComponents() == 3 && normals->GetNumberOfTuples() == count)
  {
    cloud.Normals.resize(cloud.Points.size());
    for (vtkIdType i = 0; i < count; ++i)
    {
      normals->GetTuple(i, &cloud.Normals[3 * i]);
    }
  }
  else
  {
    // A .pcd's normals: three fields of one component each.
    vtkDataArray* components[3] = { pointData->GetArray("normal_x"),
      pointData->GetArray("normal_y"), pointData->GetArray("normal_z") };
    if (std::all_of(components, components + 3, [count](vtkDataArray* component) {
          return component && component->GetNumberOfComponents() == 1 &&
            component->GetNumberOfTuples() == count;
        }))
    {
      cloud.Normals.resize(cloud.Points.size());
      for (vtkIdType i = 0; i < count; ++i)
      {
        for (int axis = 0; axis < 3; ++axis)
        {
          cloud.Normals[3 * i + axis] = components[axis]->GetComponent(i, 0);
        }
      }
    }
  }

  csg::PoissonSurfaceOptions options;
  options.Depth = this->Depth;
  options.NormalNeighbours = this->NormalNeighbours;
  options.ViewpointSet = this->UseViewpoint;
  std::copy(this->Viewpoint, this->Viewpoint + 3, options.Viewpoint.begin());
  options.NumberOfThreads = this->NumberOfThreads;
  options.Progress = [this](double fraction) {
    this->UpdateProgress(fraction);
    return !this->GetAbortExecute();
  };
  const csg::PoissonSurfaceResult result = csg::ReconstructPoissonSurface(cloud, options);
  if (!vtkCSGDataConversion::KernelSucceeded(this, result.Ok, result.ErrorMessage))
  {
    return 1;
  }
  const csg::Mesh& surface = result.Surface;
  vtkCSGDataConversion::SetPolygons(
    surface.Points, surface.FacetOffsets, surface.FacetVertices, output);
  const auto& statistics = result.Statistics;
  vtkFieldData* field = output->GetFieldData();
  using vtkCSGDataConversion::AddFieldArray;
  AddFieldArray<vtkIntArray>(field, "NormalsEstimated", { statistics.NormalsEstimated ? 1 : 0 });
  AddFieldArray<vtkIdTypeArray>(field, "PoissonTriangles", { statistics.PoissonTriangles });
  AddFieldArray<vtkIdTypeArray>(field, "RemovedComponents", { statistics.RemovedComponents });
  AddFieldArray<vtkIdTypeArray>(field, "RemovedTriangles", { statistics.RemovedTriangles });
  AddFieldArray<vtkIdTypeArray>(field, "FilledHoles", { statistics.FilledHoles });
  AddFieldArray<vtkDoubleArray>(field, "NormalsSeconds", { statistics.NormalsSeconds });
  AddFieldArray<vtkDoubleArray>(
    field, "ReconstructionSeconds", { statistics.ReconstructionSeconds });
  AddFieldArray<vtkDoubleArray>(field, "CleaningSeconds", { statistics.CleaningSeconds });
  return 1;
}

void vtkCSGSurfaceReconstruction::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Depth: " << this->Depth << "\n";
  os << indent << "NormalNeighbours: " << this->NormalNeighbours << "\n";
  os << indent << "UseViewpoint: " << this->UseViewpoint << "\n";
  os << indent << "Viewpoint: " << this->Viewpoint[0] << " " << this->Viewpoint[1] << " "
     << this->Viewpoint[2] << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
}
