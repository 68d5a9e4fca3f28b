// SPDX-License-Identifier: BSD-3-Clause
// Boolean functions from expressions (QuickCSG §3.2) and their ternary cell logic (§6.1):
// truth tables against direct formulas, canonical text, Kleene soundness, multi-word inputs,
// and the column of every parse error.
#include "csgBooleanFunction.h"
#include "csgTestCheck.h"

#include <cstring>
#include <functional>
#include <memory>
#include <random>
#include <string>
#include <vector>

using csg::BooleanFunction;
using csg::IndicatorVector;
using csg::ParseError;
using csg::Ternary;
using csg::TernaryVector;

namespace
{
using Reference = std::function<bool(const std::vector<bool>&)>;

std::unique_ptr<BooleanFunction> MustParse(const std::string& expression, int n)
{
  ParseError error;
  auto f = BooleanFunction::Parse(expression, n, &error);
  CSG_CHECK(f != nullptr, "'%s' over %d: column %d: %s", expression.c_str(), n, error.Column,
    error.Message.c_str());
  return f;
}

IndicatorVector Indicators(const std::vector<bool>& bits)
{
  IndicatorVector indicators(static_cast<int>(bits.size()));
  for (size_t i = 0; i < bits.size(); ++i)
  {
    indicators.Set(static_cast<int>(i), bits[i]);
  }
  return indicators;
}

std::vector<bool> Bits(int n, uint64_t pattern)
{
  std::vector<bool> bits(n);
  for (int i = 0; i < n; ++i)
  {
    bits[i] = (pattern >> i) & 1;
  }
  return bits;
}

int Count(const std::vector<bool>& b, int first, int last)
{
  int count = 0;
  for (int i = first; i <= last; ++i)
  {
    count += b[i];
  }
  return count;
}

// Number of truth-table rows where f differs from the reference.
int Mismatches(const BooleanFunction& f, int n, const Reference& reference)
{
  int mismatches = 0;
  for (uint64_t pattern = 0; pattern < (uint64_t(1) << n); ++pattern)
  {
    const std::vector<bool> bits = Bits(n, pattern);
    mismatches += f.Evaluate(Indicators(bits)) != reference(bits);
  }
  return mismatches;
}

// The full truth table, then the same table and text again from the canonical text.
void CheckTruthTable(const std::string& expression, int n, const Reference& reference)
{
  const auto f = MustParse(expression, n);
  if (!f)
  {
    return;
  }
  CSG_CHECK(f->GetNumberOfInputs() == n, "'%s'", expression.c_str());
  CSG_CHECK(Mismatches(*f, n, reference) == 0, "'%s' over %d inputs", expression.c_str(), n);
  const std::string text = f->ToString();
  const auto again = MustParse(text, n);
  if (again)
  {
    CSG_CHECK(Mismatches(*again, n, reference) == 0, "'%s' reparsed from '%s'", text.c_str(),
      expression.c_str());
    CSG_CHECK(again->ToString() == text, "'%s' -> '%s' -> '%s'", expression.c_str(), text.c_str(),
      again->ToString().c_str());
  }
}

void TestTruthTables()
{
  CheckTruthTable("(0|1)-2", 3, [](const std::vector<bool>& b) { return (b[0] || b[1]) && !b[2]; });
  CheckTruthTable("0^1^2", 3, [](const std::vector<bool>& b) { return b[0] ^ b[1] ^ b[2]; });
  CheckTruthTable("min2", 4, [](const std::vector<bool>& b) { return Count(b, 0, 3) >= 2; });
  CheckTruthTable(
    "atleast(2, 0..3)", 4, [](const std::vector<bool>& b) { return Count(b, 0, 3) >= 2; });
  CheckTruthTable(
    "atleast(2,0..3)", 5, [](const std::vector<bool>& b) { return Count(b, 0, 3) >= 2; });
  // De Morgan.
  CheckTruthTable("~(0|1)", 2, [](const std::vector<bool>& b) { return !(b[0] || b[1]); });
  CheckTruthTable("~0&~1", 2, [](const std::vector<bool>& b) { return !(b[0] || b[1]); });
  CheckTruthTable("~(0&1)", 2, [](const std::vector<bool>& b) { return !b[0] || !b[1]; });
  // Precedence: '&' over '^' over '|' '-'; '|' and '-' left-associative.
  CheckTruthTable("0|1&2", 3, [](const std::vector<bool>& b) { return b[0] || (b[1] && b[2]); });
  CheckTruthTable("0-1|2", 3, [](const std::vector<bool>& b) { return (b[0] && !b[1]) || b[2]; });
  CheckTruthTable("0|1-2", 3, [](const std::vector<bool>& b) { return (b[0] || b[1]) && !b[2]; });
  CheckTruthTable("0-(1|2)", 3, [](const std::vector<bool>& b) { return b[0] && !(b[1] || b[2]); });
  CheckTruthTable("0-1-2", 3, [](const std::vector<bool>& b) { return b[0] && !b[1] && !b[2]; });
  CheckTruthTable(
    "0|1^2&3", 4, [](const std::vector<bool>& b) { return b[0] || (b[1] != (b[2] && b[3])); });
  CheckTruthTable("~0^1", 2, [](const std::vector<bool>& b) { return !b[0] != b[1]; });
  CheckTruthTable("~~0", 1, [](const std::vector<bool>& b) { return b[0]; });
  CheckTruthTable(
    " ( 0 |\t1 ) - 2 ", 3, [](const std::vector<bool>& b) { return (b[0] || b[1]) && !b[2]; });
  // Shorthands over all inputs.
  CheckTruthTable("union", 5, [](const std::vector<bool>& b) { return Count(b, 0, 4) > 0; });
  CheckTruthTable(
    "intersection", 5, [](const std::vector<bool>& b) { return Count(b, 0, 4) == 5; });
  CheckTruthTable("xor", 5, [](const std::vector<bool>& b) { return Count(b, 0, 4) % 2 == 1; });
  CheckTruthTable("min3", 5, [](const std::vector<bool>& b) { return Count(b, 0, 4) >= 3; });
  CheckTruthTable("union-intersection", 3,
    [](const std::vector<bool>& b) { return Count(b, 0, 2) > 0 && Count(b, 0, 2) < 3; });
  // Set functions mixing masks and sub-expressions.
  CheckTruthTable("union(0, 2..3, 1&4)", 5,
    [](const std::vector<bool>& b) { return b[0] || b[2] || b[3] || (b[1] && b[4]); });
  CheckTruthTable("intersection(0..1, 2|3)", 4,
    [](const std::vector<bool>& b) { return b[0] && b[1] && (b[2] || b[3]); });
  CheckTruthTable(
    "xor(0..2, ~3)", 4, [](const std::vector<bool>& b) { return (Count(b, 0, 2) + !b[3]) % 2; });
  CheckTruthTable("atleast(2, 0&1, 2, 3|4)", 5,
    [](const std::vector<bool>& b) { return (b[0] && b[1]) + b[2] + (b[3] || b[4]) >= 2; });
  CheckTruthTable("atleast(3, 1, 0^2, 0-3, union(1..3))", 4, [](const std::vector<bool>& b) {
    return b[1] + (b[0] != b[2]) + (b[0] && !b[3]) + (b[1] || b[2] || b[3]) >= 3;
  });
  CheckTruthTable("xor(0&1, 2&3)", 4,
    [](const std::vector<bool>& b) { return (b[0] && b[1]) != (b[2] && b[3]); });
  CheckTruthTable("~union(0..1)|intersection(2, 3)", 4,
    [](const std::vector<bool>& b) { return !(b[0] || b[1]) || (b[2] && b[3]); });
  // Both operands compound: their results meet on the stack.
  CheckTruthTable("~((0|1)&(2^3))", 4,
    [](const std::vector<bool>& b) { return !((b[0] || b[1]) && (b[2] != b[3])); });
  CheckTruthTable(
    "(0&1)-(2|3)", 4, [](const std::vector<bool>& b) { return b[0] && b[1] && !(b[2] || b[3]); });
  CheckTruthTable("0-(1&2)-(3|0)", 4,
    [](const std::vector<bool>& b) { return b[0] && !(b[1] && b[2]) && !(b[3] || b[0]); });
  // A deep right-nested chain needs a shallow stack once deeper operands go first.
  CheckTruthTable("0&(1|(2&(3|(4&(5|(6&(7|8)))))))", 9, [](const std::vector<bool>& b) {
    return b[0] && (b[1] || (b[2] && (b[3] || (b[4] && (b[5] || (b[6] && (b[7] || b[8])))))));
  });
}

void TestCanonicalText()
{
  const struct
  {
    const char* Expression;
    int Inputs;
    const char* Text;
  } cases[] = {
    { "(0|1)-2", 3, "0|1-2" }, // left-associative: no parentheses needed
    { "(0-1)|2", 3, "0-1|2" },
    { "0-(1|2)", 3, "0-(1|2)" },
    { "((0))|(1&2)", 3, "0|1&2" },
    { "(0|1)&2", 3, "(0|1)&2" },
    { "~(0^1)", 2, "~(0^1)" },
    { "~~~0", 1, "~0" },
    { "atleast(2, 0..3)", 4, "min2" },
    { "union(5, 0,1 ,2)", 8, "union(0..2, 5)" },
    { "union(0..7)", 8, "union" },
    { "xor(3, 1&2)", 4, "xor(3, 1&2)" },
    { "atleast(1, 0, 2)", 3, "atleast(1, 0, 2)" },
  };
  for (const auto& c : cases)
  {
    const auto f = MustParse(c.Expression, c.Inputs);
    CSG_CHECK(f && f->ToString() == c.Text, "'%s' prints '%s', expected '%s'", c.Expression,
      f ? f->ToString().c_str() : "", c.Text);
  }
}

// Soundness over random cells: a decided answer holds for every completion of the unknown bits,
// and with no unknown bit the ternary answer is the binary one. `exact` functions are decided
// whenever all completions agree.
void CheckTernary(const std::string& expression, bool exact, std::mt19937& random)
{
  const int n = 6;
  const auto f = MustParse(expression, n);
  if (!f)
  {
    return;
  }
  int unsound = 0;
  int inexact = 0;
  for (int trial = 0; trial < 300; ++trial)
  {
    TernaryVector cell(n);
    std::vector<int> unknowns;
    std::vector<bool> bits(n);
    for (int i = 0; i < n; ++i)
    {
      const int state = static_cast<int>(random() % 3);
      // Garbage in Value where not Known must not matter.
      cell.Value.Set(i, state == 1 || (state == 2 && random() % 2));
      cell.Known.Set(i, state != 2);
      bits[i] = state == 1;
      if (state == 2)
      {
        unknowns.push_back(i);
      }
    }
    const Ternary answer = f->EvaluateTernary(cell);
    bool sawTrue = false;
    bool sawFalse = false;
    for (uint64_t completion = 0; completion < (uint64_t(1) << unknowns.size()); ++completion)
    {
      for (size_t u = 0; u < unknowns.size(); ++u)
      {
        bits[unknowns[u]] = (completion >> u) & 1;
      }
      const bool value = f->Evaluate(Indicators(bits));
      (value ? sawTrue : sawFalse) = true;
      unsound += (answer == Ternary::True && !value) || (answer == Ternary::False && value);
    }
    if (unknowns.empty())
    {
      unsound += answer != (sawTrue ? Ternary::True : Ternary::False);
    }
    inexact += exact && answer == Ternary::Undecided && sawTrue != sawFalse;
  }
  CSG_CHECK(unsound == 0, "'%s': %d unsound ternary answers", expression.c_str(), unsound);
  CSG_CHECK(inexact == 0, "'%s': %d needless Undecided", expression.c_str(), inexact);
}

void TestTernary()
{
  std::mt19937 random(7);
  for (const char* exact : { "union", "intersection", "xor", "min3", "atleast(2, 1..4)",
         "union(0..2)", "intersection(3..5)", "0", "~0" })
  {
    CheckTernary(exact, true, random);
  }
  for (const char* sound : { "(0|1)-2", "0^1&~2|3", "atleast(2, 0&1, 2, 3|4, 5)", "~min2-xor",
         "intersection(0..1, 2|3)-union(4, 5^0)", "xor(0..2, ~3, 4&5)", "0-0",
         "~((0|1)&(2^3))-(4&5)" })
  {
    CheckTernary(sound, false, random);
  }

  // The §6.1 examples: one known 1 decides a union, one known 0 an intersection; xor needs all.
  TernaryVector cell(4);
  cell.Known.Set(2, true);
  cell.Value.Set(2, true);
  CSG_CHECK(MustParse("union", 4)->EvaluateTernary(cell) == Ternary::True, "union(u,u,1,u)");
  CSG_CHECK(MustParse("intersection", 4)->EvaluateTernary(cell) == Ternary::Undecided,
    "intersection(u,u,1,u)");
  CSG_CHECK(MustParse("min2", 4)->EvaluateTernary(cell) == Ternary::Undecided, "min2(u,u,1,u)");
  cell.Value.Set(2, false);
  CSG_CHECK(
    MustParse("intersection", 4)->EvaluateTernary(cell) == Ternary::False, "intersection(u,u,0,u)");
  CSG_CHECK(MustParse("min4", 4)->EvaluateTernary(cell) == Ternary::False, "min4(u,u,0,u)");
  for (int i = 0; i < 3; ++i)
  {
    cell.Known.Set(i, true);
  }
  CSG_CHECK(MustParse("xor", 4)->EvaluateTernary(cell) == Ternary::Undecided, "xor(0,0,0,u)");
  CSG_CHECK(MustParse("union", 4)->EvaluateTernary(cell) == Ternary::Undecided, "union(0,0,0,u)");
  CSG_CHECK(MustParse("union(0..2)", 4)->EvaluateTernary(cell) == Ternary::False, "union(0,0,0)");
}

// More than 64 inputs: the multi-word path, with bits set beyond the first word.
void TestManyInputs()
{
  const int n = 130;
  std::vector<bool> bits(n, false);
  const auto evaluate = [&bits](const char* expression, int inputs) {
    const auto f = MustParse(expression, inputs);
    return f && f->Evaluate(Indicators(std::vector<bool>(bits.begin(), bits.begin() + inputs)));
  };
  CSG_CHECK(!evaluate("union", n), "union of nothing");
  bits[129] = true;
  CSG_CHECK(evaluate("union", n), "union with input 129");
  CSG_CHECK(evaluate("union(65..129)", n), "union(65..129) with input 129");
  CSG_CHECK(!evaluate("union(0..128)", n), "union(0..128) with input 129");
  CSG_CHECK(evaluate("129", n), "input 129");
  bits.assign(n, true);
  CSG_CHECK(evaluate("intersection", n), "intersection of all");
  bits[127] = false;
  CSG_CHECK(!evaluate("intersection", n), "intersection without 127");
  CSG_CHECK(evaluate("intersection(0..126, 128..129)", n), "intersection skipping 127");
  bits.assign(n, false);
  bits[3] = bits[70] = bits[129] = true;
  CSG_CHECK(evaluate("xor", n), "xor of 3 inputs");
  bits[100] = true;
  CSG_CHECK(!evaluate("xor", n), "xor of 4 inputs");
  CSG_CHECK(evaluate("xor(64..129)", n), "xor of 3 inputs in 64..129");
  bits.assign(n, false);
  bits[65] = bits[99] = true;
  CSG_CHECK(!evaluate("min3", n), "min3 with 2 inputs");
  bits[128] = true;
  CSG_CHECK(evaluate("min3", n), "min3 with 3 inputs");
  bits.assign(n, false);
  bits[0] = bits[1] = bits[2] = true;
  CSG_CHECK(!evaluate("atleast(2, 64..129)", n), "atleast(2, 64..129) with 0..2");
  bits[64] = bits[120] = true;
  CSG_CHECK(evaluate("atleast(2, 64..129)", n), "atleast(2, 64..129) with 64, 120");
  bits.assign(n, false);
  bits[75] = true;
  CSG_CHECK(evaluate("union(70..80)-71", 100), "union(70..80)-71 with 75");
  bits[71] = true;
  CSG_CHECK(!evaluate("union(70..80)-71", 100), "union(70..80)-71 with 71");

  // Random cross-check against direct formulas.
  std::mt19937 random(11);
  const struct
  {
    const char* Expression;
    std::function<bool(const std::vector<bool>&)> Reference;
  } cases[] = {
    { "atleast(40, 0..129)", [](const std::vector<bool>& b) { return Count(b, 0, 129) >= 40; } },
    { "xor", [](const std::vector<bool>& b) { return Count(b, 0, 129) % 2 == 1; } },
    { "union(60..70)&~intersection(0..129)",
      [](const std::vector<bool>& b) { return Count(b, 60, 70) > 0 && Count(b, 0, 129) < 130; } },
    { "65^129|atleast(20, 0..63, 64&65, 100..110)",
      [](const std::vector<bool>& b) {
        return (b[65] != b[129]) || Count(b, 0, 63) + (b[64] && b[65]) + Count(b, 100, 110) >= 20;
      } },
  };
  for (const auto& c : cases)
  {
    const auto f = MustParse(c.Expression, n);
    int mismatches = 0;
    for (int trial = 0; f && trial < 500; ++trial)
    {
      for (int i = 0; i < n; ++i)
      {
        bits[i] = random() % 10 < 3;
      }
      mismatches += f->Evaluate(Indicators(bits)) != c.Reference(bits);
    }
    CSG_CHECK(mismatches == 0, "'%s': %d mismatches over 130 inputs", c.Expression, mismatches);
  }

  // Ternary beyond one word.
  TernaryVector cell(n);
  cell.Known.Set(120, true);
  cell.Value.Set(120, true);
  CSG_CHECK(MustParse("union", n)->EvaluateTernary(cell) == Ternary::True, "union, 120 inside");
  CSG_CHECK(MustParse("union(0..119)", n)->EvaluateTernary(cell) == Ternary::Undecided,
    "union(0..119), 120 inside");
  for (int i = 0; i < n; ++i)
  {
    cell.Known.Set(i, i != 110);
    cell.Value.Set(i, true);
  }
  CSG_CHECK(MustParse("intersection", n)->EvaluateTernary(cell) == Ternary::Undecided,
    "intersection, 110 unknown");
  CSG_CHECK(MustParse("min129", n)->EvaluateTernary(cell) == Ternary::True, "min129");
  CSG_CHECK(MustParse("xor", n)->EvaluateTernary(cell) == Ternary::Undecided, "xor, 110 unknown");
  cell.Known.Set(110, true);
  cell.Value.Set(110, false);
  CSG_CHECK(MustParse("intersection", n)->EvaluateTernary(cell) == Ternary::False,
    "intersection, 110 outside");
  CSG_CHECK(MustParse("xor", n)->EvaluateTernary(cell) == Ternary::True, "xor of 129 ones");
  CSG_CHECK(MustParse("min130", n)->EvaluateTernary(cell) == Ternary::False, "min130");
}

// atleast over many sub-expressions keeps them all on the one-word stack: 64 fit.
void TestWideAtLeast()
{
  const int n = 64;
  std::string expression = "atleast(40";
  for (int i = 0; i < n; ++i)
  {
    expression += ", ~" + std::to_string(i);
  }
  const auto f = MustParse(expression + ")", n);
  std::mt19937_64 random(3);
  int mismatches = 0;
  for (int trial = 0; f && trial < 1000; ++trial)
  {
    // Around 40 zeros, so both answers occur.
    std::vector<bool> bits(n);
    for (int i = 0; i < n; ++i)
    {
      bits[i] = random() % 8 < 3;
    }
    mismatches += f->Evaluate(Indicators(bits)) != (n - Count(bits, 0, n - 1) >= 40);
  }
  CSG_CHECK(mismatches == 0, "atleast(40, ~0, ..., ~63): %d mismatches", mismatches);
  // One more does not fit: the error points at the input of the last one, ~63.
  const std::string tooWide = "atleast(1, 0&1," + expression.substr(11) + ")";
  ParseError error;
  CSG_CHECK(!BooleanFunction::Parse(tooWide, n, &error) &&
      error.Column == static_cast<int>(tooWide.rfind('~')) + 2 &&
      std::strstr(error.Message.c_str(), "too complex"),
    "65 sub-expressions: column %d: %s", error.Column, error.Message.c_str());
}

// A long left-associative chain: parsing, compiling and printing must not recurse per operator.
void TestLongChain()
{
  const int n = 20000;
  std::string expression = "0";
  for (int i = 1; i < n; ++i)
  {
    expression += (i % 3 == 0 ? "-" : "|") + std::to_string(i);
  }
  const auto f = MustParse(expression, n);
  CSG_CHECK(f && f->ToString() == expression, "20000-term chain prints as written");
  std::vector<bool> bits(n, false);
  bits[0] = true;
  CSG_CHECK(f && f->Evaluate(Indicators(bits)), "chain with its first input");
  bits[n - 2] = true; // 19998 is subtracted last
  CSG_CHECK(f && !f->Evaluate(Indicators(bits)), "chain with its last subtracted input");
  bits[n - 1] = true; // 19999 is united last
  CSG_CHECK(f && f->Evaluate(Indicators(bits)), "chain with its last united input");
}

void TestParseErrors()
{
  const struct
  {
    const char* Expression;
    int Inputs;
    int Column;
    const char* Message; // a part of the expected message
  } cases[] = {
    { "", 3, 1, "empty expression" },
    { "   ", 3, 1, "empty expression" },
    { "0 | $", 3, 5, "unexpected character '$'" },
    { "0|", 3, 3, "expression ends" },
    { "0 & ~", 3, 6, "expression ends" },
    { "(0|1", 3, 5, "missing ')'" },
    { "(0 1)", 3, 4, "missing ')' for '(' at column 1, found '1'" },
    { "union(0, 1", 3, 11, "missing ')'" },
    { "union(0 1)", 3, 9, "missing ')' or ','" },
    { "0|1)", 3, 4, "unmatched ')'" },
    { "0 1", 3, 3, "after a complete expression" },
    { "0|5", 3, 3, "input index 5 out of range: the function has 3 inputs" },
    { "union(0..7)", 4, 10, "input index 7 out of range" },
    { "99999999999", 4, 1, "input index 99999999999 out of range" },
    { "atleast(5, 0..3)", 4, 9, "k = 5 out of range 1..4" },
    { "atleast(0, 0..3)", 4, 9, "k = 0 out of range" },
    { "atleast(2, 1)", 4, 9, "k = 2 out of range 1..1" },
    { "atleast(x, 0)", 4, 9, "first argument must be the count k" },
    { "atleast(2 0)", 4, 11, "expected ','" },
    { "min5", 4, 1, "min5: k out of range 1..4" },
    { "min0", 4, 1, "k out of range" },
    { "union(3..1)", 4, 7, "empty range 3..1" },
    { "union(1..)", 4, 10, "ends the range" },
    { "0..2", 4, 2, "only valid as an argument" },
    { "(0..2)", 4, 3, "only valid as an argument" },
    { "union(0|1..2)", 4, 10, "only valid as an argument" },
    { "foo(1)", 4, 1, "unknown function 'foo'" },
    { "0|bar", 4, 3, "unknown name 'bar'" },
    { "min2(0, 1)", 4, 1, "unknown function 'min2'" },
    { "atleast", 4, 1, "atleast needs arguments" },
    { "union()", 4, 7, "unexpected character ')'" },
    { "union(0, 0)", 4, 10, "input 0 appears twice" },
    { "union(0..3, 2)", 4, 13, "input 2 appears twice" },
    { "0", 0, 0, "at least one input" },
  };
  for (const auto& c : cases)
  {
    ParseError error;
    const bool parsed = BooleanFunction::Parse(c.Expression, c.Inputs, &error) != nullptr;
    CSG_CHECK(!parsed && error.Column == c.Column && std::strstr(error.Message.c_str(), c.Message),
      "'%s': column %d '%s', expected column %d '%s'", c.Expression, error.Column,
      error.Message.c_str(), c.Column, c.Message);
  }
  CSG_CHECK(BooleanFunction::Parse("", 2, nullptr) == nullptr, "no error output");

  ParseError error;
  const std::string deep(300, '(');
  CSG_CHECK(!BooleanFunction::Parse(deep + "0" + std::string(300, ')'), 1, &error) &&
      error.Column == 257 && std::strstr(error.Message.c_str(), "nested deeper"),
    "300 parentheses: column %d: %s", error.Column, error.Message.c_str());
  const std::string fine(200, '(');
  CSG_CHECK(BooleanFunction::Parse(fine + "0" + std::string(200, ')'), 1, &error) != nullptr,
    "200 parentheses: %s", error.Message.c_str());
}
}

int main()
{
  TestTruthTables();
  TestCanonicalText();
  TestTernary();
  TestManyInputs();
  TestWideAtLeast();
  TestLongChain();
  TestParseErrors();
  return csgtest::Finish("TestBooleanFunction");
}
