// vtkBTFSurfaceSynthesis on a flat 51 x 51 vertex plane (spacing 1, a
// constant tangent field) with the textons of a 32 x 32, 4^4 height-field
// model: coherence (neighbour pairs whose sample offset is their spatial
// offset) and the neighbourhood error, both computed here independently,
// against the filter's field values and a random assignment; the labels
// and G' = G(s) (bilinear, periodic) at every vertex; the hierarchy; the
// terms request; determinism over runs and thread counts; bad input.
// Quality figures: the per-vertex error, the sample's own error (a plain
// scan here), the random assignment's error against its expectation from
// the sample's histogram, the texton histograms' chi-squared; the
// exhaustive candidate mode; the search comparison (exact with enough
// checks, results unchanged); the default levels from the sample's size;
// the search threshold and embedding size.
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

#include <algorithm>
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
    this->Mesh = Plane(51);
  }

  // A plane of n x n vertices, 1 apart, in triangles; T = x, so that
  // B = N x T = y and the flattened offsets are (dx, dy).
  static vtkSmartPointer<vtkPolyData> Plane(int n)
  {
    vtkNew<vtkPlaneSource> plane;
    plane->SetOrigin(0, 0, 0);
    plane->SetPoint1(n - 1, 0, 0);
    plane->SetPoint2(0, n - 1, 0);
    plane->SetResolution(n - 1, n - 1);
    vtkNew<vtkTriangleFilter> triangles;
    triangles->SetInputConnection(plane->GetOutputPort());
    triangles->Update();
    vtkSmartPointer<vtkPolyData> mesh = triangles->GetOutput();
    vtkNew<vtkFloatArray> tangents;
    tangents->SetName("Tangents");
    tangents->SetNumberOfComponents(3);
    tangents->SetNumberOfTuples(mesh->GetNumberOfPoints());
    for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
    {
      tangents->SetTuple3(i, 1, 0, 0);
    }
    mesh->GetPointData()->AddArray(tangents);
    return mesh;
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
// vertex) on the plane, from all vertex pairs within radius 2; the error of
// every vertex in errors.
void Measure(vtkPolyData* mesh, const std::vector<double>& s, const int* labels,
  const std::vector<double>& distance, int textons, double& coherence, double& error,
  std::vector<double>& errors)
{
  errors.assign(mesh->GetNumberOfPoints(), 0.0);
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
    errors[i] = count ? sum / count : 0.0;
    errorSum += errors[i];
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

double Percentile95(std::vector<double> values)
{
  std::sort(values.begin(), values.end());
  return values[static_cast<size_t>(std::ceil(0.95 * values.size())) - 1];
}

// The quality figures of output against the ones computed here: the
// per-vertex error; the sample's own error by a plain scan of all texels
// farther than the radius 2; the random assignment's mean error against
// its expectation sum_ab g_a g_b dist(a, b) (g the sample's histogram);
// the chi-squared of the output's and the random's texton histograms.
bool CheckQuality(vtkPolyData* output, const std::vector<double>& errors, const int* sampleLabels,
  const std::vector<double>& distance, int nt)
{
  bool ok = true;
  vtkDataArray* array =
    output->GetPointData()->GetArray(vtkBTFSurfaceSynthesis::NEIGHBOURHOOD_ERROR());
  double worst = 0.0;
  for (vtkIdType i = 0; array && i < output->GetNumberOfPoints(); ++i)
  {
    worst = std::max(worst, std::abs(array->GetTuple1(i) - errors[i]));
  }
  if (!array || !(worst < 1e-9) ||
    std::abs(Percentile95(errors) -
      Field(output, vtkBTFSurfaceSynthesis::NEIGHBOURHOOD_ERROR_P95())) > 1e-9)
  {
    std::cerr << "the per-vertex NeighbourhoodError or its 95th percentile is wrong\n";
    ok = false;
  }

  std::vector<std::pair<int, int>> grid;
  for (int gy = -2; gy <= 2; ++gy)
  {
    for (int gx = -2; gx <= 2; ++gx)
    {
      if ((gx || gy) && gx * gx + gy * gy <= 4)
      {
        grid.emplace_back(gx, gy);
      }
    }
  }
  auto label = [&](int x, int y)
  { return sampleLabels[Nearest(x, Size) + Size * Nearest(y, Size)]; };
  std::vector<double> own(Size * Size);
  for (int q = 0; q < Size * Size; ++q)
  {
    double best = 1e300;
    for (int p = 0; p < Size * Size; ++p)
    {
      int dx = std::abs(p % Size - q % Size), dy = std::abs(p / Size - q / Size);
      dx = std::min(dx, Size - dx);
      dy = std::min(dy, Size - dy);
      if (dx * dx + dy * dy <= 4)
      {
        continue;
      }
      double sum = 0.0;
      for (const auto& g : grid)
      {
        sum += distance[label(q % Size + g.first, q / Size + g.second) * nt +
          label(p % Size + g.first, p / Size + g.second)];
      }
      best = std::min(best, sum / grid.size());
    }
    own[q] = best;
  }
  double ownMean = 0.0;
  for (double e : own)
  {
    ownMean += e / own.size();
  }
  const double fieldOwn = Field(output, vtkBTFSurfaceSynthesis::SAMPLE_ERROR_MEAN());
  const double fieldOwnP95 = Field(output, vtkBTFSurfaceSynthesis::SAMPLE_ERROR_P95());
  std::vector<double> histogram(nt, 0.0), synthesized(nt, 0.0);
  for (int q = 0; q < Size * Size; ++q)
  {
    histogram[sampleLabels[q]] += 1.0 / (Size * Size);
  }
  auto* labels = vtkIntArray::SafeDownCast(
    output->GetPointData()->GetArray(vtkBTFSurfaceSynthesis::TEXTON_LABELS()));
  const vtkIdType n = output->GetNumberOfPoints();
  for (vtkIdType i = 0; i < n; ++i)
  {
    synthesized[labels->GetValue(i)] += 1.0 / n;
  }
  double expected = 0.0, chi2 = 0.0;
  for (int a = 0; a < nt; ++a)
  {
    for (int b = 0; b < nt; ++b)
    {
      expected += histogram[a] * histogram[b] * distance[a * nt + b];
    }
    if (histogram[a] + synthesized[a] > 0)
    {
      chi2 += 0.5 * (histogram[a] - synthesized[a]) * (histogram[a] - synthesized[a]) /
        (histogram[a] + synthesized[a]);
    }
  }
  const double randomMean = Field(output, vtkBTFSurfaceSynthesis::RANDOM_ERROR_MEAN());
  const double randomChi2 = Field(output, vtkBTFSurfaceSynthesis::RANDOM_HISTOGRAM_CHI_SQUARED());
  std::cout << "sample's own error " << ownMean << " (filter " << fieldOwn << ", p95 "
            << fieldOwnP95 << "); random error " << randomMean << " (expected " << expected
            << ", p95 " << Field(output, vtkBTFSurfaceSynthesis::RANDOM_ERROR_P95())
            << "); histogram chi-squared " << chi2 << " (filter "
            << Field(output, vtkBTFSurfaceSynthesis::HISTOGRAM_CHI_SQUARED()) << ", random "
            << randomChi2 << ")\n";
  if (std::abs(fieldOwn - ownMean) > 1e-9 || std::abs(fieldOwnP95 - Percentile95(own)) > 1e-9)
  {
    std::cerr << "the sample's own error differs from a plain scan\n";
    ok = false;
  }
  if (!(std::abs(randomMean - expected) < 0.05 * expected) ||
    !(Field(output, vtkBTFSurfaceSynthesis::RANDOM_ERROR_P95()) >= randomMean))
  {
    std::cerr << "the random assignment's error is not its expectation\n";
    ok = false;
  }
  if (std::abs(Field(output, vtkBTFSurfaceSynthesis::HISTOGRAM_CHI_SQUARED()) - chi2) > 1e-12 ||
    !(randomChi2 >= 0.0 && randomChi2 < 0.01))
  {
    std::cerr << "the histogram chi-squared is wrong, or the random one not near 0\n";
    ok = false;
  }
  return ok;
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
  std::vector<double> errors, randomErrors;
  Measure(fixture.Mesh, coordinates, sampleLabels, distance, nt, coherence, error, errors);
  std::mt19937_64 rng(7);
  std::vector<double> random(2 * n);
  for (double& r : random)
  {
    r = std::uniform_real_distribution<double>(0.0, Size)(rng);
  }
  Measure(
    fixture.Mesh, random, sampleLabels, distance, nt, randomCoherence, randomError, randomErrors);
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
  ok = CheckQuality(output, errors, sampleLabels, distance, nt) && ok;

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

// On a 26 x 26 vertex plane: exhaustive candidates, no searches, an error
// far below a random assignment's, and integer sample coordinates (every
// texel a candidate; k-coherence keeps the fractional parts of the random
// start); the search comparison: the same output, the shares consistent,
// every answer exact when FLANN checks every leaf.
bool TestModes(Fixture& fixture)
{
  bool ok = true;
  vtkSmartPointer<vtkPolyData> small = Fixture::Plane(26);
  auto integers = [](vtkPolyData* output)
  {
    vtkDataArray* s =
      output->GetPointData()->GetArray(vtkBTFSurfaceSynthesis::SAMPLE_COORDINATES());
    vtkIdType count = 0;
    for (vtkIdType i = 0; i < s->GetNumberOfTuples(); ++i)
    {
      count += (s->GetComponent(i, 0) == std::floor(s->GetComponent(i, 0)) &&
                 s->GetComponent(i, 1) == std::floor(s->GetComponent(i, 1)))
        ? 1
        : 0;
    }
    return static_cast<double>(count) / s->GetNumberOfTuples();
  };
  auto fast = fixture.Synthesis(small);
  fast->Update();
  auto exhaustive = fixture.Synthesis(small);
  exhaustive->SetCandidateModeToExhaustive();
  exhaustive->Update();
  vtkPolyData* full = exhaustive->GetOutput();
  const double fastError =
    Field(fast->GetOutput(), vtkBTFSurfaceSynthesis::NEIGHBOURHOOD_ERROR_MEAN());
  const double fullError = Field(full, vtkBTFSurfaceSynthesis::NEIGHBOURHOOD_ERROR_MEAN());
  const double randomError = Field(full, vtkBTFSurfaceSynthesis::RANDOM_ERROR_MEAN());
  std::cout << "exhaustive: error " << fullError << " (k-coherence " << fastError << ", random "
            << randomError << "), integer coordinates " << integers(full) << " (k-coherence "
            << integers(fast->GetOutput()) << "), "
            << Field(full, vtkBTFSurfaceSynthesis::SECONDS()) << " s (k-coherence "
            << Field(fast->GetOutput(), vtkBTFSurfaceSynthesis::SECONDS()) << " s)\n";
  if (Field(full, vtkBTFSurfaceSynthesis::SEARCHES()) != 0 ||
    !(Field(fast->GetOutput(), vtkBTFSurfaceSynthesis::SEARCHES()) > 0) ||
    !(fullError < randomError / 3) || !(integers(full) > 0.9) ||
    !(integers(fast->GetOutput()) < 0.5))
  {
    std::cerr << "the exhaustive mode searched, is not far below random or kept fractions\n";
    ok = false;
  }

  auto compared = fixture.Synthesis(small);
  compared->CompareSearchOn();
  compared->Update();
  vtkPolyData* out = compared->GetOutput();
  const double identical = Field(out, vtkBTFSurfaceSynthesis::SEARCH_IDENTICAL_SHARE());
  const double equal = Field(out, vtkBTFSurfaceSynthesis::SEARCH_EQUAL_DISTANCE_SHARE());
  std::cout << "search: " << Field(out, vtkBTFSurfaceSynthesis::SEARCHES()) << " searches, "
            << Field(out, vtkBTFSurfaceSynthesis::SEARCH_SECONDS()) << " s (linear "
            << Field(out, vtkBTFSurfaceSynthesis::LINEAR_SEARCH_SECONDS())
            << " s), identical share " << identical << ", equal distances " << equal << "\n";
  if (!SameBytes(out, fast->GetOutput()) || !(identical >= 0.0 && identical <= equal) ||
    !(equal <= 1.0) ||
    Field(out, vtkBTFSurfaceSynthesis::SEARCHES()) !=
      Field(fast->GetOutput(), vtkBTFSurfaceSynthesis::SEARCHES()))
  {
    std::cerr << "the search comparison changed the output or its shares are inconsistent\n";
    ok = false;
  }
  auto exact = fixture.Synthesis(small);
  exact->CompareSearchOn();
  exact->SetChecks(Size * Size);
  exact->Update();
  if (Field(exact->GetOutput(), vtkBTFSurfaceSynthesis::SEARCH_EQUAL_DISTANCE_SHARE()) != 1.0)
  {
    std::cerr << "FLANN checking every leaf does not find the linear scan's distances\n";
    ok = false;
  }
  return ok;
}

// NumberOfLevels 0 (the default) takes the sample's levels: 3 for the 32 x
// 32 fixture, 4 for a 64 x 64 sample (the old default, 3, was too few for
// samples of 64 texels and more), from LevelsForSample.
bool TestLevels(Fixture& fixture)
{
  bool ok = true;
  struct Case
  {
    int Width, Height;
    double Radius;
    int Levels;
  };
  const Case expected[] = { { 32, 32, 2, 3 }, { 64, 64, 2, 4 }, { 128, 128, 2, 5 },
    { 128, 64, 2, 5 }, { 128, 128, 4, 4 }, { 1024, 1024, 1, 9 }, { 1 << 20, 8, 1, 12 },
    { 0, 32, 2, 0 }, { 32, 32, 0.5, 0 } };
  for (const auto& e : expected)
  {
    const int got = vtkBTFSurfaceSynthesis::LevelsForSample(e.Width, e.Height, e.Radius);
    if (got != e.Levels)
    {
      std::cerr << "LevelsForSample(" << e.Width << ", " << e.Height << ", " << e.Radius << ") is "
                << got << ", not " << e.Levels << "\n";
      ok = false;
    }
  }
  vtkNew<vtkBTFHeightFieldSource> source;
  source->SetPatternToHole();
  source->SetTextureSize(2 * Size, 2 * Size);
  source->SetAngularResolution(2, 4, 2, 4);
  source->SetRaysPerTexel(1);
  vtkNew<vtkBTFFactorize> factorize;
  factorize->SetInputConnection(source->GetOutputPort());
  factorize->SetMethod(vtkBTFFactorize::Exact);
  factorize->SetNumberOfTerms(2);
  vtkNew<vtkBTFTextonAnalysis> analysis;
  analysis->SetInputConnection(factorize->GetOutputPort());
  analysis->SetNumberOfTextons(8);
  analysis->Update();
  vtkNew<vtkBTFSurfaceSynthesis> synthesis;
  synthesis->SetInputData(Fixture::Plane(26));
  synthesis->SetInputData(1, analysis->GetOutput());
  synthesis->SetInputData(2, factorize->GetOutput());
  synthesis->Update();
  vtkPolyData* output = synthesis->GetOutput();
  auto* sizes = vtkIdTypeArray::SafeDownCast(
    output->GetFieldData()->GetArray(vtkBTFSurfaceSynthesis::LEVEL_SIZES()));
  std::cout << "default levels: " << Field(output, vtkBTFSurfaceSynthesis::LEVELS())
            << " for a 64 x 64 sample\n";
  if (synthesis->GetNumberOfLevels() != 0 || Field(output, vtkBTFSurfaceSynthesis::LEVELS()) != 4 ||
    !sizes || sizes->GetNumberOfComponents() != 4 ||
    sizes->GetValue(3) != output->GetNumberOfPoints())
  {
    std::cerr << "the default levels are not the 64 x 64 sample's 4\n";
    ok = false;
  }
  auto small = fixture.Synthesis();
  small->Update();
  if (Field(small->GetOutput(), vtkBTFSurfaceSynthesis::LEVELS()) != 3)
  {
    std::cerr << "the default levels are not the 32 x 32 sample's 3\n";
    ok = false;
  }
  return ok;
}

// The search's threshold and embedding: SearchThreshold 0 searches at least
// as often as the default and at most once per vertex and pass; with
// EmbeddingEnergy 1 every principal component is kept (at most the textons
// less one, the embedding being centred), the default keeps fewer.
bool TestSearchSettings(Fixture& fixture)
{
  vtkSmartPointer<vtkPolyData> small = Fixture::Plane(26);
  auto run = [&](double threshold, double energy)
  {
    auto synthesis = fixture.Synthesis(small);
    synthesis->SetSearchThreshold(threshold);
    synthesis->SetEmbeddingEnergy(energy);
    synthesis->Update();
    vtkSmartPointer<vtkPolyData> output = synthesis->GetOutput();
    return output;
  };
  vtkSmartPointer<vtkPolyData> standard = run(0.1, 0.9);
  vtkSmartPointer<vtkPolyData> everywhere = run(0.0, 0.9);
  vtkSmartPointer<vtkPolyData> full = run(0.1, 1.0);
  const double searches = Field(standard, vtkBTFSurfaceSynthesis::SEARCHES());
  const double all = Field(everywhere, vtkBTFSurfaceSynthesis::SEARCHES());
  auto* sizes = vtkIdTypeArray::SafeDownCast(
    standard->GetFieldData()->GetArray(vtkBTFSurfaceSynthesis::LEVEL_SIZES()));
  vtkIdType visits = 0;
  for (int l = 0; sizes && l < sizes->GetNumberOfComponents(); ++l)
  {
    visits += 2 * sizes->GetValue(l);
  }
  const double kept = Field(standard, vtkBTFSurfaceSynthesis::EMBEDDING_SIZE());
  const double allKept = Field(full, vtkBTFSurfaceSynthesis::EMBEDDING_SIZE());
  std::cout << "searches " << searches << " (threshold 0: " << all << ", of " << visits
            << " visits), errors "
            << Field(standard, vtkBTFSurfaceSynthesis::NEIGHBOURHOOD_ERROR_MEAN()) << " and "
            << Field(everywhere, vtkBTFSurfaceSynthesis::NEIGHBOURHOOD_ERROR_MEAN())
            << "; embedding " << kept << " of " << allKept << " components\n";
  bool ok = true;
  if (!(searches > 0 && searches < all && all <= visits))
  {
    std::cerr << "SearchThreshold does not make fewer searches\n";
    ok = false;
  }
  if (!(kept >= 1 && kept < allKept && allKept <= 12 - 1))
  {
    std::cerr << "EmbeddingEnergy does not keep fewer components\n";
    ok = false;
  }
  return ok;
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
  synthesis->SetNumberOfPasses(2);
  for (double bad : { -1.0, 2.0, std::nan("") })
  {
    synthesis->SetSearchThreshold(bad);
    ok = btftest::FailsWith(synthesis, "must be from 0 to 1") && ok;
  }
  synthesis->SetSearchThreshold(0.1);
  for (double bad : { 0.0, 1.5, std::nan("") })
  {
    synthesis->SetEmbeddingEnergy(bad);
    ok = btftest::FailsWith(synthesis, "must be in (0, 1]") && ok;
  }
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
  ok = TestModes(fixture) && ok;
  ok = TestLevels(fixture) && ok;
  ok = TestSearchSettings(fixture) && ok;
  ok = TestBadInput(fixture) && ok;
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
