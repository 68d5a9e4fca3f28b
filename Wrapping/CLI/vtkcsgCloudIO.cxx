// SPDX-License-Identifier: BSD-3-Clause
#include "vtkcsgCloudIO.h"

#include "vtkcsgFileUtilities.h"
#include "vtkcsgMeshFileCheck.h"
#include "vtkcsgMessages.h"

#include "vtkDataArray.h"
#include "vtkDataCompressor.h"
#include "vtkDoubleArray.h"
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
#include <pcl/io/lzf.h>
#include <pcl/io/pcd_io.h>

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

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

/** Where one field's values lie: the first point's bytes and the step to the next point's. A
 * PCLPointCloud2 interleaves its fields point by point; a binary_compressed body packs each
 * field's values together (x x x ... y y y ...), which PCL's reader and writer convert through
 * an interleaved copy, byte by byte on writing: the spans let both layouts go straight to and
 * from VTK's arrays. */
struct FieldSpan
{
  uint8_t* First;
  size_t Stride;
};

size_t FieldBytes(const Field& field)
{
  return pcl::getFieldSize(field.datatype) * field.count;
}

std::vector<FieldSpan> InterleavedSpans(pcl::PCLPointCloud2& pcd)
{
  std::vector<FieldSpan> spans;
  for (const Field& field : pcd.fields)
  {
    // No points, no bytes: an empty cloud's spans point nowhere.
    spans.push_back(
      { pcd.data.empty() ? nullptr : pcd.data.data() + field.offset, pcd.point_step });
  }
  return spans;
}

std::vector<FieldSpan> PackedSpans(const std::vector<Field>& fields, size_t count, uint8_t* body)
{
  std::vector<FieldSpan> spans;
  for (const Field& field : fields)
  {
    spans.push_back({ body, FieldBytes(field) });
    body += FieldBytes(field) * count;
  }
  return spans;
}

/** Copies `count` values of `bytes` each between a contiguous array and a span. */
void CopyToSpan(const uint8_t* from, size_t bytes, const FieldSpan& to, size_t count)
{
  if (count == 0)
  {
    return;
  }
  if (to.Stride == bytes)
  {
    std::memcpy(to.First, from, bytes * count);
    return;
  }
  for (size_t i = 0; i < count; ++i)
  {
    std::memcpy(to.First + i * to.Stride, from + i * bytes, bytes);
  }
}

void CopyFromSpan(const FieldSpan& from, size_t bytes, uint8_t* to, size_t count)
{
  if (count == 0)
  {
    return;
  }
  if (from.Stride == bytes)
  {
    std::memcpy(to, from.First, bytes * count);
    return;
  }
  for (size_t i = 0; i < count; ++i)
  {
    std::memcpy(to + i * bytes, from.First + i * from.Stride, bytes);
  }
}

/** One coordinate of every point, between a span of floats or doubles and xyz triples. */
template <typename Point>
void CopyAxisFromSpan(const FieldSpan& from, bool single, Point* xyz, int axis, size_t count)
{
  for (size_t i = 0; i < count; ++i)
  {
    const uint8_t* value = from.First + i * from.Stride;
    if (single)
    {
      float v;
      std::memcpy(&v, value, sizeof v);
      xyz[3 * i + axis] = static_cast<Point>(v);
    }
    else
    {
      double v;
      std::memcpy(&v, value, sizeof v);
      xyz[3 * i + axis] = static_cast<Point>(v);
    }
  }
}

template <typename Point>
void CopyAxisToSpan(const Point* xyz, int axis, const FieldSpan& to, size_t count)
{
  for (size_t i = 0; i < count; ++i)
  {
    const Point v = xyz[3 * i + axis];
    std::memcpy(to.First + i * to.Stride, &v, sizeof v);
  }
}

/** The cloud of `count` points whose fields lie in `spans`: x, y and z as its points (float
 * when x is), every other field (not PCL's "_" padding) as an array of its type and count. */
vtkSmartPointer<vtkPolyData> CloudFromFields(
  const std::vector<Field>& fields, const std::vector<FieldSpan>& spans, size_t count)
{
  auto cloud = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  size_t xyz[3] = { 0, 0, 0 };
  for (size_t f = 0; f < fields.size(); ++f)
  {
    for (int axis = 0; axis < 3; ++axis)
    {
      xyz[axis] = fields[f].name == std::string(1, static_cast<char>('x' + axis)) ? f : xyz[axis];
    }
  }
  const bool singlePoints = fields[xyz[0]].datatype == Field::FLOAT32;
  points->SetDataType(singlePoints ? VTK_FLOAT : VTK_DOUBLE);
  points->SetNumberOfPoints(static_cast<vtkIdType>(count));
  for (int axis = 0; axis < 3; ++axis)
  {
    const bool single = fields[xyz[axis]].datatype == Field::FLOAT32;
    void* to = points->GetVoidPointer(0);
    if (singlePoints)
    {
      CopyAxisFromSpan(spans[xyz[axis]], single, static_cast<float*>(to), axis, count);
    }
    else
    {
      CopyAxisFromSpan(spans[xyz[axis]], single, static_cast<double*>(to), axis, count);
    }
  }
  cloud->SetPoints(points);
  for (size_t f = 0; f < fields.size(); ++f)
  {
    const Field& field = fields[f];
    if (field.name == "x" || field.name == "y" || field.name == "z" || field.name == "_")
    {
      continue;
    }
    vtkSmartPointer<vtkDataArray> array =
      vtk::TakeSmartPointer(vtkDataArray::CreateDataArray(VTKType(field.datatype)));
    array->SetName(field.name.c_str());
    array->SetNumberOfComponents(static_cast<int>(field.count));
    array->SetNumberOfTuples(static_cast<vtkIdType>(count));
    CopyFromSpan(
      spans[f], FieldBytes(field), static_cast<uint8_t*>(array->GetVoidPointer(0)), count);
    cloud->GetPointData()->AddArray(array);
  }
  return cloud;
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
  if (reader.readHeader(path, pcd, origin, orientation, version, dataType, dataIndex) < 0)
  {
    Fail(path, "PCL could not read its header");
  }
  const size_t count = static_cast<size_t>(pcd.width) * pcd.height;
  vtkSmartPointer<vtkPolyData> cloud;
  if (dataType == 2)
  {
    // CheckPCDFile has matched the block's sizes with the file and the fields.
    uint32_t sizes[2]; // compressed, uncompressed
    std::ifstream in(path, std::ios::binary);
    in.seekg(dataIndex);
    in.read(reinterpret_cast<char*>(sizes), sizeof sizes);
    std::vector<uint8_t> compressed(sizes[0]), body(sizes[1]);
    if (!in.read(reinterpret_cast<char*>(compressed.data()), sizes[0]) ||
      pcl::lzfDecompress(compressed.data(), sizes[0], body.data(), sizes[1]) != sizes[1])
    {
      Fail(path, "its compressed block does not unpack to its points");
    }
    cloud = CloudFromFields(pcd.fields, PackedSpans(pcd.fields, count, body.data()), count);
  }
  else
  {
    if (reader.read(path, pcd) < 0)
    {
      Fail(path, "PCL could not read it");
    }
    cloud = CloudFromFields(pcd.fields, InterleavedSpans(pcd), count);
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

/** A binary_compressed .pcd: PCL's header, then the fields packed, compressed with PCL's LZF. */
void WriteCompressedPCD(
  pcl::PCLPointCloud2& pcd, const std::vector<uint8_t>& body, const std::string& path)
{
  std::ostringstream header;
  pcl::PCDWriter writer;
  if (writer.generateHeaderBinaryCompressed(
        header, pcd, Eigen::Vector4f::Zero(), Eigen::Quaternionf::Identity()) != 0)
  {
    Fail(path, "PCL could not write its header");
  }
  header << "DATA binary_compressed\n";
  // LZF grows incompressible data by at most 1 byte in 32, plus a few bytes.
  std::vector<uint8_t> block(8 + body.size() + body.size() / 32 + 16);
  const uint32_t sizes[2] = { body.empty()
      ? 0
      : pcl::lzfCompress(body.data(), static_cast<unsigned int>(body.size()), block.data() + 8,
          static_cast<unsigned int>(block.size() - 8)),
    static_cast<uint32_t>(body.size()) };
  if (!body.empty() && sizes[0] == 0)
  {
    Fail(path, "PCL could not compress its points");
  }
  std::memcpy(block.data(), sizes, sizeof sizes);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << header.str();
  out.write(reinterpret_cast<const char*>(block.data()), 8 + sizes[0]);
  if (!out.flush())
  {
    Fail(path, std::strerror(errno));
  }
}

void WritePCD(vtkPolyData* cloud, const std::string& path)
{
  pcl::PCLPointCloud2 pcd;
  const size_t count = static_cast<size_t>(cloud->GetNumberOfPoints());
  // Float or double coordinates as they are, any other type as doubles.
  vtkSmartPointer<vtkDataArray> coordinates =
    cloud->GetPoints() ? cloud->GetPoints()->GetData() : nullptr;
  const bool single = !coordinates || coordinates->GetDataType() == VTK_FLOAT;
  if (coordinates && !single && coordinates->GetDataType() != VTK_DOUBLE)
  {
    vtkNew<vtkDoubleArray> asDoubles;
    asDoubles->DeepCopy(coordinates);
    coordinates = asDoubles;
  }
  for (const char* name : { "x", "y", "z" })
  {
    Field field;
    field.name = name;
    field.offset = pcd.point_step;
    field.datatype = single ? Field::FLOAT32 : Field::FLOAT64;
    field.count = 1;
    pcd.fields.push_back(field);
    pcd.point_step += single ? 4 : 8;
  }
  std::vector<vtkDataArray*> arrays;
  vtkPointData* data = cloud->GetPointData();
  for (int a = 0; a < data->GetNumberOfArrays(); ++a)
  {
    vtkDataArray* array = data->GetArray(a);
    if (!array || !array->GetName() || PCLType(array->GetDataType()) == 0 ||
      array->GetNumberOfTuples() != static_cast<vtkIdType>(count))
    {
      continue;
    }
    Field field;
    field.name = array->GetName();
    for (char& c : field.name)
    {
      c = std::isgraph(static_cast<unsigned char>(c)) ? c : '_'; // a header word
    }
    if (field.name.empty() || field.name == "_" || field.name == "x" || field.name == "y" ||
      field.name == "z")
    {
      // No header word, PCL's padding or the coordinates' own: PCL would misread the fields.
      vtkGenericWarningMacro("'" << path << "': the point array '" << field.name
                                 << "' has no name a PCD field can take: left out");
      continue;
    }
    field.offset = pcd.point_step;
    field.datatype = PCLType(array->GetDataType());
    field.count = static_cast<uint32_t>(array->GetNumberOfComponents());
    pcd.fields.push_back(field);
    pcd.point_step += static_cast<uint32_t>(FieldBytes(field));
    arrays.push_back(array);
  }
  pcd.width = static_cast<uint32_t>(count);
  pcd.height = 1;
  pcd.row_step = pcd.point_step * pcd.width;
  int how = WrittenKind(cloud);
  std::vector<uint8_t> packed;
  std::vector<FieldSpan> spans;
  if (how == 2)
  {
    packed.resize(static_cast<size_t>(pcd.row_step));
    spans = PackedSpans(pcd.fields, count, packed.data());
  }
  else
  {
    pcd.data.resize(static_cast<size_t>(pcd.row_step));
    spans = InterleavedSpans(pcd);
  }
  for (int axis = 0; coordinates && axis < 3; ++axis)
  {
    if (single)
    {
      CopyAxisToSpan(static_cast<float*>(coordinates->GetVoidPointer(0)), axis, spans[axis], count);
    }
    else
    {
      CopyAxisToSpan(
        static_cast<double*>(coordinates->GetVoidPointer(0)), axis, spans[axis], count);
    }
  }
  for (size_t a = 0; a < arrays.size(); ++a)
  {
    CopyToSpan(static_cast<const uint8_t*>(arrays[a]->GetVoidPointer(0)),
      FieldBytes(pcd.fields[3 + a]), spans[3 + a], count);
  }
  if (how == 2)
  {
    WriteCompressedPCD(pcd, packed, path);
    return;
  }
  if (how == 1 &&
    ReadsAsPCDHeaderLine(std::string(pcd.data.begin(),
      pcd.data.begin() + static_cast<std::ptrdiff_t>(std::min<size_t>(pcd.data.size(), 4096)))))
  {
    vtkGenericWarningMacro(
      "'" << path << "': the first points' bytes would read as a PCD header line: written "
          << "binary_compressed instead of binary");
    std::vector<uint8_t> repacked(pcd.data.size());
    const std::vector<FieldSpan> from = InterleavedSpans(pcd);
    const std::vector<FieldSpan> to = PackedSpans(pcd.fields, count, repacked.data());
    for (size_t f = 0; f < pcd.fields.size(); ++f)
    {
      CopyFromSpan(from[f], FieldBytes(pcd.fields[f]), to[f].First, count);
    }
    WriteCompressedPCD(pcd, repacked, path);
    return;
  }
  // Enough digits to read back the same float or double (PCL's default is 8).
  bool doubles = false;
  for (const Field& field : pcd.fields)
  {
    doubles = doubles || field.datatype == Field::FLOAT64;
  }
  pcl::PCDWriter writer;
  if ((how == 0 ? writer.writeASCII(path, pcd, Eigen::Vector4f::Zero(),
                    Eigen::Quaternionf::Identity(), doubles ? 17 : 9)
                : writer.writeBinary(path, pcd)) < 0)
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
