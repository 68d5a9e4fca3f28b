// SPDX-License-Identifier: BSD-3-Clause
// Every input the kernel must not see: a clear error event, an empty output, no crash.
#include "vtkNaryBooleanPolyDataFilter.h"
#include "vtkNaryBooleanTestUtilities.h"

#include "vtkCallbackCommand.h"

#include <functional>
#include <limits>

namespace
{
using namespace vtkNaryBooleanTest;

// The sphere with its cell `skip` left out and cell `reverse` turned over.
vtkSmartPointer<vtkPolyData> EditSphere(vtkIdType skip, vtkIdType reverse, vtkIdType twice)
{
  vtkSmartPointer<vtkPolyData> sphere = MakeSphere(0, 0, 0, 1);
  vtkNew<vtkCellArray> polys;
  vtkIdType npts;
  const vtkIdType* pts;
  auto cells = vtk::TakeSmartPointer(sphere->GetPolys()->NewIterator());
  for (cells->GoToFirstCell(); !cells->IsDoneWithTraversal(); cells->GoToNextCell())
  {
    cells->GetCurrentCell(npts, pts);
    const vtkIdType id = cells->GetCurrentCellId();
    if (id == skip)
    {
      continue;
    }
    std::vector<vtkIdType> ids(pts, pts + npts);
    if (id == reverse)
    {
      std::reverse(ids.begin(), ids.end());
    }
    polys->InsertNextCell(npts, ids.data());
    if (id == twice)
    {
      polys->InsertNextCell(npts, ids.data());
    }
  }
  auto edited = vtkSmartPointer<vtkPolyData>::New();
  edited->SetPoints(sphere->GetPoints());
  edited->SetPolys(polys);
  return edited;
}

// An abort requested mid-way (at the first progress report past 0) stops the boolean: an
// empty output, no error event, and no report of completion.
bool TestAbort()
{
  vtkNew<vtkNaryBooleanPolyDataFilter> boolean;
  for (int i = 0; i < 12; ++i)
  {
    vtkNew<vtkSphereSource> sphere;
    sphere->SetCenter(0.3 * i, 0.1 * i, 0);
    sphere->SetThetaResolution(160);
    sphere->SetPhiResolution(120);
    sphere->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
    sphere->Update();
    boolean->AddInputData(sphere->GetOutput());
  }
  struct Reports
  {
    std::vector<double> Fractions;
    bool Aborted = false;
  } reports;
  vtkNew<vtkCallbackCommand> stop;
  stop->SetClientData(&reports);
  stop->SetCallback([](vtkObject* caller, unsigned long, void* clientData, void* callData) {
    auto* r = static_cast<Reports*>(clientData);
    r->Fractions.push_back(*static_cast<double*>(callData));
    if (r->Fractions.back() > 0 && !r->Aborted)
    {
      r->Aborted = true;
      static_cast<vtkAlgorithm*>(caller)->AbortExecuteOn();
    }
  });
  vtkNew<ErrorObserver> errors;
  boolean->AddObserver(vtkCommand::ProgressEvent, stop);
  boolean->AddObserver(vtkCommand::ErrorEvent, errors);
  boolean->Update();
  return Check(reports.Aborted, "abort: a progress report past 0 came") &&
    Check(boolean->GetOutput()->GetNumberOfCells() == 0 && errors->Errors.empty(),
      "abort: an empty output and no error") &&
    Check(reports.Fractions.back() < 1, "abort: no report of completion");
}

struct BadCase
{
  const char* Name;
  const char* Expression;
  std::function<std::vector<vtkSmartPointer<vtkPolyData>>()> Inputs;
  const char* Message; // a part of the expected error message
};
}

int TestNaryBooleanBadInputs(int, char*[])
{
  auto sphere = [] { return MakeSphere(0, 0, 0, 1); };
  const BadCase cases[] = {
    { "no input", "union", [] { return std::vector<vtkSmartPointer<vtkPolyData>>(); }, "No input" },
    { "empty input", "union",
      [&] {
        return std::vector<vtkSmartPointer<vtkPolyData>>{ sphere(),
          vtkSmartPointer<vtkPolyData>::New() };
      },
      "Input 1 is empty" },
    { "open mesh", "union",
      [] { return std::vector<vtkSmartPointer<vtkPolyData>>{ EditSphere(5, -1, -1) }; },
      "input 0 is not closed" },
    { "inconsistent orientation", "union",
      [] { return std::vector<vtkSmartPointer<vtkPolyData>>{ EditSphere(-1, 7, -1) }; },
      "input 0 is not consistently oriented" },
    { "non-manifold", "union",
      [] { return std::vector<vtkSmartPointer<vtkPolyData>>{ EditSphere(-1, -1, 3) }; },
      "input 0 is not manifold" },
    { "NaN point", "union",
      [&] {
        vtkSmartPointer<vtkPolyData> bad = sphere();
        bad->GetPoints()->SetPoint(3, std::numeric_limits<double>::quiet_NaN(), 0, 0);
        return std::vector<vtkSmartPointer<vtkPolyData>>{ sphere(), bad };
      },
      "Input 1 is invalid: point 3 has a non-finite coordinate" },
    { "infinite point", "union",
      [&] {
        vtkSmartPointer<vtkPolyData> bad = sphere();
        bad->GetPoints()->SetPoint(0, 0, std::numeric_limits<double>::infinity(), 0);
        return std::vector<vtkSmartPointer<vtkPolyData>>{ bad };
      },
      "non-finite" },
    { "line cells", "union",
      [&] {
        vtkSmartPointer<vtkPolyData> bad = sphere();
        vtkNew<vtkCellArray> lines;
        const vtkIdType line[2] = { 0, 1 };
        lines->InsertNextCell(2, line);
        bad->SetLines(lines);
        return std::vector<vtkSmartPointer<vtkPolyData>>{ bad };
      },
      "Input 0 has 0 vertex and 1 line cells" },
    { "expression naming a missing input", "0 | 2",
      [&] {
        return std::vector<vtkSmartPointer<vtkPolyData>>{ sphere(), sphere() };
      },
      "over 2 inputs" },
    { "syntax error", "0 | (1",
      [&] {
        return std::vector<vtkSmartPointer<vtkPolyData>>{ sphere(), sphere() };
      },
      "column" },
  };

  bool ok = true;
  for (const BadCase& bad : cases)
  {
    vtkNew<vtkNaryBooleanPolyDataFilter> boolean;
    vtkNew<ErrorObserver> observer;
    boolean->AddObserver(vtkCommand::ErrorEvent, observer);
    boolean->SetExpression(bad.Expression);
    for (const auto& input : bad.Inputs())
    {
      boolean->AddInputData(input);
    }
    boolean->Update();
    vtkPolyData* output = boolean->GetOutput();
    const std::string name = bad.Name;
    ok &= Check(!observer->Errors.empty(), name + ": an error event");
    ok &= Check(observer->Mentions(bad.Message),
      name + ": the error mentions '" + bad.Message + "'" +
        (observer->Errors.empty() ? "" : ", got: " + observer->Errors.front()));
    ok &= Check(output->GetNumberOfPoints() == 0 && output->GetNumberOfCells() == 0,
      name + ": an empty output");
  }
  ok &= TestAbort();
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
