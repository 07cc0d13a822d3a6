// BTF frames on surfaces: on the quadric patch, analytic normals, unit
// tangents orthogonal to them along dP/du, bitangents along the second
// texture coordinate and scaled texture coordinates; on a torus and an
// ellipsoid, unit orthonormal frames without NaN; on broken meshes
// (degenerate triangles, constant texture coordinates, quads), fallbacks
// and no NaN; bad input fails.
#include "BTFSourcesTestUtilities.h"
#include "vtkBTFParametricQuadricPatch.h"
#include "vtkBTFSurfaceFrames.h"
#include "vtkCellArray.h"
#include "vtkParametricEllipsoid.h"
#include "vtkParametricFunctionSource.h"
#include "vtkParametricTorus.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <cmath>
#include <iostream>

namespace
{
double Dot(const double a[3], const double b[3])
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

// Unit, orthonormal, finite frames; B = +-N x T.
bool CheckFrames(vtkPolyData* mesh, const char* what)
{
  vtkDataArray* normals = mesh->GetPointData()->GetNormals();
  vtkDataArray* tangents = mesh->GetPointData()->GetTangents();
  vtkDataArray* bitangents = mesh->GetPointData()->GetArray("Bitangents");
  if (!normals || !tangents || !bitangents ||
    normals->GetNumberOfTuples() != mesh->GetNumberOfPoints() ||
    tangents->GetNumberOfTuples() != mesh->GetNumberOfPoints())
  {
    std::cerr << what << ": missing Normals, Tangents or Bitangents\n";
    return false;
  }
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    double n[3], t[3], b[3];
    normals->GetTuple(i, n);
    tangents->GetTuple(i, t);
    bitangents->GetTuple(i, b);
    const double c[3] = { n[1] * t[2] - n[2] * t[1], n[2] * t[0] - n[0] * t[2],
      n[0] * t[1] - n[1] * t[0] };
    const bool finite = std::isfinite(Dot(n, n) + Dot(t, t) + Dot(b, b));
    if (!finite || std::abs(Dot(n, n) - 1.0) > 1e-5 || std::abs(Dot(t, t) - 1.0) > 1e-5 ||
      std::abs(Dot(n, t)) > 1e-5 || std::abs(std::abs(Dot(b, c)) - 1.0) > 1e-5)
    {
      std::cerr << what << ": point " << i << " has no unit orthonormal frame: n (" << n[0] << ", "
                << n[1] << ", " << n[2] << ") t (" << t[0] << ", " << t[1] << ", " << t[2] << ")\n";
      return false;
    }
  }
  return true;
}

bool Quadric(bool sourceNormals)
{
  const double A = 0.6, B = 0.35, tiling = 3.0;
  vtkNew<vtkBTFParametricQuadricPatch> patch;
  patch->SetA(A);
  patch->SetB(B);
  vtkNew<vtkParametricFunctionSource> source;
  source->SetParametricFunction(patch);
  source->SetUResolution(40);
  source->SetVResolution(40);
  source->GenerateTextureCoordinatesOn();
  source->SetGenerateNormals(sourceNormals);
  vtkNew<vtkBTFSurfaceFrames> frames;
  frames->SetInputConnection(source->GetOutputPort());
  frames->SetTilingFactor(tiling);
  if (!btftest::Run(frames))
  {
    std::cerr << "frames of the quadric failed\n";
    return false;
  }
  source->Update();
  vtkPolyData* in = source->GetOutput();
  vtkPolyData* out = frames->GetOutput();
  const char* what = sourceNormals ? "quadric" : "quadric, vtkPolyDataNormals";
  bool ok = CheckFrames(out, what);
  // Analytic with the source's normals; from the triangles otherwise.
  const double normalTolerance = sourceNormals ? 1e-6 : 0.02;
  double worstN = 0.0, worstT = 0.0;
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    double p[3], n[3], t[3], b[3], tc[2], tcIn[2];
    out->GetPoint(i, p);
    out->GetPointData()->GetNormals()->GetTuple(i, n);
    out->GetPointData()->GetTangents()->GetTuple(i, t);
    out->GetPointData()->GetArray("Bitangents")->GetTuple(i, b);
    out->GetPointData()->GetTCoords()->GetTuple(i, tc);
    in->GetPointData()->GetTCoords()->GetTuple(i, tcIn);
    double a[3] = { -2 * A * p[0], -2 * B * p[1], 1.0 };
    const double an = std::sqrt(Dot(a, a));
    double du[3] = { 1.0, 0.0, 2 * A * p[0] };
    const double dun = std::sqrt(Dot(du, du));
    for (int k = 0; k < 3; ++k)
    {
      worstN = std::max(worstN, std::abs(n[k] - a[k] / an));
      worstT = std::max(worstT, std::abs(t[k] - du[k] / dun));
    }
    // VTK's second texture coordinate runs against v: B points to -y.
    if (tc[0] != static_cast<float>(tiling * tcIn[0]) ||
      tc[1] != static_cast<float>(tiling * tcIn[1]) || !(b[1] < -0.5))
    {
      std::cerr << what << ": point " << i << " has wrong texture coordinates or bitangent\n";
      ok = false;
      break;
    }
  }
  std::cout << what << ": worst normal error " << worstN << ", worst tangent error " << worstT
            << "\n";
  // The tangent is the mesh's finite difference of P along u.
  if (worstN > normalTolerance || worstT > 0.02)
  {
    std::cerr << what << ": normals or tangents off the analytic ones\n";
    ok = false;
  }
  if (frames->GetNumberOfFallbackTangents() != 0 || frames->GetNumberOfRepairedTangents() != 0)
  {
    std::cerr << what << ": a smooth patch needed fallback tangents\n";
    ok = false;
  }
  return ok;
}

bool Closed(vtkParametricFunction* function, const char* what)
{
  vtkNew<vtkParametricFunctionSource> source;
  source->SetParametricFunction(function);
  source->SetUResolution(24);
  source->SetVResolution(24);
  source->GenerateTextureCoordinatesOn();
  vtkNew<vtkBTFSurfaceFrames> frames;
  frames->SetInputConnection(source->GetOutputPort());
  frames->SetTilingFactor(4.0);
  if (!btftest::Run(frames))
  {
    std::cerr << what << ": failed\n";
    return false;
  }
  std::cout << what << ": " << frames->GetNumberOfDegenerateTriangles() << " degenerate triangles, "
            << frames->GetNumberOfRepairedTangents() << " repaired and "
            << frames->GetNumberOfFallbackTangents() << " fallback tangents\n";
  return CheckFrames(frames->GetOutput(), what);
}

// Four triangles and a quad: a good one, one with constant texture
// coordinates, one with collinear points, and the quad; point 6 is only on
// the bad triangles.
bool Broken()
{
  vtkNew<vtkPoints> points;
  const double xyz[][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 2, 0, 0 }, { 3, 0, 0 },
    { 4, 0, 0 }, { 5, 1, 0 }, { 0, 2, 0 }, { 1, 2, 0 }, { 1, 3, 0 }, { 0, 3, 0 } };
  for (const auto& p : xyz)
  {
    points->InsertNextPoint(p);
  }
  vtkNew<vtkFloatArray> tcoords;
  tcoords->SetName("UV");
  tcoords->SetNumberOfComponents(2);
  const double uv[][2] = { { 0, 0 }, { 1, 0 }, { 0, 1 }, { 0.5, 0.5 }, { 0.5, 0.5 }, { 0.5, 0.5 },
    { 0.5, 0.5 }, { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 } };
  for (const auto& t : uv)
  {
    tcoords->InsertNextTuple(t);
  }
  vtkNew<vtkCellArray> polys;
  const vtkIdType good[] = { 0, 1, 2 }, constant[] = { 3, 5, 6 }, collinear[] = { 3, 4, 5 },
                  quad[] = { 7, 8, 9, 10 };
  polys->InsertNextCell(3, good);
  polys->InsertNextCell(3, constant);
  polys->InsertNextCell(3, collinear);
  polys->InsertNextCell(4, quad);
  vtkNew<vtkPolyData> mesh;
  mesh->SetPoints(points);
  mesh->SetPolys(polys);
  mesh->GetPointData()->SetTCoords(tcoords);
  vtkNew<vtkBTFSurfaceFrames> frames;
  frames->SetInputData(mesh);
  vtkNew<vtkTest::ErrorObserver> catcher;
  if (!btftest::Run(frames, catcher))
  {
    std::cerr << "the broken mesh failed: " << catcher->GetErrorMessage() << "\n";
    return false;
  }
  vtkPolyData* out = frames->GetOutput();
  bool ok = CheckFrames(out, "broken mesh");
  std::cout << "broken mesh: " << frames->GetNumberOfDegenerateTriangles()
            << " degenerate triangles, " << frames->GetNumberOfRepairedTangents()
            << " repaired and " << frames->GetNumberOfFallbackTangents() << " fallback tangents, "
            << out->GetNumberOfPolys() << " triangles\n";
  if (frames->GetNumberOfDegenerateTriangles() != 2 || frames->GetNumberOfFallbackTangents() < 1 ||
    out->GetNumberOfPolys() != 5)
  {
    std::cerr << "broken mesh: the degenerate triangles were not detected\n";
    ok = false;
  }
  // The good triangle's tangent is +x (u grows along x); the quad's too.
  for (vtkIdType i : { 0, 1, 2, 7, 8, 9, 10 })
  {
    double t[3];
    out->GetPointData()->GetTangents()->GetTuple(i, t);
    if (std::abs(t[0] - 1.0) > 1e-6)
    {
      std::cerr << "broken mesh: tangent of point " << i << " is not +x\n";
      ok = false;
    }
  }
  return ok;
}

bool BadInput()
{
  bool ok = true;
  vtkNew<vtkBTFParametricQuadricPatch> patch;
  vtkNew<vtkParametricFunctionSource> source;
  source->SetParametricFunction(patch);
  vtkNew<vtkBTFSurfaceFrames> frames;
  frames->SetInputConnection(source->GetOutputPort());
  vtkNew<vtkTest::ErrorObserver> catcher;
  // Texture coordinates are off by default.
  if (btftest::Run(frames, catcher) ||
    catcher->GetErrorMessage().find("texture coordinates") == std::string::npos)
  {
    std::cerr << "a mesh without texture coordinates was accepted\n";
    ok = false;
  }
  source->GenerateTextureCoordinatesOn();
  for (double tiling : { 0.0, -2.0, std::nan("") })
  {
    frames->SetTilingFactor(tiling);
    if (btftest::Run(frames, catcher) ||
      catcher->GetErrorMessage().find("TilingFactor") == std::string::npos)
    {
      std::cerr << "TilingFactor " << tiling << " was accepted\n";
      ok = false;
    }
  }
  frames->SetTilingFactor(1.0);
  if (!btftest::Run(frames, catcher))
  {
    std::cerr << "the fixed input failed\n";
    ok = false;
  }
  vtkNew<vtkPolyData> empty;
  frames->SetInputData(empty);
  if (btftest::Run(frames, catcher))
  {
    std::cerr << "an empty mesh was accepted\n";
    ok = false;
  }
  return ok;
}
}

int TestBTFSurfaceFrames(int, char*[])
{
  bool ok = Quadric(true);
  ok &= Quadric(false);
  vtkNew<vtkParametricTorus> torus;
  ok &= Closed(torus, "torus");
  vtkNew<vtkParametricEllipsoid> sphere;
  ok &= Closed(sphere, "sphere");
  ok &= Broken();
  ok &= BadInput();
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
