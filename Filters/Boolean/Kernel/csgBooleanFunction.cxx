// SPDX-License-Identifier: BSD-3-Clause
// Boolean functions of n inputs (QuickCSG §3.2) and their ternary extension over KD cells (§6.1).
// An expression is parsed into a tree (kept for ToString), then compiled to a flat post-order
// program over a stack of bits held in one machine word; n-ary set functions become bit masks,
// so each evaluates with a few word operations whatever the number of inputs it covers.
#include "csgBooleanFunction.h"

#include "csgBooleanExpression.h"

#include <algorithm>
#include <utility>

namespace csg
{
namespace
{
int WordsFor(int numberOfInputs)
{
  return std::max(1, (numberOfInputs + 63) / 64);
}
}

IndicatorVector::IndicatorVector(int numberOfInputs)
  : NumberOfWords(WordsFor(numberOfInputs))
{
  if (this->NumberOfWords > 1)
  {
    this->Heap.assign(this->NumberOfWords, 0);
  }
}

namespace
{
using namespace expression;

// The builtin only where it is one instruction: elsewhere GCC calls a library routine, slower
// than this inline bit-slicing count.
int PopCount(uint64_t w)
{
#if defined(__GNUC__) && (defined(__POPCNT__) || defined(__aarch64__))
  return __builtin_popcountll(w);
#else
  w = w - ((w >> 1) & 0x5555555555555555ull);
  w = (w & 0x3333333333333333ull) + ((w >> 2) & 0x3333333333333333ull);
  w = (w + (w >> 4)) & 0x0f0f0f0f0f0f0f0full;
  return static_cast<int>((w * 0x0101010101010101ull) >> 56);
#endif
}

// Each instruction computes one value v from its source, then either pushes v or combines it
// with the top t of the stack: the result is bit ((t << 1) | v) of its 4-bit truth table.
// Complements fold into tables and leaves combine in place, so `union(..)-union(..)` is two
// instructions. The stack is one word of bits, top at bit 0.
enum class Source : uint8_t
{
  Input,
  Union,
  Intersection,
  MutualExclusion,
  MinK, // counts its mask and the Popped sub-expression results on top of the stack
  Top   // pops the top of the stack: combines two sub-expression results
};

enum Table : uint8_t
{
  Identity = 0xA, // v
  AndTable = 0x8,
  OrTable = 0xE,
  XorTable = 0x6,
  TopAndNotValue = 0x4, // t & ~v
  ValueAndNotTop = 0x2  // v & ~t
};

struct Instruction
{
  Source From = Source::Input;
  uint8_t Push = 1; // 1: push the result; the top then reads 0 and tables ignore it
  uint8_t Table = Identity;
  int Input = 0;  // Source::Input
  int Mask = 0;   // set sources: offset of the set's mask words
  int K = 0;      // Source::MinK
  int Popped = 0; // results it takes from the stack: MinK's sub-expressions, 1 for Top
  int Arity = 0;  // Source::MinK: inputs in the mask plus Popped
};

constexpr int StackCapacity = 64;

uint64_t LowBits(int count)
{
  return count >= 64 ? ~uint64_t(0) : (uint64_t(1) << count) - 1;
}

uint64_t Pop(uint64_t stack, int count)
{
  return count >= 64 ? 0 : stack >> count;
}

// outer(t, inner(v)), where inner is the table of a pushing instruction (it ignores t).
uint8_t Compose(uint8_t outer, uint8_t inner)
{
  uint8_t table = 0;
  for (int index = 0; index < 4; ++index)
  {
    const int value = (inner >> (index & 1)) & 1;
    table |= ((outer >> ((index & 2) | value)) & 1) << index;
  }
  return table;
}

// Kleene extension of a truth table: the result is known when all completions of the unknown
// operands agree. An operand is (isOne, isZero), neither when unknown.
void Kleene(uint8_t table, uint64_t topOne, uint64_t topZero, uint64_t valueOne, uint64_t valueZero,
  uint64_t& isOne, uint64_t& isZero)
{
  const uint64_t value = (valueOne ? 0 : 1) | (valueZero ? 0 : 2); // which v are possible
  const uint64_t reachable = (topOne ? 0 : value) | (topZero ? 0 : value << 2);
  const bool canBeOne = (table & reachable) != 0;
  const bool canBeZero = (~table & reachable & 0xF) != 0;
  isOne = canBeOne && !canBeZero;
  isZero = canBeZero && !canBeOne;
}

template <typename WordOp>
uint64_t OrOfWords(int words, WordOp op)
{
  uint64_t any = 0;
  for (int w = 0; w < words; ++w)
  {
    any |= op(w);
  }
  return any;
}

template <typename WordOp>
int CountOfWords(int words, WordOp op)
{
  int count = 0;
  for (int w = 0; w < words; ++w)
  {
    count += PopCount(op(w));
  }
  return count;
}

// Compiles the tree into a post-order program and its set masks.
class Compiler
{
public:
  Compiler(const std::vector<Node>& nodes, int numberOfWords)
    : Nodes(nodes)
    , NumberOfWords(numberOfWords)
    , Weight(nodes.size())
  {
    // Sethi-Ullman numbering: operands are commutative (tables swap), so the heavier one goes
    // first and the stack only grows with balanced subtrees and atleast's sub-expressions.
    for (size_t i = 0; i < nodes.size(); ++i)
    {
      const std::vector<int> operands = this->ByWeight(nodes[i]);
      int weight = 1;
      for (size_t j = 0; j < operands.size(); ++j)
      {
        const int w = this->Weight[operands[j]];
        weight = nodes[i].Type == Kind::MinK ? std::max(weight, w + static_cast<int>(j))
          : j == 0                           ? w
                                             : std::max(weight, w == weight ? w + 1 : w);
      }
      this->Weight[i] = weight;
    }
  }

  std::vector<Instruction> Program;
  std::vector<uint64_t> Masks;

  void Compile(int root)
  {
    this->Emit(root);
    int height = 0;
    for (size_t i = 0; i < this->Program.size(); ++i)
    {
      height += this->Program[i].Push - this->Program[i].Popped;
      if (height > StackCapacity)
      {
        throw Error(this->Positions[i],
          "expression too complex: it needs more than " + std::to_string(StackCapacity) +
            " evaluation stack slots (atleast over too many sub-expressions?)");
      }
    }
  }

private:
  const std::vector<Node>& Nodes;
  const int NumberOfWords;
  std::vector<int> Weight;
  std::vector<int> Positions; // per instruction: its node's text, for the stack overflow error

  std::vector<int> ByWeight(const Node& node) const
  {
    std::vector<int> operands = node.Operands;
    std::stable_sort(operands.begin(), operands.end(),
      [this](int a, int b) { return this->Weight[a] > this->Weight[b]; });
    return operands;
  }

  void Append(Instruction instruction, const Node& node, const std::vector<int>& inputs)
  {
    if (instruction.From != Source::Input && instruction.From != Source::Top)
    {
      instruction.Mask = static_cast<int>(this->Masks.size());
      this->Masks.resize(this->Masks.size() + this->NumberOfWords, 0);
      for (int i : inputs)
      {
        this->Masks[instruction.Mask + (i >> 6)] |= uint64_t(1) << (i & 63);
      }
    }
    this->Program.push_back(instruction);
    this->Positions.push_back(node.Position);
  }

  // Combines the value just computed into the one below it with `table`.
  void Fold(uint8_t table, const Node& node)
  {
    Instruction& last = this->Program.back();
    if (last.Push)
    {
      last.Push = 0;
      last.Table = Compose(table, last.Table);
      return;
    }
    Instruction top;
    top.From = Source::Top;
    top.Push = 0;
    top.Table = table;
    top.Popped = 1;
    this->Append(top, node, {});
  }

  // Leaves the node's value on top of the stack. Walks the chain of first operands of binary
  // nodes iteratively: a long left-associative chain would otherwise recurse per operator.
  void Emit(int index)
  {
    std::vector<int> chain;
    while (IsBinary(this->Nodes[index].Type))
    {
      chain.push_back(index);
      index = this->ByWeight(this->Nodes[index])[0];
    }
    this->EmitOperand(index);
    for (auto it = chain.rbegin(); it != chain.rend(); ++it)
    {
      const Node& node = this->Nodes[*it];
      const std::vector<int> operands = this->ByWeight(node);
      this->Emit(operands[1]);
      const bool leftFirst = operands[0] == node.Operands[0];
      this->Fold(node.Type == Kind::And ? AndTable
          : node.Type == Kind::Or       ? OrTable
          : node.Type == Kind::Xor      ? XorTable
          : leftFirst                   ? TopAndNotValue
                                        : ValueAndNotTop,
        node);
    }
  }

  void EmitOperand(int index)
  {
    const Node& node = this->Nodes[index];
    const std::vector<int> operands = this->ByWeight(node);
    Instruction leaf;
    switch (node.Type)
    {
      case Kind::Input:
        leaf.Input = node.Input;
        this->Append(leaf, node, {});
        return;
      case Kind::Not:
        this->Emit(operands[0]);
        this->Program.back().Table ^= 0xF;
        return;
      case Kind::MinK:
        for (int operand : operands)
        {
          this->Emit(operand);
        }
        leaf.From = Source::MinK;
        leaf.K = node.K;
        leaf.Popped = static_cast<int>(operands.size());
        leaf.Arity = static_cast<int>(node.Inputs.size() + operands.size());
        this->Append(leaf, node, node.Inputs);
        return;
      default:
        break;
    }
    // n-ary union, intersection, exclusion: fold operands pairwise, mask last.
    uint8_t table = XorTable;
    leaf.From = Source::MutualExclusion;
    if (node.Type == Kind::Intersection)
    {
      table = AndTable;
      leaf.From = Source::Intersection;
    }
    else if (node.Type == Kind::Union)
    {
      table = OrTable;
      leaf.From = Source::Union;
    }
    for (size_t j = 0; j < operands.size(); ++j)
    {
      this->Emit(operands[j]);
      if (j > 0)
      {
        this->Fold(table, node);
      }
    }
    if (!node.Inputs.empty())
    {
      this->Append(leaf, node, node.Inputs);
      if (!operands.empty())
      {
        this->Fold(table, node);
      }
    }
  }
};

class ExpressionFunction final : public BooleanFunction
{
public:
  ExpressionFunction(int numberOfInputs, std::vector<Node> nodes, int root)
    : Nodes(std::move(nodes))
    , Root(root)
    , NumberOfWords(WordsFor(numberOfInputs))
  {
    this->NumberOfInputs = numberOfInputs;
    Compiler compiler(this->Nodes, this->NumberOfWords);
    compiler.Compile(root);
    this->Program = std::move(compiler.Program);
    this->Masks = std::move(compiler.Masks);
  }

  bool Evaluate(const IndicatorVector& indicators) const override
  {
    return this->NumberOfWords == 1 ? this->Run<true>(indicators) : this->Run<false>(indicators);
  }

  Ternary EvaluateTernary(const TernaryVector& indicators) const override
  {
    return this->NumberOfWords == 1 ? this->RunTernary<true>(indicators)
                                    : this->RunTernary<false>(indicators);
  }

  std::string ToString() const override
  {
    std::string text;
    this->Print(this->Root, text);
    return text;
  }

private:
  std::vector<Node> Nodes;
  int Root;
  int NumberOfWords;
  std::vector<Instruction> Program;
  std::vector<uint64_t> Masks;

  template <bool SingleWord>
  bool Run(const IndicatorVector& indicators) const
  {
    const int words = SingleWord ? 1 : this->NumberOfWords;
    const uint64_t* in = indicators.Words();
    uint64_t stack = 0;
    for (const Instruction& instruction : this->Program)
    {
      const uint64_t* mask = this->Masks.data() + instruction.Mask;
      uint64_t value = 0;
      switch (instruction.From)
      {
        case Source::Input:
          value = (in[instruction.Input >> 6] >> (instruction.Input & 63)) & 1;
          break;
        case Source::Union:
          value = OrOfWords(words, [&](int w) { return mask[w] & in[w]; }) != 0;
          break;
        case Source::Intersection:
          value = OrOfWords(words, [&](int w) { return mask[w] & ~in[w]; }) == 0;
          break;
        case Source::MutualExclusion:
          value = CountOfWords(words, [&](int w) { return mask[w] & in[w]; }) & 1;
          break;
        case Source::MinK:
        {
          const int ones = CountOfWords(words, [&](int w) { return mask[w] & in[w]; }) +
            PopCount(stack & LowBits(instruction.Popped));
          stack = Pop(stack, instruction.Popped);
          value = ones >= instruction.K;
          break;
        }
        case Source::Top:
          value = stack & 1;
          stack >>= 1;
          break;
      }
      stack <<= instruction.Push;
      stack = (stack & ~uint64_t(1)) | ((instruction.Table >> (((stack & 1) << 1) | value)) & 1);
    }
    return stack & 1;
  }

  // Two parallel stacks: bit 0 of `ones` says "known 1", of `zeros` "known 0".
  template <bool SingleWord>
  Ternary RunTernary(const TernaryVector& indicators) const
  {
    const int words = SingleWord ? 1 : this->NumberOfWords;
    const uint64_t* known = indicators.Known.Words();
    const uint64_t* value = indicators.Value.Words();
    uint64_t ones = 0;
    uint64_t zeros = 0;
    for (const Instruction& instruction : this->Program)
    {
      const uint64_t* mask = this->Masks.data() + instruction.Mask;
      const auto one = [&](int w) { return mask[w] & known[w] & value[w]; };
      const auto zero = [&](int w) { return mask[w] & known[w] & ~value[w]; };
      uint64_t isOne = 0;
      uint64_t isZero = 0;
      switch (instruction.From)
      {
        case Source::Input:
        {
          const int i = instruction.Input;
          const uint64_t isKnown = (known[i >> 6] >> (i & 63)) & 1;
          const uint64_t isSet = (value[i >> 6] >> (i & 63)) & 1;
          isOne = isKnown & isSet;
          isZero = isKnown & ~isSet;
          break;
        }
        case Source::Union:
          isOne = OrOfWords(words, one) != 0;
          isZero = OrOfWords(words, [&](int w) { return mask[w] & ~zero(w); }) == 0;
          break;
        case Source::Intersection:
          isOne = OrOfWords(words, [&](int w) { return mask[w] & ~one(w); }) == 0;
          isZero = OrOfWords(words, zero) != 0;
          break;
        case Source::MutualExclusion:
        {
          const bool decided = OrOfWords(words, [&](int w) { return mask[w] & ~known[w]; }) == 0;
          const bool odd = CountOfWords(words, one) & 1;
          isOne = decided && odd;
          isZero = decided && !odd;
          break;
        }
        case Source::MinK:
        {
          const uint64_t popped = LowBits(instruction.Popped);
          const int known1 = CountOfWords(words, one) + PopCount(ones & popped);
          const int known0 = CountOfWords(words, zero) + PopCount(zeros & popped);
          ones = Pop(ones, instruction.Popped);
          zeros = Pop(zeros, instruction.Popped);
          isOne = known1 >= instruction.K;
          isZero = instruction.Arity - known0 < instruction.K;
          break;
        }
        case Source::Top:
          isOne = ones & 1;
          isZero = zeros & 1;
          ones >>= 1;
          zeros >>= 1;
          break;
      }
      ones <<= instruction.Push;
      zeros <<= instruction.Push;
      Kleene(instruction.Table, ones & 1, zeros & 1, isOne, isZero, isOne, isZero);
      ones = (ones & ~uint64_t(1)) | isOne;
      zeros = (zeros & ~uint64_t(1)) | isZero;
    }
    return (ones & 1) ? Ternary::True : (zeros & 1) ? Ternary::False : Ternary::Undecided;
  }

  // Or and difference bind loosest, then xor, and, complement; atoms bind tightest.
  static int Precedence(Kind type)
  {
    switch (type)
    {
      case Kind::Or:
      case Kind::Difference:
        return 0;
      case Kind::Xor:
        return 1;
      case Kind::And:
        return 2;
      case Kind::Not:
        return 3;
      default:
        return 4;
    }
  }

  // Parenthesized where it binds looser than `precedence`.
  void PrintOperand(int index, int precedence, std::string& out) const
  {
    const bool parenthesize = Precedence(this->Nodes[index].Type) < precedence;
    out += parenthesize ? "(" : "";
    this->Print(index, out);
    out += parenthesize ? ")" : "";
  }

  // Walks the chain of left operands iteratively, like Compiler::Emit.
  void Print(int index, std::string& out) const
  {
    std::vector<int> chain;
    while (IsBinary(this->Nodes[index].Type))
    {
      chain.push_back(index);
      index = this->Nodes[index].Operands[0];
    }
    // Left-associative: a left operand is parenthesized only where it binds looser, a right
    // operand also where it binds the same.
    const auto parenthesized = [&](size_t level) {
      const int left = level + 1 < chain.size() ? chain[level + 1] : index;
      return Precedence(this->Nodes[left].Type) < Precedence(this->Nodes[chain[level]].Type);
    };
    for (size_t level = 0; level < chain.size(); ++level)
    {
      out += parenthesized(level) ? "(" : "";
    }
    this->PrintAtom(index, out);
    for (size_t level = chain.size(); level-- > 0;)
    {
      const Node& node = this->Nodes[chain[level]];
      out += parenthesized(level) ? ")" : "";
      out += node.Type == Kind::And ? '&'
        : node.Type == Kind::Or     ? '|'
        : node.Type == Kind::Xor    ? '^'
                                    : '-';
      this->PrintOperand(node.Operands[1], Precedence(node.Type) + 1, out);
    }
  }
  // Inputs, complements and set functions.
  void PrintAtom(int index, std::string& out) const
  {
    const Node& node = this->Nodes[index];
    if (node.Type == Kind::Input)
    {
      out += std::to_string(node.Input);
      return;
    }
    if (node.Type == Kind::Not)
    {
      out += '~';
      this->PrintOperand(node.Operands[0], Precedence(Kind::Not), out);
      return;
    }
    if (node.Operands.empty() && static_cast<int>(node.Inputs.size()) == this->NumberOfInputs)
    {
      out += node.Type == Kind::MinK ? "min" + std::to_string(node.K) : FunctionName(node.Type);
      return;
    }
    out += FunctionName(node.Type);
    out += '(';
    const char* separator = "";
    if (node.Type == Kind::MinK)
    {
      out += std::to_string(node.K);
      separator = ", ";
    }
    // Runs of consecutive inputs print as ranges.
    for (size_t i = 0; i < node.Inputs.size();)
    {
      size_t j = i;
      while (j + 1 < node.Inputs.size() && node.Inputs[j + 1] == node.Inputs[j] + 1)
      {
        ++j;
      }
      out += separator + std::to_string(node.Inputs[i]);
      out += j == i ? "" : ".." + std::to_string(node.Inputs[j]);
      separator = ", ";
      i = j + 1;
    }
    for (int operand : node.Operands)
    {
      out += separator;
      this->Print(operand, out);
      separator = ", ";
    }
    out += ')';
  }
};
}

std::unique_ptr<BooleanFunction> BooleanFunction::Parse(
  const std::string& expression, int numberOfInputs, ParseError* error)
{
  try
  {
    if (numberOfInputs < 1)
    {
      throw ParseError{ 0, "a boolean function needs at least one input" };
    }
    std::vector<expression::Node> nodes;
    const int root = expression::Parse(expression, numberOfInputs, nodes);
    return std::unique_ptr<BooleanFunction>(
      new ExpressionFunction(numberOfInputs, std::move(nodes), root));
  }
  catch (const ParseError& e)
  {
    if (error)
    {
      *error = e;
    }
    return nullptr;
  }
}
}
