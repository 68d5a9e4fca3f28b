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

#include <cmath>
#include <memory>
#include <sstream>
#include <vector>

vtkStandardNewMacro(vtkNaryBooleanPolyDataFilter);

namespace
{
// The VTK cell id of each kernel facet, left empty where facet f is cell f
// (triangle strips become several facets).
using FacetCells = std::vector<vtkIdType>;

bool CopyPoints(vtkPolyData* input, csg::Mesh& mesh, std::ostream& why)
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

bool CopyFacets(vtkPolyData* input, csg::Mesh& mesh, FacetCells& facetCells, std::ostream& why)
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

// Fills `mesh` from `input`, or says in `why` what makes it unusable.
bool ConvertInput(vtkPolyData* input, csg::Mesh& mesh, FacetCells& facetCells, std::ostream& why)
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

void ConvertResult(const csg::NaryBooleanResult& result, const std::vector<FacetCells>& facetCells,
  vtkPolyData* output)
{
  vtkCSGDataConversion::SetPolygons(
    result.Points, result.PolygonOffsets, result.PolygonVertices, output);
  // Kernel facets back to the input's cell ids (FacetCells).
  std::vector<vtkIdType> inputCellIds(result.InputCellId.size());
  for (size_t c = 0; c < inputCellIds.size(); ++c)
  {
    const FacetCells& cells = facetCells[result.InputIndex[c]];
    const int64_t facet = result.InputCellId[c];
    inputCellIds[c] = cells.empty() ? facet : cells[facet];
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
  AddFieldArray<vtkIdTypeArray>(fieldData, "PredicatesFiltered", { s.PredicatesFiltered });
  AddFieldArray<vtkIdTypeArray>(fieldData, "PredicatesExact", { s.PredicatesExact });
}
}

//------------------------------------------------------------------------------
vtkNaryBooleanPolyDataFilter::vtkNaryBooleanPolyDataFilter()
  : Expression("union")
  , NumberOfThreads(0)
  , Jitter(true)
  , Exact(true)
  , Seed(0)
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
  std::vector<FacetCells> facetCells(numberOfInputs);
  for (int i = 0; i < numberOfInputs; ++i)
  {
    std::ostringstream why;
    if (!ConvertInput(vtkPolyData::GetData(inputVector[0], i), meshes[i], facetCells[i], why))
    {
      vtkErrorMacro("Input " << i << " " << why.str() << ".");
      return 1;
    }
  }

  csg::NaryBooleanOptions options;
  options.NumberOfThreads = this->NumberOfThreads;
  options.Jitter = this->Jitter;
  options.Exact = this->Exact;
  options.Seed = this->Seed;
  options.LeafSize = this->LeafSize;
  options.OutputTriangles = this->OutputTriangles;
  // The kernel calls this from the calling thread only, so observers run where they expect.
  options.Progress = [this](double fraction) {
    this->UpdateProgress(fraction);
    return !this->GetAbortExecute();
  };

  this->UpdateProgress(0.0);
  const csg::NaryBooleanResult result = csg::ComputeNaryBoolean(meshes, *function, options);
  if (this->GetAbortExecute())
  {
    vtkDebugMacro("Aborted.");
    return 1;
  }
  if (!result.Ok)
  {
    vtkErrorMacro(<< result.ErrorMessage);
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
  os << indent << "Jitter: " << (this->Jitter ? "On" : "Off") << "\n";
  os << indent << "Exact: " << (this->Exact ? "On" : "Off") << "\n";
  os << indent << "Seed: " << this->Seed << "\n";
  os << indent << "LeafSize: " << this->LeafSize << "\n";
  os << indent << "OutputTriangles: " << (this->OutputTriangles ? "On" : "Off") << "\n";
}
