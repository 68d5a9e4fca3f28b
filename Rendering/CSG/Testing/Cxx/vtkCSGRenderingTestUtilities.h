// SPDX-License-Identifier: BSD-3-Clause
// Shared by the vtkCSG::RenderingCSG tests: a small window, and the C++ reference
// traversal (csgTraversal) on exactly the rays the fragment shader builds, unprojected
// from the same vtkCamera matrices.
#ifndef vtkCSGRenderingTestUtilities_h
#define vtkCSGRenderingTestUtilities_h

#include "vtkCSGTestChecks.h"

#include "vtkActor.h"
#include "vtkCSGIdBuffer.h"
#include "vtkCSGTree.h"
#include "vtkCamera.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkOpenGLCSGMapper.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"

#include "csgTraversal.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <string>
#include <vector>

namespace vtkCSGRenderingTest
{
using vtkCSGTesting::Check;

constexpr int Width = 160;
constexpr int Height = 120;

inline vtkSmartPointer<vtkCSGTree> MakeTree(csg::Scene scene)
{
  scene.Finalize();
  auto tree = vtkSmartPointer<vtkCSGTree>::New();
  tree->SetScene(std::move(scene));
  return tree;
}

/** Window, renderer and one CSG actor; no multisampling, so depths are per pixel. */
struct Window
{
  vtkNew<vtkRenderWindow> RenderWindow;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkOpenGLCSGMapper> Mapper;
  vtkNew<vtkActor> Actor;

  Window()
  {
    this->RenderWindow->SetSize(Width, Height);
    this->RenderWindow->SetMultiSamples(0);
    this->RenderWindow->AddRenderer(this->Renderer);
    this->Actor->SetMapper(this->Mapper);
    this->Renderer->AddActor(this->Actor);
  }

  /** Looks at the origin from distance 6 along direction; near 0.5, far 20. */
  void LookFrom(const double direction[3])
  {
    vtkCamera* camera = this->Renderer->GetActiveCamera();
    camera->SetFocalPoint(0, 0, 0);
    camera->SetPosition(6 * direction[0], 6 * direction[1], 6 * direction[2]);
    const bool steep = std::fabs(direction[1]) >= 0.9; // view up must not be the view direction
    camera->SetViewUp(steep ? 1 : 0, steep ? 0 : 1, 0);
    camera->OrthogonalizeViewUp();
    camera->SetClippingRange(0.5, 20);
  }
};

/** What the reference traversal finds at each pixel of the renderer's viewport. */
struct ReferenceImage
{
  std::vector<int> PrimitiveId, FaceId; // -1 on a miss
  std::vector<double> Depth;            // distance from the camera; +inf on a miss
  std::vector<csg::Ray> ModelRays;      // each pixel's ray in the tree's coordinates
  std::vector<csg::Hit> Hits;           // its nearest hit (State Miss on a miss)
};

/**
 * The mapper's rays, in double: pixel centres unprojected through the inverse of the
 * camera's composite projection at the near (t = 0) and far (t = 1) planes, traced in the
 * tree's coordinates through the inverse of the actor's matrix (which leaves t alone).
 */
inline ReferenceImage TraceReference(
  vtkRenderer* renderer, vtkActor* actor, const csg::Scene& scene)
{
  vtkNew<vtkMatrix4x4> wcmc;
  vtkMatrix4x4::Invert(actor->GetMatrix(), wcmc);
  const auto toModel = [&](const csg::Vec3& p, double w) {
    const double in[4] = { p.x, p.y, p.z, w };
    double out[4];
    wcmc->MultiplyPoint(in, out);
    return csg::Vec3(out[0], out[1], out[2]);
  };
  int width, height, x0, y0;
  renderer->GetTiledSizeAndOrigin(&width, &height, &x0, &y0);
  vtkCamera* camera = renderer->GetActiveCamera();
  vtkNew<vtkMatrix4x4> dcwc;
  vtkMatrix4x4::Invert(
    camera->GetCompositeProjectionTransformMatrix(renderer->GetTiledAspectRatio(), -1, 1), dcwc);
  const csg::Vec3 eye(camera->GetPosition());
  ReferenceImage image;
  const size_t n = static_cast<size_t>(width) * height;
  image.PrimitiveId.assign(n, -1);
  image.FaceId.assign(n, -1);
  image.Depth.assign(n, std::numeric_limits<double>::infinity());
  image.ModelRays.resize(n);
  image.Hits.assign(n, csg::Hit());
  csg::TraversalStacks stacks;
  for (int j = 0; j < height; ++j)
  {
    for (int i = 0; i < width; ++i)
    {
      const double ndc[2] = { 2 * (i + 0.5) / width - 1, 2 * (j + 0.5) / height - 1 };
      csg::Vec3 ends[2];
      for (int k = 0; k < 2; ++k)
      {
        const double in[4] = { ndc[0], ndc[1], k == 0 ? -1.0 : 1.0, 1 };
        double out[4];
        dcwc->MultiplyPoint(in, out);
        ends[k] = csg::Vec3(out[0] / out[3], out[1] / out[3], out[2] / out[3]);
      }
      const csg::Ray ray{ ends[0], ends[1] - ends[0] };
      const csg::Ray modelRay{ toModel(ray.Origin, 1), toModel(ray.Direction, 0) };
      const csg::Hit hit = csg::Traverse(scene, modelRay, 0, stacks).Nearest;
      const size_t p = i + static_cast<size_t>(j) * width;
      image.ModelRays[p] = modelRay;
      if (hit.State == csg::HitState::Miss || !(hit.T <= 1))
      {
        continue;
      }
      image.Hits[p] = hit;
      image.PrimitiveId[p] = hit.Primitive;
      image.FaceId[p] = hit.Face;
      image.Depth[p] = csg::Norm(ray.Origin + hit.T * ray.Direction - eye);
    }
  }
  return image;
}

/** How the last capture of an id buffer agrees with the reference, pixel by pixel. */
struct Agreement
{
  double Fraction = 0;          // of the pixels with the reference's PrimitiveId
  long EqualHits = 0;           // pixels where both hit the same primitive
  long DepthFailures = 0;       // of those, depth off by more than 1e-4 relative
  double WorstDepth = 0;        // worst relative depth error over the equal hits
  std::vector<int> PrimitiveId; // the capture's
};

inline Agreement Compare(vtkCSGIdBuffer* ids, const ReferenceImage& ref)
{
  vtkPointData* pd = ids->GetIdBuffer()->GetPointData();
  auto* primitives = vtkIntArray::SafeDownCast(pd->GetArray("PrimitiveId"));
  auto* depths = vtkFloatArray::SafeDownCast(pd->GetArray("Depth"));
  Agreement a;
  const size_t n = ref.PrimitiveId.size();
  if (!primitives || !depths || primitives->GetNumberOfValues() != static_cast<vtkIdType>(n))
  {
    return a;
  }
  a.PrimitiveId.assign(primitives->GetPointer(0), primitives->GetPointer(0) + n);
  long equal = 0;
  for (size_t p = 0; p < n; ++p)
  {
    const int g = a.PrimitiveId[p];
    if (g != ref.PrimitiveId[p])
    {
      continue;
    }
    ++equal;
    if (g >= 0)
    {
      ++a.EqualHits;
      const double relative = std::fabs(depths->GetValue(p) - ref.Depth[p]) / ref.Depth[p];
      a.WorstDepth = std::max(a.WorstDepth, relative);
      a.DepthFailures += relative > 1e-4;
    }
  }
  a.Fraction = static_cast<double>(equal) / n;
  return a;
}
}

#endif
