// SPDX-License-Identifier: BSD-3-Clause
#include "vtkCSGTreeOptimizer.h"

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

namespace
{
template <typename ArrayType, typename Value>
void AddFigure(vtkFieldData* fieldData, const char* name, Value value)
{
  vtkNew<ArrayType> array;
  array->SetName(name);
  array->InsertNextValue(value);
  fieldData->AddArray(array);
}
}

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

  vtkFieldData* fd = output->GetFieldData();
  AddFigure<vtkTypeInt64Array>(fd, "NodesBefore", stats.NodesBefore);
  AddFigure<vtkTypeInt64Array>(fd, "NodesAfter", stats.NodesAfter);
  AddFigure<vtkTypeInt64Array>(fd, "HeightBefore", stats.HeightBefore);
  AddFigure<vtkTypeInt64Array>(fd, "HeightAfter", stats.HeightAfter);
  AddFigure<vtkDoubleArray>(fd, "SAHBefore", stats.SAHBefore);
  AddFigure<vtkDoubleArray>(fd, "SAHAfter", stats.SAHAfter);
  AddFigure<vtkTypeInt64Array>(fd, "DuplicatedLeaves", stats.DuplicatedLeaves);
  AddFigure<vtkTypeInt64Array>(fd, "Rotations", stats.Rotations);
  AddFigure<vtkTypeInt64Array>(fd, "Distributions", stats.Distributions);
  AddFigure<vtkDoubleArray>(fd, "Seconds", stats.Seconds);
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
