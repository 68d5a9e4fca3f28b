// SPDX-License-Identifier: BSD-3-Clause
#include "vtkCSGPointClassifier.h"

#include "vtkArrayDispatch.h"
#include "vtkCSGDataConversion.h"
#include "vtkCSGTree.h"
#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkDataArrayRange.h"
#include "vtkDataObject.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"

#include "csgPointMembership.h"

#include <chrono>
#include <numeric>
#include <sstream>

vtkStandardNewMacro(vtkCSGPointClassifier);

//------------------------------------------------------------------------------
vtkCSGPointClassifier::vtkCSGPointClassifier()
{
  this->SetNumberOfInputPorts(2);
}

//------------------------------------------------------------------------------
int vtkCSGPointClassifier::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 0)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPointSet");
    return 1;
  }
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkCSGTree");
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

//------------------------------------------------------------------------------
int vtkCSGPointClassifier::RequestUpdateExtent(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  this->Superclass::RequestUpdateExtent(request, inputVector, outputVector);
  if (vtkInformation* solid = inputVector[1]->GetInformationObject(0))
  {
    solid->Set(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER(), 0);
    solid->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES(), 1);
    solid->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(), 0);
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkCSGPointClassifier::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPointSet* input = vtkPointSet::GetData(inputVector[0]);
  vtkDataObject* solid = vtkDataObject::GetData(inputVector[1]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  const auto start = std::chrono::steady_clock::now();

  const vtkIdType count = input ? input->GetNumberOfPoints() : 0;
  std::vector<csg::Vec3> points(static_cast<size_t>(count));
  if (count > 0)
  {
    const auto copy = [&points](auto* coordinates) {
      const auto tuples = vtk::DataArrayTupleRange<3>(coordinates);
      vtkSMPTools::For(0, tuples.size(), [&](vtkIdType begin, vtkIdType end) {
        for (vtkIdType i = begin; i < end; ++i)
        {
          points[i] = { static_cast<double>(tuples[i][0]), static_cast<double>(tuples[i][1]),
            static_cast<double>(tuples[i][2]) };
        }
      });
    };
    vtkDataArray* coordinates = input->GetPoints()->GetData();
    // Float and double coordinates read directly, any other type through GetComponent.
    if (!vtkArrayDispatch::DispatchByValueType<vtkArrayDispatch::Reals>::Execute(coordinates, copy))
    {
      copy(coordinates);
    }
  }
  csg::MembershipOptions options;
  options.NumberOfThreads = this->NumberOfThreads;
  if (this->HasObserver(vtkCommand::ProgressEvent) || this->GetAbortExecute())
  {
    options.Progress = [this](double fraction) {
      this->UpdateProgress(fraction);
      return !this->GetAbortExecute();
    };
  }
  std::vector<csg::PointClass> classes;
  csg::MembershipCounts counts;
  std::string error;
  if (vtkCSGTree* tree = vtkCSGTree::SafeDownCast(solid))
  {
    if (tree->IsEmpty())
    {
      error = "the solid's tree is empty";
    }
    else if (!csg::ClassifyPoints(tree->GetScene(), points, options, classes, counts))
    {
      error = "aborted";
    }
  }
  else if (vtkPolyData* mesh = vtkPolyData::SafeDownCast(solid))
  {
    csg::Mesh kernelMesh;
    vtkCSGDataConversion::FacetCells cells;
    std::ostringstream why;
    if (!vtkCSGDataConversion::MeshFromPolyData(mesh, kernelMesh, cells, why))
    {
      error = "the solid " + why.str();
    }
    else
    {
      error = csg::ClassifyPoints(kernelMesh, points, options, classes, counts);
      if (!error.empty() && error != "aborted")
      {
        error = "the solid is refused: " + error;
      }
    }
  }
  else
  {
    error = "give a vtkCSGTree or a closed vtkPolyData as the solid (input 1)";
  }
  // The kernel answers "aborted" only when AbortExecute made its progress callback stop it.
  if (!vtkCSGDataConversion::KernelSucceeded(this, error.empty(), error))
  {
    return 1;
  }

  // The kept points with their data, in input order.
  const csg::PointClass wanted =
    this->InsideOut ? csg::PointClass::Outside : csg::PointClass::Inside;
  vtkNew<vtkPoints> kept;
  kept->SetDataType(input->GetPoints() ? input->GetPoints()->GetDataType() : VTK_FLOAT);
  vtkPointData* in = input->GetPointData();
  vtkPointData* out = output->GetPointData();
  if (this->ExtractPoints)
  {
    vtkNew<vtkIdList> ids;
    for (vtkIdType i = 0; i < count; ++i)
    {
      if (classes[i] == wanted)
      {
        ids->InsertNextId(i);
      }
    }
    if (ids->GetNumberOfIds() > 0)
    {
      input->GetPoints()->GetPoints(ids, kept);
    }
    vtkNew<vtkIdList> to;
    to->SetNumberOfIds(ids->GetNumberOfIds());
    std::iota(to->begin(), to->end(), vtkIdType(0));
    out->CopyAllocate(in, ids->GetNumberOfIds());
    out->CopyData(in, ids, to);
  }
  else
  {
    if (input->GetPoints())
    {
      kept->DeepCopy(input->GetPoints());
    }
    out->ShallowCopy(in);
    vtkNew<vtkUnsignedCharArray> inside;
    inside->SetName("Inside");
    inside->SetNumberOfValues(count);
    for (vtkIdType i = 0; i < count; ++i)
    {
      inside->SetValue(i, classes[i] == csg::PointClass::Inside);
    }
    out->AddArray(inside);
  }
  output->SetPoints(kept);
  if (this->GenerateVertices)
  {
    const vtkIdType n = kept->GetNumberOfPoints();
    vtkNew<vtkIdTypeArray> offsets, connectivity;
    offsets->SetNumberOfValues(n + 1);
    connectivity->SetNumberOfValues(n);
    std::iota(offsets->GetPointer(0), offsets->GetPointer(0) + n + 1, vtkIdType(0));
    std::iota(connectivity->GetPointer(0), connectivity->GetPointer(0) + n, vtkIdType(0));
    vtkNew<vtkCellArray> vertices;
    vertices->SetData(offsets, connectivity);
    output->SetVerts(vertices);
  }
  const std::chrono::duration<double> seconds = std::chrono::steady_clock::now() - start;
  vtkFieldData* field = output->GetFieldData();
  vtkCSGDataConversion::AddFieldArray<vtkIdTypeArray>(field, "PointsInside", { counts.Inside });
  vtkCSGDataConversion::AddFieldArray<vtkIdTypeArray>(field, "PointsOutside", { counts.Outside });
  vtkCSGDataConversion::AddFieldArray<vtkIdTypeArray>(field, "PointsSkipped", { counts.Skipped });
  vtkCSGDataConversion::AddFieldArray<vtkDoubleArray>(field, "Seconds", { seconds.count() });
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkCSGPointClassifier::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ExtractPoints: " << (this->ExtractPoints ? "On" : "Off") << "\n";
  os << indent << "InsideOut: " << (this->InsideOut ? "On" : "Off") << "\n";
  os << indent << "GenerateVertices: " << (this->GenerateVertices ? "On" : "Off") << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
}
