// Helpers of the surface tests (cleaning, retiling, orientation fields):
// the CGAL meshes that ctest extracts from libcgal-demo's data, test
// surfaces, and an independent check of what vtkBTFCleanSurface promises.
#ifndef BTFSurfaceTestUtilities_h
#define BTFSurfaceTestUtilities_h

#include "BTFSourcesTestUtilities.h"
#include "vtkBTFParametricQuadricPatch.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkParametricFunctionSource.h"
#include "vtkParametricTorus.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataAlgorithm.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace btftest
{
// The failed checks of a test, each printed as it fails.
inline int& Failures()
{
  static int failures = 0;
  return failures;
}

inline void Check(bool ok, const std::string& what)
{
  if (!ok)
  {
    std::cerr << "FAILED: " << what << "\n";
    ++Failures();
  }
}

inline std::string Text(double value)
{
  return std::to_string(value);
}

// Runs algorithm on input: it must fail, say words in its error and leave
// an empty output.
inline void ExpectRefusal(
  vtkPolyDataAlgorithm* algorithm, vtkPolyData* input, const std::string& words)
{
  vtkNew<vtkTest::ErrorObserver> catcher;
  algorithm->SetInputData(input);
  const bool ok = Run(algorithm, catcher);
  Check(!ok, "accepted what should fail with '" + words + "'");
  Check(catcher->GetErrorMessage().find(words) != std::string::npos,
    "the message '" + catcher->GetErrorMessage() + "' does not say '" + words + "'");
  Check(algorithm->GetOutput()->GetNumberOfPoints() == 0, "a refusal left an output");
}
// A mesh of libcgal-demo's data/meshes, extracted by the ctest fixture.
inline std::string CGALMesh(const std::string& name)
{
  return std::string(VTKBTF_CGAL_MESHES) + "/" + name;
}

// A polygon soup from an OFF file (OFF, COFF, NOFF headers; comments; the
// counts on the header line or the next; extra values after a face, such as
// colours, ignored), as it is: nothing merged or repaired. nullptr if the
// file cannot be read.
inline vtkSmartPointer<vtkPolyData> ReadOFF(const std::string& path)
{
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);)
  {
    line = line.substr(0, line.find('#'));
    if (line.find_first_not_of(" \t\r") != std::string::npos)
    {
      lines.push_back(line);
    }
  }
  if (lines.empty() || lines[0].find("OFF") == std::string::npos)
  {
    return nullptr;
  }
  std::size_t next = 0;
  std::istringstream header(lines[0].substr(lines[0].find("OFF") + 3));
  long nv = -1, nf = -1;
  if (!(header >> nv >> nf))
  {
    std::istringstream counts(lines.size() > 1 ? lines[1] : "");
    counts >> nv >> nf;
    next = 1;
  }
  ++next;
  if (nv < 0 || nf < 0 || lines.size() < next + nv + nf)
  {
    return nullptr;
  }
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (long i = 0; i < nv; ++i)
  {
    std::istringstream row(lines[next + i]);
    double p[3];
    row >> p[0] >> p[1] >> p[2];
    points->InsertNextPoint(p);
  }
  vtkNew<vtkCellArray> polys;
  for (long f = 0; f < nf; ++f)
  {
    std::istringstream row(lines[next + nv + f]);
    long n = 0;
    row >> n;
    std::vector<vtkIdType> ids(n);
    for (vtkIdType& id : ids)
    {
      row >> id;
    }
    polys->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
  }
  auto surface = vtkSmartPointer<vtkPolyData>::New();
  surface->SetPoints(points);
  surface->SetPolys(polys);
  return surface;
}

// The triangles of a surface (other cells skipped).
inline std::vector<std::array<vtkIdType, 3>> Triangles(vtkPolyData* surface)
{
  std::vector<std::array<vtkIdType, 3>> triangles;
  auto it = vtk::TakeSmartPointer(surface->GetPolys()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType n;
    const vtkIdType* ids;
    it->GetCurrentCell(n, ids);
    if (n == 3)
    {
      triangles.push_back({ ids[0], ids[1], ids[2] });
    }
  }
  return triangles;
}

// The corners of triangle t.
inline void Corners(vtkPolyData* surface, const std::array<vtkIdType, 3>& t, double p[3][3])
{
  for (int k = 0; k < 3; ++k)
  {
    surface->GetPoint(t[k], p[k]);
  }
}

// What vtkBTFCleanSurface promises, checked from scratch: only triangles,
// none with a repeated corner or zero area, every point used and on one fan
// of triangles, every edge on one or two triangles and, on two, run in
// opposite directions. Empty when
// all hold, else what failed.
inline std::string SurfaceProblem(vtkPolyData* surface)
{
  const auto triangles = Triangles(surface);
  if (triangles.empty() || static_cast<vtkIdType>(triangles.size()) != surface->GetNumberOfCells())
  {
    return "not a nonempty set of triangles only";
  }
  std::vector<int> used(surface->GetNumberOfPoints(), 0);
  std::map<std::pair<vtkIdType, vtkIdType>, int> directed;
  for (const auto& t : triangles)
  {
    if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0])
    {
      return "a triangle with a repeated corner";
    }
    double p[3][3];
    Corners(surface, t, p);
    for (int k = 0; k < 3; ++k)
    {
      used[t[k]] = 1;
      ++directed[{ t[k], t[(k + 1) % 3] }];
    }
    double a[3], b[3];
    for (int k = 0; k < 3; ++k)
    {
      a[k] = p[1][k] - p[0][k];
      b[k] = p[2][k] - p[0][k];
    }
    const double c[3] = { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
      a[0] * b[1] - a[1] * b[0] };
    if (c[0] == 0.0 && c[1] == 0.0 && c[2] == 0.0)
    {
      return "a triangle of zero area";
    }
  }
  if (std::find(used.begin(), used.end(), 0) != used.end())
  {
    return "an unreferenced point";
  }
  // The triangles around each point form one fan: joined through the edges
  // at the point (union-find over the triangles of each point).
  std::vector<std::vector<std::size_t>> around(surface->GetNumberOfPoints());
  for (std::size_t f = 0; f < triangles.size(); ++f)
  {
    for (vtkIdType v : triangles[f])
    {
      around[v].push_back(f);
    }
  }
  for (vtkIdType v = 0; v < surface->GetNumberOfPoints(); ++v)
  {
    const auto& fan = around[v];
    std::vector<std::size_t> parent(fan.size());
    for (std::size_t k = 0; k < fan.size(); ++k)
    {
      parent[k] = k;
    }
    auto root = [&](std::size_t k)
    {
      while (parent[k] != k)
      {
        k = parent[k];
      }
      return k;
    };
    std::map<vtkIdType, std::size_t> firstAcross;
    for (std::size_t k = 0; k < fan.size(); ++k)
    {
      for (vtkIdType other : triangles[fan[k]])
      {
        if (other == v)
        {
          continue;
        }
        auto found = firstAcross.emplace(other, k);
        if (!found.second)
        {
          parent[root(k)] = root(found.first->second);
        }
      }
    }
    std::size_t groups = 0;
    for (std::size_t k = 0; k < fan.size(); ++k)
    {
      groups += root(k) == k ? 1 : 0;
    }
    if (groups != 1)
    {
      return "a non-manifold point (" + std::to_string(groups) + " fans of triangles)";
    }
  }
  for (const auto& e : directed)
  {
    if (e.second > 1)
    {
      return "an edge run twice the same way (inconsistent orientation or non-manifold)";
    }
  }
  return "";
}

// The total area of the triangles.
inline double Area(vtkPolyData* surface)
{
  double area = 0.0;
  for (const auto& t : Triangles(surface))
  {
    double p[3][3];
    Corners(surface, t, p);
    double a[3], b[3];
    for (int k = 0; k < 3; ++k)
    {
      a[k] = p[1][k] - p[0][k];
      b[k] = p[2][k] - p[0][k];
    }
    const double c[3] = { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
      a[0] * b[1] - a[1] * b[0] };
    area += 0.5 * std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
  }
  return area;
}

// The signed volume the triangles enclose (positive for outward normals on
// a closed surface).
inline double SignedVolume(vtkPolyData* surface)
{
  double volume = 0.0;
  for (const auto& t : Triangles(surface))
  {
    double p[3][3];
    Corners(surface, t, p);
    volume += (p[0][0] * (p[1][1] * p[2][2] - p[1][2] * p[2][1]) -
                p[0][1] * (p[1][0] * p[2][2] - p[1][2] * p[2][0]) +
                p[0][2] * (p[1][0] * p[2][1] - p[1][1] * p[2][0])) /
      6.0;
  }
  return volume;
}

// V - E + F.
inline long EulerCharacteristic(vtkPolyData* surface)
{
  std::map<std::pair<vtkIdType, vtkIdType>, int> edges;
  const auto triangles = Triangles(surface);
  for (const auto& t : triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      edges[{ std::min(t[k], t[(k + 1) % 3]), std::max(t[k], t[(k + 1) % 3]) }] = 1;
    }
  }
  return static_cast<long>(surface->GetNumberOfPoints()) - static_cast<long>(edges.size()) +
    static_cast<long>(triangles.size());
}

// The border edges (on one triangle) and the loops they form.
inline void Borders(
  vtkPolyData* surface, std::vector<std::pair<vtkIdType, vtkIdType>>& edges, std::size_t& loops)
{
  std::map<std::pair<vtkIdType, vtkIdType>, int> count;
  for (const auto& t : Triangles(surface))
  {
    for (int k = 0; k < 3; ++k)
    {
      ++count[{ std::min(t[k], t[(k + 1) % 3]), std::max(t[k], t[(k + 1) % 3]) }];
    }
  }
  edges.clear();
  std::map<vtkIdType, vtkIdType> parent;
  std::function<vtkIdType(vtkIdType)> root = [&](vtkIdType v)
  { return parent[v] == v ? v : parent[v] = root(parent[v]); };
  for (const auto& e : count)
  {
    if (e.second == 1)
    {
      edges.push_back(e.first);
      parent.emplace(e.first.first, e.first.first);
      parent.emplace(e.first.second, e.first.second);
    }
  }
  for (const auto& e : edges)
  {
    parent[root(e.first)] = root(e.second);
  }
  loops = 0;
  for (const auto& p : parent)
  {
    loops += root(p.first) == p.first ? 1 : 0;
  }
}

// VTK's parametric torus (ring radius 1, tube radius 0.5) at a resolution.
inline vtkSmartPointer<vtkPolyData> Torus(int u, int v)
{
  vtkNew<vtkParametricTorus> torus;
  vtkNew<vtkParametricFunctionSource> source;
  source->SetParametricFunction(torus);
  source->SetUResolution(u);
  source->SetVResolution(v);
  source->Update();
  return source->GetOutput();
}

// The quadric patch z = 0.5 x^2 + 0.25 y^2 over [-1, 1]^2.
inline vtkSmartPointer<vtkPolyData> QuadricPatch(int resolution)
{
  vtkNew<vtkBTFParametricQuadricPatch> patch;
  vtkNew<vtkParametricFunctionSource> source;
  source->SetParametricFunction(patch);
  source->SetUResolution(resolution);
  source->SetVResolution(resolution);
  source->Update();
  return source->GetOutput();
}

// A UV sphere of the radius about the origin.
inline vtkSmartPointer<vtkPolyData> Sphere(double radius, int resolution)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(radius);
  sphere->SetThetaResolution(resolution);
  sphere->SetPhiResolution(resolution);
  sphere->Update();
  return sphere->GetOutput();
}

// The value of a one-value field data array (NaN if there is none).
inline double FieldValue(vtkPolyData* data, const char* name, int component = 0)
{
  vtkDataArray* array = data->GetFieldData()->GetArray(name);
  return array && array->GetNumberOfTuples() > 0 ? array->GetComponent(0, component) : NAN;
}
}

#endif
