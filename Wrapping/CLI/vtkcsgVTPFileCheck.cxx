// SPDX-License-Identifier: BSD-3-Clause
// The VTP check of vtkcsgMeshFileCheck.h: the XML parsed by VTK's own parser (expat), its
// DataArray declarations checked before vtkXMLPolyDataReader acts on them.
#include "vtkcsgMeshFileCheck.h"

#include "vtkNew.h"
#include "vtkXMLDataElement.h"
#include "vtkXMLDataParser.h"

#include <cstdint>
#include <cstdlib>
#include <string>

namespace vtkcsg
{
namespace
{
// More than any array vtkcsg reads or writes has (points: 3); vtkXMLReader 9.1 looks up a
// name for every declared component, so a forged count keeps it busy for hours.
constexpr uint64_t MaxComponents = 256;

/** The value of a decimal count attribute, or false when it is not one. */
bool Count(const char* text, uint64_t& value)
{
  value = 0;
  if (!text || !*text)
  {
    return false;
  }
  for (const char* c = text; *c; ++c)
  {
    if (*c < '0' || *c > '9' || value > (UINT64_MAX - 9) / 10)
    {
      return false;
    }
    value = 10 * value + static_cast<uint64_t>(*c - '0');
  }
  return true;
}

std::string CheckElement(vtkXMLDataElement* element)
{
  if (std::string(element->GetName() ? element->GetName() : "") == "DataArray")
  {
    const char* components = element->GetAttribute("NumberOfComponents");
    uint64_t count;
    if (components && (!Count(components, count) || count < 1 || count > MaxComponents))
    {
      const char* name = element->GetAttribute("Name");
      return "DataArray" + (name ? " '" + std::string(name) + "'" : std::string()) +
        " declares NumberOfComponents=\"" + std::string(components).substr(0, 24) +
        (std::string(components).size() > 24 ? "..." : "") + "\" (a count from 1 to " +
        std::to_string(MaxComponents) + " is expected)";
    }
  }
  for (int k = 0; k < element->GetNumberOfNestedElements(); ++k)
  {
    const std::string problem = CheckElement(element->GetNestedElement(k));
    if (!problem.empty())
    {
      return problem;
    }
  }
  return std::string();
}
}

std::string CheckVTPFile(const std::string& path)
{
  vtkNew<vtkXMLDataParser> parser;
  parser->SetFileName(path.c_str());
  // A file that is not well-formed XML is left to the reader, which refuses it itself.
  if (!parser->Parse() || !parser->GetRootElement())
  {
    return std::string();
  }
  return CheckElement(parser->GetRootElement());
}
}
