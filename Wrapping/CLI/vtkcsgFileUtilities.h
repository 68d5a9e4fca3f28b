// SPDX-License-Identifier: BSD-3-Clause
// What the file readers and writers of vtkcsg share: extensions, the refusal naming a file,
// and a VTK reader or writer run with its errors turned into vtkcsg::Error.
#ifndef vtkcsgFileUtilities_h
#define vtkcsgFileUtilities_h

#include "vtkcsgCommands.h"
#include "vtkcsgMessages.h"

#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <cctype>
#include <string>

namespace vtkcsg
{
/** The extension of `path`, lower case, without the dot; empty when it has none. */
inline std::string Extension(const std::string& path)
{
  const size_t dot = path.rfind('.');
  if (dot == std::string::npos || path.find('/', dot) != std::string::npos)
  {
    return std::string();
  }
  std::string extension = path.substr(dot + 1);
  std::transform(extension.begin(), extension.end(), extension.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

/** Throws the refusal of `path`: one line naming the file and what is wrong. */
[[noreturn]] inline void Fail(const std::string& path, const std::string& why)
{
  throw Error("'" + path + "': " + why);
}

/** Runs a VTK reader on `path`; its first error becomes a vtkcsg::Error naming the file. */
template <class Reader>
vtkSmartPointer<vtkPolyData> ReadWith(const std::string& path, MessageWindow* messages)
{
  vtkNew<Reader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  messages->ThrowIfError("'" + path + "'");
  vtkSmartPointer<vtkPolyData> mesh = reader->GetOutput();
  return mesh;
}

/** Runs a VTK writer; its first error, or a failed write, becomes a vtkcsg::Error. */
template <class Writer>
void WriteWith(vtkPolyData* mesh, const std::string& path, MessageWindow* messages, Writer* writer)
{
  writer->SetFileName(path.c_str());
  writer->SetInputData(mesh);
  const int written = writer->Write();
  messages->ThrowIfError("'" + path + "'");
  if (!written)
  {
    Fail(path, "write failed");
  }
}
}

#endif
