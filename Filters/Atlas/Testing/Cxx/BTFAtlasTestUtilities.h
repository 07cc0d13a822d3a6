// Fixtures of the Atlas tests: atlases whose charts and texture coordinates
// are known, built from a grid of cells cut into two charts, and the torus
// with its ring field that the orientation and rendering tests use.
#ifndef BTFAtlasTestUtilities_h
#define BTFAtlasTestUtilities_h

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkFloatArray.h"
#include "vtkIntArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <cmath>
#include <functional>

namespace btfatlastest
{
// The point of parameters (s, t) in [0, 1]^2.
using Position = std::function<void(double s, double t, double p[3])>;
// The texture coordinates of parameters (s, t) in chart 0 (s <= 1/2) or 1.
using Mapping = std::function<void(double s, double t, int chart, double uv[2])>;

// The triangles of a grid of (columns + 1) x (rows + 1) points numbered
// row by row from first: two a cell, cut along the diagonal from the cell's
// first point; returns how many it added.
inline vtkIdType AddGridTriangles(vtkCellArray* polys, vtkIdType first, int columns, int rows)
{
  for (int j = 0; j < rows; ++j)
  {
    for (int i = 0; i < columns; ++i)
    {
      const vtkIdType p = first + j * (columns + 1) + i;
      const vtkIdType a[3] = { p, p + 1, p + columns + 2 };
      const vtkIdType b[3] = { p, p + columns + 2, p + columns + 1 };
      polys->InsertNextCell(3, a);
      polys->InsertNextCell(3, b);
    }
  }
  return 2 * static_cast<vtkIdType>(columns) * rows;
}

// A grid of nu x nv cells over the parameters [0, 1]^2, two triangles a
// cell, cut at s = 1/2 into two charts: each chart has its own points (the
// points along the cut duplicated), texture coordinates `TCoords` (the
// active TCoords) by mapping, and, with chartIds, the cell array `ChartId`.
inline vtkSmartPointer<vtkPolyData> TwoChartGrid(
  int nu, int nv, const Position& position, const Mapping& mapping, bool chartIds = true)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkFloatArray> tcoords;
  tcoords->SetName("TCoords");
  tcoords->SetNumberOfComponents(2);
  vtkNew<vtkCellArray> polys;
  vtkNew<vtkIntArray> ids;
  ids->SetName("ChartId");
  const int half = nu / 2;
  for (int chart = 0; chart < 2; ++chart)
  {
    const vtkIdType first = points->GetNumberOfPoints();
    for (int j = 0; j <= nv; ++j)
    {
      for (int i = 0; i <= half; ++i)
      {
        const double s = static_cast<double>(chart * half + i) / nu,
                     t = static_cast<double>(j) / nv;
        double p[3], uv[2];
        position(s, t, p);
        points->InsertNextPoint(p);
        mapping(s, t, chart, uv);
        tcoords->InsertNextTuple(uv);
      }
    }
    for (vtkIdType k = AddGridTriangles(polys, first, half, nv); k > 0; --k)
    {
      ids->InsertNextValue(chart);
    }
  }
  auto atlas = vtkSmartPointer<vtkPolyData>::New();
  atlas->SetPoints(points);
  atlas->SetPolys(polys);
  atlas->GetPointData()->SetTCoords(tcoords);
  if (chartIds)
  {
    atlas->GetCellData()->AddArray(ids);
  }
  return atlas;
}

// The torus of radii TorusR (ring) and Torusr (tube) at angles (u, v): its
// point, its normal, and the field along the ring, T = (-sin u, cos u, 0),
// as functions of a point on it.
constexpr double TorusR = 1.0, Torusr = 0.35;

inline void TorusPoint(double u, double v, double p[3])
{
  p[0] = (TorusR + Torusr * std::cos(v)) * std::cos(u);
  p[1] = (TorusR + Torusr * std::cos(v)) * std::sin(u);
  p[2] = Torusr * std::sin(v);
}

inline void TorusField(const double p[3], double t[3])
{
  const double u = std::atan2(p[1], p[0]);
  t[0] = -std::sin(u);
  t[1] = std::cos(u);
  t[2] = 0.0;
}

inline void TorusNormal(const double p[3], double n[3])
{
  const double u = std::atan2(p[1], p[0]);
  const double c[3] = { TorusR * std::cos(u), TorusR * std::sin(u), 0.0 };
  for (int k = 0; k < 3; ++k)
  {
    n[k] = p[k] - c[k];
  }
  vtkMath::Normalize(n);
}

// A torus of nu x nv cells cut into two charts, u in [0, pi] and [pi, 2 pi]
// (the seams at u = 0, pi and v = 0 duplicated), scaled by scale, with
// texture coordinates (u, v) / 2 pi in the first chart and turned by 90
// degrees in the second: (v / 4 pi, 3 / 2 - u / 2 pi).
inline vtkSmartPointer<vtkPolyData> TwoChartTorus(
  int nu, int nv, double scale = 1.0, bool chartIds = false)
{
  return TwoChartGrid(
    nu, nv,
    [scale](double s, double t, double p[3])
    {
      TorusPoint(2 * vtkMath::Pi() * s, 2 * vtkMath::Pi() * t, p);
      for (int k = 0; k < 3; ++k)
      {
        p[k] *= scale;
      }
    },
    [](double s, double t, int chart, double uv[2])
    {
      uv[0] = chart == 0 ? s : 0.5 * t;
      uv[1] = chart == 0 ? 0.5 * t : 1.5 - s;
    },
    chartIds);
}

inline double Degrees(const double a[3], const double b[3])
{
  return vtkMath::DegreesFromRadians(std::acos(std::max(-1.0, std::min(1.0, vtkMath::Dot(a, b)))));
}
}

#endif
