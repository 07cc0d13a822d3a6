#include "vtkBTFSurfaceFrames.h"

#include "vtkBTFTriangleSurface.h"
#include "vtkBTFVocabulary.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataNormals.h"
#include "vtkPolyDataTangents.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkBTFSurfaceFrames);

namespace
{
double Dot(const double a[3], const double b[3])
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

bool IsFinite(const double a[3])
{
  return std::isfinite(a[0]) && std::isfinite(a[1]) && std::isfinite(a[2]);
}

// t minus its component along the unit n, normalized; false if too short.
bool Orthonormalize(const double n[3], double t[3], double minLength)
{
  if (!IsFinite(t))
  {
    return false;
  }
  const double d = Dot(t, n);
  for (int k = 0; k < 3; ++k)
  {
    t[k] -= d * n[k];
  }
  const double length = std::sqrt(Dot(t, t));
  if (!(length > minLength) || !std::isfinite(length))
  {
    return false;
  }
  for (int k = 0; k < 3; ++k)
  {
    t[k] /= length;
  }
  return true;
}

// A unit vector perpendicular to the unit n: the coordinate axis least
// aligned with n, orthonormalized.
void Perpendicular(const double n[3], double t[3])
{
  int axis = 0;
  for (int k = 1; k < 3; ++k)
  {
    if (std::abs(n[k]) < std::abs(n[axis]))
    {
      axis = k;
    }
  }
  t[0] = t[1] = t[2] = 0.0;
  t[axis] = 1.0;
  Orthonormalize(n, t, 0.0);
}

// Progress by the points and triangles that each step goes through
// (vtkPolyDataNormals when needed, vtkPolyDataTangents, then each sixteenth
// of the loops); Report is false once AbortExecute is set.
struct StepProgress
{
  vtkAlgorithm* Self;
  double Total;

  bool Report(double done) const
  {
    this->Self->UpdateProgress(done / this->Total);
    return !this->Self->GetAbortExecute();
  }

  // Whether the loop at item (0-based) reports after it, every sixteenth
  // of n items.
  static bool Due(vtkIdType item, vtkIdType n)
  {
    return item % std::max<vtkIdType>(1, n / 16) == 0;
  }
};

// Why the input cannot have frames, or empty.
std::string CheckInput(vtkPolyData* input, double tilingFactor)
{
  if (!std::isfinite(tilingFactor) || !(tilingFactor > 0.0))
  {
    std::ostringstream msg;
    msg << "TilingFactor is " << tilingFactor << ", expected a positive number";
    return msg.str();
  }
  if (!input || input->GetNumberOfPoints() < 1)
  {
    return "the input has no points";
  }
  vtkDataArray* tcoords = input->GetPointData()->GetTCoords();
  if (!tcoords || tcoords->GetNumberOfComponents() < 2)
  {
    return "the input has no 2D texture coordinates (TCoords)";
  }
  if (input->GetNumberOfPolys() + input->GetNumberOfStrips() < 1)
  {
    return "the input has no triangles";
  }
  return std::string();
}

// The surface's usable point normals, normalized, into normals; bad marks
// the others. Returns how many are bad.
vtkIdType CopyNormals(vtkPolyData* surface, vtkFloatArray* normals, std::vector<bool>& bad)
{
  const vtkIdType np = surface->GetNumberOfPoints();
  bad.assign(np, true);
  vtkDataArray* inNormals = surface->GetPointData()->GetNormals();
  if (!inNormals || inNormals->GetNumberOfComponents() != 3 || inNormals->GetNumberOfTuples() != np)
  {
    return np;
  }
  vtkIdType count = 0;
  for (vtkIdType i = 0; i < np; ++i)
  {
    double n[3];
    inNormals->GetTuple(i, n);
    const double length = std::sqrt(Dot(n, n));
    if (IsFinite(n) && length > 0.0 && std::isfinite(length))
    {
      normals->SetTuple3(i, n[0] / length, n[1] / length, n[2] / length);
      bad[i] = false;
    }
    else
    {
      ++count;
    }
  }
  return count;
}

// The normals of vtkPolyDataNormals (splitting off) where bad; false when
// it did not give one per point.
bool FillNormals(
  vtkPoints* points, vtkCellArray* triangles, const std::vector<bool>& bad, vtkFloatArray* normals)
{
  vtkNew<vtkPolyData> bare;
  bare->SetPoints(points);
  bare->SetPolys(triangles);
  vtkNew<vtkPolyDataNormals> computeNormals;
  computeNormals->SetInputData(bare);
  computeNormals->SplittingOff();
  computeNormals->ComputePointNormalsOn();
  computeNormals->ComputeCellNormalsOff();
  computeNormals->Update();
  vtkDataArray* computed = computeNormals->GetOutput()->GetPointData()->GetNormals();
  const vtkIdType np = points->GetNumberOfPoints();
  if (!computed || computed->GetNumberOfTuples() != np)
  {
    return false;
  }
  for (vtkIdType i = 0; i < np; ++i)
  {
    if (!bad[i])
    {
      continue;
    }
    double n[3];
    computed->GetTuple(i, n);
    const double length = std::sqrt(Dot(n, n));
    if (IsFinite(n) && length > 0.0 && std::isfinite(length))
    {
      normals->SetTuple3(i, n[0] / length, n[1] / length, n[2] / length);
    }
    else
    {
      // A point on no triangle: any unit vector will do.
      normals->SetTuple3(i, 0.0, 0.0, 1.0);
    }
  }
  return true;
}

// The point tangents of vtkPolyDataTangents, or nullptr when it did not
// give one per point.
vtkSmartPointer<vtkDataArray> TangentsOf(
  vtkPoints* points, vtkCellArray* triangles, vtkDataArray* tcoords)
{
  vtkNew<vtkPolyData> textured;
  textured->SetPoints(points);
  textured->SetPolys(triangles);
  textured->GetPointData()->SetTCoords(tcoords);
  vtkNew<vtkPolyDataTangents> computeTangents;
  computeTangents->SetInputData(textured);
  computeTangents->ComputePointTangentsOn();
  computeTangents->ComputeCellTangentsOff();
  computeTangents->Update();
  vtkDataArray* tangents = computeTangents->GetOutput()->GetPointData()->GetTangents();
  if (tangents && tangents->GetNumberOfTuples() != points->GetNumberOfPoints())
  {
    return nullptr;
  }
  return tangents;
}

// The same tangents, skipping degenerate triangles (counted in
// degenerate), summed per point into robust, for the points where
// vtkPolyDataTangents fails; also the sums of dP/dt into alongT, for the
// handedness of the bitangent. False when aborted.
bool SumTangents(vtkPoints* points, vtkCellArray* triangles, vtkDataArray* tcoords,
  std::vector<double>& robust, std::vector<double>& alongT, vtkIdType& degenerate,
  const StepProgress& progress, double done)
{
  const vtkIdType nt = triangles->GetNumberOfCells();
  auto it = vtk::TakeSmartPointer(triangles->NewIterator());
  vtkIdType cell = 0;
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    if (StepProgress::Due(++cell, nt) && !progress.Report(done + cell))
    {
      return false;
    }
    vtkIdType npts;
    const vtkIdType* ids;
    it->GetCurrentCell(npts, ids);
    if (npts != 3)
    {
      continue;
    }
    double p[3][3], uv[3][2];
    for (int k = 0; k < 3; ++k)
    {
      points->GetPoint(ids[k], p[k]);
      uv[k][0] = tcoords->GetComponent(ids[k], 0);
      uv[k][1] = tcoords->GetComponent(ids[k], 1);
    }
    double a[3], b[3], c[3];
    for (int k = 0; k < 3; ++k)
    {
      a[k] = p[2][k] - p[1][k];
      b[k] = p[0][k] - p[1][k];
    }
    c[0] = a[1] * b[2] - a[2] * b[1];
    c[1] = a[2] * b[0] - a[0] * b[2];
    c[2] = a[0] * b[1] - a[1] * b[0];
    const double du1 = uv[2][0] - uv[1][0], dv1 = uv[2][1] - uv[1][1];
    const double du2 = uv[0][0] - uv[1][0], dv2 = uv[0][1] - uv[1][1];
    const double det = du1 * dv2 - du2 * dv1;
    const bool zeroArea = !(std::sqrt(Dot(c, c)) > 1e-12 * (Dot(a, a) + Dot(b, b)));
    const bool zeroUV = !(std::abs(det) > 1e-12 * (du1 * du1 + dv1 * dv1 + du2 * du2 + dv2 * dv2));
    if (zeroArea || zeroUV || !IsFinite(c) || !std::isfinite(det))
    {
      ++degenerate;
      continue;
    }
    for (int k = 0; k < 3; ++k)
    {
      const double t = (dv2 * a[k] - dv1 * b[k]) / det;
      const double bt = (du1 * b[k] - du2 * a[k]) / det;
      for (int corner = 0; corner < 3; ++corner)
      {
        robust[3 * ids[corner] + k] += t;
        alongT[3 * ids[corner] + k] += bt;
      }
    }
  }
  return true;
}

// Point i's frame: its tangent, orthonormalized against the normal n, from
// vtkPolyDataTangents' t, else the robust sum r (repaired), else any
// perpendicular (fallback); and the bitangent s N x T whose sign follows
// alongT.
void Frame(const double n[3], double t[3], const double r[3], const double alongT[3], double b[3],
  vtkIdType& repaired, vtkIdType& fallback)
{
  // vtkPolyDataTangents returns unit sums: a good one keeps most of its
  // length after the projection.
  if (!Orthonormalize(n, t, 1e-3))
  {
    ++repaired;
    const double length = std::sqrt(Dot(r, r));
    t[0] = r[0];
    t[1] = r[1];
    t[2] = r[2];
    if (!(length > 0.0) || !Orthonormalize(n, t, 1e-6 * length))
    {
      ++fallback;
      Perpendicular(n, t);
    }
  }
  const double c[3] = { n[1] * t[2] - n[2] * t[1], n[2] * t[0] - n[0] * t[2],
    n[0] * t[1] - n[1] * t[0] };
  const double sign = Dot(c, alongT) < 0.0 ? -1.0 : 1.0;
  for (int k = 0; k < 3; ++k)
  {
    b[k] = sign * c[k];
  }
}

// Every point's frame (see Frame) into tangents and bitangents, from the
// normals and vtkPolyDataTangents' tangents (may be null); false when
// aborted.
bool Frames(vtkDataArray* normals, vtkDataArray* vtkTangents, const std::vector<double>& robust,
  const std::vector<double>& alongT, vtkDataArray* tangents, vtkDataArray* bitangents,
  vtkIdType& repaired, vtkIdType& fallback, const StepProgress& progress, double done)
{
  const vtkIdType np = normals->GetNumberOfTuples();
  for (vtkIdType i = 0; i < np; ++i)
  {
    if (StepProgress::Due(i + 1, np) && !progress.Report(done + i + 1))
    {
      return false;
    }
    double n[3], t[3] = { 0.0, 0.0, 0.0 }, b[3];
    normals->GetTuple(i, n);
    if (vtkTangents)
    {
      vtkTangents->GetTuple(i, t);
    }
    Frame(n, t, &robust[3 * i], &alongT[3 * i], b, repaired, fallback);
    tangents->SetTuple(i, t);
    bitangents->SetTuple(i, b);
  }
  return true;
}

// The np texture coordinates times factor, of the input's type and name (or
// the vocabulary's); nullptr when aborted.
vtkSmartPointer<vtkDataArray> Tile(
  vtkDataArray* tcoords, vtkIdType np, double factor, const StepProgress& progress, double done)
{
  vtkSmartPointer<vtkDataArray> tiled = vtk::TakeSmartPointer(tcoords->NewInstance());
  tiled->DeepCopy(tcoords);
  tiled->SetName(tcoords->GetName() ? tcoords->GetName() : vtkBTFVocabulary::TCoordsArray);
  for (vtkIdType i = 0; i < np; ++i)
  {
    if (StepProgress::Due(i + 1, np) && !progress.Report(done + i + 1))
    {
      return nullptr;
    }
    for (int k = 0; k < tiled->GetNumberOfComponents(); ++k)
    {
      tiled->SetComponent(i, k, factor * tcoords->GetComponent(i, k));
    }
  }
  return tiled;
}

// A float array of 3 components per point, named.
vtkSmartPointer<vtkFloatArray> Vectors(const char* name, vtkIdType np)
{
  auto array = vtkSmartPointer<vtkFloatArray>::New();
  array->SetName(name);
  array->SetNumberOfComponents(3);
  array->SetNumberOfTuples(np);
  return array;
}

// The surface with its normals, tangents and texture coordinates replaced
// by the frames' and the tiled ones.
void Assemble(vtkPolyData* output, vtkPolyData* surface, vtkDataArray* normals,
  vtkDataArray* tangents, vtkDataArray* bitangents, vtkDataArray* tcoords, vtkDataArray* tiled)
{
  output->ShallowCopy(surface);
  vtkPointData* pd = output->GetPointData();
  for (const char* name : { vtkBTFVocabulary::NormalsArray, vtkBTFVocabulary::TangentsArray,
         vtkBTFVocabulary::BitangentsArray })
  {
    pd->RemoveArray(name);
  }
  if (pd->GetNormals())
  {
    pd->RemoveArray(pd->GetNormals()->GetName());
  }
  if (pd->GetTangents())
  {
    pd->RemoveArray(pd->GetTangents()->GetName());
  }
  if (tcoords->GetName())
  {
    pd->RemoveArray(tcoords->GetName());
  }
  pd->SetNormals(normals);
  pd->SetTangents(tangents);
  pd->AddArray(bitangents);
  pd->SetTCoords(tiled);
}
}

//------------------------------------------------------------------------------
int vtkBTFSurfaceFrames::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  this->NumberOfDegenerateTriangles = 0;
  this->NumberOfRepairedTangents = 0;
  this->NumberOfFallbackTangents = 0;
  const std::string problem = CheckInput(input, this->TilingFactor);
  if (!problem.empty())
  {
    vtkErrorMacro(<< problem);
    return 0;
  }
  // Triangles only: vtkPolyDataTangents accepts nothing else.
  vtkSmartPointer<vtkPolyData> surface = vtkBTFTriangleSurface::Triangulate(input, false);
  if (!surface || surface->GetNumberOfPolys() < 1)
  {
    vtkErrorMacro("the input could not be triangulated");
    return 0;
  }
  const vtkIdType np = surface->GetNumberOfPoints();
  vtkPoints* points = surface->GetPoints();
  vtkCellArray* triangles = surface->GetPolys();
  vtkDataArray* tcoords = surface->GetPointData()->GetTCoords();
  const vtkIdType nt = triangles->GetNumberOfCells();

  // Normals: the input's, normalized, where they are usable, else
  // vtkPolyDataNormals'.
  vtkSmartPointer<vtkFloatArray> normals = Vectors(vtkBTFVocabulary::NormalsArray, np);
  std::vector<bool> badNormal;
  const vtkIdType bad = CopyNormals(surface, normals, badNormal);
  const double normalsWork = bad > 0 ? static_cast<double>(np + nt) : 0.0;
  const StepProgress progress{ this, normalsWork + (np + nt) + nt + 2.0 * np };
  if (bad > 0)
  {
    if (!FillNormals(points, triangles, badNormal, normals))
    {
      vtkErrorMacro("vtkPolyDataNormals did not give one normal per point");
      return 0;
    }
    if (!progress.Report(normalsWork))
    {
      return 1;
    }
  }

  // Tangents: vtkPolyDataTangents', and the robust sums where it fails.
  vtkSmartPointer<vtkDataArray> vtkTangents = TangentsOf(points, triangles, tcoords);
  double done = normalsWork + (np + nt);
  if (!progress.Report(done))
  {
    return 1;
  }
  std::vector<double> robust(3 * static_cast<size_t>(np), 0.0);
  std::vector<double> alongT(3 * static_cast<size_t>(np), 0.0);
  if (!SumTangents(points, triangles, tcoords, robust, alongT, this->NumberOfDegenerateTriangles,
        progress, done))
  {
    return 1;
  }

  // The frames.
  vtkSmartPointer<vtkFloatArray> tangents = Vectors(vtkBTFVocabulary::TangentsArray, np);
  vtkSmartPointer<vtkFloatArray> bitangents = Vectors(vtkBTFVocabulary::BitangentsArray, np);
  done += nt;
  if (!Frames(normals, vtkTangents, robust, alongT, tangents, bitangents,
        this->NumberOfRepairedTangents, this->NumberOfFallbackTangents, progress, done))
  {
    return 1;
  }

  vtkSmartPointer<vtkDataArray> tiled = Tile(tcoords, np, this->TilingFactor, progress, done + np);
  if (!tiled)
  {
    return 1;
  }
  Assemble(output, surface, normals, tangents, bitangents, tcoords, tiled);
  return 1;
}

//------------------------------------------------------------------------------
void vtkBTFSurfaceFrames::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TilingFactor: " << this->TilingFactor << "\n";
  os << indent << "NumberOfDegenerateTriangles: " << this->NumberOfDegenerateTriangles << "\n";
  os << indent << "NumberOfRepairedTangents: " << this->NumberOfRepairedTangents << "\n";
  os << indent << "NumberOfFallbackTangents: " << this->NumberOfFallbackTangents << "\n";
}
