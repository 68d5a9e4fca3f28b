// SPDX-License-Identifier: BSD-3-Clause
// Random primitives, transforms and trees for the CSG tree kernel tests: every primitive
// type, general affine transforms (rotations, anisotropic scales, mirrors), and random,
// left-deep and right-deep trees over the three operations. One draw per full expression:
// the order in which a call's arguments or an operator's operands are evaluated is
// unspecified (GCC and Clang differ), so two draws in one would give different scenes.
#ifndef csgRandomScene_h
#define csgRandomScene_h

#include "csgMeshLeaf.h"
#include "csgScene.h"
#include "csgTestRandom.h"

#include <cmath>
#include <random>
#include <vector>

namespace csgtest
{
using csg::Vec3;

inline Vec3 UniformPoint(std::mt19937_64& rng, double lo, double hi)
{
  return { Uniform(rng, lo, hi), Uniform(rng, lo, hi), Uniform(rng, lo, hi) };
}

inline Vec3 UnitVector(std::mt19937_64& rng)
{
  const double x = Normal(rng), y = Normal(rng), z = Normal(rng);
  return csg::Normalized(Vec3(x, y, z));
}

/** A random direction with a length uniform in [lo, hi). */
inline Vec3 RandomVector(std::mt19937_64& rng, double lo, double hi)
{
  const double length = Uniform(rng, lo, hi);
  return length * UnitVector(rng);
}

/** Random rotation (unit quaternion) as a 3x3 row-major matrix. */
inline void RandomRotation(std::mt19937_64& rng, double r[9])
{
  double q[4];
  for (double& c : q)
  {
    c = Normal(rng);
  }
  const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  const double w = q[0] / n, x = q[1] / n, y = q[2] / n, z = q[3] / n;
  const double m[9] = { 1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y),
    2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x), 2 * (x * z - w * y),
    2 * (y * z + w * x), 1 - 2 * (x * x + y * y) };
  for (int i = 0; i < 9; ++i)
  {
    r[i] = m[i];
  }
}

/** Rotation x anisotropic scale (sometimes mirrored) x rotation, plus a translation. */
inline void RandomTransform(std::mt19937_64& rng, csg::Primitive& p)
{
  double a[9], b[9];
  RandomRotation(rng, a);
  RandomRotation(rng, b);
  double s[3];
  for (double& si : s)
  {
    const double magnitude = Uniform(rng, 0.6, 1.6);
    si = Uniform(rng) < 0.15 ? -magnitude : magnitude;
  }
  double m[16] = { 0 };
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      for (int k = 0; k < 3; ++k)
      {
        m[4 * i + j] += a[3 * i + k] * s[k] * b[3 * k + j];
      }
    }
    m[4 * i + 3] = Uniform(rng, -0.4, 0.4);
  }
  m[15] = 1;
  csg::SetTransform(p, m);
}

inline csg::Primitive RandomPrimitive(std::mt19937_64& rng, csg::PrimitiveType type)
{
  const Vec3 c = UniformPoint(rng, -1, 1);
  csg::Primitive p;
  switch (type)
  {
    case csg::PrimitiveType::Sphere:
      p = csg::MakeSphere(c, Uniform(rng, 0.15, 0.7));
      break;
    case csg::PrimitiveType::Box:
    {
      const Vec3 h = UniformPoint(rng, 0.1, 0.6);
      p = csg::MakeBox(c - h, c + h);
      break;
    }
    case csg::PrimitiveType::Cylinder:
    {
      const Vec3 axis = RandomVector(rng, 0.2, 1.2);
      p = csg::MakeCylinder(c, c + axis, Uniform(rng, 0.1, 0.5));
      break;
    }
    case csg::PrimitiveType::Cone:
    {
      // Sometimes pointed: one radius zero.
      const double pointed = Uniform(rng, 0, 1);
      const double r0 = pointed < 0.2 ? 0 : Uniform(rng, 0.05, 0.5);
      const double r1 = pointed > 0.8 ? 0 : Uniform(rng, 0.05, 0.5);
      const Vec3 axis = RandomVector(rng, 0.2, 1.2);
      p = csg::MakeCone(c, c + axis, r0, r1);
      break;
    }
    case csg::PrimitiveType::Torus:
    {
      const double major = Uniform(rng, 0.3, 0.7);
      const Vec3 axis = RandomVector(rng, 0.5, 2);
      p = csg::MakeTorus(c, axis, major, Uniform(rng, 0.05, 0.8) * major);
      break;
    }
    case csg::PrimitiveType::Halfspace:
    {
      p = csg::MakeHalfspace(c, RandomVector(rng, 0.5, 2));
      break;
    }
    case csg::PrimitiveType::Mesh:
    {
      // An octahedron: its corners on the axes at random distances.
      csg::Mesh m;
      for (int k = 0; k < 6; ++k)
      {
        Vec3 corner = c;
        corner[k / 2] += (k % 2 ? 1 : -1) * Uniform(rng, 0.1, 0.6);
        m.AddPoint(corner.x, corner.y, corner.z);
      }
      for (int k = 0; k < 8; ++k)
      {
        const int x = k & 1, y = 2 + (k >> 1 & 1), z = 4 + (k >> 2 & 1);
        // Counter-clockwise from outside: x, y, z make a right-handed turn in octant k iff
        // an even number of the three are negative.
        if ((x + y + z) % 2 == 1)
          m.AddFacet({ x, y, z });
        else
          m.AddFacet({ x, z, y });
      }
      p = csg::MakeMesh(csg::MeshLeaf::Make(std::move(m), nullptr));
      break;
    }
  }
  if (Uniform(rng, 0, 1) < 0.5)
  {
    RandomTransform(rng, p);
  }
  return p;
}

/** Any finite type; a halfspace with the given probability. */
inline csg::Primitive RandomPrimitive(std::mt19937_64& rng, double halfspaceProbability)
{
  if (Uniform(rng, 0, 1) < halfspaceProbability)
  {
    return RandomPrimitive(rng, csg::PrimitiveType::Halfspace);
  }
  return RandomPrimitive(rng, static_cast<csg::PrimitiveType>(Index(rng, 5)));
}

enum class TreeShape
{
  Random,
  LeftDeep,
  RightDeep
};

inline csg::NodeType RandomOperation(std::mt19937_64& rng)
{
  const double u = Uniform(rng, 0, 1);
  return u < 0.4 ? csg::NodeType::Union
                 : (u < 0.7 ? csg::NodeType::Intersection : csg::NodeType::Difference);
}

/** A finalized scene of n primitives made by `make`, one leaf each, combined in the given
 * shape. */
template <typename MakePrimitive>
csg::Scene RandomScene(std::mt19937_64& rng, int n, TreeShape shape, MakePrimitive make)
{
  csg::Scene scene;
  std::vector<int32_t> pool;
  for (int i = 0; i < n; ++i)
  {
    pool.push_back(scene.AddLeaf(scene.AddPrimitive(make(rng))));
  }
  if (shape == TreeShape::Random)
  {
    while (pool.size() > 1)
    {
      const size_t i = Index(rng, pool.size());
      std::swap(pool[i], pool.back());
      const int32_t a = pool.back();
      pool.pop_back();
      const size_t j = Index(rng, pool.size());
      pool[j] = scene.AddOperation(RandomOperation(rng), a, pool[j]);
    }
  }
  else
  {
    for (size_t i = 1; i < pool.size(); ++i)
    {
      pool[0] = shape == TreeShape::LeftDeep
        ? scene.AddOperation(RandomOperation(rng), pool[0], pool[i])
        : scene.AddOperation(RandomOperation(rng), pool[i], pool[0]);
    }
  }
  scene.Root = pool[0];
  scene.Finalize();
  return scene;
}

/** A finalized scene of n random primitives (halfspaces with the given probability). */
inline csg::Scene RandomScene(
  std::mt19937_64& rng, int n, TreeShape shape, double halfspaceProbability)
{
  return RandomScene(rng, n, shape, [halfspaceProbability](std::mt19937_64& r) {
    return RandomPrimitive(r, halfspaceProbability);
  });
}
}

#endif
