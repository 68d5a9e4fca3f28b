// SPDX-License-Identifier: BSD-3-Clause
// vtkCSGPointClassifier: a float cloud with colours and NaN points against a tree (inside
// exactly where Scene::Contains says, every colour following its point, inside and outside
// complementary, the Inside array) and against a closed mesh (the points
// vtkSelectEnclosedPoints finds, away from the surface); an open mesh and an empty tree
// refused with an empty output; abort.
#include "vtkCSGPointClassifier.h"
#include "vtkCSGTreeTestUtilities.h"

#include "vtkCallbackCommand.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSelectEnclosedPoints.h"
#include "vtkSphereSource.h"
#include "vtkUnsignedCharArray.h"

#include "csgTestRandom.h"

#include <cmath>
#include <limits>
#include <random>

namespace
{
using vtkCSGTreeTest::Check;

/** Random float points in [-1, 3]^3 with an RGB colour each encoding the point's index;
 * every 50th point NaN. */
vtkSmartPointer<vtkPolyData> Cloud(vtkIdType count)
{
  std::mt19937_64 rng(7);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToFloat();
  vtkNew<vtkUnsignedCharArray> rgb;
  rgb->SetName("rgb");
  rgb->SetNumberOfComponents(3);
  for (vtkIdType i = 0; i < count; ++i)
  {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const bool skip = i % 50 == 0;
    points->InsertNextPoint(skip ? nan : csgtest::Uniform(rng, -1, 3), csgtest::Uniform(rng, -1, 3),
      csgtest::Uniform(rng, -1, 3));
    const unsigned char c[3] = { static_cast<unsigned char>(i & 255),
      static_cast<unsigned char>((i >> 8) & 255), static_cast<unsigned char>((i >> 16) & 255) };
    rgb->InsertNextTypedTuple(c);
  }
  auto cloud = vtkSmartPointer<vtkPolyData>::New();
  cloud->SetPoints(points);
  cloud->GetPointData()->AddArray(rgb);
  return cloud;
}

vtkIdType IndexOf(vtkDataArray* rgb, vtkIdType k)
{
  return static_cast<vtkIdType>(rgb->GetComponent(k, 0)) +
    (static_cast<vtkIdType>(rgb->GetComponent(k, 1)) << 8) +
    (static_cast<vtkIdType>(rgb->GetComponent(k, 2)) << 16);
}

double Figure(vtkPolyData* data, const char* name)
{
  vtkDataArray* array = data->GetFieldData()->GetArray(name);
  return array ? array->GetComponent(0, 0) : -1.0;
}

vtkSmartPointer<vtkPolyData> Classify(
  vtkPolyData* cloud, vtkDataObject* solid, bool outside, bool extract = true)
{
  vtkNew<vtkCSGPointClassifier> classifier;
  classifier->SetInputData(cloud);
  classifier->SetSolidData(solid);
  classifier->SetInsideOut(outside);
  classifier->SetExtractPoints(extract);
  classifier->Update();
  return classifier->GetOutput();
}

bool TestTree()
{
  vtkSmartPointer<vtkCSGTree> tree = vtkCSGTreeTest::MakeTree(vtkCSGTreeTest::SmallScene());
  const csg::Scene& scene = tree->GetScene();
  vtkSmartPointer<vtkPolyData> cloud = Cloud(60000);
  vtkSmartPointer<vtkPolyData> inside = Classify(cloud, tree, false);
  vtkSmartPointer<vtkPolyData> outside = Classify(cloud, tree, true);
  vtkSmartPointer<vtkPolyData> all = Classify(cloud, tree, false, false);

  vtkIdType expectedInside = 0, skipped = 0;
  std::vector<char> in(static_cast<size_t>(cloud->GetNumberOfPoints()), 0);
  for (vtkIdType i = 0; i < cloud->GetNumberOfPoints(); ++i)
  {
    double p[3];
    cloud->GetPoint(i, p);
    if (std::isnan(p[0]))
    {
      ++skipped;
      continue;
    }
    in[i] = scene.Contains(scene.Root, csg::Vec3(p));
    expectedInside += in[i];
  }
  bool ok = Check(inside->GetNumberOfPoints() == expectedInside && expectedInside > 0,
    "tree: " + std::to_string(inside->GetNumberOfPoints()) + " points inside, expected " +
      std::to_string(expectedInside));
  ok &= Check(outside->GetNumberOfPoints() + inside->GetNumberOfPoints() + skipped ==
      cloud->GetNumberOfPoints(),
    "tree: inside, outside and skipped points make the cloud");
  ok &= Check(Figure(inside, "PointsInside") == expectedInside &&
      Figure(inside, "PointsSkipped") == skipped &&
      Figure(outside, "PointsOutside") == outside->GetNumberOfPoints(),
    "tree: the counts in field data");
  ok &= Check(inside->GetPoints()->GetDataType() == VTK_FLOAT &&
      inside->GetNumberOfVerts() == inside->GetNumberOfPoints(),
    "tree: float points kept, one vertex each");
  // Each kept point carries its own colour, in input order.
  vtkDataArray* rgb = inside->GetPointData()->GetArray("rgb");
  bool follows = rgb && rgb->GetNumberOfTuples() == inside->GetNumberOfPoints();
  vtkIdType previous = -1;
  for (vtkIdType k = 0; follows && k < inside->GetNumberOfPoints(); ++k)
  {
    const vtkIdType i = IndexOf(rgb, k);
    double p[3], q[3];
    cloud->GetPoint(i, p);
    inside->GetPoint(k, q);
    follows = i > previous && in[i] && p[0] == q[0] && p[1] == q[1] && p[2] == q[2];
    previous = i;
  }
  ok &= Check(follows, "tree: every kept point has its own colour, in input order");
  vtkDataArray* flags = all->GetPointData()->GetArray("Inside");
  bool same = flags && all->GetNumberOfPoints() == cloud->GetNumberOfPoints() &&
    all->GetPointData()->GetArray("rgb");
  for (vtkIdType i = 0; same && i < cloud->GetNumberOfPoints(); ++i)
  {
    same = (flags->GetComponent(i, 0) == 1) == (in[i] == 1);
  }
  ok &= Check(same, "tree: all points with an Inside array");
  return ok;
}

bool TestMesh()
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetCenter(1, 1, 1);
  sphere->SetRadius(1.5);
  sphere->SetThetaResolution(24);
  sphere->SetPhiResolution(16);
  sphere->Update();
  vtkSmartPointer<vtkPolyData> cloud = Cloud(20000);
  vtkSmartPointer<vtkPolyData> inside = Classify(cloud, sphere->GetOutput(), false);

  // The reference: vtkSelectEnclosedPoints, on the finite points.
  vtkNew<vtkPoints> finite;
  for (vtkIdType i = 0; i < cloud->GetNumberOfPoints(); ++i)
  {
    double p[3];
    cloud->GetPoint(i, p);
    if (!std::isnan(p[0]))
    {
      finite->InsertNextPoint(p);
    }
  }
  vtkNew<vtkPolyData> finiteCloud;
  finiteCloud->SetPoints(finite);
  vtkNew<vtkSelectEnclosedPoints> reference;
  reference->SetInputData(finiteCloud);
  reference->SetSurfaceData(sphere->GetOutput());
  reference->Update();
  vtkIdType expected = 0;
  for (vtkIdType i = 0; i < finite->GetNumberOfPoints(); ++i)
  {
    expected += reference->IsInside(i);
  }
  return Check(inside->GetNumberOfPoints() == expected && expected > 0,
    "mesh: " + std::to_string(inside->GetNumberOfPoints()) +
      " points inside, vtkSelectEnclosedPoints finds " + std::to_string(expected));
}

bool TestRefusalsAndAbort()
{
  vtkSmartPointer<vtkPolyData> cloud = Cloud(1000);
  vtkNew<vtkPlaneSource> plane;
  plane->Update();
  vtkNew<vtkCSGTree> empty;
  bool ok = true;
  for (vtkDataObject* solid :
    { static_cast<vtkDataObject*>(plane->GetOutput()), static_cast<vtkDataObject*>(empty.Get()) })
  {
    vtkNew<vtkCSGPointClassifier> classifier;
    vtkNew<vtkCSGTreeTest::ErrorObserver> errors;
    classifier->AddObserver(vtkCommand::ErrorEvent, errors);
    classifier->SetInputData(cloud);
    classifier->SetSolidData(solid);
    classifier->Update();
    ok &= Check(errors->Mentions("solid") && classifier->GetOutput()->GetNumberOfPoints() == 0,
      std::string(solid->GetClassName()) + " refused: an error and an empty output");
  }
  vtkNew<vtkCSGPointClassifier> aborted;
  vtkNew<vtkCSGTreeTest::ErrorObserver> errors;
  aborted->AddObserver(vtkCommand::ErrorEvent, errors);
  vtkNew<vtkCallbackCommand> stop;
  stop->SetCallback([](vtkObject* caller, unsigned long, void*, void*) {
    static_cast<vtkAlgorithm*>(caller)->AbortExecuteOn();
  });
  aborted->AddObserver(vtkCommand::ProgressEvent, stop);
  aborted->SetInputData(cloud);
  aborted->SetSolidData(vtkCSGTreeTest::MakeTree(vtkCSGTreeTest::SmallScene()));
  aborted->Update();
  ok &= Check(aborted->GetOutput()->GetNumberOfPoints() == 0 && errors->Errors.empty(),
    "abort: empty output, no error");
  return ok;
}
}

int TestCSGPointClassifier(int, char*[])
{
  bool ok = TestTree();
  ok &= TestMesh();
  ok &= TestRefusalsAndAbort();
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
