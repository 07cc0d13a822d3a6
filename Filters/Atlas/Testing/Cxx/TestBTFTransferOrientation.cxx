// vtkBTFTransferOrientation on a torus: a fine periodic mesh carries the
// field along the ring, T = (-sin u, cos u, 0), and an atlas of a coarser
// torus in two charts (the second turned by 90 degrees in the texture,
// points duplicated along the seams) receives it. Checked: the carried
// tangents are the field (within 0.2 degrees), orthogonal to the normals,
// the same on both copies of a seam point, with B = N x T and the normals
// carried too; tangents derived from the atlas's texture coordinates
// (vtkPolyDataTangents) turn by 90 degrees in the second chart, the carried
// ones do not; a 4-direction field (corners turned by multiples of 90
// degrees) is interpolated as such with Symmetry 4 and not without;
// refusals.
#include "vtkBTFTransferOrientation.h"
#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataTangents.h"

#include "BTFAtlasTestUtilities.h"
#include "BTFSourcesTestUtilities.h"
#include "BTFSurfaceTestUtilities.h"

#include <cmath>
#include <iostream>
#include <string>
#include <vector>

namespace
{
using btftest::Check;

using btfatlastest::Degrees;
using btfatlastest::TorusPoint;
void Field(const double p[3], double t[3])
{
  btfatlastest::TorusField(p, t);
}
void Normal(const double p[3], double n[3])
{
  btfatlastest::TorusNormal(p, n);
}

// The periodic torus of nu x nv quads carrying the field, its corner k
// tangent turned by turns(i, j) quarter turns about the normal.
vtkSmartPointer<vtkPolyData> Source(int nu, int nv, int (*turns)(int, int))
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkFloatArray> tangents, normals;
  tangents->SetName("Tangents");
  tangents->SetNumberOfComponents(3);
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  for (int j = 0; j < nv; ++j)
  {
    for (int i = 0; i < nu; ++i)
    {
      double p[3], t[3], n[3], b[3];
      TorusPoint(2 * vtkMath::Pi() * i / nu, 2 * vtkMath::Pi() * j / nv, p);
      points->InsertNextPoint(p);
      Field(p, t);
      Normal(p, n);
      vtkMath::Cross(n, t, b);
      const double angle = 0.5 * vtkMath::Pi() * turns(i, j);
      double turned[3];
      for (int k = 0; k < 3; ++k)
      {
        turned[k] = std::cos(angle) * t[k] + std::sin(angle) * b[k];
      }
      tangents->InsertNextTuple(turned);
      normals->InsertNextTuple(n);
    }
  }
  vtkNew<vtkCellArray> polys;
  for (int j = 0; j < nv; ++j)
  {
    for (int i = 0; i < nu; ++i)
    {
      auto id = [&](int a, int b) { return static_cast<vtkIdType>((b % nv) * nu + a % nu); };
      const vtkIdType t1[3] = { id(i, j), id(i + 1, j), id(i + 1, j + 1) };
      const vtkIdType t2[3] = { id(i, j), id(i + 1, j + 1), id(i, j + 1) };
      polys->InsertNextCell(3, t1);
      polys->InsertNextCell(3, t2);
    }
  }
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->SetPoints(points);
  mesh->SetPolys(polys);
  mesh->GetPointData()->AddArray(tangents);
  mesh->GetPointData()->AddArray(normals);
  return mesh;
}

// A coarser torus cut into two charts, the second turned by 90 degrees in
// the texture.
vtkSmartPointer<vtkPolyData> Atlas(int nu, int nv, double scale = 1.0)
{
  return btfatlastest::TwoChartTorus(nu, nv, scale);
}

int NoTurn(int, int)
{
  return 0;
}

int QuarterTurns(int i, int j)
{
  return (i * 7 + j * 3) % 4;
}

vtkSmartPointer<vtkPolyData> Transfer(vtkPolyData* atlas, vtkPolyData* source, int symmetry)
{
  vtkNew<vtkBTFTransferOrientation> transfer;
  transfer->SetInputData(atlas);
  transfer->SetSourceData(source);
  transfer->SetSymmetry(symmetry);
  if (!btftest::Run(transfer))
  {
    return nullptr;
  }
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->ShallowCopy(transfer->GetOutput());
  return out;
}

void TestField()
{
  auto source = Source(120, 40, NoTurn);
  auto atlas = Atlas(30, 12);
  auto out = Transfer(atlas, source, 1);
  Check(out != nullptr, "the transfer failed");
  if (!out)
  {
    return;
  }
  vtkDataArray* tangents = out->GetPointData()->GetTangents();
  vtkDataArray* normals = out->GetPointData()->GetNormals();
  vtkDataArray* bitangents = out->GetPointData()->GetArray("Bitangents");
  Check(tangents && normals && bitangents, "missing Tangents, Normals or Bitangents");
  if (!tangents || !normals || !bitangents)
  {
    return;
  }
  // Atlas-derived tangents for comparison.
  vtkNew<vtkPolyData> withNormals;
  withNormals->ShallowCopy(atlas);
  withNormals->GetPointData()->SetNormals(normals);
  vtkNew<vtkPolyDataTangents> derived;
  derived->SetInputData(withNormals);
  derived->Update();
  vtkDataArray* derivedTangents = derived->GetOutput()->GetPointData()->GetTangents();

  double worstField = 0.0, worstNormal = 0.0, worstOrthogonal = 0.0, worstFrame = 0.0;
  double derivedFirst = 0.0, derivedSecond = 180.0;
  const vtkIdType perChart = atlas->GetNumberOfPoints() / 2;
  for (vtkIdType i = 0; i < atlas->GetNumberOfPoints(); ++i)
  {
    double p[3], field[3], n[3], t[3], m[3], b[3], nxt[3], d[3];
    atlas->GetPoint(i, p);
    Field(p, field);
    Normal(p, n);
    tangents->GetTuple(i, t);
    normals->GetTuple(i, m);
    bitangents->GetTuple(i, b);
    vtkMath::Cross(m, t, nxt);
    worstField = std::max(worstField, Degrees(t, field));
    worstNormal = std::max(worstNormal, Degrees(m, n));
    worstOrthogonal = std::max(worstOrthogonal, std::abs(vtkMath::Dot(t, m)));
    worstFrame = std::max(worstFrame, std::sqrt(vtkMath::Distance2BetweenPoints(b, nxt)));
    derivedTangents->GetTuple(i, d);
    vtkMath::Normalize(d);
    if (i < perChart)
    {
      derivedFirst = std::max(derivedFirst, Degrees(d, field));
    }
    else
    {
      derivedSecond = std::min(derivedSecond, Degrees(d, field));
    }
  }
  std::cout << "carried tangents: worst " << worstField << " deg from the field; normals "
            << worstNormal << " deg; atlas-derived tangents: chart 0 within " << derivedFirst
            << " deg, chart 1 at least " << derivedSecond << " deg from the field\n";
  Check(worstField <= 0.2,
    "a carried tangent is " + std::to_string(worstField) + " degrees from the field");
  Check(worstNormal <= 1.0, "a carried normal is " + std::to_string(worstNormal) + " degrees off");
  Check(worstOrthogonal <= 1e-6, "a tangent is not orthogonal to its normal");
  Check(worstFrame <= 1e-5, "Bitangents are not N x T");
  Check(derivedFirst <= 10.0 && derivedSecond >= 60.0,
    "the atlas-derived tangents do not turn with the second chart (as the test assumes)");

  // The copies of a seam point have the same frame.
  vtkIdType seamPoints = 0, differ = 0; // beyond float rounding
  for (vtkIdType i = 0; i < atlas->GetNumberOfPoints(); ++i)
  {
    for (vtkIdType j = i + 1; j < atlas->GetNumberOfPoints(); ++j)
    {
      double a[3], b[3];
      atlas->GetPoint(i, a);
      atlas->GetPoint(j, b);
      if (vtkMath::Distance2BetweenPoints(a, b) < 1e-24)
      {
        ++seamPoints;
        for (int k = 0; k < 3; ++k)
        {
          differ += std::abs(tangents->GetComponent(i, k) - tangents->GetComponent(j, k)) > 1e-6;
        }
      }
    }
  }
  Check(seamPoints > 0 && differ == 0,
    std::to_string(differ) + " tangent components differ on " + std::to_string(seamPoints) +
      " seam point pairs");
  Check(out->GetFieldData()->GetArray(vtkBTFTransferOrientation::MAXIMUM_DISTANCE()) &&
      out->GetFieldData()
          ->GetArray(vtkBTFTransferOrientation::MAXIMUM_DISTANCE())
          ->GetComponent(0, 0) < 1e-3,
    "the maximum distance figure");
}

// The worst angle of the carried tangents from the field modulo 90 degrees.
double WorstModuloQuarter(vtkPolyData* out)
{
  double worst = 0.0;
  vtkDataArray* tangents = out->GetPointData()->GetTangents();
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    double p[3], field[3], t[3];
    out->GetPoint(i, p);
    Field(p, field);
    tangents->GetTuple(i, t);
    const double angle = std::fmod(Degrees(t, field), 90.0);
    worst = std::max(worst, std::min(angle, 90.0 - angle));
  }
  return worst;
}

void TestSymmetry()
{
  auto source = Source(120, 40, QuarterTurns);
  auto atlas = Atlas(30, 12);
  auto four = Transfer(atlas, source, 4);
  auto one = Transfer(atlas, source, 1);
  Check(four && one, "the transfer of a 4-direction field failed");
  if (!four || !one)
  {
    return;
  }
  const double worstFour = WorstModuloQuarter(four), worstOne = WorstModuloQuarter(one);
  std::cout << "4-direction field: worst " << worstFour << " deg (mod 90) with Symmetry 4, "
            << worstOne << " deg with Symmetry 1\n";
  Check(worstFour <= 0.2, "Symmetry 4: " + std::to_string(worstFour) + " degrees off the field");
  Check(worstOne >= 10.0, "Symmetry 1 should mix the turned corners");
}

void TestRefusals()
{
  auto source = Source(120, 40, NoTurn);
  vtkNew<vtkBTFTransferOrientation> transfer;
  transfer->SetSourceData(source);
  transfer->SetInputData(Atlas(10, 6, 1.2));
  Check(btftest::FailsWith(transfer, "does not lie on the source surface"), "off-surface input");
  transfer->SetInputData(Atlas(10, 6));
  vtkNew<vtkPolyData> bare;
  bare->SetPoints(source->GetPoints());
  bare->SetPolys(source->GetPolys());
  transfer->SetSourceData(bare);
  Check(btftest::FailsWith(transfer, "no point array Tangents"), "source without tangents");
  transfer->SetSourceData(source);
  transfer->SetSymmetry(7);
  Check(btftest::FailsWith(transfer, "Symmetry 7"), "symmetry out of range");
  transfer->SetSymmetry(1);
  Check(btftest::Run(transfer), "valid inputs after refusals");
}
}

int TestBTFTransferOrientation(int, char*[])
{
  TestField();
  TestSymmetry();
  TestRefusals();
  return btftest::Failures() == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
