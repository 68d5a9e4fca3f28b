// SPDX-License-Identifier: BSD-3-Clause
#include "csgOpenCSGPeer.h"

#include "csgPrimitiveTessellation.h"

#include <GL/glew.h> // before opencsg.h, which needs its entry points
#include <opencsg.h>

#include <algorithm>
#include <cmath>

namespace csg
{
namespace
{
/** One literal of a product: a range of the shared vertex buffer. */
class MeshPrimitive : public OpenCSG::Primitive
{
public:
  MeshPrimitive(OpenCSG::Operation operation, unsigned int convexity, GLuint buffer, GLint first,
    GLsizei count, const Vec3& colour)
    : OpenCSG::Primitive(operation, convexity)
    , Buffer(buffer)
    , First(first)
    , Count(count)
    , Colour(colour)
  {
  }
  // OpenCSG changes GL state between the primitives it draws: bind the arrays every time.
  void render() override
  {
    glBindBuffer(GL_ARRAY_BUFFER, this->Buffer);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glVertexPointer(3, GL_FLOAT, 6 * sizeof(float), nullptr);
    glNormalPointer(GL_FLOAT, 6 * sizeof(float), reinterpret_cast<const void*>(3 * sizeof(float)));
    glDrawArrays(GL_TRIANGLES, this->First, this->Count);
  }
  void Shade()
  {
    glColor3d(this->Colour.x, this->Colour.y, this->Colour.z);
    this->render();
  }

private:
  GLuint Buffer;
  GLint First;
  GLsizei Count;
  Vec3 Colour;
};

using Polygon = std::vector<Vec3>;

std::vector<Polygon> Facets(const Mesh& mesh)
{
  std::vector<Polygon> facets(mesh.GetNumberOfFacets());
  for (int64_t f = 0; f < mesh.GetNumberOfFacets(); ++f)
  {
    for (int64_t k = mesh.FacetOffsets[f]; k < mesh.FacetOffsets[f + 1]; ++k)
    {
      facets[f].emplace_back(&mesh.Points[3 * mesh.FacetVertices[k]]);
    }
  }
  return facets;
}

/**
 * A closed convex polyhedron cut to the side Dot(normal, x) <= offset, capped on the plane
 * (Sutherland-Hodgman per facet; the cap is the cut points in angular order about normal).
 */
std::vector<Polygon> ClipConvex(
  const std::vector<Polygon>& facets, const Vec3& normal, double offset)
{
  std::vector<Polygon> clipped;
  Polygon cut;
  for (const Polygon& facet : facets)
  {
    Polygon kept;
    for (size_t k = 0; k < facet.size(); ++k)
    {
      const Vec3& a = facet[k];
      const Vec3& b = facet[(k + 1) % facet.size()];
      const double da = Dot(normal, a) - offset, db = Dot(normal, b) - offset;
      if (da <= 0)
      {
        kept.push_back(a);
      }
      if ((da < 0 && db > 0) || (da > 0 && db < 0))
      {
        kept.push_back(a + (da / (da - db)) * (b - a));
        cut.push_back(kept.back());
      }
    }
    if (kept.size() >= 3)
    {
      clipped.push_back(std::move(kept));
    }
  }
  if (cut.size() >= 3)
  {
    Vec3 centre(0, 0, 0);
    for (const Vec3& p : cut)
    {
      centre = centre + (1.0 / cut.size()) * p;
    }
    const Vec3 u =
      Normalized(Cross(normal, std::fabs(normal.x) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0)));
    const Vec3 v = Cross(normal, u);
    std::sort(cut.begin(), cut.end(), [&](const Vec3& p, const Vec3& q) {
      return std::atan2(Dot(p - centre, v), Dot(p - centre, u)) <
        std::atan2(Dot(q - centre, v), Dot(q - centre, u));
    });
    clipped.push_back(std::move(cut)); // counter-clockwise about the outward normal
  }
  return clipped;
}

/** Appends the polygons, fanned into triangles, as (position, normal) floats. */
void AppendTriangles(const std::vector<Polygon>& polygons, std::vector<float>& vertices)
{
  for (const Polygon& polygon : polygons)
  {
    // Newell's normal: right for any planar polygon.
    Vec3 normal(0, 0, 0);
    for (size_t k = 0; k < polygon.size(); ++k)
    {
      normal = normal + Cross(polygon[k], polygon[(k + 1) % polygon.size()]);
    }
    normal = Normalized(normal);
    for (size_t k = 1; k + 1 < polygon.size(); ++k)
    {
      for (const Vec3& p : { polygon[0], polygon[k], polygon[k + 1] })
      {
        for (double v : { p.x, p.y, p.z, normal.x, normal.y, normal.z })
        {
          vertices.push_back(static_cast<float>(v));
        }
      }
    }
  }
}

/**
 * The primitive's facets, a convex one cut to the box: image-based CSG goes wrong where a
 * primitive reaches past the near plane (the cheese's bevel is a large rotated box), and
 * no product reaches outside the root's bounds. `box` is those bounds, slightly grown, so
 * that the cuts stay out of sight.
 */
std::vector<Polygon> FacetsInside(const Primitive& primitive, const Mesh& mesh, const Box& box)
{
  std::vector<Polygon> facets = Facets(mesh);
  const Box bounds = PrimitiveBounds(primitive);
  if (primitive.Type == PrimitiveType::Torus)
  {
    return facets;
  }
  for (int axis = 0; axis < 3; ++axis)
  {
    Vec3 normal(0, 0, 0);
    normal[axis] = 1;
    if (bounds.hi[axis] > box.hi[axis])
    {
      facets = ClipConvex(facets, normal, box.hi[axis]);
    }
    if (bounds.lo[axis] < box.lo[axis])
    {
      facets = ClipConvex(facets, -1.0 * normal, -box.lo[axis]);
    }
  }
  return facets;
}
}

struct OpenCSGPeer::Internals
{
  GLuint Buffer = 0;
  long long Triangles = 0;
  std::vector<std::unique_ptr<MeshPrimitive>> Literals;
  std::vector<std::vector<OpenCSG::Primitive*>> Products;
};

OpenCSGPeer::OpenCSGPeer()
  : Impl(new Internals)
{
}

OpenCSGPeer::~OpenCSGPeer()
{
  glDeleteBuffers(1, &this->Impl->Buffer);
  OpenCSG::freeResources();
}

void OpenCSGPeer::Build(const Scene& scene, const SumOfProducts& products, int resolution,
  int algorithm, int depthComplexity)
{
  TessellationOptions options;
  options.Resolution = resolution;
  std::vector<GLint> first(scene.Primitives.size(), -1);
  std::vector<GLsizei> count(scene.Primitives.size(), 0);
  std::vector<float> vertices;
  std::vector<int32_t> faceIds;
  const Box& bounds = scene.Bounds[scene.Root];
  Box grown = bounds;
  const Vec3 margin = (0.01 * Norm(bounds.hi - bounds.lo)) * Vec3(1, 1, 1);
  grown.Add(bounds.hi + margin);
  grown.Add(bounds.lo - margin);
  glGenBuffers(1, &this->Impl->Buffer);
  for (const auto& product : products.Products)
  {
    std::vector<OpenCSG::Primitive*> literals;
    for (int32_t literal : product)
    {
      const int32_t id = literal >= 0 ? literal : ~literal;
      const Primitive& primitive = scene.Primitives[id];
      if (first[id] < 0)
      {
        first[id] = static_cast<GLint>(vertices.size() / 6);
        const Mesh mesh = TessellatePrimitive(primitive, options, bounds, faceIds);
        AppendTriangles(FacetsInside(primitive, mesh, grown), vertices);
        count[id] = static_cast<GLsizei>(vertices.size() / 6 - first[id]);
      }
      // All primitives are convex but the torus, which a ray crosses up to 4 times.
      const unsigned int convexity = primitive.Type == PrimitiveType::Torus ? 2 : 1;
      this->Impl->Literals.emplace_back(new MeshPrimitive(
        literal >= 0 ? OpenCSG::Intersection : OpenCSG::Subtraction, convexity, this->Impl->Buffer,
        first[id], count[id], Vec3(primitive.Color[0], primitive.Color[1], primitive.Color[2])));
      literals.push_back(this->Impl->Literals.back().get());
    }
    this->Impl->Products.push_back(std::move(literals));
  }
  this->Impl->Triangles = static_cast<long long>(vertices.size() / 18);
  glBindBuffer(GL_ARRAY_BUFFER, this->Impl->Buffer);
  glBufferData(GL_ARRAY_BUFFER, vertices.size() * sizeof(float), vertices.data(), GL_STATIC_DRAW);
  OpenCSG::setOption(OpenCSG::AlgorithmSetting, algorithm);
  OpenCSG::setOption(OpenCSG::DepthComplexitySetting, depthComplexity);
}

void OpenCSGPeer::Draw(const ViewCamera& camera, int width, int height)
{
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, width, height);
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  double composite[16];
  camera.CompositeMatrix(static_cast<double>(width) / height, composite);
  glMatrixMode(GL_PROJECTION);
  glLoadTransposeMatrixd(composite);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity(); // world coordinates are eye coordinates for the lights below
  const Vec3 toCamera = -1.0 * camera.Direction();
  const GLfloat headlight[4] = { static_cast<GLfloat>(toCamera.x), static_cast<GLfloat>(toCamera.y),
    static_cast<GLfloat>(toCamera.z), 0 };
  glLightfv(GL_LIGHT0, GL_POSITION, headlight);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE); // subtracted primitives show their inside
  glEnable(GL_LIGHT0);
  glEnable(GL_COLOR_MATERIAL);
  glEnable(GL_DEPTH_TEST);

  for (const auto& product : this->Impl->Products)
  {
    OpenCSG::render(product);
    glDepthFunc(GL_EQUAL);
    glEnable(GL_LIGHTING);
    for (OpenCSG::Primitive* literal : product)
    {
      static_cast<MeshPrimitive*>(literal)->Shade();
    }
    glDisable(GL_LIGHTING);
    glDepthFunc(GL_LESS);
  }
  glDisableClientState(GL_NORMAL_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
}

std::vector<bool> OpenCSGPeer::Coverage(int width, int height)
{
  std::vector<float> depth(static_cast<size_t>(width) * height);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_DEPTH_COMPONENT, GL_FLOAT, depth.data());
  std::vector<bool> covered(depth.size());
  for (size_t p = 0; p < depth.size(); ++p)
  {
    covered[p] = depth[p] < 1.0f;
  }
  return covered;
}

long long OpenCSGPeer::GetNumberOfTriangles() const
{
  return this->Impl->Triangles;
}
}
