// Private helpers of the Atlas filters: the triangles of a vtkPolyData, a
// CGAL AABB tree over them, barycentric coordinates, and one-value field
// data arrays for their measurements.
#ifndef BTFTriangleTree_h
#define BTFTriangleTree_h

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <array>
#include <cmath>
#include <string>
#include <vector>

namespace btfatlas
{
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Triangle = Kernel::Triangle_3;
using TriangleIterator = std::vector<Triangle>::const_iterator;
using Primitive = CGAL::AABB_triangle_primitive<Kernel, TriangleIterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;

// The triangles of a surface's polygons: their point ids, their cell ids in
// the polydata (verts and lines come first) and their CGAL triangles.
struct TriangleSet
{
  std::vector<std::array<vtkIdType, 3>> Ids;
  std::vector<vtkIdType> CellIds;
  std::vector<Triangle> Triangles;
};

// Fills set from the polygons of surface; false with a one-line reason when
// a polygon is not a triangle or there are no triangles.
inline bool CollectTriangles(vtkPolyData* surface, TriangleSet& set, std::string& error)
{
  set = TriangleSet();
  vtkCellArray* polys = surface->GetPolys();
  if (!polys || polys->GetNumberOfCells() == 0 || !surface->GetPoints())
  {
    error = "has no triangles";
    return false;
  }
  const vtkIdType first = surface->GetNumberOfVerts() + surface->GetNumberOfLines();
  vtkPoints* points = surface->GetPoints();
  auto it = vtk::TakeSmartPointer(polys->NewIterator());
  vtkIdType cell = first;
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell(), ++cell)
  {
    vtkIdType n;
    const vtkIdType* ids;
    it->GetCurrentCell(n, ids);
    if (n != 3)
    {
      error = "has a polygon of " + std::to_string(n) + " points (cell " + std::to_string(cell) +
        "); triangles only";
      return false;
    }
    double p[3][3];
    for (int k = 0; k < 3; ++k)
    {
      points->GetPoint(ids[k], p[k]);
    }
    set.Ids.push_back({ ids[0], ids[1], ids[2] });
    set.CellIds.push_back(cell);
    set.Triangles.emplace_back(Point(p[0][0], p[0][1], p[0][2]), Point(p[1][0], p[1][1], p[1][2]),
      Point(p[2][0], p[2][1], p[2][2]));
  }
  return true;
}

// Barycentric coordinates w of the projection of p onto the plane of the
// triangle (a, b, c), not clamped to the triangle; false when the triangle
// is degenerate.
inline bool PlaneBarycentric(
  const double a[3], const double b[3], const double c[3], const double p[3], double w[3])
{
  double e1[3], e2[3], d[3];
  for (int k = 0; k < 3; ++k)
  {
    e1[k] = b[k] - a[k];
    e2[k] = c[k] - a[k];
    d[k] = p[k] - a[k];
  }
  const double g11 = e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2];
  const double g12 = e1[0] * e2[0] + e1[1] * e2[1] + e1[2] * e2[2];
  const double g22 = e2[0] * e2[0] + e2[1] * e2[1] + e2[2] * e2[2];
  const double det = g11 * g22 - g12 * g12;
  if (!(det > 1e-24 * g11 * g22) || det <= 0.0)
  {
    return false;
  }
  const double r1 = d[0] * e1[0] + d[1] * e1[1] + d[2] * e1[2];
  const double r2 = d[0] * e2[0] + d[1] * e2[1] + d[2] * e2[2];
  w[1] = (g22 * r1 - g12 * r2) / det;
  w[2] = (g11 * r2 - g12 * r1) / det;
  w[0] = 1.0 - w[1] - w[2];
  return true;
}

// The corners of triangle t of set as doubles.
inline void Corners(const TriangleSet& set, std::size_t t, double corners[3][3])
{
  for (int k = 0; k < 3; ++k)
  {
    const Point& q = set.Triangles[t].vertex(k);
    corners[k][0] = q.x();
    corners[k][1] = q.y();
    corners[k][2] = q.z();
  }
}

// The closest point of the tree's surface to p: its triangle (index into
// set) and distance; the barycentric coordinates of the closest point in w
// (the plane's, so in [0, 1] up to rounding; the corner nearest to it for a
// degenerate triangle).
inline std::size_t Closest(
  const Tree& tree, const TriangleSet& set, const double p[3], double w[3], double& distance)
{
  const Point query(p[0], p[1], p[2]);
  const auto hit = tree.closest_point_and_primitive(query);
  const std::size_t t = static_cast<std::size_t>(hit.second - set.Triangles.cbegin());
  const double q[3] = { hit.first.x(), hit.first.y(), hit.first.z() };
  distance = std::sqrt(CGAL::squared_distance(query, hit.first));
  double corners[3][3];
  Corners(set, t, corners);
  if (!PlaneBarycentric(corners[0], corners[1], corners[2], q, w))
  {
    int nearest = 0;
    double best = -1.0;
    for (int k = 0; k < 3; ++k)
    {
      double d2 = 0.0;
      for (int j = 0; j < 3; ++j)
      {
        d2 += (corners[k][j] - q[j]) * (corners[k][j] - q[j]);
      }
      if (best < 0.0 || d2 < best)
      {
        best = d2;
        nearest = k;
      }
    }
    w[0] = w[1] = w[2] = 0.0;
    w[nearest] = 1.0;
  }
  return t;
}
}

#endif
