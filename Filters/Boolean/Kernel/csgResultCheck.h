// SPDX-License-Identifier: BSD-3-Clause
#ifndef csgResultCheck_h
#define csgResultCheck_h

#include <cstdint>
#include <string>
#include <vector>

namespace csg
{
/**
 * The one self-check of a boolean's result: closed and consistently oriented, i.e. every
 * directed edge walked as often as its reverse (solids that touch along an edge walk it
 * several times each way, which is allowed). Polygons are `offsets`/`ids` over point ids
 * below `numberOfPoints`. Returns an empty string when the surface passes, else what is
 * wrong, naming one offending edge.
 */
std::string CheckClosedOriented(
  int64_t numberOfPoints, const std::vector<int64_t>& offsets, const std::vector<int64_t>& ids);
}

#endif
