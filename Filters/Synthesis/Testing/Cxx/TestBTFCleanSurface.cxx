// vtkBTFCleanSurface: the broken meshes of libcgal-demo get their documented
// repairs and come out clean by an independent check, with the area they
// had; surfaces it refuses get a one-line message naming the problem; a
// clean surface comes out unchanged.
#include "vtkBTFCleanSurface.h"
#include "vtkCellArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkTriangleFilter.h"

#include "BTFSourcesTestUtilities.h"
#include "BTFSurfaceTestUtilities.h"

#include <cmath>
#include <iostream>
#include <set>
#include <string>
#include <vector>

namespace
{
using btftest::Check;
using btftest::ExpectRefusal;
using btftest::Text;

// The input's polygons as triangles, to measure its area.
double TriangulatedArea(vtkPolyData* surface)
{
  vtkNew<vtkTriangleFilter> triangulate;
  triangulate->SetInputData(surface);
  triangulate->Update();
  return btftest::Area(triangulate->GetOutput());
}

// Points at distinct places, and points that no polygon uses.
void CountPoints(vtkPolyData* surface, vtkIdType& distinct, vtkIdType& unused)
{
  std::set<std::vector<double>> places;
  std::vector<char> used(surface->GetNumberOfPoints(), 0);
  vtkCellArray* polys = surface->GetPolys();
  vtkNew<vtkIdList> ids;
  for (polys->InitTraversal(); polys->GetNextCell(ids);)
  {
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      used[ids->GetId(k)] = 1;
    }
  }
  unused = 0;
  for (vtkIdType i = 0; i < surface->GetNumberOfPoints(); ++i)
  {
    double p[3];
    surface->GetPoint(i, p);
    if (used[i])
    {
      places.insert({ p[0], p[1], p[2] });
    }
    unused += used[i] ? 0 : 1;
  }
  distinct = static_cast<vtkIdType>(places.size());
}

// Cleans a mesh of libcgal-demo; checks the result and the area.
vtkSmartPointer<vtkPolyData> CleanMesh(vtkBTFCleanSurface* clean, const std::string& name)
{
  auto raw = btftest::ReadOFF(btftest::CGALMesh(name));
  Check(raw != nullptr, name + " could not be read");
  if (!raw)
  {
    return nullptr;
  }
  vtkNew<vtkTest::ErrorObserver> catcher;
  clean->SetInputData(raw);
  const bool ok = btftest::Run(clean, catcher);
  Check(ok, name + " was refused: " + catcher->GetErrorMessage());
  if (!ok)
  {
    return nullptr;
  }
  vtkPolyData* out = clean->GetOutput();
  const std::string problem = btftest::SurfaceProblem(out);
  Check(problem.empty(), name + " cleaned still has " + problem);
  const double before = TriangulatedArea(raw), after = btftest::Area(out);
  Check(std::abs(after - before) <= 1e-9 * before,
    name + " changed its area from " + std::to_string(before) + " to " + std::to_string(after));
  auto result = vtkSmartPointer<vtkPolyData>::New();
  result->DeepCopy(out);
  return result;
}

vtkSmartPointer<vtkPolyData> Soup(const std::vector<std::array<double, 3>>& points,
  const std::vector<std::vector<vtkIdType>>& cells)
{
  auto surface = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> p;
  for (const auto& x : points)
  {
    p->InsertNextPoint(x.data());
  }
  vtkNew<vtkCellArray> polys;
  for (const auto& c : cells)
  {
    polys->InsertNextCell(static_cast<vtkIdType>(c.size()), c.data());
  }
  surface->SetPoints(p);
  surface->SetPolys(polys);
  return surface;
}
}

int TestBTFCleanSurface(int, char*[])
{
  vtkNew<vtkBTFCleanSurface> clean;

  // A clean surface keeps its points and triangles.
  {
    auto sphere = btftest::Sphere(1.0, 24);
    clean->SetInputData(sphere);
    clean->Update();
    vtkPolyData* out = clean->GetOutput();
    Check(out->GetNumberOfPoints() == sphere->GetNumberOfPoints(), "a clean sphere lost points");
    bool same = out->GetNumberOfPoints() == sphere->GetNumberOfPoints();
    for (vtkIdType i = 0; same && i < out->GetNumberOfPoints(); ++i)
    {
      double a[3], b[3];
      out->GetPoint(i, a);
      sphere->GetPoint(i, b);
      same = a[0] == b[0] && a[1] == b[1] && a[2] == b[2];
    }
    same = same && btftest::Triangles(out) == btftest::Triangles(sphere);
    Check(same, "a clean sphere's points or triangles changed");
    Check(clean->GetNumberOfComponents() == 1 && clean->GetNumberOfBorderEdges() == 0 &&
        clean->GetNumberOfFlippedTriangles() == 0,
      "a clean sphere is not one closed, consistent component");
  }

  // Duplicate points (a soup of quads stitched, polygons sharing corners)
  // and unreferenced points, counted here in the files.
  for (const char* name : { "quads_to_stitch.off", "boeing.off", "prim.off", "cube-ouvert.off" })
  {
    auto raw = btftest::ReadOFF(btftest::CGALMesh(name));
    vtkIdType distinct = 0, unused = 0;
    if (raw)
    {
      CountPoints(raw, distinct, unused);
    }
    if (auto out = CleanMesh(clean, name))
    {
      Check(out->GetNumberOfPoints() == distinct &&
          clean->GetNumberOfUnreferencedPoints() == unused &&
          clean->GetNumberOfMergedPoints() == raw->GetNumberOfPoints() - distinct - unused,
        std::string(name) + ": " + std::to_string(out->GetNumberOfPoints()) +
          " points left, expected the " + std::to_string(distinct) + " distinct used ones");
    }
    Check(std::string(name) != "cube-ouvert.off" || clean->GetNumberOfBorderEdges() == 4,
      "the open cube's border is not its 4 edges");
  }
  // The seams of VTK's parametric torus: unmerged, non-manifold edges.
  {
    auto torus = btftest::Torus(40, 20);
    clean->SetInputData(torus);
    clean->SetMergeTolerance(0.0);
    vtkNew<vtkTest::ErrorObserver> catcher;
    Check(!btftest::Run(clean, catcher) &&
        catcher->GetErrorMessage().find("non-manifold edges") != std::string::npos,
      "the unmerged parametric torus was not refused for its non-manifold edges");
    clean->SetMergeTolerance(1e-9);
    const bool ok = btftest::Run(clean, catcher);
    Check(ok, "the merged torus was refused: " + catcher->GetErrorMessage());
    Check(btftest::SurfaceProblem(clean->GetOutput()).empty() &&
        btftest::EulerCharacteristic(clean->GetOutput()) == 0 &&
        clean->GetNumberOfBorderEdges() == 0,
      "the merged torus is not a clean closed surface of Euler characteristic 0");
  }

  // Zero-area triangles.
  if (CleanMesh(clean, "degtri_sliding.off"))
  {
    Check(clean->GetNumberOfDegenerateTriangles() > 0, "degtri_sliding: no degenerate triangle");
  }

  // Inconsistent orientations, and closed surfaces oriented inward: the
  // result encloses a positive volume.
  for (const char* name : { "cube-shuffled.off", "tet-shuffled.off", "tetrahedron.off",
         "ellipe0.003.off", "blobby-shuffled.off" })
  {
    auto raw = btftest::ReadOFF(btftest::CGALMesh(name));
    if (auto out = CleanMesh(clean, name))
    {
      Check(clean->GetNumberOfFlippedTriangles() > 0, std::string(name) + ": nothing flipped");
      Check(btftest::SignedVolume(out) > 0.0, std::string(name) + ": not oriented outward");
      Check(std::abs(btftest::SignedVolume(out) - std::abs(btftest::SignedVolume(raw))) <
            1e-9 * btftest::SignedVolume(out) ||
          std::string(name).find("shuffled") != std::string::npos,
        std::string(name) + ": the enclosed volume changed");
    }
  }

  // Several components; an open surface whose holes leave non-manifold
  // points (split, one point per fan).
  if (CleanMesh(clean, "blobby_3cc.off"))
  {
    Check(clean->GetNumberOfComponents() == 3, "blobby_3cc is not 3 components");
  }
  if (CleanMesh(clean, "tetra_intersected_by_triangle.off"))
  {
    Check(clean->GetNumberOfComponents() == 2, "a tetrahedron and a triangle are not 2 components");
  }
  if (CleanMesh(clean, "elephant-with-holes.off"))
  {
    Check(clean->GetNumberOfSplitVertices() > 0 && clean->GetNumberOfBorderEdges() > 0,
      "elephant-with-holes: no split vertex or no border");
  }

  // Refusals.
  ExpectRefusal(clean, vtkNew<vtkPolyData>(), "empty");
  {
    auto lines = Soup({ { 0, 0, 0 }, { 1, 0, 0 } }, {});
    vtkNew<vtkCellArray> cells;
    const vtkIdType line[2] = { 0, 1 };
    cells->InsertNextCell(2, line);
    lines->SetLines(cells);
    ExpectRefusal(clean, lines, "no triangles");
  }
  ExpectRefusal(clean,
    Soup({ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, -1, 0 }, { 0, 0, 1 } },
      { { 0, 1, 2 }, { 1, 0, 3 }, { 0, 1, 4 } }),
    "1 non-manifold edges");
  Check(std::string(clean->GetProblem()).find("1 non-manifold edges") != std::string::npos,
    "GetProblem does not give the refusal");
  ExpectRefusal(
    clean, Soup({ { 0, 0, 0 }, { 1, 0, NAN }, { 0, 1, 0 } }, { { 0, 1, 2 } }), "not finite");
  ExpectRefusal(
    clean, Soup({ { 0, 0, 0 }, { 0, 0, 0 }, { 0, 0, 0 } }, { { 0, 1, 2 } }), "no triangle is left");
  ExpectRefusal(clean, Soup({ { 0, 0, 0 }, { 1, 0, 0 }, { 2, 0, 0 } }, { { 0, 1, 2 } }),
    "no triangle of nonzero area");
  {
    // A Moebius band: a strip around a circle whose cross-section turns by
    // half a turn.
    const int n = 24;
    std::vector<std::array<double, 3>> points;
    for (int i = 0; i < n; ++i)
    {
      const double a = 2.0 * vtkMath::Pi() * i / n;
      const double d[3] = { std::cos(a / 2) * std::cos(a), std::cos(a / 2) * std::sin(a),
        std::sin(a / 2) };
      for (double s : { -0.3, 0.3 })
      {
        points.push_back({ std::cos(a) + s * d[0], std::sin(a) + s * d[1], s * d[2] });
      }
    }
    std::vector<std::vector<vtkIdType>> cells;
    for (int i = 0; i < n; ++i)
    {
      const vtkIdType a = 2 * i, b = 2 * i + 1;
      vtkIdType c = 2 * ((i + 1) % n), d = c + 1;
      if (i + 1 == n)
      {
        std::swap(c, d);
      }
      cells.push_back({ a, b, d });
      cells.push_back({ a, d, c });
    }
    ExpectRefusal(clean, Soup(points, cells), "non-orientable");
  }
  clean->SetMergeTolerance(-1.0);
  ExpectRefusal(clean, btftest::Sphere(1.0, 8), "MergeTolerance");
  return btftest::Failures() == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
