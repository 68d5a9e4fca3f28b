// SPDX-License-Identifier: BSD-3-Clause
#include "vtkCSGTreeToPolyData.h"

#include "vtkCSGDataConversion.h"
#include "vtkCSGTree.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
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
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"

#include "csgSceneOpenSCAD.h"
#include "csgTreeToMesh.h"

#include <algorithm>

vtkStandardNewMacro(vtkCSGTreeToPolyData);

namespace
{
/**
 * The booleans TreeToMesh will run with grouping factor g, for progress: the same bottom-up
 * grouping on mesh counts alone (symbolic folding of empty results only makes fewer).
 */
int64_t ExpectedBooleans(const csg::Scene& s, int g)
{
  std::vector<int64_t> meshes(s.Nodes.size(), 0);
  int64_t booleans = 0;
  csg::VisitPostOrder(
    s, s.Root,
    [&](int32_t node) {
      meshes[node] = 1;
      return true;
    },
    [&](int32_t node) {
      const csg::Node& n = s.Nodes[node];
      meshes[node] = meshes[n.Left] + meshes[n.Right];
      if (g > 0 && meshes[node] >= g)
      {
        ++booleans;
        meshes[node] = 1;
      }
      return true;
    });
  return booleans + (meshes[s.Root] > 1 ? 1 : 0);
}

void ConvertResult(const csg::TreeToMeshResult& result, vtkPolyData* output)
{
  const csg::Mesh& m = result.Surface;
  vtkCSGDataConversion::SetPolygons(m.Points, m.FacetOffsets, m.FacetVertices, output);
  using vtkCSGDataConversion::AddCellArray;
  using vtkCSGDataConversion::AddFieldArray;
  vtkCellData* cellData = output->GetCellData();
  AddCellArray<vtkIntArray>(cellData, "PrimitiveId", result.PrimitiveId);
  AddCellArray<vtkIntArray>(cellData, "FaceId", result.FaceId);
  AddCellArray<vtkUnsignedCharArray>(cellData, "Flipped", result.Flipped);

  vtkFieldData* fieldData = output->GetFieldData();
  AddFieldArray<vtkIdTypeArray>(fieldData, "Booleans", { result.Booleans });
  AddFieldArray<vtkIdTypeArray>(fieldData, "WholeTreeAtOnce", { result.WholeTreeAtOnce ? 1 : 0 });
  AddFieldArray<vtkIdTypeArray>(fieldData, "Errors", { result.Errors });
  AddFieldArray<vtkDoubleArray>(fieldData, "Seconds", { result.Seconds });
}
}

//------------------------------------------------------------------------------
vtkCSGTreeToPolyData::vtkCSGTreeToPolyData()
  : Resolution(32)
  , ChordTolerance(0)
  , UseOpenSCADFacets(true)
  , GroupingFactor(8)
  , NumberOfThreads(0)
{
}

vtkCSGTreeToPolyData::~vtkCSGTreeToPolyData() = default;

//------------------------------------------------------------------------------
int vtkCSGTreeToPolyData::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkCSGTree");
  return 1;
}

//------------------------------------------------------------------------------
// Errors leave the output empty and return 1: a 0 would add the executive's
// multi-line "returned failure" report to the one clear message.
int vtkCSGTreeToPolyData::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkCSGTree* input = vtkCSGTree::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  if (!input || input->IsEmpty())
  {
    // Tree sources and readers fill piece 0 only: other pieces are empty, rightly.
    if (outputVector->GetInformationObject(0)->Get(
          vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER()) > 0)
    {
      return 1;
    }
    vtkErrorMacro("The input tree is empty.");
    return 1;
  }
  const csg::Scene& scene = input->GetScene();

  csg::TreeToMeshOptions options;
  options.Tessellation.Resolution = this->Resolution;
  options.Tessellation.ChordTolerance = this->ChordTolerance;
  if (this->UseOpenSCADFacets)
  {
    options.PrimitiveTessellation = csg::OpenSCADTessellations(input->GetOpenSCADFacets());
  }
  options.GroupingFactor = this->GroupingFactor;
  options.Boolean.NumberOfThreads = this->NumberOfThreads;

  // Each boolean reports its own 0..1 and costs at least one 20 ms poll when it does, so
  // only observed runs report, scaled by the booleans expected; a drop starts the next.
  const double expected =
    static_cast<double>(std::max<int64_t>(1, ExpectedBooleans(scene, this->GroupingFactor)));
  int64_t started = 0;
  double last = 1;
  if (this->HasObserver(vtkCommand::ProgressEvent))
  {
    options.Boolean.Progress = [&](double fraction) {
      started += fraction < last;
      last = fraction;
      this->UpdateProgress(std::min(1.0, (static_cast<double>(started - 1) + fraction) / expected));
      return !this->GetAbortExecute();
    };
  }

  this->UpdateProgress(0.0);
  const csg::TreeToMeshResult result = csg::TreeToMesh(scene, options);
  if (!vtkCSGDataConversion::KernelSucceeded(this, result.Ok, result.ErrorMessage))
  {
    return 1;
  }
  ConvertResult(result, output);
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkCSGTreeToPolyData::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Resolution: " << this->Resolution << "\n";
  os << indent << "ChordTolerance: " << this->ChordTolerance << "\n";
  os << indent << "UseOpenSCADFacets: " << (this->UseOpenSCADFacets ? "On" : "Off") << "\n";
  os << indent << "GroupingFactor: " << this->GroupingFactor << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
}
