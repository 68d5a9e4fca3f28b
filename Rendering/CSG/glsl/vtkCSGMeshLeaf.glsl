// SPDX-License-Identifier: BSD-3-Clause
// Mesh leaves: the twin of MeshLeaf::FirstCrossing (csgMeshLeaf.cxx), on the BVH and corners
// of csgGpuLayout.h. vtkOpenGLCSGMapper inserts it at the //VTK::CSGMeshLeaf::Dec tag of
// vtkCSGTraversalFS.glsl, whose csgNodes, csgOrigin, csgDirection, CsgHit and csgEnterBox it
// uses; compiled in only where a leaf is a mesh (CSG_HAS_MESH).

#ifdef CSG_HAS_MESH // defined by the mapper when a leaf is a mesh
// The BVH's median splits of at most 2^31 triangles, four a leaf, are 30 levels
// deep at most: a walk holds one node a level, and two at the last.
const int CSG_MESH_STACK = 32;

// One triangle, Moller and Trumbore with its edges included, as MeshLeaf::FirstCrossing.
void csgMeshTriangle(int corners, int slot, vec3 o, vec3 d, float tMin, inout float best,
  inout int hitCorners, inout int hitSlot)
{
  vec3 a = texelFetch(csgPrimitives, corners).xyz;
  vec3 e1 = texelFetch(csgPrimitives, corners + 1).xyz - a;
  vec3 e2 = texelFetch(csgPrimitives, corners + 2).xyz - a;
  vec3 p = cross(d, e2);
  float det = dot(e1, p);
  if (det == 0.0)
  {
    return;
  }
  vec3 s = o - a;
  float u = dot(s, p) / det;
  vec3 q = cross(s, e1);
  float v = dot(d, q) / det;
  float t = dot(e2, q) / det;
  if (u >= 0.0 && v >= 0.0 && u + v <= 1.0 && t > tMin && t < best)
  {
    best = t;
    hitCorners = corners;
    hitSlot = slot;
  }
}

// The first crossing of leaf `leaf`'s mesh after tMin: its BVH walked depth first, a node's
// (at most four, TrianglesPerBVHLeaf) triangles spelled out. Unlike the analytic primitives
// this step loops (over the BVH): on llvmpipe its iterations count against the fragment's
// 65535 (csgEnterBox), which a large mesh seen through many leaves can reach.
CsgHit csgIntersectMesh(ivec4 leaf, float tMin)
{
  int base = CSG_PRIMITIVE_TEXELS * leaf.y;
  vec4 row0 = texelFetch(csgPrimitives, base + 3);
  vec4 row1 = texelFetch(csgPrimitives, base + 4);
  vec4 row2 = texelFetch(csgPrimitives, base + 5);
  vec3 o = vec3(dot(row0.xyz, csgOrigin) + row0.w, dot(row1.xyz, csgOrigin) + row1.w,
    dot(row2.xyz, csgOrigin) + row2.w);
  vec3 d = vec3(dot(row0.xyz, csgDirection), dot(row1.xyz, csgDirection),
    dot(row2.xyz, csgDirection));
  // Unlike csgIntersectPrimitive's quadratics, the crossings need no restart of the ray
  // nearer the mesh, which would move t and let a crossing come back as one after itself.
  float best = CSG_INF;
  int hitCorners = -1, hitSlot = -1;
  int stack[CSG_MESH_STACK];
  int depth = 0;
  stack[depth++] = leaf.z;
  while (depth > 0)
  {
    ivec4 node = texelFetch(csgNodes, stack[--depth]);
    if (csgEnterBox(texelFetch(csgPrimitives, node.z).xyz,
          texelFetch(csgPrimitives, node.z + 1).xyz, o, d, tMin, best) == CSG_INF)
    {
      continue;
    }
    if (node.y == 0)
    {
      stack[depth++] = node.x;
      stack[depth++] = node.x + 1;
      continue;
    }
    csgMeshTriangle(node.x, node.w, o, d, tMin, best, hitCorners, hitSlot);
    if (node.y > 1)
    {
      csgMeshTriangle(node.x + 3, node.w + 1, o, d, tMin, best, hitCorners, hitSlot);
    }
    if (node.y > 2)
    {
      csgMeshTriangle(node.x + 6, node.w + 2, o, d, tMin, best, hitCorners, hitSlot);
    }
    if (node.y > 3)
    {
      csgMeshTriangle(node.x + 9, node.w + 3, o, d, tMin, best, hitCorners, hitSlot);
    }
  }
  if (hitCorners < 0)
  {
    return csgNoHit();
  }
  vec3 a = texelFetch(csgPrimitives, hitCorners).xyz;
  vec3 n = cross(texelFetch(csgPrimitives, hitCorners + 1).xyz - a,
    texelFetch(csgPrimitives, hitCorners + 2).xyz - a);
  int facet = texelFetch(csgNodes, hitSlot / 4)[hitSlot % 4];
  // The transpose of the object-from-world matrix takes the normal to the tree's space.
  vec3 normal = csgNormalized(mat3(row0.xyz, row1.xyz, row2.xyz) * n);
  return CsgHit(best, normal, leaf.y, facet, dot(d, n) < 0.0 ? CSG_ENTER : CSG_EXIT);
}
#endif
