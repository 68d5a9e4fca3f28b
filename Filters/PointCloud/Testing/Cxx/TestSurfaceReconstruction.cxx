// SPDX-License-Identifier: BSD-3-Clause
// vtkCSGSurfaceReconstruction on points of a sphere, with and without their normals: a closed
// solid of the sphere's volume that the exact boolean takes (its pieces inside and outside a
// box add up to it), and the clouds it cannot make a solid of: one error, an empty output.
#include "vtkCSGMeshChecks.h"
#include "vtkCSGSurfaceReconstruction.h"
#include "vtkCSGTestChecks.h"

#include "vtkCallbackCommand.h"
#include "vtkCleanPolyData.h"
#include "vtkCubeSource.h"
#include "vtkFieldData.h"
#include "vtkNaryBooleanPolyDataFilter.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkSphereSource.h"

#include <cmath>
#include <limits>
#include <sstream>

namespace
{
using namespace vtkCSGTesting;

// A sphere's surface points with outward normals, 14k of them.
vtkSmartPointer<vtkPolyData> SpherePoints(double radius)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(radius);
  sphere->SetThetaResolution(120);
  sphere->SetPhiResolution(120);
  sphere->Update();
  return sphere->GetOutput();
}

double FieldValue(vtkPolyData* mesh, const char* name)
{
  vtkDataArray* array = mesh->GetFieldData()->GetArray(name);
  return array ? array->GetTuple1(0) : std::numeric_limits<double>::quiet_NaN();
}

bool CheckSolid(vtkPolyData* solid, double volume, bool estimated, const std::string& what)
{
  const double measured = Volume(solid);
  std::cout << what << ": " << solid->GetNumberOfCells() << " triangles, volume " << measured
            << " against " << volume << ", Poisson " << FieldValue(solid, "ReconstructionSeconds")
            << " s" << std::endl;
  bool ok = Check(solid->GetNumberOfCells() > 0, what + ": a surface");
  ok &= Check(CountOpenEdges(solid) == 0, what + ": closed");
  ok &= Check(std::abs(measured / volume - 1) < 0.03, what + ": volume within 3 %");
  ok &= Check(FieldValue(solid, "NormalsEstimated") == (estimated ? 1 : 0),
    what + ": NormalsEstimated says where the normals came from");
  return ok;
}

bool ExpectError(
  vtkCSGSurfaceReconstruction* filter, const std::string& mention, const std::string& what)
{
  vtkNew<ErrorObserver> errors;
  filter->AddObserver(vtkCommand::ErrorEvent, errors);
  filter->Update();
  const bool ok = Check(errors->Errors.size() == 1 && errors->Mentions(mention) &&
      filter->GetOutput()->GetNumberOfCells() == 0,
    what + ": one error mentioning '" + mention + "' and an empty output");
  for (const std::string& error : errors->Errors)
  {
    std::cout << what << ": " << error << std::endl;
  }
  return ok;
}
}

int TestSurfaceReconstruction(int, char*[])
{
  const double radius = 1.5, volume = 4.0 / 3.0 * std::acos(-1.0) * std::pow(radius, 3);
  bool ok = true;

  // Depth 7: the kernel's test checks the default 8 on 20k points.
  vtkNew<vtkCSGSurfaceReconstruction> given;
  given->SetDepth(7);
  given->SetInputData(SpherePoints(radius));
  given->Update();
  vtkPolyData* solid = given->GetOutput();
  ok &= CheckSolid(solid, volume, false, "given normals");

  vtkSmartPointer<vtkPolyData> bare = SpherePoints(radius);
  bare->GetPointData()->SetNormals(nullptr);
  vtkNew<vtkCSGSurfaceReconstruction> estimated;
  estimated->SetDepth(7);
  estimated->SetInputData(bare);
  estimated->Update();
  ok &= CheckSolid(estimated->GetOutput(), volume, true, "estimated normals");

  // The solid as a boolean input: its parts inside and outside a box make the whole.
  vtkNew<vtkCubeSource> cube;
  cube->SetBounds(0.3, 4, -4, 4, -0.2, 4);
  vtkNew<vtkCleanPolyData> box; // the cube's faces share their corners
  box->SetInputConnection(cube->GetOutputPort());
  double parts = 0;
  for (const char* expression : { "0 - 1", "0 & 1" })
  {
    vtkNew<vtkNaryBooleanPolyDataFilter> boolean;
    boolean->SetExpression(expression);
    boolean->AddInputConnection(given->GetOutputPort());
    boolean->AddInputConnection(box->GetOutputPort());
    vtkNew<ErrorObserver> errors;
    boolean->AddObserver(vtkCommand::ErrorEvent, errors);
    boolean->Update();
    vtkPolyData* part = boolean->GetOutput();
    ok &= Check(errors->Errors.empty() && part->GetNumberOfCells() > 0 && CountOpenEdges(part) == 0,
      std::string("solid ") + expression + " box: closed, no error");
    parts += Volume(part);
  }
  std::cout << "parts " << parts << " against the solid's " << Volume(solid) << std::endl;
  ok &= Check(std::abs(parts / Volume(solid) - 1) < 1e-9, "the parts add up to the solid");

  vtkNew<vtkCSGSurfaceReconstruction> empty;
  empty->SetInputData(vtkSmartPointer<vtkPolyData>::New());
  ok &= ExpectError(empty, "too few", "no points");

  // Non-finite points are left out; what is left is too few.
  vtkSmartPointer<vtkPolyData> spoilt = SpherePoints(radius);
  for (vtkIdType i = 10; i < spoilt->GetNumberOfPoints(); ++i)
  {
    spoilt->GetPoints()->SetPoint(i, std::numeric_limits<double>::quiet_NaN(), 0, 0);
  }
  vtkNew<vtkCSGSurfaceReconstruction> nonFinite;
  nonFinite->SetInputData(spoilt);
  ok &= ExpectError(nonFinite, "10 usable points", "non-finite points");

  // All the points on one line: no plane, so no normal.
  vtkNew<vtkPolyData> line;
  vtkNew<vtkPoints> onLine;
  for (int i = 0; i < 100; ++i)
  {
    onLine->InsertNextPoint(0.01 * i, 0, 0);
  }
  line->SetPoints(onLine);
  vtkNew<vtkCSGSurfaceReconstruction> collinear;
  collinear->SetInputData(line);
  ok &= ExpectError(collinear, "no normal", "collinear points");

  // An abort from a progress observer: an empty output and no error.
  vtkNew<vtkCSGSurfaceReconstruction> aborted;
  aborted->SetInputData(SpherePoints(radius));
  vtkNew<vtkCallbackCommand> abort;
  abort->SetCallback([](vtkObject* caller, unsigned long, void*, void*) {
    static_cast<vtkAlgorithm*>(caller)->SetAbortExecute(1);
  });
  aborted->AddObserver(vtkCommand::ProgressEvent, abort);
  vtkNew<ErrorObserver> abortErrors;
  aborted->AddObserver(vtkCommand::ErrorEvent, abortErrors);
  aborted->Update();
  ok &= Check(abortErrors->Errors.empty() && aborted->GetOutput()->GetNumberOfCells() == 0,
    "aborted: no error, an empty output");

  std::ostringstream printed;
  given->Print(printed);
  ok &= Check(printed.str().find("Depth: 7") != std::string::npos, "PrintSelf shows Depth");
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
