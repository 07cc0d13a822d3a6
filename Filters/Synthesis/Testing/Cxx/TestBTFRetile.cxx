// vtkBTFRetile: retiled to a vertex count or an edge length, surfaces keep
// their shape (points on the analytic surface, the area, the Euler
// characteristic, the borders), the triangles are well shaped, the metrics
// in the field data agree with the same measures taken here, and bad
// requests and inputs fail with their message.
#include "vtkBTFCleanSurface.h"
#include "vtkBTFRetile.h"
#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkCubeSource.h"
#include "vtkDataArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include "BTFSourcesTestUtilities.h"
#include "BTFSurfaceTestUtilities.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <set>
#include <string>

namespace
{
using btftest::Check;
using btftest::ExpectRefusal;
using btftest::Text;

// The smallest triangle angle (degrees), measured here.
double MinimumAngle(vtkPolyData* surface)
{
  double smallest = 180.0;
  for (const auto& t : btftest::Triangles(surface))
  {
    double p[3][3];
    btftest::Corners(surface, t, p);
    for (int k = 0; k < 3; ++k)
    {
      double a[3], b[3];
      for (int d = 0; d < 3; ++d)
      {
        a[d] = p[(k + 1) % 3][d] - p[k][d];
        b[d] = p[(k + 2) % 3][d] - p[k][d];
      }
      smallest =
        std::min(smallest, vtkMath::DegreesFromRadians(vtkMath::AngleBetweenVectors(a, b)));
    }
  }
  return smallest;
}

// The normals are unit and agree with the triangles' orientation.
void CheckNormals(vtkPolyData* surface, const std::string& name)
{
  vtkDataArray* normals = surface->GetPointData()->GetNormals();
  Check(normals && normals->GetNumberOfTuples() == surface->GetNumberOfPoints(),
    name + ": no point normals");
  if (!normals)
  {
    return;
  }
  double worst = 0.0;
  for (vtkIdType i = 0; i < surface->GetNumberOfPoints(); ++i)
  {
    worst = std::max(worst, std::abs(vtkMath::Norm(normals->GetTuple3(i)) - 1.0));
  }
  Check(worst < 1e-5, name + ": a normal is not unit (" + Text(worst) + ")");
  vtkIdType against = 0;
  for (const auto& t : btftest::Triangles(surface))
  {
    double p[3][3], a[3], b[3], c[3], n[3];
    for (int k = 0; k < 3; ++k)
    {
      surface->GetPoint(t[k], p[k]);
    }
    for (int d = 0; d < 3; ++d)
    {
      a[d] = p[1][d] - p[0][d];
      b[d] = p[2][d] - p[0][d];
    }
    vtkMath::Cross(a, b, c);
    normals->GetTuple(t[0], n);
    against += vtkMath::Dot(c, n) < 0.0 ? 1 : 0;
  }
  Check(
    against == 0, name + ": " + std::to_string(against) + " triangles face against the normals");
}

bool Retile(vtkBTFRetile* retile, vtkPolyData* input, vtkTest::ErrorObserver* catcher)
{
  retile->SetInputData(input);
  return btftest::Run(retile, catcher);
}

// The metrics the filter reports against the same measures taken here.
void CheckMetrics(vtkBTFRetile* retile, vtkPolyData* input, const std::string& name)
{
  vtkPolyData* out = retile->GetOutput();
  Check(btftest::SurfaceProblem(out).empty(), name + ": " + btftest::SurfaceProblem(out));
  Check(btftest::FieldValue(out, vtkBTFRetile::VERTEX_COUNT()) == out->GetNumberOfPoints(),
    name + ": RetileVertexCount is not the output's");
  const double angle = MinimumAngle(out);
  Check(std::abs(btftest::FieldValue(out, vtkBTFRetile::MINIMUM_ANGLE()) - angle) < 1e-6,
    name + ": RetileMinimumAngle is not " + Text(angle));
  Check(btftest::FieldValue(out, vtkBTFRetile::HAUSDORFF_DISTANCE()) < 0.001,
    name + ": Hausdorff distance " + Text(btftest::FieldValue(out, "RetileHausdorffDistance")));
  const double areaIn = btftest::Area(input), areaOut = btftest::Area(out);
  Check(std::abs(areaOut / areaIn - 1.0) < 0.005,
    name + ": the area went from " + Text(areaIn) + " to " + Text(areaOut));
  vtkNew<vtkBTFCleanSurface> clean;
  clean->SetInputData(input);
  clean->Update();
  Check(btftest::EulerCharacteristic(out) == btftest::EulerCharacteristic(clean->GetOutput()),
    name + ": the Euler characteristic changed");
  CheckNormals(out, name);
}
}

int TestBTFRetile(int, char*[])
{
  vtkNew<vtkBTFRetile> retile;
  vtkNew<vtkTest::ErrorObserver> catcher;
  bool ok = false;

  // The quadric patch to a vertex count: points on z = x^2 / 2 + y^2 / 4
  // (the input's facets are within 2e-4 of it), borders on the square.
  {
    auto patch = btftest::QuadricPatch(64);
    retile->SetTargetNumberOfVertices(3000);
    ok = Retile(retile, patch, catcher);
    Check(ok, "the quadric patch was refused: " + catcher->GetErrorMessage());
    vtkPolyData* out = retile->GetOutput();
    const double count = static_cast<double>(out->GetNumberOfPoints());
    Check(std::abs(count / 3000.0 - 1.0) < 0.05,
      "the quadric patch has " + Text(count) + " vertices, asked for 3000");
    Check(MinimumAngle(out) > 20.0, "quadric: minimum angle " + Text(MinimumAngle(out)));
    CheckMetrics(retile, patch, "quadric");
    double offSurface = 0.0, upward = 1.0;
    for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
    {
      double p[3];
      out->GetPoint(i, p);
      offSurface = std::max(offSurface, std::abs(p[2] - 0.5 * p[0] * p[0] - 0.25 * p[1] * p[1]));
      upward = std::min(upward, out->GetPointData()->GetNormals()->GetComponent(i, 2));
    }
    Check(offSurface < 2e-4, "quadric: a vertex is " + Text(offSurface) + " off the surface");
    Check(upward > 0.0, "quadric: a normal points down");
    std::vector<std::pair<vtkIdType, vtkIdType>> border;
    std::size_t loops = 0;
    btftest::Borders(out, border, loops);
    double offBorder = 0.0;
    for (const auto& e : border)
    {
      for (vtkIdType v : { e.first, e.second })
      {
        double p[3];
        out->GetPoint(v, p);
        offBorder = std::max(offBorder, 1.0 - std::max(std::abs(p[0]), std::abs(p[1])));
      }
    }
    Check(loops == 1 && offBorder < 1e-12,
      "quadric: " + std::to_string(loops) + " border loops, a border vertex " + Text(offBorder) +
        " inside the square");

    // ProtectBorders: every input border vertex stays.
    retile->ProtectBordersOn();
    ok = Retile(retile, patch, catcher);
    Check(ok, "the protected quadric was refused: " + catcher->GetErrorMessage());
    std::set<std::vector<double>> kept;
    for (vtkIdType i = 0; i < retile->GetOutput()->GetNumberOfPoints(); ++i)
    {
      double p[3];
      retile->GetOutput()->GetPoint(i, p);
      kept.insert({ p[0], p[1], p[2] });
    }
    btftest::Borders(patch, border, loops);
    std::size_t lost = 0;
    for (const auto& e : border)
    {
      double p[3];
      patch->GetPoint(e.first, p);
      lost += kept.count({ p[0], p[1], p[2] }) ? 0 : 1;
    }
    Check(lost == 0, "ProtectBorders lost " + std::to_string(lost) + " border vertices");
    retile->ProtectBordersOff();
  }

  // The torus to an edge length: a closed surface of Euler characteristic 0
  // with edges near the target.
  {
    auto torus = btftest::Torus(120, 60);
    retile->SetTargetEdgeLength(0.07);
    ok = Retile(retile, torus, catcher);
    Check(ok, "the torus was refused: " + catcher->GetErrorMessage());
    vtkPolyData* out = retile->GetOutput();
    const double mean = btftest::FieldValue(out, vtkBTFRetile::MEAN_EDGE_LENGTH());
    Check(std::abs(mean / 0.07 - 1.0) < 0.15, "torus: mean edge length " + Text(mean));
    Check(btftest::FieldValue(out, vtkBTFRetile::EDGE_LENGTH_SPREAD(), 0) < 0.25 &&
        btftest::FieldValue(out, vtkBTFRetile::EDGE_LENGTH_SPREAD(), 1) > 0.3 &&
        btftest::FieldValue(out, vtkBTFRetile::EDGE_LENGTH_SPREAD(), 2) < 2.0,
      "torus: edge lengths too spread");
    Check(MinimumAngle(out) > 25.0, "torus: minimum angle " + Text(MinimumAngle(out)));
    double offSurface = 0.0;
    for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
    {
      double p[3];
      out->GetPoint(i, p);
      const double ring = std::sqrt(p[0] * p[0] + p[1] * p[1]) - 1.0;
      offSurface = std::max(offSurface, std::abs(std::sqrt(ring * ring + p[2] * p[2]) - 0.5));
    }
    Check(offSurface < 2e-3, "torus: a vertex is " + Text(offSurface) + " off the torus");
    CheckMetrics(retile, torus, "torus");
    retile->SetTargetEdgeLength(0.0);
  }

  // A sphere: vertices on it (within the input's facets), normals outward.
  {
    const double radius = 2.0;
    auto sphere = btftest::Sphere(radius, 64);
    retile->SetTargetNumberOfVertices(2000);
    ok = Retile(retile, sphere, catcher);
    Check(ok, "the sphere was refused: " + catcher->GetErrorMessage());
    vtkPolyData* out = retile->GetOutput();
    Check(std::abs(out->GetNumberOfPoints() / 2000.0 - 1.0) < 0.05, "sphere: vertex count");
    double inside = 0.0, outside = 0.0, outward = 1.0;
    for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
    {
      double p[3], n[3];
      out->GetPoint(i, p);
      out->GetPointData()->GetNormals()->GetTuple(i, n);
      const double r = vtkMath::Norm(p);
      inside = std::max(inside, radius - r);
      outside = std::max(outside, r - radius);
      outward = std::min(outward, vtkMath::Dot(p, n) / r);
    }
    const double chord = 1.0 - std::cos(2.0 * vtkMath::Pi() / 64);
    Check(inside < radius * chord && outside < 1e-9,
      "sphere: vertices from " + Text(inside) + " inside to " + Text(outside) + " outside");
    Check(outward > 0.99, "sphere: a normal is " + Text(outward) + " from outward");
    CheckMetrics(retile, sphere, "sphere");

    // Too few vertices for its shape: refused for the Hausdorff distance.
    retile->SetTargetNumberOfVertices(30);
    ExpectRefusal(retile, sphere, "Hausdorff distance");
    retile->SetTargetNumberOfVertices(2000);
  }

  // Sharp edges: a cube keeps its edges and corners with FeatureAngle,
  // and is refused without (its edges rounded off).
  {
    vtkNew<vtkCubeSource> cubeSource;
    cubeSource->Update();
    vtkPolyData* cube = cubeSource->GetOutput();
    retile->SetTargetEdgeLength(0.05);
    ExpectRefusal(retile, cube, "Hausdorff distance");
    retile->SetFeatureAngle(45.0);
    ok = Retile(retile, cube, catcher);
    Check(ok, "the cube with features was refused: " + catcher->GetErrorMessage());
    vtkPolyData* out = retile->GetOutput();
    double off = 0.0;
    int corners = 0;
    for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
    {
      double p[3];
      out->GetPoint(i, p);
      off =
        std::max(off, std::abs(0.5 - std::max({ std::abs(p[0]), std::abs(p[1]), std::abs(p[2]) })));
      corners += std::abs(p[0]) == 0.5 && std::abs(p[1]) == 0.5 && std::abs(p[2]) == 0.5 ? 1 : 0;
    }
    Check(off < 1e-12 && corners == 8,
      "cube: a vertex " + Text(off) + " off the cube, " + std::to_string(corners) +
        " corners kept");
    Check(btftest::FieldValue(out, vtkBTFRetile::HAUSDORFF_DISTANCE()) < 1e-9,
      "cube: Hausdorff distance " + Text(btftest::FieldValue(out, "RetileHausdorffDistance")));
    retile->SetFeatureAngle(0.0);
    retile->SetTargetEdgeLength(0.0);
  }

  // An open mesh of libcgal-demo with holes keeps its holes.
  if (auto holes = btftest::ReadOFF(btftest::CGALMesh("holes.off")))
  {
    retile->SetTargetNumberOfVertices(10000);
    ok = Retile(retile, holes, catcher);
    Check(ok, "holes.off was refused: " + catcher->GetErrorMessage());
    std::vector<std::pair<vtkIdType, vtkIdType>> border;
    std::size_t before = 0, after = 0;
    btftest::Borders(holes, border, before);
    btftest::Borders(retile->GetOutput(), border, after);
    Check(before > 1 && after == before,
      "holes.off: " + std::to_string(before) + " border loops became " + std::to_string(after));
    CheckMetrics(retile, holes, "holes.off");
  }
  else
  {
    Check(false, "holes.off could not be read");
  }

  // An abort leaves an empty output.
  {
    vtkNew<vtkCallbackCommand> abort;
    abort->SetCallback([](vtkObject* caller, unsigned long, void*, void*)
      { static_cast<vtkAlgorithm*>(caller)->SetAbortExecute(1); });
    const unsigned long tag = retile->AddObserver(vtkCommand::ProgressEvent, abort);
    Retile(retile, btftest::Sphere(1.0, 32), catcher);
    retile->RemoveObserver(tag);
    retile->SetAbortExecute(0);
    Check(retile->GetOutput()->GetNumberOfPoints() == 0, "an aborted retiling left an output");
  }

  // Bad requests and inputs.
  auto sphere = btftest::Sphere(1.0, 16);
  retile->SetTargetEdgeLength(-1.0);
  ExpectRefusal(retile, sphere, "TargetEdgeLength");
  retile->SetTargetEdgeLength(1e-5);
  ExpectRefusal(retile, sphere, "would give about");
  retile->SetTargetEdgeLength(0.0);
  retile->SetTargetNumberOfVertices(2);
  ExpectRefusal(retile, sphere, "TargetNumberOfVertices");
  retile->SetTargetNumberOfVertices(1000);
  retile->SetNumberOfIterations(0);
  ExpectRefusal(retile, sphere, "NumberOfIterations");
  retile->SetNumberOfIterations(3);
  retile->SetMaximumHausdorffDistance(0.0);
  ExpectRefusal(retile, sphere, "MaximumHausdorffDistance");
  retile->SetMaximumHausdorffDistance(0.001);
  ExpectRefusal(retile, vtkNew<vtkPolyData>(), "empty");
  {
    // A third triangle on an edge of the sphere: the message of
    // vtkBTFCleanSurface.
    vtkNew<vtkPolyData> fin;
    fin->DeepCopy(sphere);
    const auto first = btftest::Triangles(sphere)[0];
    const vtkIdType third[3] = { first[0], first[1], fin->GetPoints()->InsertNextPoint(5, 5, 5) };
    fin->GetPolys()->InsertNextCell(3, third);
    ExpectRefusal(retile, fin, "1 non-manifold edges");
  }
  return btftest::Failures() == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
