// SPDX-License-Identifier: BSD-3-Clause
// vtkCSGReferenceRenderer against an independent brute-force tracer: rays unprojected
// through vtkCamera's own matrices, all primitive interval boundaries along each ray
// classified by the root's point membership (Scene::Contains). On random scenes at
// 64 x 48, away from silhouette edges (pixels whose 4-neighbours agree) and degenerate
// rays, the primitive and face ids must be identical and the depth agree to 1e-6
// relative. Also: the camera convention (a sphere lands at its projected pixel, origin at
// the lower left), the default camera against vtkRenderer::ResetCamera itself, and the
// output arrays.
#include "vtkCSGReferenceRenderer.h"
#include "vtkCSGTreeTestUtilities.h"

#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkRenderer.h"
#include "vtkUnsignedCharArray.h"

#include "csgPrimitiveIntersection.h"
#include "csgRandomScene.h"

#include <cmath>
#include <random>

namespace
{
using csg::Vec3;
using vtkCSGTreeTest::Check;

constexpr int Width = 64;
constexpr int Height = 48;

struct Expected
{
  bool Degenerate = false; // a boundary too close to the hit (or to an earlier change)
  int32_t Primitive = -1, Face = -1;
  double T = 0;
};

/** The brute-force tracer: no tables, no stacks, only membership of the root. */
Expected BruteForce(const csg::Scene& s, const csg::Ray& ray)
{
  struct Boundary
  {
    double T;
    int32_t Primitive, Face;
  };
  std::vector<Boundary> boundaries;
  for (size_t p = 0; p < s.Primitives.size(); ++p)
  {
    csg::Interval intervals[csg::MaxPrimitiveIntervals];
    const int n = csg::IntersectPrimitive(s.Primitives[p], ray, intervals);
    for (int i = 0; i < n; ++i)
    {
      for (const csg::Crossing& c : { intervals[i].Entry, intervals[i].Exit })
      {
        if (std::isfinite(c.T) && c.T > 0)
        {
          boundaries.push_back({ c.T, static_cast<int32_t>(p), c.Face });
        }
      }
    }
  }
  std::sort(boundaries.begin(), boundaries.end(),
    [](const Boundary& a, const Boundary& b) { return a.T < b.T; });
  const auto at = [&](double t) { return ray.Origin + t * ray.Direction; };
  Expected e;
  double previous = 0;
  bool inside = s.Contains(s.Root, at(0.5 * (boundaries.empty() ? 1 : boundaries[0].T)));
  for (size_t i = 0; i < boundaries.size(); ++i)
  {
    const double t = boundaries[i].T;
    const double next = i + 1 < boundaries.size() ? boundaries[i + 1].T : t + std::max(1.0, t);
    const double gap = 1e-7 * std::max(1.0, t);
    if (t - previous < gap || next - t < gap)
    {
      e.Degenerate = true;
      return e;
    }
    if (s.Contains(s.Root, at(0.5 * (t + next))) != inside)
    {
      e.Primitive = boundaries[i].Primitive;
      e.Face = boundaries[i].Face;
      e.T = t;
      return e;
    }
    previous = t;
  }
  return e;
}

vtkSmartPointer<vtkImageData> Render(vtkCSGTree* tree, vtkCamera* camera, int width, int height)
{
  vtkNew<vtkCSGReferenceRenderer> renderer;
  renderer->SetInputData(tree);
  renderer->SetWidth(width);
  renderer->SetHeight(height);
  renderer->ResetCameraOff();
  renderer->SetPosition(camera->GetPosition());
  renderer->SetFocalPoint(camera->GetFocalPoint());
  renderer->SetViewUp(camera->GetViewUp());
  renderer->SetViewAngle(camera->GetViewAngle());
  renderer->Update();
  return renderer->GetOutput();
}

bool TestAgainstBruteForce()
{
  bool ok = true;
  std::mt19937_64 rng(5);
  int scenes = 0, compared = 0, hits = 0, failures = 0;
  for (int trial = 0; trial < 100; ++trial)
  {
    const auto shape = static_cast<csgtest::TreeShape>(trial % 3);
    const int n = 1 + static_cast<int>(rng() % 16);
    const csg::Scene scene = csgtest::RandomScene(rng, n, shape, trial % 4 == 0 ? 0.15 : 0.0);
    vtkSmartPointer<vtkCSGTree> tree = vtkCSGTreeTest::MakeTree(scene);

    // Random trees are often small or empty: look at a point of the solid, from a distance
    // at which its bounds about fill the view, and skip trees where none is found.
    csg::Box box =
      scene.Bounds[scene.Root].Intersection(csg::Box{ Vec3(-2, -2, -2), Vec3(2, 2, 2) });
    if (box.Empty())
    {
      continue;
    }
    Vec3 target;
    bool found = false;
    for (int attempt = 0; attempt < 200 && !found; ++attempt)
    {
      const Vec3 u = csgtest::UniformPoint(rng, 0, 1);
      target = box.lo +
        Vec3(u.x * (box.hi.x - box.lo.x), u.y * (box.hi.y - box.lo.y), u.z * (box.hi.z - box.lo.z));
      found = scene.Contains(scene.Root, target);
    }
    if (!found)
    {
      continue;
    }
    ++scenes;
    const double angle = csgtest::Uniform(rng, 30, 45);
    const double distance = std::max(0.5 * box.Diagonal(), 0.2) /
      std::sin(vtkMath::RadiansFromDegrees(0.5 * angle)) * csgtest::Uniform(rng, 0.7, 1.3);
    vtkNew<vtkCamera> camera;
    const Vec3 eye = target + distance * csgtest::UnitVector(rng);
    camera->SetPosition(eye.x, eye.y, eye.z);
    camera->SetFocalPoint(target.x, target.y, target.z);
    const Vec3 up = csgtest::UnitVector(rng);
    camera->SetViewUp(up.x, up.y, up.z);
    camera->SetViewAngle(angle);
    camera->SetClippingRange(0.1, 100);
    vtkSmartPointer<vtkImageData> image = Render(tree, camera, Width, Height);
    auto* ids = vtkIntArray::SafeDownCast(image->GetPointData()->GetArray("PrimitiveId"));
    auto* faces = vtkIntArray::SafeDownCast(image->GetPointData()->GetArray("FaceId"));
    auto* depth = vtkFloatArray::SafeDownCast(image->GetPointData()->GetArray("Depth"));

    std::vector<Expected> expected(Width * Height);
    for (int j = 0; j < Height; ++j)
    {
      for (int i = 0; i < Width; ++i)
      {
        expected[i + j * Width] =
          BruteForce(scene, vtkCSGTreeTest::UnprojectedRay(camera, Width, Height, i, j));
      }
    }
    for (int j = 1; j + 1 < Height; ++j)
    {
      for (int i = 1; i + 1 < Width; ++i)
      {
        const int p = i + j * Width;
        const Expected& e = expected[p];
        bool interior = !e.Degenerate;
        for (const int q : { p - 1, p + 1, p - Width, p + Width })
        {
          interior &= !expected[q].Degenerate && expected[q].Primitive == e.Primitive;
        }
        if (!interior)
        {
          continue;
        }
        ++compared;
        hits += e.Primitive >= 0;
        const double t = depth->GetValue(p);
        const bool same = ids->GetValue(p) == e.Primitive &&
          (e.Primitive < 0 ? std::isinf(t) && faces->GetValue(p) == -1
                           : faces->GetValue(p) == e.Face && std::fabs(t - e.T) <= 1e-6 * e.T);
        if (!same && ++failures <= 10)
        {
          std::cerr << "scene " << trial << " pixel (" << i << ", " << j << "): expected prim "
                    << e.Primitive << " face " << e.Face << " t " << e.T << ", rendered prim "
                    << ids->GetValue(p) << " face " << faces->GetValue(p) << " t " << t << "\n";
        }
      }
    }
  }
  std::cout << "brute force: " << scenes << " scenes, " << compared << " interior pixels, " << hits
            << " hits, " << failures << " mismatches\n";
  ok &= Check(failures == 0, std::to_string(failures) + " pixels differ from the brute force");
  ok &= Check(hits > 20000 && compared - hits > 20000, "too few informative pixels");
  return ok;
}

/** Two small spheres, left-below and right-above the axis, seen from +z. */
bool TestCameraConvention()
{
  bool ok = true;
  const Vec3 centres[2] = { Vec3(-1.5, -0.75, 0), Vec3(1, 0.5, 0) };
  const double radius = 0.2;
  csg::Scene s;
  const int32_t first = s.AddLeaf(s.AddPrimitive(csg::MakeSphere(centres[0], radius)));
  const int32_t second = s.AddLeaf(s.AddPrimitive(csg::MakeSphere(centres[1], radius)));
  s.Root = s.AddOperation(csg::NodeType::Union, first, second);
  vtkSmartPointer<vtkCSGTree> tree = vtkCSGTreeTest::MakeTree(s);
  vtkNew<vtkCSGReferenceRenderer> renderer;
  renderer->SetInputData(tree);
  renderer->SetWidth(Width);
  renderer->SetHeight(Height);
  renderer->ResetCameraOff();
  renderer->SetPosition(0, 0, 10);
  renderer->SetViewAngle(30);
  renderer->Update();
  vtkImageData* image = renderer->GetOutput();
  int dims[3];
  image->GetDimensions(dims);
  ok &= Check(dims[0] == Width && dims[1] == Height && dims[2] == 1, "image dimensions");
  auto* ids = vtkIntArray::SafeDownCast(image->GetPointData()->GetArray("PrimitiveId"));
  auto* depth = vtkFloatArray::SafeDownCast(image->GetPointData()->GetArray("Depth"));

  const double tanHalf = std::tan(vtkMath::RadiansFromDegrees(15.0));
  for (int k = 0; k < 2; ++k)
  {
    // Pinhole projection at distance 10; pixel i covers [i, i + 1) from the left edge.
    const double expectedI =
      (centres[k].x / (10 * tanHalf * Width / Height) + 1) * 0.5 * Width - 0.5;
    const double expectedJ = (centres[k].y / (10 * tanHalf) + 1) * 0.5 * Height - 0.5;
    double sumI = 0, sumJ = 0;
    int count = 0;
    for (int j = 0; j < Height; ++j)
    {
      for (int i = 0; i < Width; ++i)
      {
        if (ids->GetValue(i + j * Width) == k)
        {
          sumI += i;
          sumJ += j;
          ++count;
        }
      }
    }
    ok &= Check(count > 4 && std::fabs(sumI / count - expectedI) < 0.5 &&
        std::fabs(sumJ / count - expectedJ) < 0.5,
      "sphere " + std::to_string(k) + " centred at pixel (" + std::to_string(sumI / count) + ", " +
        std::to_string(sumJ / count) + "), expected (" + std::to_string(expectedI) + ", " +
        std::to_string(expectedJ) + ")");
    const int centre =
      static_cast<int>(std::lround(expectedI)) + Width * static_cast<int>(std::lround(expectedJ));
    const double distance = csg::Norm(centres[k] - Vec3(0, 0, 10)) - radius;
    ok &= Check(ids->GetValue(centre) == k && std::fabs(depth->GetValue(centre) - distance) < 0.02,
      "depth at sphere " + std::to_string(k) + ": " + std::to_string(depth->GetValue(centre)));
  }
  ok &= Check(ids->GetValue(0) == -1 && std::isinf(depth->GetValue(0)), "a miss at the corner");
  return ok;
}

/** vtkRenderer without a window, so that ResetCamera runs on a given aspect. */
class FramingRenderer : public vtkRenderer
{
public:
  static FramingRenderer* New();
  vtkTypeMacro(FramingRenderer, vtkRenderer);

protected:
  FramingRenderer() = default;
  ~FramingRenderer() override = default;
  void DeviceRender() override {}

private:
  FramingRenderer(const FramingRenderer&) = delete;
  void operator=(const FramingRenderer&) = delete;
};
vtkStandardNewMacro(FramingRenderer);

bool TestDefaultCamera()
{
  bool ok = true;
  csg::Scene s;
  s.Root = s.AddLeaf(s.AddPrimitive(csg::MakeBox(Vec3(0, 0, 0), Vec3(2, 1, 4))));
  vtkSmartPointer<vtkCSGTree> tree = vtkCSGTreeTest::MakeTree(s);
  struct Case
  {
    int Width, Height;
    double Position[3];
  };
  const Case cases[] = { { 64, 48, { 0, 0, 1 } }, { 48, 64, { 0, 0, 1 } }, { 50, 50, { 0, 0, 1 } },
    { 64, 48, { 3, -1, 2 } } };
  for (const Case& c : cases)
  {
    vtkNew<vtkCSGReferenceRenderer> renderer;
    renderer->SetInputData(tree);
    renderer->SetWidth(c.Width);
    renderer->SetHeight(c.Height);
    renderer->SetPosition(c.Position[0], c.Position[1], c.Position[2]);
    renderer->SetViewAngle(30);
    renderer->Update();
    vtkFieldData* fd = renderer->GetOutput()->GetFieldData();

    vtkNew<FramingRenderer> reference;
    reference->SetAspect(double(c.Width) / c.Height, 1);
    reference->GetActiveCamera()->SetPosition(c.Position[0], c.Position[1], c.Position[2]);
    double bounds[6];
    tree->GetBounds(bounds);
    reference->ResetCamera(bounds);
    const double* position = reference->GetActiveCamera()->GetPosition();
    const double* focalPoint = reference->GetActiveCamera()->GetFocalPoint();
    double distance = 0;
    for (int k = 0; k < 3; ++k)
    {
      distance = std::max(
        distance, std::fabs(fd->GetArray("CameraPosition")->GetComponent(0, k) - position[k]));
      distance = std::max(
        distance, std::fabs(fd->GetArray("CameraFocalPoint")->GetComponent(0, k) - focalPoint[k]));
    }
    ok &= Check(distance < 1e-9,
      std::to_string(c.Width) + "x" + std::to_string(c.Height) +
        ": the camera differs from "
        "vtkRenderer::ResetCamera's by " +
        std::to_string(distance));
    // The framed box fills the view without touching the border.
    auto* ids = renderer->GetOutput()->GetPointData()->GetArray("PrimitiveId");
    const int w = c.Width, h = c.Height;
    ok &= Check(ids->GetComponent(w / 2 + (h / 2) * w, 0) == 0 && ids->GetComponent(0, 0) == -1 &&
        ids->GetComponent(w * h - 1, 0) == -1,
      "the framed box is in the middle");
  }
  return ok;
}

bool TestOutputArrays()
{
  bool ok = true;
  vtkNew<vtkCSGReferenceRenderer> renderer;
  renderer->SetInputData(vtkCSGTreeTest::MakeTree(vtkCSGTreeTest::SmallScene()));
  renderer->SetWidth(32);
  renderer->SetHeight(24);
  renderer->Update();
  vtkImageData* image = renderer->GetOutput();
  vtkPointData* pd = image->GetPointData();
  ok &= Check(vtkIntArray::SafeDownCast(pd->GetArray("PrimitiveId")) &&
      vtkIntArray::SafeDownCast(pd->GetArray("FaceId")) &&
      vtkFloatArray::SafeDownCast(pd->GetArray("Depth")) &&
      vtkFloatArray::SafeDownCast(pd->GetArray("Normal")) &&
      pd->GetArray("Normal")->GetNumberOfComponents() == 3 &&
      vtkUnsignedCharArray::SafeDownCast(pd->GetScalars()) &&
      std::string(pd->GetScalars()->GetName()) == "RGB" &&
      pd->GetScalars()->GetNumberOfComponents() == 3 &&
      vtkIntArray::SafeDownCast(pd->GetArray("Steps")),
    "point arrays and types");
  vtkFieldData* fd = image->GetFieldData();
  ok &= Check(fd->GetArray("MeanStepsPerPixel") &&
      fd->GetArray("MeanStepsPerPixel")->GetComponent(0, 0) > 0 && fd->GetArray("Milliseconds") &&
      fd->GetArray("Milliseconds")->GetComponent(0, 0) >= 0,
    "field data");

  vtkNew<vtkCSGReferenceRenderer> empty;
  vtkNew<vtkCSGTreeTest::ErrorObserver> observer;
  empty->AddObserver(vtkCommand::ErrorEvent, observer);
  empty->SetInputData(vtkNew<vtkCSGTree>());
  empty->Update();
  ok &= Check(observer->Mentions("empty") && empty->GetOutput()->GetNumberOfPoints() == 0,
    "an empty tree is an error and gives an empty image");

  // Sources fill piece 0 only: the other ranks of a parallel run render nothing, quietly.
  vtkNew<vtkCSGReferenceRenderer> laterPiece;
  vtkNew<vtkCSGTreeTest::ErrorObserver> laterObserver;
  laterPiece->AddObserver(vtkCommand::ErrorEvent, laterObserver);
  laterPiece->SetInputData(vtkNew<vtkCSGTree>());
  laterPiece->UpdatePiece(1, 2, 0);
  ok &= Check(laterObserver->Errors.empty() && laterPiece->GetOutput()->GetNumberOfPoints() == 0,
    "an empty tree in piece 1 of 2 is no error");

  // Progress from 0 up, and an abort: an empty image, no error.
  vtkNew<vtkCSGReferenceRenderer> aborted;
  vtkNew<vtkCSGTreeTest::ErrorObserver> abortObserver;
  aborted->AddObserver(vtkCommand::ErrorEvent, abortObserver);
  vtkNew<vtkCallbackCommand> stop;
  stop->SetCallback([](vtkObject* caller, unsigned long, void*, void*) {
    static_cast<vtkAlgorithm*>(caller)->AbortExecuteOn();
  });
  aborted->AddObserver(vtkCommand::ProgressEvent, stop);
  aborted->SetInputData(vtkCSGTreeTest::MakeTree(vtkCSGTreeTest::SmallScene()));
  aborted->SetWidth(64);
  aborted->SetHeight(64);
  aborted->Update();
  ok &= Check(aborted->GetOutput()->GetNumberOfPoints() == 0 && abortObserver->Errors.empty(),
    "abort: an empty image, no error");
  return ok;
}
}

int TestCSGReferenceRenderer(int, char*[])
{
  bool ok = TestCameraConvention();
  ok &= TestDefaultCamera();
  ok &= TestOutputArrays();
  ok &= TestAgainstBruteForce();
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
