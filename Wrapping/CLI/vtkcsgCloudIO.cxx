// SPDX-License-Identifier: BSD-3-Clause
#include "vtkcsgCloudIO.h"

#include "vtkcsgFileUtilities.h"
#include "vtkcsgMeshFileCheck.h"
#include "vtkcsgMessages.h"

#include "vtkDataArray.h"
#include "vtkDataCompressor.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkOutputWindow.h"
#include "vtkPLYReader.h"
#include "vtkPLYWriter.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSimplePointsReader.h"
#include "vtkSimplePointsWriter.h"
#include "vtkXMLPolyDataReader.h"
#include "vtkXMLPolyDataWriter.h"

#include <pcl/PCLPointCloud2.h>
#include <pcl/console/print.h>
#include <pcl/io/pcd_io.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>

namespace vtkcsg
{
namespace
{
using Field = pcl::PCLPointField;

/** The VTK array type of a PCL field type, or 0 where VTK has none. */
int VTKType(uint8_t pclType)
{
  switch (pclType)
  {
    case Field::INT8:
      return VTK_SIGNED_CHAR;
    case Field::UINT8:
      return VTK_UNSIGNED_CHAR;
    case Field::INT16:
      return VTK_SHORT;
    case Field::UINT16:
      return VTK_UNSIGNED_SHORT;
    case Field::INT32:
      return VTK_INT;
    case Field::UINT32:
      return VTK_UNSIGNED_INT;
    case Field::INT64:
      return VTK_TYPE_INT64;
    case Field::UINT64:
      return VTK_TYPE_UINT64;
    case Field::FLOAT32:
      return VTK_FLOAT;
    case Field::FLOAT64:
      return VTK_DOUBLE;
    default:
      return 0;
  }
}

/** The PCL field type of a VTK array type, or 0 where PCD has none (strings, bits). */
uint8_t PCLType(int vtkType)
{
  switch (vtkType)
  {
    case VTK_CHAR:
    case VTK_SIGNED_CHAR:
      return Field::INT8;
    case VTK_UNSIGNED_CHAR:
      return Field::UINT8;
    case VTK_SHORT:
      return Field::INT16;
    case VTK_UNSIGNED_SHORT:
      return Field::UINT16;
    case VTK_INT:
      return Field::INT32;
    case VTK_UNSIGNED_INT:
      return Field::UINT32;
    case VTK_LONG:
    case VTK_LONG_LONG:
    case VTK_ID_TYPE:
      return sizeof(long) == 8 || vtkType != VTK_LONG ? Field::INT64 : Field::INT32;
    case VTK_UNSIGNED_LONG:
    case VTK_UNSIGNED_LONG_LONG:
      return sizeof(unsigned long) == 8 || vtkType != VTK_UNSIGNED_LONG ? Field::UINT64
                                                                        : Field::UINT32;
    case VTK_FLOAT:
      return Field::FLOAT32;
    case VTK_DOUBLE:
      return Field::FLOAT64;
    default:
      return 0;
  }
}

vtkSmartPointer<vtkPolyData> ReadPCD(const std::string& path)
{
  const std::string problem = CheckPCDFile(path);
  if (!problem.empty())
  {
    Fail(path, problem);
  }
  pcl::PCLPointCloud2 pcd;
  Eigen::Vector4f origin;
  Eigen::Quaternionf orientation;
  int version = 0, dataType = 0;
  unsigned int dataIndex = 0;
  pcl::PCDReader reader;
  pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS); // refusals are ours, one line
  if (reader.readHeader(path, pcd, origin, orientation, version, dataType, dataIndex) < 0 ||
    reader.read(path, pcd) < 0)
  {
    Fail(path, "PCL could not read it");
  }
  const size_t count = static_cast<size_t>(pcd.width) * pcd.height;
  const Field* xyz[3] = { nullptr, nullptr, nullptr };
  for (const Field& field : pcd.fields)
  {
    for (int axis = 0; axis < 3; ++axis)
    {
      if (field.name == std::string(1, static_cast<char>('x' + axis)))
      {
        xyz[axis] = &field;
      }
    }
  }
  auto cloud = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataType(xyz[0]->datatype == Field::FLOAT32 ? VTK_FLOAT : VTK_DOUBLE);
  points->SetNumberOfPoints(static_cast<vtkIdType>(count));
  const uint8_t* row = pcd.data.data();
  for (size_t i = 0; i < count; ++i, row += pcd.point_step)
  {
    double p[3];
    for (int axis = 0; axis < 3; ++axis)
    {
      if (xyz[axis]->datatype == Field::FLOAT32)
      {
        float v;
        std::memcpy(&v, row + xyz[axis]->offset, sizeof v);
        p[axis] = v;
      }
      else
      {
        std::memcpy(&p[axis], row + xyz[axis]->offset, sizeof(double));
      }
    }
    points->SetPoint(static_cast<vtkIdType>(i), p);
  }
  cloud->SetPoints(points);
  // Every other field (not PCL's "_" padding) as an array of its type and count.
  for (const Field& field : pcd.fields)
  {
    if (field.name == "x" || field.name == "y" || field.name == "z" || field.name == "_")
    {
      continue;
    }
    vtkSmartPointer<vtkDataArray> array =
      vtk::TakeSmartPointer(vtkDataArray::CreateDataArray(VTKType(field.datatype)));
    array->SetName(field.name.c_str());
    array->SetNumberOfComponents(static_cast<int>(field.count));
    array->SetNumberOfTuples(static_cast<vtkIdType>(count));
    const size_t bytes = static_cast<size_t>(array->GetDataTypeSize()) * field.count;
    auto* to = static_cast<uint8_t*>(array->GetVoidPointer(0));
    row = pcd.data.data() + field.offset;
    for (size_t i = 0; i < count; ++i, row += pcd.point_step, to += bytes)
    {
      std::memcpy(to, row, bytes);
    }
    cloud->GetPointData()->AddArray(array);
  }
  vtkNew<vtkIntArray> kind;
  kind->SetName("PCDData");
  kind->InsertNextValue(dataType);
  cloud->GetFieldData()->AddArray(kind);
  return cloud;
}

// The DATA kind of the .pcd a cloud was read from (PCDData: 0 ascii, 1 binary), else 2
// (binary_compressed), also for a PCDData a .vtp carries without a value (no tuples) or with
// another one.
int WrittenKind(vtkPolyData* cloud)
{
  vtkDataArray* kind = cloud->GetFieldData()->GetArray("PCDData");
  if (kind && kind->GetNumberOfTuples() > 0 && kind->GetNumberOfComponents() > 0)
  {
    const double value = kind->GetComponent(0, 0);
    if (value == 0 || value == 1)
    {
      return static_cast<int>(value);
    }
  }
  return 2;
}

void WritePCD(vtkPolyData* cloud, const std::string& path)
{
  pcl::PCLPointCloud2 pcd;
  const vtkIdType count = cloud->GetNumberOfPoints();
  const bool single = !cloud->GetPoints() || cloud->GetPoints()->GetDataType() == VTK_FLOAT;
  const uint32_t coordinate = single ? 4 : 8;
  for (const char* name : { "x", "y", "z" })
  {
    Field field;
    field.name = name;
    field.offset = pcd.point_step;
    field.datatype = single ? Field::FLOAT32 : Field::FLOAT64;
    field.count = 1;
    pcd.fields.push_back(field);
    pcd.point_step += coordinate;
  }
  std::vector<vtkDataArray*> arrays;
  vtkPointData* data = cloud->GetPointData();
  for (int a = 0; a < data->GetNumberOfArrays(); ++a)
  {
    vtkDataArray* array = data->GetArray(a);
    if (!array || !array->GetName() || PCLType(array->GetDataType()) == 0 ||
      array->GetNumberOfTuples() != count)
    {
      continue;
    }
    Field field;
    field.name = array->GetName();
    for (char& c : field.name)
    {
      c = std::isspace(static_cast<unsigned char>(c)) ? '_' : c; // a header word
    }
    field.offset = pcd.point_step;
    field.datatype = PCLType(array->GetDataType());
    field.count = static_cast<uint32_t>(array->GetNumberOfComponents());
    pcd.fields.push_back(field);
    pcd.point_step += static_cast<uint32_t>(array->GetDataTypeSize()) * field.count;
    arrays.push_back(array);
  }
  pcd.width = static_cast<uint32_t>(count);
  pcd.height = 1;
  pcd.row_step = pcd.point_step * pcd.width;
  pcd.data.resize(static_cast<size_t>(pcd.row_step));
  pcd.is_dense = true;
  uint8_t* row = pcd.data.data();
  for (vtkIdType i = 0; i < count; ++i, row += pcd.point_step)
  {
    double p[3];
    cloud->GetPoint(i, p);
    pcd.is_dense =
      pcd.is_dense && std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]);
    for (int axis = 0; axis < 3; ++axis)
    {
      if (single)
      {
        const float v = static_cast<float>(p[axis]);
        std::memcpy(row + axis * 4, &v, 4);
      }
      else
      {
        std::memcpy(row + axis * 8, &p[axis], 8);
      }
    }
  }
  for (size_t a = 0; a < arrays.size(); ++a)
  {
    const Field& field = pcd.fields[3 + a];
    const size_t bytes = static_cast<size_t>(arrays[a]->GetDataTypeSize()) * field.count;
    const auto* from = static_cast<const uint8_t*>(arrays[a]->GetVoidPointer(0));
    row = pcd.data.data() + field.offset;
    for (vtkIdType i = 0; i < count; ++i, row += pcd.point_step, from += bytes)
    {
      std::memcpy(row, from, bytes);
    }
  }
  int how = WrittenKind(cloud);
  if (how == 1 &&
    ReadsAsPCDHeaderLine(std::string(pcd.data.begin(),
      pcd.data.begin() + static_cast<std::ptrdiff_t>(std::min<size_t>(pcd.data.size(), 4096)))))
  {
    vtkGenericWarningMacro(
      "'" << path << "': the first points' bytes would read as a PCD header line: written "
          << "binary_compressed instead of binary");
    how = 2;
  }
  pcl::PCDWriter writer;
  const int written = how == 0 ? writer.writeASCII(path, pcd)
    : how == 1                 ? writer.writeBinary(path, pcd)
                               : writer.writeBinaryCompressed(path, pcd);
  if (written < 0)
  {
    Fail(path, "PCL could not write it");
  }
}
}

bool IsCloudFileName(const std::string& path)
{
  const std::string extension = Extension(path);
  return extension == "pcd" || extension == "ply" || extension == "vtp" || extension == "xyz";
}

vtkSmartPointer<vtkPolyData> ReadCloud(const std::string& path, MessageWindow* messages)
{
  if (!std::ifstream(path))
  {
    Fail(path, std::strerror(errno));
  }
  const std::string extension = Extension(path);
  vtkSmartPointer<vtkPolyData> cloud;
  if (extension == "pcd")
  {
    cloud = ReadPCD(path);
  }
  else if (extension == "ply" || extension == "vtp")
  {
    const std::string problem = extension == "ply" ? CheckPLYFile(path) : CheckVTPFile(path);
    if (!problem.empty())
    {
      Fail(path, problem);
    }
    cloud = extension == "ply" ? ReadWith<vtkPLYReader>(path, messages)
                               : ReadWith<vtkXMLPolyDataReader>(path, messages);
  }
  else if (extension == "xyz")
  {
    cloud = ReadWith<vtkSimplePointsReader>(path, messages);
  }
  else
  {
    Fail(path, "unknown point cloud extension (use .pcd .ply .vtp or .xyz)");
  }
  if (!cloud || cloud->GetNumberOfPoints() == 0)
  {
    Fail(path, "no points read");
  }
  return cloud;
}

void WriteCloud(vtkPolyData* cloud, const std::string& path, MessageWindow* messages)
{
  const std::string extension = Extension(path);
  if (extension == "pcd")
  {
    WritePCD(cloud, path);
  }
  else if (extension == "ply")
  {
    // vtkPLYReader's colours (RGB) and normals come back; other arrays do not fit PLY's
    // writer.
    vtkNew<vtkPLYWriter> writer;
    writer->SetFileTypeToBinary();
    writer->SetArrayName("RGB");
    WriteWith(cloud, path, messages, writer.Get());
  }
  else if (extension == "vtp")
  {
    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetCompressorTypeToZLib();
    writer->GetCompressor()->SetCompressionLevel(1);
    WriteWith(cloud, path, messages, writer.Get());
  }
  else if (extension == "xyz")
  {
    vtkNew<vtkSimplePointsWriter> writer;
    // Enough digits to read back the same float or double.
    writer->SetDecimalPrecision(
      cloud->GetPoints() && cloud->GetPoints()->GetDataType() == VTK_FLOAT ? 9 : 17);
    WriteWith(cloud, path, messages, writer.Get());
  }
  else
  {
    Fail(path, "unknown point cloud extension (use .pcd .ply .vtp or .xyz)");
  }
}
}
