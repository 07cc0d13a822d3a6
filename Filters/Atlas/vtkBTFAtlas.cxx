#include "vtkBTFAtlas.h"

#include "vtkBTFCleanSurface.h"
#include "vtkBTFMetrics.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <CGAL/Eigen_solver_traits.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_parameterization/ARAP_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/LSCM_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/parameterize.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <deque>
#include <functional>
#include <limits>
#include <map>
#include <numeric>
#include <queue>
#include <sstream>
#include <tuple>
#include <unordered_map>
#include <utility>
#include <vector>

vtkStandardNewMacro(vtkBTFAtlas);

namespace
{
using Kernel = CGAL::Simple_cartesian<double>;
using Point3 = Kernel::Point_3;
using Point2 = Kernel::Point_2;
using Mesh = CGAL::Surface_mesh<Point3>;
namespace SMP = CGAL::Surface_mesh_parameterization;

using Vec3 = std::array<double, 3>;
using UV = std::array<double, 2>;
using Faces = std::vector<vtkIdType>;

// CGAL's default solver for ARAP (Eigen's sparse LU), factored once per
// chart: ARAP's matrix is the same at every iteration, only the right-hand
// sides change (CGAL's traits would factor it twice per iteration).
class FactorOnce
  : public CGAL::Eigen_solver_traits<Eigen::SparseLU<CGAL::Eigen_sparse_matrix<double>::EigenType>>
{
  using Base =
    CGAL::Eigen_solver_traits<Eigen::SparseLU<CGAL::Eigen_sparse_matrix<double>::EigenType>>;

public:
  bool linear_solver(const Matrix& A, const Vector& B, Vector& X, NT& D)
  {
    if (!this->Factored)
    {
      if (!this->factor(A, D))
      {
        return false;
      }
      this->Factored = true;
    }
    D = 1;
    return this->Base::linear_solver(B, X);
  }

private:
  bool Factored = false;
};

// Texels between a chart's rectangle corner and its extent.
constexpr double Margin = 0.01;

Vec3 Sub(const Vec3& a, const Vec3& b)
{
  return { a[0] - b[0], a[1] - b[1], a[2] - b[2] };
}

double Dot(const Vec3& a, const Vec3& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

Vec3 Cross(const Vec3& a, const Vec3& b)
{
  return { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] };
}

Vec3 Unit(const Vec3& a, const Vec3& fallback)
{
  const double n = std::sqrt(Dot(a, a));
  return n > 0.0 ? Vec3{ a[0] / n, a[1] / n, a[2] / n } : fallback;
}

std::uint64_t EdgeKey(vtkIdType a, vtkIdType b)
{
  return (static_cast<std::uint64_t>(a) << 32) | static_cast<std::uint64_t>(b);
}

// The cleaned triangle mesh with what the charting needs.
struct Surface
{
  std::vector<Vec3> P;
  std::vector<std::array<vtkIdType, 3>> T;
  std::vector<Vec3> N;   // unit face normals
  std::vector<double> A; // face areas
  std::vector<Vec3> C;   // face centroids
  // The face across edge k (corners k, k + 1); -1 on a border. Across is the
  // same but -1 on seams too: what chart growth may cross.
  std::vector<std::array<vtkIdType, 3>> Neighbor;
  std::vector<std::array<vtkIdType, 3>> Across;
};

void BuildSurface(vtkPolyData* clean, double seamAngle, Surface& s)
{
  const vtkIdType np = clean->GetNumberOfPoints();
  s.P.resize(np);
  for (vtkIdType i = 0; i < np; ++i)
  {
    clean->GetPoint(i, s.P[i].data());
  }
  vtkCellArray* polys = clean->GetPolys();
  const vtkIdType nf = polys->GetNumberOfCells();
  s.T.resize(nf);
  s.N.resize(nf);
  s.A.resize(nf);
  s.C.resize(nf);
  vtkIdType n;
  const vtkIdType* ids;
  std::unordered_map<std::uint64_t, std::pair<vtkIdType, int>> halfedges;
  halfedges.reserve(3 * nf);
  for (vtkIdType f = 0; f < nf; ++f)
  {
    polys->GetCellAtId(f, n, ids);
    s.T[f] = { ids[0], ids[1], ids[2] };
    const Vec3 c = Cross(Sub(s.P[ids[1]], s.P[ids[0]]), Sub(s.P[ids[2]], s.P[ids[0]]));
    s.A[f] = 0.5 * std::sqrt(Dot(c, c));
    s.N[f] = Unit(c, Vec3{ 0.0, 0.0, 1.0 });
    for (int d = 0; d < 3; ++d)
    {
      s.C[f][d] = (s.P[ids[0]][d] + s.P[ids[1]][d] + s.P[ids[2]][d]) / 3.0;
    }
    for (int k = 0; k < 3; ++k)
    {
      halfedges[EdgeKey(ids[k], ids[(k + 1) % 3])] = { f, k };
    }
  }
  const double cosSeam = std::cos(vtkMath::RadiansFromDegrees(seamAngle));
  s.Neighbor.assign(nf, { -1, -1, -1 });
  s.Across.assign(nf, { -1, -1, -1 });
  for (vtkIdType f = 0; f < nf; ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      auto it = halfedges.find(EdgeKey(s.T[f][(k + 1) % 3], s.T[f][k]));
      if (it != halfedges.end())
      {
        const vtkIdType g = it->second.first;
        s.Neighbor[f][k] = g;
        if (seamAngle >= 180.0 || Dot(s.N[f], s.N[g]) >= cosSeam)
        {
          s.Across[f][k] = g;
        }
      }
    }
  }
}

// Charts as a face -> chart map, grown and regrown as the class documents.
struct Charting
{
  const Surface& S;
  double CosCone;
  double Compactness;
  std::vector<int> Chart;
  int Count = 0;

  using Item = std::pair<double, vtkIdType>;
  using Queue = std::priority_queue<Item, std::vector<Item>, std::greater<Item>>;

  // Grows chart c from seed against its running mean normal.
  void GrowFrom(vtkIdType seed, int c)
  {
    Vec3 sum{ 0.0, 0.0, 0.0 };
    Queue queue;
    queue.push({ 0.0, seed });
    while (!queue.empty())
    {
      const vtkIdType f = queue.top().second;
      queue.pop();
      if (this->Chart[f] != -1)
      {
        continue;
      }
      const Vec3 axis = Unit(sum, this->S.N[seed]);
      if (f != seed && Dot(this->S.N[f], axis) < this->CosCone)
      {
        continue;
      }
      this->Chart[f] = c;
      for (int d = 0; d < 3; ++d)
      {
        sum[d] += this->S.A[f] * this->S.N[f][d];
      }
      const Vec3 now = Unit(sum, this->S.N[seed]);
      for (vtkIdType g : this->S.Across[f])
      {
        if (g >= 0 && this->Chart[g] == -1)
        {
          queue.push({ 1.0 - Dot(this->S.N[g], now), g });
        }
      }
    }
  }

  // New charts for the faces without one, seeded in id order.
  void GrowLeftovers()
  {
    for (vtkIdType f = 0; f < static_cast<vtkIdType>(this->Chart.size()); ++f)
    {
      if (this->Chart[f] == -1)
      {
        this->GrowFrom(f, this->Count++);
      }
    }
  }

  // Area-weighted mean normals of the charts.
  std::vector<Vec3> Axes() const
  {
    std::vector<Vec3> sums(this->Count, Vec3{ 0.0, 0.0, 0.0 });
    for (std::size_t f = 0; f < this->Chart.size(); ++f)
    {
      for (int d = 0; d < 3; ++d)
      {
        sums[this->Chart[f]][d] += this->S.A[f] * this->S.N[f][d];
      }
    }
    std::vector<Vec3> axes(this->Count);
    for (int c = 0; c < this->Count; ++c)
    {
      axes[c] = Unit(sums[c], Vec3{ 0.0, 0.0, 1.0 });
    }
    return axes;
  }

  // One Lloyd iteration: reseed every chart at its most central face, then
  // regrow all together against their fixed axes; leftovers seed new charts.
  void Lloyd()
  {
    const std::size_t nf = this->Chart.size();
    const std::vector<Vec3> axes = this->Axes();
    std::vector<int> depth(nf, -1);
    std::deque<vtkIdType> front;
    for (std::size_t f = 0; f < nf; ++f)
    {
      for (vtkIdType g : this->S.Neighbor[f])
      {
        if (g < 0 || this->Chart[g] != this->Chart[f])
        {
          depth[f] = 0;
          front.push_back(static_cast<vtkIdType>(f));
          break;
        }
      }
    }
    while (!front.empty())
    {
      const vtkIdType f = front.front();
      front.pop_front();
      for (vtkIdType g : this->S.Neighbor[f])
      {
        if (g >= 0 && depth[g] == -1)
        {
          depth[g] = depth[f] + 1;
          front.push_back(g);
        }
      }
    }
    std::vector<vtkIdType> seeds(this->Count, -1);
    for (std::size_t f = 0; f < nf; ++f)
    {
      const int c = this->Chart[f];
      const vtkIdType s = seeds[c];
      if (s < 0 || depth[f] > depth[s] ||
        (depth[f] == depth[s] && Dot(this->S.N[f], axes[c]) > Dot(this->S.N[s], axes[c])))
      {
        seeds[c] = static_cast<vtkIdType>(f);
      }
    }
    std::vector<double> radius2(this->Count, 0.0);
    for (std::size_t f = 0; f < nf; ++f)
    {
      radius2[this->Chart[f]] += this->S.A[f] / vtkMath::Pi();
    }
    std::fill(this->Chart.begin(), this->Chart.end(), -1);
    using Entry = std::tuple<double, vtkIdType, int>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
    for (int c = 0; c < this->Count; ++c)
    {
      this->Chart[seeds[c]] = c;
    }
    auto pushAround = [&](vtkIdType f, int c)
    {
      for (vtkIdType g : this->S.Across[f])
      {
        if (g >= 0 && this->Chart[g] == -1)
        {
          const Vec3 d = Sub(this->S.C[g], this->S.C[seeds[c]]);
          queue.push(Entry{
            1.0 - Dot(this->S.N[g], axes[c]) + this->Compactness * Dot(d, d) / radius2[c], g, c });
        }
      }
    };
    for (int c = 0; c < this->Count; ++c)
    {
      pushAround(seeds[c], c);
    }
    while (!queue.empty())
    {
      const vtkIdType f = std::get<1>(queue.top());
      const int c = std::get<2>(queue.top());
      queue.pop();
      if (this->Chart[f] != -1 || Dot(this->S.N[f], axes[c]) < this->CosCone)
      {
        continue;
      }
      this->Chart[f] = c;
      pushAround(f, c);
    }
    this->GrowLeftovers();
  }

  // Merges neighbouring charts while the union keeps its normal cone.
  // Border teeth: a face with two or three of its neighbours (across edges
  // that are not seams) in one other chart moves there, when its normal is
  // in that chart's cone and it is not the last face of its own; growth on a
  // coarse mesh leaves such one-face teeth along chart borders, which cost
  // texture room in the packing. Until nothing moves, at most `passes`.
  void Smooth(int passes)
  {
    const std::size_t nf = this->Chart.size();
    std::vector<vtkIdType> sizes(this->Count, 0);
    for (int c : this->Chart)
    {
      ++sizes[c];
    }
    for (int pass = 0; pass < passes; ++pass)
    {
      const std::vector<Vec3> axes = this->Axes();
      bool moved = false;
      for (std::size_t f = 0; f < nf; ++f)
      {
        const int own = this->Chart[f];
        std::array<int, 3> charts{ -1, -1, -1 };
        for (int k = 0; k < 3; ++k)
        {
          const vtkIdType g = this->S.Across[f][k];
          charts[k] = g >= 0 ? this->Chart[g] : -1;
        }
        for (int k = 0; k < 3; ++k)
        {
          const int other = charts[k];
          if (other < 0 || other == own || std::count(charts.begin(), charts.end(), other) < 2)
          {
            continue;
          }
          if (sizes[own] > 1 && Dot(this->S.N[f], axes[other]) >= this->CosCone)
          {
            this->Chart[f] = other;
            --sizes[own];
            ++sizes[other];
            moved = true;
          }
          break;
        }
      }
      if (!moved)
      {
        break;
      }
    }
  }

  void Merge()
  {
    const std::size_t nf = this->Chart.size();
    for (int pass = 0; pass < 30; ++pass)
    {
      std::vector<Faces> faces(this->Count);
      std::vector<Vec3> sums(this->Count, Vec3{ 0.0, 0.0, 0.0 });
      std::vector<double> areas(this->Count, 0.0);
      std::vector<std::map<int, double>> shared(this->Count), touching(this->Count);
      std::vector<double> perimeters(this->Count, 0.0);
      for (std::size_t f = 0; f < nf; ++f)
      {
        const int c = this->Chart[f];
        faces[c].push_back(static_cast<vtkIdType>(f));
        areas[c] += this->S.A[f];
        for (int d = 0; d < 3; ++d)
        {
          sums[c][d] += this->S.A[f] * this->S.N[f][d];
        }
        for (int k = 0; k < 3; ++k)
        {
          const vtkIdType g = this->S.Neighbor[f][k];
          if (g >= 0 && this->Chart[g] == c)
          {
            continue;
          }
          const Vec3 e = Sub(this->S.P[this->S.T[f][(k + 1) % 3]], this->S.P[this->S.T[f][k]]);
          const double length = std::sqrt(Dot(e, e));
          perimeters[c] += length;
          if (g >= 0)
          {
            touching[c][this->Chart[g]] += length;
            if (this->S.Across[f][k] >= 0)
            {
              shared[c][this->Chart[g]] += length;
            }
          }
        }
      }
      std::vector<int> order(this->Count);
      std::iota(order.begin(), order.end(), 0);
      std::stable_sort(
        order.begin(), order.end(), [&](int a, int b) { return areas[a] < areas[b]; });
      std::vector<int> into(this->Count, -1);
      std::vector<bool> changed(this->Count, false);
      bool merged = false;
      for (int c : order)
      {
        if (changed[c])
        {
          continue;
        }
        std::vector<std::pair<double, int>> candidates;
        for (const auto& entry : shared[c])
        {
          candidates.push_back({ -entry.second, entry.first });
        }
        std::sort(candidates.begin(), candidates.end());
        for (const auto& candidate : candidates)
        {
          const int d = candidate.second;
          if (changed[d])
          {
            continue;
          }
          const Vec3 axis =
            Unit(Vec3{ sums[c][0] + sums[d][0], sums[c][1] + sums[d][1], sums[c][2] + sums[d][2] },
              Vec3{ 0.0, 0.0, 1.0 });
          auto inCone = [&](vtkIdType f) { return Dot(this->S.N[f], axis) >= this->CosCone; };
          // No less round (perimeter^2 / area) than the less round of the two.
          auto roundness = [](double perimeter, double area)
          { return perimeter * perimeter / area; };
          const double perimeter = perimeters[c] + perimeters[d] - 2 * touching[c][d];
          if (roundness(perimeter, areas[c] + areas[d]) <=
              std::max(roundness(perimeters[c], areas[c]), roundness(perimeters[d], areas[d])) &&
            std::all_of(faces[c].begin(), faces[c].end(), inCone) &&
            std::all_of(faces[d].begin(), faces[d].end(), inCone))
          {
            into[c] = d;
            changed[c] = changed[d] = true;
            merged = true;
            break;
          }
        }
      }
      if (!merged)
      {
        break;
      }
      std::vector<int> number(this->Count, -1);
      int count = 0;
      for (int c = 0; c < this->Count; ++c)
      {
        if (into[c] == -1)
        {
          number[c] = count++;
        }
      }
      for (int& c : this->Chart)
      {
        c = number[into[c] == -1 ? c : into[c]];
      }
      this->Count = count;
    }
  }
};

// The local vertices of a set of faces, in order of first use, and the
// faces on them.
struct Patch
{
  std::vector<vtkIdType> Vertices;
  std::vector<std::array<vtkIdType, 3>> Triangles;
};

Patch MakePatch(const Surface& s, const Faces& faces)
{
  Patch patch;
  std::unordered_map<vtkIdType, vtkIdType> local;
  for (vtkIdType f : faces)
  {
    std::array<vtkIdType, 3> t;
    for (int k = 0; k < 3; ++k)
    {
      auto found = local.emplace(s.T[f][k], static_cast<vtkIdType>(patch.Vertices.size()));
      if (found.second)
      {
        patch.Vertices.push_back(s.T[f][k]);
      }
      t[k] = found.first->second;
    }
    patch.Triangles.push_back(t);
  }
  return patch;
}

// Faces reached by hops across shared edges from start (-1: not reached).
std::vector<int> Hops(const Surface& s, const std::unordered_map<vtkIdType, int>& in,
  const std::vector<vtkIdType>& from)
{
  std::vector<int> hops(in.size(), -1);
  std::deque<vtkIdType> front;
  for (vtkIdType f : from)
  {
    hops[in.at(f)] = 0;
    front.push_back(f);
  }
  while (!front.empty())
  {
    const vtkIdType f = front.front();
    front.pop_front();
    for (vtkIdType g : s.Neighbor[f])
    {
      auto it = g >= 0 ? in.find(g) : in.end();
      if (it != in.end() && hops[it->second] == -1)
      {
        hops[it->second] = hops[in.at(f)] + 1;
        front.push_back(g);
      }
    }
  }
  return hops;
}

// Whether the faces form a topological disk: edge-connected, V - E + F = 1,
// one boundary loop that visits each of its vertices once.
bool IsDisk(const Surface& s, const Faces& faces)
{
  std::unordered_map<vtkIdType, int> in;
  for (std::size_t i = 0; i < faces.size(); ++i)
  {
    in[faces[i]] = static_cast<int>(i);
  }
  const std::vector<int> hops = Hops(s, in, { faces[0] });
  if (std::find(hops.begin(), hops.end(), -1) != hops.end())
  {
    return false;
  }
  std::unordered_map<std::uint64_t, int> edges;
  std::unordered_map<vtkIdType, int> vertices;
  for (vtkIdType f : faces)
  {
    for (int k = 0; k < 3; ++k)
    {
      const vtkIdType a = s.T[f][k], b = s.T[f][(k + 1) % 3];
      ++edges[EdgeKey(std::min(a, b), std::max(a, b))];
      vertices[a] = 0;
    }
  }
  const long chi = static_cast<long>(vertices.size()) - static_cast<long>(edges.size()) +
    static_cast<long>(faces.size());
  if (chi != 1)
  {
    return false;
  }
  std::unordered_map<vtkIdType, vtkIdType> next;
  for (vtkIdType f : faces)
  {
    for (int k = 0; k < 3; ++k)
    {
      const vtkIdType a = s.T[f][k], b = s.T[f][(k + 1) % 3];
      if (edges[EdgeKey(std::min(a, b), std::max(a, b))] == 1 && !next.emplace(a, b).second)
      {
        return false;
      }
    }
  }
  if (next.empty())
  {
    return false;
  }
  std::size_t steps = 0;
  const vtkIdType start = next.begin()->first;
  vtkIdType v = start;
  do
  {
    auto it = next.find(v);
    if (it == next.end())
    {
      return false;
    }
    v = it->second;
    ++steps;
  } while (v != start && steps <= next.size());
  return v == start && steps == next.size();
}

// Splits faces (at least two) in two: those nearer (in hops) to one or the
// other of two most distant faces; a face-disconnected set is split into the
// part reached from its first face and the rest.
std::pair<Faces, Faces> Split(const Surface& s, const Faces& faces)
{
  std::unordered_map<vtkIdType, int> in;
  for (std::size_t i = 0; i < faces.size(); ++i)
  {
    in[faces[i]] = static_cast<int>(i);
  }
  std::pair<Faces, Faces> parts;
  std::vector<int> hops = Hops(s, in, { faces[0] });
  if (std::find(hops.begin(), hops.end(), -1) != hops.end())
  {
    for (std::size_t i = 0; i < faces.size(); ++i)
    {
      (hops[i] >= 0 ? parts.first : parts.second).push_back(faces[i]);
    }
    return parts;
  }
  auto farthest = [&](const std::vector<int>& h)
  { return faces[std::max_element(h.begin(), h.end()) - h.begin()]; };
  const vtkIdType a = farthest(hops);
  const std::vector<int> fromA = Hops(s, in, { a });
  const vtkIdType b = farthest(fromA);
  const std::vector<int> fromB = Hops(s, in, { b });
  for (std::size_t i = 0; i < faces.size(); ++i)
  {
    const bool first = fromA[i] < fromB[i] || (fromA[i] == fromB[i] && faces[i] < b);
    (first ? parts.first : parts.second).push_back(faces[i]);
  }
  return parts;
}

// Sander et al.'s stretch of one triangle: false when its texture area is
// not positive. a2: texture area; l2: (G^2 + g^2) / 2; linf: G.
bool TriangleStretch(const Vec3& q1, const Vec3& q2, const Vec3& q3, const UV& p1, const UV& p2,
  const UV& p3, double& a2, double& l2, double& linf)
{
  a2 = 0.5 * ((p2[0] - p1[0]) * (p3[1] - p1[1]) - (p3[0] - p1[0]) * (p2[1] - p1[1]));
  if (!(a2 > 0.0))
  {
    return false;
  }
  Vec3 ss, st;
  for (int d = 0; d < 3; ++d)
  {
    ss[d] =
      (q1[d] * (p2[1] - p3[1]) + q2[d] * (p3[1] - p1[1]) + q3[d] * (p1[1] - p2[1])) / (2 * a2);
    st[d] =
      (q1[d] * (p3[0] - p2[0]) + q2[d] * (p1[0] - p3[0]) + q3[d] * (p2[0] - p1[0])) / (2 * a2);
  }
  const double a = Dot(ss, ss), b = Dot(ss, st), c = Dot(st, st);
  l2 = 0.5 * (a + c);
  linf = std::sqrt(0.5 * ((a + c) + std::sqrt((a - c) * (a - c) + 4 * b * b)));
  return std::isfinite(l2) && std::isfinite(linf);
}

// Stretch sums over triangles: sum A3, sum A2, sum A3 L2^2, max Linf.
struct StretchSum
{
  double A3 = 0.0, A2 = 0.0, L2 = 0.0, LInf = 0.0;
  vtkIdType Flipped = 0;
  void Add(const Vec3& q1, const Vec3& q2, const Vec3& q3, const UV& p1, const UV& p2, const UV& p3,
    double a3)
  {
    double a2, l2, linf;
    if (!TriangleStretch(q1, q2, q3, p1, p2, p3, a2, l2, linf))
    {
      ++this->Flipped;
      return;
    }
    this->A3 += a3;
    this->A2 += a2;
    this->L2 += a3 * l2;
    this->LInf = std::max(this->LInf, linf);
  }
  double NormalizedL2() const { return std::sqrt(this->L2 / this->A3 * this->A2 / this->A3); }
  double NormalizedLInf() const { return this->LInf * std::sqrt(this->A2 / this->A3); }
};

// A flattened chart: texture coordinates per patch vertex.
struct Flat
{
  std::vector<UV> UVs;
  double L2 = std::numeric_limits<double>::infinity();
  bool Ok = false;
};

// The border edges of a patch (local vertex ids): edges of one triangle.
std::vector<std::array<vtkIdType, 2>> BorderEdges(const Patch& patch)
{
  std::map<std::pair<vtkIdType, vtkIdType>, int> uses;
  for (const auto& t : patch.Triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      const vtkIdType a = t[k], b = t[(k + 1) % 3];
      ++uses[{ std::min(a, b), std::max(a, b) }];
    }
  }
  std::vector<std::array<vtkIdType, 2>> border;
  for (const auto& use : uses)
  {
    if (use.second == 1)
    {
      border.push_back({ use.first.first, use.first.second });
    }
  }
  return border;
}

// Whether segments p1p2 and q1q2 cross or touch (collinear overlaps
// included).
bool SegmentsMeet(const UV& p1, const UV& p2, const UV& q1, const UV& q2)
{
  auto orient = [](const UV& a, const UV& b, const UV& c)
  {
    const double d = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
    return (d > 0.0) - (d < 0.0);
  };
  auto within = [](const UV& a, const UV& b, const UV& c)
  {
    return std::min(a[0], b[0]) <= c[0] && c[0] <= std::max(a[0], b[0]) &&
      std::min(a[1], b[1]) <= c[1] && c[1] <= std::max(a[1], b[1]);
  };
  const int o1 = orient(p1, p2, q1), o2 = orient(p1, p2, q2), o3 = orient(q1, q2, p1),
            o4 = orient(q1, q2, p2);
  if (o1 != o2 && o3 != o4)
  {
    return true;
  }
  return (o1 == 0 && within(p1, p2, q1)) || (o2 == 0 && within(p1, p2, q2)) ||
    (o3 == 0 && within(q1, q2, p1)) || (o4 == 0 && within(q1, q2, p2));
}

// Whether the flattened border of a disk patch meets itself, which no
// flipped triangle reveals: a chart that winds over itself (a spiral ramp
// flattened by LSCM). Border edges sorted by their smallest coordinate along
// the chart's longer extent; each is tested against the later ones that
// reach its range there, except its neighbours, which share a vertex.
bool BorderOverlaps(const Patch& patch, const std::vector<UV>& uvs)
{
  auto border = BorderEdges(patch);
  UV lo{ std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity() };
  UV hi{ -lo[0], -lo[1] };
  for (const UV& p : uvs)
  {
    for (int d = 0; d < 2; ++d)
    {
      lo[d] = std::min(lo[d], p[d]);
      hi[d] = std::max(hi[d], p[d]);
    }
  }
  const int axis = hi[1] - lo[1] > hi[0] - lo[0] ? 1 : 0;
  auto low = [&](const std::array<vtkIdType, 2>& e)
  { return std::min(uvs[e[0]][axis], uvs[e[1]][axis]); };
  std::sort(border.begin(), border.end(),
    [&](const std::array<vtkIdType, 2>& a, const std::array<vtkIdType, 2>& b)
    { return low(a) < low(b); });
  for (std::size_t i = 0; i < border.size(); ++i)
  {
    const auto& e = border[i];
    const double high = std::max(uvs[e[0]][axis], uvs[e[1]][axis]);
    for (std::size_t j = i + 1; j < border.size() && low(border[j]) <= high; ++j)
    {
      const auto& f = border[j];
      if (e[0] == f[0] || e[0] == f[1] || e[1] == f[0] || e[1] == f[1])
      {
        continue;
      }
      if (SegmentsMeet(uvs[e[0]], uvs[e[1]], uvs[f[0]], uvs[f[1]]))
      {
        return true;
      }
    }
  }
  return false;
}

void Measure(const Surface& s, const Patch& patch, Flat& flat)
{
  // Orient the chart counter-clockwise (a free-border method may mirror it).
  double signedArea = 0.0;
  for (const auto& t : patch.Triangles)
  {
    const UV &p1 = flat.UVs[t[0]], &p2 = flat.UVs[t[1]], &p3 = flat.UVs[t[2]];
    signedArea += (p2[0] - p1[0]) * (p3[1] - p1[1]) - (p3[0] - p1[0]) * (p2[1] - p1[1]);
  }
  if (signedArea < 0.0)
  {
    for (UV& p : flat.UVs)
    {
      p[0] = -p[0];
    }
  }
  StretchSum sum;
  for (const auto& t : patch.Triangles)
  {
    const Vec3 &q1 = s.P[patch.Vertices[t[0]]], &q2 = s.P[patch.Vertices[t[1]]],
               &q3 = s.P[patch.Vertices[t[2]]];
    const Vec3 c = Cross(Sub(q2, q1), Sub(q3, q1));
    sum.Add(q1, q2, q3, flat.UVs[t[0]], flat.UVs[t[1]], flat.UVs[t[2]], 0.5 * std::sqrt(Dot(c, c)));
  }
  flat.Ok = sum.Flipped == 0 && sum.A3 > 0.0;
  flat.L2 = flat.Ok ? sum.NormalizedL2() : std::numeric_limits<double>::infinity();
  flat.Ok = flat.Ok && std::isfinite(flat.L2) && !BorderOverlaps(patch, flat.UVs);
}

// Flattens a disk patch with CGAL (method LSCM or ARAP).
Flat Flatten(const Surface& s, const Patch& patch, int method)
{
  Flat flat;
  if (patch.Triangles.size() == 1)
  {
    // One triangle: laid down isometrically.
    const Vec3 &q1 = s.P[patch.Vertices[0]], &q2 = s.P[patch.Vertices[1]],
               &q3 = s.P[patch.Vertices[2]];
    const Vec3 e1 = Sub(q2, q1), e2 = Sub(q3, q1);
    const double l1 = std::sqrt(Dot(e1, e1));
    const double x = Dot(e1, e2) / l1;
    const Vec3 c = Cross(e1, e2);
    flat.UVs = { UV{ 0.0, 0.0 }, UV{ l1, 0.0 }, UV{ x, std::sqrt(Dot(c, c)) / l1 } };
    Measure(s, patch, flat);
    return flat;
  }
  Mesh mesh;
  std::vector<Mesh::Vertex_index> vertices;
  vertices.reserve(patch.Vertices.size());
  for (vtkIdType v : patch.Vertices)
  {
    vertices.push_back(mesh.add_vertex(Point3(s.P[v][0], s.P[v][1], s.P[v][2])));
  }
  for (const auto& t : patch.Triangles)
  {
    if (mesh.add_face(vertices[t[0]], vertices[t[1]], vertices[t[2]]) == Mesh::null_face())
    {
      return flat;
    }
  }
  const auto border = CGAL::Polygon_mesh_processing::longest_border(mesh).first;
  if (border == Mesh::null_halfedge())
  {
    return flat;
  }
  auto uvmap = mesh.add_property_map<Mesh::Vertex_index, Point2>("v:uv").first;
  SMP::Error_code error = SMP::ERROR_EMPTY_MESH;
  try
  {
    if (method == vtkBTFAtlas::LSCM)
    {
      error = SMP::parameterize(mesh, SMP::LSCM_parameterizer_3<Mesh>(), border, uvmap);
    }
    else
    {
      using ARAP =
        SMP::ARAP_parameterizer_3<Mesh, SMP::Two_vertices_parameterizer_3<Mesh>, FactorOnce>;
      error = SMP::parameterize(mesh, ARAP(), border, uvmap);
    }
  }
  catch (...)
  {
    return flat;
  }
  if (error != SMP::OK)
  {
    return flat;
  }
  flat.UVs.resize(vertices.size());
  for (std::size_t i = 0; i < vertices.size(); ++i)
  {
    flat.UVs[i] = { uvmap[vertices[i]].x(), uvmap[vertices[i]].y() };
  }
  Measure(s, patch, flat);
  return flat;
}

// A chart ready for packing: its patch, its texture coordinates scaled to
// its 3D area and rotated into its minimum-area bounding rectangle
// [0, Width] x [0, Height].
struct Chart
{
  Faces Faces_;
  Patch Patch_;
  std::vector<UV> UVs;
  double Width = 0.0, Height = 0.0;
  int Method = vtkBTFAtlas::LSCM;
};

double CrossZ(const UV& o, const UV& a, const UV& b)
{
  return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}

void Frame(const Surface& s, Chart& chart)
{
  double a2 = 0.0, a3 = 0.0;
  for (std::size_t i = 0; i < chart.Patch_.Triangles.size(); ++i)
  {
    const auto& t = chart.Patch_.Triangles[i];
    a2 += 0.5 * CrossZ(chart.UVs[t[0]], chart.UVs[t[1]], chart.UVs[t[2]]);
    a3 += s.A[chart.Faces_[i]];
  }
  const double scale = std::sqrt(a3 / a2);
  for (UV& p : chart.UVs)
  {
    p = { p[0] * scale, p[1] * scale };
  }
  // Convex hull (monotone chain), then the hull edge whose direction gives
  // the smallest bounding rectangle.
  std::vector<UV> points = chart.UVs;
  std::sort(points.begin(), points.end());
  std::vector<UV> hull(2 * points.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    while (k >= 2 && CrossZ(hull[k - 2], hull[k - 1], points[i]) <= 0.0)
    {
      --k;
    }
    hull[k++] = points[i];
  }
  for (std::size_t i = points.size() - 1, lower = k + 1; i > 0; --i)
  {
    while (k >= lower && CrossZ(hull[k - 2], hull[k - 1], points[i - 1]) <= 0.0)
    {
      --k;
    }
    hull[k++] = points[i - 1];
  }
  hull.resize(k > 1 ? k - 1 : k);
  double bestArea = std::numeric_limits<double>::infinity();
  double bestCos = 1.0, bestSin = 0.0;
  for (std::size_t i = 0; i < hull.size(); ++i)
  {
    const UV& a = hull[i];
    const UV& b = hull[(i + 1) % hull.size()];
    const double dx = b[0] - a[0], dy = b[1] - a[1];
    const double length = std::sqrt(dx * dx + dy * dy);
    if (!(length > 0.0))
    {
      continue;
    }
    const double c = dx / length, sn = dy / length;
    double lo[2] = { std::numeric_limits<double>::infinity(),
      std::numeric_limits<double>::infinity() };
    double hi[2] = { -lo[0], -lo[1] };
    for (const UV& p : hull)
    {
      const double x = c * p[0] + sn * p[1], y = -sn * p[0] + c * p[1];
      lo[0] = std::min(lo[0], x);
      hi[0] = std::max(hi[0], x);
      lo[1] = std::min(lo[1], y);
      hi[1] = std::max(hi[1], y);
    }
    const double area = (hi[0] - lo[0]) * (hi[1] - lo[1]);
    if (area < bestArea)
    {
      bestArea = area;
      bestCos = c;
      bestSin = sn;
    }
  }
  double lo[2] = { std::numeric_limits<double>::infinity(),
    std::numeric_limits<double>::infinity() };
  double hi[2] = { -lo[0], -lo[1] };
  for (UV& p : chart.UVs)
  {
    p = { bestCos * p[0] + bestSin * p[1], -bestSin * p[0] + bestCos * p[1] };
    lo[0] = std::min(lo[0], p[0]);
    hi[0] = std::max(hi[0], p[0]);
    lo[1] = std::min(lo[1], p[1]);
    hi[1] = std::max(hi[1], p[1]);
  }
  for (UV& p : chart.UVs)
  {
    p = { p[0] - lo[0], p[1] - lo[1] };
  }
  chart.Width = hi[0] - lo[0];
  chart.Height = hi[1] - lo[1];
}

// A chart's point in one of its four orientations (turned by o times 90
// degrees inside its rectangle, which turns into [0, W] x [0, H] or
// [0, H] x [0, W]).
UV Oriented(const Chart& chart, const UV& p, int o)
{
  switch (o)
  {
    case 1:
      return { chart.Height - p[1], p[0] };
    case 2:
      return { chart.Width - p[0], chart.Height - p[1] };
    case 3:
      return { p[1], chart.Width - p[0] };
    default:
      return p;
  }
}

// The texels a chart touches at k texels per unit length in orientation o,
// as a column profile: in column j, the row intervals Runs[First[j]] to
// Runs[First[j + 1] - 1] (inclusive, sorted, disjoint), so that a chart's
// mouths and bays stay free for others. Conservative: a triangle's columns
// and rows are widened by 1e-3 texels. One array for all columns: the
// packing builds four profiles per chart and packing, and reads them
// column after column.
struct Profile
{
  std::vector<int> First;
  std::vector<std::pair<int, int>> Runs;
  int MaximumTop = 0;
  // In each quarter of the width, the column with the longest run, the
  // longest first: the columns that most often block a spot, tested first.
  std::array<int, 4> Keys{ 0, 0, 0, 0 };
  int Width() const { return static_cast<int>(this->First.size()) - 1; }
  const std::pair<int, int>* Begin(int j) const { return this->Runs.data() + this->First[j]; }
  const std::pair<int, int>* End(int j) const { return this->Runs.data() + this->First[j + 1]; }
};

// The rows, widened by eps, that triangle p covers in the column strip
// c <= x <= c + 1.
std::pair<int, int> TriangleRows(const UV p[3], int c, double eps)
{
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (int i = 0; i < 3; ++i)
  {
    const UV& a = p[i];
    const UV& b = p[(i + 1) % 3];
    if (a[0] >= c && a[0] <= c + 1)
    {
      lo = std::min(lo, a[1]);
      hi = std::max(hi, a[1]);
    }
    for (const double x : { double(c), c + 1.0 })
    {
      if ((a[0] - x) * (b[0] - x) < 0.0)
      {
        const double y = a[1] + (b[1] - a[1]) * (x - a[0]) / (b[0] - a[0]);
        lo = std::min(lo, y);
        hi = std::max(hi, y);
      }
    }
  }
  if (lo > hi)
  {
    // Only within eps of the strip: the triangle's whole y range.
    lo = std::min({ p[0][1], p[1][1], p[2][1] });
    hi = std::max({ p[0][1], p[1][1], p[2][1] });
  }
  return { std::max(0, static_cast<int>(std::floor(lo - eps))),
    static_cast<int>(std::ceil(hi + eps)) - 1 };
}

Profile MakeProfile(const Chart& chart, double k, int o)
{
  constexpr double eps = 1e-3;
  const double extent = (o % 2 ? chart.Height : chart.Width) * k + 2 * Margin;
  const int width = std::max(1, static_cast<int>(std::ceil(extent + eps)));
  // The triangles in texels with their columns, counted per column, then
  // their rows put in place.
  struct Span
  {
    UV P[3];
    int C0, C1;
  };
  std::vector<Span> spans(chart.Patch_.Triangles.size());
  Profile profile;
  profile.First.assign(width + 1, 0);
  for (std::size_t i = 0; i < spans.size(); ++i)
  {
    const auto& t = chart.Patch_.Triangles[i];
    Span& span = spans[i];
    for (int v = 0; v < 3; ++v)
    {
      const UV q = Oriented(chart, chart.UVs[t[v]], o);
      span.P[v] = { Margin + k * q[0], Margin + k * q[1] };
    }
    const double xmin = std::min({ span.P[0][0], span.P[1][0], span.P[2][0] });
    const double xmax = std::max({ span.P[0][0], span.P[1][0], span.P[2][0] });
    span.C0 = std::max(0, static_cast<int>(std::floor(xmin - eps)));
    span.C1 = std::min(width - 1, static_cast<int>(std::ceil(xmax + eps)) - 1);
    for (int c = span.C0; c <= span.C1; ++c)
    {
      ++profile.First[c + 1];
    }
  }
  std::partial_sum(profile.First.begin(), profile.First.end(), profile.First.begin());
  profile.Runs.resize(profile.First[width]);
  std::vector<int> fill(profile.First.begin(), profile.First.end() - 1);
  for (const Span& span : spans)
  {
    for (int c = span.C0; c <= span.C1; ++c)
    {
      profile.Runs[fill[c]++] = TriangleRows(span.P, c, eps);
    }
  }
  // Each column sorted and merged (touching runs included), compacted.
  int kept = 0;
  for (int c = 0; c < width; ++c)
  {
    const auto first = profile.Runs.begin() + profile.First[c];
    const auto last = profile.Runs.begin() + profile.First[c + 1];
    std::sort(first, last);
    profile.First[c] = kept;
    for (auto run = first; run != last; ++run)
    {
      if (kept > profile.First[c] && run->first <= profile.Runs[kept - 1].second + 1)
      {
        profile.Runs[kept - 1].second = std::max(profile.Runs[kept - 1].second, run->second);
      }
      else
      {
        profile.Runs[kept++] = *run;
      }
    }
    if (kept > profile.First[c])
    {
      profile.MaximumTop = std::max(profile.MaximumTop, profile.Runs[kept - 1].second);
    }
  }
  profile.First[width] = kept;
  profile.Runs.resize(kept);
  std::array<int, 4> longest{ -1, -1, -1, -1 };
  for (int c = 0; c < width; ++c)
  {
    const int quarter = static_cast<int>(4L * c / width);
    for (auto run = profile.Begin(c); run != profile.End(c); ++run)
    {
      if (run->second - run->first > longest[quarter])
      {
        longest[quarter] = run->second - run->first;
        profile.Keys[quarter] = c;
      }
    }
  }
  // The longest first.
  std::array<int, 4> order{ 0, 1, 2, 3 };
  std::stable_sort(
    order.begin(), order.end(), [&](int a, int b) { return longest[a] > longest[b]; });
  const std::array<int, 4> keys = profile.Keys;
  for (int i = 0; i < 4; ++i)
  {
    profile.Keys[i] = keys[order[i]];
  }
  return profile;
}

// Where the packing puts a chart: the texel of its rectangle's corner and
// its orientation.
struct Place
{
  int X = 0, Y = 0, Orientation = 0;
};

// The texels taken in each column of the texture: sorted, disjoint row
// intervals (inclusive), the texture's bottom gutter included.
class Occupancy
{
public:
  Occupancy(int size, int gutter)
    : Columns(size, { { std::numeric_limits<int>::min() / 2, gutter - 1 } })
  {
  }

  // The lowest y' >= y at which rows y' + bottom to y' + top of column x are
  // free.
  int LowestFree(int x, int bottom, int top, int y) const
  {
    const auto& taken = this->Columns[x];
    if (taken.back().second < y + bottom)
    {
      // Above the column's top: most tests of a search that climbs to the
      // best spot so far.
      return y;
    }
    auto it = std::lower_bound(taken.begin(), taken.end(), y + bottom,
      [](const std::pair<int, int>& interval, int row) { return interval.second < row; });
    while (it != taken.end() && it->first <= y + top)
    {
      y = it->second + 1 - bottom;
      ++it;
    }
    return y;
  }

  // Marks rows lo to hi of column x as taken.
  void Take(int x, int lo, int hi)
  {
    auto& taken = this->Columns[x];
    auto first = std::lower_bound(taken.begin(), taken.end(), lo - 1,
      [](const std::pair<int, int>& interval, int row) { return interval.second < row; });
    auto last = first;
    while (last != taken.end() && last->first <= hi + 1)
    {
      lo = std::min(lo, last->first);
      hi = std::max(hi, last->second);
      ++last;
    }
    first = taken.erase(first, last);
    taken.insert(first, { lo, hi });
  }

private:
  std::vector<std::vector<std::pair<int, int>>> Columns;
};

// The lowest row offset at which a chart's profile fits at column x: every
// column's rows free (each column's answer raises y until all agree); stops
// once the chart's top would reach stop. The columns are visited in turn
// from the texture column `blocker` (the last to raise y, updated: at the
// next x it tends to block first again, which ends a hopeless x sooner)
// until a whole round of them raises y no more.
int LowestPlacement(const Occupancy& taken, const Profile& profile, int x, int stop, int& blocker)
{
  const int width = profile.Width();
  int y = 0;
  for (int key : profile.Keys)
  {
    if (y + profile.MaximumTop >= stop)
    {
      return y;
    }
    for (auto run = profile.Begin(key); run != profile.End(key); ++run)
    {
      y = taken.LowestFree(x + key, run->first, run->second, y);
    }
  }
  int j = std::min(std::max(blocker - x, 0), width - 1);
  for (int unmoved = 0; unmoved < width && y + profile.MaximumTop < stop;)
  {
    bool moved = false;
    for (auto run = profile.Begin(j); run != profile.End(j); ++run)
    {
      const int free = taken.LowestFree(x + j, run->first, run->second, y);
      moved = moved || free != y;
      y = free;
    }
    if (moved)
    {
      // Column j again: its runs below the one that moved y are unchecked.
      unmoved = 0;
      blocker = x + j;
    }
    else
    {
      ++unmoved;
      j = j + 1 == width ? 0 : j + 1;
    }
  }
  return y;
}

// How a packing goes: the order of the charts, and where each goes among
// the positions where its texels are free: the least 2 y + TopWeight h (y
// its bottom row, h its height: TopWeight 0 puts it lowest, 1 its middle
// lowest, 2 its top lowest), then the leftmost.
struct Layout
{
  std::vector<std::size_t> Order;
  int TopWeight = 2;
};

// Packs the charts at k texels per unit length into a size x size texture
// by the layout, each chart in the best of its four orientations, holes
// under charts already placed included. Each chart's texels, widened by
// gutter texels in x and y, are taken, so a chart's texels are at least
// gutter + 1 texels (in x or y) from any other chart's and at least gutter
// from the border. False when a chart does not fit.
bool Pack(const std::vector<Chart>& charts, const Layout& layout, double k, int size, int gutter,
  std::vector<Place>& places)
{
  Occupancy taken(size, gutter);
  places.assign(charts.size(), Place());
  const int limit = size - gutter; // rows and columns from gutter to limit - 1
  const long weight = layout.TopWeight;
  for (std::size_t c : layout.Order)
  {
    long bestScore = std::numeric_limits<long>::max();
    int bestX = -1, bestY = 0, bestO = 0;
    Profile best;
    for (int o = 0; o < 4; ++o)
    {
      Profile profile = MakeProfile(charts[c], k, o);
      const int width = profile.Width();
      const int height = profile.MaximumTop;
      bool better = false;
      int blocker = 0;
      for (int x = gutter; x + width <= limit; ++x)
      {
        // The search at x stops once the top reaches the texture's limit
        // or the score can no longer beat the best.
        long stopTop = limit;
        if (bestX >= 0)
        {
          stopTop = std::min(stopTop, (bestScore - weight * height + 1) / 2 + height);
        }
        const int y = LowestPlacement(taken, profile, x, static_cast<int>(stopTop), blocker);
        const long score = 2L * y + weight * height;
        if (y + height < limit && score < bestScore)
        {
          bestScore = score;
          bestX = x;
          bestY = y;
          bestO = o;
          better = true;
        }
      }
      if (better)
      {
        best = std::move(profile);
      }
    }
    if (bestX < 0)
    {
      return false;
    }
    places[c] = { bestX, bestY, bestO };
    for (int j = 0; j < best.Width(); ++j)
    {
      for (auto run = best.Begin(j); run != best.End(j); ++run)
      {
        for (int x = std::max(0, bestX + j - gutter); x <= std::min(size - 1, bestX + j + gutter);
             ++x)
        {
          taken.Take(x, bestY + run->first - gutter, bestY + run->second + gutter);
        }
      }
    }
  }
  return true;
}

// The largest scale k in [lo, hi] (texels per unit length) at which the
// charts fit a texture of size texels by the layout (bisection to a
// relative 1e-4; lo is taken to fit), with their places when above lo.
double BisectScale(const std::vector<Chart>& charts, const Layout& layout, double lo, double hi,
  int size, int gutter, std::vector<Place>& places)
{
  std::vector<Place> trial;
  for (int i = 0; i < 24 && hi - lo > 1e-4 * hi; ++i)
  {
    const double mid = 0.5 * (lo + hi);
    if (Pack(charts, layout, mid, size, gutter, trial))
    {
      lo = mid;
      places = trial;
    }
    else
    {
      hi = mid;
    }
  }
  return lo;
}

// The layouts to try: three orders of the charts (by the longer side of
// their rectangles, by the rectangles' areas, by the shorter side, each
// decreasing), each with the three placement rules, the middle rule first.
std::vector<Layout> Layouts(const std::vector<Chart>& charts)
{
  using Key = std::function<double(const Chart&)>;
  const Key keys[] = { [](const Chart& c) { return std::max(c.Width, c.Height); },
    [](const Chart& c) { return c.Width * c.Height; },
    [](const Chart& c) { return std::min(c.Width, c.Height); } };
  std::vector<Layout> layouts;
  for (int weight : { 1, 0, 2 })
  {
    for (const Key& key : keys)
    {
      Layout layout;
      layout.TopWeight = weight;
      layout.Order.resize(charts.size());
      std::iota(layout.Order.begin(), layout.Order.end(), 0);
      std::stable_sort(layout.Order.begin(), layout.Order.end(),
        [&](std::size_t a, std::size_t b) { return key(charts[a]) > key(charts[b]); });
      layouts.push_back(std::move(layout));
    }
  }
  return layouts;
}

// The packing of the charts into a texture of size texels: the largest
// scale over the layouts, or 0 when none fits. The first layout that fits
// at all is bisected from 0, each later one only when it fits just above
// the best scale so far, and then from there: one packing for most
// layouts instead of a bisection's 15 or so.
double PackScale(
  const std::vector<Chart>& charts, double area, int size, int gutter, std::vector<Place>& places)
{
  if (size - 2 * gutter <= 0)
  {
    return 0.0;
  }
  const double hi = (size - 2 * gutter) / std::sqrt(area);
  double k = 0.0;
  bool fits = false;
  std::vector<Place> trial;
  for (const Layout& layout : Layouts(charts))
  {
    const double from = fits ? k * (1.0 + 1e-4) : 0.0;
    if (from < hi && Pack(charts, layout, from, size, gutter, trial))
    {
      places = trial;
      k = BisectScale(charts, layout, from, hi, size, gutter, places);
      fits = true;
    }
  }
  return k;
}

// Whether the charts fit a texture of size texels at all (each at its
// smallest, a texel), by one of the layouts.
bool PackFits(const std::vector<Chart>& charts, int size, int gutter)
{
  std::vector<Place> places;
  const auto layouts = Layouts(charts);
  return size - 2 * gutter > 0 &&
    std::any_of(layouts.begin(), layouts.end(),
      [&](const Layout& layout) { return Pack(charts, layout, 0.0, size, gutter, places); });
}

std::vector<double> ComponentAreas(const Surface& s, std::vector<vtkIdType>& componentFaces)
{
  const std::size_t nf = s.T.size();
  std::vector<int> component(nf, -1);
  std::vector<double> areas;
  for (std::size_t f0 = 0; f0 < nf; ++f0)
  {
    if (component[f0] != -1)
    {
      continue;
    }
    const int c = static_cast<int>(areas.size());
    areas.push_back(0.0);
    componentFaces.push_back(0);
    std::deque<vtkIdType> front{ static_cast<vtkIdType>(f0) };
    component[f0] = c;
    while (!front.empty())
    {
      const vtkIdType f = front.front();
      front.pop_front();
      areas[c] += s.A[f];
      ++componentFaces[c];
      for (vtkIdType g : s.Neighbor[f])
      {
        if (g >= 0 && component[g] == -1)
        {
          component[g] = c;
          front.push_back(g);
        }
      }
    }
  }
  return areas;
}
}

//------------------------------------------------------------------------------
int vtkBTFAtlas::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  const auto start = std::chrono::steady_clock::now();
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  output->Initialize();

  if (this->TextureSize < 1 || this->TextureSize > 32768)
  {
    vtkErrorMacro("TextureSize is " << this->TextureSize << ", expected 1 to 32768");
    return 0;
  }
  if (this->Gutter < 0 || this->Gutter > 64)
  {
    vtkErrorMacro("Gutter is " << this->Gutter << ", expected 0 to 64 texels");
    return 0;
  }
  if (!(this->MaximumChartAngle > 0.0 && this->MaximumChartAngle < 90.0))
  {
    vtkErrorMacro(
      "MaximumChartAngle is " << this->MaximumChartAngle << ", expected (0, 90) degrees");
    return 0;
  }
  if (!(this->SeamAngle > 0.0 && this->SeamAngle <= 180.0))
  {
    vtkErrorMacro("SeamAngle is " << this->SeamAngle << ", expected (0, 180] degrees");
    return 0;
  }
  if (!(this->Compactness >= 0.0 && this->Compactness <= 100.0))
  {
    vtkErrorMacro("Compactness is " << this->Compactness << ", expected 0 to 100");
    return 0;
  }
  if (this->NumberOfLloydIterations < 0 || this->NumberOfLloydIterations > 20)
  {
    vtkErrorMacro(
      "NumberOfLloydIterations is " << this->NumberOfLloydIterations << ", expected 0 to 20");
    return 0;
  }
  if (!input)
  {
    vtkErrorMacro("no input surface");
    return 0;
  }

  // Clean a copy that carries the input point ids.
  vtkNew<vtkPolyData> copy;
  copy->ShallowCopy(input);
  vtkNew<vtkIdTypeArray> inputIds;
  inputIds->SetName(ORIGINAL_POINT_IDS());
  inputIds->SetNumberOfTuples(input->GetNumberOfPoints());
  std::iota(inputIds->GetPointer(0), inputIds->GetPointer(0) + input->GetNumberOfPoints(),
    static_cast<vtkIdType>(0));
  copy->GetPointData()->RemoveArray(ORIGINAL_POINT_IDS());
  copy->GetPointData()->AddArray(inputIds);
  vtkNew<vtkBTFCleanSurface> cleaner;
  vtkNew<vtkPolyData> clean;
  if (!cleaner->CleanSurface(copy, clean))
  {
    vtkErrorMacro(<< cleaner->GetProblem());
    return 0;
  }
  this->UpdateProgress(0.05);

  Surface surface;
  BuildSurface(clean, this->SeamAngle, surface);
  const vtkIdType nf = static_cast<vtkIdType>(surface.T.size());

  // Charts.
  Charting charting{ surface, std::cos(vtkMath::RadiansFromDegrees(this->MaximumChartAngle)),
    this->Compactness, std::vector<int>(nf, -1) };
  charting.GrowLeftovers();
  for (int i = 0; i < this->NumberOfLloydIterations; ++i)
  {
    charting.Lloyd();
    if (this->GetAbortExecute())
    {
      return 0;
    }
  }
  charting.Smooth(4);
  charting.Merge();
  this->UpdateProgress(0.2);

  // Disks, flattened; what is not a disk or flips is split.
  std::deque<Faces> work(charting.Count);
  for (vtkIdType f = 0; f < nf; ++f)
  {
    work[charting.Chart[f]].push_back(f);
  }
  std::vector<Chart> charts;
  vtkIdType splits = 0;
  int byMethod[3] = { 0, 0, 0 };
  while (!work.empty())
  {
    Faces faces = std::move(work.front());
    work.pop_front();
    if (this->GetAbortExecute())
    {
      return 0;
    }
    Chart chart;
    bool done = false;
    if (IsDisk(surface, faces))
    {
      chart.Patch_ = MakePatch(surface, faces);
      Flat best;
      for (int method : { LSCM, ARAP })
      {
        if (this->Method != BEST && this->Method != method)
        {
          continue;
        }
        Flat flat = Flatten(surface, chart.Patch_, method);
        if (flat.Ok && (!best.Ok || flat.L2 < best.L2))
        {
          best = std::move(flat);
          chart.Method = method;
        }
      }
      if (best.Ok || faces.size() == 1)
      {
        if (!best.Ok)
        {
          // One triangle too thin for doubles: kept (counted as flipped).
          best = Flatten(surface, chart.Patch_, LSCM);
        }
        chart.UVs = std::move(best.UVs);
        done = true;
      }
    }
    if (done)
    {
      chart.Faces_ = std::move(faces);
      ++byMethod[chart.Method];
      charts.push_back(std::move(chart));
    }
    else
    {
      auto parts = Split(surface, faces);
      work.push_back(std::move(parts.first));
      work.push_back(std::move(parts.second));
      ++splits;
    }
    this->UpdateProgress(
      0.2 + 0.6 * static_cast<double>(charts.size()) / (charts.size() + work.size()));
  }
  for (Chart& chart : charts)
  {
    Frame(surface, chart);
  }

  // Packing, and the smallest texture size that works when this one fails.
  double totalArea = 0.0;
  for (double a : surface.A)
  {
    totalArea += a;
  }
  std::vector<vtkIdType> componentFaces;
  const std::vector<double> componentAreas = ComponentAreas(surface, componentFaces);
  const std::size_t smallest =
    std::min_element(componentAreas.begin(), componentAreas.end()) - componentAreas.begin();
  std::vector<Place> places;
  const double k = PackScale(charts, totalArea, this->TextureSize, this->Gutter, places);
  if (k == 0.0)
  {
    // The smallest size at which the charts fit at all (doubling, then
    // bisection; the charts are then a few texels each).
    auto fits = [&](long size) { return PackFits(charts, static_cast<int>(size), this->Gutter); };
    long lo = this->TextureSize, hi = 2L * this->TextureSize;
    while (hi <= 32768 && !fits(hi))
    {
      lo = hi;
      hi *= 2;
    }
    std::ostringstream smallestSize;
    if (hi > 32768)
    {
      smallestSize << "none up to 32768 works";
    }
    else
    {
      while (hi - lo > 1)
      {
        const long mid = (lo + hi) / 2;
        (fits(mid) ? hi : lo) = mid;
      }
      smallestSize << "the smallest that works is " << hi;
    }
    vtkErrorMacro("TextureSize " << this->TextureSize << " is too small for " << charts.size()
                                 << " charts with a gutter of " << this->Gutter
                                 << " texels: " << smallestSize.str());
    return 0;
  }
  const double covered = k * k * componentAreas[smallest];
  if (covered < 1.0)
  {
    // The texels per unit length grow about linearly with the room inside
    // the border: the size that gives the component one texel, roughly.
    const double room = this->TextureSize - 2.0 * this->Gutter;
    vtkErrorMacro("a connected component of "
      << componentFaces[smallest] << " triangles covers " << covered << " texels at TextureSize "
      << this->TextureSize << ", less than one texel (a TextureSize of about "
      << std::ceil(2.0 * this->Gutter + room / std::sqrt(covered))
      << " would give it one; or remove it)");
    return 0;
  }
  this->UpdateProgress(0.9);

  // The cut mesh.
  vtkIdType outPoints = 0;
  for (const Chart& chart : charts)
  {
    outPoints += static_cast<vtkIdType>(chart.Patch_.Vertices.size());
  }
  vtkNew<vtkPoints> points;
  points->SetDataType(clean->GetPoints()->GetDataType());
  points->SetNumberOfPoints(outPoints);
  vtkPointData* outPD = output->GetPointData();
  vtkPointData* cleanPD = clean->GetPointData();
  outPD->CopyTCoordsOff();
  outPD->CopyAllocate(cleanPD, outPoints);
  vtkNew<vtkFloatArray> tcoords;
  tcoords->SetName(TCOORDS());
  tcoords->SetNumberOfComponents(2);
  tcoords->SetNumberOfTuples(outPoints);
  std::vector<std::array<vtkIdType, 3>> cells(nf);
  std::vector<int> chartOf(nf);
  std::vector<UV> finalUV(outPoints);
  const double size = this->TextureSize;
  vtkIdType next = 0;
  for (std::size_t c = 0; c < charts.size(); ++c)
  {
    const Chart& chart = charts[c];
    const Place& place = places[c];
    const vtkIdType first = next;
    for (std::size_t i = 0; i < chart.Patch_.Vertices.size(); ++i, ++next)
    {
      const vtkIdType v = chart.Patch_.Vertices[i];
      points->SetPoint(next, surface.P[v].data());
      outPD->CopyData(cleanPD, v, next);
      const UV p = Oriented(chart, chart.UVs[i], place.Orientation);
      finalUV[next] = { (place.X + Margin + k * p[0]) / size,
        (place.Y + Margin + k * p[1]) / size };
      tcoords->SetTypedTuple(next,
        std::array<float, 2>{
          static_cast<float>(finalUV[next][0]), static_cast<float>(finalUV[next][1]) }
          .data());
    }
    for (std::size_t i = 0; i < chart.Faces_.size(); ++i)
    {
      const auto& t = chart.Patch_.Triangles[i];
      cells[chart.Faces_[i]] = { first + t[0], first + t[1], first + t[2] };
      chartOf[chart.Faces_[i]] = static_cast<int>(c);
    }
  }
  vtkNew<vtkCellArray> polys;
  vtkNew<vtkIntArray> chartIds;
  chartIds->SetName(CHART_ID());
  chartIds->SetNumberOfTuples(nf);
  StretchSum stretch;
  for (vtkIdType f = 0; f < nf; ++f)
  {
    polys->InsertNextCell(3, cells[f].data());
    chartIds->SetValue(f, chartOf[f]);
    stretch.Add(surface.P[surface.T[f][0]], surface.P[surface.T[f][1]], surface.P[surface.T[f][2]],
      finalUV[cells[f][0]], finalUV[cells[f][1]], finalUV[cells[f][2]], surface.A[f]);
  }
  output->SetPoints(points);
  output->SetPolys(polys);
  outPD->SetTCoords(tcoords);
  output->GetCellData()->AddArray(chartIds);
  output->GetFieldData()->ShallowCopy(clean->GetFieldData());
  vtkFieldData* fd = output->GetFieldData();
  vtkBTFMetrics::Add(fd, CHARTS(), static_cast<double>(charts.size()));
  vtkBTFMetrics::Add(fd, UTILIZATION(), stretch.A2);
  vtkBTFMetrics::Add(fd, STRETCH_L2(), stretch.NormalizedL2());
  vtkBTFMetrics::Add(fd, STRETCH_LINF(), stretch.NormalizedLInf());
  vtkBTFMetrics::Add(fd, TEXELS_PER_UNIT_LENGTH(), k);
  vtkBTFMetrics::Add(fd, LSCM_CHARTS(), byMethod[LSCM]);
  vtkBTFMetrics::Add(fd, ARAP_CHARTS(), byMethod[ARAP]);
  vtkBTFMetrics::Add(fd, SPLIT_CHARTS(), static_cast<double>(splits));
  vtkBTFMetrics::Add(fd, FLIPPED_TRIANGLES(), static_cast<double>(stretch.Flipped));
  vtkBTFMetrics::Add(fd, SECONDS(), vtkBTFMetrics::SecondsSince(start));
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkBTFAtlas::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TextureSize: " << this->TextureSize << "\n";
  os << indent << "Gutter: " << this->Gutter << "\n";
  os << indent << "MaximumChartAngle: " << this->MaximumChartAngle << "\n";
  os << indent << "SeamAngle: " << this->SeamAngle << "\n";
  os << indent << "Compactness: " << this->Compactness << "\n";
  os << indent << "NumberOfLloydIterations: " << this->NumberOfLloydIterations << "\n";
  os << indent << "Method: "
     << (this->Method == LSCM      ? "LSCM"
            : this->Method == ARAP ? "ARAP"
                                   : "BEST")
     << "\n";
}
