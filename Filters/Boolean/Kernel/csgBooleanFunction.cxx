// SPDX-License-Identifier: BSD-3-Clause
// Boolean functions of n inputs (QuickCSG §3.2) and their ternary extension over KD cells (§6.1).
// An expression is parsed into a tree (kept for ToString), then compiled to a flat post-order
// program over a stack of bits held in one machine word; n-ary set functions become bit masks,
// so each evaluates with a few word operations whatever the number of inputs it covers.
#include "csgBooleanFunction.h"

#include <algorithm>
#include <cctype>
#include <climits>
#include <initializer_list>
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

ParseError Error(size_t position, std::string message)
{
  return ParseError{ static_cast<int>(position) + 1, std::move(message) };
}

bool IsDigit(char c)
{
  return std::isdigit(static_cast<unsigned char>(c)) != 0;
}

bool IsNameChar(char c)
{
  return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_';
}

std::string Quote(char c)
{
  return std::string("'") + c + "'";
}

const char* FunctionName(Kind kind)
{
  switch (kind)
  {
    case Kind::Union:
      return "union";
    case Kind::Intersection:
      return "intersection";
    case Kind::MutualExclusion:
      return "xor";
    default:
      return "atleast";
  }
}

bool IsBinary(Kind kind)
{
  return kind == Kind::And || kind == Kind::Or || kind == Kind::Difference || kind == Kind::Xor;
}

// Recursive descent over the grammar of csgBooleanFunction.h; errors are thrown as ParseError.
class Parser
{
public:
  Parser(const std::string& text, int numberOfInputs)
    : Text(text)
    , NumberOfInputs(numberOfInputs)
  {
  }

  std::vector<Node> Nodes;

  int ParseAll()
  {
    this->SkipSpace();
    if (this->AtEnd())
    {
      throw Error(0, "empty expression");
    }
    const int root = this->ParseLevel(0);
    this->SkipSpace();
    if (!this->AtEnd())
    {
      throw Error(this->Pos,
        this->Peek() == ')' ? std::string("unmatched ')'")
                            : "unexpected " + Quote(this->Peek()) + " after a complete expression");
    }
    return root;
  }

private:
  // Bounds the parser's recursion on adversarial input.
  static constexpr int MaxNesting = 256;

  const std::string& Text;
  const int NumberOfInputs;
  size_t Pos = 0;
  int Nesting = 0;

  bool AtEnd() const { return this->Pos >= this->Text.size(); }
  char Peek() const { return this->AtEnd() ? '\0' : this->Text[this->Pos]; }
  bool LookingAtRange() const { return this->Text.compare(this->Pos, 2, "..") == 0; }
  void SkipSpace()
  {
    while (std::isspace(static_cast<unsigned char>(this->Peek())))
    {
      ++this->Pos;
    }
  }

  int Add(Node node)
  {
    this->Nodes.push_back(std::move(node));
    return static_cast<int>(this->Nodes.size()) - 1;
  }

  int Add(Kind type, int position, std::initializer_list<int> operands)
  {
    Node node;
    node.Type = type;
    node.Position = position;
    node.Operands = operands;
    return this->Add(std::move(node));
  }

  void Enter(size_t position)
  {
    if (++this->Nesting > MaxNesting)
    {
      throw Error(position,
        "expression nested deeper than " + std::to_string(MaxNesting) +
          " parentheses or function calls");
    }
  }

  // Throws unless the next character closes the '(' at `open`.
  void ExpectClose(size_t open, const char* alternative)
  {
    this->SkipSpace();
    if (this->Peek() == ')')
    {
      ++this->Pos;
      --this->Nesting;
      return;
    }
    std::string message =
      std::string("missing ')'") + alternative + " for '(' at column " + std::to_string(open + 1);
    if (!this->AtEnd())
    {
      message += ", found " + Quote(this->Peek());
    }
    throw Error(this->Pos, message);
  }

  // Digits at Pos, saturated at INT_MAX (any such value is then out of range).
  int ParseNumber()
  {
    long long value = 0;
    while (IsDigit(this->Peek()))
    {
      value = std::min<long long>(INT_MAX, value * 10 + (this->Text[this->Pos++] - '0'));
    }
    return static_cast<int>(value);
  }

  int ParseIndex()
  {
    const size_t start = this->Pos;
    const int index = this->ParseNumber();
    if (index >= this->NumberOfInputs)
    {
      throw Error(start,
        "input index " + this->Text.substr(start, this->Pos - start) +
          " out of range: the function has " + std::to_string(this->NumberOfInputs) +
          " inputs (0.." + std::to_string(this->NumberOfInputs - 1) + ")");
    }
    return index;
  }

  // Left-associative binary levels, lowest precedence first: 0 is '|' '-', 1 is '^', 2 is '&'.
  int ParseLevel(int level)
  {
    if (level == 3)
    {
      return this->ParseUnary();
    }
    int left = this->ParseLevel(level + 1);
    for (;;)
    {
      this->SkipSpace();
      const char c = this->Peek();
      Kind type;
      if (level == 0 && (c == '|' || c == '-'))
      {
        type = c == '|' ? Kind::Or : Kind::Difference;
      }
      else if ((level == 1 && c == '^') || (level == 2 && c == '&'))
      {
        type = c == '^' ? Kind::Xor : Kind::And;
      }
      else
      {
        return left;
      }
      ++this->Pos;
      const int right = this->ParseLevel(level + 1);
      left = this->Add(type, this->Nodes[left].Position, { left, right });
    }
  }

  int ParseUnary()
  {
    this->SkipSpace();
    const size_t start = this->Pos;
    bool complement = false;
    while (this->Peek() == '~')
    {
      complement = !complement;
      ++this->Pos;
      this->SkipSpace();
    }
    const int operand = this->ParsePrimary();
    // ~~a is a: collapsing keeps the tree shallow and ToString canonical.
    return complement ? this->Add(Kind::Not, static_cast<int>(start), { operand }) : operand;
  }

  int ParsePrimary()
  {
    this->SkipSpace();
    const size_t start = this->Pos;
    const char c = this->Peek();
    if (this->AtEnd())
    {
      throw Error(
        start, "expected an input index, '(', '~' or a function, but the expression ends");
    }
    if (IsDigit(c))
    {
      Node node;
      node.Position = static_cast<int>(start);
      node.Input = this->ParseIndex();
      this->SkipSpace();
      if (this->LookingAtRange())
      {
        throw Error(this->Pos,
          "a range 'a..b' is only valid as an argument of union, intersection, xor or atleast");
      }
      return this->Add(std::move(node));
    }
    if (c == '(')
    {
      this->Enter(start);
      ++this->Pos;
      const int inner = this->ParseLevel(0);
      this->ExpectClose(start, "");
      return inner;
    }
    if (IsNameChar(c))
    {
      while (IsNameChar(this->Peek()))
      {
        ++this->Pos;
      }
      const std::string name = this->Text.substr(start, this->Pos - start);
      this->SkipSpace();
      return this->Peek() == '(' ? this->ParseCall(name, start) : this->ParseShorthand(name, start);
    }
    throw Error(start,
      "unexpected character " + Quote(c) + ": expected an input index, '(', '~' or a function");
  }

  // A bare function name: the function over all inputs.
  int ParseShorthand(const std::string& name, size_t start)
  {
    Node node;
    node.Position = static_cast<int>(start);
    const bool isMinK = name.size() > 3 && name.compare(0, 3, "min") == 0 &&
      std::all_of(name.begin() + 3, name.end(), IsDigit);
    if (name == "union")
    {
      node.Type = Kind::Union;
    }
    else if (name == "intersection")
    {
      node.Type = Kind::Intersection;
    }
    else if (name == "xor")
    {
      node.Type = Kind::MutualExclusion;
    }
    else if (isMinK)
    {
      node.Type = Kind::MinK;
      const size_t end = this->Pos;
      this->Pos = start + 3;
      node.K = this->ParseNumber();
      this->Pos = end;
      if (node.K < 1 || node.K > this->NumberOfInputs)
      {
        throw Error(start,
          name + ": k out of range 1.." + std::to_string(this->NumberOfInputs) +
            " (the number of inputs)");
      }
    }
    else if (name == "atleast")
    {
      throw Error(start, "atleast needs arguments: atleast(k, inputs...)");
    }
    else
    {
      throw Error(start, "unknown name '" + name + "'");
    }
    for (int i = 0; i < this->NumberOfInputs; ++i)
    {
      node.Inputs.push_back(i);
    }
    return this->Add(std::move(node));
  }

  int ParseCall(const std::string& name, size_t start)
  {
    Node node;
    node.Position = static_cast<int>(start);
    if (name == "union")
    {
      node.Type = Kind::Union;
    }
    else if (name == "intersection")
    {
      node.Type = Kind::Intersection;
    }
    else if (name == "xor")
    {
      node.Type = Kind::MutualExclusion;
    }
    else if (name == "atleast")
    {
      node.Type = Kind::MinK;
    }
    else
    {
      throw Error(start, "unknown function '" + name + "'");
    }
    const size_t open = this->Pos;
    this->Enter(open);
    ++this->Pos;
    size_t kStart = 0;
    std::string kText;
    if (node.Type == Kind::MinK)
    {
      this->SkipSpace();
      kStart = this->Pos;
      if (!IsDigit(this->Peek()))
      {
        throw Error(this->Pos, "atleast's first argument must be the count k");
      }
      node.K = this->ParseNumber();
      kText = this->Text.substr(kStart, this->Pos - kStart);
      this->SkipSpace();
      if (this->Peek() != ',')
      {
        throw Error(this->Pos, "expected ',' after atleast's k");
      }
      ++this->Pos;
    }
    std::vector<std::pair<int, size_t>> inputs; // (input, where it was given)
    for (;;)
    {
      this->ParseArgument(node, inputs);
      this->SkipSpace();
      if (this->Peek() != ',')
      {
        break;
      }
      ++this->Pos;
    }
    this->ExpectClose(open, " or ','");

    // A set function counts each input once; a repeated one is most likely a typo.
    std::sort(inputs.begin(), inputs.end());
    for (size_t i = 0; i < inputs.size(); ++i)
    {
      if (i > 0 && inputs[i].first == inputs[i - 1].first)
      {
        throw Error(inputs[i].second,
          "input " + std::to_string(inputs[i].first) + " appears twice in " + name + "(...)");
      }
      node.Inputs.push_back(inputs[i].first);
    }
    const size_t arity = node.Inputs.size() + node.Operands.size();
    if (node.Type == Kind::MinK && (node.K < 1 || static_cast<size_t>(node.K) > arity))
    {
      throw Error(kStart,
        "atleast: k = " + kText + " out of range 1.." + std::to_string(arity) +
          " (the number of its inputs)");
    }
    return this->Add(std::move(node));
  }

  // arg := expr | INDEX '..' INDEX; plain indices join the call's input set.
  void ParseArgument(Node& call, std::vector<std::pair<int, size_t>>& inputs)
  {
    this->SkipSpace();
    const size_t start = this->Pos;
    if (IsDigit(this->Peek()))
    {
      const int first = this->ParseIndex();
      this->SkipSpace();
      if (this->LookingAtRange())
      {
        this->Pos += 2;
        this->SkipSpace();
        if (!IsDigit(this->Peek()))
        {
          throw Error(this->Pos, "expected the input index that ends the range");
        }
        const int last = this->ParseIndex();
        if (first > last)
        {
          throw Error(start,
            "empty range " + std::to_string(first) + ".." + std::to_string(last) +
              ": its first index exceeds its last");
        }
        for (int i = first; i <= last; ++i)
        {
          inputs.emplace_back(i, start);
        }
        return;
      }
      this->Pos = start;
    }
    const int operand = this->ParseLevel(0);
    if (this->Nodes[operand].Type == Kind::Input)
    {
      // A bare index is always the node just created: fold it into the mask.
      inputs.emplace_back(this->Nodes[operand].Input, this->Nodes[operand].Position);
      this->Nodes.pop_back();
    }
    else
    {
      call.Operands.push_back(operand);
    }
  }
};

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
    Parser parser(expression, numberOfInputs);
    const int root = parser.ParseAll();
    return std::unique_ptr<BooleanFunction>(
      new ExpressionFunction(numberOfInputs, std::move(parser.Nodes), root));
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
