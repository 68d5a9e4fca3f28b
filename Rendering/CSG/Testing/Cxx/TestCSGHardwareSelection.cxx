// SPDX-License-Identifier: BSD-3-Clause
// vtkHardwareSelector over a vtkCSGActor beside a polygonal sphere, with the renderer's
// default passes and with vtkCSGRenderPass installed: at every pixel whose 3 x 3
// neighbourhood the CPU reference tracer (vtkCSGReferenceRenderer) gives one primitive,
// the selection must name the CSG actor and that primitive as the cell id (and the process,
// when there is a process pass); well inside the
// sphere's image it must name the polygonal actor and one of its cells; where both miss,
// nothing. With the pass installed the window must also show both actors.
#include "vtkCSGActor.h"
#include "vtkCSGReferenceRenderer.h"
#include "vtkCSGRenderPass.h"
#include "vtkCSGRenderingTestUtilities.h"

#include "vtkHardwareSelector.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkPointData.h"
#include "vtkPolyDataMapper.h"
#include "vtkSphereSource.h"
#include "vtkUnsignedCharArray.h"

#include <cstdio>

namespace
{
using vtkCSGRenderingTest::Height;
using vtkCSGRenderingTest::Width;

/** What a pixel must select; pixels near an edge of either image are not checked. */
enum class Expect
{
  Nothing,
  Sphere,
  Primitive,
  Unchecked
};

struct Scene
{
  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkCSGActor> CSG;
  vtkNew<vtkSphereSource> SphereSource;
  vtkNew<vtkActor> Sphere;
  std::vector<int> Reference; // primitive id per pixel, -1 on a miss
  std::vector<Expect> Expected;
};

/** A drilled box-and-sphere blob with a torus, left of the origin. */
vtkSmartPointer<vtkCSGTree> MakeBlob()
{
  csg::Scene s;
  const int32_t blob = s.AddOperation(csg::NodeType::Union,
    s.AddLeaf(s.AddPrimitive(csg::MakeBox({ -1.9, -0.5, -0.5 }, { -0.9, 0.5, 0.5 }))),
    s.AddLeaf(s.AddPrimitive(csg::MakeSphere({ -1.0, 0.1, 0 }, 0.6))));
  const int32_t drilled = s.AddOperation(csg::NodeType::Difference, blob,
    s.AddLeaf(s.AddPrimitive(csg::MakeCylinder({ -1.4, 0, -2 }, { -1.4, 0, 2 }, 0.2))));
  s.Root = s.AddOperation(csg::NodeType::Union, drilled,
    s.AddLeaf(s.AddPrimitive(csg::MakeTorus({ -0.9, -0.8, 0 }, { 0, 1, 1 }, 0.5, 0.15))));
  return vtkCSGRenderingTest::MakeTree(s);
}

void Build(Scene& scene)
{
  scene.Window->SetSize(Width, Height);
  scene.Window->SetMultiSamples(0);
  scene.Window->AddRenderer(scene.Renderer);
  scene.Renderer->SetBackground(0.2, 0.4, 0.6);
  scene.CSG->SetTree(MakeBlob());
  scene.SphereSource->SetCenter(1.2, 0, 0);
  scene.SphereSource->SetRadius(0.6);
  scene.SphereSource->SetThetaResolution(24);
  scene.SphereSource->SetPhiResolution(24);
  vtkNew<vtkPolyDataMapper> sphereMapper;
  sphereMapper->SetInputConnection(scene.SphereSource->GetOutputPort());
  scene.Sphere->SetMapper(sphereMapper);
  scene.Renderer->AddActor(scene.CSG);
  scene.Renderer->AddActor(scene.Sphere);
  vtkCamera* camera = scene.Renderer->GetActiveCamera();
  camera->SetPosition(0.2, 0.3, 6);
  camera->SetFocalPoint(0, 0, 0);
  camera->SetViewUp(0, 1, 0);
  camera->SetClippingRange(0.5, 20);
  scene.Window->Render();

  vtkNew<vtkCSGReferenceRenderer> reference;
  reference->SetInputData(scene.CSG->GetTree());
  reference->SetWidth(Width);
  reference->SetHeight(Height);
  reference->ResetCameraOff();
  reference->SetPosition(camera->GetPosition());
  reference->SetFocalPoint(camera->GetFocalPoint());
  reference->SetViewUp(camera->GetViewUp());
  reference->SetViewAngle(camera->GetViewAngle());
  reference->Update();
  auto* ids =
    vtkIntArray::SafeDownCast(reference->GetOutput()->GetPointData()->GetArray("PrimitiveId"));
  scene.Reference.assign(ids->GetPointer(0), ids->GetPointer(0) + Width * Height);

  // The sphere's image: its centre and (about) its radius in pixels.
  const auto toDisplay = [&](double x, double y, double z, double display[3]) {
    scene.Renderer->SetWorldPoint(x, y, z, 1);
    scene.Renderer->WorldToDisplay();
    scene.Renderer->GetDisplayPoint(display);
  };
  double centre[3], top[3];
  toDisplay(1.2, 0, 0, centre);
  toDisplay(1.2, 0.6, 0, top);
  const double radius = std::hypot(top[0] - centre[0], top[1] - centre[1]);
  scene.Expected.assign(Width * Height, Expect::Unchecked);
  for (int j = 1; j + 1 < Height; ++j)
  {
    for (int i = 1; i + 1 < Width; ++i)
    {
      const int id = scene.Reference[i + j * Width];
      bool uniform = true;
      for (int dj = -1; dj <= 1; ++dj)
      {
        for (int di = -1; di <= 1; ++di)
        {
          uniform &= scene.Reference[i + di + (j + dj) * Width] == id;
        }
      }
      const double r = std::hypot(i + 0.5 - centre[0], j + 0.5 - centre[1]);
      Expect& e = scene.Expected[i + j * Width];
      if (uniform && id >= 0 && r > 1.3 * radius)
      {
        e = Expect::Primitive;
      }
      else if (uniform && id < 0 && r < 0.8 * radius)
      {
        e = Expect::Sphere;
      }
      else if (uniform && id < 0 && r > 1.3 * radius)
      {
        e = Expect::Nothing;
      }
    }
  }
}

/**
 * Selects the whole window and checks every pixel with an expectation; a process id of -1
 * leaves the process pass out.
 */
bool CheckSelection(Scene& scene, const char* label, int processId)
{
  vtkNew<vtkHardwareSelector> selector;
  selector->SetRenderer(scene.Renderer);
  selector->SetArea(0, 0, Width - 1, Height - 1);
  selector->SetFieldAssociation(vtkDataObject::FIELD_ASSOCIATION_CELLS);
  selector->SetProcessID(processId);
  if (!vtkCSGRenderingTest::Check(selector->CaptureBuffers(), "capture"))
  {
    return false;
  }
  const vtkIdType sphereCells = scene.SphereSource->GetOutput()->GetNumberOfCells();
  long counts[3] = { 0, 0, 0 }, wrong[3] = { 0, 0, 0 };
  for (int j = 0; j < Height; ++j)
  {
    for (int i = 0; i < Width; ++i)
    {
      const Expect e = scene.Expected[i + j * Width];
      if (e == Expect::Unchecked)
      {
        continue;
      }
      const unsigned int in[2] = { static_cast<unsigned int>(i), static_cast<unsigned int>(j) };
      unsigned int out[2];
      const vtkHardwareSelector::PixelInformation info = selector->GetPixelInformation(in, 0, out);
      bool right = false;
      switch (e)
      {
        case Expect::Nothing:
          right = !info.Valid;
          break;
        case Expect::Sphere:
          right = info.Valid && info.Prop == scene.Sphere.GetPointer() && info.AttributeID >= 0 &&
            info.AttributeID < sphereCells && info.ProcessID == processId;
          break;
        default:
          right = info.Valid && info.Prop == scene.CSG.GetPointer() &&
            info.AttributeID == scene.Reference[i + j * Width] && info.ProcessID == processId;
      }
      counts[static_cast<int>(e)] += 1;
      wrong[static_cast<int>(e)] += !right;
    }
  }
  std::printf("%s: %ld primitive pixels (%ld wrong), %ld sphere (%ld wrong), %ld empty (%ld "
              "wrong)\n",
    label, counts[2], wrong[2], counts[1], wrong[1], counts[0], wrong[0]);
  const bool covered =
    vtkCSGRenderingTest::Check(counts[0] > 1000 && counts[1] > 300 && counts[2] > 1000,
      std::string(label) + ": all three kinds of pixel are checked");
  const bool agrees = vtkCSGRenderingTest::Check(wrong[0] + wrong[1] + wrong[2] == 0,
    std::string(label) + ": selection agrees with the reference everywhere");
  return covered && agrees;
}
}

int TestCSGHardwareSelection(int, char*[])
{
  bool ok = true;
  Scene scene;
  Build(scene);
  ok &= CheckSelection(scene, "default passes", -1);

  vtkNew<vtkCSGRenderPass> pass;
  scene.Renderer->SetPass(pass);
  ok &= CheckSelection(scene, "vtkCSGRenderPass, process 3", 3);

  // The pass chain renders both actors: the background shows exactly where nothing is.
  scene.Window->Render();
  vtkNew<vtkUnsignedCharArray> rgb;
  scene.Window->GetPixelData(0, 0, Width - 1, Height - 1, 0, rgb);
  unsigned char background[3];
  for (int c = 0; c < 3; ++c)
  {
    background[c] = static_cast<unsigned char>(255 * scene.Renderer->GetBackground()[c] + 0.5);
  }
  long covered[3] = { 0, 0, 0 }, total[3] = { 0, 0, 0 };
  for (int p = 0; p < Width * Height; ++p)
  {
    const Expect e = scene.Expected[p];
    if (e != Expect::Unchecked)
    {
      bool isBackground = true;
      for (int c = 0; c < 3; ++c)
      {
        isBackground &= std::abs(rgb->GetValue(3 * p + c) - background[c]) <= 1;
      }
      total[static_cast<int>(e)] += 1;
      covered[static_cast<int>(e)] += !isBackground;
    }
  }
  std::printf("rendered through the pass: %ld of %ld primitive pixels covered, %ld of %ld "
              "sphere, %ld of %ld empty\n",
    covered[2], total[2], covered[1], total[1], covered[0], total[0]);
  ok &=
    vtkCSGRenderingTest::Check(covered[2] == total[2] && covered[1] == total[1] && covered[0] == 0,
      "the pass draws the CSG actor and the polygonal one, and nothing else");
  ok &= vtkCSGRenderingTest::Check(pass->GetNumberOfRenderedProps() >= 2, "props counted");
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
