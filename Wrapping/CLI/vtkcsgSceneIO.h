// SPDX-License-Identifier: BSD-3-Clause
// CSG scenes in and out of files (.csg.json, and OpenSCAD's .csg for reading), the
// statistics JSON, and the argument parsing the scene subcommands share.
#ifndef vtkcsgSceneIO_h
#define vtkcsgSceneIO_h

#include "vtkSmartPointer.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

class vtkCSGTree;

namespace vtkcsg
{
class MessageWindow;

/** Reads `path` by extension; throws vtkcsg::Error naming the file and the problem. */
vtkSmartPointer<vtkCSGTree> ReadScene(const std::string& path, MessageWindow* messages);

/** Writes a `.csg.json`; throws a UsageError for another extension, an Error on failure. */
void WriteScene(vtkCSGTree* tree, const std::string& path, MessageWindow* messages);

/** Writes the statistics, indented; throws vtkcsg::Error when the file cannot be written. */
void WriteStats(const nlohmann::json& stats, const std::string& path);

/** `text` as exactly `count` finite numbers separated by `separator`; else a UsageError. */
std::vector<double> ParseNumbers(
  const std::string& option, const std::string& text, size_t count, char separator);
}

#endif
