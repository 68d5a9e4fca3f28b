// SPDX-License-Identifier: BSD-3-Clause
#include "vtkcsgSceneIO.h"

#include "vtkcsgCommands.h"
#include "vtkcsgMessages.h"

#include "vtkCSGTree.h"
#include "vtkCSGTreeReader.h"
#include "vtkCSGTreeWriter.h"
#include "vtkNew.h"

#include <cmath>
#include <fstream>
#include <sstream>

namespace vtkcsg
{
vtkSmartPointer<vtkCSGTree> ReadScene(const std::string& path, MessageWindow* messages)
{
  if (!vtkCSGTreeReader::CanReadFileName(path))
  {
    throw UsageError("'" + path +
      "': unknown scene extension (use .csg.json, OpenSCAD's .csg, or a .scad for openscad to "
      "evaluate)");
  }
  vtkNew<vtkCSGTreeReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  // The kernel's messages already start with the path.
  messages->ThrowIfError("");
  vtkSmartPointer<vtkCSGTree> tree = reader->GetOutput();
  return tree;
}

void WriteScene(vtkCSGTree* tree, const std::string& path, MessageWindow* messages)
{
  if (path.size() < 5 || path.compare(path.size() - 5, 5, ".json") != 0)
  {
    throw UsageError("'" + path + "': scenes are written as .csg.json");
  }
  vtkNew<vtkCSGTreeWriter> writer;
  writer->SetInputData(tree);
  writer->SetFileName(path.c_str());
  writer->Write();
  messages->ThrowIfError("");
}

void WriteStats(const nlohmann::json& stats, const std::string& path)
{
  std::ofstream file(path);
  file << stats.dump(2) << "\n";
  if (!file.flush())
  {
    throw Error("'" + path + "': cannot write the statistics");
  }
}

std::vector<double> ParseNumbers(
  const std::string& option, const std::string& text, size_t count, char separator)
{
  std::vector<double> values;
  std::istringstream fields(text);
  std::string field;
  bool ok = true;
  while (ok && std::getline(fields, field, separator))
  {
    size_t used = 0;
    double value = 0;
    try
    {
      value = std::stod(field, &used);
    }
    catch (const std::exception&)
    {
      used = 0;
    }
    ok = used > 0 && used == field.size() && std::isfinite(value);
    values.push_back(value);
  }
  if (!ok || values.size() != count || (!text.empty() && text.back() == separator))
  {
    throw UsageError(option + " needs " + std::to_string(count) + " numbers separated by '" +
      std::string(1, separator) + "', not '" + text + "'");
  }
  return values;
}
}
