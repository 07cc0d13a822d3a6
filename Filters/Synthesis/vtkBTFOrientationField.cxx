#include "vtkBTFOrientationField.h"

#include "vtkBTFCleanSurface.h"
#include "vtkBTFMetrics.h"
#include "vtkBTFVocabulary.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <complex>
#include <vector>

vtkStandardNewMacro(vtkBTFOrientationField);

namespace
{
using Complex = std::complex<double>;
using Vec = std::array<double, 3>;

double Dot(const Vec& a, const Vec& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

Vec Cross(const Vec& a, const Vec& b)
{
  return { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] };
}

Vec Sub(const Vec& a, const Vec& b)
{
  return { a[0] - b[0], a[1] - b[1], a[2] - b[2] };
}

// An angle in (-pi, pi].
double Wrap(double a)
{
  a = std::remainder(a, 2.0 * M_PI);
  return a <= -M_PI ? a + 2.0 * M_PI : a;
}

// A unit vector perpendicular to the unit n: the coordinate axis least
// aligned with n, made orthogonal to it.
Vec Perpendicular(const Vec& n)
{
  int axis = 0;
  for (int k = 1; k < 3; ++k)
  {
    if (std::abs(n[k]) < std::abs(n[axis]))
    {
      axis = k;
    }
  }
  Vec t = { 0.0, 0.0, 0.0 };
  t[axis] = 1.0;
  const double d = Dot(t, n);
  for (int k = 0; k < 3; ++k)
  {
    t[k] -= d * n[k];
  }
  const double l = std::sqrt(Dot(t, t));
  return { t[0] / l, t[1] / l, t[2] / l };
}

// v turned by the smallest rotation that takes the unit a to the unit b.
Vec Transport(const Vec& a, const Vec& b, const Vec& v)
{
  const double c = Dot(a, b);
  if (!(1.0 + c > 1e-12))
  {
    return v;
  }
  const Vec k = Cross(a, b);
  const Vec kv = Cross(k, v);
  const double s = Dot(k, v) / (1.0 + c);
  return { c * v[0] + kv[0] + s * k[0], c * v[1] + kv[1] + s * k[1], c * v[2] + kv[2] + s * k[2] };
}
}

//------------------------------------------------------------------------------
vtkBTFOrientationField::vtkBTFOrientationField() = default;

//------------------------------------------------------------------------------
vtkBTFOrientationField::~vtkBTFOrientationField()
{
  this->SetDirectionArrayName(nullptr);
}

//------------------------------------------------------------------------------
int vtkBTFOrientationField::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  const auto start = std::chrono::steady_clock::now();
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  output->Initialize();

  const int n = this->Symmetry;
  if (n < 1 || n > 6)
  {
    vtkErrorMacro("Symmetry is " << n << ", expected 1 to 6");
    return 0;
  }
  if (!std::isfinite(this->ConstraintWeight) || !(this->ConstraintWeight > 0.0))
  {
    vtkErrorMacro(
      "ConstraintWeight is " << this->ConstraintWeight << ", expected a positive number");
    return 0;
  }
  const Vec direction = { this->Direction[0], this->Direction[1], this->Direction[2] };
  const double directionLength = std::sqrt(Dot(direction, direction));
  if (!this->DirectionArrayName && (!std::isfinite(directionLength) || !(directionLength > 0.0)))
  {
    vtkErrorMacro("Direction is (" << direction[0] << ", " << direction[1] << ", " << direction[2]
                                   << "), expected a nonzero finite vector");
    return 0;
  }

  vtkNew<vtkBTFCleanSurface> clean;
  vtkNew<vtkPolyData> surface;
  if (!clean->CleanSurface(input, surface))
  {
    vtkErrorMacro(<< clean->GetProblem());
    return 0;
  }
  vtkDataArray* userArray = nullptr;
  if (this->DirectionArrayName)
  {
    userArray = surface->GetPointData()->GetArray(this->DirectionArrayName);
    if (!userArray || userArray->GetNumberOfComponents() != 3)
    {
      vtkErrorMacro(
        "the input has no 3-component point array named '" << this->DirectionArrayName << "'");
      return 0;
    }
  }

  const vtkIdType nv = surface->GetNumberOfPoints();
  std::vector<Vec> x(nv);
  for (vtkIdType i = 0; i < nv; ++i)
  {
    surface->GetPoint(i, x[i].data());
  }
  std::vector<std::array<vtkIdType, 3>> triangles;
  triangles.reserve(surface->GetNumberOfPolys());
  {
    auto it = vtk::TakeSmartPointer(surface->GetPolys()->NewIterator());
    for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
    {
      vtkIdType count;
      const vtkIdType* ids;
      it->GetCurrentCell(count, ids);
      triangles.push_back({ ids[0], ids[1], ids[2] });
    }
  }

  // Normals, vertex areas, and the edges with their cotangent weights.
  std::vector<Vec> normal(nv, Vec{ 0.0, 0.0, 0.0 });
  std::vector<double> mass(nv, 0.0);
  struct Edge
  {
    vtkIdType I, J;
    double W;
  };
  std::vector<Edge> halfWeights;
  halfWeights.reserve(3 * triangles.size());
  double totalArea = 0.0;
  for (const auto& t : triangles)
  {
    const Vec c = Cross(Sub(x[t[1]], x[t[0]]), Sub(x[t[2]], x[t[0]]));
    const double doubleArea = std::sqrt(Dot(c, c));
    totalArea += 0.5 * doubleArea;
    for (int k = 0; k < 3; ++k)
    {
      const vtkIdType a = t[k], b = t[(k + 1) % 3], o = t[(k + 2) % 3];
      for (int d = 0; d < 3; ++d)
      {
        normal[a][d] += c[d];
      }
      mass[a] += doubleArea / 6.0;
      // The angle at o faces the edge ab.
      const double cosine = Dot(Sub(x[a], x[o]), Sub(x[b], x[o]));
      const double cotangent = doubleArea > 0.0 ? cosine / doubleArea : 1e3;
      halfWeights.push_back({ std::min(a, b), std::max(a, b), 0.5 * cotangent });
    }
  }
  for (auto& m : normal)
  {
    const double l = std::sqrt(Dot(m, m));
    m = l > 0.0 ? Vec{ m[0] / l, m[1] / l, m[2] / l } : Vec{ 0.0, 0.0, 1.0 };
  }
  std::sort(halfWeights.begin(), halfWeights.end(),
    [](const Edge& a, const Edge& b) { return a.I < b.I || (a.I == b.I && a.J < b.J); });
  std::vector<Edge> edges;
  for (const Edge& e : halfWeights)
  {
    if (!edges.empty() && edges.back().I == e.I && edges.back().J == e.J)
    {
      edges.back().W += e.W;
    }
    else
    {
      edges.push_back(e);
    }
  }
  for (Edge& e : edges)
  {
    e.W = std::min(1e3, std::max(1e-3, e.W));
  }

  // Frames, the connection's angle along each edge, the user field.
  std::vector<Vec> e1(nv), e2(nv);
  for (vtkIdType i = 0; i < nv; ++i)
  {
    e1[i] = Perpendicular(normal[i]);
    e2[i] = Cross(normal[i], e1[i]);
  }
  std::vector<double> rho(edges.size());
  for (std::size_t k = 0; k < edges.size(); ++k)
  {
    const vtkIdType i = edges[k].I, j = edges[k].J;
    const Vec v = Transport(normal[i], normal[j], e1[i]);
    rho[k] = std::atan2(Dot(v, e2[j]), Dot(v, e1[j]));
  }
  // The user direction's angle and tangential length at each vertex.
  std::vector<double> userAngle(nv, 0.0), userLength(nv, 0.0);
  double largest = 0.0;
  for (vtkIdType i = 0; i < nv; ++i)
  {
    Vec p = direction;
    if (userArray)
    {
      userArray->GetTuple(i, p.data());
    }
    const double a = Dot(p, e1[i]), b = Dot(p, e2[i]);
    // A tangential part below a millionth of the vector is none (rounding).
    if (std::isfinite(a) && std::isfinite(b) && a * a + b * b > 1e-12 * Dot(p, p))
    {
      userAngle[i] = std::atan2(b, a);
      userLength[i] = std::sqrt(a * a + b * b);
      largest = std::max(largest, userLength[i]);
    }
  }
  if (!(largest > 0.0))
  {
    vtkErrorMacro("the user directions have no tangential part at any vertex (zero, not finite "
                  "or along the normals)");
    return 0;
  }
  const double tiny = 1e-9 * largest;
  this->UpdateProgress(0.2);

  // The field's angle at each vertex, times N.
  std::vector<double> phi(nv);
  if (this->Relax)
  {
    const double lambda = this->ConstraintWeight / totalArea;
    std::vector<Eigen::Triplet<Complex>> entries;
    entries.reserve(4 * edges.size() + nv);
    Eigen::VectorXcd rhs(nv);
    for (vtkIdType i = 0; i < nv; ++i)
    {
      entries.emplace_back(i, i, lambda * mass[i]);
      rhs[i] = lambda * mass[i] * std::polar(userLength[i], n * userAngle[i]);
    }
    for (std::size_t k = 0; k < edges.size(); ++k)
    {
      const vtkIdType i = edges[k].I, j = edges[k].J;
      const double w = edges[k].W;
      const Complex r = std::polar(1.0, n * rho[k]);
      entries.emplace_back(i, i, w);
      entries.emplace_back(j, j, w);
      entries.emplace_back(j, i, -w * r);
      entries.emplace_back(i, j, -w * std::conj(r));
    }
    Eigen::SparseMatrix<Complex> matrix(nv, nv);
    matrix.setFromTriplets(entries.begin(), entries.end());
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<Complex>> solver(matrix);
    if (solver.info() != Eigen::Success)
    {
      vtkErrorMacro("the sparse factorization of the field's system failed");
      return 0;
    }
    this->UpdateProgress(0.7);
    if (this->GetAbortExecute())
    {
      return 1;
    }
    const Eigen::VectorXcd u = solver.solve(rhs);
    double largestU = 0.0;
    for (vtkIdType i = 0; i < nv; ++i)
    {
      largestU = std::max(largestU, std::abs(u[i]));
    }
    vtkIdType undefined = 0;
    for (vtkIdType i = 0; i < nv; ++i)
    {
      if (!(std::abs(u[i]) > 1e-12 * largestU))
      {
        ++undefined;
        phi[i] = 0.0;
        continue;
      }
      phi[i] = std::arg(u[i]);
    }
    if (undefined > 0)
    {
      vtkWarningMacro(<< undefined
                      << " vertices got no direction (the field vanishes there: no user "
                         "direction on their part of the surface); they use their frame's e1");
    }
  }
  else
  {
    for (vtkIdType i = 0; i < nv; ++i)
    {
      phi[i] = userLength[i] > tiny ? Wrap(n * userAngle[i]) : 0.0;
    }
  }
  this->UpdateProgress(0.8);

  // Tangents: of the N roots, the one nearest the user direction.
  vtkNew<vtkFloatArray> normals, tangents, bitangents;
  normals->SetName(vtkBTFVocabulary::NormalsArray);
  tangents->SetName(vtkBTFVocabulary::TangentsArray);
  bitangents->SetName(vtkBTFVocabulary::BitangentsArray);
  for (vtkFloatArray* a : { normals.Get(), tangents.Get(), bitangents.Get() })
  {
    a->SetNumberOfComponents(3);
    a->SetNumberOfTuples(nv);
  }
  std::vector<double> theta(nv);
  double deviation = 0.0;
  vtkIdType aligned = 0;
  for (vtkIdType i = 0; i < nv; ++i)
  {
    theta[i] = phi[i] / n;
    if (userLength[i] > tiny)
    {
      const double turn = 2.0 * M_PI / n;
      theta[i] += turn * std::round((userAngle[i] - theta[i]) / turn);
      deviation += std::abs(Wrap(n * (theta[i] - userAngle[i]))) / n;
      ++aligned;
    }
    const double c = std::cos(theta[i]), s = std::sin(theta[i]);
    Vec t = { c * e1[i][0] + s * e2[i][0], c * e1[i][1] + s * e2[i][1],
      c * e1[i][2] + s * e2[i][2] };
    const double l = std::sqrt(Dot(t, t));
    t = { t[0] / l, t[1] / l, t[2] / l };
    const Vec b = Cross(normal[i], t);
    normals->SetTuple(i, normal[i].data());
    tangents->SetTuple(i, t.data());
    bitangents->SetTuple(i, b.data());
  }

  // Smoothness over the edges; the index around each triangle.
  double smoothness = 0.0;
  for (std::size_t k = 0; k < edges.size(); ++k)
  {
    smoothness += std::abs(Wrap(n * (theta[edges[k].J] - theta[edges[k].I] - rho[k]))) / n;
  }
  smoothness = edges.empty() ? 0.0 : smoothness / edges.size() * 180.0 / M_PI;
  auto edgeIndex = [&](vtkIdType a, vtkIdType b)
  {
    const Edge key = { std::min(a, b), std::max(a, b), 0.0 };
    return static_cast<std::size_t>(
      std::lower_bound(edges.begin(), edges.end(), key,
        [](const Edge& p, const Edge& q) { return p.I < q.I || (p.I == q.I && p.J < q.J); }) -
      edges.begin());
  };
  vtkNew<vtkFloatArray> indices;
  indices->SetName(SINGULARITY_INDEX());
  indices->SetNumberOfTuples(static_cast<vtkIdType>(triangles.size()));
  double indexSum = 0.0;
  vtkIdType singular = 0;
  for (std::size_t f = 0; f < triangles.size(); ++f)
  {
    const auto& t = triangles[f];
    double turning = 0.0, holonomy = 0.0;
    for (int k = 0; k < 3; ++k)
    {
      const vtkIdType a = t[k], b = t[(k + 1) % 3];
      const double r = a < b ? rho[edgeIndex(a, b)] : -rho[edgeIndex(a, b)];
      holonomy += r;
      turning += Wrap(n * (theta[b] - theta[a] - r));
    }
    // The normals' solid angle picks the turn of the connection's rotation.
    const Vec& na = normal[t[0]];
    const Vec& nb = normal[t[1]];
    const Vec& nc = normal[t[2]];
    const double solid =
      2.0 * std::atan2(Dot(na, Cross(nb, nc)), 1.0 + Dot(na, nb) + Dot(nb, nc) + Dot(nc, na));
    const double curvature = holonomy + 2.0 * M_PI * std::round((solid - holonomy) / (2.0 * M_PI));
    const double index = std::round((turning + n * curvature) / (2.0 * M_PI)) / n;
    indices->SetValue(static_cast<vtkIdType>(f), static_cast<float>(index));
    indexSum += index;
    singular += index != 0.0 ? 1 : 0;
  }

  output->ShallowCopy(surface);
  vtkPointData* pd = output->GetPointData();
  for (const char* name : { vtkBTFVocabulary::NormalsArray, vtkBTFVocabulary::TangentsArray,
         vtkBTFVocabulary::BitangentsArray })
  {
    pd->RemoveArray(name);
  }
  pd->SetNormals(normals);
  pd->SetTangents(tangents);
  pd->AddArray(bitangents);
  output->GetCellData()->AddArray(indices);
  vtkFieldData* fd = output->GetFieldData();
  vtkBTFMetrics::Add(fd, SMOOTHNESS(), smoothness);
  vtkBTFMetrics::Add(fd, DEVIATION(), aligned ? deviation / aligned * 180.0 / M_PI : 0.0);
  vtkNew<vtkIdTypeArray> singularities;
  singularities->SetName(SINGULARITIES());
  singularities->InsertNextValue(singular);
  fd->AddArray(singularities);
  vtkBTFMetrics::Add(fd, INDEX_SUM(), indexSum);
  vtkBTFMetrics::Add(fd, SECONDS(), vtkBTFMetrics::SecondsSince(start));
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkBTFOrientationField::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Direction: (" << this->Direction[0] << ", " << this->Direction[1] << ", "
     << this->Direction[2] << ")\n";
  os << indent
     << "DirectionArrayName: " << (this->DirectionArrayName ? this->DirectionArrayName : "(none)")
     << "\n";
  os << indent << "Symmetry: " << this->Symmetry << "\n";
  os << indent << "ConstraintWeight: " << this->ConstraintWeight << "\n";
  os << indent << "Relax: " << (this->Relax ? "On" : "Off") << "\n";
}
