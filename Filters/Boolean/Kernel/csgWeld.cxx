// SPDX-License-Identifier: BSD-3-Clause
#include "csgWeld.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

#include <tbb/parallel_sort.h>

namespace csg
{
namespace
{
int64_t Find(std::vector<int64_t>& parent, int64_t x)
{
  while (parent[x] != x)
  {
    x = parent[x] = parent[parent[x]];
  }
  return x;
}

/** A connected component that encloses no volume (a sliver between coincident surfaces, now
 * collapsed) is no part of a regularized result. */
void DropFlatComponents(const std::vector<double>& points, const std::vector<int64_t>& offsets,
  const std::vector<int64_t>& ids, std::vector<uint8_t>& keep)
{
  const int64_t n = static_cast<int64_t>(points.size() / 3);
  std::vector<int64_t> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  const int64_t polygons = static_cast<int64_t>(offsets.size()) - 1;
  for (int64_t f = 0; f < polygons; ++f)
  {
    for (int64_t k = offsets[f] + 1; keep[f] && k < offsets[f + 1]; ++k)
    {
      parent[Find(parent, ids[k])] = Find(parent, ids[offsets[f]]);
    }
  }
  std::vector<double> volume(n, 0.0), lo(3 * n, HUGE_VAL), hi(3 * n, -HUGE_VAL);
  for (int64_t f = 0; f < polygons; ++f)
  {
    if (!keep[f])
    {
      continue;
    }
    const int64_t root = Find(parent, ids[offsets[f]]);
    const double* a = &points[3 * ids[offsets[f]]];
    for (int64_t k = offsets[f]; k < offsets[f + 1]; ++k)
    {
      const double* p = &points[3 * ids[k]];
      for (int c = 0; c < 3; ++c)
      {
        lo[3 * root + c] = std::min(lo[3 * root + c], p[c]);
        hi[3 * root + c] = std::max(hi[3 * root + c], p[c]);
      }
      if (k > offsets[f] && k + 1 < offsets[f + 1])
      {
        const double* b = p;
        const double* c = &points[3 * ids[k + 1]];
        volume[root] += a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
          a[2] * (b[0] * c[1] - b[1] * c[0]);
      }
    }
  }
  for (int64_t f = 0; f < polygons; ++f)
  {
    if (keep[f])
    {
      const int64_t root = Find(parent, ids[offsets[f]]);
      const double dx = hi[3 * root] - lo[3 * root], dy = hi[3 * root + 1] - lo[3 * root + 1],
                   dz = hi[3 * root + 2] - lo[3 * root + 2];
      const double diagonal = std::sqrt(dx * dx + dy * dy + dz * dz);
      keep[f] = std::fabs(volume[root] / 6.0) > 1e-9 * diagonal * diagonal * diagonal;
    }
  }
}
}

int64_t Weld(std::vector<double>& points, const std::vector<int64_t>& offsets,
  std::vector<int64_t>& ids, double tolerance, std::vector<uint8_t>& keep)
{
  const int64_t n = static_cast<int64_t>(points.size() / 3);
  const int64_t polygons = static_cast<int64_t>(offsets.size()) - 1;
  keep.assign(polygons, 1);

  // Sweep along x: only points within `tolerance` in x can merge.
  std::vector<int64_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  // A total order (ties by index), so the parallel sort does not depend on the thread count.
  tbb::parallel_sort(order.begin(), order.end(), [&](int64_t a, int64_t b) {
    return points[3 * a] < points[3 * b] || (points[3 * a] == points[3 * b] && a < b);
  });
  std::vector<int64_t> target(n);
  std::iota(target.begin(), target.end(), 0);
  int64_t merged = 0;
  for (int64_t i = 0; i < n; ++i)
  {
    const int64_t a = order[i];
    for (int64_t j = i - 1; j >= 0 && points[3 * a] - points[3 * order[j]] <= tolerance; --j)
    {
      const int64_t b = order[j];
      if (target[b] == b && std::fabs(points[3 * a + 1] - points[3 * b + 1]) <= tolerance &&
        std::fabs(points[3 * a + 2] - points[3 * b + 2]) <= tolerance)
      {
        target[a] = b;
        ++merged;
        break;
      }
    }
  }
  if (merged == 0)
  {
    return 0;
  }

  // Renumber, drop repeated corners, then polygons left without area.
  std::vector<int64_t> renumber(n, -1);
  std::vector<double> kept;
  kept.reserve(3 * static_cast<size_t>(n));
  for (int64_t p = 0; p < n; ++p)
  {
    if (target[p] == p)
    {
      renumber[p] = static_cast<int64_t>(kept.size() / 3);
      kept.insert(kept.end(), { points[3 * p], points[3 * p + 1], points[3 * p + 2] });
    }
  }
  for (int64_t& id : ids)
  {
    id = renumber[target[id]];
  }
  points.swap(kept);
  std::vector<std::array<int64_t, 4>> triangles; // sorted corners + polygon, for fins
  for (int64_t f = 0; f < polygons; ++f)
  {
    const int64_t begin = offsets[f], end = offsets[f + 1];
    int64_t distinct = 0;
    for (int64_t k = begin; k < end; ++k)
    {
      distinct += ids[k] != ids[k + 1 < end ? k + 1 : begin];
    }
    if (distinct < 3)
    {
      keep[f] = 0;
    }
    else if (end - begin == 3)
    {
      std::array<int64_t, 4> t{ ids[begin], ids[begin + 1], ids[begin + 2], f };
      std::sort(t.begin(), t.begin() + 3);
      triangles.push_back(t);
    }
  }
  std::sort(triangles.begin(), triangles.end());
  for (size_t k = 0; k + 1 < triangles.size(); ++k)
  {
    const auto &s = triangles[k], &t = triangles[k + 1];
    if (s[0] == t[0] && s[1] == t[1] && s[2] == t[2] && keep[s[3]] && keep[t[3]])
    {
      keep[s[3]] = keep[t[3]] = 0;
      ++k;
    }
  }
  DropFlatComponents(points, offsets, ids, keep);
  return merged;
}
}
