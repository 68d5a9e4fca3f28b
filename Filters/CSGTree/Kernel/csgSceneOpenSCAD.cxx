// SPDX-License-Identifier: BSD-3-Clause
#include "csgSceneOpenSCAD.h"

#include "csgOpenSCADSyntax.h"

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <utility>

namespace csg
{
namespace
{
using namespace openscad;
constexpr double Inf = std::numeric_limits<double>::infinity();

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

enum class Module : uint8_t
{
  Union,
  Intersection,
  Difference,
  Multmatrix,
  Color,
  Sphere,
  Cube,
  Cylinder
};

/** The supported module, or an error naming the construct. */
Module Classify(const Token& name)
{
  static const std::pair<const char*, Module> known[] = { { "union", Module::Union },
    { "group", Module::Union }, { "render", Module::Union },
    { "intersection", Module::Intersection }, { "difference", Module::Difference },
    { "multmatrix", Module::Multmatrix }, { "color", Module::Color }, { "sphere", Module::Sphere },
    { "cube", Module::Cube }, { "cylinder", Module::Cylinder } };
  for (const auto& [text, module] : known)
  {
    if (name.Text == text)
    {
      return module;
    }
  }
  // Names that only .scad source uses: the export writes transforms as multmatrix.
  static const char* const source[] = { "module", "function", "for", "if", "else", "let", "include",
    "use", "each", "echo", "assert", "intersection_for", "translate", "rotate", "scale", "mirror",
    "children" };
  std::string hint = " (supported: union, difference, intersection, group, render, multmatrix, "
                     "color, sphere, cube, cylinder)";
  for (const char* s : source)
  {
    if (name.Text == s)
    {
      hint = " (OpenSCAD source: export the CSG tree with `openscad -o model.csg model.scad`)";
    }
  }
  Fail(name.Line, name.Column, "unsupported construct '" + name.Text + "'" + hint);
}

/** An open instantiation whose children are still being read. */
struct Frame
{
  Module Op = Module::Union;
  bool Braced = true; // false: the next statement is its only child
  bool Drop = false;  // '%' or '*': the result leaves the parent's children
  bool Root = false;  // '!': the result is the model
  double Transform[12] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0 };
  bool HasColor = false;
  double Color[4] = { 1, 1, 1, 1 };
  std::vector<int32_t> Children; // node ids; Empty for an empty solid
  std::string Name;
  int Line = 1, Column = 1;
};

constexpr int32_t Empty = -1;

class Importer
{
public:
  Importer(const std::string& text, Scene& scene, std::vector<OpenSCADFacets>& facets)
    : Lex(text)
    , Out(scene)
    , Facets(facets)
  {
  }

  /** The root node of the model (Empty when it has no solid). */
  int32_t Run()
  {
    this->Frames.emplace_back(); // the file: a union closed by the end of the text
    while (true)
    {
      const Token& t = this->Lex.Peek();
      if (t.Kind == TokenKind::End)
      {
        break;
      }
      if (t.Is('}'))
      {
        if (this->Frames.size() == 1 || !this->Frames.back().Braced)
        {
          Fail(t.Line, t.Column,
            this->Frames.size() == 1
              ? "unexpected '}'"
              : "expected a child statement after '" + this->Frames.back().Name + "'");
        }
        this->Lex.Take();
        this->Close();
      }
      else if (t.Is(';'))
      {
        this->Lex.Take(); // an empty statement
      }
      else
      {
        this->Statement();
      }
    }
    if (this->Frames.size() > 1)
    {
      const Frame& open = this->Frames.back();
      const Token& end = this->Lex.Peek();
      Fail(end.Line, end.Column,
        open.Braced
          ? "missing '}' of '" + open.Name + "' opened at line " + std::to_string(open.Line)
          : "expected a child statement after '" + open.Name + "' at line " +
            std::to_string(open.Line));
    }
    return this->HasRoot ? this->RootResult : this->Fold(this->Frames.front());
  }

private:
  void Statement()
  {
    bool drop = false, root = false;
    while (this->Lex.Peek().Is('%') || this->Lex.Peek().Is('*') || this->Lex.Peek().Is('#') ||
      this->Lex.Peek().Is('!'))
    {
      const char m = this->Lex.Take().Text[0];
      drop = drop || m == '%' || m == '*';
      root = root || m == '!';
    }
    const Token name = this->Lex.Take();
    if (name.Kind != TokenKind::Identifier)
    {
      Fail(name.Line, name.Column, "expected a module name, found " + name.Describe());
    }
    const Module module = Classify(name);
    const Arguments args = ParseArguments(this->Lex, name);

    // The context a '!' subtree gets is the file's: no enclosing transform or colour.
    static const Frame file;
    const Frame& parent = root ? file : this->Frames.back();
    Frame frame;
    frame.Op = module;
    frame.Drop = drop;
    frame.Root = root;
    frame.Name = name.Text;
    frame.Line = name.Line;
    frame.Column = name.Column;
    std::copy(parent.Transform, parent.Transform + 12, frame.Transform);
    frame.HasColor = parent.HasColor;
    std::copy(parent.Color, parent.Color + 4, frame.Color);

    if (module == Module::Sphere || module == Module::Cube || module == Module::Cylinder)
    {
      this->Lex.Expect(
        ';', ("after '" + name.Text + "(...)' (a primitive has no children)").c_str());
      this->Deliver(this->AddPrimitive(module, args, frame), drop, root);
      return;
    }
    if (module == Module::Multmatrix)
    {
      double local[12];
      this->Matrix(args, local);
      double composed[12];
      Compose(frame.Transform, local, composed);
      std::copy(composed, composed + 12, frame.Transform);
    }
    else if (module == Module::Color)
    {
      this->SetColor(args, frame);
    }
    if (this->Lex.Peek().Is(';'))
    {
      this->Lex.Take();
      this->Frames.push_back(std::move(frame));
      this->Close();
      return;
    }
    frame.Braced = this->Lex.Peek().Is('{');
    if (frame.Braced)
    {
      this->Lex.Take();
    }
    this->Frames.push_back(std::move(frame));
  }

  /** Pops the innermost frame and hands its solid to its parent. */
  void Close()
  {
    const Frame frame = std::move(this->Frames.back());
    this->Frames.pop_back();
    this->Deliver(this->Fold(frame), frame.Drop, frame.Root);
  }

  /**
   * Appends a finished solid to the innermost frame; a brace-less frame is then complete
   * and closes too, in a loop so that long chains of them do not recurse.
   */
  void Deliver(int32_t solid, bool drop, bool root)
  {
    while (!drop)
    {
      if (root)
      {
        if (!this->HasRoot)
        {
          this->HasRoot = true;
          this->RootResult = solid;
        }
        return;
      }
      Frame& parent = this->Frames.back();
      parent.Children.push_back(solid);
      if (parent.Braced)
      {
        return;
      }
      const Frame done = std::move(parent);
      this->Frames.pop_back();
      solid = this->Fold(done);
      drop = done.Drop;
      root = done.Root;
    }
  }

  /** OpenSCAD's empty-solid rules, then a left fold into binary nodes. */
  int32_t Fold(const Frame& frame)
  {
    const std::vector<int32_t>& c = frame.Children;
    NodeType type = NodeType::Union;
    if (frame.Op == Module::Intersection)
    {
      for (const int32_t child : c)
      {
        if (child == Empty)
        {
          return Empty;
        }
      }
      type = NodeType::Intersection;
    }
    else if (frame.Op == Module::Difference)
    {
      if (c.empty() || c[0] == Empty)
      {
        return Empty;
      }
      type = NodeType::Difference;
    }
    int32_t result = Empty;
    for (const int32_t child : c)
    {
      if (child != Empty)
      {
        result = result == Empty ? child : this->Out.AddOperation(type, result, child);
      }
    }
    return result;
  }

  void Matrix(const Arguments& args, double local[12])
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

  void SetColor(const Arguments& args, Frame& frame)
  {
    const Value* c = args.Get("c", 0);
    if (c && c->Type == Value::Kind::Vector)
    {
      if (c->Items.size() != 3 && c->Items.size() != 4)
      {
        args.Wrong(*c, "c", "[r, g, b] or [r, g, b, a]");
      }
      frame.Color[3] = 1;
      for (size_t i = 0; i < c->Items.size(); ++i)
      {
        if (c->Items[i].Type != Value::Kind::Number)
        {
          args.Wrong(c->Items[i], "c", "[r, g, b] or [r, g, b, a] of numbers");
        }
        frame.Color[i] = c->Items[i].Number;
      }
    }
    else if (c && c->Type == Value::Kind::String)
    {
      if (!NamedColor(c->String, frame.Color))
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
      return; // color() without a colour leaves the inherited one
    }
    frame.HasColor = true;
    frame.Color[3] = args.Number("alpha", 1, frame.Color[3]);
  }

  /** r or d/2 (d wins, as in OpenSCAD); NaN when neither is given. */
  static double Radius(const Arguments& args, const char* r, const char* d, int position)
  {
    const double diameter = args.Number(d, -1, std::numeric_limits<double>::quiet_NaN());
    return std::isnan(diameter) ? args.Number(r, position, std::numeric_limits<double>::quiet_NaN())
                                : diameter / 2;
  }

  /** The primitive's leaf, or Empty when it has no volume. */
  int32_t AddPrimitive(Module module, const Arguments& args, const Frame& context)
  {
    OpenSCADFacets facets;
    facets.Fn = args.Number("$fn", -1, facets.Fn);
    facets.Fa = args.Number("$fa", -1, facets.Fa);
    facets.Fs = args.Number("$fs", -1, facets.Fs);
    const auto positive = [](double x) { return x > 0 && x < Inf; };
    Primitive prim;
    if (module == Module::Sphere)
    {
      const double r = Radius(args, "r", "d", 0);
      const double radius = std::isnan(r) ? 1 : r;
      if (!positive(radius))
      {
        return Empty;
      }
      prim = MakeSphere(Vec3(), radius);
    }
    else if (module == Module::Cube)
    {
      Vec3 size(1, 1, 1);
      if (const Value* s = args.Get("size", 0))
      {
        if (s->Type == Value::Kind::Number)
        {
          size = Vec3(s->Number, s->Number, s->Number);
        }
        else if (s->Type == Value::Kind::Vector && s->Items.size() == 3 &&
          s->Items[0].Type == Value::Kind::Number && s->Items[1].Type == Value::Kind::Number &&
          s->Items[2].Type == Value::Kind::Number)
        {
          size = Vec3(s->Items[0].Number, s->Items[1].Number, s->Items[2].Number);
        }
        else
        {
          args.Wrong(*s, "size", "a number or [x, y, z]");
        }
      }
      if (!(positive(size.x) && positive(size.y) && positive(size.z)))
      {
        return Empty;
      }
      const Vec3 lo = args.Flag("center", 1) ? -0.5 * size : Vec3();
      prim = MakeBox(lo, lo + size);
    }
    else
    {
      const double h = args.Number("h", 0, 1);
      const double r = Radius(args, "r", "d", -1);
      const double r1 = Radius(args, "r1", "d1", 1), r2 = Radius(args, "r2", "d2", 2);
      const double bottom = !std::isnan(r1) ? r1 : !std::isnan(r) ? r : 1;
      const double top = !std::isnan(r2) ? r2 : !std::isnan(r) ? r : 1;
      if (!positive(h) || !(bottom >= 0 && top >= 0 && bottom < Inf && top < Inf) ||
        bottom + top == 0)
      {
        return Empty;
      }
      const double z0 = args.Flag("center", 3) ? -h / 2 : 0;
      const Vec3 p0(0, 0, z0), p1(0, 0, z0 + h);
      prim = bottom == top ? MakeCylinder(p0, p1, bottom) : MakeCone(p0, p1, bottom, top);
    }

    const double* m = context.Transform;
    for (int i = 0; i < 12; ++i)
    {
      if (!std::isfinite(m[i]))
      {
        return Empty; // OpenSCAD does not render under a NaN or infinite transform
      }
    }
    if (m[0] == 1 && m[1] == 0 && m[2] == 0 && m[4] == 0 && m[5] == 1 && m[6] == 0 && m[8] == 0 &&
      m[9] == 0 && m[10] == 1)
    {
      // A pure translation is baked into the parameters: no per-ray transform cost.
      const Vec3 t(m[3], m[7], m[11]);
      prim.A = prim.A + t;
      if (module != Module::Sphere)
      {
        prim.B = prim.B + t;
      }
    }
    else
    {
      const double full[16] = { m[0], m[1], m[2], m[3], m[4], m[5], m[6], m[7], m[8], m[9], m[10],
        m[11], 0, 0, 0, 1 };
      if (!SetTransform(prim, full))
      {
        return Empty; // singular: flattened to no volume
      }
    }
    const std::string problem = CheckPrimitive(prim);
    if (!problem.empty())
    {
      Fail(context.Line, context.Column, context.Name + ": " + problem);
    }
    prim.HasColor = context.HasColor;
    std::copy(context.Color, context.Color + 4, prim.Color);
    this->Facets.push_back(facets);
    return this->Out.AddLeaf(this->Out.AddPrimitive(prim));
  }

  Lexer Lex;
  Scene& Out;
  std::vector<OpenSCADFacets>& Facets;
  std::vector<Frame> Frames;
  bool HasRoot = false;
  int32_t RootResult = Empty;
};

/**
 * Keeps only what is under root, in creation order: empty-solid rules, '%' and '!'
 * leave unreferenced nodes behind. Children precede parents, so order preserves ids'
 * validity and the file order of the primitives.
 */
void Compact(Scene& scene, std::vector<OpenSCADFacets>& facets, int32_t root)
{
  const size_t n = scene.Nodes.size();
  std::vector<int32_t> nodeId(n, -1), primId(scene.Primitives.size(), -1);
  std::vector<int32_t> todo{ root };
  while (!todo.empty())
  {
    const int32_t i = todo.back();
    todo.pop_back();
    nodeId[i] = 0;
    const Node& node = scene.Nodes[i];
    if (node.Type == NodeType::Primitive)
    {
      primId[node.Primitive] = 0;
    }
    else
    {
      todo.push_back(node.Left);
      todo.push_back(node.Right);
    }
  }
  Scene out;
  std::vector<OpenSCADFacets> keptFacets;
  for (size_t p = 0; p < primId.size(); ++p)
  {
    if (primId[p] == 0)
    {
      primId[p] = out.AddPrimitive(scene.Primitives[p]);
      keptFacets.push_back(facets[p]);
    }
  }
  for (size_t i = 0; i < n; ++i)
  {
    if (nodeId[i] == 0)
    {
      const Node& node = scene.Nodes[i];
      nodeId[i] = node.Type == NodeType::Primitive
        ? out.AddLeaf(primId[node.Primitive])
        : out.AddOperation(node.Type, nodeId[node.Left], nodeId[node.Right]);
    }
  }
  out.Root = nodeId[root];
  scene = std::move(out);
  facets = std::move(keptFacets);
}
}

bool ReadSceneOpenSCAD(
  const std::string& text, Scene& scene, std::string* error, std::vector<OpenSCADFacets>* facets)
{
  Scene result;
  std::vector<OpenSCADFacets> hints;
  int32_t root = Empty;
  try
  {
    Importer importer(text, result, hints);
    root = importer.Run();
  }
  catch (const LocatedError& e)
  {
    if (error)
    {
      *error = "line " + std::to_string(e.Line) + ", column " + std::to_string(e.Column) + ": " +
        e.Message;
    }
    return false;
  }
  if (root == Empty)
  {
    if (error)
    {
      *error = "the model is empty (no solid with volume)";
    }
    return false;
  }
  Compact(result, hints, root);
  std::string problem;
  if (!result.Finalize(&problem))
  {
    if (error)
    {
      *error = problem;
    }
    return false;
  }
  scene = std::move(result);
  if (facets)
  {
    *facets = std::move(hints);
  }
  return true;
}

bool ReadSceneOpenSCADFile(
  const std::string& path, Scene& scene, std::string* error, std::vector<OpenSCADFacets>* facets)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    if (error)
    {
      *error = path + ": cannot open";
    }
    return false;
  }
  std::ostringstream text;
  text << in.rdbuf();
  if (!ReadSceneOpenSCAD(text.str(), scene, error, facets))
  {
    if (error)
    {
      *error = path + ": " + *error;
    }
    return false;
  }
  return true;
}
}
