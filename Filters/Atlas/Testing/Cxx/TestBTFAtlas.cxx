// vtkBTFAtlas: every chart of a plane, a developable strip, a sphere and a
// torus is a disk; the charts, rasterized at the texture size, never share
// a texel and keep the gutter between them and at the border; a developable
// surface has stretch 1; the field data agree with the stretch, utilization
// and counts measured here from the output; the output points stand for
// the input points they name; two charts merge only when their union is
// no less round than the less round of them; the packing puts a chart into
// the closed hollow of another; bad requests and inputs fail with their
// message, and a texture too small is refused with the smallest that works.
#include "vtkBTFAtlas.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include "BTFAtlasTestUtilities.h"
#include "BTFSourcesTestUtilities.h"
#include "BTFSurfaceTestUtilities.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <iostream>
#include <map>
#include <string>
#include <vector>

namespace
{
using btftest::Check;
using btftest::ExpectRefusal;
using btftest::FieldValue;
using btftest::Text;

// A grid of nu x nv quads (two triangles each) on the cylinder of radius r
// over the angles [0, angle] and the heights [0, height]: a developable
// triangle mesh (every quad is a planar rectangle).
vtkSmartPointer<vtkPolyData> CylinderPiece(double r, double angle, double height, int nu, int nv)
{
  vtkNew<vtkPoints> points;
  for (int j = 0; j <= nv; ++j)
  {
    for (int i = 0; i <= nu; ++i)
    {
      const double a = angle * i / nu;
      points->InsertNextPoint(r * std::cos(a), r * std::sin(a), height * j / nv);
    }
  }
  vtkNew<vtkCellArray> polys;
  btfatlastest::AddGridTriangles(polys, 0, nu, nv);
  auto surface = vtkSmartPointer<vtkPolyData>::New();
  surface->SetPoints(points);
  surface->SetPolys(polys);
  return surface;
}

// A narrow ramp winding `turns` times around the z axis between radii r0
// and r1, rising `rise` per turn: nearly flat, so that one normal cone
// holds all of it, and its flattening winds over itself.
vtkSmartPointer<vtkPolyData> SpiralRamp(double r0, double r1, double turns, double rise, int nu)
{
  vtkNew<vtkPoints> points;
  for (int i = 0; i <= nu; ++i)
  {
    const double a = 2.0 * vtkMath::Pi() * turns * i / nu;
    for (double r : { r0, r1 })
    {
      points->InsertNextPoint(r * std::cos(a), r * std::sin(a), rise * turns * i / nu);
    }
  }
  vtkNew<vtkCellArray> polys;
  for (vtkIdType i = 0; i < nu; ++i)
  {
    const vtkIdType t1[3] = { 2 * i, 2 * i + 2, 2 * i + 3 },
                    t2[3] = { 2 * i, 2 * i + 3, 2 * i + 1 };
    polys->InsertNextCell(3, t1);
    polys->InsertNextCell(3, t2);
  }
  auto surface = vtkSmartPointer<vtkPolyData>::New();
  surface->SetPoints(points);
  surface->SetPolys(polys);
  return surface;
}

// Adds to surface (which has points and polys) the cells (i, j) of an nu x
// nv grid that keep keeps, two triangles each, on the points position(i, j)
// of their corners (only the points the cells use).
void AddGrid(vtkPolyData* surface, int nu, int nv, const std::function<bool(int, int)>& keep,
  const std::function<std::array<double, 3>(int, int)>& position)
{
  std::map<std::pair<int, int>, vtkIdType> ids;
  auto id = [&](int i, int j)
  {
    auto found = ids.emplace(std::make_pair(i, j), -1);
    if (found.second)
    {
      found.first->second = surface->GetPoints()->InsertNextPoint(position(i, j).data());
    }
    return found.first->second;
  };
  for (int j = 0; j < nv; ++j)
  {
    for (int i = 0; i < nu; ++i)
    {
      if (keep(i, j))
      {
        const vtkIdType a = id(i, j), b = id(i + 1, j), c = id(i, j + 1), d = id(i + 1, j + 1);
        const vtkIdType t1[3] = { a, b, d }, t2[3] = { a, d, c };
        surface->GetPolys()->InsertNextCell(3, t1);
        surface->GetPolys()->InsertNextCell(3, t2);
      }
    }
  }
}

vtkSmartPointer<vtkPolyData> EmptySurface()
{
  auto surface = vtkSmartPointer<vtkPolyData>::New();
  surface->SetPoints(vtkNew<vtkPoints>());
  surface->SetPolys(vtkNew<vtkCellArray>());
  return surface;
}

// Two flat rectangles, depth x width each, joined along a side of length
// width and folded there by `fold` degrees (the angle between their
// normals), in cells of 0.25: developable, and one normal cone of 75
// degrees holds both (each face is fold / 2 from the mean normal) though
// neither chart's growth crosses into the other.
vtkSmartPointer<vtkPolyData> FoldedRectangles(double depth, double width, double fold)
{
  constexpr double cell = 0.25;
  const int nu = static_cast<int>(std::lround(2 * depth / cell));
  const int nv = static_cast<int>(std::lround(width / cell));
  const double theta = vtkMath::RadiansFromDegrees(fold);
  auto surface = EmptySurface();
  AddGrid(
    surface, nu, nv, [](int, int) { return true; },
    [&](int i, int j) -> std::array<double, 3>
    {
      const double s = i * cell - depth, y = j * cell;
      return s <= 0.0 ? std::array<double, 3>{ s, y, 0.0 }
                      : std::array<double, 3>{ s * std::cos(theta), y, s * std::sin(theta) };
    });
  return surface;
}

// The bounding box {umin, vmin, umax, vmax} of each chart in texture space.
std::vector<std::array<double, 4>> ChartBoxes(vtkPolyData* out)
{
  vtkDataArray* tc = out->GetPointData()->GetTCoords();
  vtkDataArray* chartIds = out->GetCellData()->GetArray(vtkBTFAtlas::CHART_ID());
  const auto triangles = btftest::Triangles(out);
  std::vector<std::array<double, 4>> boxes(
    static_cast<std::size_t>(FieldValue(out, vtkBTFAtlas::CHARTS())), { 1.0, 1.0, 0.0, 0.0 });
  for (std::size_t f = 0; f < triangles.size(); ++f)
  {
    auto& box = boxes[static_cast<std::size_t>(chartIds->GetComponent(f, 0))];
    for (vtkIdType v : triangles[f])
    {
      for (int d = 0; d < 2; ++d)
      {
        box[d] = std::min(box[d], tc->GetComponent(v, d));
        box[2 + d] = std::max(box[2 + d], tc->GetComponent(v, d));
      }
    }
  }
  return boxes;
}

// Pairs of output triangles whose interiors overlap in texture space (no
// separating axis among the six edge normals, with a margin for rounding).
int OverlappingTrianglePairs(vtkPolyData* out)
{
  vtkDataArray* tc = out->GetPointData()->GetTCoords();
  const auto triangles = btftest::Triangles(out);
  std::vector<std::array<double, 6>> uv(triangles.size());
  for (std::size_t t = 0; t < triangles.size(); ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      uv[t][2 * k] = tc->GetComponent(triangles[t][k], 0);
      uv[t][2 * k + 1] = tc->GetComponent(triangles[t][k], 1);
    }
  }
  auto separated = [](const std::array<double, 6>& a, const std::array<double, 6>& b)
  {
    for (const auto* t : { &a, &b })
    {
      for (int k = 0; k < 3; ++k)
      {
        const double nx = (*t)[2 * ((k + 1) % 3) + 1] - (*t)[2 * k + 1];
        const double ny = (*t)[2 * k] - (*t)[2 * ((k + 1) % 3)];
        double lo1 = 1e300, hi1 = -1e300, lo2 = 1e300, hi2 = -1e300;
        for (int m = 0; m < 3; ++m)
        {
          const double p = nx * a[2 * m] + ny * a[2 * m + 1];
          const double q = nx * b[2 * m] + ny * b[2 * m + 1];
          lo1 = std::min(lo1, p);
          hi1 = std::max(hi1, p);
          lo2 = std::min(lo2, q);
          hi2 = std::max(hi2, q);
        }
        const double margin = 1e-9 * (std::abs(nx) + std::abs(ny));
        if (hi1 <= lo2 + margin || hi2 <= lo1 + margin)
        {
          return true;
        }
      }
    }
    return false;
  };
  int pairs = 0;
  for (std::size_t a = 0; a < uv.size(); ++a)
  {
    for (std::size_t b = a + 1; b < uv.size(); ++b)
    {
      pairs += !separated(uv[a], uv[b]);
    }
  }
  return pairs;
}

// Whether a triangle (texel coordinates) overlaps the open texel square
// (i, i + 1) x (j, j + 1): no separating axis among x, y and the edge normals.
bool Overlaps(const double t[3][2], int i, int j)
{
  const double square[4][2] = { { double(i), double(j) }, { i + 1.0, double(j) },
    { i + 1.0, j + 1.0 }, { double(i), j + 1.0 } };
  auto separated = [&](double nx, double ny)
  {
    double lo1 = 1e300, hi1 = -1e300, lo2 = 1e300, hi2 = -1e300;
    for (int k = 0; k < 3; ++k)
    {
      const double p = nx * t[k][0] + ny * t[k][1];
      lo1 = std::min(lo1, p);
      hi1 = std::max(hi1, p);
    }
    for (const auto& q : square)
    {
      const double p = nx * q[0] + ny * q[1];
      lo2 = std::min(lo2, p);
      hi2 = std::max(hi2, p);
    }
    return hi1 <= lo2 || hi2 <= lo1;
  };
  if (separated(1, 0) || separated(0, 1))
  {
    return false;
  }
  for (int k = 0; k < 3; ++k)
  {
    const double dx = t[(k + 1) % 3][0] - t[k][0], dy = t[(k + 1) % 3][1] - t[k][1];
    if (separated(-dy, dx))
    {
      return false;
    }
  }
  return true;
}

// Sander et al.'s stretch of the output, measured here from its points and
// float TCoords: {L2, Linf, texture area, flipped triangles}.
std::array<double, 4> MeasureStretch(vtkPolyData* out)
{
  vtkDataArray* tc = out->GetPointData()->GetTCoords();
  double a3sum = 0.0, a2sum = 0.0, l2sum = 0.0, linf = 0.0, flips = 0.0;
  for (const auto& t : btftest::Triangles(out))
  {
    double q[3][3], s[3], u[3];
    btftest::Corners(out, t, q);
    for (int k = 0; k < 3; ++k)
    {
      s[k] = tc->GetComponent(t[k], 0);
      u[k] = tc->GetComponent(t[k], 1);
    }
    const double a2 = 0.5 * ((s[1] - s[0]) * (u[2] - u[0]) - (s[2] - s[0]) * (u[1] - u[0]));
    if (a2 <= 0.0)
    {
      ++flips;
      continue;
    }
    double ss[3], st[3], e1[3], e2[3];
    for (int d = 0; d < 3; ++d)
    {
      ss[d] =
        (q[0][d] * (u[1] - u[2]) + q[1][d] * (u[2] - u[0]) + q[2][d] * (u[0] - u[1])) / (2 * a2);
      st[d] =
        (q[0][d] * (s[2] - s[1]) + q[1][d] * (s[0] - s[2]) + q[2][d] * (s[1] - s[0])) / (2 * a2);
      e1[d] = q[1][d] - q[0][d];
      e2[d] = q[2][d] - q[0][d];
    }
    const double c[3] = { e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
      e1[0] * e2[1] - e1[1] * e2[0] };
    const double a3 = 0.5 * std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
    const double a = ss[0] * ss[0] + ss[1] * ss[1] + ss[2] * ss[2];
    const double b = ss[0] * st[0] + ss[1] * st[1] + ss[2] * st[2];
    const double cc = st[0] * st[0] + st[1] * st[1] + st[2] * st[2];
    a3sum += a3;
    a2sum += a2;
    l2sum += a3 * 0.5 * (a + cc);
    linf = std::max(linf, std::sqrt(0.5 * (a + cc + std::sqrt((a - cc) * (a - cc) + 4 * b * b))));
  }
  const double norm = std::sqrt(a2sum / a3sum);
  return { std::sqrt(l2sum / a3sum) * norm, linf * norm, a2sum, flips };
}

// The invariants of an atlas of input at texture size size with the gutter.
void CheckAtlas(vtkBTFAtlas* atlas, vtkPolyData* input, const std::string& name)
{
  vtkPolyData* out = atlas->GetOutput();
  const int size = atlas->GetTextureSize(), gutter = atlas->GetGutter();
  vtkDataArray* tc = out->GetPointData()->GetTCoords();
  vtkDataArray* chartIds = out->GetCellData()->GetArray(vtkBTFAtlas::CHART_ID());
  auto* original =
    vtkIdTypeArray::SafeDownCast(out->GetPointData()->GetArray(vtkBTFAtlas::ORIGINAL_POINT_IDS()));
  Check(
    tc && tc->GetNumberOfComponents() == 2 && std::string(tc->GetName()) == vtkBTFAtlas::TCOORDS(),
    name + ": no 2-component TCoords");
  Check(chartIds != nullptr, name + ": no ChartId");
  Check(original != nullptr, name + ": no OriginalPointIds");
  if (!tc || !chartIds || !original)
  {
    return;
  }
  const auto triangles = btftest::Triangles(out);
  const int charts = static_cast<int>(FieldValue(out, vtkBTFAtlas::CHARTS()));
  Check(static_cast<vtkIdType>(triangles.size()) == out->GetNumberOfCells(),
    name + ": not all triangles");

  // Output points are input points, and each is in one chart.
  std::vector<int> chartOfPoint(out->GetNumberOfPoints(), -1);
  double worst = 0.0;
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    double p[3], q[3];
    out->GetPoint(i, p);
    input->GetPoint(original->GetValue(i), q);
    worst = std::max(worst, std::sqrt(vtkMath::Distance2BetweenPoints(p, q)));
  }
  Check(worst < 1e-6, name + ": an output point is " + Text(worst) + " from its input point");
  bool oneChart = true;
  for (std::size_t f = 0; f < triangles.size(); ++f)
  {
    const int c = static_cast<int>(chartIds->GetComponent(static_cast<vtkIdType>(f), 0));
    for (vtkIdType v : triangles[f])
    {
      oneChart = oneChart && (chartOfPoint[v] == -1 || chartOfPoint[v] == c);
      chartOfPoint[v] = c;
    }
  }
  Check(oneChart, name + ": a point is shared by two charts (the mesh is not cut)");

  // Every chart is a disk: one border loop, V - E + F = 1.
  std::vector<std::vector<std::array<vtkIdType, 3>>> chartTriangles(charts);
  for (std::size_t f = 0; f < triangles.size(); ++f)
  {
    const int c = static_cast<int>(chartIds->GetComponent(static_cast<vtkIdType>(f), 0));
    Check(c >= 0 && c < charts, name + ": chart id " + Text(c) + " out of range");
    if (c >= 0 && c < charts)
    {
      chartTriangles[c].push_back(triangles[f]);
    }
  }
  int notDisks = 0;
  for (int c = 0; c < charts; ++c)
  {
    std::map<vtkIdType, vtkIdType> local;
    vtkNew<vtkPoints> points;
    vtkNew<vtkCellArray> polys;
    for (const auto& t : chartTriangles[c])
    {
      vtkIdType ids[3];
      for (int k = 0; k < 3; ++k)
      {
        auto found = local.emplace(t[k], points->GetNumberOfPoints());
        if (found.second)
        {
          points->InsertNextPoint(out->GetPoint(t[k]));
        }
        ids[k] = found.first->second;
      }
      polys->InsertNextCell(3, ids);
    }
    vtkNew<vtkPolyData> piece;
    piece->SetPoints(points);
    piece->SetPolys(polys);
    std::vector<std::pair<vtkIdType, vtkIdType>> border;
    std::size_t loops = 0;
    btftest::Borders(piece, border, loops);
    notDisks += chartTriangles[c].empty() || btftest::EulerCharacteristic(piece) != 1 || loops != 1;
  }
  Check(notDisks == 0, name + ": " + Text(notDisks) + " charts are not disks");

  // TCoords in [0, 1]^2, texels of one chart only, the gutter kept.
  double lo = 1.0, hi = 0.0;
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    lo = std::min({ lo, tc->GetComponent(i, 0), tc->GetComponent(i, 1) });
    hi = std::max({ hi, tc->GetComponent(i, 0), tc->GetComponent(i, 1) });
  }
  Check(lo >= 0.0 && hi <= 1.0, name + ": TCoords span [" + Text(lo) + ", " + Text(hi) + "]");
  std::vector<int> texels(static_cast<std::size_t>(size) * size, -1);
  int shared = 0;
  for (std::size_t f = 0; f < triangles.size(); ++f)
  {
    const int c = static_cast<int>(chartIds->GetComponent(static_cast<vtkIdType>(f), 0));
    double t[3][2];
    for (int k = 0; k < 3; ++k)
    {
      t[k][0] = tc->GetComponent(triangles[f][k], 0) * size;
      t[k][1] = tc->GetComponent(triangles[f][k], 1) * size;
    }
    const int i0 =
      std::max(0, static_cast<int>(std::floor(std::min({ t[0][0], t[1][0], t[2][0] }))));
    const int i1 = std::min(size - 1, static_cast<int>(std::max({ t[0][0], t[1][0], t[2][0] })));
    const int j0 =
      std::max(0, static_cast<int>(std::floor(std::min({ t[0][1], t[1][1], t[2][1] }))));
    const int j1 = std::min(size - 1, static_cast<int>(std::max({ t[0][1], t[1][1], t[2][1] })));
    for (int j = j0; j <= j1; ++j)
    {
      for (int i = i0; i <= i1; ++i)
      {
        if (Overlaps(t, i, j))
        {
          int& texel = texels[static_cast<std::size_t>(j) * size + i];
          shared += texel != -1 && texel != c;
          texel = c;
        }
      }
    }
  }
  Check(shared == 0, name + ": " + Text(shared) + " texels covered by two charts");
  int gutterBroken = 0;
  for (int j = 0; j < size; ++j)
  {
    for (int i = 0; i < size; ++i)
    {
      const int c = texels[static_cast<std::size_t>(j) * size + i];
      if (c == -1)
      {
        continue;
      }
      gutterBroken += i < gutter || j < gutter || i >= size - gutter || j >= size - gutter;
      for (int dj = -gutter; dj <= gutter; ++dj)
      {
        for (int di = -gutter; di <= gutter; ++di)
        {
          const int x = i + di, y = j + dj;
          if (x >= 0 && y >= 0 && x < size && y < size)
          {
            const int other = texels[static_cast<std::size_t>(y) * size + x];
            gutterBroken += other != -1 && other != c;
          }
        }
      }
    }
  }
  Check(gutterBroken == 0, name + ": the gutter is broken at " + Text(gutterBroken) + " texels");

  // The field data agree with what is measured here; L2 >= 1.
  const auto measured = MeasureStretch(out);
  const double l2 = FieldValue(out, vtkBTFAtlas::STRETCH_L2());
  const double linf = FieldValue(out, vtkBTFAtlas::STRETCH_LINF());
  Check(std::abs(l2 - measured[0]) < 1e-4 * l2,
    name + ": L2 " + Text(l2) + ", measured " + Text(measured[0]));
  Check(std::abs(linf - measured[1]) < 1e-3 * linf,
    name + ": Linf " + Text(linf) + ", measured " + Text(measured[1]));
  Check(l2 >= 1.0 - 1e-9 && linf >= l2 - 1e-9,
    name + ": L2 " + Text(l2) + " below 1 or above Linf " + Text(linf));
  const double utilization = FieldValue(out, vtkBTFAtlas::UTILIZATION());
  Check(std::abs(utilization - measured[2]) < 1e-4 && utilization > 0.0 && utilization < 1.0,
    name + ": utilization " + Text(utilization) + ", measured " + Text(measured[2]));
  Check(measured[3] == 0.0 && FieldValue(out, vtkBTFAtlas::FLIPPED_TRIANGLES()) == 0.0,
    name + ": " + Text(measured[3]) + " flipped triangles");
  Check(FieldValue(out, vtkBTFAtlas::LSCM_CHARTS()) + FieldValue(out, vtkBTFAtlas::ARAP_CHARTS()) ==
      charts,
    name + ": LSCM and ARAP charts do not add up to the charts");
  std::cout << name << ": " << charts << " charts, utilization " << utilization << ", L2 " << l2
            << ", Linf " << linf << "\n";
}

bool Run(vtkBTFAtlas* atlas, vtkPolyData* input, const std::string& name)
{
  vtkNew<vtkTest::ErrorObserver> catcher;
  atlas->SetInputData(input);
  const bool ok = btftest::Run(atlas, catcher);
  Check(ok, name + " was refused: " + catcher->GetErrorMessage());
  if (ok)
  {
    CheckAtlas(atlas, input, name);
  }
  return ok;
}
}

int TestBTFAtlas(int, char*[])
{
  // A plane: one chart, an isometry.
  {
    vtkNew<vtkBTFAtlas> atlas;
    atlas->SetTextureSize(128);
    vtkNew<vtkPlaneSource> source;
    source->SetResolution(30, 20);
    source->SetPoint1(2.0, 0.0, 0.0);
    source->Update();
    auto plane = source->GetOutput();
    if (Run(atlas, plane, "plane"))
    {
      vtkPolyData* out = atlas->GetOutput();
      Check(FieldValue(out, vtkBTFAtlas::CHARTS()) == 1, "plane: more than one chart");
      Check(std::abs(FieldValue(out, vtkBTFAtlas::STRETCH_L2()) - 1.0) < 1e-6 &&
          std::abs(FieldValue(out, vtkBTFAtlas::STRETCH_LINF()) - 1.0) < 1e-5,
        "plane: stretch is not 1");
    }
  }

  // Half a cylinder, developable: stretch 1 in every chart, by either method.
  for (int method : { vtkBTFAtlas::LSCM, vtkBTFAtlas::ARAP, vtkBTFAtlas::BEST })
  {
    vtkNew<vtkBTFAtlas> atlas;
    atlas->SetTextureSize(256);
    atlas->SetGutter(3);
    atlas->SetMethod(method);
    auto piece = CylinderPiece(1.0, vtkMath::Pi(), 2.0, 48, 24);
    const std::string name = "half cylinder, method " + std::to_string(method);
    if (Run(atlas, piece, name))
    {
      vtkPolyData* out = atlas->GetOutput();
      Check(FieldValue(out, vtkBTFAtlas::STRETCH_L2()) < 1.0 + 1e-4 &&
          FieldValue(out, vtkBTFAtlas::STRETCH_LINF()) < 1.0 + 1e-3,
        name + ": stretch is not 1");
      Check(FieldValue(out, vtkBTFAtlas::CHARTS()) >= 2,
        name + ": 180 degrees of normals in one chart of a 75 degree cone");
    }
  }

  // A ramp of 1.6 turns, charted whole (no compactness, no regrowth). LSCM
  // flattens it winding over itself without a flipped triangle, so that
  // chart is split until no two triangles overlap in texture space; ARAP
  // unwinds it.
  for (int method : { vtkBTFAtlas::LSCM, vtkBTFAtlas::ARAP })
  {
    vtkNew<vtkBTFAtlas> atlas;
    atlas->SetTextureSize(256);
    atlas->SetCompactness(0.0);
    atlas->SetNumberOfLloydIterations(0);
    atlas->SetMethod(method);
    const std::string name = "spiral ramp, method " + std::to_string(method);
    if (Run(atlas, SpiralRamp(1.0, 1.25, 1.6, 0.05, 160), name))
    {
      vtkPolyData* out = atlas->GetOutput();
      const int overlaps = OverlappingTrianglePairs(out);
      Check(overlaps == 0, name + ": " + Text(overlaps) + " triangle pairs overlap");
      Check(method != vtkBTFAtlas::LSCM || FieldValue(out, vtkBTFAtlas::SPLIT_CHARTS()) >= 1,
        name + ": the chart was not split");
    }
  }

  // A sphere and a torus (genus 1); the best of two methods is at most
  // either one alone (on the same charts).
  {
    auto sphere = btftest::Sphere(1.0, 48);
    auto torus = btftest::Torus(64, 32);
    for (auto input : { sphere, torus })
    {
      const std::string name = input == sphere ? "sphere" : "torus";
      double l2[3] = { 0.0, 0.0, 0.0 }, charts[3] = { 0.0, 0.0, 0.0 };
      for (int method : { vtkBTFAtlas::BEST, vtkBTFAtlas::LSCM, vtkBTFAtlas::ARAP })
      {
        vtkNew<vtkBTFAtlas> atlas;
        atlas->SetTextureSize(512);
        atlas->SetMethod(method);
        if (Run(atlas, input, name + " " + std::to_string(method)))
        {
          l2[method] = FieldValue(atlas->GetOutput(), vtkBTFAtlas::STRETCH_L2());
          charts[method] = FieldValue(atlas->GetOutput(), vtkBTFAtlas::CHARTS());
        }
      }
      if (charts[0] == charts[1] && charts[0] == charts[2])
      {
        Check(l2[0] <= std::min(l2[1], l2[2]) + 1e-9,
          name + ": best L2 " + Text(l2[0]) + " above LSCM " + Text(l2[1]) + " or ARAP " +
            Text(l2[2]));
      }
      Check(l2[0] < 1.1, name + ": L2 " + Text(l2[0]));
    }
  }

  // The merge condition alone: two rectangles folded by 100 degrees, in
  // one normal cone but grown as two charts, merge when the union is no
  // less round (perimeter^2 / area) than they are: two 1 x 2 along their
  // long sides (18 each, union 2 x 2: 16) but not two 2 x 1 along their
  // short sides (union 4 x 1: 25).
  for (const bool merge : { true, false })
  {
    vtkNew<vtkBTFAtlas> atlas;
    atlas->SetTextureSize(256);
    atlas->SetSeamAngle(180.0);
    const std::string name = merge ? "folded 1 x 2 rectangles" : "folded 2 x 1 rectangles";
    if (Run(atlas, merge ? FoldedRectangles(1.0, 2.0, 100.0) : FoldedRectangles(2.0, 1.0, 100.0),
          name))
    {
      const double charts = FieldValue(atlas->GetOutput(), vtkBTFAtlas::CHARTS());
      Check(charts == (merge ? 1 : 2), name + ": " + Text(charts) + " charts");
    }
  }

  // Hole filling: a flat 4 x 4 square with a 2 x 2 hollow that opens to its
  // side through a slit of 0.2, and apart a 1.4 x 1.4 square, which passes
  // neither the slit nor, at the scale the ring alone allows, beside or
  // above the ring: it goes into the hollow, whatever the ring's
  // orientation (a skyline would not reach the hollow, nor would a chart
  // profile of one span per column leave it free).
  {
    auto surface = EmptySurface();
    AddGrid(
      surface, 20, 20,
      [](int i, int j) { return !((i >= 5 && i < 15 && j >= 5 && j < 15) || (i >= 15 && j == 9)); },
      [](int i, int j) {
        return std::array<double, 3>{ 0.2 * i, 0.2 * j, 0.0 };
      });
    AddGrid(
      surface, 7, 7, [](int, int) { return true; },
      [](int i, int j) {
        return std::array<double, 3>{ 0.2 * i, 0.2 * j, 10.0 };
      });
    vtkNew<vtkBTFAtlas> atlas;
    atlas->SetTextureSize(256);
    if (Run(atlas, surface, "ring and square"))
    {
      vtkPolyData* out = atlas->GetOutput();
      const auto boxes = ChartBoxes(out);
      Check(boxes.size() == 2, "ring and square: " + Text(boxes.size()) + " charts");
      if (boxes.size() == 2)
      {
        auto area = [](const std::array<double, 4>& b) { return (b[2] - b[0]) * (b[3] - b[1]); };
        const bool first = area(boxes[0]) > area(boxes[1]);
        const auto& ring = boxes[first ? 0 : 1];
        const auto& square = boxes[first ? 1 : 0];
        Check(
          square[0] > ring[0] && square[1] > ring[1] && square[2] < ring[2] && square[3] < ring[3],
          "ring and square: the square is not inside the ring's box");
      }
    }
  }

  // Refusals.
  {
    vtkNew<vtkBTFAtlas> atlas;
    auto sphere = btftest::Sphere(1.0, 24);

    // Too small a texture: the smallest that works, works, and one less not.
    atlas->SetTextureSize(8);
    atlas->SetGutter(2);
    ExpectRefusal(atlas, sphere, "too small for");
    vtkNew<vtkTest::ErrorObserver> catcher;
    btftest::Run(atlas, catcher);
    const std::string key = "the smallest that works is ";
    const auto at = catcher->GetErrorMessage().find(key);
    Check(at != std::string::npos, "no smallest size in '" + catcher->GetErrorMessage() + "'");
    if (at != std::string::npos)
    {
      const int smallest = std::stoi(catcher->GetErrorMessage().substr(at + key.size()));
      atlas->SetTextureSize(smallest);
      Run(atlas, sphere, "sphere at the smallest texture size " + std::to_string(smallest));
      atlas->SetTextureSize(smallest - 1);
      ExpectRefusal(atlas, sphere, "the smallest that works is " + std::to_string(smallest));
    }

    // A component smaller than a texel: a sphere with a speck far away.
    vtkNew<vtkPolyData> speck;
    speck->DeepCopy(sphere);
    const vtkIdType p = speck->GetPoints()->InsertNextPoint(5.0, 5.0, 5.0);
    speck->GetPoints()->InsertNextPoint(5.001, 5.0, 5.0);
    speck->GetPoints()->InsertNextPoint(5.0, 5.001, 5.0);
    const vtkIdType tri[3] = { p, p + 1, p + 2 };
    speck->GetPolys()->InsertNextCell(3, tri);
    atlas->SetTextureSize(256);
    ExpectRefusal(atlas, speck, "a connected component of 1 triangles covers");

    // Non-manifold edges (vtkBTFCleanSurface's refusal).
    vtkNew<vtkPoints> points;
    points->InsertNextPoint(0, 0, 0);
    points->InsertNextPoint(1, 0, 0);
    points->InsertNextPoint(0, 1, 0);
    points->InsertNextPoint(0, -1, 0);
    points->InsertNextPoint(0, 0, 1);
    vtkNew<vtkCellArray> fins;
    const vtkIdType f1[3] = { 0, 1, 2 }, f2[3] = { 1, 0, 3 }, f3[3] = { 0, 1, 4 };
    fins->InsertNextCell(3, f1);
    fins->InsertNextCell(3, f2);
    fins->InsertNextCell(3, f3);
    vtkNew<vtkPolyData> fin;
    fin->SetPoints(points);
    fin->SetPolys(fins);
    ExpectRefusal(atlas, fin, "non-manifold");
    ExpectRefusal(atlas, vtkNew<vtkPolyData>(), "empty");

    atlas->SetTextureSize(0);
    ExpectRefusal(atlas, sphere, "TextureSize is 0");
    atlas->SetTextureSize(64);
    atlas->SetGutter(-1);
    ExpectRefusal(atlas, sphere, "Gutter is -1");
    atlas->SetGutter(1);
    atlas->SetMaximumChartAngle(90.0);
    ExpectRefusal(atlas, sphere, "MaximumChartAngle is 90");
    atlas->SetMaximumChartAngle(60.0);
    atlas->SetSeamAngle(0.0);
    ExpectRefusal(atlas, sphere, "SeamAngle is 0");
  }

  // Isolated vertices and a repeated point are repaired (counted), and the
  // ids of the points left still name the input's.
  {
    auto sphere = btftest::Sphere(1.0, 16);
    vtkNew<vtkPolyData> loose;
    loose->DeepCopy(sphere);
    loose->GetPoints()->InsertNextPoint(9.0, 9.0, 9.0);
    vtkNew<vtkBTFAtlas> atlas;
    atlas->SetTextureSize(256);
    if (Run(atlas, loose, "sphere with an isolated vertex"))
    {
      Check(FieldValue(atlas->GetOutput(), "CleanUnreferencedPoints") == 1,
        "the isolated vertex is not counted as removed");
    }
  }
  return btftest::Failures() == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
