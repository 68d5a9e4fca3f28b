// SPDX-License-Identifier: BSD-3-Clause
// The top-level BVH of object instances: every instance sits in exactly one leaf, every
// node's bounds hold its children's or its instances' bounds, leaves stay under the size
// and the tree under the depth bound; rays that walk the tree (pruned by node bounds) meet
// exactly the instance boxes a brute-force test meets; the Satellites scene's boxes
// contain its placed objects; and the rebuilds for 10^4 moving instances, as an animation
// would each frame, still bound them all (the time printed, not asserted).
#include "csgTopLevelBVH.h"

#include "csgPrimitiveIntersection.h" // Ray
#include "csgTestRandom.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <string>

namespace
{
bool Check(bool condition, const std::string& what)
{
  if (!condition)
  {
    std::fprintf(stderr, "FAILED: %s\n", what.c_str());
  }
  return condition;
}

bool Contains(const csg::Box& outer, const csg::Box& inner)
{
  return inner.Empty() ||
    (outer.lo.x <= inner.lo.x && outer.lo.y <= inner.lo.y && outer.lo.z <= inner.lo.z &&
      inner.hi.x <= outer.hi.x && inner.hi.y <= outer.hi.y && inner.hi.z <= outer.hi.z);
}

/** Slab test of the whole line's positive half, inclusive. */
bool Hits(const csg::Box& b, const csg::Ray& ray)
{
  if (b.Empty())
  {
    return false;
  }
  double t0 = 0, t1 = INFINITY;
  for (int i = 0; i < 3; ++i)
  {
    const double o = ray.Origin[i], d = ray.Direction[i];
    const double a = (b.lo[i] - o) / d, c = (b.hi[i] - o) / d;
    t0 = std::max(t0, std::min(a, c));
    t1 = std::min(t1, std::max(a, c));
  }
  return t0 <= t1;
}

std::set<int32_t> Walk(
  const csg::TopLevelBVH& bvh, const std::vector<csg::Box>& boxes, const csg::Ray& ray)
{
  std::set<int32_t> met;
  std::vector<int32_t> stack{ 0 };
  while (!stack.empty())
  {
    const csg::TopLevelBVH::Node& node = bvh.Nodes[stack.back()];
    stack.pop_back();
    if (!Hits(node.Bounds, ray))
    {
      continue;
    }
    if (node.Count == 0)
    {
      stack.push_back(node.Left);
      stack.push_back(node.Right);
      continue;
    }
    for (int32_t i = node.First; i < node.First + node.Count; ++i)
    {
      if (Hits(boxes[bvh.Order[i]], ray))
      {
        met.insert(bvh.Order[i]);
      }
    }
  }
  return met;
}

/** Uniform in [lo, hi)^3, the coordinates drawn in order (a constructor's arguments are not). */
csg::Vec3 UniformPoint(std::mt19937_64& rng, const csg::Vec3& lo, const csg::Vec3& hi)
{
  csg::Vec3 p;
  for (int k = 0; k < 3; ++k)
  {
    p[k] = csgtest::Uniform(rng, lo[k], hi[k]);
  }
  return p;
}
}

int main()
{
  bool ok = true;
  std::mt19937_64 rng(11);
  ok &= Check(csg::BuildTopLevelBVH({}).Nodes.empty(), "no instances, no nodes");
  for (int n : { 1, 3, 4, 5, 17, 1000 })
  {
    std::vector<csg::Box> boxes(n);
    for (csg::Box& b : boxes)
    {
      const csg::Vec3 c = UniformPoint(rng, csg::Vec3(-5, -5, -1), csg::Vec3(5, 5, 1));
      const double r = csgtest::Uniform(rng, 0.01, 0.5);
      b.Add(c - csg::Vec3(r, r, r));
      b.Add(c + csg::Vec3(r, r, r));
    }
    if (n == 17)
    {
      boxes[3] = csg::Box(); // an empty object
    }
    const csg::TopLevelBVH bvh = csg::BuildTopLevelBVH(boxes);
    std::vector<int> seen(n, 0);
    bool nested = true, small = true;
    for (const csg::TopLevelBVH::Node& node : bvh.Nodes)
    {
      if (node.Count == 0)
      {
        nested &= Contains(node.Bounds, bvh.Nodes[node.Left].Bounds) &&
          Contains(node.Bounds, bvh.Nodes[node.Right].Bounds);
        continue;
      }
      small &= node.Count <= csg::TopLevelLeafSize;
      for (int32_t i = node.First; i < node.First + node.Count; ++i)
      {
        seen[bvh.Order[i]] += 1;
        nested &= Contains(node.Bounds, boxes[bvh.Order[i]]);
      }
    }
    const std::string size = std::to_string(n) + " instances: ";
    ok &= Check(std::all_of(seen.begin(), seen.end(), [](int s) { return s == 1; }),
      size + "each instance in exactly one leaf");
    ok &= Check(nested, size + "node bounds contain what is under them");
    ok &= Check(small, size + "leaves hold at most TopLevelLeafSize instances");
    const int bound = 1 + static_cast<int>(std::ceil(std::log2(std::max(1.0, n / 4.0))));
    ok &= Check(bvh.Depth <= bound && bvh.Depth <= csg::TopLevelMaxDepth,
      size + "depth " + std::to_string(bvh.Depth) + " within the balanced bound " +
        std::to_string(bound));
    for (int r = 0; r < 200; ++r)
    {
      const csg::Vec3 origin = UniformPoint(rng, csg::Vec3(-6, -6, 8), csg::Vec3(6, 6, 8));
      const csg::Vec3 direction =
        UniformPoint(rng, csg::Vec3(-0.3, -0.3, -1), csg::Vec3(0.3, 0.3, -1));
      const csg::Ray ray{ origin, direction };
      std::set<int32_t> brute;
      for (int32_t i = 0; i < n; ++i)
      {
        if (Hits(boxes[i], ray))
        {
          brute.insert(i);
        }
      }
      ok &= Check(Walk(bvh, boxes, ray) == brute, size + "walk meets the brute-force boxes");
    }
  }

  // The Satellites: every point of an object, placed by its instance, is in the box.
  csg::SatelliteScene satellites = csg::MakeSatellites(10000, 3);
  std::vector<const csg::Scene*> objects;
  for (const csg::Scene& object : satellites.Objects)
  {
    objects.push_back(&object);
  }
  const std::vector<csg::Box> boxes = csg::InstanceBounds(objects, satellites.Instances);
  long inside = 0, outside = 0;
  for (size_t i = 0; i < satellites.Instances.size(); i += 97)
  {
    const csg::ObjectInstance& instance = satellites.Instances[i];
    const csg::Scene& object = satellites.Objects[instance.Object];
    const csg::Box& local = object.Bounds[object.Root];
    for (int k = 0; k < 200; ++k)
    {
      const csg::Vec3 p = UniformPoint(rng, local.lo, local.hi);
      if (object.Contains(object.Root, p))
      {
        const csg::Vec3 q = csg::TransformPoint(instance.Transform, p);
        const bool in = boxes[i].lo.x <= q.x && q.x <= boxes[i].hi.x && boxes[i].lo.y <= q.y &&
          q.y <= boxes[i].hi.y && boxes[i].lo.z <= q.z && q.z <= boxes[i].hi.z;
        (in ? inside : outside) += 1;
      }
    }
  }
  ok &= Check(inside > 1000 && outside == 0, "instance bounds contain their placed objects");

  // Rebuild per frame: move everything, recompute the boxes, rebuild; the root must still
  // bound every moved instance.
  const auto start = std::chrono::steady_clock::now();
  const int frames = 10;
  size_t nodes = 0;
  bool bounded = true;
  for (int frame = 0; frame < frames; ++frame)
  {
    satellites.SetTime(0.1 * frame);
    const std::vector<csg::Box> moved = csg::InstanceBounds(objects, satellites.Instances);
    const csg::TopLevelBVH bvh = csg::BuildTopLevelBVH(moved);
    nodes += bvh.Nodes.size();
    for (const csg::Box& b : moved)
    {
      bounded &= Contains(bvh.Nodes[0].Bounds, b);
    }
  }
  const double ms =
    std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count() /
    frames;
  std::printf(
    "10001 instances: bounds, BVH rebuild (%zu nodes) in %.2f ms per frame\n", nodes / frames, ms);
  ok &= Check(bounded, "each rebuild's root bounds every moved instance");
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
