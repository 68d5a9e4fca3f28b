// SPDX-License-Identifier: BSD-3-Clause
#include "csgSceneOpenSCAD.h"

#include "csgOpenSCADExtrusion.h"
#include "csgOpenSCADMeshNodes.h"
#include "csgOpenSCADMinkowski.h"
#include "csgOpenSCADModules.h"
#include "csgOpenSCADPlanar.h"
#include "csgOpenSCADProjection.h"
#include "csgOpenSCADResize.h"
#include "csgOpenSCADSolids.h"
#include "csgOpenSCADSyntax.h"
#include "csgOpenSCADText.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>
#include <utility>

namespace csg
{
namespace
{
using namespace openscad;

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
  std::vector<int32_t> Children; // node ids, 2D shape ids (ShapeId) or Empty
  std::string Name;
  int Line = 1, Column = 1;
  // Of a frame that works in its own plane (extrusions, offset): its arguments, and where
  // its result goes, the children being read in its own coordinates.
  Arguments Args;
  double Placement[12] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0 };
};

constexpr int32_t Empty = -1;

/** 2D shapes are numbered below Empty: shape k is -2 - k. */
int32_t ShapeId(size_t k)
{
  return -2 - static_cast<int32_t>(k);
}
bool IsShape(int32_t id)
{
  return id < Empty;
}
const double Identity[12] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0 };

bool Finite(const double m[12])
{
  return std::all_of(m, m + 12, [](double x) { return std::isfinite(x); });
}

double Determinant(const double m[12])
{
  return m[0] * (m[5] * m[10] - m[6] * m[9]) - m[1] * (m[4] * m[10] - m[6] * m[8]) +
    m[2] * (m[4] * m[9] - m[5] * m[8]);
}

class Importer
{
public:
  Importer(const std::string& text, Scene& scene, std::vector<OpenSCADFacets>& facets,
    const std::string* importDirectory)
    : Lex(text)
    , Out(scene)
    , Facets(facets)
    , ImportDirectory(importDirectory)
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
    const int32_t model = this->HasRoot ? this->RootResult : this->Fold(this->Frames.front());
    if (IsShape(model))
    {
      Fail(1, 1, "the model is 2D (no solid to mesh: OpenSCAD exports it as DXF or SVG)");
    }
    return model;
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

    if (module == Module::Sphere || module == Module::Cube || module == Module::Cylinder ||
      module == Module::Polyhedron || module == Module::Import || module == Module::Square ||
      module == Module::Circle || module == Module::Polygon || module == Module::Text)
    {
      this->Lex.Expect(
        ';', ("after '" + name.Text + "(...)' (a primitive has no children)").c_str());
      this->Deliver(this->AddPrimitive(module, args, frame), drop, root);
      return;
    }
    if (module == Module::Multmatrix)
    {
      double local[12];
      AffineMatrix(args, local);
      double composed[12];
      Compose(frame.Transform, local, composed);
      std::copy(composed, composed + 12, frame.Transform);
    }
    else if (module == Module::Color)
    {
      frame.HasColor |= ColorArgument(args, frame.Color);
    }
    else if (module == Module::LinearExtrude || module == Module::RotateExtrude ||
      module == Module::Offset || module == Module::Resize || module == Module::Projection)
    {
      frame.Args = args;
      std::copy(frame.Transform, frame.Transform + 12, frame.Placement);
      std::copy(Identity, Identity + 12, frame.Transform);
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
    // As OpenSCAD's evaluator: the first child with geometry sets the operation's dimension
    // (an extrusion's and offset's are 2D), children of the other one count as empty (with
    // OpenSCAD's warning "Ignoring 2D child object for 3D operation").
    const auto first = std::find_if(
      frame.Children.begin(), frame.Children.end(), [](int32_t c) { return c != Empty; });
    const bool planar = frame.Op == Module::LinearExtrude || frame.Op == Module::RotateExtrude ||
      frame.Op == Module::Offset ||
      (frame.Op != Module::Projection && first != frame.Children.end() && IsShape(*first));
    std::vector<int32_t> c;
    std::transform(frame.Children.begin(), frame.Children.end(), std::back_inserter(c),
      [planar](int32_t child) { return IsShape(child) == planar ? child : Empty; });
    if (frame.Op == Module::Hull)
    {
      return planar ? this->AddShape(ConvexHull2(this->ShapesOf(c))) : this->Hull(frame, c);
    }
    if (frame.Op == Module::Minkowski)
    {
      return this->Minkowski(frame, c, planar);
    }
    if (frame.Op == Module::Projection)
    {
      return this->Projection(frame, c);
    }
    if (planar)
    {
      return this->Planar(frame, c);
    }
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
    return frame.Op == Module::Resize && result != Empty ? this->Resize(frame, result) : result;
  }

  /** projection() of the union of its solid children, read in its own coordinates. */
  int32_t Projection(const Frame& frame, const std::vector<int32_t>& children)
  {
    Frame all = frame;
    all.Op = Module::Union;
    all.Children = children;
    const int32_t solid = this->Fold(all);
    if (solid == Empty)
    {
      return Empty;
    }
    const Value* cut = frame.Args.Get("cut");
    if (cut && cut->Type != Value::Kind::Bool && cut->Type != Value::Kind::Number)
    {
      frame.Args.Wrong(*cut, "cut", "true or false");
    }
    openscad::Planar shape;
    std::string error;
    if (!openscad::Projection(
          this->Out, this->Facets, solid, cut && cut->Number != 0, shape, error))
    {
      Fail(frame.Line, frame.Column, "projection: " + error);
    }
    return this->AddShape(Transformed(shape, frame.Placement));
  }

  /** resize() of the union of its children, read in its own coordinates. */
  int32_t Resize(const Frame& frame, int32_t child)
  {
    std::string error;
    switch (openscad::Resize(this->Out, this->Facets, child, frame.Args, frame.Placement, error))
    {
      case Resized::Placed:
        return child;
      case Resized::Flat:
        return Empty;
      case Resized::Failed:
        break;
    }
    Fail(frame.Line, frame.Column, "resize: " + error);
  }

  /** The 2D shapes of children (shape ids or Empty). */
  std::vector<const openscad::Planar*> ShapesOf(const std::vector<int32_t>& children) const
  {
    static const openscad::Planar none;
    std::vector<const openscad::Planar*> shapes;
    for (const int32_t child : children)
    {
      shapes.push_back(child == Empty ? &none : &this->Shapes[-2 - child]);
    }
    return shapes;
  }

  /** A frame of 2D children: their combination, or what an extrusion makes of it. */
  int32_t Planar(const Frame& frame, const std::vector<int32_t>& children)
  {
    const PlanarOperation operation = frame.Op == Module::Intersection
      ? PlanarOperation::Intersection
      : frame.Op == Module::Difference ? PlanarOperation::Difference
                                       : PlanarOperation::Union;
    openscad::Planar shape = Combine(operation, this->ShapesOf(children));
    if (frame.Op == Module::Offset)
    {
      shape = Transformed(Offset(shape, frame.Args, FacetControls(frame.Args)), frame.Placement);
    }
    else if (frame.Op == Module::Resize)
    {
      shape = openscad::Resize(shape, frame.Args, frame.Placement);
    }
    else if (frame.Op == Module::LinearExtrude || frame.Op == Module::RotateExtrude)
    {
      if (!Finite(frame.Placement) || Determinant(frame.Placement) == 0)
      {
        return Empty; // flattened to no volume
      }
      auto solid = (frame.Op == Module::LinearExtrude ? LinearExtrude : RotateExtrude)(
        shape, frame.Args, FacetControls(frame.Args), frame.Placement, frame.Line, frame.Column);
      return solid ? this->AddLeaf(MakeMesh(std::move(solid)), frame, OpenSCADFacets()) : Empty;
    }
    return this->AddShape(std::move(shape));
  }

  int32_t AddShape(openscad::Planar shape)
  {
    if (shape.Empty())
    {
      return Empty;
    }
    this->Shapes.push_back(std::move(shape));
    return ShapeId(this->Shapes.size() - 1);
  }

  /** minkowski() of solid children, each convex, as one mesh leaf; one child is itself. */
  int32_t Minkowski(const Frame& frame, const std::vector<int32_t>& children, bool planar)
  {
    std::vector<int32_t> solids;
    std::copy_if(children.begin(), children.end(), std::back_inserter(solids),
      [](int32_t c) { return c != Empty; });
    if (solids.size() < 2)
    {
      return solids.empty() ? Empty : solids[0];
    }
    const double* m = frame.Transform;
    const double placement[3] = { m[3], m[7], m[11] }; // which every child carries
    if (planar)
    {
      return this->AddShape(MinkowskiSum2(this->ShapesOf(solids), placement));
    }
    std::string error;
    auto sum = openscad::Minkowski(this->Out, this->Facets, solids, placement, error);
    if (!error.empty())
    {
      Fail(frame.Line, frame.Column, "minkowski: " + error);
    }
    return sum ? this->AddLeaf(MakeMesh(std::move(sum)), frame, OpenSCADFacets()) : Empty;
  }

  /** hull() of the children's points as one mesh leaf; Empty when they span no volume. */
  int32_t Hull(const Frame& frame, const std::vector<int32_t>& children)
  {
    std::vector<double> points;
    std::string error;
    for (const int32_t child : children)
    {
      if (child != Empty && !SolidPoints(this->Out, this->Facets, child, points, error))
      {
        Fail(frame.Line, frame.Column, "hull: " + error);
      }
    }
    auto hull = ConvexHull(points);
    return hull ? this->AddLeaf(MakeMesh(std::move(hull)), frame, OpenSCADFacets()) : Empty;
  }

  /** The leaf of a checked primitive, with the context's colour and its facet controls. */
  int32_t AddLeaf(Primitive prim, const Frame& context, const OpenSCADFacets& facets)
  {
    prim.HasColor = context.HasColor;
    std::copy(context.Color, context.Color + 4, prim.Color);
    this->Facets.push_back(facets);
    return this->Out.AddLeaf(this->Out.AddPrimitive(prim));
  }

  /** The primitive's leaf, or Empty when it has no volume. */
  int32_t AddPrimitive(Module module, const Arguments& args, const Frame& context)
  {
    const OpenSCADFacets facets = FacetControls(args);
    const double* m = context.Transform;
    if (!Finite(m))
    {
      return Empty; // OpenSCAD does not render under a NaN or infinite transform
    }
    if (module == Module::Square || module == Module::Circle || module == Module::Polygon)
    {
      return this->AddShape(module == Module::Square ? Square(args, m)
          : module == Module::Circle                 ? Circle(args, facets, m)
                                                     : Polygon(args, m));
    }
    if (module == Module::Text)
    {
      return this->AddShape(Text(args, facets, m, context.Line, context.Column));
    }
    if (module == Module::Import)
    {
      if (!this->ImportDirectory)
      {
        Fail(context.Line, context.Column, "import: only in a model read from a file");
      }
      return Determinant(m) == 0
        ? Empty
        : this->AddLeaf(
            MakeMesh(Import(args, *this->ImportDirectory, m, context.Line, context.Column)),
            context, facets);
    }
    if (module == Module::Polyhedron)
    {
      auto mesh = Determinant(m) == 0 ? nullptr : Polyhedron(args, m, context.Line, context.Column);
      return mesh ? this->AddLeaf(MakeMesh(std::move(mesh)), context, facets) : Empty;
    }
    Primitive prim;
    if (!Solid(context.Name, args, m, prim))
    {
      return Empty;
    }
    const std::string problem = CheckPrimitive(prim);
    if (!problem.empty())
    {
      Fail(context.Line, context.Column, context.Name + ": " + problem);
    }
    return this->AddLeaf(prim, context, facets);
  }

  Lexer Lex;
  Scene& Out;
  std::vector<OpenSCADFacets>& Facets;
  const std::string* ImportDirectory;
  std::vector<openscad::Planar> Shapes;
  std::vector<Frame> Frames;
  bool HasRoot = false;
  int32_t RootResult = Empty;
};

}

bool ReadSceneOpenSCAD(const std::string& text, Scene& scene, std::string* error,
  std::vector<OpenSCADFacets>* facets, const std::string* importDirectory)
{
  Scene result;
  std::vector<OpenSCADFacets> hints;
  int32_t root = Empty;
  try
  {
    Importer importer(text, result, hints, importDirectory);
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
  std::vector<int32_t> kept;
  result = Subtree(result, root, &kept);
  std::vector<OpenSCADFacets> keptFacets;
  for (const int32_t p : kept)
  {
    keptFacets.push_back(hints[p]);
  }
  hints = std::move(keptFacets);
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
  const std::string directory = std::filesystem::path(path).parent_path().string();
  if (!ReadSceneOpenSCAD(text.str(), scene, error, facets, &directory))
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
