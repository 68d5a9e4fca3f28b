// SPDX-License-Identifier: BSD-3-Clause
// Numpy arrays in and out of vtkcsg._kernel: inputs C-contiguous on the CPU, outputs owning a
// copy of the kernel's vectors.
#ifndef csgPythonArrays_h
#define csgPythonArrays_h

#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>

#include <cstdint>
#include <vector>

namespace csgpython
{
namespace nb = nanobind;
using PointArray = nb::ndarray<const double, nb::ndim<2>, nb::c_contig, nb::device::cpu>;
using FaceArray = nb::ndarray<const int64_t, nb::ndim<2>, nb::c_contig, nb::device::cpu>;

/** A numpy array owning a copy of `values`, `rows` x `columns` (columns 0: one dimension). */
template <typename T>
nb::ndarray<nb::numpy, T> ToNumpy(const std::vector<T>& values, size_t rows, size_t columns)
{
  auto* data = new std::vector<T>(values);
  nb::capsule owner(data, [](void* p) noexcept { delete static_cast<std::vector<T>*>(p); });
  if (columns == 0)
  {
    return nb::ndarray<nb::numpy, T>(data->data(), { rows }, owner);
  }
  return nb::ndarray<nb::numpy, T>(data->data(), { rows, columns }, owner);
}

void BindBoolean(nb::module_& m);
void BindScene(nb::module_& m);
}

#endif
