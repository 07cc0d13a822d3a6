#include "vtkBTFSplatGeometryMaps.h"

#include "BTFTriangleTree.h"
#include "vtkBTFAtlas.h"
#include "vtkBTFMetrics.h"
#include "vtkBTFModel.h"
#include "vtkBTFSurfaceSynthesis.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkStaticPointLocator.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <deque>
#include <map>
#include <new>
#include <numeric>
#include <sstream>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkBTFSplatGeometryMaps);

namespace
{
// Variance of the texel prefilter, texel^2.
constexpr double PrefilterVariance = 0.25;
// Accumulated weight of a fully confident texel, and below which a texel is empty.
constexpr double FullWeight = 0.5;
constexpr double EmptyWeight = 1e-3;

int Wrap(long long i, int n)
{
  const long long r = i % n;
  return static_cast<int>(r < 0 ? r + n : r);
}

double Sinc(double x)
{
  const double px = vtkMath::Pi() * x;
  return std::abs(px) < 1e-9 ? 1.0 : std::sin(px) / px;
}

double Lanczos(double r)
{
  return Sinc(r) * Sinc(r / 2.0);
}

// Integral of Lanczos(r) r dr over [0, 2] (Simpson's rule).
double LanczosMoment()
{
  const int steps = 2000;
  const double h = 2.0 / steps;
  double sum = 0.0;
  for (int i = 0; i <= steps; ++i)
  {
    const double r = i * h;
    const double f = Lanczos(r) * r;
    sum += (i == 0 || i == steps ? 1.0 : (i % 2 ? 4.0 : 2.0)) * f;
  }
  return sum * h / 3.0;
}

// The texture-space affine map of an atlas triangle: texel coordinates of
// its corners (texel centres at integers) and the Jacobian M from the
// triangle's plane (an orthonormal basis e1, e2) to texels.
struct TriangleMap
{
  bool Valid = false;
  double Texel[3][2];
  double M[2][2];
};

TriangleMap MapOf(
  const btfatlas::TriangleSet& set, std::size_t t, vtkDataArray* tcoords, const int size[2])
{
  TriangleMap map;
  double p[3][3];
  btfatlas::Corners(set, t, p);
  for (int k = 0; k < 3; ++k)
  {
    const double* uv = tcoords->GetTuple(set.Ids[t][k]);
    map.Texel[k][0] = uv[0] * size[0] - 0.5;
    map.Texel[k][1] = uv[1] * size[1] - 0.5;
  }
  double e1[3], e2[3], n[3], f1[3], f2[3];
  for (int k = 0; k < 3; ++k)
  {
    f1[k] = p[1][k] - p[0][k];
    f2[k] = p[2][k] - p[0][k];
  }
  vtkMath::Cross(f1, f2, n);
  const double length = vtkMath::Norm(f1);
  if (vtkMath::Norm(n) <= 1e-12 * length * vtkMath::Norm(f2) || length <= 0.0)
  {
    return map;
  }
  vtkMath::Normalize(n);
  for (int k = 0; k < 3; ++k)
  {
    e1[k] = f1[k] / length;
  }
  vtkMath::Cross(n, e1, e2);
  // E: the edges in the plane's basis; D: the same edges in texels; M = D E^-1.
  const double E[2][2] = { { vtkMath::Dot(f1, e1), vtkMath::Dot(f2, e1) },
    { vtkMath::Dot(f1, e2), vtkMath::Dot(f2, e2) } };
  const double D[2][2] = { { map.Texel[1][0] - map.Texel[0][0], map.Texel[2][0] - map.Texel[0][0] },
    { map.Texel[1][1] - map.Texel[0][1], map.Texel[2][1] - map.Texel[0][1] } };
  const double detE = E[0][0] * E[1][1] - E[0][1] * E[1][0];
  const double detD = D[0][0] * D[1][1] - D[0][1] * D[1][0];
  if (std::abs(detE) <= 0.0 || !std::isfinite(detD) || std::abs(detD) <= 1e-12)
  {
    return map;
  }
  const double Ei[2][2] = { { E[1][1] / detE, -E[0][1] / detE },
    { -E[1][0] / detE, E[0][0] / detE } };
  for (int r = 0; r < 2; ++r)
  {
    for (int c = 0; c < 2; ++c)
    {
      map.M[r][c] = D[r][0] * Ei[0][c] + D[r][1] * Ei[1][c];
    }
  }
  map.Valid = true;
  return map;
}

// The smaller singular value of a triangle's Jacobian M (0 if invalid).
double SmallestScale(const TriangleMap& map)
{
  if (!map.Valid)
  {
    return 0.0;
  }
  const double(*M)[2] = map.M;
  const double a = M[0][0] * M[0][0] + M[1][0] * M[1][0];
  const double b = M[0][0] * M[0][1] + M[1][0] * M[1][1];
  const double c = M[0][1] * M[0][1] + M[1][1] * M[1][1];
  const double root = std::sqrt((a - c) * (a - c) + 4.0 * b * b);
  return std::sqrt(std::max(0.0, 0.5 * (a + c - root)));
}

// Whether the texel square of centre (x, y) and side 1 overlaps the triangle
// q (texel coordinates), by separating axes: x, y and the edges' normals.
bool SquareTouchesTriangle(double x, double y, const double q[3][2])
{
  if (std::max({ q[0][0], q[1][0], q[2][0] }) < x - 0.5 ||
    std::min({ q[0][0], q[1][0], q[2][0] }) > x + 0.5 ||
    std::max({ q[0][1], q[1][1], q[2][1] }) < y - 0.5 ||
    std::min({ q[0][1], q[1][1], q[2][1] }) > y + 0.5)
  {
    return false;
  }
  for (int k = 0; k < 3; ++k)
  {
    const double* a = q[k];
    const double* b = q[(k + 1) % 3];
    const double* c = q[(k + 2) % 3];
    const double nx = a[1] - b[1], ny = b[0] - a[0];
    const double pa = nx * a[0] + ny * a[1], pc = nx * c[0] + ny * c[1];
    const double centre = nx * x + ny * y, half = 0.5 * (std::abs(nx) + std::abs(ny));
    if (centre + half < std::min(pa, pc) || centre - half > std::max(pa, pc))
    {
      return false;
    }
  }
  return true;
}

// One splat of a vertex: into chart Chart through atlas triangle Triangle.
struct Target
{
  std::size_t Triangle;
  int Chart;
};

// The four texels (repeated) and weights of a bilinear read at texture
// coordinates (u, v) of a w x h texture.
void BilinearTexels(int w, int h, double u, double v, vtkIdType texels[4], double weights[4])
{
  const double x = u * w - 0.5, y = v * h - 0.5;
  const double fx = std::floor(x), fy = std::floor(y);
  const double ax = x - fx, ay = y - fy;
  const long long x0 = static_cast<long long>(fx), y0 = static_cast<long long>(fy);
  texels[0] = Wrap(x0, w) + static_cast<vtkIdType>(w) * Wrap(y0, h);
  texels[1] = Wrap(x0 + 1, w) + static_cast<vtkIdType>(w) * Wrap(y0, h);
  texels[2] = Wrap(x0, w) + static_cast<vtkIdType>(w) * Wrap(y0 + 1, h);
  texels[3] = Wrap(x0 + 1, w) + static_cast<vtkIdType>(w) * Wrap(y0 + 1, h);
  weights[0] = (1 - ax) * (1 - ay);
  weights[1] = ax * (1 - ay);
  weights[2] = (1 - ax) * ay;
  weights[3] = ax * ay;
}

// Bilinear read (repeated) of the model's first `terms` terms of every
// channel at texture coordinates (u, v), into out (C terms values).
void ReadBack(vtkBTFModel* model, int terms, double u, double v, double* out)
{
  const int n = model->GetNumberOfTerms();
  vtkIdType texels[4];
  double weights[4];
  BilinearTexels(model->GetWidth(), model->GetHeight(), u, v, texels, weights);
  for (int c = 0; c < model->GetNumberOfChannels(); ++c)
  {
    const float* maps = model->GetGeometryMaps(c)->GetPointer(0);
    for (int i = 0; i < terms; ++i)
    {
      double sum = 0.0;
      for (int k = 0; k < 4; ++k)
      {
        sum += weights[k] * maps[texels[k] * n + i];
      }
      out[c * terms + i] = sum;
    }
  }
}

// The charts of an atlas's triangles: connected components through shared
// points (union-find), numbered in order of their first triangle.
std::vector<int> ConnectedCharts(const btfatlas::TriangleSet& set, vtkIdType points)
{
  std::vector<vtkIdType> parent(points);
  std::iota(parent.begin(), parent.end(), vtkIdType(0));
  auto find = [&](vtkIdType i)
  {
    while (parent[i] != i)
    {
      parent[i] = parent[parent[i]];
      i = parent[i];
    }
    return i;
  };
  for (const auto& ids : set.Ids)
  {
    for (int k = 1; k < 3; ++k)
    {
      const vtkIdType a = find(ids[0]), b = find(ids[k]);
      if (a != b)
      {
        parent[std::max(a, b)] = std::min(a, b);
      }
    }
  }
  std::map<vtkIdType, int> numbers;
  std::vector<int> charts(set.Ids.size());
  for (std::size_t t = 0; t < set.Ids.size(); ++t)
  {
    const vtkIdType root = find(set.Ids[t][0]);
    auto it = numbers.emplace(root, static_cast<int>(numbers.size())).first;
    charts[t] = it->second;
  }
  return charts;
}

// Per-vertex areas (a third of each incident triangle's) of a surface.
std::vector<double> VertexAreas(const btfatlas::TriangleSet& set, vtkIdType points)
{
  std::vector<double> areas(points, 0.0);
  for (std::size_t t = 0; t < set.Ids.size(); ++t)
  {
    const double a = std::sqrt(set.Triangles[t].squared_area()) / 3.0;
    for (vtkIdType id : set.Ids[t])
    {
      areas[id] += a;
    }
  }
  return areas;
}

bool AllFinite(vtkDataArray* array, vtkIdType& tuple)
{
  const int nc = array->GetNumberOfComponents();
  for (vtkIdType i = 0; i < array->GetNumberOfTuples(); ++i)
  {
    for (int c = 0; c < nc; ++c)
    {
      if (!std::isfinite(array->GetComponent(i, c)))
      {
        tuple = i;
        return false;
      }
    }
  }
  return true;
}

// A pull-push level over a chart's bounding box.
struct Level
{
  int W = 0, H = 0;
  std::vector<char> Mask;
  std::vector<double> Confidence;
  std::vector<double> Values;
};
}

//------------------------------------------------------------------------------
vtkBTFSplatGeometryMaps::vtkBTFSplatGeometryMaps()
{
  this->SetNumberOfInputPorts(3);
  this->SetGeometryMapsArrayName(vtkBTFSurfaceSynthesis::GEOMETRY_MAPS());
  this->SetChartIdArrayName(vtkBTFAtlas::CHART_ID());
}

//------------------------------------------------------------------------------
vtkBTFSplatGeometryMaps::~vtkBTFSplatGeometryMaps()
{
  this->SetGeometryMapsArrayName(nullptr);
  this->SetChartIdArrayName(nullptr);
}

//------------------------------------------------------------------------------
void vtkBTFSplatGeometryMaps::SetAtlasData(vtkPolyData* atlas)
{
  this->SetInputDataObject(1, atlas);
}

//------------------------------------------------------------------------------
void vtkBTFSplatGeometryMaps::SetModelData(vtkBTFModel* model)
{
  this->SetInputDataObject(2, model);
}

//------------------------------------------------------------------------------
int vtkBTFSplatGeometryMaps::TermsForRequest(int)
{
  return 0;
}

//------------------------------------------------------------------------------
int vtkBTFSplatGeometryMaps::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), port == 2 ? "vtkBTFModel" : "vtkPolyData");
  return 1;
}

//------------------------------------------------------------------------------
int vtkBTFSplatGeometryMaps::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  if (vtkInformation* inInfo = inputVector[2]->GetInformationObject(0))
  {
    inInfo->Remove(vtkBTFModelAlgorithm::REQUESTED_TERMS());
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkBTFSplatGeometryMaps::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  const auto start = std::chrono::steady_clock::now();
  vtkPolyData* retiled = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* atlas = vtkPolyData::GetData(inputVector[1], 0);
  vtkBTFModel* model = vtkBTFModel::GetData(inputVector[2], 0);
  vtkBTFModel* output = vtkBTFModel::GetData(outputVector, 0);
  output->Initialize();
  if (!retiled || !atlas || !model)
  {
    vtkErrorMacro(<< "needs the retiled mesh (port 0), the atlas mesh (port 1) and the model "
                     "(port 2)");
    return 0;
  }
  const int X = this->TextureSize[0], Y = this->TextureSize[1];
  if (X < 1 || Y < 1 || X > 32768 || Y > 32768)
  {
    vtkErrorMacro(<< "TextureSize " << X << " x " << Y << " is outside 1 to 32768");
    return 0;
  }
  if (!(this->MaximumDistance >= 0.0) || !std::isfinite(this->MaximumDistance))
  {
    vtkErrorMacro(<< "MaximumDistance " << this->MaximumDistance << " is not a finite value >= 0");
    return 0;
  }

  // The model and the geometry maps G'.
  const int C = model->GetNumberOfChannels(), N = model->GetNumberOfTerms();
  if (C < 1 || N < 1)
  {
    vtkErrorMacro(<< "the model is empty");
    return 0;
  }
  vtkDataArray* gprime = this->GeometryMapsArrayName
    ? retiled->GetPointData()->GetArray(this->GeometryMapsArrayName)
    : nullptr;
  if (!gprime)
  {
    vtkErrorMacro(<< "the retiled mesh has no point array "
                  << (this->GeometryMapsArrayName ? this->GeometryMapsArrayName : "(none)"));
    return 0;
  }
  const int K = gprime->GetNumberOfComponents();
  const int Ng = K / C;
  if (K % C != 0 || Ng < 1 || Ng > N)
  {
    vtkErrorMacro(<< "the geometry maps have " << K << " components, not C N_g for the model's "
                  << C << " channels and N_g <= " << N << " terms");
    return 0;
  }
  const vtkIdType V = retiled->GetNumberOfPoints();
  if (V < 1 || gprime->GetNumberOfTuples() != V)
  {
    vtkErrorMacro(<< "the retiled mesh has " << V << " points and " << gprime->GetNumberOfTuples()
                  << " geometry map tuples");
    return 0;
  }
  vtkIdType bad = 0;
  if (!AllFinite(gprime, bad))
  {
    vtkErrorMacro(<< "the geometry maps of retiled vertex " << bad << " are not finite");
    return 0;
  }

  // The atlas: triangles, texture coordinates, charts.
  btfatlas::TriangleSet triangles, retiledTriangles;
  std::string why;
  if (!btfatlas::CollectTriangles(atlas, triangles, why))
  {
    vtkErrorMacro(<< "the atlas mesh " << why);
    return 0;
  }
  if (!btfatlas::CollectTriangles(retiled, retiledTriangles, why))
  {
    vtkErrorMacro(<< "the retiled mesh " << why);
    return 0;
  }
  vtkDataArray* tcoords = atlas->GetPointData()->GetArray(vtkBTFAtlas::TCOORDS());
  if (!tcoords)
  {
    tcoords = atlas->GetPointData()->GetTCoords();
  }
  if (!tcoords || tcoords->GetNumberOfComponents() < 2 ||
    tcoords->GetNumberOfTuples() != atlas->GetNumberOfPoints())
  {
    vtkErrorMacro(<< "the atlas mesh has no point texture coordinates (TCoords, 2 components)");
    return 0;
  }
  if (!AllFinite(tcoords, bad))
  {
    vtkErrorMacro(<< "the texture coordinates of atlas point " << bad << " are not finite");
    return 0;
  }
  const std::size_t T = triangles.Ids.size();
  std::vector<int> chartOf;
  vtkDataArray* chartIds =
    this->ChartIdArrayName ? atlas->GetCellData()->GetArray(this->ChartIdArrayName) : nullptr;
  if (chartIds)
  {
    if (chartIds->GetNumberOfTuples() != atlas->GetNumberOfCells())
    {
      vtkErrorMacro(<< "the atlas's " << this->ChartIdArrayName << " has "
                    << chartIds->GetNumberOfTuples() << " values for " << atlas->GetNumberOfCells()
                    << " cells");
      return 0;
    }
    chartOf.resize(T);
    for (std::size_t t = 0; t < T; ++t)
    {
      const double id = chartIds->GetComponent(triangles.CellIds[t], 0);
      // Charts are numbered below the number of triangles (each has one at
      // least), which bounds the per-chart arrays.
      if (!(id >= 0.0) || id >= static_cast<double>(T))
      {
        vtkErrorMacro(<< "the atlas's " << this->ChartIdArrayName << " of cell "
                      << triangles.CellIds[t] << " is " << id
                      << ", not a chart number from 0 to the number of triangles - 1 (" << T - 1
                      << ")");
        return 0;
      }
      chartOf[t] = static_cast<int>(id);
    }
  }
  else
  {
    chartOf = ConnectedCharts(triangles, atlas->GetNumberOfPoints());
  }
  const int charts = 1 + *std::max_element(chartOf.begin(), chartOf.end());
  std::vector<TriangleMap> maps(T);
  for (std::size_t t = 0; t < T; ++t)
  {
    maps[t] = MapOf(triangles, t, tcoords, this->TextureSize);
  }

  // Distances: every retiled vertex's nearest atlas triangle.
  btfatlas::Tree tree(triangles.Triangles.cbegin(), triangles.Triangles.cend());
  tree.accelerate_distance_queries();
  double bounds[6];
  atlas->GetBounds(bounds);
  const double diagonal = std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
    (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
    (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));
  std::vector<std::size_t> nearest(V);
  std::vector<double> distance(V), closestWeights(3 * V);
  vtkPoints* retiledPoints = retiled->GetPoints();
  vtkSMPTools::For(0, V,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType v = begin; v < end; ++v)
      {
        double p[3];
        retiledPoints->GetPoint(v, p);
        nearest[v] = btfatlas::Closest(tree, triangles, p, &closestWeights[3 * v], distance[v]);
      }
    });
  const vtkIdType farthest =
    static_cast<vtkIdType>(std::max_element(distance.begin(), distance.end()) - distance.begin());
  const double relativeDistance = diagonal > 0.0 ? distance[farthest] / diagonal : 0.0;
  if (!(relativeDistance <= this->MaximumDistance))
  {
    vtkErrorMacro(<< "the retiled mesh does not lie on the atlas surface: vertex " << farthest
                  << " is " << distance[farthest] << " from it (" << relativeDistance
                  << " of the atlas's diagonal, above MaximumDistance " << this->MaximumDistance
                  << ")");
    return 0;
  }
  this->UpdateProgress(0.1);

  // Vertex spacings and the splat targets (one per chart within reach).
  const std::vector<double> areas = VertexAreas(retiledTriangles, V);
  double meanArea = 0.0;
  vtkIdType withArea = 0;
  for (double a : areas)
  {
    if (a > 0.0)
    {
      meanArea += a;
      ++withArea;
    }
  }
  meanArea = withArea ? meanArea / withArea : 0.0;
  const bool sinc = this->Kernel == WindowedSinc;
  const double s = this->FootprintScale;
  const double kernelScale = sinc ? 2.0 * s : s; // V = (kernelScale h)^2 M M^T + I / 4
  const double support = sinc ? 2.0 : 3.0;       // in units of the kernel's r
  const double normalization = sinc ? LanczosMoment() : 1.0;
  std::vector<std::vector<Target>> targets(V);
  vtkSMPTools::For(0, V,
    [&](vtkIdType begin, vtkIdType end)
    {
      std::vector<btfatlas::Primitive::Id> hits;
      for (vtkIdType v = begin; v < end; ++v)
      {
        const double area = areas[v] > 0.0 ? areas[v] : meanArea;
        const double h = std::sqrt(2.0 * area / std::sqrt(3.0));
        // The support on the surface, with the prefilter's part in units of
        // length through the nearest triangle's smallest scale (texels per
        // unit length), so that texels near a seam that the texture-space
        // footprint covers get the splat in both charts.
        const double scale = SmallestScale(maps[nearest[v]]);
        const double radius = support *
          std::sqrt(kernelScale * kernelScale * h * h +
            (scale > 0.0 ? PrefilterVariance / (scale * scale) : 0.0));
        double p[3];
        retiledPoints->GetPoint(v, p);
        targets[v].push_back({ nearest[v], chartOf[nearest[v]] });
        hits.clear();
        tree.all_intersected_primitives(CGAL::Bbox_3(p[0] - radius, p[1] - radius, p[2] - radius,
                                          p[0] + radius, p[1] + radius, p[2] + radius),
          std::back_inserter(hits));
        const btfatlas::Point query(p[0], p[1], p[2]);
        std::map<int, std::pair<double, std::size_t>> others;
        for (const auto& hit : hits)
        {
          const std::size_t t = static_cast<std::size_t>(hit - triangles.Triangles.cbegin());
          const int chart = chartOf[t];
          if (chart == chartOf[nearest[v]])
          {
            continue;
          }
          const double d2 = CGAL::squared_distance(query, *hit);
          if (d2 > radius * radius)
          {
            continue;
          }
          auto it = others.find(chart);
          if (it == others.end() || d2 < it->second.first ||
            (d2 == it->second.first && t < it->second.second))
          {
            others[chart] = { d2, t };
          }
        }
        for (const auto& other : others)
        {
          targets[v].push_back({ other.second.second, other.first });
        }
      }
    });
  this->UpdateProgress(0.2);

  // Chart labels of the texels.
  const vtkIdType texels = static_cast<vtkIdType>(X) * Y;
  std::vector<int> label;
  std::vector<char> inside;
  std::vector<double> weight, sums;
  try
  {
    label.assign(texels, -1);
    inside.assign(texels, 0);
    weight.assign(texels, 0.0);
    sums.assign(static_cast<std::size_t>(texels) * K, 0.0);
  }
  catch (const std::bad_alloc&)
  {
    vtkErrorMacro(<< "cannot allocate the " << X << " x " << Y << " x " << K << " accumulation");
    return 0;
  }
  for (std::size_t t = 0; t < T; ++t)
  {
    const double(*q)[2] = maps[t].Texel;
    const double det =
      (q[1][0] - q[0][0]) * (q[2][1] - q[0][1]) - (q[2][0] - q[0][0]) * (q[1][1] - q[0][1]);
    if (det != 0.0 && std::isfinite(det))
    {
      const long long x0 =
        static_cast<long long>(std::ceil(std::min({ q[0][0], q[1][0], q[2][0] })));
      const long long x1 =
        static_cast<long long>(std::floor(std::max({ q[0][0], q[1][0], q[2][0] })));
      const long long y0 =
        static_cast<long long>(std::ceil(std::min({ q[0][1], q[1][1], q[2][1] })));
      const long long y1 =
        static_cast<long long>(std::floor(std::max({ q[0][1], q[1][1], q[2][1] })));
      for (long long y = y0; y <= y1 && y - y0 < Y; ++y)
      {
        for (long long x = x0; x <= x1 && x - x0 < X; ++x)
        {
          double b[3];
          b[1] = ((x - q[0][0]) * (q[2][1] - q[0][1]) - (q[2][0] - q[0][0]) * (y - q[0][1])) / det;
          b[2] = ((q[1][0] - q[0][0]) * (y - q[0][1]) - (x - q[0][0]) * (q[1][1] - q[0][1])) / det;
          b[0] = 1.0 - b[1] - b[2];
          if (b[0] >= -1e-12 && b[1] >= -1e-12 && b[2] >= -1e-12)
          {
            const vtkIdType id = Wrap(x, X) + static_cast<vtkIdType>(X) * Wrap(y, Y);
            if (label[id] < 0)
            {
              label[id] = chartOf[t];
              inside[id] = 1;
            }
          }
        }
      }
    }
  }
  for (std::size_t t = 0; t < T; ++t)
  {
    const double(*q)[2] = maps[t].Texel;
    const long long x0 =
      static_cast<long long>(std::floor(std::min({ q[0][0], q[1][0], q[2][0] }) - 0.5));
    const long long x1 =
      static_cast<long long>(std::ceil(std::max({ q[0][0], q[1][0], q[2][0] }) + 0.5));
    const long long y0 =
      static_cast<long long>(std::floor(std::min({ q[0][1], q[1][1], q[2][1] }) - 0.5));
    const long long y1 =
      static_cast<long long>(std::ceil(std::max({ q[0][1], q[1][1], q[2][1] }) + 0.5));
    for (long long y = y0; y <= y1 && y - y0 <= Y; ++y)
    {
      for (long long x = x0; x <= x1 && x - x0 <= X; ++x)
      {
        const vtkIdType id = Wrap(x, X) + static_cast<vtkIdType>(X) * Wrap(y, Y);
        if (label[id] < 0 &&
          SquareTouchesTriangle(static_cast<double>(x), static_cast<double>(y), q))
        {
          label[id] = chartOf[t];
        }
      }
    }
  }
  {
    std::deque<vtkIdType> queue;
    for (vtkIdType id = 0; id < texels; ++id)
    {
      if (label[id] >= 0)
      {
        queue.push_back(id);
      }
    }
    while (!queue.empty())
    {
      const vtkIdType id = queue.front();
      queue.pop_front();
      const int x = static_cast<int>(id % X), y = static_cast<int>(id / X);
      // The 8 neighbours (Chebyshev distance): a bilinear read anywhere in a
      // chart's texels reaches the texels around them, the diagonal one at a
      // chart's corner included, which the 4 neighbours could give to the
      // chart across the gutter.
      vtkIdType next[8];
      for (int k = 0, d = 0; d < 9; ++d)
      {
        if (d != 4)
        {
          next[k++] = Wrap(x + d % 3 - 1, X) + static_cast<vtkIdType>(X) * Wrap(y + d / 3 - 1, Y);
        }
      }
      for (vtkIdType n : next)
      {
        if (label[n] < 0)
        {
          label[n] = label[id];
          queue.push_back(n);
        }
      }
    }
  }
  this->UpdateProgress(0.3);

  // The reconstruction T: per-vertex coefficients (V x K) to texel values
  // (sums, texels x K): the splats normalized by their weights, the charts
  // no splat reached, the pull-push. T is linear in the coefficients (the
  // weights and confidences do not depend on them); the first pass
  // accumulates the weights, the coverage and the empty charts.
  vtkIdType insideTexels = 0, covered = 0;
  int emptyCharts = 0;
  std::vector<vtkIdType> fillVertex(charts, -1);
  auto splat = [&](const std::vector<double>& coefficients, bool first) -> bool
  {
    std::fill(sums.begin(), sums.end(), 0.0);
    for (vtkIdType v = 0; v < V; ++v)
    {
      if (v % 4096 == 0)
      {
        if (first)
        {
          this->UpdateProgress(0.3 + 0.4 * static_cast<double>(v) / V);
        }
        if (this->GetAbortExecute())
        {
          return false;
        }
      }
      const double* g = &coefficients[static_cast<std::size_t>(v) * K];
      const double area = areas[v] > 0.0 ? areas[v] : meanArea;
      const double h = std::sqrt(2.0 * area / std::sqrt(3.0));
      double p[3];
      retiledPoints->GetPoint(v, p);
      for (const Target& target : targets[v])
      {
        const TriangleMap& map = maps[target.Triangle];
        double corners[3][3], b[3];
        btfatlas::Corners(triangles, target.Triangle, corners);
        if (!map.Valid || !btfatlas::PlaneBarycentric(corners[0], corners[1], corners[2], p, b))
        {
          continue;
        }
        const double cx = b[0] * map.Texel[0][0] + b[1] * map.Texel[1][0] + b[2] * map.Texel[2][0];
        const double cy = b[0] * map.Texel[0][1] + b[1] * map.Texel[1][1] + b[2] * map.Texel[2][1];
        const double(*M)[2] = map.M;
        const double k2 = kernelScale * kernelScale * h * h;
        const double vxx = k2 * (M[0][0] * M[0][0] + M[0][1] * M[0][1]) + PrefilterVariance;
        const double vxy = k2 * (M[0][0] * M[1][0] + M[0][1] * M[1][1]);
        const double vyy = k2 * (M[1][0] * M[1][0] + M[1][1] * M[1][1]) + PrefilterVariance;
        const double detV = vxx * vyy - vxy * vxy;
        const double ixx = vyy / detV, ixy = -vxy / detV, iyy = vxx / detV;
        const double mass = area * std::abs(M[0][0] * M[1][1] - M[0][1] * M[1][0]) /
          (2.0 * vtkMath::Pi() * std::sqrt(detV) * normalization);
        const double rx = support * std::sqrt(vxx), ry = support * std::sqrt(vyy);
        if (!(rx < X && ry < Y))
        {
          continue;
        }
        const long long x0 = static_cast<long long>(std::ceil(cx - rx));
        const long long x1 = static_cast<long long>(std::floor(cx + rx));
        const long long y0 = static_cast<long long>(std::ceil(cy - ry));
        const long long y1 = static_cast<long long>(std::floor(cy + ry));
        for (long long y = y0; y <= y1; ++y)
        {
          const double dy = y - cy;
          const vtkIdType row = static_cast<vtkIdType>(X) * Wrap(y, Y);
          for (long long x = x0; x <= x1; ++x)
          {
            const double dx = x - cx;
            const double q = ixx * dx * dx + 2.0 * ixy * dx * dy + iyy * dy * dy;
            if (q >= support * support)
            {
              continue;
            }
            const vtkIdType id = Wrap(x, X) + row;
            if (label[id] != target.Chart)
            {
              continue;
            }
            const double w = mass * (sinc ? Lanczos(std::sqrt(q)) : std::exp(-0.5 * q));
            if (first)
            {
              weight[id] += w;
            }
            double* sum = &sums[static_cast<std::size_t>(id) * K];
            for (int k = 0; k < K; ++k)
            {
              sum[k] += w * g[k];
            }
          }
        }
      }
    }
    return true;
  };
  auto normalize = [&](bool first)
  {
    std::vector<double> chartWeight(first ? charts : 0, 0.0);
    for (vtkIdType id = 0; id < texels; ++id)
    {
      double* sum = &sums[static_cast<std::size_t>(id) * K];
      if (weight[id] > EmptyWeight)
      {
        for (int k = 0; k < K; ++k)
        {
          sum[k] /= weight[id];
        }
      }
      else if (first)
      {
        weight[id] = 0.0;
      }
      if (first)
      {
        chartWeight[label[id]] += weight[id];
        insideTexels += inside[id];
        covered += inside[id] && weight[id] >= FullWeight;
      }
    }
    if (first)
    {
      // Charts no splat reached: the value of the vertex nearest their first
      // triangle's centroid.
      std::vector<char> present(charts, 0);
      std::vector<std::size_t> firstTriangle(charts, 0);
      for (std::size_t t = T; t-- > 0;)
      {
        present[chartOf[t]] = 1;
        firstTriangle[chartOf[t]] = t;
      }
      vtkNew<vtkStaticPointLocator> locator;
      for (int c = 0; c < charts; ++c)
      {
        if (!present[c] || chartWeight[c] > 0.0)
        {
          continue;
        }
        if (emptyCharts++ == 0)
        {
          locator->SetDataSet(retiled);
          locator->BuildLocator();
        }
        const auto& centroid = CGAL::centroid(triangles.Triangles[firstTriangle[c]]);
        const double x[3] = { centroid.x(), centroid.y(), centroid.z() };
        fillVertex[c] = locator->FindClosestPoint(x);
      }
    }
    if (emptyCharts > 0)
    {
      for (vtkIdType id = 0; id < texels; ++id)
      {
        const vtkIdType v = fillVertex[label[id]];
        if (v >= 0)
        {
          // G' itself: the refinements' coefficients are corrections for
          // the splats' blur, which this chart does not have.
          gprime->GetTuple(v, &sums[static_cast<std::size_t>(id) * K]);
          weight[id] = 1.0;
        }
      }
    }
  };

  // Pull-push within each chart's bounding box.
  std::vector<std::array<int, 4>> box(charts, { X, Y, -1, -1 });
  for (vtkIdType id = 0; id < texels; ++id)
  {
    auto& b = box[label[id]];
    const int x = static_cast<int>(id % X), y = static_cast<int>(id / X);
    b = { std::min(b[0], x), std::min(b[1], y), std::max(b[2], x), std::max(b[3], y) };
  }
  auto pullPush = [&](int c)
  {
    const int bx = box[c][0], by = box[c][1];
    std::vector<Level> levels(1);
    Level& base = levels[0];
    base.W = box[c][2] - bx + 1;
    base.H = box[c][3] - by + 1;
    base.Mask.assign(static_cast<std::size_t>(base.W) * base.H, 0);
    base.Confidence.assign(base.Mask.size(), 0.0);
    bool complete = true;
    for (int y = 0; y < base.H; ++y)
    {
      for (int x = 0; x < base.W; ++x)
      {
        const vtkIdType id = bx + x + static_cast<vtkIdType>(X) * (by + y);
        const std::size_t i = x + static_cast<std::size_t>(base.W) * y;
        base.Mask[i] = label[id] == c;
        base.Confidence[i] = base.Mask[i] ? std::min(1.0, weight[id] / FullWeight) : 0.0;
        complete = complete && (!base.Mask[i] || base.Confidence[i] >= 1.0);
      }
    }
    if (complete)
    {
      return;
    }
    auto value = [&](std::size_t level, int x, int y) -> double*
    {
      if (level == 0)
      {
        return &sums[static_cast<std::size_t>(bx + x + static_cast<vtkIdType>(X) * (by + y)) * K];
      }
      return &levels[level].Values[(x + static_cast<std::size_t>(levels[level].W) * y) * K];
    };
    // Pull.
    while (levels.back().W > 1 || levels.back().H > 1)
    {
      const std::size_t l = levels.size() - 1;
      Level coarse;
      coarse.W = (levels[l].W + 1) / 2;
      coarse.H = (levels[l].H + 1) / 2;
      const std::size_t n = static_cast<std::size_t>(coarse.W) * coarse.H;
      coarse.Mask.assign(n, 0);
      coarse.Confidence.assign(n, 0.0);
      coarse.Values.assign(n * K, 0.0);
      levels.push_back(std::move(coarse));
      const Level& fine = levels[l];
      Level& next = levels[l + 1];
      for (int y = 0; y < next.H; ++y)
      {
        for (int x = 0; x < next.W; ++x)
        {
          const std::size_t i = x + static_cast<std::size_t>(next.W) * y;
          double total = 0.0;
          double* out = &next.Values[i * K];
          for (int j = 0; j < 4; ++j)
          {
            const int fx = 2 * x + (j & 1), fy = 2 * y + (j >> 1);
            if (fx >= fine.W || fy >= fine.H)
            {
              continue;
            }
            const std::size_t f = fx + static_cast<std::size_t>(fine.W) * fy;
            if (!fine.Mask[f])
            {
              continue;
            }
            next.Mask[i] = 1;
            const double confidence = fine.Confidence[f];
            if (confidence > 0.0)
            {
              const double* in = value(l, fx, fy);
              for (int k = 0; k < K; ++k)
              {
                out[k] += confidence * in[k];
              }
              total += confidence;
            }
          }
          if (total > 0.0)
          {
            for (int k = 0; k < K; ++k)
            {
              out[k] /= total;
            }
          }
          next.Confidence[i] = std::min(1.0, total);
        }
      }
    }
    // Push.
    std::vector<double> up(K);
    for (std::size_t l = levels.size() - 1; l-- > 0;)
    {
      const Level& coarse = levels[l + 1];
      const Level& fine = levels[l];
      for (int y = 0; y < fine.H; ++y)
      {
        for (int x = 0; x < fine.W; ++x)
        {
          const std::size_t f = x + static_cast<std::size_t>(fine.W) * y;
          const double confidence = fine.Confidence[f];
          if (!fine.Mask[f] || confidence >= 1.0)
          {
            continue;
          }
          const double cx = (x + 0.5) / 2.0 - 0.5, cy = (y + 0.5) / 2.0 - 0.5;
          const int x0 = static_cast<int>(std::floor(cx)), y0 = static_cast<int>(std::floor(cy));
          const double ax = cx - x0, ay = cy - y0;
          std::fill(up.begin(), up.end(), 0.0);
          double total = 0.0;
          for (int j = 0; j < 4; ++j)
          {
            const int qx = std::min(std::max(x0 + (j & 1), 0), coarse.W - 1);
            const int qy = std::min(std::max(y0 + (j >> 1), 0), coarse.H - 1);
            const std::size_t q = qx + static_cast<std::size_t>(coarse.W) * qy;
            const double w = ((j & 1) ? ax : 1.0 - ax) * ((j >> 1) ? ay : 1.0 - ay);
            if (!coarse.Mask[q] || w <= 0.0)
            {
              continue;
            }
            const double* in = &coarse.Values[q * K];
            for (int k = 0; k < K; ++k)
            {
              up[k] += w * in[k];
            }
            total += w;
          }
          double* out = value(l, x, y);
          for (int k = 0; k < K; ++k)
          {
            out[k] = confidence * out[k] + (1.0 - confidence) * (up[k] / total);
          }
        }
      }
    }
  };
  auto reconstruct = [&](const std::vector<double>& coefficients, bool first) -> bool
  {
    if (!splat(coefficients, first))
    {
      return false;
    }
    normalize(first);
    // Each chart reads and writes only its own texels: the charts in parallel.
    vtkSMPTools::For(0, charts, 1,
      [&](int begin, int end)
      {
        for (int c = begin; c < end; ++c)
        {
          if (box[c][2] >= 0)
          {
            pullPush(c);
          }
        }
      });
    return true;
  };

  // Splatting G', then the refinements: each splats the residual of the
  // texture read back (bilinear) at the retiled vertices, so that the
  // coefficients c converge to those whose reconstruction T c reads back as
  // G' (the normalized kernel alone is a local mean, which blurs G' at the
  // vertex spacing: Richardson's iteration c <- c + G' - B T c).
  std::vector<double> target(static_cast<std::size_t>(V) * K);
  for (vtkIdType v = 0; v < V; ++v)
  {
    gprime->GetTuple(v, &target[static_cast<std::size_t>(v) * K]);
  }
  std::vector<double> closestUV(2 * static_cast<std::size_t>(V));
  for (vtkIdType v = 0; v < V; ++v)
  {
    const auto& ids = triangles.Ids[nearest[v]];
    for (int k = 0; k < 3; ++k)
    {
      closestUV[2 * v] += closestWeights[3 * v + k] * tcoords->GetComponent(ids[k], 0);
      closestUV[2 * v + 1] += closestWeights[3 * v + k] * tcoords->GetComponent(ids[k], 1);
    }
  }
  std::vector<double> coefficients = target, previous, residual(target.size());
  if (!reconstruct(coefficients, true))
  {
    output->Initialize();
    return 0;
  }
  this->UpdateProgress(0.7);
  // The residual G' - B T c at the vertices, and its sum of squares.
  auto residualSquares = [&]()
  {
    vtkSMPTools::For(0, V,
      [&](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType v = begin; v < end; ++v)
        {
          vtkIdType ids[4];
          double weights[4];
          BilinearTexels(X, Y, closestUV[2 * v], closestUV[2 * v + 1], ids, weights);
          double* r = &residual[static_cast<std::size_t>(v) * K];
          const double* g = &target[static_cast<std::size_t>(v) * K];
          std::copy_n(g, K, r);
          for (int j = 0; j < 4; ++j)
          {
            const double* in = &sums[static_cast<std::size_t>(ids[j]) * K];
            for (int k = 0; k < K; ++k)
            {
              r[k] -= weights[j] * in[k];
            }
          }
        }
      });
    double squares = 0.0;
    for (double r : residual)
    {
      squares += r * r;
    }
    return squares;
  };
  // Each pass adds the residual; a pass that makes the residual larger (the
  // windowed sinc's negative lobes can make T's mean of the vertices
  // amplify it) is undone and ends the refinements.
  double squares = this->Refinements > 0 ? residualSquares() : 0.0;
  int refinements = 0;
  for (int pass = 0; pass < this->Refinements; ++pass)
  {
    previous = coefficients;
    for (std::size_t i = 0; i < coefficients.size(); ++i)
    {
      coefficients[i] += residual[i];
    }
    if (!reconstruct(coefficients, false))
    {
      output->Initialize();
      return 0;
    }
    const double next = residualSquares();
    if (!(next < squares))
    {
      coefficients.swap(previous);
      if (!reconstruct(coefficients, false))
      {
        output->Initialize();
        return 0;
      }
      break;
    }
    squares = next;
    ++refinements;
    this->UpdateProgress(0.7 + 0.2 * (pass + 1) / this->Refinements);
  }
  this->UpdateProgress(0.9);

  // The output model.
  if (!output->AllocateSharingPAFs(model, X, Y))
  {
    vtkErrorMacro(<< "cannot allocate a " << X << " x " << Y << " model of " << N << " terms");
    return 0;
  }
  for (int c = 0; c < C; ++c)
  {
    float* out = output->GetGeometryMaps(c)->GetPointer(0);
    for (vtkIdType id = 0; id < texels; ++id)
    {
      const double* in = &sums[static_cast<std::size_t>(id) * K + c * Ng];
      for (int i = 0; i < Ng; ++i)
      {
        out[id * N + i] = static_cast<float>(in[i]);
      }
    }
  }

  // Measurements: readback at the retiled vertices, seams, interior neighbours.
  std::vector<double> read(K), g(K);
  double errorSquares = 0.0, valueSquares = 0.0;
  for (vtkIdType v = 0; v < V; ++v)
  {
    ReadBack(output, Ng, closestUV[2 * v], closestUV[2 * v + 1], read.data());
    gprime->GetTuple(v, g.data());
    for (int k = 0; k < K; ++k)
    {
      errorSquares += (read[k] - g[k]) * (read[k] - g[k]);
      valueSquares += g[k] * g[k];
    }
  }
  std::vector<int> pointChart(atlas->GetNumberOfPoints(), -1);
  for (std::size_t t = 0; t < T; ++t)
  {
    for (vtkIdType id : triangles.Ids[t])
    {
      pointChart[id] = chartOf[t];
    }
  }
  std::map<std::array<double, 3>, std::map<int, vtkIdType>> positions;
  for (vtkIdType id = 0; id < atlas->GetNumberOfPoints(); ++id)
  {
    if (pointChart[id] >= 0)
    {
      std::array<double, 3> x;
      atlas->GetPoint(id, x.data());
      positions[x].emplace(pointChart[id], id);
    }
  }
  double seamSquares = 0.0;
  vtkIdType seamPairs = 0;
  std::vector<double> other(K);
  for (const auto& position : positions)
  {
    for (auto a = position.second.begin(); a != position.second.end(); ++a)
    {
      ReadBack(output, Ng, tcoords->GetComponent(a->second, 0), tcoords->GetComponent(a->second, 1),
        read.data());
      for (auto b = std::next(a); b != position.second.end(); ++b)
      {
        ReadBack(output, Ng, tcoords->GetComponent(b->second, 0),
          tcoords->GetComponent(b->second, 1), other.data());
        for (int k = 0; k < K; ++k)
        {
          seamSquares += (read[k] - other[k]) * (read[k] - other[k]);
        }
        ++seamPairs;
      }
    }
  }
  double interiorSquares = 0.0;
  vtkIdType interiorPairs = 0;
  for (vtkIdType id = 0; id < texels; ++id)
  {
    const int x = static_cast<int>(id % X), y = static_cast<int>(id / X);
    const vtkIdType next[2] = { x + 1 < X ? id + 1 : -1, y + 1 < Y ? id + X : -1 };
    for (vtkIdType n : next)
    {
      if (n < 0 || !inside[id] || !inside[n] || label[id] != label[n])
      {
        continue;
      }
      for (int k = 0; k < K; ++k)
      {
        const double d =
          sums[static_cast<std::size_t>(id) * K + k] - sums[static_cast<std::size_t>(n) * K + k];
        interiorSquares += d * d;
      }
      ++interiorPairs;
    }
  }

  vtkFieldData* fd = output->GetFieldData();
  auto addValue = [&](const char* name, double value) { vtkBTFMetrics::Add(fd, name, value); };
  addValue(MAXIMUM_DISTANCE(), relativeDistance);
  addValue(READBACK_ERROR(), valueSquares > 0.0 ? std::sqrt(errorSquares / valueSquares) : 0.0);
  addValue(SEAM_JUMP(), seamPairs ? std::sqrt(seamSquares / seamPairs) : 0.0);
  addValue(INTERIOR_JUMP(), interiorPairs ? std::sqrt(interiorSquares / interiorPairs) : 0.0);
  addValue(COVERAGE(), insideTexels ? static_cast<double>(covered) / insideTexels : 0.0);
  addValue(EMPTY_CHARTS(), emptyCharts);
  addValue(REFINEMENTS(), refinements);
  addValue(SECONDS(), vtkBTFMetrics::SecondsSince(start));
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkBTFSplatGeometryMaps::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TextureSize: " << this->TextureSize[0] << " x " << this->TextureSize[1] << "\n";
  os << indent << "Kernel: " << (this->Kernel == WindowedSinc ? "WindowedSinc" : "Gaussian")
     << "\n";
  os << indent << "FootprintScale: " << this->FootprintScale << "\n";
  os << indent << "Refinements: " << this->Refinements << "\n";
  os << indent << "MaximumDistance: " << this->MaximumDistance << "\n";
  os << indent << "GeometryMapsArrayName: "
     << (this->GeometryMapsArrayName ? this->GeometryMapsArrayName : "(none)") << "\n";
  os << indent
     << "ChartIdArrayName: " << (this->ChartIdArrayName ? this->ChartIdArrayName : "(none)")
     << "\n";
}
