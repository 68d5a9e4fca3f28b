// SPDX-License-Identifier: BSD-3-Clause
#include "vtkcsgMeshIO.h"

#include "vtkcsgCommands.h"
#include "vtkcsgFileUtilities.h"
#include "vtkcsgMeshFileCheck.h"
#include "vtkcsgMessages.h"

#include "csgMesh.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCleanPolyData.h"
#include "vtkDataCompressor.h"
#include "vtkDoubleArray.h"
#include "vtkNew.h"
#include "vtkOBJReader.h"
#include "vtkOBJWriter.h"
#include "vtkPLYReader.h"
#include "vtkPLYWriter.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSTLReader.h"
#include "vtkSTLWriter.h"
#include "vtkTriangleFilter.h"
#include "vtkXMLPolyDataReader.h"
#include "vtkXMLPolyDataWriter.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>

namespace vtkcsg
{
namespace
{
// OFF (Object File Format, as Geomview and CGAL write it): "OFF", then
// "#points #faces #edges", the points, and one "n i0 ... i(n-1)" line per face.
// VTK 9.1 has no class for it. Comments start with '#'; colours after a face are ignored.
class OFFTokens
{
public:
  explicit OFFTokens(std::istream& in)
    : In(in)
  {
  }

  // The next line with content, comments removed; false at the end of the file.
  bool NextLine(std::istringstream& line)
  {
    std::string text;
    while (std::getline(this->In, text))
    {
      text = text.substr(0, text.find('#'));
      if (text.find_first_not_of(" \t\r") != std::string::npos)
      {
        line.clear();
        line.str(text);
        return true;
      }
    }
    return false;
  }

private:
  std::istream& In;
};

vtkSmartPointer<vtkPolyData> ReadOFF(const std::string& path)
{
  std::ifstream in(path);
  if (!in)
  {
    Fail(path, std::strerror(errno));
  }
  OFFTokens tokens(in);
  std::istringstream line;
  std::string keyword;
  if (!tokens.NextLine(line) || !(line >> keyword) || keyword != "OFF")
  {
    Fail(path, "not an OFF file (the first word must be OFF)");
  }
  long long numberOfPoints = 0, numberOfFaces = 0;
  if (!(line >> numberOfPoints) && !(tokens.NextLine(line) && line >> numberOfPoints))
  {
    Fail(path, "missing the point, face and edge counts");
  }
  if (!(line >> numberOfFaces) || numberOfPoints < 0 || numberOfFaces < 0)
  {
    Fail(path, "bad point and face counts");
  }
  // A point takes at least 6 bytes ("0 0 0\n"), a face at least 4 ("0\n" would be empty):
  // counts the file cannot hold are refused before anything is allocated for them.
  const std::streamoff body = in.tellg();
  in.seekg(0, std::ios::end);
  const long long size = static_cast<long long>(in.tellg() - body);
  in.seekg(body);
  if (numberOfPoints > size / 6 || numberOfFaces > size / 4)
  {
    Fail(path,
      "claims " + std::to_string(numberOfPoints) + " points and " + std::to_string(numberOfFaces) +
        " faces but has " + std::to_string(size) + " bytes left");
  }

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(numberOfPoints);
  for (long long i = 0; i < numberOfPoints; ++i)
  {
    double p[3];
    if (!tokens.NextLine(line) || !(line >> p[0] >> p[1] >> p[2]))
    {
      Fail(path, "point " + std::to_string(i) + " is missing or not three numbers");
    }
    points->SetPoint(i, p);
  }

  vtkNew<vtkCellArray> polys;
  polys->AllocateEstimate(numberOfFaces, 3);
  std::vector<vtkIdType> ids;
  for (long long f = 0; f < numberOfFaces; ++f)
  {
    long long n = 0;
    if (!tokens.NextLine(line) || !(line >> n) || n < 1)
    {
      Fail(path, "face " + std::to_string(f) + " is missing or has no vertex count");
    }
    ids.clear();
    for (vtkIdType id; static_cast<long long>(ids.size()) < n; ids.push_back(id))
    {
      if (!(line >> id) || id < 0 || id >= numberOfPoints)
      {
        Fail(path, "face " + std::to_string(f) + " has a missing or out-of-range point index");
      }
    }
    polys->InsertNextCell(n, ids.data());
  }

  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->SetPoints(points);
  mesh->SetPolys(polys);
  return mesh;
}

void WriteOFF(vtkPolyData* mesh, const std::string& path)
{
  std::ofstream out(path);
  if (!out)
  {
    Fail(path, std::strerror(errno));
  }
  out.precision(std::numeric_limits<double>::max_digits10);
  out << "OFF\n" << mesh->GetNumberOfPoints() << ' ' << mesh->GetNumberOfPolys() << " 0\n";
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    double p[3];
    mesh->GetPoint(i, p);
    out << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
  }
  vtkIdType npts;
  const vtkIdType* pts;
  auto polys = vtk::TakeSmartPointer(mesh->GetPolys()->NewIterator());
  for (polys->GoToFirstCell(); !polys->IsDoneWithTraversal(); polys->GoToNextCell())
  {
    polys->GetCurrentCell(npts, pts);
    out << npts;
    for (vtkIdType k = 0; k < npts; ++k)
    {
      out << ' ' << pts[k];
    }
    out << '\n';
  }
  if (!out.flush())
  {
    Fail(path, "write failed");
  }
}

}

bool IsMeshFileName(const std::string& path)
{
  const std::string extension = Extension(path);
  return extension == "ply" || extension == "stl" || extension == "obj" || extension == "vtp" ||
    extension == "off";
}

vtkSmartPointer<vtkPolyData> ReadMesh(const std::string& path, MessageWindow* messages)
{
  if (!std::ifstream(path))
  {
    Fail(path, std::strerror(errno));
  }
  const std::string extension = Extension(path);
  vtkSmartPointer<vtkPolyData> mesh;
  // VTK 9.1's PLY, binary STL, OBJ and XML readers trust the counts and indices they read.
  const std::string problem = extension == "ply" ? CheckPLYFile(path)
    : extension == "stl"                         ? CheckSTLFile(path)
    : extension == "obj"                         ? CheckOBJFile(path)
    : extension == "vtp"                         ? CheckVTPFile(path)
                                                 : std::string();
  if (!problem.empty())
  {
    Fail(path, problem);
  }
  if (extension == "ply")
  {
    mesh = ReadWith<vtkPLYReader>(path, messages);
  }
  else if (extension == "stl")
  {
    mesh = ReadWith<vtkSTLReader>(path, messages);
  }
  else if (extension == "obj")
  {
    mesh = ReadWith<vtkOBJReader>(path, messages);
    // vtkOBJReader gives every corner that has a normal or texture coordinate a point of its
    // own, so a closed mesh would read as open: corners of one position are welded back
    // (tolerance 0: vtkMergePoints, identical coordinates only).
    if (mesh->GetPointData()->GetNormals() || mesh->GetPointData()->GetTCoords())
    {
      vtkNew<vtkCleanPolyData> weld;
      weld->SetInputData(mesh);
      weld->SetTolerance(0.0);
      weld->ConvertPolysToLinesOff();
      weld->ConvertLinesToPointsOff();
      weld->ConvertStripsToPolysOff();
      weld->Update();
      mesh = weld->GetOutput();
    }
  }
  else if (extension == "vtp")
  {
    mesh = ReadWith<vtkXMLPolyDataReader>(path, messages);
  }
  else if (extension == "off")
  {
    mesh = ReadOFF(path);
  }
  else
  {
    Fail(path, "unknown extension (use .ply .stl .obj .vtp or .off)");
  }
  if (!mesh || mesh->GetNumberOfCells() == 0)
  {
    Fail(path, "no cells read");
  }
  return mesh;
}

void WriteMesh(vtkPolyData* mesh, const std::string& path, MessageWindow* messages)
{
  const std::string extension = Extension(path);
  if (extension == "ply")
  {
    vtkNew<vtkPLYWriter> writer;
    writer->SetFileTypeToBinary();
    WriteWith(mesh, path, messages, writer.Get());
  }
  else if (extension == "stl")
  {
    // STL holds triangles only.
    vtkSmartPointer<vtkPolyData> triangles = mesh;
    if (mesh->GetPolys()->IsHomogeneous() != 3)
    {
      vtkNew<vtkTriangleFilter> triangulate;
      triangulate->SetInputData(mesh);
      triangulate->Update();
      triangles = triangulate->GetOutput();
    }
    vtkNew<vtkSTLWriter> writer;
    writer->SetFileTypeToBinary();
    WriteWith(triangles.Get(), path, messages, writer.Get());
  }
  else if (extension == "obj")
  {
    vtkNew<vtkOBJWriter> writer;
    WriteWith(mesh, path, messages, writer.Get());
  }
  else if (extension == "vtp")
  {
    // zlib at its fastest level: a third of the default level's time for a file 2 % larger
    // (T2's result: 64 against 193 ms, 3.00 against 2.94 MB), read by any VTK reader.
    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetCompressorTypeToZLib();
    writer->GetCompressor()->SetCompressionLevel(1);
    WriteWith(mesh, path, messages, writer.Get());
  }
  else if (extension == "off")
  {
    WriteOFF(mesh, path);
  }
  else
  {
    Fail(path, "unknown extension (use .ply .stl .obj .vtp or .off)");
  }
}

vtkSmartPointer<vtkPolyData> PolyDataFromMesh(const csg::Mesh& mesh)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(mesh.GetNumberOfPoints());
  std::copy(mesh.Points.begin(), mesh.Points.end(),
    vtkDoubleArray::SafeDownCast(points->GetData())->GetPointer(0));

  vtkNew<vtkCellArray> polys;
  polys->AllocateExact(mesh.GetNumberOfFacets(), static_cast<vtkIdType>(mesh.FacetVertices.size()));
  std::vector<vtkIdType> ids;
  for (int64_t f = 0; f < mesh.GetNumberOfFacets(); ++f)
  {
    ids.assign(mesh.FacetVertices.begin() + mesh.FacetOffsets[f],
      mesh.FacetVertices.begin() + mesh.FacetOffsets[f + 1]);
    polys->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
  }

  auto polyData = vtkSmartPointer<vtkPolyData>::New();
  polyData->SetPoints(points);
  polyData->SetPolys(polys);
  return polyData;
}
}
