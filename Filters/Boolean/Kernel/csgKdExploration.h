// SPDX-License-Identifier: BSD-3-Clause
#ifndef csgKdExploration_h
#define csgKdExploration_h

#include "csgBooleanFunction.h"
#include "csgKdCell.h"
#include "csgTopologyPass.h"

#include <atomic>
#include <vector>

namespace csg
{
struct KdExplorationOptions
{
  int LeafSize = 20;               // F_max
  int ParallelThreshold = 80;      // cells with fewer facets are explored sequentially
  int ParallelSplitSize = 1 << 15; // cells with more facets split with a parallel loop
  int MaxDepth = 60;
  int MaxStalledSplits = 3;
};

/**
 * KDVERTICES (QuickCSG Fig. 11, §6-7): explores the cells that may hold output vertices,
 * splitting in the middle of the largest extent, pruning cells where f(I(c)) is decided,
 * copying the vertices of the one undecided input, running CSGVERTICES in small cells. Tasks
 * go to oneTBB's work-stealing scheduler above `ParallelThreshold` facets.
 * Returns one buffer per worker that found something. `processedFacets` grows as cells finish
 * (for progress); the exploration stops early once `abort` is set.
 */
std::vector<ExplorationBuffers> ExploreKd(const Topology& topology, const BooleanFunction& f,
  const KdExplorationOptions& options, std::atomic<int64_t>& processedFacets,
  const std::atomic<bool>& abort);
}

#endif
