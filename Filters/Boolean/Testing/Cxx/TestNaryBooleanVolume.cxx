// SPDX-License-Identifier: BSD-3-Clause
// Axis-aligned boxes against their analytic volumes; every result must be a closed
// 2-manifold with shared points and complete cell and field data.
#include "vtkNaryBooleanPolyDataFilter.h"
#include "vtkNaryBooleanTestUtilities.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkStripper.h"

namespace
{
using namespace vtkNaryBooleanTest;

struct Box
{
  double Min[3], Max[3];
  double Volume() const
  {
    return (this->Max[0] - this->Min[0]) * (this->Max[1] - this->Min[1]) *
      (this->Max[2] - this->Min[2]);
  }
};

Box Intersect(const Box& a, const Box& b)
{
  Box c;
  for (int k = 0; k < 3; ++k)
  {
    c.Min[k] = std::max(a.Min[k], b.Min[k]);
    c.Max[k] = std::max(c.Min[k], std::min(a.Max[k], b.Max[k]));
  }
  return c;
}

struct VolumeCase
{
  std::string Expression;
  double Volume;
  bool Flipped;     // whether some output facets must be reversed (a subtraction)
  bool SingleShell; // a topological ball: Euler characteristic 2
};

bool CheckResult(vtkNaryBooleanPolyDataFilter* boolean, const VolumeCase& expected, int inputs)
{
  const std::string name =
    "'" + expected.Expression + "'" + (boolean->GetOutputTriangles() ? "" : " (polygons)");
  boolean->SetExpression(expected.Expression.c_str());
  vtkNew<ErrorObserver> observer;
  const unsigned long tag = boolean->AddObserver(vtkCommand::ErrorEvent, observer);
  boolean->Update();
  boolean->RemoveObserver(tag);
  vtkPolyData* output = boolean->GetOutput();

  bool ok = Check(observer->Errors.empty(),
    name + ": no error" + (observer->Errors.empty() ? "" : ", got: " + observer->Errors.front()));
  const vtkIdType cells = output->GetNumberOfPolys();
  ok &= Check(cells > 0 && cells == output->GetNumberOfCells(), name + ": polygons only");
  if (!ok)
  {
    return false; // nothing to measure
  }
  const double volume = Volume(output);
  ok &= Check(std::abs(volume - expected.Volume) <= 1e-9 * expected.Volume,
    name + ": volume " + std::to_string(volume) + ", expected " + std::to_string(expected.Volume));
  ok &= Check(CountOpenEdges(output) == 0, name + ": no boundary or non-manifold edge");
  ok &= Check(PointsAreUnique(output), name + ": points shared, none duplicated");
  if (expected.SingleShell)
  {
    ok &= Check(EulerCharacteristic(output) == 2, name + ": Euler characteristic 2");
  }

  vtkCellData* cellData = output->GetCellData();
  vtkDataArray* inputIndex = cellData->GetArray("InputIndex");
  vtkDataArray* inputCellId = cellData->GetArray("InputCellId");
  vtkDataArray* flipped = cellData->GetArray("Flipped");
  ok &= Check(inputIndex && inputCellId && flipped, name + ": InputIndex, InputCellId, Flipped");
  if (inputIndex && inputCellId && flipped)
  {
    double range[2];
    inputIndex->GetRange(range);
    ok &= Check(range[0] >= 0 && range[1] < inputs, name + ": InputIndex in range");
    inputCellId->GetRange(range);
    ok &= Check(range[0] >= 0 && range[1] < 12, name + ": InputCellId in range");
    flipped->GetRange(range);
    ok &= Check((range[1] > 0) == expected.Flipped, name + ": Flipped where subtracted");
  }
  for (const char* field : { "Errors", "TopologySeconds", "KdVerticesSeconds", "FacetsSeconds",
         "TotalSeconds", "KdNodes", "KdLeaves", "KdPrunedCells", "KdCopiedCells", "KdMaxDepth",
         "VerticesByOrder", "Looplets", "Threads" })
  {
    ok &= Check(output->GetFieldData()->GetArray(field) != nullptr, name + ": field " + field);
  }
  vtkDataArray* order = output->GetFieldData()->GetArray("VerticesByOrder");
  ok &= Check(order && order->GetNumberOfTuples() == 3, name + ": 3 vertex orders");
  vtkDataArray* errors = output->GetFieldData()->GetArray("Errors");
  ok &= Check(errors && errors->GetComponent(0, 0) == 0, name + ": no kernel inconsistency");
  return ok;
}

/** Whether every check passes. */
bool CheckAll()
{
  const Box a{ { 0, 0, 0 }, { 2, 2, 2 } };
  const Box b{ { 1, 1, 1 }, { 3, 3, 3 } };
  const Box c{ { 1.5, 0.5, -1 }, { 3.5, 2.5, 1.5 } };
  const double ab = Intersect(a, b).Volume(), ac = Intersect(a, c).Volume(),
               bc = Intersect(b, c).Volume(), abc = Intersect(Intersect(a, b), c).Volume();

  vtkNew<vtkNaryBooleanPolyDataFilter> boolean;
  for (const Box& box : { a, b })
  {
    boolean->AddInputData(
      MakeBox(box.Min[0], box.Max[0], box.Min[1], box.Max[1], box.Min[2], box.Max[2]));
  }
  const VolumeCase twoBoxes[] = {
    { "union", a.Volume() + b.Volume() - ab, false, true },
    { "0 & 1", ab, false, true },
    { "0 - 1", a.Volume() - ab, true, true },
    { "1 - 0", b.Volume() - ab, true, true },
    { "0", a.Volume(), false, true },
  };
  bool ok = true;
  for (bool triangles : { true, false })
  {
    boolean->SetOutputTriangles(triangles);
    for (const VolumeCase& expected : twoBoxes)
    {
      ok &= CheckResult(boolean, expected, 2);
    }
  }

  boolean->SetOutputTriangles(true);
  boolean->AddInputData(MakeBox(c.Min[0], c.Max[0], c.Min[1], c.Max[1], c.Min[2], c.Max[2]));
  const VolumeCase threeBoxes[] = {
    { "union", a.Volume() + b.Volume() + c.Volume() - ab - ac - bc + abc, false, true },
    { "intersection", abc, false, true },
    { "min2", ab + ac + bc - 2 * abc, false, false },
    { "(0 | 1) - 2", a.Volume() + b.Volume() - ab - ac - bc + abc, true, false },
  };
  for (const VolumeCase& expected : threeBoxes)
  {
    ok &= CheckResult(boolean, expected, 3);
  }

  // Triangle strips are taken as their triangles; InputCellId names the strip.
  vtkNew<vtkStripper> stripper;
  stripper->SetInputData(MakeBox(a.Min[0], a.Max[0], a.Min[1], a.Max[1], a.Min[2], a.Max[2]));
  stripper->Update();
  vtkPolyData* strips = stripper->GetOutput();
  ok &= Check(strips->GetNumberOfStrips() > 0, "vtkStripper makes strips");
  vtkNew<vtkNaryBooleanPolyDataFilter> fromStrips;
  fromStrips->AddInputData(strips);
  fromStrips->AddInputData(MakeBox(b.Min[0], b.Max[0], b.Min[1], b.Max[1], b.Min[2], b.Max[2]));
  ok &= CheckResult(fromStrips, { "0 - 1", a.Volume() - ab, true, true }, 2);
  vtkDataArray* cellIds = fromStrips->GetOutput()->GetCellData()->GetArray("InputCellId");
  vtkDataArray* inputIndex = fromStrips->GetOutput()->GetCellData()->GetArray("InputIndex");
  for (vtkIdType cell = 0; cellIds && inputIndex && cell < cellIds->GetNumberOfTuples(); ++cell)
  {
    if (inputIndex->GetComponent(cell, 0) == 0 &&
      cellIds->GetComponent(cell, 0) >= strips->GetNumberOfCells())
    {
      ok &= Check(false, "strip facets name their strip");
      break;
    }
  }

  // A pipeline: boxes touching along an edge unite into a surface that walks the edge twice
  // each way, which the next filter takes in.
  vtkNew<vtkNaryBooleanPolyDataFilter> touching;
  touching->AddInputData(MakeBox(0, 1, 0, 1, 0, 1));
  touching->AddInputData(MakeBox(1, 2, 1, 2, 0, 1));
  vtkNew<vtkNaryBooleanPolyDataFilter> chained;
  chained->AddInputConnection(touching->GetOutputPort());
  chained->AddInputData(MakeBox(0.5, 1.5, 0.5, 1.5, 0.25, 0.75));
  chained->SetExpression("0 - 1");
  chained->Update();
  vtkDataArray* errors = chained->GetOutput()->GetFieldData()->GetArray("Errors");
  const double volume = vtkCSGTesting::Volume(chained->GetOutput());
  ok &= Check(errors && errors->GetComponent(0, 0) == 0 && std::abs(volume - 1.75) <= 1e-9,
    "touching boxes, then a box across their edge subtracted: volume " + std::to_string(volume));
  return ok;
}
}

int TestNaryBooleanVolume(int, char*[])
{
  return CheckAll() ? EXIT_SUCCESS : EXIT_FAILURE;
}
