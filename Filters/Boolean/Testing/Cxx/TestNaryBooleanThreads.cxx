// SPDX-License-Identifier: BSD-3-Clause
// The output, as a set of triangles, does not depend on the number of threads,
// and running again gives the same result.
#include "vtkNaryBooleanPolyDataFilter.h"
#include "vtkNaryBooleanTestUtilities.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"

namespace
{
using namespace vtkNaryBooleanTest;

using Triangle = std::array<double, 9>;

// Each triangle by its coordinates, started at its smallest corner so that
// orientation is kept, then all of them sorted: independent of point and cell order.
std::vector<Triangle> TriangleSet(vtkPolyData* mesh)
{
  std::vector<Triangle> triangles;
  vtkIdType npts;
  const vtkIdType* pts;
  auto cells = vtk::TakeSmartPointer(mesh->GetPolys()->NewIterator());
  for (cells->GoToFirstCell(); !cells->IsDoneWithTraversal(); cells->GoToNextCell())
  {
    cells->GetCurrentCell(npts, pts);
    std::array<std::array<double, 3>, 3> corners;
    for (int k = 0; k < 3; ++k)
    {
      mesh->GetPoint(pts[k], corners[k].data());
    }
    std::rotate(corners.begin(), std::min_element(corners.begin(), corners.end()), corners.end());
    Triangle t;
    for (int k = 0; k < 9; ++k)
    {
      t[k] = corners[k / 3][k % 3];
    }
    triangles.push_back(t);
  }
  std::sort(triangles.begin(), triangles.end());
  return triangles;
}

std::vector<Triangle> Run(vtkNaryBooleanPolyDataFilter* boolean, int threads, bool& ok)
{
  boolean->SetNumberOfThreads(threads);
  vtkNew<ErrorObserver> observer;
  const unsigned long tag = boolean->AddObserver(vtkCommand::ErrorEvent, observer);
  boolean->Update();
  boolean->RemoveObserver(tag);
  ok &= Check(observer->Errors.empty(),
    "no error" + (observer->Errors.empty() ? "" : ", got: " + observer->Errors.front()));
  vtkPolyData* output = boolean->GetOutput();
  vtkDataArray* used = output->GetFieldData()->GetArray("Threads");
  ok &= Check(output->GetNumberOfPolys() > 0, "a non-empty result");
  ok &= Check(
    used && used->GetComponent(0, 0) == threads, "Threads reports " + std::to_string(threads));
  return TriangleSet(output);
}
}

int TestNaryBooleanThreads(int, char*[])
{
  vtkNew<vtkNaryBooleanPolyDataFilter> boolean;
  boolean->AddInputData(MakeSphere(0, 0, 0, 1));
  boolean->AddInputData(MakeSphere(0.6, 0.1, 0, 0.8));
  boolean->AddInputData(MakeSphere(-0.3, 0.5, 0.2, 0.7));

  bool ok = true;
  for (const char* expression : { "union", "0 - 1 - 2", "min2" })
  {
    boolean->SetExpression(expression);
    const std::vector<Triangle> one = Run(boolean, 1, ok);
    for (int threads : { 2, 4 })
    {
      ok &= Check(Run(boolean, threads, ok) == one,
        std::string(expression) + ": the same triangles with " + std::to_string(threads) +
          " threads as with 1");
    }
    boolean->Modified();
    ok &= Check(Run(boolean, 1, ok) == one, std::string(expression) + ": deterministic");
  }
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
