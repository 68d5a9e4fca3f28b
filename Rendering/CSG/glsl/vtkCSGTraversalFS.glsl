//VTK::System::Dec
// SPDX-License-Identifier: BSD-3-Clause
// Per-fragment CSG ray tracing: the GLSL twin of csgTraversal.cxx (Ulyanov, Bogolepov,
// Turlapov §2.1, corrected Table 1), line by line: same actions, same tables, same three
// stacks, sized from the tree height by the mapper (the CSGStack tag below). The camera ray
// of the fragment runs from the near plane (t = 0) to the far plane (t = 1) in world
// coordinates and is traced in the tree's (model) coordinates, which leaves t unchanged.

//VTK::CSGStack::Dec

//VTK::CSGPrimitives::Dec

uniform isamplerBuffer csgNodes; // (type, left or primitive, right, parent)
uniform samplerBuffer csgBounds; // (lo, 0), (hi, 0) per node
uniform int csgRoot;

// Satellites (0 instances: the single tree at csgRoot): objects' trees in the buffers above,
// then a top-level BVH over the instances and the instance records (csgGpuLayout.h).
uniform int csgInstanceCount;
uniform int csgBVHRoot;       // in csgNodes and (2 texels per node) csgBounds
uniform int csgInstanceFirst; // in csgNodes; object-from-world rows at 2 csgInstanceFirst + 3k
const int CSG_BVH_STACK = 32; // csg::TopLevelMaxDepth

in vec2 texCoord; // (0, 0) to (1, 1) over the viewport (vtkOpenGLQuadHelper)
// The GL viewport (x, y, width, height): rays from gl_FragCoord, so that any proxy geometry
// (vtkCSGProxyVS.glsl) can start the fragments. Width 0: rays from texCoord, for a quad.
uniform vec4 csgViewport;
uniform mat4 csgDCWCMatrix;  // normalized device to world coordinates
uniform mat4 csgWCDCMatrix;  // world to normalized device coordinates
uniform mat4 csgWCMCMatrix;  // world to model (the tree's) coordinates
uniform mat3 csgNormalMatrix; // model to world normals
uniform vec3 csgCameraPosition;
uniform vec3 csgViewDirection; // unit direction of projection
uniform int csgParallel;
uniform int csgIdMode; // 1: write (primitive, face, distance, prop) instead of a colour
uniform float csgPropIndex;
// vtkHardwareSelector passes (0: off): 1 writes csgSelectionColor (prop, composite or process
// colour), 2 and 3 the low and high 24 bits of the primitive id (the cell id).
uniform int csgSelectionPass;
uniform vec3 csgSelectionColor;

// Phong with the renderer's lights, the actor's property and each primitive's colour.
const int CSG_MAX_LIGHTS = 8;
uniform int csgNumberOfLights;
uniform vec3 csgLightColor[CSG_MAX_LIGHTS];
uniform vec3 csgLightDirection[CSG_MAX_LIGHTS]; // world direction light travels (directional)
uniform vec3 csgLightPosition[CSG_MAX_LIGHTS];
uniform int csgLightPositional[CSG_MAX_LIGHTS];
uniform float csgAmbient;
uniform float csgDiffuse;
uniform float csgSpecular;
uniform float csgSpecularPower;
uniform vec3 csgDiffuseColor; // used where a primitive has no colour
uniform vec3 csgSpecularColor;

//VTK::Output::Dec

// Node types (csg::NodeType), hit states (csg::HitState), actions (csg::TraversalAction).
const int CSG_LEAF = 0;
const int CSG_ENTER = 0;
const int CSG_EXIT = 1;
const int CSG_MISS = 2;
const int CSG_GOTO_LFT = 0;
const int CSG_GOTO_RGH = 1;
const int CSG_SAVE_LFT = 2;
const int CSG_LOAD_LFT = 3;
const int CSG_LOAD_RGH = 4;
const int CSG_COMPUTE = 5;
const int CSG_VIRTUAL_ROOT = -1; // its left sub-tree is the root, its right one is empty

// Table 1 entries (csg::table::Action bit flags).
const int MISS = 1;
const int RET_L = 2;
const int RET_R = 4;
const int RET_L_IF_CLOSER = 8;
const int RET_R_IF_CLOSER = 16;
const int LOOP_L = 32;
const int LOOP_R = 64;
const int LOOP_L_IF_CLOSER = 128;
const int LOOP_R_IF_CLOSER = 256;
const int FLIP_R = 512;

// [operation: union, intersection, difference][state of L][state of R], as csgTraversal.cxx.
const int csgTables[27] = int[27](
  // union
  RET_L_IF_CLOSER | RET_R_IF_CLOSER, RET_R_IF_CLOSER | LOOP_L, RET_L,
  RET_L_IF_CLOSER | LOOP_R, LOOP_L_IF_CLOSER | LOOP_R_IF_CLOSER, RET_L,
  RET_R, RET_R, MISS,
  // intersection
  LOOP_L_IF_CLOSER | LOOP_R_IF_CLOSER, RET_L_IF_CLOSER | LOOP_R, MISS,
  RET_R_IF_CLOSER | LOOP_L, RET_L_IF_CLOSER | RET_R_IF_CLOSER, MISS,
  MISS, MISS, MISS,
  // difference
  RET_L_IF_CLOSER | LOOP_R, LOOP_L_IF_CLOSER | LOOP_R_IF_CLOSER, RET_L,
  RET_L_IF_CLOSER | RET_R_IF_CLOSER | FLIP_R, RET_R_IF_CLOSER | FLIP_R | LOOP_L, RET_L,
  MISS, MISS, MISS);

struct CsgHit
{
  float t;
  vec3 normal;
  int primitive;
  int face;
  int state;
};

CsgHit csgNoHit()
{
  return CsgHit(CSG_INF, vec3(0.0), -1, -1, CSG_MISS);
}

// The ray, in model coordinates (of the instance's object, for satellites).
vec3 csgOrigin;
vec3 csgDirection;
int csgTreeRoot; // the root being traversed: csgRoot, or the instance's object's

// Registers and stacks of the automaton (Fig. 3 and 4).
int csgNode;
float csgTMin;
CsgHit csgL; // (tL, NL)
CsgHit csgR; // (tR, NR)
int csgAction;
int csgActions[CSG_ACTION_STACK];
int csgActionTop;
CsgHit csgHits[CSG_HIT_STACK];
int csgHitTop;
float csgTimes[CSG_TIME_STACK];
int csgTimeTop;

void csgPushAction(int a)
{
  csgActions[csgActionTop++] = a;
}
int csgPopAction()
{
  return csgActions[--csgActionTop];
}
void csgPushHit(CsgHit h)
{
  csgHits[csgHitTop++] = h;
}
CsgHit csgPopHit()
{
  return csgHits[--csgHitTop];
}
void csgPushTime(float t)
{
  csgTimes[csgTimeTop++] = t;
}
float csgPopTime()
{
  return csgTimes[--csgTimeTop];
}

int csgLeftOf(int node)
{
  return node == CSG_VIRTUAL_ROOT ? csgTreeRoot : texelFetch(csgNodes, node).y;
}

// One slab of csgEnterBox: narrows [t0, t1] to where the ray is between lo and hi along an
// axis (o, d: the ray's components); false where it never is.
bool csgEnterSlab(float lo, float hi, float o, float d, inout float t0, inout float t1)
{
  if (d == 0.0)
  {
    return !(o < lo || o > hi);
  }
  float tLo = (lo - o) / d, tHi = (hi - o) / d;
  t0 = max(t0, d > 0.0 ? tLo : tHi);
  t1 = min(t1, d > 0.0 ? tHi : tLo);
  return true;
}

// Where the ray enters box (lo, hi) within (tMin, tMax), or CSG_INF where it does not;
// inclusive, so touching counts. The axes are spelled out rather than looped over: llvmpipe
// caps the loop iterations of a fragment, all loops together, at 65535 (gallivm's
// LP_MAX_TGSI_LOOP_ITERATIONS) and silently stops there, so a traversal step must not
// iterate anything but the main loop of csgTraverse.
float csgEnterBox(vec3 lo, vec3 hi, vec3 o, vec3 d, float tMin, float tMax)
{
  float t0 = tMin, t1 = tMax;
  bool inside = csgEnterSlab(lo.x, hi.x, o.x, d.x, t0, t1) &&
    csgEnterSlab(lo.y, hi.y, o.y, d.y, t0, t1) && csgEnterSlab(lo.z, hi.z, o.z, d.z, t0, t1);
  return inside && t0 <= t1 ? t0 : CSG_INF;
}

//VTK::CSGMeshLeaf::Dec

// Ray against a node's bounds over (tMin, +inf).
bool csgIntersectBounds(int node, float tMin)
{
  return csgEnterBox(texelFetch(csgBounds, 2 * node).xyz, texelFetch(csgBounds, 2 * node + 1).xyz,
           csgOrigin, csgDirection, tMin, CSG_INF) < CSG_INF;
}

// INTERSECT of a leaf: the first crossing of its primitive after tMin, classified. The
// (at most two) intervals are spelled out, without a loop (csgEnterBox).
bool csgFirstCrossing(CsgInterval iv, int primitive, float tMin, inout CsgHit hit)
{
  bool enter = iv.entry.t > tMin;
  if (enter || iv.exit.t > tMin)
  {
    CsgCrossing c = enter ? iv.entry : iv.exit;
    hit = CsgHit(c.t, c.normal, primitive, c.face, enter ? CSG_ENTER : CSG_EXIT);
    return true;
  }
  return false;
}

CsgHit csgIntersectLeaf(ivec4 leaf, float tMin)
{
#ifdef CSG_HAS_MESH
  if (leaf.z >= 0) // a mesh leaf keeps its BVH's root in place of a right child
  {
    return csgIntersectMesh(leaf, tMin);
  }
#endif
  int primitive = leaf.y;
  CsgInterval intervals[2];
  int n = csgIntersectPrimitive(primitive, csgOrigin, csgDirection, intervals);
  CsgHit hit = csgNoHit();
  if (n > 0 && !csgFirstCrossing(intervals[0], primitive, tMin, hit) && n > 1)
  {
    csgFirstCrossing(intervals[1], primitive, tMin, hit);
  }
  return hit;
}

// GOTOPARENT with the sub-tree's result: it lands in the parent's register for the side it
// came from, and the parent resumes with the action it pushed before descending. The
// root's parent texel is -1, the virtual root.
void csgReturn(CsgHit result)
{
  int parent = texelFetch(csgNodes, csgNode).w;
  if (csgLeftOf(parent) == csgNode)
  {
    csgL = result;
  }
  else
  {
    csgR = result;
  }
  csgNode = parent;
  csgAction = csgPopAction();
}

// GoTo (Fig. 4, left): descend into one child; intersect the leaves under it at once.
void csgGoTo()
{
  csgNode = csgAction == CSG_GOTO_LFT ? csgLeftOf(csgNode) : texelFetch(csgNodes, csgNode).z;
  ivec4 node = texelFetch(csgNodes, csgNode);
  if (node.x == CSG_LEAF)
  {
    csgReturn(csgIntersectLeaf(node, csgTMin));
    return;
  }
  int left = node.y, right = node.z;
  ivec4 leftNode = texelFetch(csgNodes, left);
  ivec4 rightNode = texelFetch(csgNodes, right);
  bool gotoL = csgIntersectBounds(left, csgTMin);
  bool gotoR = csgIntersectBounds(right, csgTMin);
  csgL = csgNoHit();
  csgR = csgNoHit();
  if (gotoL && leftNode.x == CSG_LEAF)
  {
    csgL = csgIntersectLeaf(leftNode, csgTMin);
    gotoL = false;
  }
  if (gotoR && rightNode.x == CSG_LEAF)
  {
    csgR = csgIntersectLeaf(rightNode, csgTMin);
    gotoR = false;
  }
  if (gotoL && gotoR)
  {
    // Both sides are operations: the right one starts from this node's tmin, which the
    // left one will have moved by its loops.
    csgPushTime(csgTMin);
    csgPushAction(CSG_LOAD_LFT);
    csgPushAction(CSG_SAVE_LFT);
    csgAction = CSG_GOTO_LFT;
  }
  else if (gotoL)
  {
    csgPushHit(csgR);
    csgPushAction(CSG_LOAD_RGH);
    csgAction = CSG_GOTO_LFT;
  }
  else if (gotoR)
  {
    csgPushHit(csgL);
    csgPushAction(CSG_LOAD_LFT);
    csgAction = CSG_GOTO_RGH;
  }
  else
  {
    csgAction = CSG_COMPUTE;
  }
}

// COMPUTE (Fig. 4, right): apply the CSG table; true once the virtual root has its hit.
bool csgCompute()
{
  if (csgAction == CSG_LOAD_LFT)
  {
    csgL = csgPopHit();
  }
  else if (csgAction == CSG_LOAD_RGH)
  {
    csgR = csgPopHit();
  }
  if (csgNode == CSG_VIRTUAL_ROOT)
  {
    return true; // V = root u (empty): its "Miss R" column returns L for every state
  }
  int op = texelFetch(csgNodes, csgNode).x - 1; // union is 1
  int actions = csgTables[9 * op + 3 * csgL.state + csgR.state];
  bool leftCloser = csgL.t <= csgR.t, rightCloser = csgR.t < csgL.t;
  if ((actions & MISS) != 0)
  {
    csgReturn(csgNoHit());
  }
  else if ((actions & RET_L) != 0 || ((actions & RET_L_IF_CLOSER) != 0 && leftCloser))
  {
    csgReturn(csgL);
  }
  else if ((actions & RET_R) != 0 || ((actions & RET_R_IF_CLOSER) != 0 && rightCloser))
  {
    if ((actions & FLIP_R) != 0)
    {
      // Leaving the subtracted solid enters the difference, and vice versa.
      csgR.normal = -csgR.normal;
      csgR.state = csgR.state == CSG_ENTER ? CSG_EXIT : CSG_ENTER;
    }
    csgReturn(csgR);
  }
  else if ((actions & LOOP_L) != 0 || ((actions & LOOP_L_IF_CLOSER) != 0 && leftCloser))
  {
    csgTMin = csgL.t;
    csgPushHit(csgR);
    csgPushAction(CSG_LOAD_RGH);
    csgAction = CSG_GOTO_LFT;
  }
  else if ((actions & LOOP_R) != 0 || ((actions & LOOP_R_IF_CLOSER) != 0 && rightCloser))
  {
    csgTMin = csgR.t;
    csgPushHit(csgL);
    csgPushAction(CSG_LOAD_LFT);
    csgAction = CSG_GOTO_RGH;
  }
  else
  {
    csgReturn(csgNoHit());
  }
  return false;
}

// Nearest boundary point of the root solid with t > tMin (csg::Traverse).
CsgHit csgTraverse(float tMin)
{
  csgNode = CSG_VIRTUAL_ROOT;
  csgTMin = tMin;
  csgL = csgNoHit();
  csgR = csgNoHit();
  csgAction = CSG_GOTO_LFT;
  csgActionTop = 0;
  csgHitTop = 0;
  csgTimeTop = 0;
  csgPushAction(CSG_COMPUTE); // V's continuation once the root has returned
  while (true)
  {
    if (csgAction == CSG_SAVE_LFT)
    {
      csgTMin = csgPopTime();
      csgPushHit(csgL);
      csgAction = CSG_GOTO_RGH;
    }
    if (csgAction == CSG_GOTO_LFT || csgAction == CSG_GOTO_RGH)
    {
      csgGoTo();
    }
    else if (csgCompute())
    {
      break;
    }
  }
  return csgL;
}

// The trees to trace along the model ray: the single tree once, or (satellites) each
// instance whose box the ray enters before the nearest hit so far, walking the top-level
// BVH nearer child first. csgNextTree places the ray in the tree's coordinates (t
// unchanged) and sets csgTreeRoot and csgInstance; csgInstanceNormal takes the tree's
// normals back to model coordinates. One call site of csgTraverse keeps the shader small.
int csgWalk[CSG_BVH_STACK];
int csgWalkTop;
int csgLeafNext, csgLeafEnd; // instances of the current BVH leaf
bool csgSinglePending;
ivec4 csgInstance; // (root, first primitive, first global id, 0): global = primitive - y + z
mat3 csgInstanceNormal;

float csgEnterBVHNode(int node, vec3 o, vec3 d, float tMax)
{
  return csgEnterBox(texelFetch(csgBounds, 2 * (csgBVHRoot + node)).xyz,
    texelFetch(csgBounds, 2 * (csgBVHRoot + node) + 1).xyz, o, d, 0.0, tMax);
}

void csgStartWalk()
{
  csgSinglePending = csgInstanceCount == 0;
  csgWalkTop = 0;
  csgLeafNext = 0;
  csgLeafEnd = 0;
  if (!csgSinglePending)
  {
    csgWalk[csgWalkTop++] = 0;
  }
}

bool csgNextTree(vec3 originM, vec3 directionM, float tMax)
{
  if (csgSinglePending)
  {
    csgSinglePending = false;
    csgOrigin = originM;
    csgDirection = directionM;
    csgTreeRoot = csgRoot;
    csgInstance = ivec4(csgRoot, 0, 0, 0);
    csgInstanceNormal = mat3(1.0);
    return true;
  }
#ifdef CSG_SATELLITES // defined by the mapper in satellites mode: single trees compile faster
  while (true)
  {
    if (csgLeafNext < csgLeafEnd)
    {
      int k = csgLeafNext++;
      csgInstance = texelFetch(csgNodes, csgInstanceFirst + k);
      if (csgInstance.x < 0)
      {
        continue; // an empty object
      }
      int rows = 2 * csgInstanceFirst + 3 * k;
      vec4 r0 = texelFetch(csgBounds, rows), r1 = texelFetch(csgBounds, rows + 1),
           r2 = texelFetch(csgBounds, rows + 2);
      csgOrigin = vec3(dot(r0.xyz, originM) + r0.w, dot(r1.xyz, originM) + r1.w,
        dot(r2.xyz, originM) + r2.w);
      csgDirection =
        vec3(dot(r0.xyz, directionM), dot(r1.xyz, directionM), dot(r2.xyz, directionM));
      // Object to model normals: the transposed linear part of object-from-model.
      csgInstanceNormal = mat3(r0.xyz, r1.xyz, r2.xyz);
      csgTreeRoot = csgInstance.x;
      return true;
    }
    if (csgWalkTop == 0)
    {
      return false;
    }
    int index = csgWalk[--csgWalkTop];
    if (csgEnterBVHNode(index, originM, directionM, tMax) >= CSG_INF)
    {
      continue; // missed, or no nearer than the hit found since it was pushed
    }
    ivec4 node = texelFetch(csgNodes, csgBVHRoot + index);
    if (node.w > 0)
    {
      csgLeafNext = node.z;
      csgLeafEnd = node.z + node.w;
      continue;
    }
    bool leftFirst = csgEnterBVHNode(node.x, originM, directionM, tMax) <=
      csgEnterBVHNode(node.y, originM, directionM, tMax);
    csgWalk[csgWalkTop++] = leftFirst ? node.y : node.x;
    csgWalk[csgWalkTop++] = leftFirst ? node.x : node.y;
  }
#else
  return false;
#endif
}

// The nearest hit over the trees along the model ray (originM, directionM) in (0, tMax]
// (a halfspace never left reports t = +inf: no hit). Its normal is in model coordinates;
// primitive is the id written out (global for satellites), -1 without a hit.
CsgHit csgNearest(vec3 originM, vec3 directionM, float tMax, out int primitive)
{
  CsgHit hit = csgNoHit();
  primitive = -1;
  csgStartWalk();
  while (csgNextTree(originM, directionM, min(hit.t, tMax)))
  {
    // The root's own bounds first: most fragments of a quad miss them.
    if (!csgIntersectBounds(csgTreeRoot, 0.0))
    {
      continue;
    }
    CsgHit treeHit = csgTraverse(0.0);
    if (treeHit.state != CSG_MISS && treeHit.t <= tMax && treeHit.t < hit.t)
    {
      treeHit.normal = csgInstanceNormal * treeHit.normal;
      hit = treeHit;
      primitive = treeHit.primitive - csgInstance.y + csgInstance.z;
    }
  }
  csgOrigin = originM; // instances moved the ray into their objects
  csgDirection = directionM;
  return hit;
}

#ifdef CSG_SHADOWS // defined by the mapper when its Shadows are on
// Whether anything lies between a lit point and light i: a ray from the point, moved off
// the surface by offset along the normal nM (the side the light shines on), to the light
// (positional: t in (0, 1]) or away against its direction (directional), in model
// coordinates. The twin of the test's CPU computation with csg::Traverse.
bool csgInShadow(int i, vec3 pointM, vec3 nM, float offset)
{
  vec3 origin = pointM + offset * nM;
  bool positional = csgLightPositional[i] != 0;
  vec3 direction = positional ? (csgWCMCMatrix * vec4(csgLightPosition[i], 1.0)).xyz - origin
                              : mat3(csgWCMCMatrix) * -csgLightDirection[i];
  int blocker;
  csgNearest(origin, direction, positional ? 1.0 : 0.5 * CSG_INF, blocker);
  return blocker >= 0;
}
#endif

// Phong at the hit of the camera ray, given in world (pointW, directionW) and model (pointM,
// directionM, as hit.normal) coordinates.
vec3 csgShade(CsgHit hit, vec3 pointW, vec3 directionW, vec3 pointM, vec3 directionM)
{
  int base = CSG_PRIMITIVE_TEXELS * hit.primitive;
  vec3 color = texelFetch(csgPrimitives, base).w > 0.5 ? texelFetch(csgPrimitives, base + 6).rgb
                                                       : csgDiffuseColor;
  vec3 n = normalize(csgNormalMatrix * hit.normal);
  vec3 toEye = -normalize(directionW);
  if (dot(n, toEye) < 0.0)
  {
    n = -n; // seen from inside (the ray starts in the solid): light the side we see
  }
  vec3 diffuse = vec3(0.0), specular = vec3(0.0);
  for (int i = 0; i < csgNumberOfLights; ++i)
  {
    vec3 toLight = csgLightPositional[i] != 0 ? normalize(csgLightPosition[i] - pointW)
                                              : -csgLightDirection[i];
    float lambert = max(dot(n, toLight), 0.0);
#ifdef CSG_SHADOWS
    // Off the surface by 1e-3 of the camera ray's length, well above its float error.
    vec3 nM = normalize(hit.normal);
    if (lambert > 0.0 &&
      csgInShadow(i, pointM, dot(nM, directionM) > 0.0 ? -nM : nM,
        1e-3 * hit.t * length(directionM)))
    {
      continue;
    }
#endif
    diffuse += lambert * csgLightColor[i];
    if (lambert > 0.0)
    {
      specular += pow(max(dot(reflect(-toLight, n), toEye), 0.0), csgSpecularPower) *
        csgLightColor[i];
    }
  }
  return csgAmbient * color + csgDiffuse * diffuse * color +
    csgSpecular * specular * csgSpecularColor;
}

// 24 bits of an id as the RGB bytes that vtkHardwareSelector reads back, red lowest.
vec3 csgIdBytes(int id)
{
  return vec3(float(id & 255), float((id >> 8) & 255), float((id >> 16) & 255)) / 255.0;
}

void main()
{
  vec2 ndc = csgViewport.z > 0.0 ? 2.0 * (gl_FragCoord.xy - csgViewport.xy) / csgViewport.zw - 1.0
                                  : 2.0 * texCoord - 1.0;
  vec4 nearW = csgDCWCMatrix * vec4(ndc, -1.0, 1.0);
  vec4 farW = csgDCWCMatrix * vec4(ndc, 1.0, 1.0);
  vec3 originW = nearW.xyz / nearW.w;
  vec3 directionW = farW.xyz / farW.w - originW;
  csgOrigin = (csgWCMCMatrix * vec4(originW, 1.0)).xyz;
  csgDirection = mat3(csgWCMCMatrix) * directionW;

  // The nearest hit before the far plane (t = 1).
  int primitive; // the id written out: global for satellites
  CsgHit hit = csgNearest(csgOrigin, csgDirection, 1.0, primitive);
  if (primitive < 0)
  {
    discard;
  }

  vec3 pointW = originW + hit.t * directionW;
  vec4 pointDC = csgWCDCMatrix * vec4(pointW, 1.0);
  float zDC = pointDC.z / pointDC.w;
  gl_FragDepth = 0.5 * ((gl_DepthRange.far - gl_DepthRange.near) * zDC + gl_DepthRange.near +
                   gl_DepthRange.far);

  if (csgSelectionPass != 0)
  {
    vec3 color = csgSelectionPass == 1
      ? csgSelectionColor
      : csgIdBytes(csgSelectionPass == 2 ? primitive : primitive >> 24);
    gl_FragData[0] = vec4(color, 1.0);
  }
  else if (csgIdMode != 0)
  {
    float distance = csgParallel != 0 ? dot(pointW - csgCameraPosition, csgViewDirection)
                                      : length(pointW - csgCameraPosition);
    gl_FragData[0] = vec4(float(primitive), float(hit.face), distance, csgPropIndex);
  }
  else
  {
    gl_FragData[0] =
      vec4(csgShade(hit, pointW, directionW, csgOrigin + hit.t * csgDirection, csgDirection), 1.0);
  }
}
