// SPDX-License-Identifier: BSD-3-Clause
// Satellites mode: the paper's Satellites scene (a planet and 1500 satellites of eight
// shared designs) as objects and instances under the mapper's top-level BVH, against the
// C++ reference on the flattened scene (one world-space tree, ObjectScene::Flatten) along
// the same rays: PrimitiveId (global ids) equal on >= 99.5% of the pixels and depth within
// 1e-4 relative wherever both hit the same primitive; then again after moving every
// satellite along its orbit (the BVH is rebuilt), which must change the image.
#include "vtkCSGRenderingTestUtilities.h"

#include "csgPaperScenes.h"

#include <algorithm>
#include <cstdio>

namespace
{
vtkSmartPointer<vtkMatrix4x4> InstanceMatrix(const csg::ObjectInstance& instance)
{
  auto matrix = vtkSmartPointer<vtkMatrix4x4>::New();
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 4; ++c)
    {
      matrix->SetElement(r, c, instance.Transform[4 * r + c]);
    }
  }
  return matrix;
}

/** Compares one frame with the reference; returns the GPU's primitive ids. */
std::vector<int> CompareFrame(vtkCSGRenderingTest::Window& window, vtkCSGIdBuffer* ids,
  const csg::SatelliteScene& scene, const char* label, bool& ok)
{
  using namespace vtkCSGRenderingTest;
  window.RenderWindow->Render();
  ok &= Check(ids->Capture(window.Renderer), "capture");
  const ReferenceImage ref = TraceReference(window.Renderer, window.Actor, scene.Flatten());
  const Agreement a = Compare(ids, ref);
  const long satellitePixels = std::count_if(a.PrimitiveId.begin(), a.PrimitiveId.end(),
    [](int id) { return id > 0; }); // the planet is primitive 0
  std::printf("%s: PrimitiveId equal on %.3f%% of the pixels, %ld satellite pixels, worst "
              "relative depth error %.2e\n",
    label, 100 * a.Fraction, satellitePixels, a.WorstDepth);
  ok &= Check(a.Fraction >= 0.995, std::string(label) + ": PrimitiveId as the reference's");
  ok &= Check(a.DepthFailures == 0, std::string(label) + ": depth within 1e-4 relative");
  ok &= Check(satellitePixels > 100, std::string(label) + ": satellites in view");
  return a.PrimitiveId;
}
}

int TestCSGMapperSatellites(int, char*[])
{
  using namespace vtkCSGRenderingTest;
  bool ok = true;
  csg::SatelliteScene scene = csg::MakeSatellites(1500, 2);
  vtkCSGRenderingTest::Window window;
  for (const csg::Scene& object : scene.Objects)
  {
    ok &= Check(window.Mapper->AddObject(MakeTree(object)) >= 0, "object added");
  }
  for (const csg::ObjectInstance& instance : scene.Instances)
  {
    ok &= Check(
      window.Mapper->AddInstance(instance.Object, InstanceMatrix(instance)) >= 0, "instance added");
  }
  // Only the id buffer is compared: the window need not draw the tree (one program build
  // less on llvmpipe).
  window.Renderer->DrawOff();
  vtkCamera* camera = window.Renderer->GetActiveCamera();
  camera->SetPosition(0.3, 1.2, 5.5);
  camera->SetFocalPoint(0, 0, 0);
  camera->SetViewUp(0, 1, 0);
  camera->OrthogonalizeViewUp();
  camera->SetClippingRange(0.5, 20);
  vtkNew<vtkCSGIdBuffer> ids;
  const std::vector<int> before = CompareFrame(window, ids, scene, "time 0", ok);

  scene.SetTime(0.5);
  for (size_t i = 0; i < scene.Instances.size(); ++i)
  {
    window.Mapper->SetInstanceMatrix(static_cast<int>(i), InstanceMatrix(scene.Instances[i]));
  }
  const std::vector<int> after = CompareFrame(window, ids, scene, "time 0.5", ok);
  long changed = 0;
  for (size_t p = 0; p < before.size(); ++p)
  {
    changed += before[p] != after[p];
  }
  ok &= Check(changed > 100, "the satellites moved (" + std::to_string(changed) + " pixels)");

  // A singular matrix is refused and leaves the instance as it was.
  vtkNew<vtkMatrix4x4> singular;
  singular->SetElement(0, 0, 0);
  vtkNew<vtkCSGTesting::ErrorObserver> errors;
  window.Mapper->AddObserver(vtkCommand::ErrorEvent, errors);
  ok &= Check(!window.Mapper->SetInstanceMatrix(1, singular) && errors->Mentions("invertible") &&
      window.Mapper->AddInstance(99, singular) == -1 &&
      window.Mapper->GetNumberOfInstances() == static_cast<int>(scene.Instances.size()),
    "bad instances are refused with an error");
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
