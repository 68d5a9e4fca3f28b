// SPDX-License-Identifier: BSD-3-Clause
#ifndef csgShellSplit_h
#define csgShellSplit_h

#include "csgBooleanFunction.h"
#include "csgInputShells.h"
#include "csgMesh.h"
#include "csgTopologyPass.h"

#include <cstdint>
#include <memory>
#include <vector>

namespace csg
{
/**
 * Inputs whose shells cross each other (none crossing itself, as when a model is exported as
 * overlapping bodies), each shell taken as an input of its own. An input's winding number is
 * the sum of its shells': with p_j the indicators of its outward shells and n_k those of its
 * K inside-out ones turned outward, the positive rule w > 0 is
 * atleast(K + 1, p_1, ..., ~n_1, ...), which ShellFunction evaluates under the boolean
 * function of the original inputs. Shells of no volume bound nothing and are left out.
 */
struct ShellSplit
{
  std::vector<Mesh> Inputs;                  // the inputs again, split ones shell by shell
  std::vector<int32_t> Original;             // per input of the split: the input it is part of
  std::vector<uint8_t> Flipped;              // per input of the split: an inside-out shell turned
  std::vector<uint8_t> Rounded;              // per input of the split: NaryBooleanOptions's flag
  std::vector<std::vector<int64_t>> Cells;   // per input of the split, per facet: original cell
  std::unique_ptr<BooleanFunction> Function; // over the split's inputs
};

/** The split of the topology's inputs that `shells` found crossing (ClassifyShells), in input
 * coordinates (the topology's facets, already split where not planar and convex), `f` their
 * function, `rounded` per original input. Inputs left with no shell are an error (empty
 * Inputs). */
ShellSplit SplitCrossingShells(const Topology& topology, const InputShells& shells,
  const BooleanFunction& f, const std::vector<uint8_t>& rounded);
}

#endif
