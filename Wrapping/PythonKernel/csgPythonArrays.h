// SPDX-License-Identifier: BSD-3-Clause
// Numpy arrays in and out of vtkcsg._kernel: inputs C-contiguous on the CPU, outputs owning the
// kernel's vectors.
#ifndef csgPythonArrays_h
#define csgPythonArrays_h

#include "csgMesh.h"
#include "csgNaryBoolean.h"

#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>

#include <cstdint>
#include <initializer_list>
#include <vector>

namespace csgpython
{
namespace nb = nanobind;
using PointArray = nb::ndarray<const double, nb::ndim<2>, nb::c_contig, nb::device::cpu>;
using FaceArray = nb::ndarray<const int64_t, nb::ndim<2>, nb::c_contig, nb::device::cpu>;

/** A numpy array of the given shape taking over `values`. */
template <typename T>
nb::ndarray<nb::numpy, T> OwningArray(std::vector<T>&& values, std::initializer_list<size_t> shape)
{
  auto* data = new std::vector<T>(std::move(values));
  nb::capsule owner(data, [](void* p) noexcept { delete static_cast<std::vector<T>*>(p); });
  return nb::ndarray<nb::numpy, T>(data->data(), shape.size(), shape.begin(), owner);
}

/** Triangle fans of a mesh's (convex) facets, each triangle's facet in `facetOfTriangle`. */
struct TriangleFans
{
  std::vector<int64_t> Triangles; // 3 per triangle
  std::vector<int64_t> FacetOfTriangle;
};
TriangleFans FanTriangulate(const csg::Mesh& mesh);

/** The boolean kernel's figures as a dict (stage seconds, KD cells, vertices, predicates). */
nb::dict BooleanStatistics(const csg::NaryBooleanStatistics& s);

void BindBoolean(nb::module_& m);
void BindScene(nb::module_& m);
void BindVisualHull(nb::module_& m);
}

#endif
