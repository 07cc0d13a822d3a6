#include "vtkBTFSurfaceFrames.h"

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
#include "vtkTriangleFilter.h"

#include <algorithm>
#include <cmath>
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

  if (!std::isfinite(this->TilingFactor) || !(this->TilingFactor > 0.0))
  {
    vtkErrorMacro("TilingFactor is " << this->TilingFactor << ", expected a positive number");
    return 0;
  }
  if (!input || input->GetNumberOfPoints() < 1)
  {
    vtkErrorMacro("the input has no points");
    return 0;
  }
  vtkDataArray* inTCoords = input->GetPointData()->GetTCoords();
  if (!inTCoords || inTCoords->GetNumberOfComponents() < 2)
  {
    vtkErrorMacro("the input has no 2D texture coordinates (TCoords)");
    return 0;
  }
  if (input->GetNumberOfPolys() + input->GetNumberOfStrips() < 1)
  {
    vtkErrorMacro("the input has no triangles");
    return 0;
  }

  // Triangles only: vtkPolyDataTangents accepts nothing else.
  vtkSmartPointer<vtkPolyData> surface = input;
  vtkCellArray* inPolys = input->GetPolys();
  const bool onlyTriangles = input->GetNumberOfStrips() == 0 && input->GetNumberOfVerts() == 0 &&
    input->GetNumberOfLines() == 0 && inPolys->GetMaxCellSize() == 3 &&
    3 * input->GetNumberOfPolys() == inPolys->GetNumberOfConnectivityIds();
  if (!onlyTriangles)
  {
    vtkNew<vtkTriangleFilter> triangulate;
    triangulate->SetInputData(input);
    triangulate->PassVertsOff();
    triangulate->PassLinesOff();
    triangulate->Update();
    surface = triangulate->GetOutput();
    if (surface->GetNumberOfPolys() < 1 ||
      surface->GetNumberOfPoints() != input->GetNumberOfPoints())
    {
      vtkErrorMacro("the input could not be triangulated");
      return 0;
    }
  }
  const vtkIdType np = surface->GetNumberOfPoints();
  vtkPoints* points = surface->GetPoints();
  vtkCellArray* triangles = surface->GetPolys();
  vtkDataArray* tcoords = surface->GetPointData()->GetTCoords();

  // Normals: the input's, normalized, where they are usable.
  vtkNew<vtkFloatArray> normals;
  normals->SetName(vtkBTFVocabulary::NormalsArray);
  normals->SetNumberOfComponents(3);
  normals->SetNumberOfTuples(np);
  std::vector<bool> badNormal(np, true);
  vtkDataArray* inNormals = surface->GetPointData()->GetNormals();
  if (inNormals &&
    (inNormals->GetNumberOfComponents() != 3 || inNormals->GetNumberOfTuples() != np))
  {
    inNormals = nullptr;
  }
  vtkIdType bad = np;
  if (inNormals)
  {
    bad = 0;
    for (vtkIdType i = 0; i < np; ++i)
    {
      double n[3];
      inNormals->GetTuple(i, n);
      const double length = std::sqrt(Dot(n, n));
      if (IsFinite(n) && length > 0.0 && std::isfinite(length))
      {
        normals->SetTuple3(i, n[0] / length, n[1] / length, n[2] / length);
        badNormal[i] = false;
      }
      else
      {
        ++bad;
      }
    }
  }
  // Progress by the points and triangles that each step goes through
  // (vtkPolyDataNormals when needed, vtkPolyDataTangents, then each
  // sixteenth of the loops below); an abort leaves the output empty.
  const vtkIdType nt = triangles->GetNumberOfCells();
  const double normalsWork = bad > 0 ? static_cast<double>(np + nt) : 0.0;
  const double total = normalsWork + (np + nt) + nt + 2.0 * np;
  auto chunk = [](vtkIdType n) { return std::max<vtkIdType>(1, n / 16); };
  auto report = [&](double done)
  {
    this->UpdateProgress(done / total);
    return !this->GetAbortExecute();
  };
  if (bad > 0)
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
    if (!computed || computed->GetNumberOfTuples() != np)
    {
      vtkErrorMacro("vtkPolyDataNormals did not give one normal per point");
      return 0;
    }
    for (vtkIdType i = 0; i < np; ++i)
    {
      if (!badNormal[i])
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
    if (!report(normalsWork))
    {
      return 1;
    }
  }

  // Tangents of vtkPolyDataTangents.
  vtkNew<vtkPolyData> textured;
  textured->SetPoints(points);
  textured->SetPolys(triangles);
  textured->GetPointData()->SetTCoords(tcoords);
  vtkNew<vtkPolyDataTangents> computeTangents;
  computeTangents->SetInputData(textured);
  computeTangents->ComputePointTangentsOn();
  computeTangents->ComputeCellTangentsOff();
  computeTangents->Update();
  vtkDataArray* vtkTangents = computeTangents->GetOutput()->GetPointData()->GetTangents();
  if (vtkTangents && vtkTangents->GetNumberOfTuples() != np)
  {
    vtkTangents = nullptr;
  }
  double done = normalsWork + (np + nt);
  if (!report(done))
  {
    return 1;
  }

  // The same tangents, skipping degenerate triangles, for the points where
  // vtkPolyDataTangents fails.
  // Also the sums of dP/dt, for the handedness of the bitangent.
  std::vector<double> robust(3 * static_cast<size_t>(np), 0.0);
  std::vector<double> alongT(3 * static_cast<size_t>(np), 0.0);
  {
    auto it = vtk::TakeSmartPointer(triangles->NewIterator());
    vtkIdType cell = 0;
    for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
    {
      if (++cell % chunk(nt) == 0 && !report(done + cell))
      {
        return 1;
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
      const bool zeroUV =
        !(std::abs(det) > 1e-12 * (du1 * du1 + dv1 * dv1 + du2 * du2 + dv2 * dv2));
      if (zeroArea || zeroUV || !IsFinite(c) || !std::isfinite(det))
      {
        ++this->NumberOfDegenerateTriangles;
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
  }

  vtkNew<vtkFloatArray> tangents;
  tangents->SetName(vtkBTFVocabulary::TangentsArray);
  tangents->SetNumberOfComponents(3);
  tangents->SetNumberOfTuples(np);
  vtkNew<vtkFloatArray> bitangents;
  bitangents->SetName(vtkBTFVocabulary::BitangentsArray);
  bitangents->SetNumberOfComponents(3);
  bitangents->SetNumberOfTuples(np);
  done += nt;
  for (vtkIdType i = 0; i < np; ++i)
  {
    if ((i + 1) % chunk(np) == 0 && !report(done + i + 1))
    {
      return 1;
    }
    double n[3], t[3] = { 0.0, 0.0, 0.0 };
    normals->GetTuple(i, n);
    if (vtkTangents)
    {
      vtkTangents->GetTuple(i, t);
    }
    // vtkPolyDataTangents returns unit sums: a good one keeps most of its
    // length after the projection.
    if (!Orthonormalize(n, t, 1e-3))
    {
      ++this->NumberOfRepairedTangents;
      double* r = &robust[3 * i];
      const double length = std::sqrt(Dot(r, r));
      t[0] = r[0];
      t[1] = r[1];
      t[2] = r[2];
      if (!(length > 0.0) || !Orthonormalize(n, t, 1e-6 * length))
      {
        ++this->NumberOfFallbackTangents;
        Perpendicular(n, t);
      }
    }
    tangents->SetTuple(i, t);
    const double b[3] = { n[1] * t[2] - n[2] * t[1], n[2] * t[0] - n[0] * t[2],
      n[0] * t[1] - n[1] * t[0] };
    const double sign = Dot(b, &alongT[3 * i]) < 0.0 ? -1.0 : 1.0;
    bitangents->SetTuple3(i, sign * b[0], sign * b[1], sign * b[2]);
  }

  // Tiled texture coordinates, of the input's type and name.
  vtkSmartPointer<vtkDataArray> tiled = vtk::TakeSmartPointer(tcoords->NewInstance());
  tiled->DeepCopy(tcoords);
  tiled->SetName(tcoords->GetName() ? tcoords->GetName() : vtkBTFVocabulary::TCoordsArray);
  done += np;
  for (vtkIdType i = 0; i < np; ++i)
  {
    if ((i + 1) % chunk(np) == 0 && !report(done + i + 1))
    {
      return 1;
    }
    for (int k = 0; k < tiled->GetNumberOfComponents(); ++k)
    {
      tiled->SetComponent(i, k, this->TilingFactor * tcoords->GetComponent(i, k));
    }
  }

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
