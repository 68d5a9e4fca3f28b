// SPDX-License-Identifier: BSD-3-Clause
// Hard shadows: a notched sphere, a post and a torus over a floor under a directional
// light. At each pixel the CPU decides, from the reference hit, whether the light is
// blocked: a csg::Traverse ray from the hit point, moved off the surface as the shader
// does, toward the light. Where that decision is the same at the pixel's four neighbours
// and the light is not grazing, the image with Shadows on must equal the image with the
// light at intensity 0 (ambient only) on blocked pixels and the image with Shadows off elsewhere.
#include "vtkCSGRenderingTestUtilities.h"

#include "vtkLight.h"
#include "vtkProperty.h"
#include "vtkUnsignedCharArray.h"

#include <cstdio>

namespace
{
csg::Scene MakeShadowScene()
{
  csg::Scene s;
  const int32_t floor = s.AddLeaf(s.AddPrimitive(csg::MakeBox({ -3, -1.1, -3 }, { 3, -1, 3 })));
  const int32_t notched = s.AddOperation(csg::NodeType::Difference,
    s.AddLeaf(s.AddPrimitive(csg::MakeSphere({ 0, 0, 0 }, 0.6))),
    s.AddLeaf(s.AddPrimitive(csg::MakeBox({ 0.2, 0.2, -1 }, { 1, 1, 1 }))));
  const int32_t post =
    s.AddLeaf(s.AddPrimitive(csg::MakeCylinder({ -1.3, -1, -0.8 }, { -1.3, 0.4, -0.8 }, 0.15)));
  const int32_t ring =
    s.AddLeaf(s.AddPrimitive(csg::MakeTorus({ 1.3, -0.4, 0.9 }, { 0.3, 1, 0 }, 0.4, 0.12)));
  s.Root =
    s.AddOperation(csg::NodeType::Union, s.AddOperation(csg::NodeType::Union, floor, notched),
      s.AddOperation(csg::NodeType::Union, post, ring));
  return s;
}

vtkSmartPointer<vtkUnsignedCharArray> Grab(vtkRenderWindow* window)
{
  window->Render();
  auto rgb = vtkSmartPointer<vtkUnsignedCharArray>::New();
  window->GetPixelData(
    0, 0, vtkCSGRenderingTest::Width - 1, vtkCSGRenderingTest::Height - 1, 0, rgb);
  return rgb;
}

bool SameColor(vtkUnsignedCharArray* a, vtkUnsignedCharArray* b, size_t p)
{
  for (int c = 0; c < 3; ++c)
  {
    if (std::abs(a->GetValue(3 * p + c) - b->GetValue(3 * p + c)) > 1)
    {
      return false;
    }
  }
  return true;
}
}

int TestCSGMapperShadows(int, char*[])
{
  using namespace vtkCSGRenderingTest;
  bool ok = true;
  vtkCSGRenderingTest::Window window;
  auto tree = MakeTree(MakeShadowScene());
  window.Mapper->SetInputData(tree);
  window.Actor->GetProperty()->SetAmbient(0.2);
  window.Actor->GetProperty()->SetDiffuse(0.8);
  window.Actor->GetProperty()->SetSpecular(0);
  vtkNew<vtkLight> light;
  light->SetLightTypeToSceneLight();
  light->SetPositional(false);
  light->SetPosition(-2, 5, 3);
  light->SetFocalPoint(0, 0, 0);
  window.Renderer->AddLight(light);
  vtkCamera* camera = window.Renderer->GetActiveCamera();
  camera->SetPosition(1.5, 3, 6);
  camera->SetFocalPoint(0, -0.5, 0);
  camera->SetViewUp(0, 1, 0);
  camera->OrthogonalizeViewUp();
  camera->SetClippingRange(0.5, 20);

  ok &= Check(!window.Mapper->GetShadows(), "shadows are off by default");
  const auto unshadowed = Grab(window.RenderWindow);
  window.Mapper->ShadowsOn();
  const auto shadowed = Grab(window.RenderWindow);
  light->SetIntensity(0); // switched off, the renderer would add a headlight
  const auto ambient = Grab(window.RenderWindow);

  // The CPU's decision per pixel: -1 miss or grazing light, 0 lit, 1 blocked.
  const csg::Scene& scene = tree->GetScene();
  const ReferenceImage ref = TraceReference(window.Renderer, window.Actor, scene);
  const csg::Vec3 toLight = csg::Normalized(csg::Vec3(-2, 5, 3));
  std::vector<int> blocked(ref.Hits.size(), -1);
  csg::TraversalStacks stacks;
  for (size_t p = 0; p < ref.Hits.size(); ++p)
  {
    const csg::Hit& hit = ref.Hits[p];
    const csg::Ray& ray = ref.ModelRays[p];
    if (hit.State == csg::HitState::Miss)
    {
      continue;
    }
    csg::Vec3 n = csg::Normalized(hit.Normal);
    if (csg::Dot(n, ray.Direction) > 0)
    {
      n = -n;
    }
    if (csg::Dot(n, toLight) < 0.05)
    {
      continue;
    }
    const csg::Vec3 point = ray.Origin + hit.T * ray.Direction;
    const csg::Ray shadowRay{ point + (1e-3 * hit.T * csg::Norm(ray.Direction)) * n, toLight };
    const csg::Hit blocker = csg::Traverse(scene, shadowRay, 0, stacks).Nearest;
    blocked[p] = blocker.State != csg::HitState::Miss && blocker.T < 0.5e30 ? 1 : 0;
  }

  long counts[2] = { 0, 0 }, wrong[2] = { 0, 0 };
  for (int j = 1; j + 1 < Height; ++j)
  {
    for (int i = 1; i + 1 < Width; ++i)
    {
      const size_t p = i + static_cast<size_t>(j) * Width;
      const int b = blocked[p];
      if (b < 0 || blocked[p - 1] != b || blocked[p + 1] != b || blocked[p - Width] != b ||
        blocked[p + Width] != b)
      {
        continue;
      }
      counts[b] += 1;
      wrong[b] += !SameColor(shadowed, b ? ambient : unshadowed, p);
    }
  }
  std::printf("shadows: %ld lit pixels (%ld wrong), %ld blocked (%ld wrong)\n", counts[0], wrong[0],
    counts[1], wrong[1]);
  ok &= Check(counts[0] > 1000 && counts[1] > 300, "lit and shadowed pixels are checked");
  ok &= Check(wrong[0] == 0 && wrong[1] == 0, "shadows where the CPU finds the light blocked");
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
