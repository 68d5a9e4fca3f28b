// SPDX-License-Identifier: BSD-3-Clause
#include "csgOpenSCADSyntax.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>

namespace csg
{
namespace openscad
{
namespace
{
constexpr double Inf = std::numeric_limits<double>::infinity();
// Vector literals nest two deep in an export (multmatrix); the limit bounds the recursion.
constexpr int MaxVectorDepth = 16;

// CSS/SVG colour names, as OpenSCAD's color() knows them (case-insensitive), with hex RGB.
const char* const ColorNames =
  " aliceblue f0f8ff antiquewhite faebd7 aqua 00ffff aquamarine 7fffd4 azure f0ffff"
  " beige f5f5dc bisque ffe4c4 black 000000 blanchedalmond ffebcd blue 0000ff"
  " blueviolet 8a2be2 brown a52a2a burlywood deb887 cadetblue 5f9ea0 chartreuse 7fff00"
  " chocolate d2691e coral ff7f50 cornflowerblue 6495ed cornsilk fff8dc crimson dc143c"
  " cyan 00ffff darkblue 00008b darkcyan 008b8b darkgoldenrod b8860b darkgray a9a9a9"
  " darkgreen 006400 darkgrey a9a9a9 darkkhaki bdb76b darkmagenta 8b008b"
  " darkolivegreen 556b2f darkorange ff8c00 darkorchid 9932cc darkred 8b0000"
  " darksalmon e9967a darkseagreen 8fbc8f darkslateblue 483d8b darkslategray 2f4f4f"
  " darkslategrey 2f4f4f darkturquoise 00ced1 darkviolet 9400d3 deeppink ff1493"
  " deepskyblue 00bfff dimgray 696969 dimgrey 696969 dodgerblue 1e90ff firebrick b22222"
  " floralwhite fffaf0 forestgreen 228b22 fuchsia ff00ff gainsboro dcdcdc"
  " ghostwhite f8f8ff gold ffd700 goldenrod daa520 gray 808080 green 008000"
  " greenyellow adff2f grey 808080 honeydew f0fff0 hotpink ff69b4 indianred cd5c5c"
  " indigo 4b0082 ivory fffff0 khaki f0e68c lavender e6e6fa lavenderblush fff0f5"
  " lawngreen 7cfc00 lemonchiffon fffacd lightblue add8e6 lightcoral f08080"
  " lightcyan e0ffff lightgoldenrodyellow fafad2 lightgray d3d3d3 lightgreen 90ee90"
  " lightgrey d3d3d3 lightpink ffb6c1 lightsalmon ffa07a lightseagreen 20b2aa"
  " lightskyblue 87cefa lightslategray 778899 lightslategrey 778899"
  " lightsteelblue b0c4de lightyellow ffffe0 lime 00ff00 limegreen 32cd32 linen faf0e6"
  " magenta ff00ff maroon 800000 mediumaquamarine 66cdaa mediumblue 0000cd"
  " mediumorchid ba55d3 mediumpurple 9370db mediumseagreen 3cb371"
  " mediumslateblue 7b68ee mediumspringgreen 00fa9a mediumturquoise 48d1cc"
  " mediumvioletred c71585 midnightblue 191970 mintcream f5fffa mistyrose ffe4e1"
  " moccasin ffe4b5 navajowhite ffdead navy 000080 oldlace fdf5e6 olive 808000"
  " olivedrab 6b8e23 orange ffa500 orangered ff4500 orchid da70d6 palegoldenrod eee8aa"
  " palegreen 98fb98 paleturquoise afeeee palevioletred db7093 papayawhip ffefd5"
  " peachpuff ffdab9 peru cd853f pink ffc0cb plum dda0dd powderblue b0e0e6"
  " purple 800080 rebeccapurple 663399 red ff0000 rosybrown bc8f8f royalblue 4169e1"
  " saddlebrown 8b4513 salmon fa8072 sandybrown f4a460 seagreen 2e8b57 seashell fff5ee"
  " sienna a0522d silver c0c0c0 skyblue 87ceeb slateblue 6a5acd slategray 708090"
  " slategrey 708090 snow fffafa springgreen 00ff7f steelblue 4682b4 tan d2b48c"
  " teal 008080 thistle d8bfd8 tomato ff6347 turquoise 40e0d0 violet ee82ee"
  " wheat f5deb3 white ffffff whitesmoke f5f5f5 yellow ffff00 yellowgreen 9acd32 ";

/** "#rgb", "#rgba", "#rrggbb" or "#rrggbbaa" (OpenSCAD's hex forms) into rgba. */
bool HexColor(const std::string& hex, double rgba[4])
{
  const size_t n = hex.size() - 1;
  if (n != 3 && n != 4 && n != 6 && n != 8)
  {
    return false;
  }
  const size_t width = n <= 4 ? 1 : 2;
  rgba[3] = 1;
  for (size_t i = 0; i < n / width; ++i)
  {
    unsigned value = 0;
    const char* begin = hex.data() + 1 + i * width;
    const auto [end, ec] = std::from_chars(begin, begin + width, value, 16);
    if (ec != std::errc() || end != begin + width)
    {
      return false;
    }
    rgba[i] = width == 1 ? value / 15.0 : value / 255.0;
  }
  return true;
}
}

void Fail(int line, int column, const std::string& message)
{
  throw LocatedError{ line, column, message };
}

Lexer::Lexer(const std::string& text)
  : Text(text)
{
  this->Advance();
}

Token Lexer::Take()
{
  Token token = std::move(this->Lookahead);
  this->Advance();
  return token;
}

void Lexer::Expect(char symbol, const char* after)
{
  const Token token = this->Take();
  if (!token.Is(symbol))
  {
    Fail(token.Line, token.Column,
      std::string("expected '") + symbol + "' " + after + ", found " + token.Describe());
  }
}

void Lexer::Step()
{
  if (this->Text[this->Pos++] == '\n')
  {
    ++this->Line;
    this->LineStart = this->Pos;
  }
}

void Lexer::SkipSpaceAndComments()
{
  while (this->Pos < this->Text.size())
  {
    const char c = this->Text[this->Pos];
    if (std::isspace(static_cast<unsigned char>(c)))
    {
      this->Step();
    }
    else if (c == '/' && this->At(this->Pos + 1) == '/')
    {
      while (this->Pos < this->Text.size() && this->Text[this->Pos] != '\n')
      {
        this->Step();
      }
    }
    else if (c == '/' && this->At(this->Pos + 1) == '*')
    {
      const int line = this->Line, column = this->Column();
      this->Pos += 2;
      while (!(this->At(this->Pos) == '*' && this->At(this->Pos + 1) == '/'))
      {
        if (this->Pos >= this->Text.size())
        {
          Fail(line, column, "unterminated comment");
        }
        this->Step();
      }
      this->Pos += 2;
    }
    else
    {
      return;
    }
  }
}

void Lexer::Advance()
{
  this->SkipSpaceAndComments();
  Token& t = this->Lookahead;
  t = Token();
  t.Line = this->Line;
  t.Column = this->Column();
  if (this->Pos >= this->Text.size())
  {
    return;
  }
  const size_t start = this->Pos;
  const unsigned char c = static_cast<unsigned char>(this->Text[start]);
  const auto identifierChar = [](unsigned char x) {
    return std::isalnum(x) || x == '_' || x == '$';
  };
  if (std::isalpha(c) || c == '_' || c == '$')
  {
    while (identifierChar(static_cast<unsigned char>(this->At(this->Pos))))
    {
      ++this->Pos;
    }
    t.Kind = TokenKind::Identifier;
    t.Text = this->Text.substr(start, this->Pos - start);
  }
  else if (std::isdigit(c) ||
    (c == '.' && std::isdigit(static_cast<unsigned char>(this->At(start + 1)))))
  {
    const auto digits = [this] {
      while (std::isdigit(static_cast<unsigned char>(this->At(this->Pos))))
      {
        ++this->Pos;
      }
    };
    digits();
    if (this->At(this->Pos) == '.')
    {
      ++this->Pos;
      digits();
    }
    const char e = this->At(this->Pos), next = this->At(this->Pos + 1);
    const bool hasSign = (next == '+' || next == '-');
    if ((e == 'e' || e == 'E') &&
      std::isdigit(static_cast<unsigned char>(this->At(this->Pos + (hasSign ? 2 : 1)))))
    {
      this->Pos += hasSign ? 2 : 1;
      digits();
    }
    t.Kind = TokenKind::Number;
    t.Text = this->Text.substr(start, this->Pos - start);
    // from_chars: locale independent, and exact (round to nearest) like the JSON reader.
    std::from_chars(t.Text.data(), t.Text.data() + t.Text.size(), t.Number);
  }
  else if (c == '"')
  {
    ++this->Pos;
    t.Kind = TokenKind::String;
    while (this->At(this->Pos) != '"')
    {
      if (this->Pos >= this->Text.size())
      {
        Fail(t.Line, t.Column, "unterminated string");
      }
      char x = this->Text[this->Pos];
      if (x == '\\' && this->Pos + 1 < this->Text.size())
      {
        ++this->Pos;
        x = this->Text[this->Pos];
        x = x == 'n' ? '\n' : x == 't' ? '\t' : x == 'r' ? '\r' : x;
      }
      t.Text += x;
      this->Step();
    }
    ++this->Pos;
  }
  else if (std::strchr("()[]{},;=%#!*-+", c) && c != '\0')
  {
    ++this->Pos;
    t.Kind = TokenKind::Symbol;
    t.Text = std::string(1, static_cast<char>(c));
  }
  else
  {
    char shown[8];
    std::snprintf(shown, sizeof shown, std::isprint(c) ? "'%c'" : "0x%02x", c);
    Fail(t.Line, t.Column, std::string("unexpected character ") + shown);
  }
}

Value ParseValue(Lexer& lexer, Token first, int depth)
{
  Value v;
  v.Line = first.Line;
  v.Column = first.Column;
  double sign = 1;
  if (first.Is('-') || first.Is('+'))
  {
    sign = first.Is('-') ? -1 : 1;
    first = lexer.Take();
    const bool number = first.Kind == TokenKind::Number ||
      (first.Kind == TokenKind::Identifier && (first.Text == "inf" || first.Text == "nan"));
    if (!number)
    {
      Fail(first.Line, first.Column, "expected a number after the sign, found " + first.Describe());
    }
  }
  switch (first.Kind)
  {
    case TokenKind::Number:
      v.Type = Value::Kind::Number;
      v.Number = sign * first.Number;
      return v;
    case TokenKind::String:
      v.Type = Value::Kind::String;
      v.String = std::move(first.Text);
      return v;
    case TokenKind::Identifier:
      if (first.Text == "true" || first.Text == "false")
      {
        v.Type = Value::Kind::Bool;
        v.Number = first.Text == "true";
        return v;
      }
      if (first.Text == "inf" || first.Text == "nan")
      {
        v.Type = Value::Kind::Number;
        v.Number = first.Text == "inf" ? sign * Inf : std::numeric_limits<double>::quiet_NaN();
        return v;
      }
      if (first.Text == "undef")
      {
        return v;
      }
      break;
    default:
      if (first.Is('['))
      {
        if (depth >= MaxVectorDepth)
        {
          Fail(first.Line, first.Column,
            "vector nested deeper than " + std::to_string(MaxVectorDepth) + " levels");
        }
        v.Type = Value::Kind::Vector;
        if (lexer.Peek().Is(']'))
        {
          lexer.Take();
          return v;
        }
        while (true)
        {
          v.Items.push_back(ParseValue(lexer, lexer.Take(), depth + 1));
          const Token next = lexer.Take();
          if (next.Is(']'))
          {
            return v;
          }
          if (!next.Is(','))
          {
            Fail(
              next.Line, next.Column, "expected ',' or ']' in a vector, found " + next.Describe());
          }
        }
      }
      break;
  }
  // An export writes literals only; expressions mean the file is .scad source.
  Fail(first.Line, first.Column, "expected a literal value, found " + first.Describe());
}

Arguments ParseArguments(Lexer& lexer, const Token& module)
{
  Arguments args;
  args.Module = module.Text;
  lexer.Expect('(', ("after '" + module.Text + "'").c_str());
  if (lexer.Peek().Is(')'))
  {
    lexer.Take();
    return args;
  }
  while (true)
  {
    Token first = lexer.Take();
    if (first.Kind == TokenKind::Identifier && lexer.Peek().Is('='))
    {
      lexer.Take();
      std::string name = std::move(first.Text);
      args.Named.emplace_back(std::move(name), ParseValue(lexer, lexer.Take(), 0));
    }
    else
    {
      args.Positional.push_back(ParseValue(lexer, std::move(first), 0));
    }
    const Token next = lexer.Take();
    if (next.Is(')'))
    {
      return args;
    }
    if (!next.Is(','))
    {
      Fail(next.Line, next.Column,
        "expected ',' or ')' in the arguments of '" + module.Text + "', found " + next.Describe());
    }
  }
}

/** A colour name or hex string into rgba; false when unknown. */
/** 3x4 row-major affine maps, as in Primitive::Transform; the result is a * b. */
void Compose(const double a[12], const double b[12], double out[12])
{
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 4; ++j)
    {
      out[4 * i + j] = a[4 * i] * b[j] + a[4 * i + 1] * b[4 + j] + a[4 * i + 2] * b[8 + j] +
        (j == 3 ? a[4 * i + 3] : 0);
    }
  }
}

bool ColorArgument(const Arguments& args, double rgba[4])
{
  const Value* c = args.Get("c", 0);
  if (c && c->Type == Value::Kind::Vector)
  {
    if (c->Items.size() != 3 && c->Items.size() != 4)
    {
      args.Wrong(*c, "c", "[r, g, b] or [r, g, b, a]");
    }
    rgba[3] = 1;
    for (size_t i = 0; i < c->Items.size(); ++i)
    {
      if (c->Items[i].Type != Value::Kind::Number)
      {
        args.Wrong(c->Items[i], "c", "[r, g, b] or [r, g, b, a] of numbers");
      }
      rgba[i] = c->Items[i].Number;
    }
  }
  else if (c && c->Type == Value::Kind::String)
  {
    if (!NamedColor(c->String, rgba))
    {
      Fail(c->Line, c->Column, "color: unknown colour '" + c->String + "'");
    }
  }
  else if (c)
  {
    args.Wrong(*c, "c", "a colour vector or name");
  }
  else
  {
    return false; // color() without a colour leaves the inherited one
  }
  rgba[3] = args.Number("alpha", 1, rgba[3]);
  return true;
}

void AffineMatrix(const Arguments& args, double local[12])
{
  const Value* m = args.Get("m", 0);
  double full[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
  if (m)
  {
    // As OpenSCAD: the given rows and columns replace those of the identity.
    if (m->Type != Value::Kind::Vector || m->Items.size() > 4)
    {
      args.Wrong(*m, "m", "a 4x4 matrix");
    }
    for (size_t i = 0; i < m->Items.size(); ++i)
    {
      const Value& row = m->Items[i];
      if (row.Type != Value::Kind::Vector || row.Items.size() > 4)
      {
        args.Wrong(row, "m", "a 4x4 matrix");
      }
      for (size_t j = 0; j < row.Items.size(); ++j)
      {
        if (row.Items[j].Type != Value::Kind::Number)
        {
          args.Wrong(row.Items[j], "m", "a 4x4 matrix of numbers");
        }
        full[4 * i + j] = row.Items[j].Number;
      }
    }
    if (full[12] != 0 || full[13] != 0 || full[14] != 0 || full[15] != 1)
    {
      args.Wrong(*m, "m", "affine (last row 0 0 0 1): projective transforms are not supported");
    }
  }
  std::copy(full, full + 12, local);
}

bool NamedColor(std::string name, double rgba[4])
{
  if (!name.empty() && name[0] == '#')
  {
    return HexColor(name, rgba);
  }
  for (char& c : name)
  {
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  if (name == "transparent")
  {
    rgba[0] = rgba[1] = rgba[2] = rgba[3] = 0;
    return true;
  }
  const char* found = name.empty() ? nullptr : std::strstr(ColorNames, (" " + name + " ").c_str());
  return found && HexColor("#" + std::string(found + name.size() + 2, 6), rgba);
}
}
}
