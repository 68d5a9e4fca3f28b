// SPDX-License-Identifier: BSD-3-Clause
// The QuickCSG paper's benchmark cases (§8.1, §8.2) timed against CGAL's corefinement and
// manifold3d in the same run. A program, not a test:
//
//   csgBenchmark [--seed S] [--volumetric] [--no-cgal] [--cgal-budget SECONDS]
//                [--no-manifold] [CASE...]
//
// vtkcsg's kernel is the exact one unless --volumetric asks for the level sets (OpenVDB, the
// automatic voxel): run it beside a plain run for the volumetric path's time, memory and
// volume against the exact one on the same inputs. The seed is the paper cases' generator's.
//
// CGAL evaluates n-ary cases as binary corefinements (as manifold3d's peer script does); a
// budget per case (60 s by default) stops it between two booleans, its time then a lower bound.
// Each case runs in a child process of its own (this program with --case NAME) so that the
// peak resident set size it reports belongs to that case alone.
#include "csgBooleanFunction.h"
#include "csgNaryBoolean.h"
#include "csgPaperCases.h"
#include "csgSilhouetteCone.h"
#include "csgSyntheticViews.h"
#include "csgVolumetricBoolean.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Surface_mesh.h>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#ifndef VTKCSG_SOURCE_DIR
#error "VTKCSG_SOURCE_DIR must name the source tree (the benchmark's CMakeLists sets it)"
#endif

namespace
{
namespace fs = std::filesystem;
using SurfaceMesh =
  CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3>;
namespace PMP = CGAL::Polygon_mesh_processing;

constexpr const char* RealMesh = "meshes/libigl-tutorial-data/armadillo.obj";

struct Options
{
  uint64_t Seed = 1;
  bool Cgal = true;
  bool Manifold = true;
  double CgalBudget = 60;  // seconds per case; CGAL's time is a lower bound beyond
  bool Volumetric = false; // --volumetric: the level sets instead
};

struct Case
{
  csg::PaperCase Paper;
  std::string PeerOperation; // manifold_peer.py's name of the same operation
};

std::string Environment(const char* name, const std::string& fallback)
{
  const char* value = std::getenv(name);
  return value && *value ? value : fallback;
}

double Now()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

/** Best of repeated runs, each returning its own time: small cases repeat for about a second. */
double Best(const std::function<double()>& run, int maximumRuns)
{
  double best = 1e300, spent = 0;
  for (int i = 0; i < maximumRuns && (i == 0 || spent < 1.0); ++i)
  {
    const double t = run();
    best = std::min(best, t);
    spent += t;
  }
  return best;
}

/** Minimal OBJ reader (v and f records; f may carry /vt/vn). Points with equal coordinates
 * are merged so that adjacent facets share their vertices, as the kernel requires. */
bool ReadObj(const std::string& path, csg::Mesh& mesh)
{
  std::ifstream in(path);
  if (!in)
  {
    return false;
  }
  std::vector<std::array<double, 3>> points;
  std::vector<std::vector<int64_t>> facets;
  std::string line, word;
  while (std::getline(in, line))
  {
    std::istringstream s(line);
    s >> word;
    if (word == "v")
    {
      std::array<double, 3> p;
      s >> p[0] >> p[1] >> p[2];
      points.push_back(p);
    }
    else if (word == "f")
    {
      std::vector<int64_t> facet;
      while (s >> word)
      {
        const int64_t i = std::stoll(word.substr(0, word.find('/')));
        facet.push_back(i < 0 ? static_cast<int64_t>(points.size()) + i : i - 1);
      }
      facets.push_back(facet);
    }
    word.clear();
  }
  std::map<std::array<double, 3>, int64_t> unique;
  std::vector<int64_t> merged(points.size());
  for (size_t i = 0; i < points.size(); ++i)
  {
    const auto [it, added] = unique.emplace(points[i], mesh.GetNumberOfPoints());
    if (added)
    {
      mesh.AddPoint(points[i][0], points[i][1], points[i][2]);
    }
    merged[i] = it->second;
  }
  for (auto& facet : facets)
  {
    for (int64_t& v : facet)
    {
      v = merged[v];
    }
    mesh.AddFacet(facet.begin(), facet.end());
  }
  return mesh.GetNumberOfFacets() > 0;
}

/** The real-mesh case of the issue: a closed scan united with a translated copy of itself. */
bool MakeRealCase(Case& c)
{
  const std::string data = Environment("VTKCSG_DATA", VTKCSG_SOURCE_DIR "/../shared/data");
  csg::Mesh mesh;
  if (!ReadObj(data + "/" + RealMesh, mesh))
  {
    return false;
  }
  std::array<double, 3> lo{ { 1e300, 1e300, 1e300 } }, hi{ { -1e300, -1e300, -1e300 } };
  for (size_t i = 0; i < mesh.Points.size(); ++i)
  {
    lo[i % 3] = std::min(lo[i % 3], mesh.Points[i]);
    hi[i % 3] = std::max(hi[i % 3], mesh.Points[i]);
  }
  const double diagonal =
    std::sqrt(std::pow(hi[0] - lo[0], 2) + std::pow(hi[1] - lo[1], 2) + std::pow(hi[2] - lo[2], 2));
  csg::Mesh copy = mesh;
  const double shift[3] = { 0.12 * diagonal, 0.07 * diagonal, 0.05 * diagonal };
  for (size_t i = 0; i < copy.Points.size(); ++i)
  {
    copy.Points[i] += shift[i % 3];
  }
  c.Paper.Name = "armadillo";
  c.Paper.Description = std::string(RealMesh) + " united with a translated copy";
  c.Paper.Expression = "0 | 1";
  c.Paper.Inputs = { std::move(mesh), std::move(copy) };
  c.PeerOperation = "union";
  return true;
}

/** The paper's H (§8.2, §9.1): 42 silhouette cones of a knotted rope, intersected, and the
 * rope's box as one more input so the cones' far ends do not matter. */
bool MakeRopeCase(Case& c)
{
  const csg::Mesh rope = csg::MakeTorusKnot(2, 3, 1.0, 0.4, 0.15, 720, 24);
  csg::Box bounds;
  for (int64_t i = 0; i < rope.GetNumberOfPoints(); ++i)
  {
    bounds.Add(csg::Vec3(&rope.Points[3 * i]));
  }
  const csg::Vec3 centre = bounds.Center(), pad = 0.05 * (bounds.hi - bounds.lo);
  const double boxMin[3] = { bounds.lo.x - pad.x, bounds.lo.y - pad.y, bounds.lo.z - pad.z };
  const double boxMax[3] = { bounds.hi.x + pad.x, bounds.hi.y + pad.y, bounds.hi.z + pad.z };
  const int size = 512;
  const double radius = 0.5 * bounds.Diagonal(), distance = 3 * radius;
  const double focal = 0.45 * size * std::sqrt(distance * distance - radius * radius) / radius;
  c.Paper.Name = "h";
  c.Paper.Description = "42 silhouette cones (512x512 views) of a knotted rope, intersected";
  c.Paper.Expression = "intersection";
  for (const csg::Camera& camera : csg::MakeSphereCameras(42, centre, distance, focal, size, size))
  {
    cv::Mat mask;
    csg::Silhouette silhouette;
    csg::Mesh cone;
    double nearDepth = 0, farDepth = 0;
    std::string error;
    if (!csg::RasterizeMask(rope, camera, mask, &error) ||
      !csg::ExtractSilhouette(mask, csg::SilhouetteOptions(), silhouette, &error) ||
      !csg::BoxDepthRange(camera, boxMin, boxMax, nearDepth, farDepth, &error) ||
      !csg::MakeSilhouetteCone(camera, silhouette, nearDepth, farDepth, cone, &error))
    {
      std::fprintf(stderr, "h: %s\n", error.c_str());
      return false;
    }
    c.Paper.Inputs.push_back(std::move(cone));
  }
  const double lo[3] = { boxMin[0], boxMin[1], boxMin[2] },
               hi[3] = { boxMax[0], boxMax[1], boxMax[2] };
  c.Paper.Inputs.push_back(csg::MakeBox(lo, hi));
  c.PeerOperation = "intersection";
  return true;
}

bool MakeCase(const std::string& name, uint64_t seed, Case& c)
{
  if (name == "armadillo")
  {
    return MakeRealCase(c);
  }
  if (name == "h")
  {
    return MakeRopeCase(c);
  }
  c.Paper = csg::MakePaperCase(name, seed);
  const std::map<std::string, std::string> peer = { { "t1", "split-difference:25" },
    { "t1-100k", "split-difference:25" }, { "t1-1m", "split-difference:25" }, { "t2", "min2" },
    { "sphere-sphere", "difference" }, { "cubes30", "union" } };
  c.PeerOperation = peer.count(name) ? peer.at(name) : "";
  return !c.Paper.Inputs.empty();
}

SurfaceMesh ToSurfaceMesh(const csg::Mesh& m)
{
  SurfaceMesh mesh;
  for (size_t i = 0; i < m.Points.size(); i += 3)
  {
    mesh.add_vertex({ m.Points[i], m.Points[i + 1], m.Points[i + 2] });
  }
  using V = SurfaceMesh::Vertex_index;
  for (int64_t f = 0; f < m.GetNumberOfFacets(); ++f)
  {
    for (int64_t k = m.FacetOffsets[f] + 1; k + 1 < m.FacetOffsets[f + 1]; ++k)
    {
      mesh.add_face(V(static_cast<uint32_t>(m.FacetVertices[m.FacetOffsets[f]])),
        V(static_cast<uint32_t>(m.FacetVertices[k])),
        V(static_cast<uint32_t>(m.FacetVertices[k + 1])));
    }
  }
  return mesh;
}

/** Fan-triangulated OFF files, the peer's input. */
std::vector<std::string> WriteOff(const Case& c, const fs::path& directory)
{
  std::vector<std::string> paths;
  for (size_t i = 0; i < c.Paper.Inputs.size(); ++i)
  {
    const csg::Mesh& m = c.Paper.Inputs[i];
    paths.push_back((directory / (std::to_string(i) + ".off")).string());
    FILE* out = std::fopen(paths.back().c_str(), "w");
    const int64_t triangles =
      static_cast<int64_t>(m.FacetVertices.size()) - 2 * m.GetNumberOfFacets();
    std::fprintf(out, "OFF\n%lld %lld 0\n", (long long)m.GetNumberOfPoints(), (long long)triangles);
    for (size_t p = 0; p < m.Points.size(); p += 3)
    {
      std::fprintf(out, "%.17g %.17g %.17g\n", m.Points[p], m.Points[p + 1], m.Points[p + 2]);
    }
    for (int64_t f = 0; f < m.GetNumberOfFacets(); ++f)
    {
      for (int64_t k = m.FacetOffsets[f] + 1; k + 1 < m.FacetOffsets[f + 1]; ++k)
      {
        std::fprintf(out, "3 %lld %lld %lld\n", (long long)m.FacetVertices[m.FacetOffsets[f]],
          (long long)m.FacetVertices[k], (long long)m.FacetVertices[k + 1]);
      }
    }
    std::fclose(out);
  }
  return paths;
}

double JsonNumber(const std::string& json, const std::string& key)
{
  const size_t at = json.find("\"" + key + "\":");
  return at == std::string::npos ? NAN : std::strtod(json.c_str() + at + key.size() + 3, nullptr);
}

std::string JsonString(const std::string& json, const std::string& key)
{
  const size_t at = json.find("\"" + key + "\": \"");
  if (at == std::string::npos)
  {
    return "";
  }
  const size_t begin = at + key.size() + 5;
  return json.substr(begin, json.find('"', begin) - begin);
}

std::string Capture(const std::string& command)
{
  std::string output;
  if (FILE* pipe = popen(command.c_str(), "r"))
  {
    char buffer[4096];
    while (size_t n = std::fread(buffer, 1, sizeof(buffer), pipe))
    {
      output.append(buffer, n);
    }
    pclose(pipe);
  }
  return output;
}

/** manifold3d on the same inputs; NaN when the peer is not set up. */
double RunManifold(const Case& c)
{
  const std::string python =
    Environment("VTKCSG_PEER_PYTHON", VTKCSG_SOURCE_DIR "/build/peers-venv/bin/python");
  if (c.PeerOperation.empty() || !fs::exists(python))
  {
    std::printf("  manifold3d      : skipped (no %s; run Testing/Benchmarks/setup_peers.sh)\n",
      python.c_str());
    return NAN;
  }
  char pattern[] = "/tmp/csgBenchmark-XXXXXX";
  const fs::path directory = mkdtemp(pattern);
  std::string command = "'" + python +
    "' '" VTKCSG_SOURCE_DIR "/Testing/Benchmarks/manifold_peer.py' " + c.PeerOperation + " 5";
  for (const std::string& path : WriteOff(c, directory))
  {
    command += " '" + path + "'";
  }
  const std::string json = Capture(command + " 2>&1");
  fs::remove_all(directory);
  const double seconds = JsonNumber(json, "time_s");
  if (std::isnan(seconds))
  {
    std::printf("  manifold3d      : failed: %s\n", json.c_str());
    return NAN;
  }
  std::printf(
    "  manifold3d      : %8.4f s (build %.4f + boolean %.4f), %lld triangles, volume %.6f, %s\n",
    seconds, JsonNumber(json, "build_s"), JsonNumber(json, "boolean_s"),
    (long long)JsonNumber(json, "triangles"), JsonNumber(json, "volume"),
    JsonString(json, "status").c_str());
  return seconds;
}

/**
 * The case as CGAL corefinements, binary booleans in the order manifold_peer.py gives manifold3d
 * (balanced reductions; min-2 as the union of pairwise intersections). Operands known to be
 * empty, or an intersection of disjoint boxes, skip CGAL. Past `budget` seconds the evaluation
 * stops between two booleans and its time is a lower bound.
 */
class CgalEvaluation
{
public:
  enum class Op
  {
    Union,
    Intersection,
    Difference
  };

  explicit CgalEvaluation(double budget)
    : Budget(budget)
  {
  }

  bool Failed = false;  // CGAL refused a boolean (its inputs or result not a closed manifold)
  bool Stopped = false; // the budget ran out

  SurfaceMesh Apply(Op op, SurfaceMesh a, SurfaceMesh b)
  {
    if (this->Failed || this->Stopped)
    {
      return SurfaceMesh();
    }
    if (a.is_empty() || b.is_empty() ||
      (op == Op::Intersection && !CGAL::do_overlap(PMP::bbox(a), PMP::bbox(b))))
    {
      const bool keepA = op != Op::Intersection && !a.is_empty();
      const bool keepB = op == Op::Union && !b.is_empty();
      return keepA ? std::move(a) : (keepB ? std::move(b) : SurfaceMesh());
    }
    SurfaceMesh out;
    const bool ok = op == Op::Union ? PMP::corefine_and_compute_union(a, b, out)
      : op == Op::Intersection      ? PMP::corefine_and_compute_intersection(a, b, out)
                                    : PMP::corefine_and_compute_difference(a, b, out);
    this->Failed |= !ok;
    this->Stopped |= Now() - this->Start > this->Budget;
    return out;
  }

  SurfaceMesh Reduce(Op op, std::vector<SurfaceMesh> meshes)
  {
    while (meshes.size() > 1)
    {
      std::vector<SurfaceMesh> next;
      for (size_t k = 0; k + 1 < meshes.size(); k += 2)
      {
        next.push_back(this->Apply(op, std::move(meshes[k]), std::move(meshes[k + 1])));
      }
      if (meshes.size() % 2)
      {
        next.push_back(std::move(meshes.back()));
      }
      meshes.swap(next);
    }
    return meshes.empty() ? SurfaceMesh() : std::move(meshes.front());
  }

  /** `operation` as manifold_peer.py names it; the timer starts here. */
  SurfaceMesh Evaluate(const std::string& operation, std::vector<SurfaceMesh> inputs)
  {
    this->Start = Now();
    if (operation == "union" || operation == "intersection")
    {
      return this->Reduce(operation == "union" ? Op::Union : Op::Intersection, std::move(inputs));
    }
    const size_t split = operation == "difference" ? 1
      : operation.rfind("split-difference:", 0) == 0
      ? std::stoul(operation.substr(operation.find(':') + 1))
      : 0;
    if (split > 0 && split < inputs.size())
    {
      std::vector<SurfaceMesh> tail(
        std::make_move_iterator(inputs.begin() + split), std::make_move_iterator(inputs.end()));
      inputs.resize(split);
      SurfaceMesh head = this->Reduce(Op::Union, std::move(inputs));
      return this->Apply(Op::Difference, std::move(head), this->Reduce(Op::Union, std::move(tail)));
    }
    std::vector<SurfaceMesh> pairs; // min2
    for (size_t i = 0; i < inputs.size() && !this->Stopped; ++i)
    {
      for (size_t j = i + 1; j < inputs.size() && !this->Stopped; ++j)
      {
        pairs.push_back(this->Apply(Op::Intersection, inputs[i], inputs[j]));
      }
    }
    return this->Reduce(Op::Union, std::move(pairs));
  }

  double Elapsed() const { return Now() - this->Start; }

private:
  double Budget;
  double Start = 0;
};

/** CGAL on the case (conversion to Surface_mesh not timed); NaN where CGAL fails. `lowerBound`
 * is set when the budget stopped it. */
double TimeCgal(const Case& c, double budget, bool& lowerBound)
{
  double volume = 0;
  size_t triangles = 0;
  bool ok = true;
  const double best = Best(
    [&] {
      std::vector<SurfaceMesh> inputs;
      for (const csg::Mesh& m : c.Paper.Inputs)
      {
        inputs.push_back(ToSurfaceMesh(m));
      }
      CgalEvaluation cgal(budget);
      const SurfaceMesh out = cgal.Evaluate(c.PeerOperation, std::move(inputs));
      const double t = cgal.Elapsed();
      ok = !cgal.Failed;
      lowerBound = cgal.Stopped;
      volume = cgal.Stopped || out.is_empty() ? 0.0 : PMP::volume(out);
      triangles = out.number_of_faces();
      return t;
    },
    5);
  if (lowerBound)
  {
    std::printf("  CGAL corefine   : > %.1f s (stopped after the %.0f s budget)\n", best, budget);
  }
  else
  {
    std::printf("  CGAL corefine   : %8.4f s, %zu triangles, volume %.6f%s\n", best, triangles,
      volume, ok ? "" : ", FAILED");
  }
  return ok ? best : NAN;
}

/** TimeCgal in a child process: chained corefinements can crash inside CGAL (T2's union of
 * pairwise intersections does, in its coplanar-face code), which then costs only its figure. */
double RunCgal(const Case& c, double budget, bool& lowerBound)
{
  lowerBound = false;
  if (c.PeerOperation.empty())
  {
    return NAN;
  }
  int channel[2];
  std::fflush(stdout);
  if (pipe(channel) != 0)
  {
    return NAN;
  }
  const pid_t child = fork();
  if (child == 0)
  {
    close(channel[0]);
    bool bound = false;
    const double seconds[2] = { TimeCgal(c, budget, bound), bound ? 1.0 : 0.0 };
    std::fflush(stdout);
    const bool written = write(channel[1], seconds, sizeof(seconds)) == sizeof(seconds);
    _exit(written ? 0 : 1);
  }
  close(channel[1]);
  double seconds[2] = { NAN, 0 };
  const bool received = child > 0 && read(channel[0], seconds, sizeof(seconds)) == sizeof(seconds);
  close(channel[0]);
  int status = 0;
  if (child > 0)
  {
    waitpid(child, &status, 0);
  }
  if (!received)
  {
    std::printf("  CGAL corefine   : crashed%s\n",
      child > 0 && WIFSIGNALED(status)
        ? (" (" + std::string(strsignal(WTERMSIG(status))) + ")").c_str()
        : "");
    return NAN;
  }
  lowerBound = seconds[1] != 0;
  return seconds[0];
}

/** One case in this process: prints its block, then a RESULT line for the parent. */
int RunCase(const std::string& name, const Options& options)
{
  Case c;
  if (!MakeCase(name, options.Seed, c))
  {
    std::printf("%s: no such case (or its data is missing)\n", name.c_str());
    return 1;
  }
  int64_t facets = 0;
  for (const csg::Mesh& m : c.Paper.Inputs)
  {
    facets += m.GetNumberOfFacets();
  }
  std::printf("== %s: %zu inputs, %lld facets, f = %s\n   %s\n", name.c_str(),
    c.Paper.Inputs.size(), (long long)facets, c.Paper.Expression.c_str(),
    c.Paper.Description.c_str());

  csg::ParseError error;
  const auto f = csg::BooleanFunction::Parse(
    c.Paper.Expression, static_cast<int>(c.Paper.Inputs.size()), &error);
  if (!f)
  {
    std::printf("  expression error at column %d: %s\n", error.Column, error.Message.c_str());
    return 1;
  }

  double seconds[2] = { NAN, NAN };
  for (int threads = 1; threads <= 2; ++threads)
  {
    csg::NaryBooleanOptions o;
    o.NumberOfThreads = threads;
    csg::NaryBooleanResult result; // of the fastest run, so that its stages add up to its time
    double fastest = 1e300;
    const double t = Best(
      [&] {
        const double start = Now();
        csg::VolumetricOptions v;
        v.NumberOfThreads = threads;
        csg::NaryBooleanResult r = options.Volumetric
          ? csg::ComputeVolumetricBoolean(c.Paper.Inputs, *f, v)
          : csg::ComputeNaryBoolean(c.Paper.Inputs, *f, o);
        const double elapsed = Now() - start;
        if (elapsed < fastest)
        {
          fastest = elapsed;
          result = std::move(r);
        }
        return elapsed;
      },
      20);
    if (!result.Ok)
    {
      std::printf("  vtkcsg %d thread : failed: %s\n", threads, result.ErrorMessage.c_str());
      continue;
    }
    seconds[threads - 1] = t;
    const csg::NaryBooleanStatistics& s = result.Statistics;
    if (options.Volumetric)
    {
      std::printf("  volumetric %d th : %8.4f s (voxel %.4g, error estimate %.4g)\n", threads, t,
        s.VoxelSize, s.ErrorEstimate);
    }
    else
    {
      std::printf("  vtkcsg %d thread : %8.4f s (topology %.4f, KD+vertices %.4f, facets %.4f), "
                  "%lld errors\n",
        threads, t, s.TopologySeconds, s.KdVerticesSeconds, s.FacetsSeconds, (long long)s.Errors);
    }
    if (threads == 2)
    {
      csg::Mesh out;
      out.Points = result.Points;
      out.FacetOffsets = result.PolygonOffsets;
      out.FacetVertices = result.PolygonVertices;
      std::printf("  output          : %lld polygons, %lld points, volume %.6f\n",
        (long long)result.GetNumberOfPolygons(), (long long)(result.Points.size() / 3),
        csg::MeshVolume(out));
      std::printf(
        "  KD              : %lld nodes, %lld leaves, %lld pruned, %lld copied, depth %d; "
        "vertices by order %lld/%lld/%lld, %lld looplets\n",
        (long long)s.KdNodes, (long long)s.KdLeaves, (long long)s.KdPrunedCells,
        (long long)s.KdCopiedCells, s.KdMaxDepth, (long long)s.VerticesByOrder[0],
        (long long)s.VerticesByOrder[1], (long long)s.VerticesByOrder[2], (long long)s.Looplets);
      if (!options.Volumetric)
      {
        const long long decided = s.PredicatesFiltered + s.PredicatesExact;
        std::printf(
          "  exact fallback  : %lld of %lld predicates (%.3f %%), %lld collapsed facets\n",
          (long long)s.PredicatesExact, decided,
          decided > 0 ? 100.0 * s.PredicatesExact / decided : 0.0, (long long)s.CollapsedFacets);
      }
    }
  }
  rusage usage;
  getrusage(RUSAGE_SELF, &usage);
  std::printf("  peak memory     : %.1f MiB (max resident set size, inputs included)\n",
    usage.ru_maxrss / 1024.0);
  std::printf("  2-thread speed-up: %.2fx\n", seconds[0] / seconds[1]);

  bool cgalLowerBound = false;
  const double cgal = options.Cgal ? RunCgal(c, options.CgalBudget, cgalLowerBound) : NAN;
  const double manifold = options.Manifold ? RunManifold(c) : NAN;
  if (!std::isnan(cgal))
  {
    std::printf("  ratio CGAL / vtkcsg (2 threads)      : %s%.2f\n", cgalLowerBound ? "> " : "",
      cgal / seconds[1]);
  }
  if (!std::isnan(manifold))
  {
    std::printf("  ratio manifold3d / vtkcsg (2 threads): %.2f\n", manifold / seconds[1]);
  }
  std::printf("RESULT %s %.9g %.9g %.9g %.9g %d\n", name.c_str(), seconds[0], seconds[1], manifold,
    cgal, cgalLowerBound ? 1 : 0);
  return 0;
}

struct Figures
{
  double OneThread = NAN, TwoThreads = NAN, Manifold = NAN, Cgal = NAN;
  bool CgalLowerBound = false;
};

void Target(const char* label, double value, const char* unit, bool pass)
{
  std::printf("  %-58s %9.3f%-2s %s\n", label, value, unit,
    std::isnan(value) ? "n/a" : (pass ? "PASS" : "FAIL"));
}
}

int main(int argc, char* argv[])
{
  Options options;
  std::vector<std::string> names;
  std::string single;
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    if (arg == "--seed" && i + 1 < argc)
    {
      options.Seed = std::strtoull(argv[++i], nullptr, 10);
    }
    else if (arg == "--no-cgal")
    {
      options.Cgal = false;
    }
    else if (arg == "--no-manifold")
    {
      options.Manifold = false;
    }
    else if (arg == "--volumetric")
    {
      options.Volumetric = true;
    }
    else if (arg == "--cgal-budget" && i + 1 < argc)
    {
      options.CgalBudget = std::strtod(argv[++i], nullptr);
    }
    else if (arg == "--case" && i + 1 < argc)
    {
      single = argv[++i];
    }
    else if (arg.rfind("--", 0) == 0)
    {
      std::fprintf(stderr,
        "usage: %s [--seed S] [--volumetric] [--no-cgal] [--cgal-budget SECONDS] "
        "[--no-manifold] "
        "[CASE...]\n",
        argv[0]);
      return 2;
    }
    else
    {
      names.push_back(arg);
    }
  }
  if (!single.empty())
  {
    return RunCase(single, options);
  }
  if (names.empty())
  {
    names = csg::PaperCaseNames();
    names.push_back("h");
    names.push_back("armadillo");
  }

  const std::string self = fs::read_symlink("/proc/self/exe").string();
  std::string flags = " --seed " + std::to_string(options.Seed);
  flags += options.Cgal ? " --cgal-budget " + std::to_string(options.CgalBudget) : " --no-cgal";
  flags += options.Manifold ? "" : " --no-manifold";
  flags += options.Volumetric ? " --volumetric" : "";
  std::map<std::string, Figures> figures;
  for (const std::string& name : names)
  {
    std::fflush(stdout);
    std::istringstream output(Capture("'" + self + "' --case '" + name + "'" + flags + " 2>&1"));
    std::string line;
    while (std::getline(output, line))
    {
      if (line.rfind("RESULT ", 0) == 0)
      {
        std::istringstream s(line.substr(7));
        std::string n, v[4];
        int lowerBound = 0;
        s >> n >> v[0] >> v[1] >> v[2] >> v[3] >> lowerBound;
        figures[n] = { std::strtod(v[0].c_str(), nullptr), std::strtod(v[1].c_str(), nullptr),
          std::strtod(v[2].c_str(), nullptr), std::strtod(v[3].c_str(), nullptr), lowerBound != 0 };
      }
      else
      {
        std::printf("%s\n", line.c_str());
      }
    }
    std::fflush(stdout);
  }

  std::printf("\n%-14s %10s %10s %8s %12s %10s %12s %10s\n", "case", "1 thread", "2 threads",
    "speed-up", "manifold3d", "ratio", "CGAL", "ratio");
  for (const std::string& name : names)
  {
    const Figures& r = figures[name];
    const char* bound = r.CgalLowerBound ? ">" : " "; // CGAL stopped by its budget
    std::printf("%-14s %10.4f %10.4f %7.2fx %12.4f %10.2f %s%11.4f %s%9.2f\n", name.c_str(),
      r.OneThread, r.TwoThreads, r.OneThread / r.TwoThreads, r.Manifold, r.Manifold / r.TwoThreads,
      bound, r.Cgal, bound, r.Cgal / r.TwoThreads);
  }
  // Ratios: peer time / vtkCSG time, 2 threads.
  const auto ratio = [&](const char* name) {
    return figures.count(name) ? figures[name].Manifold / figures[name].TwoThreads : NAN;
  };
  const auto at = [&](const char* name, double Figures::*field) {
    return figures.count(name) ? figures[name].*field : NAN;
  };
  // Issue 11's bar for the exact kernel: ratios to manifold3d, and no slower than the
  // floating-point kernel it replaced was on a 2-core machine (its figures, in seconds).
  std::printf("\ntargets (issue 11, 2 threads):\n");
  const struct
  {
    const char* Case;
    double Ratio, Before;
  } bars[] = { { "t1", 10, 0.074 }, { "h", 10, NAN }, { "t2", 100, 0.156 },
    { "sphere-sphere", 2, 0.011 }, { "armadillo", 2, NAN }, { "t1-1m", NAN, 1.03 } };
  for (const auto& bar : bars)
  {
    const std::string label = bar.Case;
    if (!std::isnan(bar.Ratio))
    {
      Target((label + " at least " + std::to_string(static_cast<int>(bar.Ratio)) +
               "x faster than manifold3d")
               .c_str(),
        ratio(bar.Case), "x", ratio(bar.Case) >= bar.Ratio);
    }
    if (!std::isnan(bar.Before))
    {
      char text[64];
      std::snprintf(
        text, sizeof(text), "%s no slower than %.3g s (the float kernel)", bar.Case, bar.Before);
      Target(text, at(bar.Case, &Figures::TwoThreads), "s",
        at(bar.Case, &Figures::TwoThreads) <= bar.Before);
    }
  }
  Target("t1 at 1M facets under 0.5 s", at("t1-1m", &Figures::TwoThreads), "s",
    at("t1-1m", &Figures::TwoThreads) < 0.5);
  const double speedup = at("t1", &Figures::OneThread) / at("t1", &Figures::TwoThreads);
  Target("t1: 2 threads at least 1.7x faster than 1", speedup, "x", speedup >= 1.7);
  return 0;
}
