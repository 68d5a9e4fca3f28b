// SPDX-License-Identifier: BSD-3-Clause
#include "csgSceneJSON.h"

#include "csgMeshLeaf.h"

#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>

namespace csg
{
namespace
{
using nlohmann::json;

/** A malformed file: where (JSON pointer) and what. Never leaves this file. */
struct FileError
{
  std::string Path, Message;
};

const char* TypeName(const json& v)
{
  return v.type_name();
}

const json& Field(const json& object, const char* key, const std::string& path)
{
  const auto it = object.find(key);
  if (it == object.end())
  {
    throw FileError{ path, std::string("missing field \"") + key + "\"" };
  }
  return *it;
}

double Number(const json& v, const std::string& path)
{
  if (!v.is_number())
  {
    throw FileError{ path, std::string("expected a number, got ") + TypeName(v) };
  }
  return v.get<double>(); // finite: the parser rejects overflowing literals
}

double NumberField(const json& object, const char* key, const std::string& path)
{
  return Number(Field(object, key, path), path + "/" + key);
}

Vec3 VectorField(const json& object, const char* key, const std::string& path)
{
  const json& v = Field(object, key, path);
  const std::string at = path + "/" + key;
  if (!v.is_array() || v.size() != 3)
  {
    throw FileError{ at, "expected an array of 3 numbers" };
  }
  return { Number(v[0], at + "/0"), Number(v[1], at + "/1"), Number(v[2], at + "/2") };
}

/** A non-negative integer below count, naming what it indexes in the message. */
int32_t Index(const json& v, int64_t count, const char* what, const std::string& path)
{
  if (!v.is_number_integer())
  {
    throw FileError{ path, std::string("expected an integer ") + what + " id, got " + TypeName(v) };
  }
  const int64_t i = v.get<int64_t>();
  if (i < 0 || i >= count)
  {
    throw FileError{ path,
      std::string(what) + " " + std::to_string(i) + " out of range (" + std::to_string(count) +
        " " + what + "s)" };
  }
  return static_cast<int32_t>(i);
}

const json& ArrayField(const json& object, const char* key, const std::string& path)
{
  const json& v = Field(object, key, path);
  if (!v.is_array())
  {
    throw FileError{ path + "/" + key, std::string("expected an array, got ") + TypeName(v) };
  }
  return v;
}

/** A "mesh" primitive's "points" ([x, y, z] each) and "faces" (point ids, counter-clockwise). */
Primitive ReadMesh(const json& v, const std::string& path)
{
  Mesh polygons;
  const json& points = ArrayField(v, "points", path);
  polygons.Points.reserve(3 * points.size());
  for (size_t i = 0; i < points.size(); ++i)
  {
    const std::string at = path + "/points/" + std::to_string(i);
    if (!points[i].is_array() || points[i].size() != 3)
    {
      throw FileError{ at, "expected an array of 3 numbers" };
    }
    for (int k = 0; k < 3; ++k)
    {
      polygons.Points.push_back(Number(points[i][k], at + "/" + std::to_string(k)));
    }
  }
  const json& faces = ArrayField(v, "faces", path);
  for (size_t f = 0; f < faces.size(); ++f)
  {
    const std::string at = path + "/faces/" + std::to_string(f);
    if (!faces[f].is_array())
    {
      throw FileError{ at,
        std::string("expected an array of point ids, got ") + TypeName(faces[f]) };
    }
    for (size_t k = 0; k < faces[f].size(); ++k)
    {
      polygons.FacetVertices.push_back(Index(
        faces[f][k], static_cast<int64_t>(points.size()), "point", at + "/" + std::to_string(k)));
    }
    polygons.FacetOffsets.push_back(static_cast<int64_t>(polygons.FacetVertices.size()));
  }
  std::string problem;
  auto leaf = MeshLeaf::Make(std::move(polygons), &problem);
  if (!leaf)
  {
    throw FileError{ path, problem };
  }
  return MakeMesh(std::move(leaf));
}

Primitive ReadPrimitive(const json& v, const std::string& path)
{
  if (!v.is_object())
  {
    throw FileError{ path, std::string("expected an object, got ") + TypeName(v) };
  }
  const json& type = Field(v, "type", path);
  if (!type.is_string())
  {
    throw FileError{ path + "/type", std::string("expected a string, got ") + TypeName(type) };
  }
  const std::string name = type.get<std::string>();
  Primitive p;
  if (name == "sphere")
  {
    p = MakeSphere(VectorField(v, "center", path), NumberField(v, "radius", path));
  }
  else if (name == "box")
  {
    p = MakeBox(VectorField(v, "min", path), VectorField(v, "max", path));
  }
  else if (name == "cylinder")
  {
    p = MakeCylinder(
      VectorField(v, "p0", path), VectorField(v, "p1", path), NumberField(v, "radius", path));
  }
  else if (name == "cone")
  {
    p = MakeCone(VectorField(v, "p0", path), VectorField(v, "p1", path), NumberField(v, "r0", path),
      NumberField(v, "r1", path));
  }
  else if (name == "torus")
  {
    p = MakeTorus(VectorField(v, "center", path), VectorField(v, "axis", path),
      NumberField(v, "major", path), NumberField(v, "minor", path));
  }
  else if (name == "halfspace")
  {
    p = MakeHalfspace(VectorField(v, "point", path), VectorField(v, "normal", path));
  }
  else if (name == "mesh")
  {
    p = ReadMesh(v, path);
  }
  else
  {
    throw FileError{ path + "/type",
      "unknown primitive type \"" + name +
        "\" (expected sphere, box, cylinder, cone, torus, halfspace or mesh)" };
  }
  const std::string problem = CheckPrimitive(p);
  if (!problem.empty())
  {
    // CheckPrimitive says "field: what".
    const size_t colon = problem.find(':');
    throw FileError{ path + "/" + problem.substr(0, colon), problem.substr(colon + 2) };
  }

  const auto transform = v.find("transform");
  if (transform != v.end())
  {
    const std::string at = path + "/transform";
    if (!transform->is_array() || transform->size() != 16)
    {
      throw FileError{ at, "expected an array of 16 numbers (row-major 4x4)" };
    }
    double m[16];
    for (int i = 0; i < 16; ++i)
    {
      m[i] = Number((*transform)[i], at + "/" + std::to_string(i));
    }
    if (!SetTransform(p, m))
    {
      throw FileError{ at, "not an invertible affine matrix (the last row must be 0 0 0 1)" };
    }
  }
  const auto color = v.find("color");
  if (color != v.end())
  {
    const std::string at = path + "/color";
    if (!color->is_array() || (color->size() != 3 && color->size() != 4))
    {
      throw FileError{ at, "expected an array of 3 or 4 numbers" };
    }
    for (size_t i = 0; i < color->size(); ++i)
    {
      const double c = Number((*color)[i], at + "/" + std::to_string(i));
      if (!(c >= 0 && c <= 1))
      {
        throw FileError{ at + "/" + std::to_string(i), "colour components must lie in [0, 1]" };
      }
      p.Color[i] = c;
    }
    p.HasColor = true;
  }
  return p;
}

void ReadScene(const json& doc, Scene& scene)
{
  if (!doc.is_object())
  {
    throw FileError{ "", std::string("expected an object, got ") + TypeName(doc) };
  }
  const json& format = Field(doc, "format", "");
  if (format != "vtkcsg-scene")
  {
    throw FileError{ "/format", "expected \"vtkcsg-scene\"" };
  }
  const json& version = Field(doc, "version", "");
  if (version != 1)
  {
    throw FileError{ "/version", "unsupported version " + version.dump() + " (expected 1)" };
  }

  const json& primitives = ArrayField(doc, "primitives", "");
  scene = Scene();
  scene.Primitives.reserve(primitives.size());
  for (size_t i = 0; i < primitives.size(); ++i)
  {
    scene.Primitives.push_back(ReadPrimitive(primitives[i], "/primitives/" + std::to_string(i)));
  }

  const json& nodes = ArrayField(doc, "nodes", "");
  const int64_t n = static_cast<int64_t>(nodes.size());
  scene.Nodes.resize(nodes.size());
  // Parents in file terms, so that a shared child is reported where the file says it.
  std::vector<int32_t> parent(nodes.size(), -1);
  for (int64_t i = 0; i < n; ++i)
  {
    const json& v = nodes[i];
    const std::string path = "/nodes/" + std::to_string(i);
    if (!v.is_object())
    {
      throw FileError{ path, std::string("expected an object, got ") + TypeName(v) };
    }
    const auto prim = v.find("prim");
    const auto op = v.find("op");
    if ((prim == v.end()) == (op == v.end()))
    {
      throw FileError{ path, "expected exactly one of \"prim\" and \"op\"" };
    }
    if (prim != v.end())
    {
      scene.Nodes[i].Primitive =
        Index(*prim, static_cast<int64_t>(scene.Primitives.size()), "primitive", path + "/prim");
      continue;
    }
    const std::string name = op->is_string() ? op->get<std::string>() : std::string();
    NodeType type;
    if (name == "union")
      type = NodeType::Union;
    else if (name == "intersection")
      type = NodeType::Intersection;
    else if (name == "difference")
      type = NodeType::Difference;
    else
    {
      throw FileError{ path + "/op",
        "unknown operation " + op->dump() + " (expected union, intersection or difference)" };
    }
    const json& children = ArrayField(v, "children", path);
    if (children.size() < 2)
    {
      throw FileError{ path + "/children", "an operation needs at least 2 children" };
    }
    std::vector<int32_t> ids(children.size());
    for (size_t c = 0; c < children.size(); ++c)
    {
      const std::string at = path + "/children/" + std::to_string(c);
      ids[c] = Index(children[c], n, "node", at);
      if (parent[ids[c]] != -1)
      {
        throw FileError{ at,
          "node " + std::to_string(ids[c]) + " is already a child of node " +
            std::to_string(parent[ids[c]]) + " (CSG nodes form a tree)" };
      }
      parent[ids[c]] = static_cast<int32_t>(i);
    }
    // Fold left; file node i stays the top of its fold.
    int32_t left = ids[0];
    for (size_t c = 1; c + 1 < ids.size(); ++c)
    {
      left = scene.AddOperation(type, left, ids[c]);
    }
    scene.Nodes[i].Type = type;
    scene.Nodes[i].Left = left;
    scene.Nodes[i].Right = ids.back();
  }
  scene.Root = Index(Field(doc, "root", ""), n, "node", "/root");
  if (parent[scene.Root] != -1)
  {
    throw FileError{ "/root",
      "node " + std::to_string(scene.Root) + " is a child of node " +
        std::to_string(parent[scene.Root]) };
  }
  std::string problem;
  if (!scene.Finalize(&problem))
  {
    throw FileError{ "/nodes", problem };
  }
}
}

bool ReadSceneJSON(const std::string& text, Scene& scene, std::string* error)
{
  try
  {
    ReadScene(json::parse(text), scene);
    return true;
  }
  catch (const json::out_of_range& e)
  {
    // 406: a literal such as 1e999 overflows; JSON has no other way to spell inf or nan.
    if (error)
    {
      *error = std::string("invalid JSON: ") + e.what() + " (numbers must be finite)";
    }
  }
  catch (const json::exception& e)
  {
    if (error)
    {
      *error = std::string("invalid JSON: ") + e.what();
    }
  }
  catch (const FileError& e)
  {
    if (error)
    {
      *error = (e.Path.empty() ? "/" : e.Path) + ": " + e.Message;
    }
  }
  scene = Scene();
  return false;
}

bool ReadSceneJSONFile(const std::string& path, Scene& scene, std::string* error)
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
  if (!ReadSceneJSON(text.str(), scene, error))
  {
    if (error)
    {
      *error = path + ": " + *error;
    }
    return false;
  }
  return true;
}

std::string WriteSceneJSON(const Scene& scene)
{
  // Insertion order, so that "type" leads each primitive.
  using OrderedJson = nlohmann::ordered_json;
  const auto vec = [](const Vec3& v) { return OrderedJson::array({ v.x, v.y, v.z }); };
  std::string out = "{\"format\": \"vtkcsg-scene\", \"version\": 1,\n\"primitives\": [";
  for (size_t i = 0; i < scene.Primitives.size(); ++i)
  {
    const Primitive& p = scene.Primitives[i];
    OrderedJson v = OrderedJson::object();
    v["type"] = PrimitiveTypeName(p.Type);
    switch (p.Type)
    {
      case PrimitiveType::Sphere:
        v["center"] = vec(p.A);
        v["radius"] = p.R0;
        break;
      case PrimitiveType::Box:
        v["min"] = vec(p.A);
        v["max"] = vec(p.B);
        break;
      case PrimitiveType::Cylinder:
        v["p0"] = vec(p.A);
        v["p1"] = vec(p.B);
        v["radius"] = p.R0;
        break;
      case PrimitiveType::Cone:
        v["p0"] = vec(p.A);
        v["p1"] = vec(p.B);
        v["r0"] = p.R0;
        v["r1"] = p.R1;
        break;
      case PrimitiveType::Torus:
        v["center"] = vec(p.A);
        v["axis"] = vec(p.B);
        v["major"] = p.R0;
        v["minor"] = p.R1;
        break;
      case PrimitiveType::Halfspace:
        v["point"] = vec(p.A);
        v["normal"] = vec(p.B);
        break;
      case PrimitiveType::Mesh:
      {
        const Mesh& m = p.Mesh->Polygons();
        OrderedJson points = OrderedJson::array(), faces = OrderedJson::array();
        for (int64_t k = 0; k < m.GetNumberOfPoints(); ++k)
        {
          points.push_back(vec(Vec3(&m.Points[3 * k])));
        }
        for (int64_t f = 0; f < m.GetNumberOfFacets(); ++f)
        {
          faces.push_back(
            OrderedJson(std::vector<int64_t>(m.FacetVertices.begin() + m.FacetOffsets[f],
              m.FacetVertices.begin() + m.FacetOffsets[f + 1])));
        }
        v["points"] = std::move(points);
        v["faces"] = std::move(faces);
        break;
      }
    }
    if (p.HasTransform)
    {
      OrderedJson m = OrderedJson::array();
      for (int k = 0; k < 12; ++k)
      {
        m.push_back(p.Transform[k]);
      }
      for (const double last : { 0.0, 0.0, 0.0, 1.0 })
      {
        m.push_back(last);
      }
      v["transform"] = std::move(m);
    }
    if (p.HasColor)
    {
      v["color"] = OrderedJson::array({ p.Color[0], p.Color[1], p.Color[2], p.Color[3] });
    }
    out += (i ? ",\n " : "\n ") + v.dump();
  }
  out += "],\n\"nodes\": [";
  for (size_t i = 0; i < scene.Nodes.size(); ++i)
  {
    const Node& node = scene.Nodes[i];
    const OrderedJson v = node.Type == NodeType::Primitive
      ? OrderedJson{ { "prim", node.Primitive } }
      : OrderedJson{ { "op", OperationName(node.Type) },
          { "children", { node.Left, node.Right } } };
    out += (i ? ",\n " : "\n ") + v.dump();
  }
  out += "],\n\"root\": " + std::to_string(scene.Root) + "}\n";
  return out;
}

bool WriteSceneJSONFile(const std::string& path, const Scene& scene, std::string* error)
{
  std::ofstream file(path, std::ios::binary);
  file << WriteSceneJSON(scene);
  if (!file)
  {
    if (error)
    {
      *error = path + ": cannot write";
    }
    return false;
  }
  return true;
}
}
