// vtkBTFOrientationField: a constant direction on a plane comes out exactly;
// on closed surfaces the singularity indices sum to the Euler
// characteristic (Poincaré-Hopf: sphere 2, torus 0, a genus-3 surface -4)
// for 1-, 2- and 4-direction fields; relaxation makes a noisy field
// smoother; the smoothness reported agrees with the same measure taken
// here; the frames are orthonormal; bad parameters fail with their message.
#include "vtkBTFOrientationField.h"
#include "vtkBTFRetile.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkTriangleFilter.h"

#include "BTFSourcesTestUtilities.h"
#include "BTFSurfaceTestUtilities.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <random>
#include <string>

namespace
{
using btftest::Check;
using btftest::ExpectRefusal;
using btftest::Text;

// Unit tangents orthogonal to unit normals, bitangents N x T.
void CheckFrames(vtkPolyData* out, const std::string& name)
{
  vtkPointData* pd = out->GetPointData();
  vtkDataArray* n = pd->GetNormals();
  vtkDataArray* t = pd->GetTangents();
  vtkDataArray* b = pd->GetArray("Bitangents");
  Check(n && t && b, name + ": missing Normals, Tangents or Bitangents");
  if (!n || !t || !b)
  {
    return;
  }
  double worst = 0.0;
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    double nn[3], tt[3], bb[3], c[3];
    n->GetTuple(i, nn);
    t->GetTuple(i, tt);
    b->GetTuple(i, bb);
    vtkMath::Cross(nn, tt, c);
    worst = std::max({ worst, std::abs(vtkMath::Norm(nn) - 1.0), std::abs(vtkMath::Norm(tt) - 1.0),
      std::abs(vtkMath::Dot(nn, tt)), vtkMath::Distance2BetweenPoints(c, bb) });
  }
  Check(worst < 1e-5, name + ": frames off orthonormal by " + Text(worst));
}

// The mean angle (degrees) between the tangent at one end of each edge and
// the tangent at the other end turned onto its plane by the smallest
// rotation between the normals, modulo 2 pi / n.
double Smoothness(vtkPolyData* out, int n)
{
  vtkDataArray* normals = out->GetPointData()->GetNormals();
  vtkDataArray* tangents = out->GetPointData()->GetTangents();
  std::map<std::pair<vtkIdType, vtkIdType>, int> edges;
  for (const auto& t : btftest::Triangles(out))
  {
    for (int k = 0; k < 3; ++k)
    {
      edges[{ std::min(t[k], t[(k + 1) % 3]), std::max(t[k], t[(k + 1) % 3]) }] = 1;
    }
  }
  double sum = 0.0;
  for (const auto& e : edges)
  {
    double a[3], b[3], ta[3], tb[3], axis[3], moved[3];
    normals->GetTuple(e.first.first, a);
    normals->GetTuple(e.first.second, b);
    tangents->GetTuple(e.first.first, ta);
    tangents->GetTuple(e.first.second, tb);
    vtkMath::Cross(a, b, axis);
    const double s = vtkMath::Norm(axis), c = vtkMath::Dot(a, b);
    const double angle = std::atan2(s, c);
    if (s > 0.0)
    {
      vtkMath::MultiplyScalar(axis, 1.0 / s);
    }
    // Rodrigues' rotation of ta about axis by angle.
    double cross[3];
    vtkMath::Cross(axis, ta, cross);
    const double along = vtkMath::Dot(axis, ta);
    for (int d = 0; d < 3; ++d)
    {
      moved[d] = ta[d] * std::cos(angle) + cross[d] * std::sin(angle) +
        axis[d] * along * (1.0 - std::cos(angle));
    }
    double bxm[3];
    vtkMath::Cross(moved, tb, bxm);
    double turn = std::atan2(vtkMath::Dot(bxm, b), vtkMath::Dot(moved, tb));
    turn = std::remainder(n * turn, 2.0 * vtkMath::Pi()) / n;
    sum += std::abs(turn);
  }
  return vtkMath::DegreesFromRadians(sum / edges.size());
}

bool Field(vtkBTFOrientationField* field, vtkPolyData* input, vtkTest::ErrorObserver* catcher)
{
  field->SetInputData(input);
  return btftest::Run(field, catcher);
}

// The index sum is the Euler characteristic, every index a multiple of 1/n
// and the count of singular triangles the count of nonzero indices.
void CheckIndices(vtkBTFOrientationField* field, vtkPolyData* input, const std::string& name)
{
  vtkNew<vtkTest::ErrorObserver> catcher;
  const bool ok = Field(field, input, catcher);
  Check(ok, name + " was refused: " + catcher->GetErrorMessage());
  vtkPolyData* out = field->GetOutput();
  CheckFrames(out, name);
  const long chi = btftest::EulerCharacteristic(out);
  const double sum = btftest::FieldValue(out, vtkBTFOrientationField::INDEX_SUM());
  Check(std::abs(sum - chi) < 1e-9,
    name + ": the indices sum to " + Text(sum) + ", the Euler characteristic is " +
      std::to_string(chi));
  vtkDataArray* indices = out->GetCellData()->GetArray(vtkBTFOrientationField::SINGULARITY_INDEX());
  const int n = field->GetSymmetry();
  vtkIdType singular = 0;
  double total = 0.0, offGrid = 0.0;
  for (vtkIdType f = 0; indices && f < indices->GetNumberOfTuples(); ++f)
  {
    const double index = indices->GetTuple1(f);
    singular += index != 0.0 ? 1 : 0;
    total += index;
    offGrid = std::max(offGrid, std::abs(index * n - std::round(index * n)));
  }
  Check(indices && offGrid < 1e-6 && std::abs(total - sum) < 1e-6 &&
      singular == btftest::FieldValue(out, vtkBTFOrientationField::SINGULARITIES()),
    name + ": the per-triangle indices do not match the summary");
  Check(std::abs(Smoothness(out, n) -
          btftest::FieldValue(out, vtkBTFOrientationField::SMOOTHNESS())) < 1e-3,
    name + ": OrientationSmoothness " +
      Text(btftest::FieldValue(out, vtkBTFOrientationField::SMOOTHNESS())) + ", measured here " +
      Text(Smoothness(out, n)));
}

}

int TestBTFOrientationField(int, char*[])
{
  vtkNew<vtkBTFOrientationField> field;
  vtkNew<vtkTest::ErrorObserver> catcher;
  bool ok = false;

  // A tilted plane and a constant direction: the projection, exactly, for
  // every symmetry; nothing to smooth and no singularity.
  vtkNew<vtkPlaneSource> planeSource;
  planeSource->SetResolution(16, 12);
  planeSource->SetNormal(1.0, 2.0, 3.0);
  vtkNew<vtkTriangleFilter> plane;
  plane->SetInputConnection(planeSource->GetOutputPort());
  plane->Update();
  double normal[3] = { 1.0, 2.0, 3.0 }, expected[3] = { 0.4, -0.1, 0.7 };
  vtkMath::Normalize(normal);
  const double along = vtkMath::Dot(expected, normal);
  for (int d = 0; d < 3; ++d)
  {
    expected[d] -= along * normal[d];
  }
  vtkMath::Normalize(expected);
  field->SetDirection(0.4, -0.1, 0.7);
  for (int n : { 1, 2, 4 })
  {
    field->SetSymmetry(n);
    ok = Field(field, plane->GetOutput(), catcher);
    Check(ok, "the plane was refused: " + catcher->GetErrorMessage());
    vtkPolyData* out = field->GetOutput();
    CheckFrames(out, "plane");
    double worst = 0.0;
    for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
    {
      double t[3];
      out->GetPointData()->GetTangents()->GetTuple(i, t);
      worst = std::max(worst, std::sqrt(vtkMath::Distance2BetweenPoints(t, expected)));
    }
    Check(worst < 1e-6 && out->GetNumberOfPoints() == plane->GetOutput()->GetNumberOfPoints(),
      "plane, N = " + std::to_string(n) + ": a tangent is " + Text(worst) + " off the direction");
    Check(btftest::FieldValue(out, vtkBTFOrientationField::SMOOTHNESS()) < 1e-6 &&
        btftest::FieldValue(out, vtkBTFOrientationField::SINGULARITIES()) == 0,
      "plane: not perfectly smooth");
  }

  // Poincaré-Hopf on a sphere, VTK's torus and CGAL's genus-3 surface.
  auto sphere = btftest::Sphere(1.0, 32);
  auto torus = btftest::Torus(60, 30);
  auto genus3 = btftest::ReadOFF(btftest::CGALMesh("3torus.off"));
  Check(genus3 != nullptr, "3torus.off could not be read");
  vtkNew<vtkBTFRetile> retile;
  retile->SetInputData(genus3);
  retile->SetTargetNumberOfVertices(1500);
  retile->SetMaximumHausdorffDistance(1.0);
  retile->Update();
  field->SetDirection(0.3, 0.5, 1.0);
  for (int n : { 1, 2, 4 })
  {
    field->SetSymmetry(n);
    const std::string symmetry = ", N = " + std::to_string(n);
    CheckIndices(field, sphere, "sphere" + symmetry);
    CheckIndices(field, torus, "torus" + symmetry);
    CheckIndices(field, retile->GetOutput(), "genus 3" + symmetry);
  }
  Check(btftest::EulerCharacteristic(retile->GetOutput()) == -4, "3torus.off is not of genus 3");

  // The torus and the axis direction: a field with no singularity at all.
  field->SetSymmetry(1);
  field->SetDirection(0.0, 0.0, 1.0);
  CheckIndices(field, torus, "torus along z");
  Check(btftest::FieldValue(field->GetOutput(), vtkBTFOrientationField::SINGULARITIES()) == 0,
    "torus along z: singularities");

  // A noisy user field on the sphere: relaxation makes it smoother, and
  // keeps Poincaré-Hopf.
  {
    vtkNew<vtkPolyData> noisy;
    noisy->DeepCopy(sphere);
    vtkNew<vtkFloatArray> directions;
    directions->SetName("UserDirections");
    directions->SetNumberOfComponents(3);
    std::mt19937 random(7);
    std::uniform_real_distribution<double> jitter(-0.6, 0.6);
    for (vtkIdType i = 0; i < noisy->GetNumberOfPoints(); ++i)
    {
      directions->InsertNextTuple3(1.0 + jitter(random), jitter(random), 0.3 + jitter(random));
    }
    noisy->GetPointData()->AddArray(directions);
    field->SetDirectionArrayName("UserDirections");
    field->RelaxOff();
    CheckIndices(field, noisy, "noisy sphere, projected");
    const double before = btftest::FieldValue(field->GetOutput(), "OrientationSmoothness");
    Check(btftest::FieldValue(field->GetOutput(), vtkBTFOrientationField::DEVIATION()) < 1e-9,
      "the unrelaxed field deviates from the user's");
    field->RelaxOn();
    CheckIndices(field, noisy, "noisy sphere, relaxed");
    const double after = btftest::FieldValue(field->GetOutput(), "OrientationSmoothness");
    Check(after < 0.5 * before,
      "relaxing the noisy field took its smoothness from " + Text(before) + " to " + Text(after));
    field->SetDirectionArrayName("NoSuchArray");
    ExpectRefusal(field, noisy, "no 3-component point array named 'NoSuchArray'");
    field->SetDirectionArrayName(nullptr);
  }

  // Bad parameters and inputs.
  field->SetDirection(normal);
  ExpectRefusal(field, plane->GetOutput(), "no tangential part");
  field->SetDirection(0.0, 0.0, 0.0);
  ExpectRefusal(field, sphere, "nonzero finite vector");
  field->SetDirection(1.0, 0.0, 0.0);
  field->SetSymmetry(7);
  ExpectRefusal(field, sphere, "Symmetry");
  field->SetSymmetry(1);
  field->SetConstraintWeight(0.0);
  ExpectRefusal(field, sphere, "ConstraintWeight");
  field->SetConstraintWeight(10.0);
  ExpectRefusal(field, vtkNew<vtkPolyData>(), "empty");
  return btftest::Failures() == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
