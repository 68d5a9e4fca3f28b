// SPDX-License-Identifier: BSD-3-Clause
// The GPU traversal against the C++ reference (csgTraversal) on the same rays: random
// scenes of every primitive type, random transforms, random / left-deep / right-deep
// trees with halfspaces, then scenes of mesh leaves among them (octahedra, and tori
// tessellated into thousands of triangles: non-convex, a BVH eight levels deep), seen from
// random directions at 160 x 120, every other one placed by a rotated, scaled and moved actor.
// PrimitiveId must be equal on at least 99.5% of the pixels of every scene, and Depth within 1e-4
// relative wherever both hit the same primitive, where FaceId must be equal too but on the pixels
// that a face edge or silhouette of the reference passes by. Pick must return the actor and
// the reference's primitive at a hit pixel.
#include "vtkCSGIdBuffer.h"
#include "vtkCSGRenderingTestUtilities.h"

#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkPointData.h"

#include "csgPrimitiveTessellation.h"
#include "csgRandomScene.h"

#include <algorithm>
#include <cstdio>
#include <random>

namespace
{
/** Whether a neighbour of pixel p (3x3, the image's border counting) sees another primitive
 * or another face than p in the reference: a silhouette or a face edge passes by p. */
bool OnReferenceEdge(const vtkCSGRenderingTest::ReferenceImage& ref, int p)
{
  const int x = p % vtkCSGRenderingTest::Width, y = p / vtkCSGRenderingTest::Width;
  for (int dy = -1; dy <= 1; ++dy)
  {
    for (int dx = -1; dx <= 1; ++dx)
    {
      const int u = x + dx, v = y + dy;
      if (u < 0 || v < 0 || u >= vtkCSGRenderingTest::Width || v >= vtkCSGRenderingTest::Height)
      {
        return true;
      }
      const int q = v * vtkCSGRenderingTest::Width + u;
      if (ref.PrimitiveId[q] != ref.PrimitiveId[p] || ref.FaceId[q] != ref.FaceId[p])
      {
        return true;
      }
    }
  }
  return false;
}
}

/** Mostly mesh leaves: an octahedron, or a random torus cut into 48 x 48 quads made a mesh
 * (turned again at random half of the time); a quarter analytic, no halfspace. */
csg::Primitive RandomPrimitiveOrMesh(std::mt19937_64& rng)
{
  if (csgtest::Uniform(rng, 0, 1) < 0.25)
  {
    return csgtest::RandomPrimitive(rng, 0.0);
  }
  if (csgtest::Uniform(rng, 0, 1) < 0.5)
  {
    return csgtest::RandomPrimitive(rng, csg::PrimitiveType::Mesh);
  }
  csg::TessellationOptions options;
  options.Resolution = 48;
  std::vector<int32_t> faces;
  const csg::Primitive torus = csgtest::RandomPrimitive(rng, csg::PrimitiveType::Torus);
  csg::Primitive mesh = csg::MakeMesh(csg::MeshLeaf::Make(
    csg::TessellatePrimitive(torus, options, csg::PrimitiveBounds(torus), faces), nullptr));
  if (csgtest::Uniform(rng, 0, 1) < 0.5)
  {
    csgtest::RandomTransform(rng, mesh);
  }
  return mesh;
}

int TestCSGMapperReference(int, char*[])
{
  using namespace vtkCSGRenderingTest;
  bool ok = true;
  std::mt19937_64 rng(20240611);
  vtkCSGRenderingTest::Window window;
  vtkNew<vtkCSGIdBuffer> ids;
  double worstEqual = 1, worstDepth = 0;
  long pixels = 0, equal = 0, faceMismatches = 0, hits = 0, meshHits = 0;
  const csgtest::TreeShape shapes[3] = { csgtest::TreeShape::Random, csgtest::TreeShape::LeftDeep,
    csgtest::TreeShape::RightDeep };
  for (int trial = 0; trial < 56; ++trial)
  {
    const int n = trial < 48 ? 1 + trial % 9 : 1 + trial % 4;
    auto tree =
      MakeTree(trial < 48 ? csgtest::RandomScene(rng, n, shapes[trial % 3], 0.1)
                          : csgtest::RandomScene(rng, n, shapes[trial % 3], RandomPrimitiveOrMesh));
    window.Mapper->SetInputData(tree);
    const csg::Vec3 direction = csgtest::UnitVector(rng);
    const double look[3] = { direction.x, direction.y, direction.z };
    window.LookFrom(look);
    window.Actor->SetOrientation(0, 0, 0);
    window.Actor->SetPosition(0, 0, 0);
    window.Actor->SetScale(1);
    if (trial % 2)
    {
      window.Actor->RotateWXYZ(csgtest::Uniform(rng, 0, 180), 0.3, 1, 0.2);
      // One draw per statement: the order of a call's arguments is unspecified.
      const csg::Vec3 shift = csgtest::UniformPoint(rng, -0.3, 0.3);
      const csg::Vec3 scale = csgtest::UniformPoint(rng, 0.7, 1.2);
      window.Actor->SetPosition(shift.x, shift.y, 0);
      window.Actor->SetScale(scale.x, scale.y, 1);
    }
    window.RenderWindow->Render();
    ok &= Check(ids->Capture(window.Renderer), "capture");

    const ReferenceImage ref = TraceReference(window.Renderer, window.Actor, tree->GetScene());

    vtkPointData* pd = ids->GetIdBuffer()->GetPointData();
    auto* gpuPrimitive = vtkIntArray::SafeDownCast(pd->GetArray("PrimitiveId"));
    auto* gpuFace = vtkIntArray::SafeDownCast(pd->GetArray("FaceId"));
    auto* gpuDepth = vtkFloatArray::SafeDownCast(pd->GetArray("Depth"));
    if (!Check(gpuPrimitive && gpuFace && gpuDepth &&
            gpuPrimitive->GetNumberOfValues() == static_cast<vtkIdType>(ref.PrimitiveId.size()),
          "id buffer arrays of the viewport's size"))
    {
      return EXIT_FAILURE;
    }
    long sceneEqual = 0, sceneHits = 0, pickPixel = -1, depthFailures = 0,
         interiorFaceMismatches = 0;
    for (size_t p = 0; p < ref.PrimitiveId.size(); ++p)
    {
      const int g = gpuPrimitive->GetValue(p);
      if (g != ref.PrimitiveId[p])
      {
        continue;
      }
      ++sceneEqual;
      if (g < 0)
      {
        continue;
      }
      ++sceneHits;
      meshHits += tree->GetScene().Primitives[g].Type == csg::PrimitiveType::Mesh;
      pickPixel = static_cast<long>(p);
      if (gpuFace->GetValue(p) != ref.FaceId[p])
      {
        ++faceMismatches;
        interiorFaceMismatches += !OnReferenceEdge(ref, static_cast<int>(p));
      }
      const double relative = std::fabs(gpuDepth->GetValue(p) - ref.Depth[p]) / ref.Depth[p];
      worstDepth = std::max(worstDepth, relative);
      depthFailures += relative > 1e-4;
    }
    // Where both see the same primitive, float and double may only disagree about which of
    // its faces is hit on a pixel the reference's face boundary passes by.
    ok &= Check(interiorFaceMismatches == 0,
      "trial " + std::to_string(trial) + ": FaceId differs on " +
        std::to_string(interiorFaceMismatches) + " pixels away from the reference's edges");
    ok &= Check(depthFailures == 0,
      "trial " + std::to_string(trial) + ": depth off by more than 1e-4 relative on " +
        std::to_string(depthFailures) + " pixels");
    const double fraction = static_cast<double>(sceneEqual) / ref.PrimitiveId.size();
    worstEqual = std::min(worstEqual, fraction);
    ok &= Check(fraction >= 0.995,
      "trial " + std::to_string(trial) + ": PrimitiveId equal on " +
        std::to_string(100 * fraction) + "% of the pixels");
    pixels += static_cast<long>(ref.PrimitiveId.size());
    equal += sceneEqual;
    hits += sceneHits;

    if (pickPixel >= 0)
    {
      const int x = static_cast<int>(pickPixel % Width), y = static_cast<int>(pickPixel / Width);
      ok &= Check(ids->Pick(x, y) && ids->GetPickedProp() == window.Actor.GetPointer() &&
          ids->GetPickedPrimitiveId() == ref.PrimitiveId[pickPixel] &&
          ids->GetPickedFaceId() == ref.FaceId[pickPixel],
        "Pick returns the actor, primitive and face of the reference");
    }
  }
  ok &= Check(!ids->Pick(-1, 0) && ids->GetPickedProp() == nullptr, "Pick outside the viewport");
  ok &= Check(hits > pixels / 20, "the scenes cover the images");
  ok &= Check(meshHits > 8 * Width * Height / 20, "mesh leaves seen on 5% of their scenes' pixels");
  std::printf("PrimitiveId equal on %.3f%% of %ld pixels (worst scene %.3f%%), %ld hit pixels, "
              "%ld face mismatches, worst relative depth error %.2e, %ld pixels on mesh leaves\n",
    100.0 * equal / pixels, pixels, 100 * worstEqual, hits, faceMismatches, worstDepth, meshHits);
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
