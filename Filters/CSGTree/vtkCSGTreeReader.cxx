// SPDX-License-Identifier: BSD-3-Clause
#include "vtkCSGTreeReader.h"

#include "vtkCSGTree.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"

#include "csgSceneJSON.h"
#include "csgSceneOpenSCAD.h"

#include <vtksys/Process.h>
#include <vtksys/SystemTools.hxx>

#include <memory>
#include <sstream>

vtkStandardNewMacro(vtkCSGTreeReader);

namespace
{
bool EndsWith(const std::string& text, const char* suffix)
{
  const std::string s(suffix);
  return text.size() >= s.size() && text.compare(text.size() - s.size(), s.size(), s) == 0;
}
}

//------------------------------------------------------------------------------
vtkCSGTreeReader::vtkCSGTreeReader()
{
  this->SetNumberOfInputPorts(0);
}

//------------------------------------------------------------------------------
vtkCSGTreeReader::~vtkCSGTreeReader() = default;

//------------------------------------------------------------------------------
bool vtkCSGTreeReader::CanReadFileName(const std::string& fileName)
{
  return EndsWith(fileName, ".json") || EndsWith(fileName, ".csg") || EndsWith(fileName, ".scad");
}

//------------------------------------------------------------------------------
bool vtkCSGTreeReader::EvaluateOpenSCAD(std::string& tree, std::string& error)
{
  const std::string program = vtksys::SystemTools::FindProgram(this->OpenSCADExecutable);
  if (program.empty())
  {
    error = "cannot evaluate it: '" + this->OpenSCADExecutable +
      "' not found (install OpenSCAD, e.g. apt-get install openscad)";
    return false;
  }
  const char* command[] = { program.c_str(), "-o", "-", "--export-format", "csg",
    this->FileName.c_str(), nullptr };
  const std::unique_ptr<vtksysProcess, decltype(&vtksysProcess_Delete)> process(
    vtksysProcess_New(), vtksysProcess_Delete);
  vtksysProcess_SetCommand(process.get(), command);
  vtksysProcess_SetTimeout(process.get(), this->OpenSCADTimeout);
  vtksysProcess_Execute(process.get());
  std::string messages;
  for (;;)
  {
    char* data = nullptr;
    int length = 0;
    double poll = 0.1; // seconds between looks at AbortExecute
    const int pipe = vtksysProcess_WaitForData(process.get(), &data, &length, &poll);
    if (pipe == vtksysProcess_Pipe_None)
    {
      break;
    }
    if (pipe == vtksysProcess_Pipe_STDOUT)
    {
      tree.append(data, static_cast<size_t>(length));
    }
    else if (pipe == vtksysProcess_Pipe_STDERR)
    {
      messages.append(data, static_cast<size_t>(length));
    }
    if (this->GetAbortExecute())
    {
      vtksysProcess_Kill(process.get());
    }
  }
  vtksysProcess_WaitForExit(process.get(), nullptr);
  // OpenSCAD's ERROR lines, or all it said when none.
  std::string said;
  std::istringstream lines(messages);
  for (std::string line; std::getline(lines, line);)
  {
    if (line.rfind("ERROR", 0) == 0)
    {
      said += (said.empty() ? "" : "; ") + line;
    }
  }
  if (said.empty())
  {
    said = messages;
  }
  switch (vtksysProcess_GetState(process.get()))
  {
    case vtksysProcess_State_Exited:
      if (vtksysProcess_GetExitValue(process.get()) == 0)
      {
        return true;
      }
      error = program + " failed: " + said;
      return false;
    case vtksysProcess_State_Expired:
      error = program + " took longer than " + std::to_string(this->OpenSCADTimeout) + " s";
      return false;
    case vtksysProcess_State_Killed:
      error = "aborted";
      return false;
    case vtksysProcess_State_Exception:
      error = program + " crashed: " + vtksysProcess_GetExceptionString(process.get());
      return false;
    default:
      error =
        std::string("cannot run ") + program + ": " + vtksysProcess_GetErrorString(process.get());
      return false;
  }
}

//------------------------------------------------------------------------------
// Errors leave the output empty and return 1, as vtkNaryBooleanPolyDataFilter
// does: a 0 would add the executive's own, uninformative error.
int vtkCSGTreeReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkCSGTree* output = vtkCSGTree::GetData(outputVector);
  output->Initialize();
  if (this->FileName.empty())
  {
    vtkErrorMacro("No FileName.");
    return 1;
  }
  csg::Scene scene;
  std::vector<csg::OpenSCADFacets> facets;
  std::string error;
  bool ok;
  if (EndsWith(this->FileName, ".json"))
  {
    ok = csg::ReadSceneJSONFile(this->FileName, scene, &error);
  }
  else if (EndsWith(this->FileName, ".csg"))
  {
    ok = csg::ReadSceneOpenSCADFile(this->FileName, scene, &error, &facets);
  }
  else if (EndsWith(this->FileName, ".scad"))
  {
    std::string tree, problem;
    ok = this->EvaluateOpenSCAD(tree, problem);
    // import() files are relative to the program's folder, as in OpenSCAD.
    const std::string directory = vtksys::SystemTools::GetFilenamePath(this->FileName);
    if (ok && !(ok = csg::ReadSceneOpenSCAD(tree, scene, &problem, &facets, &directory)))
    {
      problem = "its CSG tree as OpenSCAD exports it, " + problem;
    }
    error = this->FileName + ": " + problem;
  }
  else
  {
    vtkErrorMacro(<< this->FileName
                  << ": unknown extension (use .csg.json, OpenSCAD's .csg, or .scad)");
    return 1;
  }
  if (!ok)
  {
    vtkErrorMacro(<< error);
    return 1;
  }
  output->SetScene(std::move(scene));
  if (!facets.empty())
  {
    output->SetOpenSCADFacets(std::move(facets));
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkCSGTreeReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
  os << indent << "OpenSCADExecutable: " << this->OpenSCADExecutable << "\n";
  os << indent << "OpenSCADTimeout: " << this->OpenSCADTimeout << "\n";
}
