// SPDX-License-Identifier: BSD-3-Clause
// vtkCSGTree as a data object: counts, bounds, shallow and deep copies, memory size,
// Initialize, PrintSelf, and a pass through a pipeline (a trivial producer's output).
#include "vtkCSGTree.h"
#include "vtkCSGTreeOptimizer.h"
#include "vtkCSGTreeTestUtilities.h"

#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkMath.h"
#include "vtkNew.h"

#include <cmath>
#include <sstream>

int TestCSGTreeDataObject(int, char*[])
{
  using vtkCSGTreeTest::Check;
  bool ok = true;

  vtkNew<vtkCSGTree> empty;
  double b[6];
  empty->GetBounds(b);
  ok &= Check(empty->IsEmpty() && empty->GetNumberOfPrimitives() == 0 &&
      empty->GetNumberOfNodes() == 0 && empty->GetHeight() == -1 &&
      !vtkMath::AreBoundsInitialized(b),
    "an empty tree");

  vtkSmartPointer<vtkCSGTree> tree = vtkCSGTreeTest::MakeTree(vtkCSGTreeTest::SmallScene());
  vtkNew<vtkIntArray> marker;
  marker->SetName("Marker");
  marker->InsertNextValue(7);
  tree->GetFieldData()->AddArray(marker);
  ok &= Check(!tree->IsEmpty() && tree->GetNumberOfPrimitives() == 3 &&
      tree->GetNumberOfNodes() == 5 && tree->GetHeight() == 2,
    "counts and height of the small scene");
  // Union of the cube (the difference keeps its left bounds) and the torus.
  const double expected[6] = { -0.3, 1.3, -0.3, 1.3, 0, 2.2 };
  tree->GetBounds(b);
  for (int k = 0; k < 6; ++k)
  {
    ok &= Check(std::fabs(b[k] - expected[k]) < 1e-12,
      "bound " + std::to_string(k) + ": " + std::to_string(b[k]));
  }
  const double* same = tree->GetBounds();
  ok &= Check(std::equal(b, b + 6, same), "both GetBounds agree");

  vtkNew<vtkCSGTree> shallow;
  shallow->ShallowCopy(tree);
  ok &= Check(&shallow->GetScene() == &tree->GetScene(), "ShallowCopy shares the scene");
  ok &=
    Check(shallow->GetFieldData()->GetArray("Marker") != nullptr, "ShallowCopy keeps field data");

  vtkNew<vtkCSGTree> deep;
  deep->DeepCopy(tree);
  ok &= Check(&deep->GetScene() != &tree->GetScene() && deep->GetNumberOfNodes() == 5 &&
      deep->GetScene().Root == tree->GetScene().Root &&
      deep->GetScene().Bounds.size() == tree->GetScene().Bounds.size(),
    "DeepCopy copies the scene");
  vtkDataArray* copiedMarker = deep->GetFieldData()->GetArray("Marker");
  ok &= Check(copiedMarker && copiedMarker != marker.Get() && copiedMarker->GetComponent(0, 0) == 7,
    "DeepCopy copies field data");
  ok &= Check(
    tree->GetActualMemorySize() > 0 && deep->GetActualMemorySize() == tree->GetActualMemorySize(),
    "memory size");

  std::ostringstream printed;
  tree->Print(printed);
  ok &= Check(printed.str().find("NumberOfPrimitives: 3") != std::string::npos &&
      printed.str().find("Height: 2") != std::string::npos,
    "PrintSelf: " + printed.str());

  // Through a pipeline: the optimizer creates its vtkCSGTree output in RequestDataObject.
  vtkNew<vtkCSGTreeOptimizer> optimizer;
  optimizer->SetInputData(tree);
  optimizer->Update();
  vtkCSGTree* output = optimizer->GetOutput();
  ok &= Check(output != nullptr && output->GetNumberOfPrimitives() == 3 && !output->IsEmpty(),
    "a vtkCSGTree flows through the pipeline");

  shallow->Initialize();
  ok &= Check(shallow->IsEmpty() && shallow->GetNumberOfNodes() == 0 &&
      shallow->GetFieldData()->GetNumberOfArrays() == 0 && tree->GetNumberOfNodes() == 5,
    "Initialize empties the copy only");
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
