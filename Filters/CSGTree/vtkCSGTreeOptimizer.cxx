// SPDX-License-Identifier: BSD-3-Clause
#include "vtkCSGTreeOptimizer.h"

#include "vtkCSGDataConversion.h"
#include "vtkCSGTree.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkTypeInt64Array.h"

#include "csgSceneOpenSCAD.h"
#include "csgTreeOptimizer.h"

vtkStandardNewMacro(vtkCSGTreeOptimizer);

//------------------------------------------------------------------------------
vtkCSGTreeOptimizer::vtkCSGTreeOptimizer()
{
  const csg::TreeOptimizerOptions defaults;
  this->PositiveForm = defaults.PositiveForm;
  this->SpatialOptimization = defaults.SpatialOptimization;
  this->HeightMinimization = defaults.HeightMinimization;
  this->SAHBins = defaults.SAHBins;
  this->MaxDuplicatedLeavesPerLeaf = defaults.MaxDuplicatedLeavesPerLeaf;
}

//------------------------------------------------------------------------------
vtkCSGTreeOptimizer::~vtkCSGTreeOptimizer() = default;

//------------------------------------------------------------------------------
int vtkCSGTreeOptimizer::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkCSGTree* input = vtkCSGTree::GetData(inputVector[0]);
  vtkCSGTree* output = vtkCSGTree::GetData(outputVector);
  output->Initialize();
  if (!input || input->IsEmpty())
  {
    if (!vtkCSGTree::IsLaterPiece(outputVector->GetInformationObject(0)))
    {
      vtkErrorMacro("The input tree is empty.");
    }
    return 1; // an empty output; a 0 would only add the executive's report
  }

  csg::TreeOptimizerOptions options;
  options.PositiveForm = this->PositiveForm;
  options.SpatialOptimization = this->SpatialOptimization;
  options.HeightMinimization = this->HeightMinimization;
  options.SAHBins = this->SAHBins;
  options.MaxDuplicatedLeavesPerLeaf = this->MaxDuplicatedLeavesPerLeaf;
  csg::TreeOptimizerStatistics stats;
  output->SetScene(csg::OptimizeTree(input->GetScene(), options, &stats));
  // The optimizer keeps the primitives and their ids, so their facet controls still apply.
  output->SetOpenSCADFacets(input->GetOpenSCADFacets());

  using vtkCSGDataConversion::AddFieldArray;
  vtkFieldData* fd = output->GetFieldData();
  AddFieldArray<vtkTypeInt64Array>(fd, "NodesBefore", { stats.NodesBefore });
  AddFieldArray<vtkTypeInt64Array>(fd, "NodesAfter", { stats.NodesAfter });
  AddFieldArray<vtkTypeInt64Array>(fd, "HeightBefore", { stats.HeightBefore });
  AddFieldArray<vtkTypeInt64Array>(fd, "HeightAfter", { stats.HeightAfter });
  AddFieldArray<vtkDoubleArray>(fd, "SAHBefore", { stats.SAHBefore });
  AddFieldArray<vtkDoubleArray>(fd, "SAHAfter", { stats.SAHAfter });
  AddFieldArray<vtkTypeInt64Array>(fd, "DuplicatedLeaves", { stats.DuplicatedLeaves });
  AddFieldArray<vtkTypeInt64Array>(fd, "Rotations", { stats.Rotations });
  AddFieldArray<vtkTypeInt64Array>(fd, "Distributions", { stats.Distributions });
  AddFieldArray<vtkDoubleArray>(fd, "Seconds", { stats.Seconds });
  return 1;
}

//------------------------------------------------------------------------------
void vtkCSGTreeOptimizer::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "PositiveForm: " << this->PositiveForm << "\n";
  os << indent << "SpatialOptimization: " << this->SpatialOptimization << "\n";
  os << indent << "HeightMinimization: " << this->HeightMinimization << "\n";
  os << indent << "SAHBins: " << this->SAHBins << "\n";
  os << indent << "MaxDuplicatedLeavesPerLeaf: " << this->MaxDuplicatedLeavesPerLeaf << "\n";
}
