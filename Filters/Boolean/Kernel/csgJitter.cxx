// SPDX-License-Identifier: BSD-3-Clause
#include "csgJitter.h"

#include <random>

namespace csg
{
namespace
{
// Own mapping from the engine's bits so results do not depend on the standard library.
double Uniform(std::mt19937_64& engine)
{
  return static_cast<double>(engine() >> 11) * (1.0 / 9007199254740992.0);
}

double Gaussian(std::mt19937_64& engine)
{
  const double u = 1.0 - Uniform(engine), v = Uniform(engine);
  return std::sqrt(-2.0 * std::log(u)) * std::cos(6.283185307179586 * v);
}
}

Jitter MakeJitter(bool enabled, uint64_t seed, int numberOfMeshes, const Box& bounds)
{
  Jitter jitter;
  jitter.Translations.assign(numberOfMeshes, Vec3());
  if (!enabled || bounds.Empty())
  {
    return jitter;
  }
  std::mt19937_64 engine(seed ^ 0x9e3779b97f4a7c15ull);
  // A uniformly random rotation from a normalised Gaussian quaternion.
  double q[4];
  double norm = 0;
  for (double& c : q)
  {
    c = Gaussian(engine);
    norm += c * c;
  }
  norm = std::sqrt(norm);
  const double w = q[0] / norm, x = q[1] / norm, y = q[2] / norm, z = q[3] / norm;
  const double r[3][3] = { { 1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y) },
    { 2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x) },
    { 2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y) } };
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      jitter.Rotation[i][j] = r[i][j];
    }
  }
  jitter.Center = bounds.Center();
  const double scale = 1e-7 * bounds.Diagonal();
  for (Vec3& t : jitter.Translations)
  {
    // One draw per statement (the order of a call's arguments is the compiler's): z, y, x.
    const double dz = scale * (2 * Uniform(engine) - 1);
    const double dy = scale * (2 * Uniform(engine) - 1);
    const double dx = scale * (2 * Uniform(engine) - 1);
    t = Vec3(dx, dy, dz);
  }
  return jitter;
}
}
