// SPDX-License-Identifier: BSD-3-Clause
// Rays whose traversal takes thousands of steps: the paper's cheese (a bevelled block minus
// 300 spheres) with its unoptimized tree, where every loop of the automaton re-enters the
// balanced union of the spheres. llvmpipe stops a fragment's loops, all of them together,
// after 65535 iterations without a word; a shader that iterated inner loops on every step
// lost the hits of these rays (black holes in the block's faces). PrimitiveId must be equal
// to the C++ reference on 99.5% of the pixels and Depth within 1e-4 relative.
#include "vtkCSGIdBuffer.h"
#include "vtkCSGRenderingTestUtilities.h"

#include "csgPaperScenes.h"

#include <algorithm>
#include <cstdio>

int TestCSGMapperLongTraversal(int, char*[])
{
  using namespace vtkCSGRenderingTest;
  bool ok = true;
  auto tree = MakeTree(csg::MakeCheese(300));
  vtkCSGRenderingTest::Window window;
  window.Mapper->SetInputData(tree);
  const double direction[3] = { 0.57, -0.68, 0.46 }; // csgEglBenchmark's view, from above
  window.LookFrom(direction);
  window.RenderWindow->Render();
  vtkNew<vtkCSGIdBuffer> ids;
  ok &= Check(ids->Capture(window.Renderer), "capture");

  const ReferenceImage ref = TraceReference(window.Renderer, window.Actor, tree->GetScene());
  csg::TraversalStacks stacks;
  int32_t longest = 0;
  for (const csg::Ray& ray : ref.ModelRays)
  {
    longest = std::max(longest, csg::Traverse(tree->GetScene(), ray, 0, stacks).Steps);
  }
  const Agreement a = Compare(ids, ref);
  std::printf("longest traversal %d steps; PrimitiveId equal on %.3f%% of the pixels, %ld hits, "
              "worst relative depth error %.2e\n",
    longest, 100 * a.Fraction, a.EqualHits, a.WorstDepth);
  // The old shader's budget ran out after ~1300 steps (~50 loop iterations a step).
  ok &= Check(longest > 2000, "some rays need over 2000 steps");
  ok &= Check(a.EqualHits > Width * Height / 10, "the cheese covers the image");
  ok &= Check(a.Fraction >= 0.995, "PrimitiveId equal to the reference on 99.5% of the pixels");
  ok &= Check(a.DepthFailures == 0, "depth within 1e-4 relative where the primitives agree");
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
