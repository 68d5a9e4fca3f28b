// SPDX-License-Identifier: BSD-3-Clause
#include "vtkNaryBooleanPolyDataFilter.h"

#include "vtkCSGDataConversion.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"

#include "csgBooleanFunction.h"
#include "csgNaryBoolean.h"
#include "csgVolumetricBoolean.h"

#include <cmath>
#include <memory>
#include <sstream>
#include <vector>

vtkStandardNewMacro(vtkNaryBooleanPolyDataFilter);

namespace
{
void ConvertResult(const csg::NaryBooleanResult& result,
  const std::vector<vtkCSGDataConversion::FacetCells>& facetCells, vtkPolyData* output)
{
  vtkCSGDataConversion::SetPolygons(
    result.Points, result.PolygonOffsets, result.PolygonVertices, output);
  // Kernel facets back to the input's cell ids (FacetCells).
  std::vector<vtkIdType> inputCellIds(result.InputCellId.size());
  for (size_t c = 0; c < inputCellIds.size(); ++c)
  {
    const vtkCSGDataConversion::FacetCells& cells = facetCells[result.InputIndex[c]];
    const int64_t facet = result.InputCellId[c];
    inputCellIds[c] = cells.empty() || facet < 0 ? facet : cells[facet];
  }
  vtkCellData* cellData = output->GetCellData();
  vtkCSGDataConversion::AddCellArray<vtkIntArray>(cellData, "InputIndex", result.InputIndex);
  vtkCSGDataConversion::AddCellArray<vtkIdTypeArray>(cellData, "InputCellId", inputCellIds);
  vtkCSGDataConversion::AddCellArray<vtkUnsignedCharArray>(cellData, "Flipped", result.Flipped);

  using vtkCSGDataConversion::AddFieldArray;
  const csg::NaryBooleanStatistics& s = result.Statistics;
  vtkFieldData* fieldData = output->GetFieldData();
  AddFieldArray<vtkIdTypeArray>(fieldData, "Errors", { s.Errors });
  AddFieldArray<vtkDoubleArray>(fieldData, "TopologySeconds", { s.TopologySeconds });
  AddFieldArray<vtkDoubleArray>(fieldData, "KdVerticesSeconds", { s.KdVerticesSeconds });
  AddFieldArray<vtkDoubleArray>(fieldData, "FacetsSeconds", { s.FacetsSeconds });
  AddFieldArray<vtkDoubleArray>(fieldData, "TotalSeconds", { s.TotalSeconds });
  AddFieldArray<vtkIdTypeArray>(fieldData, "KdNodes", { s.KdNodes });
  AddFieldArray<vtkIdTypeArray>(fieldData, "KdLeaves", { s.KdLeaves });
  AddFieldArray<vtkIdTypeArray>(fieldData, "KdPrunedCells", { s.KdPrunedCells });
  AddFieldArray<vtkIdTypeArray>(fieldData, "KdCopiedCells", { s.KdCopiedCells });
  AddFieldArray<vtkIntArray>(fieldData, "KdMaxDepth", { s.KdMaxDepth });
  AddFieldArray<vtkIdTypeArray>(fieldData, "VerticesByOrder",
    { s.VerticesByOrder[0], s.VerticesByOrder[1], s.VerticesByOrder[2] });
  AddFieldArray<vtkIdTypeArray>(fieldData, "Looplets", { s.Looplets });
  AddFieldArray<vtkIntArray>(fieldData, "Threads", { s.Threads });
  AddFieldArray<vtkIdTypeArray>(fieldData, "InputFacets", { s.InputFacets });
  AddFieldArray<vtkIdTypeArray>(fieldData, "CollapsedFacets", { s.CollapsedFacets });
  AddFieldArray<vtkIdTypeArray>(fieldData, "InvertedFacets", { s.InvertedFacets });
  AddFieldArray<vtkIdTypeArray>(fieldData, "DroppedShells", { s.DroppedShells });
  AddFieldArray<vtkIdTypeArray>(fieldData, "SplitShells", { s.SplitShells });
  AddFieldArray<vtkIdTypeArray>(fieldData, "SnapCrossings", { s.SnapCrossings });
  AddFieldArray<vtkIdTypeArray>(fieldData, "PredicatesFiltered", { s.PredicatesFiltered });
  AddFieldArray<vtkIdTypeArray>(fieldData, "PredicatesExact", { s.PredicatesExact });
  if (s.VoxelSize > 0)
  {
    AddFieldArray<vtkDoubleArray>(fieldData, "VoxelSize", { s.VoxelSize });
    AddFieldArray<vtkDoubleArray>(fieldData, "ErrorEstimate", { s.ErrorEstimate });
  }
}
}

//------------------------------------------------------------------------------
vtkNaryBooleanPolyDataFilter::vtkNaryBooleanPolyDataFilter()
  : Expression("union")
  , NumberOfThreads(0)
  , LeafSize(20)
  , OutputTriangles(true)
{
}

vtkNaryBooleanPolyDataFilter::~vtkNaryBooleanPolyDataFilter() = default;

//------------------------------------------------------------------------------
int vtkNaryBooleanPolyDataFilter::FillInputPortInformation(int port, vtkInformation* info)
{
  if (!this->Superclass::FillInputPortInformation(port, info))
  {
    return 0;
  }
  info->Set(vtkAlgorithm::INPUT_IS_REPEATABLE(), 1);
  // Optional, so that no input reaches RequestData and gets this filter's own message.
  info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

//------------------------------------------------------------------------------
// The solids must be whole: every piece asks for all of each input, and piece 0 alone computes.
int vtkNaryBooleanPolyDataFilter::RequestUpdateExtent(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector, vtkInformationVector* vtkNotUsed(outputVector))
{
  for (int i = 0; i < inputVector[0]->GetNumberOfInformationObjects(); ++i)
  {
    vtkInformation* inInfo = inputVector[0]->GetInformationObject(i);
    inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER(), 0);
    inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES(), 1);
    inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(), 0);
  }
  return 1;
}

//------------------------------------------------------------------------------
// Errors leave the output empty and return 1: a 0 would add the executive's
// multi-line "returned failure" report to the one clear message.
int vtkNaryBooleanPolyDataFilter::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (outputVector->GetInformationObject(0)->Get(
        vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER()) > 0)
  {
    return 1; // piece 0 holds the whole result
  }
  const int numberOfInputs = inputVector[0]->GetNumberOfInformationObjects();
  if (numberOfInputs == 0)
  {
    vtkErrorMacro("No input: connect at least one closed polygonal mesh.");
    return 1;
  }

  csg::ParseError parseError;
  const std::unique_ptr<csg::BooleanFunction> function =
    csg::BooleanFunction::Parse(this->Expression, numberOfInputs, &parseError);
  if (!function)
  {
    vtkErrorMacro("Expression \"" << this->Expression << "\" over " << numberOfInputs
                                  << (numberOfInputs == 1 ? " input" : " inputs") << ", column "
                                  << parseError.Column << ": " << parseError.Message);
    return 1;
  }

  std::vector<csg::Mesh> meshes(numberOfInputs);
  std::vector<vtkCSGDataConversion::FacetCells> facetCells(numberOfInputs);
  for (int i = 0; i < numberOfInputs; ++i)
  {
    std::ostringstream why;
    if (!vtkCSGDataConversion::MeshFromPolyData(
          vtkPolyData::GetData(inputVector[0], i), meshes[i], facetCells[i], why))
    {
      vtkErrorMacro("Input " << i << " " << why.str() << ".");
      return 1;
    }
  }

  csg::NaryBooleanOptions options;
  options.NumberOfThreads = this->NumberOfThreads;
  options.LeafSize = this->LeafSize;
  options.OutputTriangles = this->OutputTriangles;
  // The kernel calls this from the calling thread only, so observers run where they expect.
  options.Progress = [this](double fraction) {
    this->UpdateProgress(fraction);
    return !this->GetAbortExecute();
  };

  this->UpdateProgress(0.0);
  csg::VolumetricOptions volumetric;
  volumetric.VoxelSize = this->VoxelSize;
  volumetric.NumberOfThreads = this->NumberOfThreads;
  volumetric.Progress = options.Progress;
  const csg::NaryBooleanResult result = this->Volumetric
    ? csg::ComputeVolumetricBoolean(meshes, *function, volumetric)
    : csg::ComputeNaryBoolean(meshes, *function, options);
  if (!vtkCSGDataConversion::KernelSucceeded(this, result.Ok, result.ErrorMessage))
  {
    return 1;
  }
  ConvertResult(result, facetCells, output);
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkNaryBooleanPolyDataFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Expression: " << this->Expression << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
  os << indent << "LeafSize: " << this->LeafSize << "\n";
  os << indent << "Volumetric: " << (this->Volumetric ? "On" : "Off") << "\n";
  os << indent << "VoxelSize: " << this->VoxelSize << "\n";
  os << indent << "OutputTriangles: " << (this->OutputTriangles ? "On" : "Off") << "\n";
}
