// SPDX-License-Identifier: BSD-3-Clause
#include "csgPaperScenes.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <random>
#include <string>

namespace csg
{
namespace
{
constexpr double Pi = 3.14159265358979323846;

/** mt19937_64 bits mapped to doubles by hand: the distributions' output is unspecified. */
struct Random
{
  std::mt19937_64 Engine;
  explicit Random(uint64_t seed)
    : Engine(seed)
  {
  }
  double Uniform() { return static_cast<double>(this->Engine() >> 11) * 0x1.0p-53; } // [0, 1)
  double Uniform(double lo, double hi) { return lo + (hi - lo) * this->Uniform(); }
  bool Chance(double p) { return this->Uniform() < p; }
  /** Uniform on the unit sphere: z uniform in [-1, 1] (Archimedes), azimuth uniform. */
  Vec3 Direction()
  {
    const double z = this->Uniform(-1, 1), a = this->Uniform(0, 2 * Pi);
    const double s = std::sqrt(1 - z * z);
    return { s * std::cos(a), s * std::sin(a), z };
  }
};

/** Primitive and leaf with a colour; returns the leaf. */
int32_t Leaf(Scene& scene, Primitive prim, double r, double g, double b)
{
  prim.HasColor = true;
  prim.Color[0] = r;
  prim.Color[1] = g;
  prim.Color[2] = b;
  return scene.AddLeaf(scene.AddPrimitive(prim));
}

/** Balanced tree of one operation over the nodes (pairwise, level by level: no recursion). */
int32_t Balanced(Scene& scene, NodeType type, std::vector<int32_t> nodes)
{
  while (nodes.size() > 1)
  {
    size_t out = 0;
    for (size_t i = 0; i + 1 < nodes.size(); i += 2)
    {
      nodes[out++] = scene.AddOperation(type, nodes[i], nodes[i + 1]);
    }
    if (nodes.size() % 2 == 1)
    {
      nodes[out++] = nodes.back();
    }
    nodes.resize(out);
  }
  return nodes[0];
}

void Finalize(Scene& scene)
{
  // The generators build valid trees by construction: failing here is a bug in them.
  std::string error;
  if (!scene.Finalize(&error))
  {
    std::abort();
  }
}

// Buildings stand 0.5 m deep in the ground slab (top at z = 0): no coincident faces.
constexpr double Footing = -0.5;

/**
 * A box building with an optional penthouse, minus its windows: per floor of 3 m and per
 * facade, 1.8 x 1.6 m boxes reaching 0.4 m into and out of the wall. Returns its root.
 */
int32_t BoxBuilding(Scene& scene, Random& rng, double cx, double cy, int floors)
{
  const double w = rng.Uniform(10, 17), d = rng.Uniform(10, 17);
  cx += rng.Uniform(-1, 1) * (19 - w) / 2;
  cy += rng.Uniform(-1, 1) * (19 - d) / 2;
  const double height = 3.0 * floors + 1; // + parapet
  const double shade = rng.Uniform(0.55, 0.85);
  std::vector<int32_t> solid{ Leaf(scene,
    MakeBox(Vec3(cx - w / 2, cy - d / 2, Footing), Vec3(cx + w / 2, cy + d / 2, height)), shade,
    shade, shade * 0.92) };
  if (rng.Chance(0.4))
  {
    // Penthouse sunk 0.5 m into the roof: no coincident faces between union operands.
    const double pw = w * rng.Uniform(0.3, 0.6), pd = d * rng.Uniform(0.3, 0.6);
    solid.push_back(Leaf(scene,
      MakeBox(Vec3(cx - pw / 2, cy - pd / 2, height - 0.5),
        Vec3(cx + pw / 2, cy + pd / 2, height + rng.Uniform(3, 6))),
      shade * 0.8, shade * 0.8, shade * 0.8));
  }
  const int nx = std::max(1, static_cast<int>(w / 7)), ny = std::max(1, static_cast<int>(d / 7));
  std::vector<int32_t> windows;
  for (int f = 0; f < floors; ++f)
  {
    const double z0 = 3.0 * f + 0.8, z1 = z0 + 1.6;
    for (int i = 0; i < nx; ++i)
    {
      const double x = cx - w / 2 + (i + 0.5) * w / nx;
      for (const double y : { cy - d / 2, cy + d / 2 })
      {
        windows.push_back(Leaf(
          scene, MakeBox(Vec3(x - 0.9, y - 0.4, z0), Vec3(x + 0.9, y + 0.4, z1)), 0.2, 0.3, 0.45));
      }
    }
    for (int j = 0; j < ny; ++j)
    {
      const double y = cy - d / 2 + (j + 0.5) * d / ny;
      for (const double x : { cx - w / 2, cx + w / 2 })
      {
        windows.push_back(Leaf(
          scene, MakeBox(Vec3(x - 0.4, y - 0.9, z0), Vec3(x + 0.4, y + 0.9, z1)), 0.2, 0.3, 0.45));
      }
    }
  }
  return scene.AddOperation(NodeType::Difference, Balanced(scene, NodeType::Union, solid),
    Balanced(scene, NodeType::Union, windows));
}

/** A cylinder tower with a cone roof, minus four windows per floor. Returns its root. */
int32_t TowerBuilding(Scene& scene, Random& rng, double cx, double cy, int floors)
{
  const double r = rng.Uniform(5, 8.5), height = 3.0 * floors + 1;
  const double shade = rng.Uniform(0.6, 0.9);
  const int32_t body = Leaf(scene, MakeCylinder(Vec3(cx, cy, Footing), Vec3(cx, cy, height), r),
    shade, shade * 0.95, shade * 0.85);
  // The roof overhangs and starts 0.5 m below the top: no coincident faces.
  const int32_t roof = Leaf(scene,
    MakeCone(
      Vec3(cx, cy, height - 0.5), Vec3(cx, cy, height + r * rng.Uniform(0.6, 1.2)), 1.05 * r, 0),
    0.6, 0.25, 0.2);
  std::vector<int32_t> windows;
  for (int f = 0; f < floors; ++f)
  {
    const double z0 = 3.0 * f + 0.8, z1 = z0 + 1.6;
    for (const double s : { -r, r })
    {
      windows.push_back(
        Leaf(scene, MakeBox(Vec3(cx + s - 0.4, cy - 0.9, z0), Vec3(cx + s + 0.4, cy + 0.9, z1)),
          0.2, 0.3, 0.45));
      windows.push_back(
        Leaf(scene, MakeBox(Vec3(cx - 0.9, cy + s - 0.4, z0), Vec3(cx + 0.9, cy + s + 0.4, z1)),
          0.2, 0.3, 0.45));
    }
  }
  return scene.AddOperation(NodeType::Difference, scene.AddOperation(NodeType::Union, body, roof),
    Balanced(scene, NodeType::Union, windows));
}

/** 3x4 affine product a * b (world from object after object from part). */
void Compose(const double a[12], const double b[12], double out[16])
{
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 4; ++j)
    {
      out[4 * i + j] = a[4 * i] * b[j] + a[4 * i + 1] * b[4 + j] + a[4 * i + 2] * b[8 + j] +
        (j == 3 ? a[4 * i + 3] : 0);
    }
  }
  out[12] = out[13] = out[14] = 0;
  out[15] = 1;
}

/** One satellite design, about 1 unit across, body axis +z (radial). */
Scene SatelliteDesign(Random& rng)
{
  Scene s;
  const double h = rng.Uniform(0.3, 0.4), r = rng.Uniform(0.08, 0.12);
  const int32_t body = rng.Chance(0.5)
    ? Leaf(s, MakeCylinder(Vec3(0, 0, -h / 2), Vec3(0, 0, h / 2), r), 0.85, 0.7, 0.3)
    : Leaf(s, MakeBox(Vec3(-r, -r, -h / 2), Vec3(r, r, h / 2)), 0.85, 0.7, 0.3);
  // Panels reach into the body (no coincident faces) and out along +-y.
  const double length = rng.Uniform(0.25, 0.4), width = rng.Uniform(0.12, 0.2);
  const int32_t left =
    Leaf(s, MakeBox(Vec3(-0.01, -r / 2 - length, -width / 2), Vec3(0.01, -r / 2, width / 2)), 0.1,
      0.2, 0.6);
  const int32_t right = Leaf(s,
    MakeBox(Vec3(-0.01, r / 2, -width / 2), Vec3(0.01, r / 2 + length, width / 2)), 0.1, 0.2, 0.6);
  // The dish: a sphere minus the same sphere moved outwards leaves a bowl facing +z.
  const double dr = rng.Uniform(0.1, 0.16), top = h / 2 + 0.02;
  const int32_t outer = Leaf(s, MakeSphere(Vec3(0, 0, top + 0.3 * dr), dr), 0.9, 0.9, 0.9);
  const int32_t inner = Leaf(s, MakeSphere(Vec3(0, 0, top + 0.6 * dr), dr), 0.9, 0.9, 0.9);
  const int32_t dish = s.AddOperation(NodeType::Difference, outer, inner);
  s.Root = s.AddOperation(NodeType::Union,
    s.AddOperation(NodeType::Union, body, s.AddOperation(NodeType::Union, left, right)), dish);
  Finalize(s);
  return s;
}
}

int PaperSceneSize(PaperScene scene, int variant)
{
  static const int sizes[3][3] = { { 3385, 343589, 987218 }, { 1000, 8000, 32000 },
    { 17513, 224013, 224013 } };
  return sizes[static_cast<int>(scene)][std::clamp(variant, 0, 2)];
}

Scene MakeCity(int size, uint64_t seed)
{
  Random rng(seed);
  Scene scene;
  constexpr double Lot = 20, Pitch = 4 * Lot + 12; // a block of 4 x 4 lots and its street
  // Blocks per row from the expected ~43 primitives per building: a roughly square city.
  const int perRow = std::max(1, static_cast<int>(std::ceil(std::sqrt(size / (43.0 * 16)))));
  std::vector<int32_t> parts{ -1 }; // the ground's place, filled once the extent is known
  int lot = 0;
  while (static_cast<int>(scene.Primitives.size()) + 1 < size || lot == 0)
  {
    const int block = lot / 16, inBlock = lot % 16;
    const double cx = (block % perRow) * Pitch + (inBlock % 4 + 0.5) * Lot;
    const double cy = (block / perRow) * Pitch + (inBlock / 4 + 0.5) * Lot;
    // Few tall buildings: floors 2..26 with a cubic bias towards low ones.
    const double u = rng.Uniform();
    const int floors = 2 + static_cast<int>(u * u * u * 25);
    parts.push_back(rng.Chance(0.2) ? TowerBuilding(scene, rng, cx, cy, floors)
                                    : BoxBuilding(scene, rng, cx, cy, floors));
    ++lot;
  }
  const int rows = (lot - 1) / 16 / perRow + 1;
  const int columns = std::min(perRow, (lot - 1) / 16 + 1);
  parts[0] = Leaf(scene, MakeBox(Vec3(-6, -6, -1), Vec3(columns * Pitch - 6, rows * Pitch - 6, 0)),
    0.3, 0.3, 0.32);
  scene.Root = Balanced(scene, NodeType::Union, parts);
  Finalize(scene);
  return scene;
}

Scene MakeCheese(int holes, uint64_t seed)
{
  Random rng(seed);
  Scene scene;
  const Vec3 lo(-1, -0.6, -0.4), hi(1, 0.6, 0.4);
  const int32_t block = Leaf(scene, MakeBox(lo, hi), 1, 0.85, 0.35);
  // The cutter's top face (z = 0 in object space) tilted by 14 degrees about y bevels the top.
  Primitive cutter = MakeBox(Vec3(-3, -3, -6), Vec3(3, 3, 0));
  const double a = 14 * Pi / 180, c = std::cos(a), s = std::sin(a);
  const double tilt[16] = { c, 0, s, 0, 0, 1, 0, 0, -s, 0, c, 0.2, 0, 0, 0, 1 };
  SetTransform(cutter, tilt);
  const int32_t wedge =
    scene.AddOperation(NodeType::Intersection, block, Leaf(scene, cutter, 1, 0.85, 0.35));
  constexpr double rMin = 0.03, rMax = 0.15;
  std::vector<int32_t> spheres;
  for (int i = 0; i < std::max(1, holes); ++i)
  {
    const double u = rng.Uniform();
    const double r = rMin + (rMax - rMin) * u * u;
    // Centres reach out of the block by up to a radius, so that holes open on its faces.
    // One draw per statement (the order of a call's arguments is the compiler's): z, y, x.
    const double z = rng.Uniform(lo.z - r, hi.z + r);
    const double y = rng.Uniform(lo.y - r, hi.y + r);
    const Vec3 center(rng.Uniform(lo.x - r, hi.x + r), y, z);
    spheres.push_back(Leaf(scene, MakeSphere(center, r), 0.95, 0.75, 0.25));
  }
  // Random order (the generation order already is): a spatially incoherent balanced tree.
  scene.Root =
    scene.AddOperation(NodeType::Difference, wedge, Balanced(scene, NodeType::Union, spheres));
  Finalize(scene);
  return scene;
}

bool SetInstanceTransform(ObjectInstance& instance, const double matrix[16])
{
  Primitive p; // SetTransform's checks and inverse, without duplicating them
  if (!SetTransform(p, matrix))
  {
    return false;
  }
  std::copy(p.Transform, p.Transform + 12, instance.Transform);
  std::copy(p.Inverse, p.Inverse + 12, instance.Inverse);
  return true;
}

size_t ObjectScene::PrimitiveCount() const
{
  size_t count = 0;
  for (const ObjectInstance& instance : this->Instances)
  {
    count += this->Objects[instance.Object].Primitives.size();
  }
  return count;
}

Scene ObjectScene::Flatten() const
{
  Scene world;
  world.Primitives.reserve(this->PrimitiveCount());
  std::vector<int32_t> roots;
  for (const ObjectInstance& instance : this->Instances)
  {
    const Scene& object = this->Objects[instance.Object];
    const int32_t primOffset = static_cast<int32_t>(world.Primitives.size());
    const int32_t nodeOffset = static_cast<int32_t>(world.Nodes.size());
    for (Primitive prim : object.Primitives)
    {
      double m[16];
      Compose(instance.Transform, prim.Transform, m);
      // Instance transforms are invertible, so is the product of invertible maps.
      SetTransform(prim, m);
      world.AddPrimitive(prim);
    }
    for (Node node : object.Nodes)
    {
      if (node.Type == NodeType::Primitive)
      {
        node.Primitive += primOffset;
      }
      else
      {
        node.Left += nodeOffset;
        node.Right += nodeOffset;
      }
      world.Nodes.push_back(node);
    }
    roots.push_back(nodeOffset + object.Root);
  }
  world.Root = Balanced(world, NodeType::Union, roots);
  Finalize(world);
  return world;
}

void SatelliteScene::SetTime(double time)
{
  for (size_t i = 0; i < this->Orbits.size(); ++i)
  {
    const Orbit& o = this->Orbits[i];
    const double a = o.Phase + o.Speed * time;
    const Vec3 radial = std::cos(a) * o.U + std::sin(a) * o.V;
    const Vec3 along = std::cos(a) * o.V - std::sin(a) * o.U;
    // Columns: object x = direction of flight, y = panels across it, z = body outwards.
    const Vec3 x = o.Scale * along, z = o.Scale * radial, y = o.Scale * Cross(radial, along);
    const Vec3 p = o.Radius * radial;
    const double m[16] = { x.x, y.x, z.x, p.x, x.y, y.y, z.y, p.y, x.z, y.z, z.z, p.z, 0, 0, 0, 1 };
    SetInstanceTransform(this->Instances[i + 1], m);
  }
}

SatelliteScene MakeSatellites(int satellites, uint64_t seed)
{
  Random rng(seed);
  SatelliteScene scene;
  Scene planet;
  planet.Root = Leaf(planet, MakeSphere(Vec3(), 1), 0.2, 0.4, 0.8);
  Finalize(planet);
  scene.Objects.push_back(std::move(planet));
  constexpr int Designs = 8;
  for (int i = 0; i < Designs; ++i)
  {
    scene.Objects.push_back(SatelliteDesign(rng));
  }
  scene.Instances.resize(1 + std::max(0, satellites));
  for (int i = 0; i < satellites; ++i)
  {
    scene.Instances[i + 1].Object = 1 + static_cast<int32_t>(rng.Engine() % Designs);
    Orbit o;
    // A random orbital plane through the origin: U, V orthonormal and normal to it.
    const Vec3 n = rng.Direction();
    const Vec3 helper = std::fabs(n.x) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
    o.U = Normalized(Cross(n, helper));
    o.V = Cross(n, o.U);
    // Uniform density in the shell: radius^3 uniform between 1.2^3 and 2.5^3.
    o.Radius = std::cbrt(rng.Uniform(1.2 * 1.2 * 1.2, 2.5 * 2.5 * 2.5));
    o.Phase = rng.Uniform(0, 2 * Pi);
    o.Speed = std::pow(o.Radius, -1.5); // Kepler: one radian per unit time at radius 1
    o.Scale = rng.Uniform(0.02, 0.04);
    scene.Orbits.push_back(o);
  }
  scene.SetTime(0);
  return scene;
}
}
