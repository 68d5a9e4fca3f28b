// SPDX-License-Identifier: BSD-3-Clause
// The syntax of OpenSCAD's exported .csg files (csgSceneOpenSCAD's importer reads its meaning):
// tokens, literal values, the arguments of a module instantiation, and colours by name.
#ifndef csgOpenSCADSyntax_h
#define csgOpenSCADSyntax_h

#include <cmath>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace csg
{
namespace openscad
{
/** Thrown by the lexer, the parser and the importer; ReadSceneOpenSCAD turns it into the error
 * string. */
struct LocatedError
{
  int Line, Column;
  std::string Message;
};

[[noreturn]] void Fail(int line, int column, const std::string& message);

enum class TokenKind : uint8_t
{
  End,
  Identifier,
  Number,
  String,
  Symbol
};

struct Token
{
  TokenKind Kind = TokenKind::End;
  std::string Text; // identifier, string contents, or the symbol character
  double Number = 0;
  int Line = 1, Column = 1;

  bool Is(char symbol) const { return this->Kind == TokenKind::Symbol && this->Text[0] == symbol; }
  std::string Describe() const
  {
    switch (this->Kind)
    {
      case TokenKind::End:
        return "the end of the file";
      case TokenKind::String:
        return "a string";
      default:
        return "'" + this->Text + "'";
    }
  }
};

/** Tokens of the module-instantiation language, with one token of lookahead. */
class Lexer
{
public:
  explicit Lexer(const std::string& text);
  const Token& Peek() const { return this->Lookahead; }
  Token Take();
  /** Takes the next token, which must be `symbol` (else an error: "expected ... after"). */
  void Expect(char symbol, const char* after);

private:
  char At(size_t i) const { return i < this->Text.size() ? this->Text[i] : '\0'; }
  void Step();
  int Column() const { return static_cast<int>(this->Pos - this->LineStart) + 1; }
  void SkipSpaceAndComments();
  void Advance();

  const std::string& Text;
  size_t Pos = 0, LineStart = 0;
  int Line = 1;
  Token Lookahead;
};

struct Value
{
  enum class Kind : uint8_t
  {
    Undef,
    Bool,
    Number,
    String,
    Vector
  };
  Kind Type = Kind::Undef;
  double Number = 0; // also the bool as 0/1
  std::string String;
  std::vector<Value> Items;
  int Line = 1, Column = 1;
};

/** A literal: undef, a boolean, a number (inf, nan and a leading sign included), a string
 * or a vector of literals, nested to a bounded depth; `first` is its first token, `depth` the
 * nesting so far. */
Value ParseValue(Lexer& lexer, Token first, int depth);

/** The arguments of one instantiation: named ones and, in order, the positional ones. */
struct Arguments
{
  std::string Module;
  std::vector<std::pair<std::string, Value>> Named;
  std::vector<Value> Positional;

  /** The named argument, else the positional one at position (-1: none); undef is absent. */
  const Value* Get(const char* name, int position = -1) const
  {
    for (const auto& [key, value] : this->Named)
    {
      if (key == name)
      {
        return value.Type == Value::Kind::Undef ? nullptr : &value;
      }
    }
    if (position >= 0 && position < static_cast<int>(this->Positional.size()) &&
      this->Positional[position].Type != Value::Kind::Undef)
    {
      return &this->Positional[position];
    }
    return nullptr;
  }

  [[noreturn]] void Wrong(const Value& v, const char* name, const char* what) const
  {
    Fail(v.Line, v.Column, this->Module + ": '" + name + "' must be " + what);
  }

  /** The number, or `fallback` when absent or not finite: OpenSCAD reads inf and nan as not
   * given (its getFiniteDouble), so cylinder(r = inf) has the default radius. */
  double Number(const char* name, int position, double fallback) const
  {
    const Value* v = this->Get(name, position);
    if (v && v->Type != Value::Kind::Number)
    {
      this->Wrong(*v, name, "a number");
    }
    return v && std::isfinite(v->Number) ? v->Number : fallback;
  }

  /** OpenSCAD's truth of center = ...: booleans and numbers. */
  bool Flag(const char* name, int position) const
  {
    const Value* v = this->Get(name, position);
    if (v && v->Type != Value::Kind::Bool && v->Type != Value::Kind::Number)
    {
      this->Wrong(*v, name, "true or false");
    }
    return v && v->Number != 0;
  }
};

/** The parenthesized arguments after the module name `module`. */
Arguments ParseArguments(Lexer& lexer, const Token& module);

/** 3x4 row-major affine maps, as in Primitive::Transform; out = a * b. */
void Compose(const double a[12], const double b[12], double out[12]);

/** color(c, alpha) into rgba: [r, g, b(, a)], a CSS/SVG name or hex; false (rgba as it was)
 * without c, which leaves the inherited colour. */
bool ColorArgument(const Arguments& args, double rgba[4]);

/** multmatrix's m (rows and columns given replace the identity's) as a 3x4 affine map; fails
 * on a projective matrix. */
void AffineMatrix(const Arguments& args, double local[12]);

/** A colour name or hex string into rgba; false when unknown. */
bool NamedColor(std::string name, double rgba[4]);
}
}

#endif
