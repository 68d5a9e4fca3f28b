// SPDX-License-Identifier: BSD-3-Clause
// vtkCSGTreeOptimizer in a pipeline: its figures in field data, the phase switches, and
// exactness seen through the renderer: random trees and a left-deep union chain render
// the same primitive ids away from silhouette edges before and after, the chain with
// fewer traversal steps.
#include "vtkCSGReferenceRenderer.h"
#include "vtkCSGTreeOptimizer.h"
#include "vtkCSGTreeTestUtilities.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"

#include "csgRandomScene.h"

#include <random>

namespace
{
using vtkCSGTreeTest::Check;

double Figure(vtkDataObject* data, const char* name)
{
  vtkDataArray* array = data->GetFieldData()->GetArray(name);
  return array ? array->GetComponent(0, 0) : -1;
}

/** Pixels whose id and 4-neighbours' ids agree in `reference` but differ in `image`. */
int InteriorMismatches(vtkImageData* reference, vtkImageData* image)
{
  int dims[3];
  reference->GetDimensions(dims);
  vtkDataArray* a = reference->GetPointData()->GetArray("PrimitiveId");
  vtkDataArray* b = image->GetPointData()->GetArray("PrimitiveId");
  int mismatches = 0;
  for (int j = 1; j + 1 < dims[1]; ++j)
  {
    for (int i = 1; i + 1 < dims[0]; ++i)
    {
      const int p = i + j * dims[0];
      const double id = a->GetComponent(p, 0);
      bool interior = true;
      for (const int q : { p - 1, p + 1, p - dims[0], p + dims[0] })
      {
        interior &= a->GetComponent(q, 0) == id;
      }
      mismatches += interior && b->GetComponent(p, 0) != id;
    }
  }
  return mismatches;
}
}

int TestCSGTreeOptimizer(int, char*[])
{
  bool ok = true;
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 12; ++trial)
  {
    const auto shape = static_cast<csgtest::TreeShape>(trial % 3);
    vtkSmartPointer<vtkCSGTree> tree =
      vtkCSGTreeTest::MakeTree(csgtest::RandomScene(rng, 40, shape, trial % 4 == 0 ? 0.1 : 0.0));
    vtkNew<vtkCSGTreeOptimizer> optimizer;
    optimizer->SetInputData(tree);
    vtkNew<vtkCSGReferenceRenderer> before, after;
    for (vtkCSGReferenceRenderer* renderer : { before.Get(), after.Get() })
    {
      renderer->SetWidth(64);
      renderer->SetHeight(48);
    }
    before->SetInputData(tree);
    after->SetInputConnection(optimizer->GetOutputPort());
    before->Update();
    after->Update();
    const int mismatches = InteriorMismatches(before->GetOutput(), after->GetOutput());
    ok &= Check(mismatches == 0,
      "random tree " + std::to_string(trial) + ": " + std::to_string(mismatches) +
        " pixels differ");
    vtkCSGTree* optimized = optimizer->GetOutput();
    ok &= Check(Figure(optimized, "NodesBefore") == tree->GetNumberOfNodes() &&
        Figure(optimized, "HeightBefore") == tree->GetHeight() &&
        Figure(optimized, "HeightAfter") == optimized->GetHeight() &&
        Figure(optimized, "NodesAfter") == optimized->GetNumberOfNodes() &&
        Figure(optimized, "SAHBefore") > 0 && Figure(optimized, "SAHAfter") > 0 &&
        Figure(optimized, "DuplicatedLeaves") >= 0 && Figure(optimized, "Seconds") >= 0 &&
        Figure(optimized, "Rotations") >= 0 && Figure(optimized, "Distributions") >= 0,
      "figures of random tree " + std::to_string(trial));
  }

  // A left-deep chain of 64 unions: height minimisation must bring it down.
  csg::Scene chain;
  int32_t root = -1;
  for (int k = 0; k < 64; ++k)
  {
    const double angle = 0.1 * k;
    const int32_t leaf = chain.AddLeaf(chain.AddPrimitive(
      csg::MakeSphere(csg::Vec3(std::cos(angle) * k / 16.0, std::sin(angle) * k / 16.0, 0), 0.3)));
    root = root < 0 ? leaf : chain.AddOperation(csg::NodeType::Union, root, leaf);
  }
  chain.Root = root;
  vtkSmartPointer<vtkCSGTree> tree = vtkCSGTreeTest::MakeTree(chain);
  vtkNew<vtkCSGTreeOptimizer> optimizer;
  optimizer->SetInputData(tree);
  vtkNew<vtkCSGReferenceRenderer> before, after;
  before->SetInputData(tree);
  after->SetInputConnection(optimizer->GetOutputPort());
  before->Update();
  after->Update();
  vtkCSGTree* optimized = optimizer->GetOutput();
  ok &= Check(Figure(optimized, "HeightBefore") == 63 && Figure(optimized, "HeightAfter") < 16,
    "the chain's height: " + std::to_string(Figure(optimized, "HeightAfter")));
  ok &= Check(
    InteriorMismatches(before->GetOutput(), after->GetOutput()) == 0, "the chain renders the same");
  const double stepsBefore = Figure(before->GetOutput(), "MeanStepsPerPixel");
  const double stepsAfter = Figure(after->GetOutput(), "MeanStepsPerPixel");
  std::cout << "chain: " << stepsBefore << " -> " << stepsAfter << " steps per pixel\n";
  ok &= Check(stepsAfter < stepsBefore, "fewer steps per pixel after the optimizer");

  // With every phase off the tree keeps its shape.
  optimizer->PositiveFormOff();
  optimizer->SpatialOptimizationOff();
  optimizer->HeightMinimizationOff();
  optimizer->Update();
  ok &= Check(
    optimizer->GetOutput()->GetHeight() == 63 && Figure(optimizer->GetOutput(), "Rotations") == 0,
    "all phases off");
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
