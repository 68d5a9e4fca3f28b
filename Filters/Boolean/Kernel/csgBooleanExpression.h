// SPDX-License-Identifier: BSD-3-Clause
// The syntax tree of a boolean expression (the grammar of csgBooleanFunction.h), which
// csgBooleanFunction compiles into its word-parallel program.
#ifndef csgBooleanExpression_h
#define csgBooleanExpression_h

#include "csgBooleanFunction.h"

#include <cstdint>
#include <string>
#include <vector>

namespace csg
{
namespace expression
{
enum class Kind : uint8_t
{
  Input,
  Not,
  And,
  Or,
  Difference,
  Xor,
  Union,           // n-Union, eq. (3)
  Intersection,    // n-Intersection, eq. (2)
  MutualExclusion, // eq. (4)
  MinK             // in k or more solids, eq. (5)
};

struct Node
{
  Kind Type = Kind::Input;
  int Position = 0;          // 0-based offset of the node's text, for errors found after parsing
  int Input = 0;             // Kind::Input
  int K = 0;                 // Kind::MinK
  std::vector<int> Operands; // sub-expressions; always created before this node
  std::vector<int> Inputs;   // n-ary kinds: the sorted inputs given as indices or ranges
};

/** The error at 0-based `position` of the text (ParseError counts columns from 1). */
ParseError Error(size_t position, std::string message);

/** The function's name in an expression: union, intersection, xor or atleast. */
const char* FunctionName(Kind kind);

/** &, |, - and ^. */
bool IsBinary(Kind kind);

/**
 * Parses `text` over inputs 0 .. numberOfInputs - 1 into `nodes`, each node after its
 * operands, and returns the root's index; throws ParseError.
 */
int Parse(const std::string& text, int numberOfInputs, std::vector<Node>& nodes);
}
}

#endif
