// SPDX-License-Identifier: BSD-3-Clause
#include "csgOpenSCADText.h"

#include "csgPrimitiveTessellation.h"
#include "csgTreeToMesh.h"

#include <fontconfig/fontconfig.h>
#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_GLYPH_H
#include FT_OUTLINE_H
#include FT_TRUETYPE_IDS_H
#include <hb-ft.h>
#include <hb.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace csg
{
namespace openscad
{
namespace
{
// OpenSCAD 2021.01 lays text out at one fixed em of 100 * 1000 (26.6 points at 100 dpi, hinted)
// whatever the size, then divides outline coordinates by 1000 but glyph advances, offsets and
// boxes by 64 * 16, scaled by size / 100: its spacing is 1000/1024 of the font's, and layouts
// match its own (checked against its STL) only with both scales kept.
constexpr FT_F26Dot6 CharSize = 100 * 1000;
constexpr double MetricDivisor = CharSize * 1.024;
constexpr FT_UInt Dpi = 100;
constexpr const char* DefaultFont = "Liberation Sans:style=Regular";

FcConfig* FontConfig()
{
  static const std::unique_ptr<FcConfig, decltype(&FcConfigDestroy)> config(
    [] {
      FcConfig* c = FcInitLoadConfigAndFonts();
      const char* extra = std::getenv("OPENSCAD_FONT_PATH");
      for (std::string paths = extra ? extra : ""; c && !paths.empty();)
      {
        const size_t colon = paths.find(':');
        const std::string dir = paths.substr(0, colon);
        FcConfigAppFontAddDir(c, reinterpret_cast<const FcChar8*>(dir.c_str()));
        paths = colon == std::string::npos ? "" : paths.substr(colon + 1);
      }
      return c;
    }(),
    &FcConfigDestroy);
  return config.get();
}

using Library = std::unique_ptr<FT_LibraryRec_, decltype(&FT_Done_FreeType)>;
using Face = std::unique_ptr<FT_FaceRec_, decltype(&FT_Done_Face)>;

/** The face fontconfig matches to the name as OpenSCAD's FontCache asks for it (a scalable
 * outline font), with a Unicode character map where it has one. */
Face MatchFace(FT_Library library, const std::string& name, int line, int column)
{
  FcConfig* config = FontConfig();
  std::unique_ptr<FcPattern, decltype(&FcPatternDestroy)> pattern(
    FcNameParse(reinterpret_cast<const FcChar8*>(name.c_str())), &FcPatternDestroy);
  if (!config || !pattern)
  {
    Fail(line, column, "text: fontconfig cannot read the font name '" + name + "'");
  }
  FcPatternAddBool(pattern.get(), FC_OUTLINE, FcTrue);
  FcPatternAddBool(pattern.get(), FC_SCALABLE, FcTrue);
  FcConfigSubstitute(config, pattern.get(), FcMatchPattern);
  FcDefaultSubstitute(pattern.get());
  FcResult result;
  std::unique_ptr<FcPattern, decltype(&FcPatternDestroy)> match(
    FcFontMatch(config, pattern.get(), &result), &FcPatternDestroy);
  FcChar8* file = nullptr;
  int index = 0;
  FT_Face face = nullptr;
  if (!match || FcPatternGetString(match.get(), FC_FILE, 0, &file) != FcResultMatch ||
    FcPatternGetInteger(match.get(), FC_INDEX, 0, &index) != FcResultMatch ||
    FT_New_Face(library, reinterpret_cast<const char*>(file), index, &face) != 0)
  {
    Fail(line, column,
      "text: no font found for '" + name +
        "' (install one, e.g. "
        "fonts-liberation2, or name a directory in OPENSCAD_FONT_PATH)");
  }
  if (FT_Select_Charmap(face, FT_ENCODING_UNICODE) != 0)
  {
    // OpenSCAD's fallbacks, in its order.
    static const std::pair<int, int> maps[] = { { TT_PLATFORM_MICROSOFT, TT_MS_ID_UNICODE_CS },
      { TT_PLATFORM_ISO, TT_ISO_ID_10646 }, { TT_PLATFORM_APPLE_UNICODE, -1 },
      { TT_PLATFORM_MICROSOFT, TT_MS_ID_SYMBOL_CS }, { TT_PLATFORM_MACINTOSH, TT_MAC_ID_ROMAN },
      { TT_PLATFORM_ISO, TT_ISO_ID_8859_1 }, { TT_PLATFORM_ISO, TT_ISO_ID_7BIT_ASCII } };
    bool selected = false;
    for (const auto& [platform, encoding] : maps)
    {
      for (FT_Int m = 0; m < face->num_charmaps && !selected; ++m)
      {
        const FT_CharMap map = face->charmaps[m];
        selected = map->platform_id == platform && (encoding < 0 || map->encoding_id == encoding) &&
          FT_Set_Charmap(face, map) == 0;
      }
    }
  }
  return Face(face, &FT_Done_Face);
}

/** A Windows symbol font keeps its glyphs at U+F000 + the character (OpenSCAD maps them). */
bool IsSymbolFont(FT_Face face)
{
  FT_UInt glyph = 0;
  return face->charmap && face->charmap->platform_id == TT_PLATFORM_MICROSOFT &&
    face->charmap->encoding_id == TT_MS_ID_SYMBOL_CS && FT_Get_First_Char(face, &glyph) >= 0xf000 &&
    glyph != 0;
}

/** OpenSCAD's DrawingCallback: glyph outlines at their place in the line, curves cut into
 * `Pieces` equal parameter steps. */
struct Pen
{
  std::vector<std::vector<Point2>>* Outlines;
  unsigned Pieces;
  double Scale; // of outline coordinates
  double Offset[2] = { 0, 0 }, Advance[2] = { 0, 0 }, At[2] = { 0, 0 };

  void Add(double x, double y)
  {
    this->Outlines->back().push_back(
      { x + this->Offset[0] + this->Advance[0], y + this->Offset[1] + this->Advance[1] });
    this->At[0] = x;
    this->At[1] = y;
  }

  static Pen& Of(void* user) { return *static_cast<Pen*>(user); }
  static double X(const FT_Vector* v, void* user) { return v->x * Of(user).Scale; }
  static double Y(const FT_Vector* v, void* user) { return v->y * Of(user).Scale; }

  static int MoveTo(const FT_Vector* to, void* user)
  {
    Pen& pen = Of(user);
    pen.Outlines->emplace_back();
    pen.Add(X(to, user), Y(to, user));
    return 0;
  }
  static int LineTo(const FT_Vector* to, void* user)
  {
    Of(user).Add(X(to, user), Y(to, user));
    return 0;
  }
  static int ConicTo(const FT_Vector* c, const FT_Vector* to, void* user)
  {
    Pen& pen = Of(user);
    const double p[2] = { pen.At[0], pen.At[1] };
    for (unsigned k = 1; k <= pen.Pieces; ++k)
    {
      const double a = k * (1.0 / pen.Pieces), b = 1 - a;
      pen.Add(p[0] * (b * b) + X(c, user) * 2 * b * a + X(to, user) * (a * a),
        p[1] * (b * b) + Y(c, user) * 2 * b * a + Y(to, user) * (a * a));
    }
    return 0;
  }
  static int CubicTo(const FT_Vector* c1, const FT_Vector* c2, const FT_Vector* to, void* user)
  {
    Pen& pen = Of(user);
    const double p[2] = { pen.At[0], pen.At[1] };
    for (unsigned k = 1; k <= pen.Pieces; ++k)
    {
      const double a = k * (1.0 / pen.Pieces), b = 1 - a;
      pen.Add(p[0] * (b * b * b) + X(c1, user) * 3 * (b * b) * a + X(c2, user) * 3 * b * (a * a) +
          X(to, user) * (a * a * a),
        p[1] * (b * b * b) + Y(c1, user) * 3 * (b * b) * a + Y(c2, user) * 3 * b * (a * a) +
          Y(to, user) * (a * a * a));
    }
    return 0;
  }
};

std::string StringArgument(
  const Arguments& args, const char* name, int position, const char* fallback)
{
  const Value* v = args.Get(name, position);
  if (v && v->Type != Value::Kind::String)
  {
    args.Wrong(*v, name, "a string");
  }
  return v ? v->String : fallback;
}

using Buffer = std::unique_ptr<hb_buffer_t, decltype(&hb_buffer_destroy)>;

/** The text's characters in the shaping buffer, a symbol font's moved to its page. */
void AddText(hb_buffer_t* buffer, const std::string& text, bool symbolFont)
{
  if (!symbolFont)
  {
    hb_buffer_add_utf8(buffer, text.c_str(), static_cast<int>(text.size()), 0, -1);
    return;
  }
  Buffer decoded(hb_buffer_create(), &hb_buffer_destroy);
  hb_buffer_add_utf8(decoded.get(), text.c_str(), static_cast<int>(text.size()), 0, -1);
  unsigned count = 0;
  const hb_glyph_info_t* info = hb_buffer_get_glyph_infos(decoded.get(), &count);
  std::vector<hb_codepoint_t> codes;
  for (unsigned k = 0; k < count; ++k)
  {
    codes.push_back(info[k].codepoint < 0x100 ? 0xf000 + info[k].codepoint : info[k].codepoint);
  }
  hb_buffer_add_codepoints(buffer, codes.data(), static_cast<int>(codes.size()), 0, -1);
}
}

Planar Text(const Arguments& args, const OpenSCADFacets& facets, const double transform[12],
  int line, int column)
{
  const std::string text = StringArgument(args, "text", 0, "");
  const double size = args.Number("size", 1, 10);
  std::string font = StringArgument(args, "font", 2, "");
  font.erase(0, font.find_first_not_of(" \t\n"));
  font.erase(font.find_last_not_of(" \t\n") + 1);
  const std::string direction = StringArgument(args, "direction", -1, "");
  const std::string language = StringArgument(args, "language", -1, "en");
  const std::string script = StringArgument(args, "script", -1, "");
  const std::string halign = StringArgument(args, "halign", -1, "left");
  const std::string valign = StringArgument(args, "valign", -1, "baseline");
  const double spacing = args.Number("spacing", -1, 1);

  const double metricScale = size / MetricDivisor;
  FT_Library library = nullptr;
  if (FT_Init_FreeType(&library) != 0)
  {
    Fail(line, column, "text: FreeType cannot start");
  }
  const Library ownLibrary(library, &FT_Done_FreeType);
  const Face face = MatchFace(library, font.empty() ? DefaultFont : font, line, column);
  Planar glyphs;
  if (text.empty() || FT_Set_Char_Size(face.get(), 0, CharSize, Dpi, Dpi) != 0)
  {
    return glyphs;
  }

  const std::unique_ptr<hb_font_t, decltype(&hb_font_destroy)> shaper(
    hb_ft_font_create(face.get(), nullptr), &hb_font_destroy);
  const Buffer buffer(hb_buffer_create(), &hb_buffer_destroy);
  hb_buffer_set_direction(buffer.get(), hb_direction_from_string(direction.c_str(), -1));
  hb_buffer_set_script(buffer.get(), hb_script_from_string(script.c_str(), -1));
  hb_buffer_set_language(buffer.get(), hb_language_from_string(language.c_str(), -1));
  AddText(buffer.get(), text, IsSymbolFont(face.get()));
  hb_buffer_guess_segment_properties(buffer.get()); // what OpenSCAD detects when not given
  hb_shape(shaper.get(), buffer.get(), nullptr, 0);
  unsigned count = 0;
  const hb_glyph_info_t* info = hb_buffer_get_glyph_infos(buffer.get(), &count);
  const hb_glyph_position_t* position = hb_buffer_get_glyph_positions(buffer.get(), &count);

  struct Placed
  {
    std::unique_ptr<FT_GlyphRec_, decltype(&FT_Done_Glyph)> Glyph;
    const hb_glyph_position_t* Position;
  };
  std::vector<Placed> run;
  for (unsigned k = 0; k < count; ++k)
  {
    FT_Glyph glyph = nullptr;
    if (FT_Load_Glyph(face.get(), info[k].codepoint, FT_LOAD_DEFAULT) == 0 &&
      FT_Get_Glyph(face.get()->glyph, &glyph) == 0)
    {
      run.push_back({ { glyph, &FT_Done_Glyph }, position + k });
    }
  }

  const bool horizontal = HB_DIRECTION_IS_HORIZONTAL(hb_buffer_get_direction(buffer.get()));
  double width = 0, ascend = 0, descend = 0;
  for (const Placed& p : run)
  {
    FT_BBox box;
    FT_Glyph_Get_CBox(p.Glyph.get(), FT_GLYPH_BBOX_GRIDFIT, &box);
    if (horizontal)
    {
      width += p.Position->x_advance * metricScale * spacing;
      ascend = std::max(ascend, box.yMax * metricScale);
      descend = std::max(descend, -box.yMin * metricScale);
    }
    else
    {
      width = std::max(width, (box.xMax - box.xMin) * metricScale);
      ascend += p.Position->y_advance * metricScale * spacing;
    }
  }
  const double x0 = halign == "right" ? -width : halign == "center" ? -width / 2.0 : 0;
  const double y0 = valign == "top" ? -ascend
    : valign == "center"            ? descend / 2.0 - ascend / 2.0
    : valign == "bottom"            ? descend
                                    : 0;

  const double fragments = CircleSegments(size, OpenSCADTessellation(facets));
  Pen pen{ &glyphs.Outlines, static_cast<unsigned>(std::max(std::floor(fragments / 8) + 1, 2.0)),
    size / CharSize };
  const FT_Outline_Funcs draw = { &Pen::MoveTo, &Pen::LineTo, &Pen::ConicTo, &Pen::CubicTo, 0, 0 };
  for (const Placed& p : run)
  {
    pen.Offset[0] = x0 + p.Position->x_offset * metricScale;
    pen.Offset[1] = y0 + p.Position->y_offset * metricScale;
    if (p.Glyph->format == FT_GLYPH_FORMAT_OUTLINE)
    {
      FT_Outline_Decompose(&reinterpret_cast<FT_OutlineGlyph>(p.Glyph.get())->outline, &draw, &pen);
    }
    pen.Advance[0] += p.Position->x_advance * metricScale * spacing;
    pen.Advance[1] += p.Position->y_advance * metricScale * spacing;
  }
  return Transformed(glyphs, transform); // the glyphs' union under the nonzero rule
}
}
}
