// SPDX-License-Identifier: BSD-3-Clause
// The procedural paper scenes: primitive counts near Table 2, determinism per seed,
// finalized trees with sane bounds, membership at points known by construction, moving
// satellites. Build times are printed, not asserted: a loaded machine is no failure.
#include "csgPaperScenes.h"
#include "csgTestCheck.h"

#include <chrono>
#include <cmath>
#include <cstring>

using csg::PaperScene;
using csg::Scene;
using csg::Vec3;

namespace
{
bool SamePrimitives(const Scene& a, const Scene& b)
{
  if (a.Primitives.size() != b.Primitives.size() || a.Nodes.size() != b.Nodes.size() ||
    a.Root != b.Root)
  {
    return false;
  }
  for (size_t i = 0; i < a.Primitives.size(); ++i)
  {
    const csg::Primitive &p = a.Primitives[i], &q = b.Primitives[i];
    if (p.Type != q.Type || std::memcmp(&p.A, &q.A, sizeof p.A) != 0 ||
      std::memcmp(&p.B, &q.B, sizeof p.B) != 0 || p.R0 != q.R0 || p.R1 != q.R1 ||
      std::memcmp(p.Transform, q.Transform, sizeof p.Transform) != 0)
    {
      return false;
    }
  }
  return true;
}

/** Finalized (derived arrays present and consistent) and finite at the root. */
void CheckFinalized(const Scene& s, const char* name)
{
  Scene copy = s;
  std::string error;
  CSG_CHECK(s.Bounds.size() == s.Nodes.size() && s.Parents.size() == s.Nodes.size(),
    "%s: not finalized", name);
  CSG_CHECK(copy.Finalize(&error), "%s: %s", name, error.c_str());
  const csg::Box& b = s.Bounds[s.Root];
  CSG_CHECK(std::isfinite(b.lo.x) && std::isfinite(b.hi.z) && b.lo.x < b.hi.x && b.lo.y < b.hi.y &&
      b.lo.z < b.hi.z,
    "%s: root bounds", name);
}

double Seconds(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void TestCity()
{
  const int paperDepth[3] = { 14, 22, 24 };
  for (int variant = 0; variant < 3; ++variant)
  {
    const int size = csg::PaperSceneSize(PaperScene::City, variant);
    const auto start = std::chrono::steady_clock::now();
    const Scene city = csg::MakeCity(size);
    const double seconds = Seconds(start);
    const int n = static_cast<int>(city.Primitives.size());
    // The budget is reached and overshot by one building at most (< 250 primitives).
    CSG_CHECK(n >= size && n < size + 250, "city %d: %d primitives for %d", variant, n, size);
    CheckFinalized(city, "city");
    const csg::Box& b = city.Bounds[city.Root];
    CSG_CHECK(b.lo.x == -6 && b.lo.y == -6 && b.lo.z == -1 && b.hi.z < 100, "city bounds");
    // Roughly square: the blocks per row follow the expected building count.
    const double aspect = (b.hi.x - b.lo.x) / (b.hi.y - b.lo.y);
    CSG_CHECK(
      variant == 0 || (aspect > 0.8 && aspect < 1.25), "city %d aspect %g", variant, aspect);
    std::printf("City %c: %d primitives (paper %d), height %d (paper %d), %.2f s\n", 'a' + variant,
      n, size, city.Height(), paperDepth[variant], seconds);
    CSG_CHECK(city.Height() <= paperDepth[variant] + 3, "city height %d", city.Height());
    // The street corner of the ground slab is solid, the air above the city is not.
    CSG_CHECK(city.Contains(city.Root, Vec3(-3, -3, -0.5)) &&
        !city.Contains(city.Root, Vec3(-3, -3, 0.5)) &&
        !city.Contains(city.Root, Vec3(40, 40, 150)),
      "ground and sky");
  }

  // Windows are the boxes 1.6 m high; each one's centre lies on its wall and is removed.
  const Scene city = csg::MakeCity(3385, 7);
  size_t windows = 0;
  for (const csg::Primitive& p : city.Primitives)
  {
    if (p.Type == csg::PrimitiveType::Box && std::fabs((p.B.z - p.A.z) - 1.6) < 1e-9)
    {
      ++windows;
      CSG_CHECK(!city.Contains(city.Root, 0.5 * (p.A + p.B)), "window centre is not solid");
    }
  }
  CSG_CHECK(windows > city.Primitives.size() / 2, "windows are most primitives: %zu", windows);

  CSG_CHECK(SamePrimitives(csg::MakeCity(5000, 3), csg::MakeCity(5000, 3)), "city deterministic");
  CSG_CHECK(
    !SamePrimitives(csg::MakeCity(5000, 3), csg::MakeCity(5000, 4)), "city depends on the seed");
  CSG_CHECK(csg::MakeCity(1).Primitives.size() > 1, "tiny budget still builds one building");
}

void TestCheese()
{
  const int paperDepth[3] = { 11, 14, 17 };
  for (int variant = 0; variant < 3; ++variant)
  {
    const int holes = csg::PaperSceneSize(PaperScene::Cheese, variant);
    const Scene cheese = csg::MakeCheese(holes);
    CSG_CHECK(cheese.Primitives.size() == static_cast<size_t>(holes) + 2, "cheese primitives");
    CheckFinalized(cheese, "cheese");
    const csg::Box& b = cheese.Bounds[cheese.Root];
    CSG_CHECK(b.lo.x == -1 && b.hi.x == 1 && b.lo.y == -0.6 && b.hi.y == 0.6 && b.lo.z == -0.4 &&
        b.hi.z == 0.4,
      "cheese bounds are the block's");
    std::printf("Cheese %c: %zu primitives (paper %d), height %d (paper %d)\n", 'a' + variant,
      cheese.Primitives.size(), holes + 2, cheese.Height(), paperDepth[variant]);
    CSG_CHECK(std::abs(cheese.Height() - paperDepth[variant]) <= 2, "cheese height");
    // Every hole's centre is outside the cheese; the block is mostly cheese for 1000 holes.
    for (size_t i = 2; i < cheese.Primitives.size(); i += 97)
    {
      CSG_CHECK(!cheese.Contains(cheese.Root, cheese.Primitives[i].A), "hole %zu centre", i);
    }
  }
  // The bevel: the top corner at x = +1 is cut away, the one at x = -1 is not (unless a
  // hole happens to be there: check with no hole that reaches it, i.e. few holes).
  const Scene one = csg::MakeCheese(1, 11);
  const Vec3 hole = one.Primitives[2].A;
  const double r = one.Primitives[2].R0;
  const Vec3 kept(-0.98, 0, 0.38), cut(0.98, 0, 0.38);
  CSG_CHECK(csg::Norm(kept - hole) <= r || one.Contains(one.Root, kept), "top at x = -1 kept");
  CSG_CHECK(!one.Contains(one.Root, cut), "top at x = +1 bevelled away");

  CSG_CHECK(
    SamePrimitives(csg::MakeCheese(500, 5), csg::MakeCheese(500, 5)), "cheese deterministic");
  CSG_CHECK(!SamePrimitives(csg::MakeCheese(500, 5), csg::MakeCheese(500, 6)),
    "cheese depends on the seed");
}

void TestSatellites()
{
  const int n = csg::PaperSceneSize(PaperScene::Satellites, 0);
  csg::SatelliteScene sats = csg::MakeSatellites(n);
  CSG_CHECK(sats.PrimitiveCount() == static_cast<size_t>(5 * n + 1), "%zu primitives",
    sats.PrimitiveCount());
  CSG_CHECK(sats.Instances.size() == static_cast<size_t>(n + 1) &&
      sats.Orbits.size() == static_cast<size_t>(n),
    "one instance per satellite plus the planet");
  for (const Scene& object : sats.Objects)
  {
    CheckFinalized(object, "satellite object");
  }
  CSG_CHECK(
    csg::MakeSatellites(csg::PaperSceneSize(PaperScene::Satellites, 1)).PrimitiveCount() == 1120066,
    "Satellites b size");

  const auto start = std::chrono::steady_clock::now();
  const Scene world = sats.Flatten();
  std::printf("Satellites a: %zu primitives (paper 87565), flattened height %d, %.2f s\n",
    world.Primitives.size(), world.Height(), Seconds(start));
  CSG_CHECK(world.Primitives.size() == sats.PrimitiveCount(), "flattened primitives");
  CheckFinalized(world, "satellites");
  const csg::Box& b = world.Bounds[world.Root];
  CSG_CHECK(b.lo.x > -2.6 && b.hi.x < 2.6 && b.lo.z > -2.6 && b.hi.z < 2.6, "within the orbits");
  CSG_CHECK(world.Contains(world.Root, Vec3(0, 0, 0)), "the planet");

  // Each satellite's body centre (object origin) is solid in the world and in object space.
  for (size_t i = 1; i < sats.Instances.size(); i += 1009)
  {
    const csg::ObjectInstance& inst = sats.Instances[i];
    const Vec3 p = csg::TransformPoint(inst.Transform, Vec3());
    const Scene& object = sats.Objects[inst.Object];
    CSG_CHECK(world.Contains(world.Root, p), "satellite %zu in the world", i);
    CSG_CHECK(object.Contains(object.Root, csg::TransformPoint(inst.Inverse, p)),
      "satellite %zu in object space", i);
    CSG_CHECK(std::fabs(csg::Norm(p) - sats.Orbits[i - 1].Radius) < 1e-12, "on its orbit");
  }

  // Moving: positions advance along the orbits at their speeds and stay on them.
  const Vec3 before = csg::TransformPoint(sats.Instances[1].Transform, Vec3());
  sats.SetTime(0.5);
  const Vec3 after = csg::TransformPoint(sats.Instances[1].Transform, Vec3());
  const csg::Orbit& o = sats.Orbits[0];
  const double angle =
    std::acos(std::clamp(csg::Dot(before, after) / (o.Radius * o.Radius), -1.0, 1.0));
  CSG_CHECK(
    std::fabs(angle - 0.5 * o.Speed) < 1e-9 && std::fabs(csg::Norm(after) - o.Radius) < 1e-12,
    "moved by %g rad, expected %g", angle, 0.5 * o.Speed);
  const Scene moved = sats.Flatten();
  CSG_CHECK(moved.Contains(moved.Root, after), "flattened after the move");

  const auto a = csg::MakeSatellites(300, 9), c = csg::MakeSatellites(300, 9),
             d = csg::MakeSatellites(300, 10);
  CSG_CHECK(SamePrimitives(a.Flatten(), c.Flatten()), "satellites deterministic");
  CSG_CHECK(!SamePrimitives(a.Flatten(), d.Flatten()), "satellites depend on the seed");

  // SetInstanceTransform rejects what SetTransform rejects.
  csg::ObjectInstance inst;
  const double singular[16] = { 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
  CSG_CHECK(
    !csg::SetInstanceTransform(inst, singular) && inst.Transform[5] == 1, "singular instance");
}
}

int main()
{
  TestCity();
  TestCheese();
  TestSatellites();
  return csgtest::Finish("TestPaperScenes");
}
