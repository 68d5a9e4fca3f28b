// SPDX-License-Identifier: BSD-3-Clause
#include "csgBooleanExpression.h"

#include <algorithm>
#include <cctype>
#include <climits>
#include <initializer_list>
#include <utility>

namespace csg
{
namespace expression
{
namespace
{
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

  // The n-ary function of a name: union, intersection, xor or atleast; Kind::Input if none.
  static Kind FunctionKind(const std::string& name)
  {
    return name == "union"     ? Kind::Union
      : name == "intersection" ? Kind::Intersection
      : name == "xor"          ? Kind::MutualExclusion
      : name == "atleast"      ? Kind::MinK
                               : Kind::Input;
  }

  // A bare function name: the function over all inputs.
  int ParseShorthand(const std::string& name, size_t start)
  {
    Node node;
    node.Position = static_cast<int>(start);
    const bool isMinK = name.size() > 3 && name.compare(0, 3, "min") == 0 &&
      std::all_of(name.begin() + 3, name.end(), IsDigit);
    node.Type = FunctionKind(name);
    if (node.Type == Kind::MinK)
    {
      throw Error(start, "atleast needs arguments: atleast(k, inputs...)");
    }
    if (isMinK)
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
    else if (node.Type == Kind::Input)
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
    node.Type = FunctionKind(name);
    if (node.Type == Kind::Input)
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
}

ParseError Error(size_t position, std::string message)
{
  return ParseError{ static_cast<int>(position) + 1, std::move(message) };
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

int Parse(const std::string& text, int numberOfInputs, std::vector<Node>& nodes)
{
  Parser parser(text, numberOfInputs);
  const int root = parser.ParseAll();
  nodes = std::move(parser.Nodes);
  return root;
}
}
}
