// SPDX-License-Identifier: BSD-3-Clause
// Point clouds in and out of files, chosen by extension: .pcd through PCL (ascii, binary and
// binary_compressed, every field kept as a point data array of its type and count), .ply
// (through VTK: coordinates, normals, colours), .vtp (every array), .xyz (one "x y z" line
// per point).
#ifndef vtkcsgCloudIO_h
#define vtkcsgCloudIO_h

#include "vtkSmartPointer.h"

#include <string>

class vtkPolyData;

namespace vtkcsg
{
class MessageWindow;

/** How a .pcd is written: PCL's DATA kinds. */
enum class PCDData
{
  Ascii,
  Binary,
  BinaryCompressed
};

/** Reads `path` (points and point data, no cells); throws vtkcsg::Error naming the file.
 * A .pcd's DATA kind is kept in the field data array `PCDData` (0, 1, 2), so that a cloud
 * written back as .pcd keeps it. */
vtkSmartPointer<vtkPolyData> ReadCloud(const std::string& path, MessageWindow* messages);

/** Writes the points and point data of `cloud`; a .pcd as its `PCDData` says, else binary
 * compressed. Throws vtkcsg::Error naming the file on failure. */
void WriteCloud(vtkPolyData* cloud, const std::string& path, MessageWindow* messages);

/** Whether `path` ends with an extension ReadCloud and WriteCloud know. */
bool IsCloudFileName(const std::string& path);
}

#endif
