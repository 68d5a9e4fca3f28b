// SPDX-License-Identifier: BSD-3-Clause
#include "vtkCSGReferenceRenderer.h"

#include "vtkCSGTree.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"

#include "csgTraversal.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

vtkStandardNewMacro(vtkCSGReferenceRenderer);

namespace
{
using csg::Vec3;

/** A pinhole camera in VTK's conventions, ready to make the ray of a pixel. */
struct PixelCamera
{
  Vec3 Position, Forward, Right, Up; // Right and Up scaled to the image plane at distance 1
  int Width = 1, Height = 1;

  csg::Ray RayThrough(int i, int j) const
  {
    const double u = 2.0 * (i + 0.5) / this->Width - 1.0;
    const double v = 2.0 * (j + 0.5) / this->Height - 1.0;
    // Unit direction, so that the traversal's t is the distance from the camera.
    return { this->Position, csg::Normalized(this->Forward + u * this->Right + v * this->Up) };
  }
};

/** Headlight shading: ambient + Lambert diffuse in the primitive colour, white highlight. */
void Shade(
  const csg::Primitive& primitive, const Vec3& normal, const Vec3& direction, unsigned char rgb[3])
{
  const double c = std::fabs(csg::Dot(normal, direction));
  const double diffuse = 0.2 + 0.7 * c;
  const double specular = 0.3 * std::pow(c, 40.0); // half vector = view direction
  for (int k = 0; k < 3; ++k)
  {
    const double value = primitive.Color[k] * diffuse + specular;
    rgb[k] = static_cast<unsigned char>(std::lround(255.0 * std::min(1.0, std::max(0.0, value))));
  }
}

/** Traces the rays of pixels [begin, end) into the output buffers; one stack set per thread. */
class TracePixels
{
public:
  TracePixels(const csg::Scene& scene, const PixelCamera& camera, const unsigned char background[3],
    int* primitiveIds, int* faceIds, float* depth, float* normals, unsigned char* rgb, int* steps)
    : Scene(scene)
    , Camera(camera)
    , Background(background)
    , PrimitiveIds(primitiveIds)
    , FaceIds(faceIds)
    , Depth(depth)
    , Normals(normals)
    , RGB(rgb)
    , Steps(steps)
  {
  }

  void operator()(vtkIdType begin, vtkIdType end)
  {
    csg::TraversalStacks& stacks = this->Stacks.Local();
    for (vtkIdType p = begin; p < end; ++p)
    {
      const int i = static_cast<int>(p % this->Camera.Width);
      const int j = static_cast<int>(p / this->Camera.Width);
      const csg::Ray ray = this->Camera.RayThrough(i, j);
      const csg::TraversalResult result = csg::Traverse(this->Scene, ray, 0.0, stacks);
      const csg::Hit& hit = result.Nearest;
      this->Steps[p] = result.Steps;
      if (hit.Primitive >= 0 && std::isfinite(hit.T))
      {
        this->PrimitiveIds[p] = hit.Primitive;
        this->FaceIds[p] = hit.Face;
        this->Depth[p] = static_cast<float>(hit.T);
        for (int k = 0; k < 3; ++k)
        {
          this->Normals[3 * p + k] = static_cast<float>(hit.Normal[k]);
        }
        Shade(this->Scene.Primitives[hit.Primitive], hit.Normal, ray.Direction, this->RGB + 3 * p);
      }
      else
      {
        this->PrimitiveIds[p] = -1;
        this->FaceIds[p] = -1;
        this->Depth[p] = std::numeric_limits<float>::infinity();
        std::fill(this->Normals + 3 * p, this->Normals + 3 * p + 3, 0.0f);
        std::copy(this->Background, this->Background + 3, this->RGB + 3 * p);
      }
    }
  }

private:
  const csg::Scene& Scene;
  const PixelCamera& Camera;
  const unsigned char* Background;
  int* PrimitiveIds;
  int* FaceIds;
  float* Depth;
  float* Normals;
  unsigned char* RGB;
  int* Steps;
  vtkSMPThreadLocal<csg::TraversalStacks> Stacks;
};

template <typename ArrayType>
ArrayType* AddPointArray(vtkImageData* image, const char* name, int components)
{
  vtkNew<ArrayType> array;
  array->SetName(name);
  array->SetNumberOfComponents(components);
  array->SetNumberOfTuples(image->GetNumberOfPoints());
  image->GetPointData()->AddArray(array);
  return array;
}

void AddFieldTuple(vtkImageData* image, const char* name, const double* values, int components)
{
  vtkNew<vtkDoubleArray> array;
  array->SetName(name);
  array->SetNumberOfComponents(components);
  array->InsertNextTuple(values);
  image->GetFieldData()->AddArray(array);
}
}

//------------------------------------------------------------------------------
vtkCSGReferenceRenderer::vtkCSGReferenceRenderer()
  : Width(300)
  , Height(300)
  , Position{ 0, 0, 1 }
  , FocalPoint{ 0, 0, 0 }
  , ViewUp{ 0, 1, 0 }
  , ViewAngle(30)
  , ResetCamera(true)
  , Background{ 0, 0, 0 }
{
}

//------------------------------------------------------------------------------
vtkCSGReferenceRenderer::~vtkCSGReferenceRenderer() = default;

//------------------------------------------------------------------------------
int vtkCSGReferenceRenderer::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkCSGTree");
  return 1;
}

//------------------------------------------------------------------------------
int vtkCSGReferenceRenderer::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  const int extent[6] = { 0, this->Width - 1, 0, this->Height - 1, 0, 0 };
  const double origin[3] = { 0, 0, 0 };
  const double spacing[3] = { 1, 1, 1 };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  outInfo->Set(vtkDataObject::ORIGIN(), origin, 3);
  outInfo->Set(vtkDataObject::SPACING(), spacing, 3);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, VTK_UNSIGNED_CHAR, 3);
  return 1;
}

//------------------------------------------------------------------------------
// Errors leave the output empty and return 1: a 0 would only add the executive's report.
int vtkCSGReferenceRenderer::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkCSGTree* input = vtkCSGTree::GetData(inputVector[0]);
  vtkImageData* output = vtkImageData::GetData(outputVector);
  output->Initialize();
  if (!input || input->IsEmpty())
  {
    if (!vtkCSGTree::IsLaterPiece(outputVector->GetInformationObject(0)))
    {
      vtkErrorMacro("The input tree is empty.");
    }
    return 1;
  }
  const csg::Scene& scene = input->GetScene();

  // The camera: vtkRenderer::ResetCamera, then vtkCamera's view frame.
  Vec3 position(this->Position), focalPoint(this->FocalPoint), viewUp(this->ViewUp);
  if (!(csg::Norm(position - focalPoint) > 0))
  {
    vtkErrorMacro("Position and FocalPoint coincide.");
    return 1;
  }
  const Vec3 viewPlaneNormal = csg::Normalized(position - focalPoint);
  if (std::fabs(csg::Dot(csg::Normalized(viewUp), viewPlaneNormal)) > 0.999)
  {
    vtkWarningMacro("Resetting view-up since view plane normal is parallel");
    viewUp = Vec3(-viewUp.z, viewUp.x, viewUp.y);
  }
  const double aspect = static_cast<double>(this->Width) / this->Height;
  const double angle = vtkMath::RadiansFromDegrees(this->ViewAngle);
  csg::Box box;
  if (this->ResetCamera && csg::FramingBounds(scene, box))
  {
    const double diagonal = csg::Norm(box.hi - box.lo);
    const double radius = diagonal > 0 ? 0.5 * diagonal : 0.5;
    // A portrait image is limited by its horizontal angle.
    const double framed = aspect >= 1.0 ? angle : 2.0 * std::atan(std::tan(0.5 * angle) * aspect);
    focalPoint = box.Center();
    position = focalPoint + (radius / std::sin(0.5 * framed)) * viewPlaneNormal;
  }
  PixelCamera camera;
  camera.Width = this->Width;
  camera.Height = this->Height;
  camera.Position = position;
  camera.Forward = -1.0 * viewPlaneNormal;
  const Vec3 sideways = csg::Normalized(csg::Cross(viewUp, viewPlaneNormal));
  const Vec3 orthoViewUp = csg::Cross(viewPlaneNormal, sideways);
  const double tanHalf = std::tan(0.5 * angle);
  camera.Right = (tanHalf * aspect) * sideways;
  camera.Up = tanHalf * orthoViewUp;

  output->SetExtent(0, this->Width - 1, 0, this->Height - 1, 0, 0);
  output->SetOrigin(0, 0, 0);
  output->SetSpacing(1, 1, 1);
  auto* primitiveIds = AddPointArray<vtkIntArray>(output, "PrimitiveId", 1);
  auto* faceIds = AddPointArray<vtkIntArray>(output, "FaceId", 1);
  auto* depth = AddPointArray<vtkFloatArray>(output, "Depth", 1);
  auto* normals = AddPointArray<vtkFloatArray>(output, "Normal", 3);
  auto* rgb = AddPointArray<vtkUnsignedCharArray>(output, "RGB", 3);
  auto* steps = AddPointArray<vtkIntArray>(output, "Steps", 1);
  output->GetPointData()->SetActiveScalars("RGB");

  unsigned char background[3];
  for (int k = 0; k < 3; ++k)
  {
    background[k] = static_cast<unsigned char>(
      std::lround(255.0 * std::min(1.0, std::max(0.0, this->Background[k]))));
  }
  TracePixels trace(scene, camera, background, primitiveIds->GetPointer(0), faceIds->GetPointer(0),
    depth->GetPointer(0), normals->GetPointer(0), rgb->GetPointer(0), steps->GetPointer(0));
  const vtkIdType pixels = output->GetNumberOfPoints();
  const auto start = std::chrono::steady_clock::now();
  vtkSMPTools::For(0, pixels, trace);
  const double milliseconds =
    std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();

  double totalSteps = 0;
  for (vtkIdType p = 0; p < pixels; ++p)
  {
    totalSteps += steps->GetValue(p);
  }
  const double meanSteps = totalSteps / pixels;
  AddFieldTuple(output, "MeanStepsPerPixel", &meanSteps, 1);
  AddFieldTuple(output, "Milliseconds", &milliseconds, 1);
  const double cameraPosition[3] = { position.x, position.y, position.z };
  const double cameraFocalPoint[3] = { focalPoint.x, focalPoint.y, focalPoint.z };
  const double cameraViewUp[3] = { orthoViewUp.x, orthoViewUp.y, orthoViewUp.z };
  AddFieldTuple(output, "CameraPosition", cameraPosition, 3);
  AddFieldTuple(output, "CameraFocalPoint", cameraFocalPoint, 3);
  AddFieldTuple(output, "CameraViewUp", cameraViewUp, 3);
  AddFieldTuple(output, "CameraViewAngle", &this->ViewAngle, 1);
  return 1;
}

//------------------------------------------------------------------------------
void vtkCSGReferenceRenderer::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Width: " << this->Width << "\n";
  os << indent << "Height: " << this->Height << "\n";
  os << indent << "Position: (" << this->Position[0] << ", " << this->Position[1] << ", "
     << this->Position[2] << ")\n";
  os << indent << "FocalPoint: (" << this->FocalPoint[0] << ", " << this->FocalPoint[1] << ", "
     << this->FocalPoint[2] << ")\n";
  os << indent << "ViewUp: (" << this->ViewUp[0] << ", " << this->ViewUp[1] << ", "
     << this->ViewUp[2] << ")\n";
  os << indent << "ViewAngle: " << this->ViewAngle << "\n";
  os << indent << "ResetCamera: " << this->ResetCamera << "\n";
  os << indent << "Background: (" << this->Background[0] << ", " << this->Background[1] << ", "
     << this->Background[2] << ")\n";
}
