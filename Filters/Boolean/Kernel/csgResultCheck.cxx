// SPDX-License-Identifier: BSD-3-Clause
#include "csgResultCheck.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <numeric>

namespace csg
{
namespace
{
/** An edge use filed under its lower end point. */
struct EdgeUse
{
  int64_t High;
  bool Forward; // walked from the lower end point to the higher
  bool operator<(const EdgeUse& o) const
  {
    return High != o.High ? High < o.High : Forward < o.Forward;
  }
};
}

std::string CheckClosedOriented(
  int64_t numberOfPoints, const std::vector<int64_t>& offsets, const std::vector<int64_t>& ids)
{
  const int64_t polygons = static_cast<int64_t>(offsets.size()) - 1;
  // Uses bucketed by their lower end point (count, scan, fill): each edge's uses meet in
  // one small bucket, sorted on its own, in O(E) over all.
  std::vector<int64_t> start(numberOfPoints + 1, 0);
  auto forEachEdge = [&](auto&& visit) {
    for (int64_t p = 0; p < polygons; ++p)
    {
      for (int64_t c = offsets[p]; c < offsets[p + 1]; ++c)
      {
        visit(ids[c], ids[c + 1 < offsets[p + 1] ? c + 1 : offsets[p]]);
      }
    }
  };
  for (int64_t id : ids)
  {
    if (id < 0 || id >= numberOfPoints)
    {
      return "a polygon refers to point " + std::to_string(id) + " of " +
        std::to_string(numberOfPoints);
    }
  }
  forEachEdge([&](int64_t a, int64_t b) { ++start[std::min(a, b) + 1]; });
  std::partial_sum(start.begin(), start.end(), start.begin());
  std::vector<EdgeUse> uses(ids.size());
  std::vector<int64_t> fill(start.begin(), start.end() - 1);
  forEachEdge([&](int64_t a, int64_t b) {
    uses[fill[std::min(a, b)]++] = { std::max(a, b), a < b };
  });

  tbb::parallel_for(tbb::blocked_range<int64_t>(0, numberOfPoints, 4096),
    [&](const tbb::blocked_range<int64_t>& r) {
      for (int64_t low = r.begin(); low < r.end(); ++low)
      {
        std::sort(uses.begin() + start[low], uses.begin() + start[low + 1]);
      }
    });
  // In order, so the edge named is the lowest bad one whatever the thread count.
  for (int64_t low = 0; low < numberOfPoints; ++low)
  {
    const auto begin = uses.begin() + start[low], end = uses.begin() + start[low + 1];
    for (auto first = begin; first != end;)
    {
      auto last = first;
      int64_t forward = 0;
      while (last != end && last->High == first->High)
      {
        forward += last->Forward;
        ++last;
      }
      const int64_t backward = (last - first) - forward;
      if (low == first->High)
      {
        return "a polygon repeats point " + std::to_string(low);
      }
      if (forward != backward)
      {
        return "the edge between points " + std::to_string(low) + " and " +
          std::to_string(first->High) + " is walked " + std::to_string(forward) +
          " time(s) one way and " + std::to_string(backward) + " the other";
      }
      first = last;
    }
  }
  return std::string();
}
}
