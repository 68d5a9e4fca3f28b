// SPDX-License-Identifier: BSD-3-Clause
#include "vtkCSGActor.h"

#include "vtkCSGTree.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLCSGMapper.h"

vtkStandardNewMacro(vtkCSGActor);

//------------------------------------------------------------------------------
vtkCSGActor::vtkCSGActor()
{
  vtkNew<vtkOpenGLCSGMapper> mapper;
  this->SetMapper(mapper);
}

//------------------------------------------------------------------------------
vtkCSGActor::~vtkCSGActor() = default;

//------------------------------------------------------------------------------
vtkOpenGLCSGMapper* vtkCSGActor::GetCSGMapper()
{
  return vtkOpenGLCSGMapper::SafeDownCast(this->GetMapper());
}

//------------------------------------------------------------------------------
void vtkCSGActor::SetTree(vtkCSGTree* tree)
{
  vtkOpenGLCSGMapper* mapper = this->GetCSGMapper();
  if (!mapper)
  {
    vtkErrorMacro("SetTree needs a vtkOpenGLCSGMapper; the actor's mapper was replaced.");
    return;
  }
  mapper->SetInputData(tree);
  this->Modified();
}

//------------------------------------------------------------------------------
vtkCSGTree* vtkCSGActor::GetTree()
{
  vtkOpenGLCSGMapper* mapper = this->GetCSGMapper();
  return mapper ? mapper->GetInputTree() : nullptr;
}

//------------------------------------------------------------------------------
void vtkCSGActor::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "CSG mapper: " << (this->GetCSGMapper() ? "yes" : "no (replaced)") << "\n";
}
