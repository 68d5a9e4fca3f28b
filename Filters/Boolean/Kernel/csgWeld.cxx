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
  // Sorted corners, their orientation (the parity of the sort) and the polygon: fins are two
  // triangles on the same corners turning opposite ways. Two turning the same way are two
  // sheets of one orientation, which cancel nothing.
  std::vector<std::array<int64_t, 5>> triangles;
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
      const int64_t a = ids[begin], b = ids[begin + 1], c = ids[begin + 2];
      // (a, b, c) is an even rotation of its sorted order when it starts at the smallest
      // corner and goes up, or any rotation of that.
      const bool even = (a < b) + (b < c) + (c < a) == 2;
      std::array<int64_t, 5> t{ a, b, c, even ? 0 : 1, f };
      std::sort(t.begin(), t.begin() + 3);
      triangles.push_back(t);
    }
  }
  std::sort(triangles.begin(), triangles.end());
  for (size_t first = 0, last = 0; first < triangles.size(); first = last)
  {
    size_t odd = first;
    while (last < triangles.size() && triangles[last][0] == triangles[first][0] &&
      triangles[last][1] == triangles[first][1] && triangles[last][2] == triangles[first][2])
    {
      odd += triangles[last][3] == 0;
      ++last;
    }
    // [first, odd) turn one way, [odd, last) the other: pair them off.
    for (size_t i = first, j = odd; i < odd && j < last; ++i, ++j)
    {
      keep[triangles[i][4]] = keep[triangles[j][4]] = 0;
    }
  }
  DropFlatComponents(points, offsets, ids, keep);
  return merged;
}
}
