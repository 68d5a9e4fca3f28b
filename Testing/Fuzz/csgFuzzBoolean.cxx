// SPDX-License-Identifier: BSD-3-Clause
// The n-ary boolean kernel on boxes with integer corners on a small grid (faces of different
// inputs on common planes, edges and corners: the degenerate cases) under a random
// expression: the result must be closed with the volume of the unit cells the function holds
// (csgGridBoxCheck.h).
//
// Input bytes: one unused (it chose the kernel when there were two; kept so that the corpus
// still decodes), number of boxes, six corner coordinates a box, then the expression tree.
#include "csgFuzzCheck.h"
#include "csgGridBoxCheck.h"

#include <tbb/global_control.h>

#include <cstddef>
#include <cstdint>

namespace
{
constexpr int Grid = 5; // corners in 0..Grid
constexpr int MaxBoxes = 6;
constexpr int MaxDepth = 4; // of the expression tree

class Bytes
{
public:
  Bytes(const uint8_t* data, size_t size)
    : Data(data)
    , Size(size)
  {
  }
  int Next() { return this->At < this->Size ? this->Data[this->At++] : 0; }

private:
  const uint8_t* Data;
  size_t Size;
  size_t At = 0;
};

// An expression over `boxes` inputs: operators and ranges of the grammar, nested.
std::string Expression(Bytes& bytes, int boxes, int depth)
{
  const int kind = depth >= MaxDepth ? 0 : bytes.Next() % 8;
  const std::string input = std::to_string(bytes.Next() % boxes);
  const char* binary[] = { " | ", " & ", " - ", " ^ " };
  switch (kind)
  {
    case 0:
    case 1:
      return input;
    case 2:
      return "~(" + Expression(bytes, boxes, depth + 1) + ")";
    case 3:
      return "atleast(" + std::to_string(1 + bytes.Next() % boxes) + ", 0.." +
        std::to_string(boxes - 1) + ")";
    default:
      return "(" + Expression(bytes, boxes, depth + 1) + binary[kind - 4] +
        Expression(bytes, boxes, depth + 1) + ")";
  }
}
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  // One thread: on small inputs TBB's workers would spend most of the time waiting for work
  // (-fork=N runs N processes for throughput).
  static const tbb::global_control serial(tbb::global_control::max_allowed_parallelism, 1);
  Bytes bytes(data, size);
  bytes.Next(); // the unused byte
  const int boxes = 2 + bytes.Next() % (MaxBoxes - 1);
  csgtest::Boxes corners(boxes);
  for (auto& b : corners)
  {
    for (int axis = 0; axis < 3; ++axis)
    {
      const int lo = bytes.Next() % Grid, extent = 1 + bytes.Next() % (Grid - lo);
      b[axis] = lo;
      b[axis + 3] = lo + extent;
    }
  }
  const std::string expression = Expression(bytes, boxes, 0);
  csg::ParseError error;
  const auto f = csg::BooleanFunction::Parse(expression, boxes, &error);
  csgfuzz::Require(f != nullptr, "the generated expression parses: " + expression);
  if (f->Evaluate(csg::IndicatorVector(boxes)))
  {
    return 0; // true outside every input: unbounded, refused by the kernel
  }
  double seconds = 0;
  csgfuzz::Require(
    csgtest::ExactAndClosed("fuzz", corners, expression, false, 1e-9, 1e-12, seconds),
    "closed with the cells' volume: " + expression);
  return 0;
}
