// SPDX-License-Identifier: BSD-3-Clause
// `vtkcsg views`: the synthetic visual hull dataset, masks of a mesh seen from N cameras on a
// sphere plus cameras.json.
#include "vtkcsgCommands.h"
#include "vtkcsgMeshIO.h"
#include "vtkcsgMessages.h"
#include "vtkcsgOffscreenMasks.h"

#include "csgPaperCases.h"
#include "csgSyntheticViews.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <cmath>
#include <filesystem>
#include <iostream>

namespace vtkcsg
{
namespace
{
struct ViewsArguments
{
  std::string Input;
  std::string Output;
  int Count = 0;
  int Width = 0, Height = 0;
  double Distance = 3;
  bool Software = false; // the kernel's rasterizer instead of VTK off screen
};

void PrintUsage(std::ostream& os)
{
  os << "usage: vtkcsg views MESH --count N --size WxH -o DIR [--distance D]\n"
        "\n"
        "Writes the silhouettes of a closed mesh seen from N cameras on a sphere around it\n"
        "(view000.png ..., 255 = object) and their calibration DIR/cameras.json, the input of\n"
        "'vtkcsg visualhull'. Cameras follow the Halton sequence, so the first N of a larger\n"
        "set are the same. Prints the --box and --near/--far that suit the dataset.\n"
        "\n"
        "  MESH                   a .ply .stl .obj .vtp or .off file, or a built-in shape:\n"
        "                         sphere (unit), torus (radii 0.7, 0.25 around z),\n"
        "                         knot (trefoil rope, tube radius 0.15)\n"
        "  --count N              number of views\n"
        "  --size WxH             image size in pixels\n"
        "  -o, --output DIR       the dataset folder (created)\n"
        "  --distance D           camera distance in bounding-sphere radii (default 3); the\n"
        "                         bounding sphere fills 90% of the shorter image side\n"
        "  --rasterizer vtk|software  draw the masks with VTK off screen (default; needs a\n"
        "                         display, e.g. xvfb-run) or with the kernel's exact scanline\n"
        "                         rasterizer (no display)\n"
        "  -h, --help             this text\n";
}

// Returns false when help was asked for.
bool ParseArguments(int argc, char* argv[], ViewsArguments& args)
{
  const bool parsed =
    CommandLine("views")
      .AddOption(
        { "-o", "--output" }, [&](const std::string&, const std::string& v) { args.Output = v; })
      .AddOption({ "--count" },
        [&](const std::string& o, const std::string& v) {
          args.Count = static_cast<int>(ParseInteger(o, v, 1));
        })
      .AddOption({ "--size" },
        [&](const std::string&, const std::string& size) {
          ParseImageSize(size, args.Width, args.Height, 8); // silhouettes need a few pixels
        })
      .AddOption({ "--distance" },
        [&](const std::string&, const std::string& text) {
          size_t used = 0;
          try
          {
            args.Distance = std::stod(text, &used);
          }
          catch (const std::exception&)
          {
            used = 0;
          }
          if (used == 0 || used != text.size() || !(args.Distance > 1.05))
          {
            throw UsageError("--distance needs a number above 1.05, not '" + text + "'");
          }
        })
      .AddOption({ "--rasterizer" },
        [&](const std::string&, const std::string& name) {
          if (name != "vtk" && name != "software")
          {
            throw UsageError("--rasterizer is vtk or software, not '" + name + "'");
          }
          args.Software = name == "software";
        })
      .OnWord(CommandLine::One(args.Input, "MESH"))
      .Parse(argc, argv);
  if (!parsed)
  {
    return false;
  }
  if (args.Input.empty() || args.Count == 0 || args.Width == 0 || args.Output.empty())
  {
    throw UsageError(
      "MESH, --count N, --size WxH and -o DIR are required (see vtkcsg views --help)");
  }
  return true;
}

csg::Mesh BuiltInOrRead(const std::string& name, MessageWindow* messages)
{
  const double origin[3] = { 0, 0, 0 }, up[3] = { 0, 0, 1 };
  if (name == "sphere")
  {
    return csg::MakeUVSphere(origin, 1.0, 48, 24);
  }
  if (name == "torus")
  {
    return csg::MakeTorus(origin, up, 0.7, 0.25, 48, 16);
  }
  if (name == "knot")
  {
    return csg::MakeTorusKnot(2, 3, 1.0, 0.4, 0.15, 360, 16);
  }
  if (!IsMeshFileName(name))
  {
    throw UsageError("'" + name +
      "': not a built-in shape (sphere, torus, knot) nor a mesh file "
      "(.ply .stl .obj .vtp .off)");
  }
  vtkSmartPointer<vtkPolyData> polyData = ReadMesh(name, messages);
  csg::Mesh mesh;
  for (vtkIdType i = 0; i < polyData->GetNumberOfPoints(); ++i)
  {
    double p[3];
    polyData->GetPoint(i, p);
    mesh.AddPoint(p[0], p[1], p[2]);
  }
  vtkIdType npts;
  const vtkIdType* pts;
  auto cells = vtk::TakeSmartPointer(polyData->GetPolys()->NewIterator());
  for (cells->GoToFirstCell(); !cells->IsDoneWithTraversal(); cells->GoToNextCell())
  {
    cells->GetCurrentCell(npts, pts);
    mesh.AddFacet(pts, pts + npts);
  }
  if (mesh.GetNumberOfFacets() == 0)
  {
    throw Error("'" + name + "': no polygons");
  }
  return mesh;
}
}

int RunViews(int argc, char* argv[])
{
  ViewsArguments args;
  if (!ParseArguments(argc, argv, args))
  {
    PrintUsage(std::cout);
    return 0;
  }
  MessageWindow* messages = MessageWindow::Install();
  const csg::Mesh mesh = BuiltInOrRead(args.Input, messages);

  csg::Box box;
  for (int64_t i = 0; i < mesh.GetNumberOfPoints(); ++i)
  {
    box.Add(csg::Vec3(&mesh.Points[3 * i]));
  }
  const csg::Vec3 centre = 0.5 * (box.lo + box.hi);
  const double radius = 0.5 * csg::Norm(box.hi - box.lo);
  const double distance = args.Distance * radius;
  // The bounding sphere's outline has angular radius asin(r / d): 45% of the shorter side.
  const double focal = 0.45 * std::min(args.Width, args.Height) *
    std::sqrt(distance * distance - radius * radius) / radius;
  std::vector<csg::Camera> cameras =
    csg::MakeSphereCameras(args.Count, centre, distance, focal, args.Width, args.Height);

  std::error_code failure;
  std::filesystem::create_directories(args.Output, failure);
  if (failure)
  {
    throw Error("'" + args.Output + "': " + failure.message());
  }
  std::string error;
  if (!(args.Software ? csg::WriteSyntheticViews(mesh, cameras, args.Output, &error)
                      : RenderMasksOffscreen(mesh, cameras, args.Output, &error)))
  {
    throw Error(error);
  }
  // Padded by 5% so that the box does not cut the hull where the silhouettes touch it.
  const csg::Vec3 pad = 0.05 * (box.hi - box.lo);
  const csg::Vec3 lo = box.lo - pad, hi = box.hi + pad;
  std::cout << "views              " << args.Count << " of " << args.Width << "x" << args.Height
            << " into " << args.Output << "/\n"
            << "cameras            " << args.Output << "/cameras.json\n"
            << "--box              " << lo.x << "," << lo.y << "," << lo.z << "," << hi.x << ","
            << hi.y << "," << hi.z << "\n"
            << "--near --far       " << distance - 1.05 * radius << " " << distance + 1.05 * radius
            << std::endl;
  return 0;
}
}
