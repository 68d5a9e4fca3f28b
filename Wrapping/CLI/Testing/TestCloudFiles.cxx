// SPDX-License-Identifier: BSD-3-Clause
// Point clouds through vtkcsg's cloud I/O and vtkCSGPointClassifier against PCL's own
// pcl::CropBox: the same points in the same order with the same colours, for clouds written
// by PCL in ascii, binary and binary_compressed (NaN points among them) and, when the shared
// data is there, a real depth frame; the kept points through .ply, .vtp and .xyz and back;
// clouds of double coordinates and fields of several types and counts written in each DATA
// kind and read back by PCL's reader value for value; forged PCD files refused with one
// message naming them.
#include "vtkcsgCloudIO.h"
#include "vtkcsgCommands.h"
#include "vtkcsgMessages.h"

#include "vtkCSGPointClassifier.h"
#include "vtkCSGTree.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkShortArray.h"
#include "vtkUnsignedCharArray.h"

#include "csgScene.h"
#include "csgTestRandom.h"

#include <pcl/filters/crop_box.h>
#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <limits>
#include <random>

namespace
{
int failures = 0;

void Check(bool condition, const std::string& what)
{
  if (!condition)
  {
    std::cerr << "FAILED: " << what << std::endl;
    ++failures;
  }
}

const Eigen::Vector4f BoxMin(-0.6f, -0.5f, 0.5f, 1.0f), BoxMax(0.7f, 0.8f, 2.5f, 1.0f);

vtkSmartPointer<vtkCSGTree> BoxTree()
{
  csg::Scene scene;
  scene.AddLeaf(scene.AddPrimitive(csg::MakeBox(
    csg::Vec3(BoxMin[0], BoxMin[1], BoxMin[2]), csg::Vec3(BoxMax[0], BoxMax[1], BoxMax[2]))));
  scene.Root = 0;
  scene.Finalize();
  auto tree = vtkSmartPointer<vtkCSGTree>::New();
  tree->SetScene(std::move(scene));
  return tree;
}

/** Crops `path` through vtkcsg into `out` and compares with pcl::CropBox on PCL's reading. */
void CompareWithCropBox(
  const std::string& path, const std::string& out, vtkcsg::MessageWindow* messages)
{
  vtkSmartPointer<vtkPolyData> cloud = vtkcsg::ReadCloud(path, messages);
  vtkNew<vtkCSGPointClassifier> classifier;
  classifier->SetInputData(cloud);
  classifier->SetSolidData(BoxTree());
  classifier->Update();
  vtkPolyData* kept = classifier->GetOutput();
  kept->GetFieldData()->AddArray(cloud->GetFieldData()->GetAbstractArray("PCDData"));
  vtkcsg::WriteCloud(kept, out, messages);

  pcl::PointCloud<pcl::PointXYZRGB>::Ptr source(new pcl::PointCloud<pcl::PointXYZRGB>);
  pcl::PointCloud<pcl::PointXYZRGB> expected, written;
  pcl::io::loadPCDFile(path, *source);
  pcl::io::loadPCDFile(out, written);
  pcl::CropBox<pcl::PointXYZRGB> crop;
  crop.setMin(BoxMin);
  crop.setMax(BoxMax);
  crop.setInputCloud(source);
  crop.filter(expected);
  bool same = expected.size() == written.size() && !expected.empty();
  for (size_t i = 0; same && i < expected.size(); ++i)
  {
    const pcl::PointXYZRGB &a = expected[i], &b = written[i];
    same = a.x == b.x && a.y == b.y && a.z == b.z && a.rgba == b.rgba;
  }
  // The same points through .ply, .vtp and .xyz.
  for (const char* extension : { ".ply", ".vtp", ".xyz" })
  {
    vtkcsg::WriteCloud(kept, out + extension, messages);
    vtkSmartPointer<vtkPolyData> back = vtkcsg::ReadCloud(out + extension, messages);
    bool equal = back->GetNumberOfPoints() == kept->GetNumberOfPoints();
    for (vtkIdType i = 0; equal && i < back->GetNumberOfPoints(); ++i)
    {
      double p[3], q[3];
      back->GetPoint(i, p);
      kept->GetPoint(i, q);
      equal = p[0] == q[0] && p[1] == q[1] && p[2] == q[2];
    }
    Check(equal, out + extension + ": the kept points read back as written");
  }
  std::cout << path << ": " << written.size() << " of " << source->size() << " points kept\n";
  Check(same,
    path + ": " + std::to_string(written.size()) + " points kept, pcl::CropBox keeps " +
      std::to_string(expected.size()) + " (the same points and colours, in order)");
}

/** `count` points of double coordinates with normals (3 floats), a label (one byte) and a
 * pair of shorts, the first point's x the bytes of "FIEL" when `headerLike`. */
vtkSmartPointer<vtkPolyData> ManyFields(int count, bool headerLike, std::mt19937_64& rng)
{
  auto cloud = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkFloatArray> normals;
  normals->SetName("normals");
  normals->SetNumberOfComponents(3);
  vtkNew<vtkUnsignedCharArray> label;
  label->SetName("label");
  vtkNew<vtkShortArray> pair;
  pair->SetName("pair");
  pair->SetNumberOfComponents(2);
  for (int i = 0; i < count; ++i)
  {
    points->InsertNextPoint(
      csgtest::Uniform(rng, -1, 1), csgtest::Uniform(rng, -1, 1), csgtest::Uniform(rng, -1, 1));
    normals->InsertNextTuple3(csgtest::Uniform(rng, -1, 1), csgtest::Uniform(rng, -1, 1), 0.5);
    label->InsertNextValue(static_cast<unsigned char>(rng()));
    pair->InsertNextTuple2(static_cast<int16_t>(rng()), -i);
  }
  if (headerLike)
  {
    double x = 0;
    std::memcpy(&x, "FIELDS x", sizeof x);
    points->SetPoint(0, x, 0, 0);
  }
  cloud->SetPoints(points);
  cloud->GetPointData()->AddArray(normals);
  cloud->GetPointData()->AddArray(label);
  cloud->GetPointData()->AddArray(pair);
  return cloud;
}

/** The bytes of point i's field `name` in a cloud PCL has read. */
const uint8_t* PCLValue(const pcl::PCLPointCloud2& pcd, const std::string& name, size_t i)
{
  for (const pcl::PCLPointField& field : pcd.fields)
  {
    if (field.name == name)
    {
      return pcd.data.data() + i * pcd.point_step + field.offset;
    }
  }
  return nullptr;
}

/** `cloud` written as a .pcd of DATA `kind` (0 ascii, 1 binary, 2 binary_compressed) holds
 * the same values for PCL's reader, in the kind `expectedKind`, and reads back the same. */
void RoundTrip(vtkPolyData* cloud, int kind, int expectedKind, const std::string& path,
  vtkcsg::MessageWindow* messages)
{
  vtkNew<vtkIntArray> data;
  data->SetName("PCDData");
  data->InsertNextValue(kind);
  cloud->GetFieldData()->AddArray(data);
  vtkcsg::WriteCloud(cloud, path, messages);
  pcl::PCLPointCloud2 pcd;
  Eigen::Vector4f origin;
  Eigen::Quaternionf orientation;
  int version = 0, written = -1;
  unsigned int dataIndex = 0;
  pcl::PCDReader reader;
  reader.readHeader(path, pcd, origin, orientation, version, written, dataIndex);
  Check(reader.read(path, pcd) == 0 && written == expectedKind &&
      pcd.width * pcd.height == static_cast<uint32_t>(cloud->GetNumberOfPoints()),
    path + ": PCL reads it, DATA kind " + std::to_string(written));
  bool same = pcd.width * pcd.height == static_cast<uint32_t>(cloud->GetNumberOfPoints());
  vtkPointData* fields = cloud->GetPointData();
  for (vtkIdType i = 0; same && i < cloud->GetNumberOfPoints(); ++i)
  {
    double p[3];
    cloud->GetPoint(i, p);
    for (int axis = 0; axis < 3; ++axis)
    {
      const uint8_t* value = PCLValue(pcd, std::string(1, static_cast<char>('x' + axis)), i);
      same = same && value && std::memcmp(value, &p[axis], sizeof(double)) == 0;
    }
    for (int a = 0; a < fields->GetNumberOfArrays(); ++a)
    {
      vtkDataArray* array = fields->GetArray(a);
      const size_t bytes = static_cast<size_t>(array->GetDataTypeSize()) *
        static_cast<size_t>(array->GetNumberOfComponents());
      const uint8_t* value = PCLValue(pcd, array->GetName(), static_cast<size_t>(i));
      same = same && value &&
        std::memcmp(value, static_cast<uint8_t*>(array->GetVoidPointer(0)) + i * bytes, bytes) == 0;
    }
  }
  Check(same, path + ": PCL reads the coordinates and every field as written");
  vtkSmartPointer<vtkPolyData> back = vtkcsg::ReadCloud(path, messages);
  for (int a = 0; same && a < fields->GetNumberOfArrays(); ++a)
  {
    vtkDataArray* array = fields->GetArray(a);
    vtkDataArray* read = back->GetPointData()->GetArray(array->GetName());
    same = read && read->GetDataType() == array->GetDataType() &&
      read->GetNumberOfComponents() == array->GetNumberOfComponents() &&
      read->GetNumberOfTuples() == array->GetNumberOfTuples() &&
      std::memcmp(read->GetVoidPointer(0), array->GetVoidPointer(0),
        static_cast<size_t>(array->GetDataSize() * array->GetDataTypeSize())) == 0;
  }
  same = same && back->GetPoints()->GetDataType() == VTK_DOUBLE &&
    std::memcmp(back->GetPoints()->GetVoidPointer(0), cloud->GetPoints()->GetVoidPointer(0),
      static_cast<size_t>(cloud->GetNumberOfPoints()) * 3 * sizeof(double)) == 0;
  Check(same, path + ": read back, the same points and fields");
}

/** A file with `text` is refused, the message naming it and containing `why`. */
void Refused(const std::string& name, const std::string& text, const std::string& why,
  vtkcsg::MessageWindow* messages)
{
  std::ofstream(name, std::ios::binary) << text;
  try
  {
    vtkcsg::ReadCloud(name, messages);
    Check(false, name + " was read");
  }
  catch (const vtkcsg::Error& error)
  {
    const std::string message = error.what();
    Check(message.find(name) != std::string::npos && message.find(why) != std::string::npos,
      name + ": " + message + " (expected '" + why + "')");
  }
}
}

int main(int argc, char* argv[])
{
  vtkcsg::MessageWindow* messages = vtkcsg::MessageWindow::Install();
  // A cloud written by PCL in its three DATA kinds, with NaN points.
  pcl::PointCloud<pcl::PointXYZRGB> made;
  std::mt19937_64 rng(3);
  for (int i = 0; i < 5000; ++i)
  {
    pcl::PointXYZRGB p;
    p.x = static_cast<float>(csgtest::Uniform(rng, -1, 1));
    p.y = i % 97 == 0 ? std::numeric_limits<float>::quiet_NaN()
                      : static_cast<float>(csgtest::Uniform(rng, -1, 1));
    p.z = static_cast<float>(csgtest::Uniform(rng, 0, 3));
    p.rgba = static_cast<uint32_t>(rng());
    made.push_back(p);
  }
  made.is_dense = false;
  pcl::io::savePCDFileASCII("made-ascii.pcd", made);
  pcl::io::savePCDFileBinary("made-binary.pcd", made);
  pcl::io::savePCDFileBinaryCompressed("made-compressed.pcd", made);
  for (const char* kind : { "ascii", "binary", "compressed" })
  {
    CompareWithCropBox(
      std::string("made-") + kind + ".pcd", std::string("kept-") + kind + ".pcd", messages);
  }
  // Double coordinates and fields of several types and counts in each DATA kind; a binary
  // body whose first bytes PCL would read as a header line goes binary_compressed.
  for (int kind = 0; kind < 3; ++kind)
  {
    RoundTrip(ManyFields(3000, false, rng), kind, kind, "fields-" + std::to_string(kind) + ".pcd",
      messages);
  }
  RoundTrip(ManyFields(10, true, rng), 1, 2, "fields-header-like.pcd", messages);
  // A real depth frame (rgb, 640 x 480, NaN where no depth), when the shared data is there.
  if (argc > 1 && std::ifstream(argv[1]))
  {
    CompareWithCropBox(argv[1], "kept-frame.pcd", messages);
  }
  else
  {
    std::cout << "no depth frame given or found: only PCL-written clouds checked" << std::endl;
  }

  const std::string header = "VERSION .7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n";
  Refused("forged-points.pcd",
    header + "WIDTH 99999999\nHEIGHT 1\nPOINTS 99999999\nDATA binary\n" + std::string(24, '\0'),
    "binary body holds 24 bytes", messages);
  Refused("forged-size.pcd", header + "WIDTH 2\nHEIGHT 1\nPOINTS 3\nDATA ascii\n", "WIDTH x HEIGHT",
    messages);
  std::string compressed = header + "WIDTH 2\nHEIGHT 1\nPOINTS 2\nDATA binary_compressed\n";
  const uint32_t sizes[2] = { 1000000, 24 };
  compressed.append(reinterpret_cast<const char*>(sizes), sizeof sizes);
  Refused("forged-compressed.pcd", compressed + "abc", "compressed block claims", messages);
  Refused("no-z.pcd",
    "FIELDS x y\nSIZE 4 4\nTYPE F F\nWIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA ascii\n1 2\n",
    "no field 'z'", messages);
  Refused("bad-number.pcd", header + "WIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA ascii\n1 two 3\n",
    "not a number", messages);
  Refused("short-ascii.pcd", header + "WIDTH 2\nHEIGHT 1\nPOINTS 2\nDATA ascii\n1 2 3\n",
    "holds 1 of the 2 points", messages);
  Refused("bad-size.pcd",
    "FIELDS x y z\nSIZE 4 3 4\nTYPE F F F\nWIDTH 1\nHEIGHT 1\nPOINTS 1\n"
    "DATA ascii\n1 2 3\n",
    "SIZE of field 'y'", messages);
  Refused(
    "no-data.pcd", header + "WIDTH 1\nHEIGHT 1\nPOINTS 1\n", "before its DATA line", messages);
  Refused("order.pcd", "SIZE 4 4 4\nFIELDS x y z\n", "where FIELDS belongs", messages);
  Refused("empty.xyz", "", "no points read", messages);
  // A scan for CLI.Surface*: points on a sphere of radius 1.5 about (0.5, 0, 0), with
  // outward normals as PCL writes them (made-scan.pcd) and without (made-scan.xyz).
  pcl::PointCloud<pcl::PointNormal> scan;
  std::ofstream xyz("made-scan.xyz");
  for (int i = 0; i < 20000; ++i)
  {
    const double z = csgtest::Uniform(rng, -1, 1),
                 phi = csgtest::Uniform(rng, 0, 6.283185307179586);
    const double r = std::sqrt(1 - z * z), n[3] = { r * std::cos(phi), r * std::sin(phi), z };
    pcl::PointNormal p;
    p.x = static_cast<float>(0.5 + 1.5 * n[0]);
    p.y = static_cast<float>(1.5 * n[1]);
    p.z = static_cast<float>(1.5 * n[2]);
    p.normal_x = static_cast<float>(n[0]);
    p.normal_y = static_cast<float>(n[1]);
    p.normal_z = static_cast<float>(n[2]);
    scan.push_back(p);
    xyz << p.x << " " << p.y << " " << p.z << "\n";
  }
  pcl::io::savePCDFileBinaryCompressed("made-scan.pcd", scan);
  std::printf("TestCloudFiles: %d failed\n", failures);
  return failures == 0 ? 0 : 1;
}
