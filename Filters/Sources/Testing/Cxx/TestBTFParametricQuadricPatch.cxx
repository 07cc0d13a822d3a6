// The quadric patch z = A x^2 + B y^2: points, derivatives (against finite
// differences), and the vtkParametricFunctionSource output: analytic
// normals, triangles wound with them, texture coordinates growing with u.
#include "vtkBTFParametricQuadricPatch.h"
#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkParametricFunctionSource.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include <cmath>
#include <iostream>

int TestBTFParametricQuadricPatch(int, char*[])
{
  vtkNew<vtkBTFParametricQuadricPatch> patch;
  patch->SetA(0.7);
  patch->SetB(-0.3);
  bool ok = patch->GetDimension() == 2 && patch->GetMinimumU() == -1.0 &&
    patch->GetMaximumU() == 1.0 && patch->GetMinimumV() == -1.0 && patch->GetMaximumV() == 1.0;
  if (!ok)
  {
    std::cerr << "wrong dimension or parameter range\n";
  }
  const double h = 1e-6;
  for (double u : { -1.0, -0.3, 0.0, 0.5, 1.0 })
  {
    for (double v : { -1.0, 0.2, 0.9 })
    {
      double uvw[3] = { u, v, 0.0 }, p[3], d[9];
      patch->Evaluate(uvw, p, d);
      if (p[0] != u || p[1] != v || std::abs(p[2] - (0.7 * u * u - 0.3 * v * v)) > 1e-15 ||
        patch->EvaluateScalar(uvw, p, d) != p[2])
      {
        std::cerr << "wrong point at (" << u << ", " << v << ")\n";
        ok = false;
      }
      for (int axis = 0; axis < 2; ++axis)
      {
        double a[3] = { u, v, 0.0 }, b[3] = { u, v, 0.0 }, pa[3], pb[3], unused[9];
        a[axis] -= h;
        b[axis] += h;
        patch->Evaluate(a, pa, unused);
        patch->Evaluate(b, pb, unused);
        for (int k = 0; k < 3; ++k)
        {
          if (std::abs((pb[k] - pa[k]) / (2 * h) - d[3 * axis + k]) > 1e-7)
          {
            std::cerr << "derivative " << axis << " component " << k << " wrong at (" << u << ", "
                      << v << ")\n";
            ok = false;
          }
        }
      }
    }
  }

  vtkNew<vtkParametricFunctionSource> source;
  source->SetParametricFunction(patch);
  source->SetUResolution(12);
  source->SetVResolution(9);
  source->GenerateTextureCoordinatesOn();
  source->Update();
  vtkPolyData* mesh = source->GetOutput();
  vtkDataArray* normals = mesh->GetPointData()->GetNormals();
  vtkDataArray* tcoords = mesh->GetPointData()->GetTCoords();
  if (!normals || !tcoords || mesh->GetNumberOfPoints() != 12 * 9)
  {
    std::cerr << "the source gave no normals or texture coordinates\n";
    return EXIT_FAILURE;
  }
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    double p[3], n[3], tc[2];
    mesh->GetPoint(i, p);
    normals->GetTuple(i, n);
    tcoords->GetTuple(i, tc);
    double a[3] = { -2 * 0.7 * p[0], 2 * 0.3 * p[1], 1.0 };
    const double an = std::sqrt(a[0] * a[0] + a[1] * a[1] + 1.0);
    const double nn = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    for (int k = 0; k < 3; ++k)
    {
      if (std::abs(n[k] / nn - a[k] / an) > 1e-6)
      {
        std::cerr << "normal " << i << " is not normalize(-2Ax, -2By, 1)\n";
        ok = false;
        break;
      }
    }
    if (std::abs(tc[0] - 0.5 * (p[0] + 1.0)) > 1e-6)
    {
      std::cerr << "texture coordinate s of point " << i << " is not (u + 1) / 2\n";
      ok = false;
    }
  }
  // Triangles are wound counter-clockwise seen along the normals.
  vtkCellArray* polys = mesh->GetPolys();
  polys->InitTraversal();
  vtkIdType npts;
  const vtkIdType* ids;
  int wrong = 0;
  while (polys->GetNextCell(npts, ids))
  {
    double p0[3], p1[3], p2[3], n[3];
    mesh->GetPoint(ids[0], p0);
    mesh->GetPoint(ids[1], p1);
    mesh->GetPoint(ids[2], p2);
    normals->GetTuple(ids[0], n);
    const double e1[3] = { p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2] };
    const double e2[3] = { p2[0] - p0[0], p2[1] - p0[1], p2[2] - p0[2] };
    const double c[3] = { e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
      e1[0] * e2[1] - e1[1] * e2[0] };
    wrong += (c[0] * n[0] + c[1] * n[1] + c[2] * n[2] <= 0.0) ? 1 : 0;
  }
  if (wrong)
  {
    std::cerr << wrong << " triangles are wound against the normals\n";
    ok = false;
  }
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
