// SPDX-License-Identifier: BSD-3-Clause
// Structure checks of the mesh and point cloud files whose readers (VTK 9.1's, PCL's) trust
// them: run before the reader.
#ifndef vtkcsgMeshFileCheck_h
#define vtkcsgMeshFileCheck_h

#include <string>

namespace vtkcsg
{
/**
 * What is wrong with the PLY file at `path`, or an empty string when its structure holds:
 * a header vtkPLYReader understands, every element row present (counts against the file's
 * size, lists' lengths included), every value a number, face indices within the vertex
 * count, ascii lines short enough for the reader's line buffer.
 */
std::string CheckPLYFile(const std::string& path);

/**
 * What is wrong with the OBJ file at `path`, or an empty string: every vertex reference of a
 * face, line or point ("v", "v/vt", "v//vn", "v/vt/vn") within the v, vt and vn lines before
 * it (vtkOBJReader follows a texture or normal index it does not have).
 */
std::string CheckOBJFile(const std::string& path);

/**
 * What is wrong with the STL file at `path`, or an empty string: a file vtkSTLReader takes
 * for binary must hold the triangles its header counts.
 */
std::string CheckSTLFile(const std::string& path);

/**
 * What is wrong with the VTP file at `path`, or an empty string: every DataArray's (and every
 * element's inside FieldData, PointData, CellData, Points and the cell arrays, which the
 * reader takes for arrays whatever their name) NumberOfComponents a small count
 * (vtkXMLPolyDataReader loops over what it declares), every count a Piece or DataArray declares no
 * more than the file can hold (the reader allocates by them), and a compressed array's header
 * within the file.
 */
std::string CheckVTPFile(const std::string& path);

/**
 * What is wrong with the PCD file at `path`, or an empty string: the header's lines in the
 * format's order with values that agree (a size, type and count per field, WIDTH x HEIGHT
 * = POINTS, float fields x, y and z), and a body that holds the points it counts: every
 * ascii row with its values as numbers, the binary bytes, or a compressed block within the
 * file that unpacks to exactly the points' bytes.
 */
std::string CheckPCDFile(const std::string& path);

/** Whether PCL's reader would take a line at the start of `bytes`, a PCD's binary body, for
 * one more header line (its header loop goes on after DATA). */
bool ReadsAsPCDHeaderLine(const std::string& bytes);
}

#endif
