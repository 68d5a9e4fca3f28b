// SPDX-License-Identifier: BSD-3-Clause
// vtkcsg._kernel.boolean: the n-ary boolean kernel on numpy arrays (vtkcsg/_boolean.py is its
// API).
// Inputs are checked here, before the kernel sees them: a bad array is a ValueError, never a
// crash; the kernel runs without the GIL.
#include "csgBooleanFunction.h"
#include "csgNaryBoolean.h"
#include "csgPaperCases.h"

#include "csgPythonArrays.h"

#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include <cstring>
#include <string>
#include <vector>

namespace csgpython
{
namespace
{
csg::Mesh ToMesh(const PointArray& points, const FaceArray& faces, size_t index)
{
  const std::string which = "mesh " + std::to_string(index);
  if (points.shape(1) != 3)
  {
    throw nb::value_error((which + ": points must be N x 3").c_str());
  }
  if (faces.shape(1) < 3)
  {
    throw nb::value_error((which + ": faces must be M x k with k >= 3").c_str());
  }
  csg::Mesh mesh;
  const size_t n = points.shape(0);
  mesh.Points.assign(points.data(), points.data() + 3 * n);
  const size_t k = faces.shape(1);
  mesh.FacetVertices.assign(faces.data(), faces.data() + faces.shape(0) * k);
  for (size_t i = 0; i < mesh.FacetVertices.size(); ++i)
  {
    const int64_t id = mesh.FacetVertices[i];
    if (id < 0 || static_cast<size_t>(id) >= n)
    {
      throw nb::value_error((which + ": face " + std::to_string(i / k) + " uses point " +
        std::to_string(id) + ", of " + std::to_string(n))
                              .c_str());
    }
  }
  mesh.FacetOffsets.resize(faces.shape(0) + 1);
  for (size_t f = 0; f < mesh.FacetOffsets.size(); ++f)
  {
    mesh.FacetOffsets[f] = static_cast<int64_t>(f * k);
  }
  return mesh;
}

nb::dict Boolean(const std::vector<PointArray>& points, const std::vector<FaceArray>& faces,
  const std::string& expression, int threads)
{
  if (points.empty() || points.size() != faces.size())
  {
    throw nb::value_error("give one or more meshes, each points and faces");
  }
  if (threads < 0)
  {
    throw nb::value_error("threads must be 0 (all) or more");
  }
  std::vector<csg::Mesh> meshes;
  for (size_t i = 0; i < points.size(); ++i)
  {
    meshes.push_back(ToMesh(points[i], faces[i], i));
  }
  csg::ParseError parseError;
  const auto function =
    csg::BooleanFunction::Parse(expression, static_cast<int>(meshes.size()), &parseError);
  if (!function)
  {
    throw nb::value_error(("expression '" + expression + "', column " +
      std::to_string(parseError.Column) + ": " + parseError.Message)
                            .c_str());
  }
  csg::NaryBooleanOptions options;
  options.NumberOfThreads = threads;
  csg::NaryBooleanResult r;
  {
    nb::gil_scoped_release released;
    r = csg::ComputeNaryBoolean(meshes, *function, options);
  }
  if (!r.Ok)
  {
    throw nb::value_error(r.ErrorMessage.c_str());
  }
  const size_t triangles = static_cast<size_t>(r.GetNumberOfPolygons());
  if (r.PolygonVertices.size() != 3 * triangles)
  {
    throw std::runtime_error("the kernel's output is not triangles");
  }
  nb::dict result;
  const size_t outputPoints = r.Points.size() / 3;
  result["points"] = OwningArray(std::move(r.Points), { outputPoints, 3 });
  result["faces"] = OwningArray(std::move(r.PolygonVertices), { triangles, 3 });
  result["input_index"] = OwningArray(std::move(r.InputIndex), { triangles });
  result["input_cell_id"] = OwningArray(std::move(r.InputCellId), { triangles });
  result["flipped"] = OwningArray(std::move(r.Flipped), { triangles });
  result["stats"] = BooleanStatistics(r.Statistics);
  return result;
}
}

nb::dict BooleanStatistics(const csg::NaryBooleanStatistics& s)
{
  nb::dict stats;
  stats["topology_s"] = s.TopologySeconds;
  stats["kd_vertices_s"] = s.KdVerticesSeconds;
  stats["facets_s"] = s.FacetsSeconds;
  stats["kernel_s"] = s.TotalSeconds;
  stats["input_facets"] = s.InputFacets;
  stats["kd_nodes"] = s.KdNodes;
  stats["kd_leaves"] = s.KdLeaves;
  stats["kd_pruned_cells"] = s.KdPrunedCells;
  stats["kd_max_depth"] = s.KdMaxDepth;
  stats["vertices_by_order"] =
    nb::make_tuple(s.VerticesByOrder[0], s.VerticesByOrder[1], s.VerticesByOrder[2]);
  stats["looplets"] = s.Looplets;
  stats["collapsed_facets"] = s.CollapsedFacets;
  stats["inverted_facets"] = s.InvertedFacets;
  stats["predicates_filtered"] = s.PredicatesFiltered;
  stats["predicates_exact"] = s.PredicatesExact;
  stats["threads"] = s.Threads;
  return stats;
}

TriangleFans FanTriangulate(const csg::Mesh& mesh)
{
  TriangleFans fans;
  for (int64_t f = 0; f < mesh.GetNumberOfFacets(); ++f)
  {
    const int64_t first = mesh.FacetOffsets[f], count = mesh.FacetOffsets[f + 1] - first;
    for (int64_t k = 1; k + 1 < count; ++k)
    {
      fans.Triangles.insert(fans.Triangles.end(),
        { mesh.FacetVertices[first], mesh.FacetVertices[first + k],
          mesh.FacetVertices[first + k + 1] });
      fans.FacetOfTriangle.push_back(f);
    }
  }
  return fans;
}

/** A QuickCSG paper case as numpy meshes, each facet fanned into triangles (the same
 * triangles then go to any peer). */
nb::dict PaperCase(const std::string& name, uint64_t seed)
{
  csg::PaperCase c = csg::MakePaperCase(name, seed);
  if (c.Inputs.empty())
  {
    std::string names;
    for (const std::string& known : csg::PaperCaseNames())
    {
      names += (names.empty() ? "" : ", ") + known;
    }
    throw nb::value_error(("unknown paper case '" + name + "' (" + names + ")").c_str());
  }
  nb::list meshes;
  for (csg::Mesh& mesh : c.Inputs)
  {
    TriangleFans fans = FanTriangulate(mesh);
    const size_t points = mesh.Points.size() / 3, triangles = fans.FacetOfTriangle.size();
    meshes.append(nb::make_tuple(OwningArray(std::move(mesh.Points), { points, 3 }),
      OwningArray(std::move(fans.Triangles), { triangles, 3 })));
  }
  nb::dict result;
  result["meshes"] = meshes;
  result["expression"] = c.Expression;
  result["description"] = c.Description;
  return result;
}

void BindBoolean(nb::module_& m)
{
  m.def("paper_case", &PaperCase, nb::arg("name"), nb::arg("seed") = 1,
    "A benchmark case of the QuickCSG paper: meshes (triangles) and the expression over them.");
  m.def("boolean", &Boolean, nb::arg("points"), nb::arg("faces"), nb::arg("expression"),
    nb::arg("threads") = 0,
    "The boolean function `expression` of the meshes (points N x 3 float64, faces M x k "
    "int64, closed and outward): a dict of points, faces (triangles), input_index, "
    "input_cell_id, flipped and stats. Raises ValueError with the kernel's message.");
}
}

NB_MODULE(_kernel, m)
{
  m.doc() =
    "vtkCSG's VTK-free kernels (exact n-ary booleans, CSG scenes, visual hulls) on numpy arrays";
  csgpython::BindBoolean(m);
  csgpython::BindScene(m);
  csgpython::BindVisualHull(m);
}
