// SPDX-License-Identifier: BSD-3-Clause
#include "vtkOpenGLCSGMapper.h"

#include "vtkActor.h"
#include "vtkCSGTree.h"
#include "vtkCamera.h"
#include "vtkExecutive.h"
#include "vtkHardwareSelector.h"
#include "vtkInformation.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLBufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkOpenGLVertexArrayObject.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkSmartPointer.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include "csgGpuLayout.h"
#include "csgScene.h"
#include "csgTopLevelBVH.h"

// Generated from glsl/ at build time (vtk_encode_string).
#include "vtkCSGMeshLeaf.h"
#include "vtkCSGPrimitives.h"
#include "vtkCSGProxyVS.h"
#include "vtkCSGTraversalFS.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkOpenGLCSGMapper);

namespace
{
constexpr int MaxLights = 8; // CSG_MAX_LIGHTS in vtkCSGTraversalFS.glsl

/** A row-major VTK matrix as the column-major floats glUniformMatrix expects. */
void ColumnMajor(const vtkMatrix4x4* m, float out[16])
{
  for (int r = 0; r < 4; ++r)
  {
    for (int c = 0; c < 4; ++c)
    {
      out[4 * c + r] = static_cast<float>(m->GetElement(r, c));
    }
  }
}

/** One texture buffer of RGBA texels over one buffer object. */
struct TexelBuffer
{
  vtkNew<vtkOpenGLBufferObject> Buffer;
  vtkNew<vtkTextureObject> Texture;

  template <typename T>
  bool Upload(vtkOpenGLRenderWindow* context, const std::vector<T>& texels, int vtkType,
    unsigned int internalFormat)
  {
    if (!this->Buffer->Upload(texels, vtkOpenGLBufferObject::TextureBuffer))
    {
      return false;
    }
    this->Texture->SetContext(context);
    // Set explicitly: the default for VTK_INT would be a normalized float format.
    this->Texture->SetInternalFormat(internalFormat);
    return this->Texture->CreateTextureBuffer(
      static_cast<unsigned int>(texels.size() / 4), 4, vtkType, this->Buffer);
  }

  void Release(vtkWindow* window)
  {
    this->Texture->ReleaseGraphicsResources(window);
    this->Buffer->ReleaseGraphicsResources();
  }
};

/**
 * The triangles that start the fragments (vtkCSGProxyVS.glsl): the faces of bounds, a
 * little enlarged, wound counter-clockwise seen from outside; or, for unbounded trees,
 * two triangles over the viewport in normalized device coordinates.
 */
std::vector<float> ProxyTriangles(const double* bounds)
{
  if (!bounds)
  {
    return { -1, -1, 0, 1, -1, 0, 1, 1, 0, -1, -1, 0, 1, 1, 0, -1, 1, 0 };
  }
  // The shader tests the exact bounds: the margin only keeps rasterization from missing
  // pixels the bounds graze.
  double size = 0;
  for (int i = 0; i < 3; ++i)
  {
    size = std::max({ size, bounds[2 * i + 1] - bounds[2 * i], std::fabs(bounds[2 * i]),
      std::fabs(bounds[2 * i + 1]) });
  }
  const double margin = 1e-4 * size;
  std::vector<float> triangles;
  for (int axis = 0; axis < 3; ++axis)
  {
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    for (int side = 0; side < 2; ++side)
    {
      // Corners (0,0), (1,0), (1,1), (0,1) in (u, v) turn about +axis: reversed for -axis.
      const int order[2][4] = { { 0, 3, 2, 1 }, { 0, 1, 2, 3 } };
      double quad[4][3];
      for (int k = 0; k < 4; ++k)
      {
        const int corner = order[side][k];
        const bool a = corner == 1 || corner == 2, b = corner >= 2;
        quad[k][axis] = side ? bounds[2 * axis + 1] + margin : bounds[2 * axis] - margin;
        quad[k][u] = a ? bounds[2 * u + 1] + margin : bounds[2 * u] - margin;
        quad[k][v] = b ? bounds[2 * v + 1] + margin : bounds[2 * v] - margin;
      }
      for (int k : { 0, 1, 2, 0, 2, 3 })
      {
        triangles.insert(triangles.end(),
          { static_cast<float>(quad[k][0]), static_cast<float>(quad[k][1]),
            static_cast<float>(quad[k][2]) });
      }
    }
  }
  return triangles;
}
}

struct vtkOpenGLCSGMapper::Internals
{
  // Satellites mode, on while there are instances.
  std::vector<vtkSmartPointer<vtkCSGTree>> Objects;
  std::vector<csg::ObjectInstance> Instances;
  vtkTimeStamp InstancesTime;

  std::vector<const csg::Scene*> ObjectScenes() const
  {
    std::vector<const csg::Scene*> scenes;
    for (const auto& object : this->Objects)
    {
      scenes.push_back(&object->GetScene());
    }
    return scenes;
  }

  /** Latest change of the objects or the instances. */
  vtkMTimeType SatellitesTime() const
  {
    vtkMTimeType time = this->InstancesTime.GetMTime();
    for (const auto& object : this->Objects)
    {
      time = std::max(time, object->GetMTime());
    }
    return time;
  }

  TexelBuffer Nodes, Bounds, Primitives;
  int32_t Root = -1;
  int32_t InstanceCount = 0, BVHRoot = -1, InstanceFirst = -1;
  int64_t PrimitiveCount = 0;
  const void* UploadedSource = nullptr; // the tree, or this for satellites; never dereferenced
  vtkTimeStamp UploadTime;
  vtkOpenGLRenderWindow* Context = nullptr;

  // The program is specific to the stack sizes, built for ProgramHeight levels, to the
  // mode, to shadows and to tori; the shader cache owns it.
  vtkShaderProgram* Program = nullptr;
  int ProgramHeight = -1;
  bool ProgramSatellites = false;
  bool ProgramShadows = false;
  std::string ProgramPrimitives;
  std::string PrimitiveDefines; // of the uploaded layout (csg::GpuPrimitiveDefines)

  // The proxy: a box, or a viewport quad when Box is false.
  vtkNew<vtkOpenGLBufferObject> Proxy;
  vtkNew<vtkOpenGLVertexArrayObject> ProxyArray;
  vtkShaderProgram* ProxyArrayProgram = nullptr; // the program ProxyArray was bound for
  int ProxyVertices = 0;
  bool Box = false;

  vtkMTimeType ReportedTreeTime = 0; // height error already reported for this tree

  void Release(vtkWindow* window)
  {
    this->Nodes.Release(window);
    this->Bounds.Release(window);
    this->Primitives.Release(window);
    this->Proxy->ReleaseGraphicsResources();
    this->ProxyArray->ReleaseGraphicsResources();
    this->ProxyArrayProgram = nullptr;
    this->Program = nullptr;
    this->ProgramHeight = -1;
    this->UploadedSource = nullptr;
    this->Context = nullptr;
  }
};

//------------------------------------------------------------------------------
vtkOpenGLCSGMapper::vtkOpenGLCSGMapper()
  : MaxTreeHeight(64)
  , Shadows(false)
  , Impl(new Internals)
{
}

//------------------------------------------------------------------------------
vtkOpenGLCSGMapper::~vtkOpenGLCSGMapper() = default;

//------------------------------------------------------------------------------
int vtkOpenGLCSGMapper::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkCSGTree");
  info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1); // satellites need none
  return 1;
}

//------------------------------------------------------------------------------
int vtkOpenGLCSGMapper::AddObject(vtkCSGTree* object)
{
  if (!object)
  {
    vtkErrorMacro("AddObject needs a tree.");
    return -1;
  }
  this->Impl->Objects.emplace_back(object);
  this->Impl->InstancesTime.Modified();
  this->Modified();
  return static_cast<int>(this->Impl->Objects.size()) - 1;
}

//------------------------------------------------------------------------------
int vtkOpenGLCSGMapper::AddInstance(int object, vtkMatrix4x4* worldFromObject)
{
  if (object < 0 || object >= this->GetNumberOfObjects())
  {
    vtkErrorMacro(<< "AddInstance: no object " << object << ".");
    return -1;
  }
  this->Impl->Instances.emplace_back();
  this->Impl->Instances.back().Object = object;
  const int instance = this->GetNumberOfInstances() - 1;
  if (!this->SetInstanceMatrix(instance, worldFromObject))
  {
    this->Impl->Instances.pop_back();
    return -1;
  }
  return instance;
}

//------------------------------------------------------------------------------
bool vtkOpenGLCSGMapper::SetInstanceMatrix(int instance, vtkMatrix4x4* worldFromObject)
{
  if (instance < 0 || instance >= this->GetNumberOfInstances() || !worldFromObject)
  {
    vtkErrorMacro(<< "SetInstanceMatrix: no instance " << instance << " or no matrix.");
    return false;
  }
  if (!csg::SetInstanceTransform(this->Impl->Instances[instance], worldFromObject->GetData()))
  {
    vtkErrorMacro(<< "SetInstanceMatrix: the matrix of instance " << instance
                  << " is not an invertible affine map.");
    return false;
  }
  this->Impl->InstancesTime.Modified();
  this->Modified();
  return true;
}

//------------------------------------------------------------------------------
int vtkOpenGLCSGMapper::GetNumberOfObjects()
{
  return static_cast<int>(this->Impl->Objects.size());
}

//------------------------------------------------------------------------------
int vtkOpenGLCSGMapper::GetNumberOfInstances()
{
  return static_cast<int>(this->Impl->Instances.size());
}

//------------------------------------------------------------------------------
void vtkOpenGLCSGMapper::RemoveAllObjects()
{
  this->Impl->Objects.clear();
  this->Impl->Instances.clear();
  this->Impl->InstancesTime.Modified();
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkOpenGLCSGMapper::SetInputData(vtkCSGTree* tree)
{
  this->SetInputDataInternal(0, tree);
}

//------------------------------------------------------------------------------
vtkCSGTree* vtkOpenGLCSGMapper::GetInputTree()
{
  if (this->GetNumberOfInputConnections(0) == 0)
  {
    return nullptr;
  }
  if (vtkAlgorithm* producer = this->GetInputAlgorithm())
  {
    producer->Update();
  }
  return vtkCSGTree::SafeDownCast(this->GetInputDataObject(0, 0));
}

//------------------------------------------------------------------------------
double* vtkOpenGLCSGMapper::GetBounds()
{
  if (!this->Impl->Instances.empty())
  {
    csg::Box all;
    for (const csg::Box& box :
      csg::InstanceBounds(this->Impl->ObjectScenes(), this->Impl->Instances))
    {
      all.Add(box);
    }
    for (int i = 0; i < 3; ++i)
    {
      this->Bounds[2 * i] = all.lo[i];
      this->Bounds[2 * i + 1] = all.hi[i];
    }
  }
  else
  {
    vtkCSGTree* tree = this->GetInputTree();
    if (!tree || tree->IsEmpty())
    {
      return nullptr;
    }
    tree->GetBounds(this->Bounds);
  }
  for (int i = 0; i < 6; i += 2)
  {
    if (!std::isfinite(this->Bounds[i]) || !std::isfinite(this->Bounds[i + 1]) ||
      this->Bounds[i] > this->Bounds[i + 1])
    {
      return nullptr;
    }
  }
  return this->Bounds;
}

//------------------------------------------------------------------------------
void vtkOpenGLCSGMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  this->Impl->Release(window);
  this->Modified();
}

//------------------------------------------------------------------------------
vtkShaderProgram* vtkOpenGLCSGMapper::Prepare(vtkRenderer* ren)
{
  Internals& impl = *this->Impl;
  auto* context = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  const bool satellites = !impl.Instances.empty();
  vtkCSGTree* tree = satellites ? nullptr : this->GetInputTree();
  if (!context || (!satellites && (!tree || tree->IsEmpty())))
  {
    return nullptr;
  }
  const void* source = satellites ? static_cast<const void*>(this) : tree;
  const vtkMTimeType sourceTime = satellites ? impl.SatellitesTime() : tree->GetMTime();
  int height = 0;
  if (satellites)
  {
    for (const auto& object : impl.Objects)
    {
      height = std::max(height, object->IsEmpty() ? 0 : object->GetHeight());
    }
  }
  else
  {
    height = tree->GetHeight();
  }
  if (height > this->MaxTreeHeight)
  {
    // Once per tree version, not once per frame.
    if (impl.ReportedTreeTime != sourceTime)
    {
      impl.ReportedTreeTime = sourceTime;
      vtkErrorMacro(<< "CSG tree of height " << height << " exceeds MaxTreeHeight "
                    << this->MaxTreeHeight
                    << " of the traversal stacks: not drawn. Optimize it (vtkCSGTreeOptimizer) "
                       "or raise MaxTreeHeight.");
    }
    return nullptr;
  }
  if (impl.Context != context)
  {
    if (impl.Context)
    {
      impl.Release(impl.Context);
    }
    impl.Context = context;
  }

  if (impl.UploadedSource != source || sourceTime > impl.UploadTime)
  {
    csg::GpuLayout layout;
    if (satellites)
    {
      // Moved instances need a new top-level BVH: rebuilt, not refitted (csgTopLevelBVH.h).
      const std::vector<const csg::Scene*> objects = impl.ObjectScenes();
      layout = csg::FlattenInstancesForGpu(objects, impl.Instances,
        csg::BuildTopLevelBVH(csg::InstanceBounds(objects, impl.Instances)));
    }
    else
    {
      layout = csg::FlattenForGpu(tree->GetScene());
    }
    if (!impl.Nodes.Upload(context, layout.Nodes, VTK_INT, GL_RGBA32I) ||
      !impl.Bounds.Upload(context, layout.Bounds, VTK_FLOAT, GL_RGBA32F) ||
      !impl.Primitives.Upload(context, layout.Primitives, VTK_FLOAT, GL_RGBA32F))
    {
      vtkErrorMacro("Could not upload the CSG tree into texture buffers.");
      impl.UploadedSource = nullptr;
      return nullptr;
    }
    impl.Root = layout.Root;
    impl.InstanceCount = layout.InstanceCount;
    impl.BVHRoot = layout.BVHRoot;
    impl.InstanceFirst = layout.InstanceFirst;
    impl.PrimitiveCount = layout.GlobalPrimitiveCount;
    impl.PrimitiveDefines = csg::GpuPrimitiveDefines(layout);
    const double* bounds = this->GetBounds();
    const std::vector<float> proxy = ProxyTriangles(bounds);
    if (!impl.Proxy->Upload(proxy, vtkOpenGLBufferObject::ArrayBuffer))
    {
      vtkErrorMacro("Could not upload the CSG tree's proxy geometry.");
      impl.UploadedSource = nullptr;
      return nullptr;
    }
    impl.ProxyVertices = static_cast<int>(proxy.size() / 3);
    impl.Box = bounds != nullptr;
    impl.ProxyArrayProgram = nullptr;
    impl.UploadedSource = source;
    impl.UploadTime.Modified();
  }

  // Stacks for the height rounded up to a multiple of 8: edits of the tree rarely need a
  // new program, and each costs a compile (seconds on llvmpipe).
  const int stackHeight = 8 * std::max(1, (height + 7) / 8);
  vtkOpenGLShaderCache* cache = context->GetShaderCache();
  if (!impl.Program || impl.ProgramHeight != stackHeight || impl.ProgramSatellites != satellites ||
    impl.ProgramShadows != this->Shadows || impl.ProgramPrimitives != impl.PrimitiveDefines)
  {
    const csg::GpuStackSizes sizes = csg::StackSizesForHeight(stackHeight);
    std::string fs = vtkCSGTraversalFS;
    vtkShaderProgram::Substitute(fs, "//VTK::CSGStack::Dec",
      "#define CSG_ACTION_STACK " + std::to_string(sizes.Actions) + "\n#define CSG_HIT_STACK " +
        std::to_string(sizes.Hits) + "\n#define CSG_TIME_STACK " + std::to_string(sizes.Times) +
        (satellites ? "\n#define CSG_SATELLITES" : "") +
        (this->Shadows ? "\n#define CSG_SHADOWS" : "") + impl.PrimitiveDefines);
    vtkShaderProgram::Substitute(fs, "//VTK::CSGPrimitives::Dec", vtkCSGPrimitives);
    vtkShaderProgram::Substitute(fs, "//VTK::CSGMeshLeaf::Dec", vtkCSGMeshLeaf);
    impl.Program = cache->ReadyShaderProgram(vtkCSGProxyVS, fs.c_str(), "");
    impl.ProgramHeight = stackHeight;
    impl.ProgramSatellites = satellites;
    impl.ProgramShadows = this->Shadows;
    impl.ProgramPrimitives = impl.PrimitiveDefines;
  }
  if (!impl.Program || !impl.Program->GetCompiled())
  {
    vtkErrorMacro("The CSG traversal shader did not build.");
    impl.Program = nullptr;
    return nullptr;
  }
  cache->ReadyShaderProgram(impl.Program);
  if (impl.ProxyArrayProgram != impl.Program)
  {
    impl.ProxyArray->ShaderProgramChanged(); // unbinds
    impl.ProxyArray->Bind();
    if (!impl.ProxyArray->AddAttributeArray(
          impl.Program, impl.Proxy, "vertexMC", 0, 3 * sizeof(float), VTK_FLOAT, 3, false))
    {
      vtkErrorMacro("Could not bind the CSG proxy geometry.");
      return nullptr;
    }
    impl.ProxyArray->Release();
    impl.ProxyArrayProgram = impl.Program;
  }
  return impl.Program;
}

//------------------------------------------------------------------------------
void vtkOpenGLCSGMapper::Draw(
  vtkRenderer* ren, vtkActor* actor, vtkShaderProgram* program, const DrawMode& mode)
{
  Internals& impl = *this->Impl;
  impl.Nodes.Texture->Activate();
  impl.Bounds.Texture->Activate();
  impl.Primitives.Texture->Activate();
  program->SetUniformi("csgNodes", impl.Nodes.Texture->GetTextureUnit());
  program->SetUniformi("csgBounds", impl.Bounds.Texture->GetTextureUnit());
  program->SetUniformi("csgPrimitives", impl.Primitives.Texture->GetTextureUnit());
  program->SetUniformi("csgRoot", impl.Root);
  program->SetUniformi("csgInstanceCount", impl.InstanceCount);
  program->SetUniformi("csgBVHRoot", impl.BVHRoot);
  program->SetUniformi("csgInstanceFirst", impl.InstanceFirst);

  // Rays: world from normalized device coordinates, computed in double then rounded.
  vtkCamera* camera = ren->GetActiveCamera();
  vtkNew<vtkMatrix4x4> wcdc, dcwc, wcmc;
  wcdc->DeepCopy(camera->GetCompositeProjectionTransformMatrix(ren->GetTiledAspectRatio(), -1, 1));
  vtkMatrix4x4::Invert(wcdc, dcwc);
  vtkMatrix4x4::Invert(actor->GetMatrix(), wcmc);
  float m[16];
  ColumnMajor(wcdc, m);
  program->SetUniformMatrix4x4("csgWCDCMatrix", m);
  ColumnMajor(dcwc, m);
  program->SetUniformMatrix4x4("csgDCWCMatrix", m);
  ColumnMajor(wcmc, m);
  program->SetUniformMatrix4x4("csgWCMCMatrix", m);
  // The box is in model coordinates, the quad already in device coordinates.
  vtkNew<vtkMatrix4x4> mcdc;
  if (impl.Box)
  {
    vtkMatrix4x4::Multiply4x4(wcdc, actor->GetMatrix(), mcdc);
  }
  ColumnMajor(mcdc, m);
  program->SetUniformMatrix4x4("csgMCDCMatrix", m);
  auto* context = static_cast<vtkOpenGLRenderWindow*>(ren->GetRenderWindow());
  vtkOpenGLState* state = context->GetState();
  int viewport[4];
  state->vtkglGetIntegerv(GL_VIEWPORT, viewport);
  program->SetUniform4f("csgViewport",
    std::array<float, 4>{ static_cast<float>(viewport[0]), static_cast<float>(viewport[1]),
      static_cast<float>(viewport[2]), static_cast<float>(viewport[3]) }
      .data());
  // Normals go to world by the inverse transpose of the actor's linear part: wcmc's
  // transpose, which in column-major order is wcmc's rows.
  float normalMatrix[9];
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      normalMatrix[3 * r + c] = static_cast<float>(wcmc->GetElement(r, c));
    }
  }
  program->SetUniformMatrix3x3("csgNormalMatrix", normalMatrix);
  program->SetUniform3f("csgCameraPosition", camera->GetPosition());
  program->SetUniform3f("csgViewDirection", camera->GetDirectionOfProjection());
  program->SetUniformi("csgParallel", camera->GetParallelProjection() ? 1 : 0);
  program->SetUniformi("csgIdMode", mode.Ids ? 1 : 0);
  program->SetUniformf("csgPropIndex", static_cast<float>(mode.PropIndex));
  program->SetUniformi("csgSelectionPass", mode.SelectionPass);
  program->SetUniform3f("csgSelectionColor", mode.SelectionColor);

  if (!mode.Ids && mode.SelectionPass == 0)
  {
    float colors[3 * MaxLights] = {}, directions[3 * MaxLights] = {}, positions[3 * MaxLights] = {};
    int positional[MaxLights] = {};
    int count = 0;
    vtkLightCollection* lights = ren->GetLights();
    vtkCollectionSimpleIterator it;
    lights->InitTraversal(it);
    while (vtkLight* light = lights->GetNextLight(it))
    {
      if (!light->GetSwitch() || count == MaxLights)
      {
        continue;
      }
      double p[3], f[3];
      light->GetTransformedPosition(p);
      light->GetTransformedFocalPoint(f);
      const double d[3] = { f[0] - p[0], f[1] - p[1], f[2] - p[2] };
      const double n = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
      for (int i = 0; i < 3; ++i)
      {
        colors[3 * count + i] =
          static_cast<float>(light->GetDiffuseColor()[i] * light->GetIntensity());
        directions[3 * count + i] = static_cast<float>(n > 0 ? d[i] / n : 0);
        positions[3 * count + i] = static_cast<float>(p[i]);
      }
      positional[count] = light->GetPositional() ? 1 : 0;
      ++count;
    }
    program->SetUniformi("csgNumberOfLights", count);
    program->SetUniform3fv("csgLightColor", MaxLights, colors);
    program->SetUniform3fv("csgLightDirection", MaxLights, directions);
    program->SetUniform3fv("csgLightPosition", MaxLights, positions);
    program->SetUniform1iv("csgLightPositional", MaxLights, positional);

    vtkProperty* property = actor->GetProperty();
    program->SetUniformf("csgAmbient", static_cast<float>(property->GetAmbient()));
    program->SetUniformf("csgDiffuse", static_cast<float>(property->GetDiffuse()));
    program->SetUniformf("csgSpecular", static_cast<float>(property->GetSpecular()));
    program->SetUniformf("csgSpecularPower", static_cast<float>(property->GetSpecularPower()));
    program->SetUniform3f("csgDiffuseColor", property->GetDiffuseColor());
    program->SetUniform3f("csgSpecularColor", property->GetSpecularColor());
  }

  {
    // Back faces only: one fragment per pixel of the box's footprint, the camera inside
    // or not (a mirroring actor matrix turns them into front faces). Depth clamping keeps
    // back faces beyond the far or before the near plane; the shader writes the depth.
    vtkOpenGLState::ScopedglEnableDisable savedCull(state, GL_CULL_FACE);
    int cullMode;
    state->vtkglGetIntegerv(GL_CULL_FACE_MODE, &cullMode);
    const GLboolean depthClamp = glIsEnabled(GL_DEPTH_CLAMP);
    if (impl.Box)
    {
      state->vtkglEnable(GL_CULL_FACE);
      state->vtkglCullFace(actor->GetMatrix()->Determinant() < 0 ? GL_BACK : GL_FRONT);
      glEnable(GL_DEPTH_CLAMP);
    }
    else
    {
      state->vtkglDisable(GL_CULL_FACE);
    }
    impl.ProxyArray->Bind();
    glDrawArrays(GL_TRIANGLES, 0, impl.ProxyVertices);
    impl.ProxyArray->Release();
    state->vtkglCullFace(cullMode);
    if (!depthClamp)
    {
      glDisable(GL_DEPTH_CLAMP);
    }
  }
  impl.Primitives.Texture->Deactivate();
  impl.Bounds.Texture->Deactivate();
  impl.Nodes.Texture->Deactivate();
}

//------------------------------------------------------------------------------
void vtkOpenGLCSGMapper::Render(vtkRenderer* ren, vtkActor* actor)
{
  vtkShaderProgram* program = this->Prepare(ren);
  if (!program)
  {
    return;
  }
  vtkHardwareSelector* selector = ren->GetSelector();
  if (!selector)
  {
    this->Draw(ren, actor, program, DrawMode());
    return;
  }
  // As vtkOpenGLPolyDataMapper: the selector's prop, composite and process colours, the
  // primitive as the cell id, and no points.
  selector->BeginRenderProp();
  DrawMode mode;
  switch (selector->GetCurrentPass())
  {
    case vtkHardwareSelector::COMPOSITE_INDEX_PASS:
      selector->RenderCompositeIndex(1);
      VTK_FALLTHROUGH;
    case vtkHardwareSelector::ACTOR_PASS:
    case vtkHardwareSelector::PROCESS_PASS:
      mode.SelectionPass = 1;
      selector->GetPropColorValue(mode.SelectionColor);
      break;
    case vtkHardwareSelector::CELL_ID_LOW24:
      mode.SelectionPass = 2;
      break;
    case vtkHardwareSelector::CELL_ID_HIGH24:
      mode.SelectionPass = 3;
      break;
    default:
      mode.SelectionPass = 1; // point ids: black, "no point", but still occluding
  }
  selector->UpdateMaximumCellId(this->Impl->PrimitiveCount - 1);
  this->Draw(ren, actor, program, mode);
  selector->EndRenderProp();
}

//------------------------------------------------------------------------------
bool vtkOpenGLCSGMapper::RenderIds(vtkRenderer* ren, vtkActor* actor, int propIndex)
{
  vtkShaderProgram* program = this->Prepare(ren);
  if (!program)
  {
    return false;
  }
  DrawMode mode;
  mode.Ids = true;
  mode.PropIndex = propIndex;
  this->Draw(ren, actor, program, mode);
  return true;
}

//------------------------------------------------------------------------------
void vtkOpenGLCSGMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MaxTreeHeight: " << this->MaxTreeHeight << "\n";
  os << indent << "Shadows: " << (this->Shadows ? "on" : "off") << "\n";
  os << indent << "Objects: " << this->Impl->Objects.size()
     << ", instances: " << this->Impl->Instances.size() << "\n";
}
