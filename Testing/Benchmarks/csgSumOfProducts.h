// SPDX-License-Identifier: BSD-3-Clause
#ifndef csgSumOfProducts_h
#define csgSumOfProducts_h

#include "csgScene.h"

#include <cstdint>
#include <vector>

namespace csg
{
/**
 * A CSG tree normalized to a union of products (Goldfeather et al.), the input of
 * image-based CSG renderers such as OpenCSG: each product intersects its positive
 * primitives and subtracts its negative ones. Literal l >= 0 is primitive l, l < 0 is
 * primitive ~l subtracted. The rules: a union concatenates; an intersection multiplies
 * out, a x b for every pair; A - B subtracts B's products one at a time, and subtracting
 * (l1 n l2 n ...) from p gives (p - l1) u (p - l2) u ..., so a difference grows by the
 * size of every product of B. Every product starts from a positive literal.
 */
struct SumOfProducts
{
  std::vector<std::vector<int32_t>> Products;
  bool Complete = false; // false: stopped at maxLiterals, Products is empty
  int64_t Literals = 0;
};

/** Normalizes the tree under scene.Root, stopping once the products hold maxLiterals. */
SumOfProducts NormalizeToProducts(const Scene& scene, int64_t maxLiterals);
}

#endif
