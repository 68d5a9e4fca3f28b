// SPDX-License-Identifier: BSD-3-Clause
#include "vtkCSGTree.h"

#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkObjectFactory.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include "csgScene.h"
#include "csgSceneOpenSCAD.h"

vtkStandardNewMacro(vtkCSGTree);

namespace
{
const std::shared_ptr<const csg::Scene>& EmptyScene()
{
  static const std::shared_ptr<const csg::Scene> empty = std::make_shared<const csg::Scene>();
  return empty;
}

const std::shared_ptr<const std::vector<csg::OpenSCADFacets>>& NoFacets()
{
  static const auto none = std::make_shared<const std::vector<csg::OpenSCADFacets>>();
  return none;
}
}

//------------------------------------------------------------------------------
vtkCSGTree::vtkCSGTree()
  : Scene(EmptyScene())
  , Facets(NoFacets())
{
  vtkMath::UninitializeBounds(this->Bounds);
}

//------------------------------------------------------------------------------
vtkCSGTree::~vtkCSGTree() = default;

//------------------------------------------------------------------------------
void vtkCSGTree::Initialize()
{
  this->Superclass::Initialize();
  this->Scene = EmptyScene();
  this->Facets = NoFacets();
}

//------------------------------------------------------------------------------
void vtkCSGTree::SetScene(csg::Scene&& scene)
{
  this->Scene = std::make_shared<const csg::Scene>(std::move(scene));
  this->Facets = NoFacets();
  this->Modified();
}

//------------------------------------------------------------------------------
const std::vector<csg::OpenSCADFacets>& vtkCSGTree::GetOpenSCADFacets() const
{
  return *this->Facets;
}

//------------------------------------------------------------------------------
void vtkCSGTree::SetOpenSCADFacets(std::vector<csg::OpenSCADFacets> facets)
{
  this->Facets = std::make_shared<const std::vector<csg::OpenSCADFacets>>(std::move(facets));
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkCSGTree::ShallowCopy(vtkDataObject* src)
{
  if (auto* tree = vtkCSGTree::SafeDownCast(src))
  {
    this->Scene = tree->Scene;
    this->Facets = tree->Facets;
  }
  this->Superclass::ShallowCopy(src);
}

//------------------------------------------------------------------------------
void vtkCSGTree::DeepCopy(vtkDataObject* src)
{
  if (auto* tree = vtkCSGTree::SafeDownCast(src))
  {
    this->Scene = std::make_shared<const csg::Scene>(*tree->Scene);
    this->Facets = std::make_shared<const std::vector<csg::OpenSCADFacets>>(*tree->Facets);
  }
  this->Superclass::DeepCopy(src);
}

//------------------------------------------------------------------------------
unsigned long vtkCSGTree::GetActualMemorySize()
{
  const csg::Scene& s = *this->Scene;
  const size_t bytes = s.Primitives.capacity() * sizeof(csg::Primitive) +
    s.Nodes.capacity() * sizeof(csg::Node) + s.Parents.capacity() * sizeof(int32_t) +
    s.Bounds.capacity() * sizeof(csg::Box) + this->Facets->capacity() * sizeof(csg::OpenSCADFacets);
  return this->Superclass::GetActualMemorySize() +
    static_cast<unsigned long>((bytes + 1023) / 1024);
}

//------------------------------------------------------------------------------
void vtkCSGTree::GetBounds(double bounds[6])
{
  const csg::Scene& s = *this->Scene;
  if (s.Root < 0 || static_cast<size_t>(s.Root) >= s.Bounds.size())
  {
    vtkMath::UninitializeBounds(bounds);
    return;
  }
  const csg::Box& box = s.Bounds[s.Root];
  for (int axis = 0; axis < 3; ++axis)
  {
    bounds[2 * axis] = box.lo[axis];
    bounds[2 * axis + 1] = box.hi[axis];
  }
}

//------------------------------------------------------------------------------
double* vtkCSGTree::GetBounds()
{
  this->GetBounds(this->Bounds);
  return this->Bounds;
}

//------------------------------------------------------------------------------
vtkIdType vtkCSGTree::GetNumberOfPrimitives()
{
  return static_cast<vtkIdType>(this->Scene->Primitives.size());
}

//------------------------------------------------------------------------------
vtkIdType vtkCSGTree::GetNumberOfNodes()
{
  return static_cast<vtkIdType>(this->Scene->Nodes.size());
}

//------------------------------------------------------------------------------
int vtkCSGTree::GetHeight()
{
  return this->IsEmpty() ? -1 : this->Scene->Height();
}

//------------------------------------------------------------------------------
bool vtkCSGTree::IsEmpty()
{
  return this->Scene->Root < 0;
}

//------------------------------------------------------------------------------
vtkCSGTree* vtkCSGTree::GetData(vtkInformation* info)
{
  return info ? vtkCSGTree::SafeDownCast(info->Get(DATA_OBJECT())) : nullptr;
}

//------------------------------------------------------------------------------
vtkCSGTree* vtkCSGTree::GetData(vtkInformationVector* v, int i)
{
  return vtkCSGTree::GetData(v->GetInformationObject(i));
}

//------------------------------------------------------------------------------
bool vtkCSGTree::IsLaterPiece(vtkInformation* outInfo)
{
  return outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER()) > 0;
}

//------------------------------------------------------------------------------
void vtkCSGTree::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  double b[6];
  this->GetBounds(b);
  os << indent << "NumberOfPrimitives: " << this->GetNumberOfPrimitives() << "\n";
  os << indent << "NumberOfNodes: " << this->GetNumberOfNodes() << "\n";
  os << indent << "Root: " << this->Scene->Root << "\n";
  os << indent << "Height: " << this->GetHeight() << "\n";
  os << indent << "Bounds: (" << b[0] << ", " << b[1] << ") (" << b[2] << ", " << b[3] << ") ("
     << b[4] << ", " << b[5] << ")\n";
}
