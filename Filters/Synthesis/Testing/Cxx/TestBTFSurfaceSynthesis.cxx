// vtkBTFSurfaceSynthesis on a flat 51 x 51 vertex plane (spacing 1, a
// constant tangent field) with the textons of a 32 x 32, 4^4 height-field
// model: coherence (neighbour pairs whose sample offset is their spatial
// offset) and the neighbourhood error, both computed here independently,
// against the filter's field values and a random assignment; the labels
// and G' = G(s) (bilinear, periodic) at every vertex; the hierarchy; the
// terms request; determinism over runs and thread counts; bad input.
#include "vtkBTFFactorize.h"
#include "vtkBTFHeightFieldSource.h"
#include "vtkBTFModel.h"
#include "vtkBTFSurfaceSynthesis.h"
#include "vtkBTFTextonAnalysis.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkTriangleFilter.h"

#include "BTFSourcesTestUtilities.h"

#include <cmath>
#include <cstring>
#include <iostream>
#include <random>
#include <vector>

namespace
{
constexpr int Size = 32;
constexpr int Terms = 4;

struct Fixture
{
  vtkNew<vtkBTFHeightFieldSource> Source;
  vtkNew<vtkBTFFactorize> Factorize;
  vtkNew<vtkBTFTextonAnalysis> Analysis;
  vtkSmartPointer<vtkPolyData> Mesh;

  Fixture()
  {
    this->Source->SetPatternToWeave();
    this->Source->SetTextureSize(Size, Size);
    this->Source->SetAngularResolution(4, 4, 4, 4);
    this->Source->SetRaysPerTexel(1);
    this->Factorize->SetInputConnection(this->Source->GetOutputPort());
    this->Factorize->SetMethod(vtkBTFFactorize::Exact);
    this->Factorize->SetNumberOfTerms(Terms);
    this->Analysis->SetInputConnection(this->Factorize->GetOutputPort());
    this->Analysis->SetNumberOfTextons(12);
    this->Analysis->Update();
    // A plane of 51 x 51 vertices, 1 apart, in triangles; T = x, so that
    // B = N x T = y and the flattened offsets are (dx, dy).
    vtkNew<vtkPlaneSource> plane;
    plane->SetOrigin(0, 0, 0);
    plane->SetPoint1(50, 0, 0);
    plane->SetPoint2(0, 50, 0);
    plane->SetResolution(50, 50);
    vtkNew<vtkTriangleFilter> triangles;
    triangles->SetInputConnection(plane->GetOutputPort());
    triangles->Update();
    this->Mesh = triangles->GetOutput();
    vtkNew<vtkFloatArray> tangents;
    tangents->SetName("Tangents");
    tangents->SetNumberOfComponents(3);
    tangents->SetNumberOfTuples(this->Mesh->GetNumberOfPoints());
    for (vtkIdType i = 0; i < this->Mesh->GetNumberOfPoints(); ++i)
    {
      tangents->SetTuple3(i, 1, 0, 0);
    }
    this->Mesh->GetPointData()->AddArray(tangents);
  }

  vtkSmartPointer<vtkBTFSurfaceSynthesis> Synthesis(vtkPolyData* mesh = nullptr)
  {
    auto synthesis = vtkSmartPointer<vtkBTFSurfaceSynthesis>::New();
    synthesis->SetInputData(mesh ? mesh : this->Mesh.Get());
    // The model and textons as data: a terms request of the synthesis
    // does not re-execute the factorization the textons came from.
    synthesis->SetInputData(1, this->Analysis->GetOutput());
    synthesis->SetInputData(2, this->Factorize->GetOutput());
    synthesis->SetScale(1.0);
    return synthesis;
  }
};

double Field(vtkPolyData* output, const char* name)
{
  vtkDataArray* array = output->GetFieldData()->GetArray(name);
  return array ? array->GetTuple1(0) : -1.0;
}

int Nearest(double x, int n)
{
  const int i = static_cast<int>(std::floor(x + 0.5)) % n;
  return i < 0 ? i + n : i;
}

// Coherence and mean neighbourhood error of sample coordinates s (2 per
// vertex) on the plane, from all vertex pairs within radius 2.
void Measure(vtkPolyData* mesh, const std::vector<double>& s, const int* labels,
  const std::vector<double>& distance, int textons, double& coherence, double& error)
{
  const vtkIdType n = mesh->GetNumberOfPoints();
  vtkIdType pairs = 0, coherent = 0;
  double errorSum = 0.0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    double a[3];
    mesh->GetPoint(i, a);
    double sum = 0.0;
    int count = 0;
    for (vtkIdType j = 0; j < n; ++j)
    {
      double b[3];
      mesh->GetPoint(j, b);
      const double ox = b[0] - a[0];
      const double oy = b[1] - a[1];
      if (j == i || ox * ox + oy * oy > 4.0 + 1e-9)
      {
        continue;
      }
      double dx = s[2 * j] - s[2 * i] - ox;
      double dy = s[2 * j + 1] - s[2 * i + 1] - oy;
      dx -= Size * std::round(dx / Size);
      dy -= Size * std::round(dy / Size);
      coherent += (std::abs(dx) <= 0.5 && std::abs(dy) <= 0.5) ? 1 : 0;
      ++pairs;
      const int mine =
        labels[Nearest(s[2 * i] + ox, Size) + Size * Nearest(s[2 * i + 1] + oy, Size)];
      const int theirs = labels[Nearest(s[2 * j], Size) + Size * Nearest(s[2 * j + 1], Size)];
      sum += distance[mine * textons + theirs];
      ++count;
    }
    errorSum += count ? sum / count : 0.0;
  }
  coherence = static_cast<double>(coherent) / pairs;
  error = errorSum / n;
}

// G' at every vertex of output against the bilinear interpolation, here,
// of the first terms of the model's geometry maps at its sample coordinates.
bool CheckGeometry(vtkPolyData* output, vtkBTFModel* model, int terms)
{
  vtkDataArray* s = output->GetPointData()->GetArray(vtkBTFSurfaceSynthesis::SAMPLE_COORDINATES());
  vtkDataArray* geometry =
    output->GetPointData()->GetArray(vtkBTFSurfaceSynthesis::GEOMETRY_MAPS());
  if (!s || !geometry || geometry->GetNumberOfComponents() != 3 * terms)
  {
    std::cerr << "no GeometryMaps of " << 3 * terms << " components\n";
    return false;
  }
  double worst = 0.0, largest = 0.0;
  for (vtkIdType i = 0; i < output->GetNumberOfPoints(); ++i)
  {
    const double x = s->GetComponent(i, 0);
    const double y = s->GetComponent(i, 1);
    const int x0 = static_cast<int>(std::floor(x));
    const int y0 = static_cast<int>(std::floor(y));
    const double wx = x - x0, wy = y - y0;
    for (int c = 0; c < 3; ++c)
    {
      vtkFloatArray* g = model->GetGeometryMaps(c);
      for (int t = 0; t < terms; ++t)
      {
        auto at = [&](int tx, int ty)
        { return g->GetComponent((tx % Size) + Size * (ty % Size), t); };
        const double expected = (1 - wx) * (1 - wy) * at(x0, y0) + wx * (1 - wy) * at(x0 + 1, y0) +
          (1 - wx) * wy * at(x0, y0 + 1) + wx * wy * at(x0 + 1, y0 + 1);
        worst = std::max(worst, std::abs(expected - geometry->GetComponent(i, c * terms + t)));
        largest = std::max(largest, std::abs(expected));
      }
    }
  }
  std::cout << terms << " terms: G' against bilinear G, largest difference " << worst
            << " (values up to " << largest << ")\n";
  if (!(worst <= 1e-6 * largest))
  {
    std::cerr << "G' is not G at the sample coordinates\n";
    return false;
  }
  return true;
}

bool TestSynthesis(Fixture& fixture)
{
  bool ok = true;
  auto synthesis = fixture.Synthesis();
  synthesis->Update();
  vtkPolyData* output = synthesis->GetOutput();
  auto* s = vtkDoubleArray::SafeDownCast(
    output->GetPointData()->GetArray(vtkBTFSurfaceSynthesis::SAMPLE_COORDINATES()));
  auto* labels = vtkIntArray::SafeDownCast(
    output->GetPointData()->GetArray(vtkBTFSurfaceSynthesis::TEXTON_LABELS()));
  auto* geometry = vtkFloatArray::SafeDownCast(
    output->GetPointData()->GetArray(vtkBTFSurfaceSynthesis::GEOMETRY_MAPS()));
  const vtkIdType n = fixture.Mesh->GetNumberOfPoints();
  if (!s || !labels || !geometry || s->GetNumberOfTuples() != n ||
    s->GetNumberOfComponents() != 2 || geometry->GetNumberOfComponents() != 3 * Terms ||
    output->GetNumberOfCells() != fixture.Mesh->GetNumberOfCells())
  {
    std::cerr << "missing or misshapen output arrays\n";
    return false;
  }
  vtkImageData* textons = fixture.Analysis->GetOutput();
  const int* sampleLabels = vtkIntArray::SafeDownCast(
    textons->GetPointData()->GetArray(vtkBTFTextonAnalysis::TEXTON_LABELS()))
                              ->GetPointer(0);
  vtkDataArray* m = textons->GetFieldData()->GetArray(vtkBTFTextonAnalysis::TEXTON_DOT_PRODUCTS());
  const int nt = static_cast<int>(m->GetNumberOfTuples());
  std::vector<double> distance(nt * nt);
  for (int a = 0; a < nt; ++a)
  {
    for (int b = 0; b < nt; ++b)
    {
      distance[a * nt + b] =
        m->GetComponent(a, a) + m->GetComponent(b, b) - 2.0 * m->GetComponent(a, b);
    }
  }

  // Labels and G' at every vertex.
  std::vector<double> coordinates(2 * n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    const double x = s->GetComponent(i, 0);
    const double y = s->GetComponent(i, 1);
    coordinates[2 * i] = x;
    coordinates[2 * i + 1] = y;
    if (!(x >= 0 && x < Size && y >= 0 && y < Size) ||
      labels->GetValue(i) != sampleLabels[Nearest(x, Size) + Size * Nearest(y, Size)])
    {
      std::cerr << "vertex " << i << ": coordinate (" << x << ", " << y << ") or its label wrong\n";
      return false;
    }
  }
  ok = CheckGeometry(output, fixture.Factorize->GetOutput(), Terms) && ok;

  // Coherence and error, against a random assignment.
  double coherence, error, randomCoherence, randomError;
  Measure(fixture.Mesh, coordinates, sampleLabels, distance, nt, coherence, error);
  std::mt19937_64 rng(7);
  std::vector<double> random(2 * n);
  for (double& r : random)
  {
    r = std::uniform_real_distribution<double>(0.0, Size)(rng);
  }
  Measure(fixture.Mesh, random, sampleLabels, distance, nt, randomCoherence, randomError);
  const double fieldCoherence = Field(output, vtkBTFSurfaceSynthesis::COHERENCE());
  const double fieldError = Field(output, vtkBTFSurfaceSynthesis::NEIGHBOURHOOD_ERROR_MEAN());
  const double p95 = Field(output, vtkBTFSurfaceSynthesis::NEIGHBOURHOOD_ERROR_P95());
  std::cout << "coherence " << coherence << " (filter " << fieldCoherence << ", random "
            << randomCoherence << "); neighbourhood error " << error << " (filter " << fieldError
            << ", p95 " << p95 << ", random " << randomError << ")\n";
  if (!(coherence > 0.5) || !(coherence > 20 * randomCoherence))
  {
    std::cerr << "the synthesis is not coherent\n";
    ok = false;
  }
  if (!(error < randomError / 3))
  {
    std::cerr << "the neighbourhood error is not clearly below a random assignment's\n";
    ok = false;
  }
  if (std::abs(fieldCoherence - coherence) > 1e-9 ||
    std::abs(fieldError - error) > 1e-9 * randomError || !(p95 >= fieldError))
  {
    std::cerr << "the filter's metrics differ from the ones computed here\n";
    ok = false;
  }

  // The hierarchy: coarse to fine, shrinking by roughly 4 per level.
  auto* sizes = vtkIdTypeArray::SafeDownCast(
    output->GetFieldData()->GetArray(vtkBTFSurfaceSynthesis::LEVEL_SIZES()));
  if (!sizes || sizes->GetNumberOfComponents() != 3 || sizes->GetValue(2) != n ||
    !(sizes->GetValue(1) < n / 2 && sizes->GetValue(0) < sizes->GetValue(1) / 2 &&
      sizes->GetValue(0) > 20) ||
    Field(output, vtkBTFSurfaceSynthesis::LEVELS()) != 3 ||
    Field(output, vtkBTFSurfaceSynthesis::PASSES()) != 2)
  {
    std::cerr << "unexpected hierarchy\n";
    ok = false;
  }
  else
  {
    std::cout << "levels " << sizes->GetValue(0) << " " << sizes->GetValue(1) << " "
              << sizes->GetValue(2) << " vertices, "
              << Field(output, vtkBTFSurfaceSynthesis::SECONDS()) << " s\n";
  }
  return ok;
}

bool SameBytes(vtkPolyData* a, vtkPolyData* b)
{
  for (const char* name : { vtkBTFSurfaceSynthesis::SAMPLE_COORDINATES(),
         vtkBTFSurfaceSynthesis::TEXTON_LABELS(), vtkBTFSurfaceSynthesis::GEOMETRY_MAPS() })
  {
    vtkDataArray* x = a->GetPointData()->GetArray(name);
    vtkDataArray* y = b->GetPointData()->GetArray(name);
    if (!x || !y || x->GetNumberOfValues() != y->GetNumberOfValues() ||
      std::memcmp(x->GetVoidPointer(0), y->GetVoidPointer(0),
        x->GetNumberOfValues() * x->GetDataTypeSize()) != 0)
    {
      return false;
    }
  }
  return true;
}

bool TestDeterminism(Fixture& fixture)
{
  vtkSmartPointer<vtkPolyData> runs[3];
  for (int r = 0; r < 3; ++r)
  {
    auto synthesis = fixture.Synthesis();
    if (r == 2)
    {
      vtkSMPTools::LocalScope(vtkSMPTools::Config{ 1 }, [&]() { synthesis->Update(); });
    }
    else
    {
      synthesis->Update();
    }
    runs[r] = synthesis->GetOutput();
  }
  if (!SameBytes(runs[0], runs[1]) || !SameBytes(runs[0], runs[2]))
  {
    std::cerr << "runs differ (second run, or one thread)\n";
    return false;
  }
  auto other = fixture.Synthesis();
  other->SetSeed(2);
  other->Update();
  if (SameBytes(runs[0], other->GetOutput()))
  {
    std::cerr << "the seed changes nothing\n";
    return false;
  }
  return true;
}

bool TestTerms(Fixture& fixture)
{
  // Two terms, asked from a factorization of four: it computes two, and G'
  // holds them.
  vtkNew<vtkBTFFactorize> factorize;
  factorize->SetInputConnection(fixture.Source->GetOutputPort());
  factorize->SetMethod(vtkBTFFactorize::Exact);
  factorize->SetNumberOfTerms(Terms);
  auto synthesis = fixture.Synthesis();
  synthesis->SetModelConnection(factorize->GetOutputPort());
  synthesis->SetNumberOfTerms(2);
  synthesis->Update();
  if (factorize->GetOutput()->GetNumberOfTerms() != 2)
  {
    std::cerr << "the factorization computed " << factorize->GetOutput()->GetNumberOfTerms()
              << " terms for a request of 2\n";
    return false;
  }
  return CheckGeometry(synthesis->GetOutput(), factorize->GetOutput(), 2);
}

bool TestBadInput(Fixture& fixture)
{
  bool ok = true;
  vtkNew<vtkPolyData> bare;
  bare->DeepCopy(fixture.Mesh);
  bare->GetPointData()->RemoveArray("Tangents");
  ok = btftest::FailsWith(fixture.Synthesis(bare), "no point array Tangents") && ok;
  auto synthesis = fixture.Synthesis();
  synthesis->SetNumberOfTerms(Terms + 2);
  ok = btftest::FailsWith(synthesis, "NumberOfTerms 6 but the model has 4 terms") && ok;
  synthesis->SetNumberOfTerms(0);
  synthesis->SetScale(0.0);
  ok = btftest::FailsWith(synthesis, "Scale 0 must be positive and finite") && ok;
  synthesis->SetScale(100.0);
  ok = btftest::FailsWith(synthesis, "sample within one triangle") && ok;
  synthesis->SetScale(1.9);
  ok = btftest::FailsWith(synthesis, "the neighbourhoods would be empty") && ok;
  synthesis->SetScale(0.1);
  ok = btftest::FailsWith(synthesis, "less than a texel per triangle") && ok;
  synthesis->SetScale(1.0);
  synthesis->SetNumberOfLevels(2);
  ok = btftest::FailsWith(synthesis, "NumberOfLevels 2 must be from 3 to 12") && ok;
  synthesis->SetNumberOfLevels(3);
  synthesis->SetNumberOfPasses(1);
  ok = btftest::FailsWith(synthesis, "NumberOfPasses 1 must be from 2 to 64") && ok;
  return ok;
}
}

int TestBTFSurfaceSynthesis(int, char*[])
{
  Fixture fixture;
  bool ok = true;
  ok = TestSynthesis(fixture) && ok;
  ok = TestDeterminism(fixture) && ok;
  ok = TestTerms(fixture) && ok;
  ok = TestBadInput(fixture) && ok;
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
