// SPDX-License-Identifier: BSD-3-Clause
// The bounding-box proxy: fragments start on the back faces of the tree's box, so every
// pixel whose ray meets the box must still be traced. Against the C++ reference on the
// same rays (PrimitiveId on >= 99.5% of the pixels, depth within 1e-4 relative): a room
// (a hollow box with furniture) seen from inside, with a far plane nearer than the walls
// behind the furniture (back faces beyond the far plane), through a mirroring actor
// matrix (which turns back faces into front faces), and from outside.
#include "vtkCSGRenderingTestUtilities.h"

#include <cstdio>

namespace
{
csg::Scene MakeRoom()
{
  csg::Scene s;
  const int32_t walls = s.AddOperation(csg::NodeType::Difference,
    s.AddLeaf(s.AddPrimitive(csg::MakeBox({ -3, -2, -3 }, { 3, 2, 3 }))),
    s.AddLeaf(s.AddPrimitive(csg::MakeBox({ -2.9, -1.9, -2.9 }, { 2.9, 1.9, 2.9 }))));
  const int32_t table = s.AddOperation(csg::NodeType::Union,
    s.AddLeaf(s.AddPrimitive(csg::MakeCylinder({ 0.5, -1.9, -1 }, { 0.5, -0.9, -1 }, 0.15))),
    s.AddLeaf(s.AddPrimitive(csg::MakeBox({ -0.3, -0.9, -1.8 }, { 1.3, -0.8, -0.2 }))));
  const int32_t ball = s.AddOperation(csg::NodeType::Difference,
    s.AddLeaf(s.AddPrimitive(csg::MakeSphere({ -1.2, 0.3, -1.5 }, 0.6))),
    s.AddLeaf(s.AddPrimitive(csg::MakeBox({ -2, 0.3, -2 }, { 0, 1, -1.2 }))));
  s.Root =
    s.AddOperation(csg::NodeType::Union, walls, s.AddOperation(csg::NodeType::Union, table, ball));
  return s;
}
}

int TestCSGMapperBoxProxy(int, char*[])
{
  using namespace vtkCSGRenderingTest;
  bool ok = true;
  vtkCSGRenderingTest::Window window;
  auto tree = MakeTree(MakeRoom());
  window.Mapper->SetInputData(tree);
  // Only the id buffer is compared: the window need not draw the tree (one program build
  // less on llvmpipe).
  window.Renderer->DrawOff();
  vtkNew<vtkCSGIdBuffer> ids;
  struct View
  {
    const char* Name;
    double Position[3], FocalPoint[3], Far, MirrorX;
  };
  const View views[] = {
    { "inside", { 0.2, 0.1, 1.5 }, { 0, -0.5, -1 }, 20, 1 },
    { "inside, far plane before the walls", { 0.2, 0.1, 1.5 }, { 0, -0.5, -1 }, 3.4, 1 },
    { "inside, mirrored", { 0.2, 0.1, 1.5 }, { 0, -0.5, -1 }, 20, -1 },
    { "outside", { 5, 4, 9 }, { 0, 0, 0 }, 30, 1 },
  };
  for (const View& view : views)
  {
    vtkCamera* camera = window.Renderer->GetActiveCamera();
    camera->SetPosition(view.Position);
    camera->SetFocalPoint(view.FocalPoint);
    camera->SetViewUp(0, 1, 0);
    camera->OrthogonalizeViewUp();
    camera->SetClippingRange(0.1, view.Far);
    window.Actor->SetScale(view.MirrorX, 1, 1);
    window.RenderWindow->Render();
    ok &= Check(ids->Capture(window.Renderer), "capture");
    const ReferenceImage ref = TraceReference(window.Renderer, window.Actor, tree->GetScene());
    const Agreement a = Compare(ids, ref);
    std::printf("%s: PrimitiveId equal on %.3f%% of the pixels (%ld hits), worst relative "
                "depth error %.2e\n",
      view.Name, 100 * a.Fraction, a.EqualHits, a.WorstDepth);
    ok &= Check(a.Fraction >= 0.995 && a.DepthFailures == 0,
      std::string(view.Name) + ": the proxy traces every pixel the reference hits");
    ok &= Check(a.EqualHits > 1000, std::string(view.Name) + ": the tree covers the image");
  }
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
