// SPDX-License-Identifier: BSD-3-Clause
#ifndef csgLooplets_h
#define csgLooplets_h

#include "csgBooleanFunction.h"
#include "csgKdCell.h"
#include "csgTopologyPass.h"

#include <algorithm>
#include <vector>

namespace csg
{
/**
 * f around one vertex: the bits of the other inputs fixed by the vertex's indicator vector, a
 * table of f over the bits of the vertex's own one, two or three inputs. isFinal fills it; the
 * looplets then classify their sectors without evaluating f again.
 */
class LocalFunction
{
public:
  /** Bit c of `values` is f where own input `inputs[k]` has bit (c >> k) & 1. */
  LocalFunction(const int* inputs, int count, uint8_t values)
    : Count(count)
    , Values(values)
  {
    std::copy(inputs, inputs + count, this->Inputs);
  }
  /** Sets the bit of own input `input`. */
  void Set(int input, bool value)
  {
    for (int k = 0; k < this->Count; ++k)
    {
      if (this->Inputs[k] == input)
      {
        this->Code = static_cast<uint8_t>(value ? this->Code | (1 << k) : this->Code & ~(1 << k));
      }
    }
  }
  bool Evaluate() const { return (this->Values >> this->Code) & 1; }

private:
  int Inputs[3] = { -1, -1, -1 };
  int Count;
  uint8_t Values;
  uint8_t Code = 0;
};

/**
 * Looplets of a final vertex (QuickCSG §5.2-5.4). In the plane of each facet through the vertex
 * the lines through it cut the facet's neighbourhood into sectors; each sector is classified
 * just above and just below the facet with `f`, bits of the vertex's own inputs set by the side
 * of the sector. A run of sectors kept with one orientation gives one looplet, so the paper's
 * first-, second- and third-order tables (convex, concave and straight-through looplets) come
 * out of one rule.
 */
void GenerateLooplets(const Topology& topology, const OutputVertex& vertex, int32_t vertexIndex,
  LocalFunction& f, LoopletList& looplets);
}

#endif
