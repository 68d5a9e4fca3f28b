// SPDX-License-Identifier: BSD-3-Clause
// The OpenSCAD .csg importer: every supported construct with membership at known points,
// OpenSCAD's empty-solid and modifier rules, colours and facet hints, errors with their
// line and column for unsupported constructs and malformed syntax, a very deep file; with
// the argument shared-data, the real exported trees of the shared data.
#include "csgSceneOpenSCAD.h"
#include "csgTestCheck.h"

#include <algorithm>
#include <cstdlib>
#include <dirent.h>
#include <string>
#include <sys/stat.h>
#include <vector>

using csg::Scene;
using csg::Vec3;

namespace
{
bool Read(const std::string& text, Scene& scene, std::string* error = nullptr,
  std::vector<csg::OpenSCADFacets>* facets = nullptr)
{
  std::string e;
  const bool ok = csg::ReadSceneOpenSCAD(text, scene, &e, facets);
  if (error)
  {
    *error = e;
  }
  else
  {
    CSG_CHECK(ok, "import failed: %s", e.c_str());
  }
  return ok;
}

bool In(const Scene& s, double x, double y, double z)
{
  return s.Contains(s.Root, Vec3(x, y, z));
}

void TestPrimitives()
{
  Scene s;
  // cube(size = [x, y, z]) from the origin; cube(s, center = true) around it.
  if (Read("cube(size = [1, 2, 3], center = false);", s))
  {
    CSG_CHECK(In(s, 0.5, 1.9, 2.9) && !In(s, -0.1, 1, 1) && !In(s, 0.5, 2.1, 1), "cube");
  }
  if (Read("cube(2, true);", s))
  {
    CSG_CHECK(In(s, -0.9, 0.9, -0.9) && !In(s, 1.1, 0, 0), "centred cube, positional");
  }
  if (Read("cube();", s)) // OpenSCAD's default: unit cube at the origin
  {
    CSG_CHECK(In(s, 0.5, 0.5, 0.5) && !In(s, -0.5, 0.5, 0.5), "default cube");
  }
  if (Read("sphere(r = 2);", s))
  {
    CSG_CHECK(In(s, 1.9, 0, 0) && !In(s, 1.5, 1.5, 0), "sphere r");
  }
  if (Read("sphere(d = 2, r = 5);", s)) // d wins over r, as in OpenSCAD
  {
    CSG_CHECK(In(s, 0.9, 0, 0) && !In(s, 1.1, 0, 0), "sphere d");
  }
  if (Read("cylinder(h = 4, r = 1, center = true);", s))
  {
    CSG_CHECK(s.Primitives[0].Type == csg::PrimitiveType::Cylinder, "r1 = r2 is a cylinder");
    CSG_CHECK(In(s, 0.9, 0, 1.9) && In(s, 0, 0, -1.9) && !In(s, 0, 0, 2.1) && !In(s, 0.8, 0.8, 0),
      "centred cylinder");
  }
  // Positional (h, r1, r2, center): a cone from radius 2 at z = 0 to 0 at z = 4.
  if (Read("cylinder(4, 2, 0, false);", s))
  {
    CSG_CHECK(s.Primitives[0].Type == csg::PrimitiveType::Cone, "r1 != r2 is a cone");
    CSG_CHECK(
      In(s, 1.9, 0, 0.01) && In(s, 0.9, 0, 2) && !In(s, 1.1, 0, 2) && !In(s, 0, 0, -0.1), "cone");
  }
  if (Read("cylinder(h = 2, d1 = 4, d2 = 2);", s)) // frustum: radius 2 at the bottom, 1 on top
  {
    CSG_CHECK(In(s, 1.4, 0, 1) && !In(s, 1.6, 0, 1) && In(s, 1.0, 0, 1.9) && !In(s, 1.1, 0, 1.9),
      "frustum from d1, d2");
  }
  if (Read("cylinder(h = 2, r = 3, r2 = 1);", s)) // r1 falls back to r
  {
    CSG_CHECK(In(s, 2.9, 0, 0.01) && !In(s, 1.2, 0, 1.99), "r with r2");
  }
}

void TestBooleans()
{
  Scene s;
  // The brief's example: a cube minus a centred cylinder through it.
  const char* drilled = "difference() {\n"
                        "\tcube(size = [10, 10, 10], center = true);\n"
                        "\tcylinder($fn = 32, h = 12, r1 = 3, r2 = 3, center = true);\n"
                        "}\n";
  if (Read(drilled, s))
  {
    CSG_CHECK(!In(s, 0, 0, 0) && !In(s, 2.9, 0, 4.9) && In(s, 3.1, 0, 0) && In(s, 4.9, 4.9, 4.9) &&
        !In(s, 5.1, 0, 0),
      "cube minus cylinder");
  }
  if (Read(
        "union() { cube(1); multmatrix([[1,0,0,3],[0,1,0,0],[0,0,1,0],[0,0,0,1]]) cube(1); }", s))
  {
    CSG_CHECK(In(s, 0.5, 0.5, 0.5) && In(s, 3.5, 0.5, 0.5) && !In(s, 2, 0.5, 0.5), "union");
  }
  if (Read("group() { sphere(1); sphere(1, $fn = 8); }", s))
  {
    CSG_CHECK(In(s, 0, 0, 0) && s.Primitives.size() == 2, "group is a union");
  }
  if (Read("intersection() { cube(2, center = true); sphere(1.2); }", s))
  {
    CSG_CHECK(In(s, 0.9, 0, 0) && !In(s, 0.9, 0.9, 0.9) && !In(s, 1.1, 0, 0), "intersection");
  }
  // n-ary difference folds left: (a - b) - c; render() is transparent.
  if (Read("render(convexity = 2) difference() { cube(4); cube(2); "
           "multmatrix([[1,0,0,2],[0,1,0,2],[0,0,1,2],[0,0,0,1]]) cube(2); }",
        s))
  {
    CSG_CHECK(
      !In(s, 1, 1, 1) && !In(s, 3, 3, 3) && In(s, 3, 1, 1) && In(s, 1, 3, 3), "n-ary difference");
  }
}

void TestTransforms()
{
  Scene s;
  // Composition down the tree: outer translation applied after the inner scale.
  const char* nested = "multmatrix([[1, 0, 0, 10], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) {\n"
                       "  multmatrix([[2, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) {\n"
                       "    sphere(r = 1);\n"
                       "  }\n"
                       "}\n";
  if (Read(nested, s))
  {
    CSG_CHECK(In(s, 11.9, 0, 0) && In(s, 8.1, 0, 0) && !In(s, 10, 1.1, 0) && !In(s, 12.1, 0, 0),
      "scale then translate");
  }
  // A rotation by 90 degrees about z maps the cube [0,3]x[0,1]x[0,1] onto x in [-1, 0].
  if (Read("multmatrix([[0, -1, 0, 0], [1, 0, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) cube([3, 1, 1]);",
        s))
  {
    CSG_CHECK(In(s, -0.5, 2.5, 0.5) && !In(s, 2.5, 0.5, 0.5), "rotation");
    CSG_CHECK(s.Primitives[0].HasTransform, "general matrix kept as a transform");
  }
  // Pure translations are baked into the parameters.
  if (Read("multmatrix([[1, 0, 0, 5], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) sphere(1);", s))
  {
    CSG_CHECK(!s.Primitives[0].HasTransform && s.Primitives[0].A.x == 5, "translation baked");
  }
  // 3-row matrices complete the identity, as in OpenSCAD.
  if (Read("multmatrix([[1, 0, 0, 0], [0, 1, 0, 7], [0, 0, 1, 0]]) cube(1);", s))
  {
    CSG_CHECK(In(s, 0.5, 7.5, 0.5), "3-row matrix");
  }
  // A singular (flattening) transform leaves no volume; NaN ones are not rendered.
  if (Read("sphere(1); multmatrix([[1,0,0,0],[0,1,0,0],[0,0,0,0],[0,0,0,1]]) cube(5);", s))
  {
    CSG_CHECK(s.Primitives.size() == 1 && !In(s, 3, 3, 0), "singular transform is empty");
  }
  if (Read("sphere(1); multmatrix([[nan,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]) cube(5);", s))
  {
    CSG_CHECK(s.Primitives.size() == 1, "NaN transform is empty");
  }
}

void TestColorsAndFacets()
{
  Scene s;
  std::vector<csg::OpenSCADFacets> facets;
  const char* text = "color([1, 0, 0, 0.5]) {\n"
                     "  sphere($fn = 24, $fa = 6, $fs = 0.5, r = 1);\n"
                     "  color(\"DodgerBlue\", 0.25) cube(1);\n"
                     "  color(c = \"#0f08\") cylinder(h = 1, r = 1);\n"
                     "  color() cube(0.5);\n"
                     "}\n"
                     "cube(0.1);\n";
  if (Read(text, s, nullptr, &facets))
  {
    CSG_CHECK(
      s.Primitives.size() == 5 && facets.size() == 5, "%zu primitives", s.Primitives.size());
    const auto& p = s.Primitives;
    CSG_CHECK(p[0].HasColor && p[0].Color[0] == 1 && p[0].Color[1] == 0 && p[0].Color[3] == 0.5,
      "vector colour");
    // The innermost colour wins; alpha overrides.
    CSG_CHECK(p[1].HasColor && p[1].Color[0] == 30 / 255.0 && p[1].Color[1] == 144 / 255.0 &&
        p[1].Color[2] == 1 && p[1].Color[3] == 0.25,
      "named colour, case-insensitive, with alpha");
    CSG_CHECK(
      p[2].Color[0] == 0 && p[2].Color[1] == 1 && p[2].Color[2] == 0 && p[2].Color[3] == 8 / 15.0,
      "#rgba colour");
    CSG_CHECK(p[3].HasColor && p[3].Color[0] == 1 && p[3].Color[3] == 0.5, "color() inherits");
    CSG_CHECK(!p[4].HasColor, "uncoloured");
    CSG_CHECK(facets[0].Fn == 24 && facets[0].Fa == 6 && facets[0].Fs == 0.5, "facets read");
    CSG_CHECK(
      facets[1].Fn == 0 && facets[1].Fa == 12 && facets[1].Fs == 2, "OpenSCAD's default facets");
  }
}

void TestEmptyAndModifiers()
{
  Scene s;
  std::string error;
  // Empty solids: degenerate primitives, empty groups and operations.
  if (Read("sphere(r = 0); cube([1, 0, 1]); cylinder(h = 0); cylinder(r = 0); cube(inf);"
           "group(); union() {} intersection() {} difference() {} sphere(2);",
        s))
  {
    CSG_CHECK(s.Primitives.size() == 1 && s.Nodes.size() == 1, "only the sphere is kept");
  }
  if (Read("union() { difference() { group(); cube(5); } sphere(1); }", s))
  {
    CSG_CHECK(
      s.Primitives.size() == 1 && !In(s, 3, 3, 3), "difference with an empty first child is empty");
  }
  if (Read("union() { intersection() { cube(5); sphere(r = 0); } sphere(1); }", s))
  {
    CSG_CHECK(
      s.Primitives.size() == 1 && !In(s, 3, 3, 3), "intersection with an empty child is empty");
  }
  if (Read("difference() { cube(5, true); group(); sphere(1); }", s))
  {
    CSG_CHECK(!In(s, 0, 0, 0) && In(s, 2, 2, 2), "empty subtrahends are skipped");
  }
  // '%' and '*' remove the child from the list: here the sphere becomes the first operand.
  if (Read("difference() {\n%\tcube(10, center = true);\n\tsphere(1);\n*\tcube(1);\n}", s))
  {
    CSG_CHECK(
      s.Primitives.size() == 1 && In(s, 0.5, 0, 0), "background and disabled children removed");
  }
  // ... but a transform around a '%' child is an empty child, not a removed one.
  if (!Read("difference() { multmatrix([[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]) { %cube(10); } "
            "sphere(1); }",
        s, &error))
  {
    CSG_CHECK(error.find("empty") != std::string::npos, "empty model reported: %s", error.c_str());
  }
  else
  {
    CSG_CHECK(false, "an emptied first operand should empty the difference");
  }
  if (Read("difference() { #cube(4); sphere(1); }", s))
  {
    CSG_CHECK(In(s, 3, 3, 3) && !In(s, 0.5, 0.5, 0.5), "'#' keeps the subtree");
  }
  // '!': the first marked subtree is the model, without the enclosing transform.
  if (Read("multmatrix([[1,0,0,100],[0,1,0,0],[0,0,1,0],[0,0,0,1]]) color(\"red\") {\n"
           "  cube(1);\n  !sphere(2);\n}\ncube(50);",
        s))
  {
    CSG_CHECK(
      s.Primitives.size() == 1 && In(s, 0, 0, 0) && !s.Primitives[0].HasColor, "root modifier");
  }
  CSG_CHECK(!Read("group() { } %sphere(1);", s, &error) && error.find("empty") != std::string::npos,
    "an empty model is an error: %s", error.c_str());
}

void TestSyntax()
{
  Scene s;
  // Comments, blank statements, exponents, signs, brace-less children, CRLF line ends.
  const char* text =
    "// a comment\r\n/* block\n comment */ ;;\n"
    "multmatrix(m = [[1e0, 0, 0, -2.5E+1], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])\n"
    "  multmatrix([[1, 0, 0, +.5e1], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])\n"
    "    sphere(r = 1, unknown = \"text \\\" with a quote\", flag = true, none = undef);\n";
  if (Read(text, s))
  {
    CSG_CHECK(In(s, -20, 0, 0) && !In(s, 0, 0, 0), "syntax variants");
  }
}

/** text must fail at line:column with a message containing what. */
void ExpectError(const std::string& text, int line, int column, const char* what)
{
  Scene s;
  std::string error;
  const bool ok = csg::ReadSceneOpenSCAD(text, s, &error);
  const std::string where =
    "line " + std::to_string(line) + ", column " + std::to_string(column) + ":";
  CSG_CHECK(!ok && error.rfind(where, 0) == 0 && error.find(what) != std::string::npos,
    "expected '%s ... %s', got '%s'", where.c_str(), what, error.c_str());
}

void TestErrors()
{
  // Each unsupported construct, inside a valid tree, named at its own line and column.
  const char* unsupported[] = { "surface", "translate", "module", "frobnicate" };
  for (const char* name : unsupported)
  {
    ExpectError(
      std::string("union() {\n\tcube(1);\n\t\t") + name + "(points = [[0, 0], [1, 0]]);\n}\n", 3, 3,
      (std::string("unsupported construct '") + name + "'").c_str());
  }
  ExpectError("difference() {\n  cube(1);\n  %  surface(file = \"h.dat\");\n}", 3, 6, "'surface'");

  // Malformed syntax.
  ExpectError("cube(1)\nsphere(1);", 2, 1, "expected ';'");
  ExpectError("union() {\n  cube(1);\n", 3, 1, "missing '}' of 'union' opened at line 1");
  ExpectError("cube(1);\n}", 2, 1, "unexpected '}'");
  ExpectError("cube(size = [1, 2 3]);", 1, 19, "expected ',' or ']'");
  ExpectError("cube(size = 1 + 2);", 1, 15, "expected ',' or ')'");
  ExpectError("sphere(r = a);", 1, 12, "expected a literal value");
  ExpectError("\n  sphere(r = \"x);", 2, 14, "unterminated string");
  ExpectError("/* never closed\ncube(1);", 1, 1, "unterminated comment");
  ExpectError("cube(1) @", 1, 9, "unexpected character '@'");
  ExpectError("sphere(r = [1]);", 1, 12, "'r' must be a number");
  ExpectError("linear_extrude(height = 1) text(text = 5);", 1, 40, "'text' must be a string");
  ExpectError("text(\"A\", halign = 1);", 1, 20, "'halign' must be a string");
  ExpectError("cube(size = [1, 2]);", 1, 13, "'size' must be a number or [x, y, z]");
  ExpectError("cube(1) { sphere(1); }", 1, 9, "a primitive has no children");
  ExpectError(
    "multmatrix([[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,1,1]]) cube(1);", 1, 12, "projective");
  const std::string childless = "multmatrix([[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]])";
  ExpectError(childless, 1, static_cast<int>(childless.size()) + 1,
    "expected a child statement after 'multmatrix'");
  ExpectError("color(\"no such colour\") cube(1);", 1, 7, "unknown colour 'no such colour'");
  ExpectError(";\n  = cube(1);", 2, 3, "expected a module name");
  ExpectError(
    std::string("cube(size = ") + std::string(40, '[') + "1" + std::string(40, ']') + ");", 1, 29,
    "nested deeper");
}

void TestDeepFile()
{
  // 200k nested operations, braced and brace-less: no recursion in the importer.
  constexpr int Depth = 200000;
  std::string text;
  text.reserve(Depth * 70);
  for (int i = 0; i < Depth; ++i)
  {
    text += i % 2 ? "group() {\n"
                  : "multmatrix([[1, 0, 0, 0.00001], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])\n";
  }
  text += "union() { sphere(1); cube(1); }\n";
  for (int i = 0; i < Depth / 2; ++i)
  {
    text += "}\n";
  }
  Scene s;
  if (Read(text, s))
  {
    CSG_CHECK(
      s.Primitives.size() == 2 && In(s, 1.5, 0.5, 0.5) && In(s, 0.05, 0, 0) && !In(s, -0.05, 0, 0),
      "deep file: translated by 1");
  }
  // A 100k-level chain of differences builds a 100k-deep scene.
  std::string chain;
  for (int i = 0; i < 100000; ++i)
  {
    chain += "difference() { ";
  }
  chain += "cube(10);";
  for (int i = 0; i < 100000; ++i)
  {
    chain += " sphere(0.5); }";
  }
  if (Read(chain, s))
  {
    CSG_CHECK(
      s.Height() == 100000 && In(s, 5, 5, 5) && !In(s, 0.1, 0.1, 0.1), "deep difference chain");
  }
}

/** Every .csg under dir, recursively, sorted. */
void FindCSG(const std::string& dir, std::vector<std::string>& out)
{
  DIR* d = opendir(dir.c_str());
  if (!d)
  {
    return;
  }
  std::vector<std::string> names;
  while (const dirent* e = readdir(d))
  {
    if (e->d_name[0] != '.')
    {
      names.push_back(e->d_name);
    }
  }
  closedir(d);
  std::sort(names.begin(), names.end());
  for (const std::string& name : names)
  {
    const std::string path = dir + "/" + name;
    struct stat st;
    if (stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode))
    {
      FindCSG(path, out);
    }
    else if (name.size() > 4 && name.compare(name.size() - 4, 4, ".csg") == 0)
    {
      out.push_back(path);
    }
  }
}

// Returns false when the shared data is absent.
bool TestSharedData()
{
  // VTKCSG_DATA, else ../shared/data beside the source tree, four folders above this one.
  const char* env = std::getenv("VTKCSG_DATA");
  const std::string source = __FILE__;
  const std::string data =
    env ? env : source.substr(0, source.rfind('/')) + "/../../../../../shared/data";
  std::vector<std::string> files;
  FindCSG(data + "/scad", files);
  if (files.empty())
  {
    std::printf("shared data not found under %s: SKIPPED\n", data.c_str());
    return false;
  }
  // Real exports either import or stop at a construct or argument outside the supported set,
  // at a polyhedron that is not closed (OpenSCAD's tests of broken ones), at a 2D model, at
  // an import() of a file not there or not a mesh or at a minkowski() of non-convex solids; a
  // syntax error would mean the parser misreads OpenSCAD's export.
  int imported = 0, unsupported = 0;
  for (const std::string& path : files)
  {
    Scene s;
    std::string error;
    if (csg::ReadSceneOpenSCADFile(path, s, &error))
    {
      ++imported;
      CSG_CHECK(!s.Primitives.empty() && s.Bounds.size() == s.Nodes.size(), "%s", path.c_str());
    }
    else
    {
      ++unsupported;
      CSG_CHECK(error.find("unsupported construct") != std::string::npos ||
          error.find("the model is empty") != std::string::npos ||
          error.find("polyhedron: not closed") != std::string::npos ||
          error.find("the model is 2D") != std::string::npos ||
          error.find("is not supported") != std::string::npos ||
          error.find("import: '") != std::string::npos ||
          error.find("is not convex") != std::string::npos,
        "%s", error.c_str());
    }
  }
  std::printf(
    "shared .csg files: %zu, imported %d, refused %d\n", files.size(), imported, unsupported);
  // Pure CSG models of the snapshot, which must import.
  const char* pure[] = { "/scad/openscad-csg/examples/CSG-expected.csg",
    "/scad/openscad-csg/examples/example001-expected.csg",
    "/scad/freecad-openscad-workbench/Micro_8088_Case/test1.csg",
    "/scad/freecad-openscad-workbench/gear_tests/test1.csg" };
  for (const char* file : pure)
  {
    Scene s;
    std::string error;
    CSG_CHECK(csg::ReadSceneOpenSCADFile(data + file, s, &error), "%s", error.c_str());
  }
  return true;
}
}

// "shared-data": the real exports only, its own CTest, skipped (SKIP_RETURN_CODE) without them.
int main(int argc, char* argv[])
{
  if (argc > 1 && std::string(argv[1]) == "shared-data")
  {
    return TestSharedData() ? csgtest::Finish("TestSceneOpenSCAD shared-data")
                            : CSG_TEST_SKIP_RETURN_CODE;
  }
  TestPrimitives();
  TestBooleans();
  TestTransforms();
  TestColorsAndFacets();
  TestEmptyAndModifiers();
  TestSyntax();
  TestErrors();
  TestDeepFile();
  return csgtest::Finish("TestSceneOpenSCAD");
}
