// SPDX-License-Identifier: BSD-3-Clause
#include "csgGLTraversal.h"

#define GL_GLEXT_PROTOTYPES
#include <GL/glcorearb.h>

// Rendering/CSG/glsl as strings, written at build time by EncodeGlsl.cmake.
#include "csgStandaloneShaders.h"

#include <algorithm>
#include <cmath>
#include <fstream>

namespace csg
{
namespace
{
// vtkOpenGLQuadHelper's varying, from a strip of four vertices without attributes.
const char* const QuadVS = R"glsl(#version 150
out vec2 texCoord;
void main()
{
  vec2 corner = vec2((gl_VertexID & 1) != 0 ? 1.0 : -1.0, (gl_VertexID & 2) != 0 ? 1.0 : -1.0);
  texCoord = 0.5 * corner + 0.5;
  gl_Position = vec4(corner, 0.0, 1.0);
}
)glsl";

void Replace(std::string& text, const std::string& tag, const std::string& with)
{
  for (size_t at = text.find(tag); at != std::string::npos; at = text.find(tag, at + with.size()))
  {
    text.replace(at, tag.size(), with);
  }
}

/**
 * The fragment shader as vtkOpenGLCSGMapper::Prepare substitutes it (stack sizes for the
 * height rounded up to 8, satellites mode for instances, the torus code where the layout
 * has one, the primitives) and as vtkOpenGLShaderCache finishes it (version, one output in
 * place of gl_FragData[0]).
 */
std::string TraversalFragmentShader(const GpuLayout& layout)
{
  const GpuStackSizes sizes = StackSizesForHeight(8 * std::max(1, (layout.Height + 7) / 8));
  std::string fs = vtkCSGTraversalFS;
  Replace(fs, "//VTK::System::Dec", "#version 150");
  Replace(fs, "//VTK::CSGStack::Dec",
    "#define CSG_ACTION_STACK " + std::to_string(sizes.Actions) + "\n#define CSG_HIT_STACK " +
      std::to_string(sizes.Hits) + "\n#define CSG_TIME_STACK " + std::to_string(sizes.Times) +
      (layout.InstanceCount > 0 ? "\n#define CSG_SATELLITES" : "") + GpuPrimitiveDefines(layout));
  Replace(fs, "//VTK::CSGPrimitives::Dec", vtkCSGPrimitives);
  Replace(fs, "//VTK::CSGMeshLeaf::Dec", vtkCSGMeshLeaf);
  Replace(fs, "//VTK::Output::Dec", "out vec4 fragOutput0;");
  Replace(fs, "gl_FragData[0]", "fragOutput0");
  return fs;
}

bool Compile(GLuint shader, const std::string& source, std::string* error)
{
  const char* text = source.c_str();
  glShaderSource(shader, 1, &text, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok)
  {
    char log[4096] = {};
    glGetShaderInfoLog(shader, sizeof(log), nullptr, log);
    *error = std::string("shader compile: ") + log;
  }
  return ok == GL_TRUE;
}

/** A row-major double matrix as the column-major floats glUniformMatrix4fv takes. */
void SetMatrix(GLuint program, const char* name, const double m[16])
{
  float columns[16];
  for (int r = 0; r < 4; ++r)
  {
    for (int c = 0; c < 4; ++c)
    {
      columns[4 * c + r] = static_cast<float>(m[4 * r + c]);
    }
  }
  glUniformMatrix4fv(glGetUniformLocation(program, name), 1, GL_FALSE, columns);
}

void SetVector(GLuint program, const char* name, const Vec3& v)
{
  glUniform3f(glGetUniformLocation(program, name), static_cast<float>(v.x), static_cast<float>(v.y),
    static_cast<float>(v.z));
}

template <typename T>
void UploadTexels(GLuint buffer, GLuint texture, const std::vector<T>& texels, GLenum format)
{
  glBindBuffer(GL_TEXTURE_BUFFER, buffer);
  // An empty buffer cannot back a texture: keep one texel.
  const std::vector<T> one(4, T());
  const std::vector<T>& data = texels.empty() ? one : texels;
  glBufferData(GL_TEXTURE_BUFFER, data.size() * sizeof(T), data.data(), GL_STATIC_DRAW);
  glBindTexture(GL_TEXTURE_BUFFER, texture);
  glTexBuffer(GL_TEXTURE_BUFFER, format, buffer);
}

/** Uploads texels[from, end) in place when the buffer has their size, else all of them. */
template <typename T>
void UploadTexelsFrom(
  GLuint buffer, GLuint texture, const std::vector<T>& texels, size_t from, GLenum format)
{
  glBindBuffer(GL_TEXTURE_BUFFER, buffer);
  GLint bytes = 0;
  glGetBufferParameteriv(GL_TEXTURE_BUFFER, GL_BUFFER_SIZE, &bytes);
  if (static_cast<size_t>(bytes) != texels.size() * sizeof(T))
  {
    UploadTexels(buffer, texture, texels, format);
    return;
  }
  glBufferSubData(GL_TEXTURE_BUFFER, static_cast<GLintptr>(from * sizeof(T)),
    static_cast<GLsizeiptr>((texels.size() - from) * sizeof(T)), texels.data() + from);
}
}

GpuLayout FlattenObjectSceneForGpu(const ObjectScene& scene)
{
  std::vector<const Scene*> objects;
  for (const Scene& object : scene.Objects)
  {
    objects.push_back(&object);
  }
  return FlattenInstancesForGpu(
    objects, scene.Instances, BuildTopLevelBVH(InstanceBounds(objects, scene.Instances)));
}

GLTraversal::~GLTraversal()
{
  glDeleteProgram(this->Program);
  glDeleteVertexArrays(1, &this->VertexArray);
  glDeleteTextures(3, this->Textures);
  glDeleteBuffers(3, this->Buffers);
  glDeleteFramebuffers(1, &this->Framebuffer);
  glDeleteRenderbuffers(1, &this->ColourTarget);
  glDeleteRenderbuffers(1, &this->IdTarget);
}

bool GLTraversal::Build(const GpuLayout& layout, int width, int height, std::string* error)
{
  this->Width = width;
  this->Height = height;
  this->Root = layout.Root;
  this->InstanceCount = layout.InstanceCount;
  this->BVHRoot = layout.BVHRoot;
  this->InstanceFirst = layout.InstanceFirst;
  this->ObjectPrimitiveTexels = layout.Primitives.size();
  glGenBuffers(3, this->Buffers);
  glGenTextures(3, this->Textures);
  UploadTexels(this->Buffers[0], this->Textures[0], layout.Nodes, GL_RGBA32I);
  UploadTexels(this->Buffers[1], this->Textures[1], layout.Bounds, GL_RGBA32F);
  UploadTexels(this->Buffers[2], this->Textures[2], layout.Primitives, GL_RGBA32F);

  GLuint vs = glCreateShader(GL_VERTEX_SHADER), fs = glCreateShader(GL_FRAGMENT_SHADER);
  const bool compiled =
    Compile(vs, QuadVS, error) && Compile(fs, TraversalFragmentShader(layout), error);
  this->Program = glCreateProgram();
  glAttachShader(this->Program, vs);
  glAttachShader(this->Program, fs);
  glBindFragDataLocation(this->Program, 0, "fragOutput0");
  glLinkProgram(this->Program);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint linked = GL_FALSE;
  glGetProgramiv(this->Program, GL_LINK_STATUS, &linked);
  if (!compiled || !linked)
  {
    if (compiled)
    {
      char log[4096] = {};
      glGetProgramInfoLog(this->Program, sizeof(log), nullptr, log);
      *error = std::string("shader link: ") + log;
    }
    return false;
  }
  glGenVertexArrays(1, &this->VertexArray);

  // Colour (RGBA8) and ids (RGBA32F), one at a time on attachment 0; no depth buffer: the
  // quad is the only geometry.
  glGenFramebuffers(1, &this->Framebuffer);
  glGenRenderbuffers(1, &this->ColourTarget);
  glGenRenderbuffers(1, &this->IdTarget);
  glBindRenderbuffer(GL_RENDERBUFFER, this->ColourTarget);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
  glBindRenderbuffer(GL_RENDERBUFFER, this->IdTarget);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA32F, width, height);
  glBindFramebuffer(GL_FRAMEBUFFER, this->Framebuffer);
  for (GLuint target : { this->IdTarget, this->ColourTarget })
  {
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, target);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    {
      *error = "the off-screen target is incomplete";
      return false;
    }
  }
  return true;
}

bool GLTraversal::UpdateInstances(const GpuLayout& layout)
{
  if (this->InstanceCount == 0 || layout.InstanceCount == 0 || layout.BVHRoot != this->BVHRoot ||
    layout.Primitives.size() != this->ObjectPrimitiveTexels)
  {
    return false;
  }
  // The objects' nodes and bounds come first and stay: 1 and 2 texels per node.
  const size_t objectNodes = static_cast<size_t>(layout.BVHRoot);
  UploadTexelsFrom(this->Buffers[0], this->Textures[0], layout.Nodes, 4 * objectNodes, GL_RGBA32I);
  UploadTexelsFrom(this->Buffers[1], this->Textures[1], layout.Bounds, 8 * objectNodes, GL_RGBA32F);
  glBindBuffer(GL_TEXTURE_BUFFER, 0);
  glBindTexture(GL_TEXTURE_BUFFER, 0);
  this->InstanceCount = layout.InstanceCount;
  this->InstanceFirst = layout.InstanceFirst;
  return true;
}

void GLTraversal::Draw(const ViewCamera& camera, bool ids)
{
  glBindFramebuffer(GL_FRAMEBUFFER, this->Framebuffer);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
    ids ? this->IdTarget : this->ColourTarget);
  glViewport(0, 0, this->Width, this->Height);
  glDisable(GL_DEPTH_TEST);
  if (ids)
  {
    glClearColor(-1, -1, 0, -1);
  }
  else
  {
    glClearColor(0, 0, 0, 1);
  }
  glClear(GL_COLOR_BUFFER_BIT);

  const GLuint p = this->Program;
  glUseProgram(p);
  const char* samplers[3] = { "csgNodes", "csgBounds", "csgPrimitives" };
  for (int unit = 0; unit < 3; ++unit)
  {
    glActiveTexture(GL_TEXTURE0 + unit);
    glBindTexture(GL_TEXTURE_BUFFER, this->Textures[unit]);
    glUniform1i(glGetUniformLocation(p, samplers[unit]), unit);
  }
  glUniform1i(glGetUniformLocation(p, "csgRoot"), this->Root);
  glUniform1i(glGetUniformLocation(p, "csgInstanceCount"), this->InstanceCount);
  glUniform1i(glGetUniformLocation(p, "csgBVHRoot"), this->BVHRoot);
  glUniform1i(glGetUniformLocation(p, "csgInstanceFirst"), this->InstanceFirst);

  double wcdc[16], dcwc[16];
  camera.CompositeMatrix(static_cast<double>(this->Width) / this->Height, wcdc);
  InvertMatrix(wcdc, dcwc);
  const double identity[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
  SetMatrix(p, "csgWCDCMatrix", wcdc);
  SetMatrix(p, "csgDCWCMatrix", dcwc);
  SetMatrix(p, "csgWCMCMatrix", identity); // the tree is in world coordinates
  const float normalMatrix[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
  glUniformMatrix3fv(glGetUniformLocation(p, "csgNormalMatrix"), 1, GL_FALSE, normalMatrix);
  SetVector(p, "csgCameraPosition", camera.Position);
  SetVector(p, "csgViewDirection", camera.Direction());
  glUniform1i(glGetUniformLocation(p, "csgParallel"), 0);
  glUniform1i(glGetUniformLocation(p, "csgIdMode"), ids ? 1 : 0);
  glUniform1f(glGetUniformLocation(p, "csgPropIndex"), 0);

  // A white headlight, and the property of a default vtkActor with some highlight.
  glUniform1i(glGetUniformLocation(p, "csgNumberOfLights"), 1);
  SetVector(p, "csgLightColor", Vec3(1, 1, 1));
  SetVector(p, "csgLightDirection", camera.Direction());
  glUniform1i(glGetUniformLocation(p, "csgLightPositional"), 0);
  glUniform1f(glGetUniformLocation(p, "csgAmbient"), 0.1f);
  glUniform1f(glGetUniformLocation(p, "csgDiffuse"), 0.8f);
  glUniform1f(glGetUniformLocation(p, "csgSpecular"), 0.3f);
  glUniform1f(glGetUniformLocation(p, "csgSpecularPower"), 20.0f);
  SetVector(p, "csgDiffuseColor", Vec3(0.9, 0.9, 0.9));
  SetVector(p, "csgSpecularColor", Vec3(1, 1, 1));

  glBindVertexArray(this->VertexArray);
  glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  // Leave GL as found, texture unit 0 active: fixed-function drawing (OpenCSG) may follow.
  glBindVertexArray(0);
  glUseProgram(0);
  for (int unit = 2; unit >= 0; --unit)
  {
    glActiveTexture(GL_TEXTURE0 + unit);
    glBindTexture(GL_TEXTURE_BUFFER, 0);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

void GLTraversal::DrawColour(const ViewCamera& camera)
{
  this->Draw(camera, false);
}

std::vector<int> GLTraversal::PrimitiveIds(const ViewCamera& camera)
{
  this->Draw(camera, true);
  glBindFramebuffer(GL_FRAMEBUFFER, this->Framebuffer);
  std::vector<float> texels(4 * static_cast<size_t>(this->Width) * this->Height);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, this->Width, this->Height, GL_RGBA, GL_FLOAT, texels.data());
  std::vector<int> ids(texels.size() / 4);
  for (size_t p = 0; p < ids.size(); ++p)
  {
    ids[p] = static_cast<int>(std::lround(texels[4 * p]));
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  return ids;
}

std::vector<uint8_t> GLTraversal::ReadColour()
{
  glBindFramebuffer(GL_FRAMEBUFFER, this->Framebuffer);
  glFramebufferRenderbuffer(
    GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, this->ColourTarget);
  std::vector<uint8_t> rgb = ReadRGB(this->Width, this->Height);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  return rgb;
}

std::vector<uint8_t> ReadRGB(int width, int height)
{
  const size_t row = 3 * static_cast<size_t>(width);
  std::vector<uint8_t> bottomUp(row * height), topDown(row * height);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, bottomUp.data());
  for (int j = 0; j < height; ++j)
  {
    std::copy_n(bottomUp.data() + row * (height - 1 - j), row, topDown.data() + row * j);
  }
  return topDown;
}

bool WritePPM(const std::string& path, int width, int height, const std::vector<uint8_t>& rgb)
{
  std::ofstream file(path, std::ios::binary);
  file << "P6\n" << width << " " << height << "\n255\n";
  file.write(reinterpret_cast<const char*>(rgb.data()), static_cast<std::streamsize>(rgb.size()));
  return static_cast<bool>(file.flush());
}

std::string GLRendererString()
{
  const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  return std::string(renderer ? renderer : "?") + " | " + (version ? version : "?");
}
}
