// SPDX-License-Identifier: BSD-3-Clause
#ifndef csgBooleanFunction_h
#define csgBooleanFunction_h

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace csg
{
/**
 * Indicator vector I(x) = (I_0(x), ..., I_{n-1}(x)) as a bit vector (QuickCSG §3.2).
 * One machine word covers n <= 64 inputs, the common case, without heap storage;
 * more inputs use as many words as needed.
 */
class IndicatorVector
{
public:
  IndicatorVector() = default;
  explicit IndicatorVector(int numberOfInputs);

  bool Get(int i) const { return (this->Words()[i >> 6] >> (i & 63)) & 1u; }
  void Set(int i, bool value)
  {
    uint64_t& w = this->Words()[i >> 6];
    const uint64_t bit = uint64_t(1) << (i & 63);
    w = value ? (w | bit) : (w & ~bit);
  }
  int GetNumberOfWords() const { return this->NumberOfWords; }
  const uint64_t* Words() const
  {
    return this->NumberOfWords == 1 ? &this->Inline : this->Heap.data();
  }
  uint64_t* Words() { return this->NumberOfWords == 1 ? &this->Inline : this->Heap.data(); }

private:
  int NumberOfWords = 1;
  uint64_t Inline = 0;
  std::vector<uint64_t> Heap;
};

/** Three-valued logic over {0, 1, u} for KD cells (QuickCSG §6.1). */
enum class Ternary : uint8_t
{
  False = 0,
  True = 1,
  Undecided = 2
};

/** Cell indicator vector: bit i is decided where Known has it, then its value is in Value. */
struct TernaryVector
{
  IndicatorVector Known;
  IndicatorVector Value;
  TernaryVector() = default;
  explicit TernaryVector(int numberOfInputs)
    : Known(numberOfInputs)
    , Value(numberOfInputs)
  {
  }
};

struct ParseError
{
  int Column = 0; // 1-based column of the offending character in the expression
  std::string Message;
};

/**
 * The boolean function f : {0,1}^n -> {0,1} of a CSG operation, built from an expression.
 *
 * Grammar (whitespace ignored), lowest precedence first, binary operators left-associative:
 *   expr    := xorexp (('|' | '-') xorexp)*      union, difference
 *   xorexp  := andexp ('^' andexp)*              exclusive or
 *   andexp  := unary ('&' unary)*                intersection
 *   unary   := '~' unary | primary               complement
 *   primary := INDEX | '(' expr ')' | NAME '(' args ')' | SHORTHAND
 *   args    := arg (',' arg)*     arg := expr | INDEX '..' INDEX (inclusive range)
 *   NAME    := union | intersection | xor | atleast   (atleast's first argument is k)
 *   SHORTHAND := union | intersection | xor | minK (K >= 1): the function over all inputs
 * Input indices are 0-based. min2 = atleast(2, all inputs).
 */
class BooleanFunction
{
public:
  /** Parses `expression` over `numberOfInputs` inputs; on failure returns null and fills `error`
   * (an index >= numberOfInputs is an error that names the index). */
  static std::unique_ptr<BooleanFunction> Parse(
    const std::string& expression, int numberOfInputs, ParseError* error);

  virtual ~BooleanFunction() = default;

  int GetNumberOfInputs() const { return this->NumberOfInputs; }

  /** f(I): constant time in n for n <= 64 (one word), linear in words beyond. */
  virtual bool Evaluate(const IndicatorVector& indicators) const = 0;

  /** f over {0,1,u}^n (Kleene logic; may answer Undecided where the exact answer is decided,
   * never the reverse). */
  virtual Ternary EvaluateTernary(const TernaryVector& indicators) const = 0;

  /** Canonical text of the parsed function, re-parseable. */
  virtual std::string ToString() const = 0;

protected:
  int NumberOfInputs = 0;
};
}

#endif
