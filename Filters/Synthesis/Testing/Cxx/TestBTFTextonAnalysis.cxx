// vtkBTFTextonAnalysis on 32 x 32 texel height-field samples: K-means
// recovers planted clusters; on a model, the labels, centres, counts and
// quantization error against appearance vectors computed independently
// (vtkBTFFilterBank on the geometry maps), M symmetric positive
// semi-definite with M_aa + M_bb - 2 M_ab = |t_a - t_b|^2; the terms
// request; agreement of the model and the full sample when the model is
// exact (the appearance spaces are isometric); a two-region pattern split
// by two textons; determinism over runs and thread counts; bad input.
#include "vtkBTFFactorize.h"
#include "vtkBTFFilterBank.h"
#include "vtkBTFHeightFieldSource.h"
#include "vtkBTFModel.h"
#include "vtkBTFTextonAnalysis.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"

#include "BTFSourcesTestUtilities.h"

#include <Eigen/Dense>

#include <cmath>
#include <cstring>
#include <iostream>
#include <random>
#include <vector>

namespace
{
vtkSmartPointer<vtkBTFHeightFieldSource> Source(int pattern, int grid)
{
  auto source = vtkSmartPointer<vtkBTFHeightFieldSource>::New();
  source->SetPattern(pattern);
  source->SetTextureSize(32, 32);
  source->SetAngularResolution(grid, grid, grid, grid);
  source->SetRaysPerTexel(1);
  return source;
}

vtkSmartPointer<vtkBTFFactorize> Factorize(vtkAlgorithm* source, int terms)
{
  auto factorize = vtkSmartPointer<vtkBTFFactorize>::New();
  factorize->SetInputConnection(source->GetOutputPort());
  factorize->SetMethod(vtkBTFFactorize::Exact);
  factorize->SetNumberOfTerms(terms);
  return factorize;
}

vtkSmartPointer<vtkBTFTextonAnalysis> Analysis(vtkAlgorithm* input, int textons, int method)
{
  auto analysis = vtkSmartPointer<vtkBTFTextonAnalysis>::New();
  analysis->SetInputConnection(input->GetOutputPort());
  analysis->SetNumberOfTextons(textons);
  analysis->SetSearchMethod(method);
  return analysis;
}

vtkDataArray* Field(vtkImageData* output, const char* name)
{
  return output->GetFieldData()->GetArray(name);
}

vtkIntArray* Labels(vtkImageData* output)
{
  return vtkIntArray::SafeDownCast(
    output->GetPointData()->GetArray(vtkBTFTextonAnalysis::TEXTON_LABELS()));
}

double Distance2(const float* v, const double* t, int dim)
{
  double sum = 0.0;
  for (int d = 0; d < dim; ++d)
  {
    sum += (v[d] - t[d]) * (v[d] - t[d]);
  }
  return sum;
}

bool TestPlantedClusters()
{
  const int k = 6, dim = 10, per = 100;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> far(-10.0, 10.0), near(-0.1, 0.1);
  std::vector<std::vector<double>> planted(k, std::vector<double>(dim));
  for (auto& c : planted)
  {
    for (double& x : c)
    {
      x = far(rng);
    }
  }
  vtkNew<vtkFloatArray> points;
  points->SetNumberOfComponents(dim);
  points->SetNumberOfTuples(k * per);
  std::vector<int> truth(k * per);
  std::vector<std::vector<double>> means(k, std::vector<double>(dim, 0.0));
  for (int p = 0; p < k * per; ++p)
  {
    truth[p] = (p * 7) % k; // interleaved
    for (int d = 0; d < dim; ++d)
    {
      points->SetComponent(p, d, planted[truth[p]][d] + near(rng));
      means[truth[p]][d] += points->GetComponent(p, d) / per;
    }
  }
  for (int method : { vtkBTFTextonAnalysis::KMeansTree, vtkBTFTextonAnalysis::KDTreeForest,
         vtkBTFTextonAnalysis::Linear })
  {
    vtkNew<vtkBTFTextonAnalysis> analysis;
    analysis->SetNumberOfTextons(k);
    analysis->SetSearchMethod(method);
    vtkNew<vtkIntArray> labels;
    vtkNew<vtkDoubleArray> centers;
    const int iterations = analysis->ClusterPoints(points, labels, centers);
    if (iterations < 0 || !analysis->GetConverged() || centers->GetNumberOfTuples() != k)
    {
      std::cerr << "method " << method << ": clustering failed or did not converge\n";
      return false;
    }
    // The same partition: planted cluster -> label is one to one.
    std::vector<int> labelOf(k, -1), clusterOf(k, -1);
    for (int p = 0; p < k * per; ++p)
    {
      const int l = labels->GetValue(p);
      if (labelOf[truth[p]] < 0 && clusterOf[l] < 0)
      {
        labelOf[truth[p]] = l;
        clusterOf[l] = truth[p];
      }
      if (labelOf[truth[p]] != l)
      {
        std::cerr << "method " << method << ": point " << p << " is in the wrong cluster\n";
        return false;
      }
    }
    for (int c = 0; c < k; ++c)
    {
      for (int d = 0; d < dim; ++d)
      {
        if (std::abs(centers->GetComponent(labelOf[c], d) - means[c][d]) > 1e-5)
        {
          std::cerr << "method " << method << ": centre " << c << " is not its points' mean\n";
          return false;
        }
      }
    }
  }
  return true;
}

// Checks of one analysis of a model against vectors from the filter bank.
bool CheckAgainstFilterBank(vtkBTFModel* model, vtkImageData* output, int terms, bool exactSearch)
{
  const int channels = model->GetNumberOfChannels(), images = channels * terms;
  const int dim = 48 * images;
  const vtkIdType texels = 32 * 32;
  auto stack = btftest::MakeImage(32, 32, images,
    [&](int x, int y, int s)
    { return model->GetGeometryMaps(s / terms)->GetComponent(x + 32 * y, s % terms); });
  vtkNew<vtkBTFFilterBank> bank;
  bank->SetInputData(stack);
  bank->Update();
  auto* vectors = vtkFloatArray::SafeDownCast(bank->GetOutput()->GetPointData()->GetScalars());
  vtkIntArray* labels = Labels(output);
  auto* centers =
    vtkDoubleArray::SafeDownCast(Field(output, vtkBTFTextonAnalysis::TEXTON_CENTERS()));
  auto* dots =
    vtkDoubleArray::SafeDownCast(Field(output, vtkBTFTextonAnalysis::TEXTON_DOT_PRODUCTS()));
  vtkDataArray* counts = Field(output, vtkBTFTextonAnalysis::TEXTON_COUNTS());
  vtkDataArray* qe = Field(output, vtkBTFTextonAnalysis::QUANTIZATION_ERROR());
  vtkDataArray* converged = Field(output, vtkBTFTextonAnalysis::KMEANS_CONVERGED());
  if (!labels || !centers || !dots || !counts || !qe || !converged ||
    labels->GetNumberOfTuples() != texels || output->GetDimensions()[2] != 1 ||
    centers->GetNumberOfComponents() != dim)
  {
    std::cerr << "missing or mis-sized outputs\n";
    return false;
  }
  const int k = static_cast<int>(centers->GetNumberOfTuples());
  const float* v = vectors->GetPointer(0);
  const double* t = centers->GetPointer(0);
  std::vector<double> sums(static_cast<size_t>(k) * dim, 0.0);
  std::vector<vtkIdType> count(k, 0);
  double error = 0.0;
  for (vtkIdType p = 0; p < texels; ++p)
  {
    const int l = labels->GetValue(p);
    if (l < 0 || l >= k)
    {
      std::cerr << "label " << l << " out of range\n";
      return false;
    }
    ++count[l];
    for (int d = 0; d < dim; ++d)
    {
      sums[l * dim + d] += v[p * dim + d];
    }
    const double own = Distance2(v + p * dim, t + l * dim, dim);
    error += own;
    if (exactSearch)
    {
      for (int j = 0; j < k; ++j)
      {
        if (Distance2(v + p * dim, t + j * dim, dim) < own * (1.0 - 1e-5))
        {
          std::cerr << "texel " << p << " is not labelled with its nearest texton\n";
          return false;
        }
      }
    }
  }
  double scale = 0.0;
  for (int j = 0; j < k; ++j)
  {
    scale = std::max(scale, std::sqrt(dots->GetComponent(j, j)));
  }
  for (int j = 0; j < k; ++j)
  {
    if (count[j] != counts->GetTuple1(j))
    {
      std::cerr << "TextonCounts disagrees with the labels\n";
      return false;
    }
    if (converged->GetTuple1(0) == 1)
    {
      for (int d = 0; d < dim; ++d)
      {
        if (std::abs(sums[j * dim + d] / count[j] - t[j * dim + d]) > 1e-5 * scale)
        {
          std::cerr << "texton " << j << " is not the mean of its texels\n";
          return false;
        }
      }
    }
  }
  if (std::abs(error / texels - qe->GetTuple1(0)) > 1e-5 * qe->GetTuple1(0))
  {
    std::cerr << "QuantizationError " << qe->GetTuple1(0) << ", recomputed " << error / texels
              << "\n";
    return false;
  }
  // M: eq. 2, symmetric, positive semi-definite, and the distances.
  Eigen::MatrixXd m(k, k);
  for (int a = 0; a < k; ++a)
  {
    for (int b = 0; b < k; ++b)
    {
      m(a, b) = dots->GetComponent(a, b);
      double dot = 0.0, d2 = 0.0;
      for (int d = 0; d < dim; ++d)
      {
        dot += t[a * dim + d] * t[b * dim + d];
        d2 += (t[a * dim + d] - t[b * dim + d]) * (t[a * dim + d] - t[b * dim + d]);
      }
      const double fromM =
        dots->GetComponent(a, a) + dots->GetComponent(b, b) - 2.0 * dots->GetComponent(a, b);
      if (std::abs(m(a, b) - dot) > 1e-12 * scale * scale ||
        std::abs(fromM - d2) > 1e-9 * scale * scale)
      {
        std::cerr << "M(" << a << ", " << b << ") disagrees with the textons\n";
        return false;
      }
    }
  }
  if (m != m.transpose())
  {
    std::cerr << "M is not symmetric\n";
    return false;
  }
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(m);
  if (eigen.eigenvalues().minCoeff() < -1e-9 * eigen.eigenvalues().maxCoeff())
  {
    std::cerr << "M has a negative eigenvalue " << eigen.eigenvalues().minCoeff() << "\n";
    return false;
  }
  return true;
}

bool TestModel()
{
  auto source = Source(vtkBTFHeightFieldSource::Hole, 4);
  auto factorize = Factorize(source, 6);
  for (int method : { vtkBTFTextonAnalysis::Linear, vtkBTFTextonAnalysis::KMeansTree })
  {
    // Until no label changes, so that the textons are the means of their
    // texels; the default ConvergenceShare stops no later.
    auto analysis = Analysis(factorize, 10, method);
    analysis->SetConvergenceShare(0.0);
    analysis->Update();
    auto loose = Analysis(factorize, 10, method);
    loose->Update();
    const double exactIterations =
      Field(analysis->GetOutput(), vtkBTFTextonAnalysis::KMEANS_ITERATIONS())->GetTuple1(0);
    const double looseIterations =
      Field(loose->GetOutput(), vtkBTFTextonAnalysis::KMEANS_ITERATIONS())->GetTuple1(0);
    std::cout << "method " << method << ": " << exactIterations << " iterations until no change, "
              << looseIterations << " with ConvergenceShare " << loose->GetConvergenceShare()
              << "\n";
    if (!(looseIterations <= exactIterations) || !loose->GetConverged())
    {
      std::cerr << "the default ConvergenceShare iterates longer or does not converge\n";
      return false;
    }
    if (!CheckAgainstFilterBank(
          factorize->GetOutput(), analysis->GetOutput(), 6, method == vtkBTFTextonAnalysis::Linear))
    {
      std::cerr << "search method " << method << "\n";
      return false;
    }
  }
  // The terms request: the factorization computes only 3 of its 6.
  auto analysis = Analysis(factorize, 10, vtkBTFTextonAnalysis::Linear);
  analysis->SetConvergenceShare(0.0);
  analysis->SetNumberOfTerms(3);
  analysis->Update();
  if (factorize->GetOutput()->GetNumberOfTerms() != 3 ||
    Field(analysis->GetOutput(), vtkBTFTextonAnalysis::TEXTON_CENTERS())->GetNumberOfComponents() !=
      3 * 3 * 48 ||
    !CheckAgainstFilterBank(factorize->GetOutput(), analysis->GetOutput(), 3, true))
  {
    std::cerr << "NumberOfTerms 3 was not honoured\n";
    return false;
  }
  return true;
}

bool TestModelAgainstSample()
{
  // With as many terms as images, the model is the sample and the geometry
  // maps' appearance space is isometric to the one of all images: the two
  // analyses are the same up to rounding.
  auto source = Source(vtkBTFHeightFieldSource::Weave, 2);
  auto factorize = Factorize(source, 16);
  auto onModel = Analysis(factorize, 8, vtkBTFTextonAnalysis::Linear);
  auto onSample = Analysis(source, 8, vtkBTFTextonAnalysis::Linear);
  onSample->SetNumberOfSelectedImages(16);
  onModel->Update();
  onSample->Update();
  vtkIntArray* a = Labels(onModel->GetOutput());
  vtkIntArray* b = Labels(onSample->GetOutput());
  vtkIdType same = 0;
  for (vtkIdType p = 0; p < a->GetNumberOfTuples(); ++p)
  {
    same += a->GetValue(p) == b->GetValue(p);
  }
  const double qa =
    Field(onModel->GetOutput(), vtkBTFTextonAnalysis::QUANTIZATION_ERROR())->GetTuple1(0);
  const double qb =
    Field(onSample->GetOutput(), vtkBTFTextonAnalysis::QUANTIZATION_ERROR())->GetTuple1(0);
  auto* ma = vtkDoubleArray::SafeDownCast(
    Field(onModel->GetOutput(), vtkBTFTextonAnalysis::TEXTON_DOT_PRODUCTS()));
  auto* mb = vtkDoubleArray::SafeDownCast(
    Field(onSample->GetOutput(), vtkBTFTextonAnalysis::TEXTON_DOT_PRODUCTS()));
  double worst = 0.0, largest = 0.0;
  for (vtkIdType i = 0; i < ma->GetNumberOfValues(); ++i)
  {
    worst = std::max(worst, std::abs(ma->GetValue(i) - mb->GetValue(i)));
    largest = std::max(largest, std::abs(ma->GetValue(i)));
  }
  if (same != a->GetNumberOfTuples() || std::abs(qa - qb) > 1e-4 * qa || worst > 1e-4 * largest)
  {
    std::cerr << "model and sample disagree: " << same << " labels of " << a->GetNumberOfTuples()
              << " equal, quantization errors " << qa << " and " << qb << ", M differs by " << worst
              << " of " << largest << "\n";
    return false;
  }
  return true;
}

bool TestTwoRegions()
{
  // Left half: a flat dark floor; right half: bright bumps.
  const double pi = 3.14159265358979323846;
  auto height = btftest::MakeImage(32, 32, 1,
    [pi](int x, int y, int) {
      return x < 16 ? 0.0 : 1.5 + 1.5 * std::sin(2.0 * pi * x / 4.0) * std::sin(2.0 * pi * y / 4.0);
    });
  auto albedo = btftest::MakeImage(32, 32, 3, [](int x, int, int) { return x < 16 ? 0.2 : 0.8; });
  auto source = Source(vtkBTFHeightFieldSource::User, 2);
  source->SetHeightImage(height);
  source->SetAlbedoImage(albedo);
  auto factorize = Factorize(source, 6);
  auto analysis = Analysis(factorize, 2, vtkBTFTextonAnalysis::KMeansTree);
  analysis->Update();
  vtkIntArray* labels = Labels(analysis->GetOutput());
  // Away from the two borders (x = 0 and x = 16; the filters see 24 texels
  // around), every texel of a side has its side's label.
  int left[2] = { 0, 0 }, right[2] = { 0, 0 };
  for (int y = 0; y < 32; ++y)
  {
    for (int x = 4; x < 12; ++x)
    {
      ++left[labels->GetValue(x + 32 * y)];
      ++right[labels->GetValue(x + 16 + 32 * y)];
    }
  }
  if (!((left[0] == 256 && right[1] == 256) || (left[1] == 256 && right[0] == 256)))
  {
    std::cerr << "two regions not separated: left " << left[0] << "/" << left[1] << ", right "
              << right[0] << "/" << right[1] << "\n";
    return false;
  }
  return true;
}

bool SameBytes(vtkImageData* a, vtkImageData* b)
{
  vtkIntArray* la = Labels(a);
  vtkIntArray* lb = Labels(b);
  auto* ca = vtkDoubleArray::SafeDownCast(Field(a, vtkBTFTextonAnalysis::TEXTON_CENTERS()));
  auto* cb = vtkDoubleArray::SafeDownCast(Field(b, vtkBTFTextonAnalysis::TEXTON_CENTERS()));
  auto* ma = vtkDoubleArray::SafeDownCast(Field(a, vtkBTFTextonAnalysis::TEXTON_DOT_PRODUCTS()));
  auto* mb = vtkDoubleArray::SafeDownCast(Field(b, vtkBTFTextonAnalysis::TEXTON_DOT_PRODUCTS()));
  return std::memcmp(la->GetPointer(0), lb->GetPointer(0), sizeof(int) * la->GetNumberOfValues()) ==
    0 &&
    std::memcmp(ca->GetPointer(0), cb->GetPointer(0), sizeof(double) * ca->GetNumberOfValues()) ==
    0 &&
    std::memcmp(ma->GetPointer(0), mb->GetPointer(0), sizeof(double) * ma->GetNumberOfValues()) ==
    0 &&
    Field(a, vtkBTFTextonAnalysis::QUANTIZATION_ERROR())->GetTuple1(0) ==
    Field(b, vtkBTFTextonAnalysis::QUANTIZATION_ERROR())->GetTuple1(0);
}

bool TestDeterminism()
{
  auto source = Source(vtkBTFHeightFieldSource::Bean, 4);
  auto factorize = Factorize(source, 6);
  factorize->Update();
  for (int method : { vtkBTFTextonAnalysis::KMeansTree, vtkBTFTextonAnalysis::Linear })
  {
    vtkSmartPointer<vtkImageData> runs[3];
    for (int r = 0; r < 3; ++r)
    {
      auto analysis = Analysis(factorize, 12, method);
      if (r == 2)
      {
        vtkSMPTools::LocalScope(vtkSMPTools::Config{ 1 }, [&]() { analysis->Update(); });
      }
      else
      {
        analysis->Update();
      }
      runs[r] = analysis->GetOutput();
    }
    if (!SameBytes(runs[0], runs[1]) || !SameBytes(runs[0], runs[2]))
    {
      std::cerr << "method " << method << ": runs differ (second run, or one thread)\n";
      return false;
    }
    // Another seed, another clustering.
    auto other = Analysis(factorize, 12, method);
    other->SetSeed(2);
    other->Update();
    if (SameBytes(runs[0], other->GetOutput()))
    {
      std::cerr << "method " << method << ": the seed changes nothing\n";
      return false;
    }
  }
  return true;
}

bool TestBadInput()
{
  bool ok = true;
  vtkNew<vtkBTFTextonAnalysis> bare;
  ok = btftest::FailsWith(bare, "has 0 connections") && ok;

  auto source = Source(vtkBTFHeightFieldSource::Tube, 2);
  auto factorize = Factorize(source, 4);
  auto analysis = Analysis(factorize, 0, vtkBTFTextonAnalysis::KMeansTree);
  ok = btftest::FailsWith(analysis, "NumberOfTextons must be at least 1") && ok;
  analysis->SetNumberOfTextons(1025);
  ok = btftest::FailsWith(analysis, "exceeds the number of texels (1024)") && ok;
  analysis->SetNumberOfTextons(4);
  analysis->SetNumberOfTerms(12);
  ok = btftest::FailsWith(analysis, "the model has 4 terms") && ok;
  analysis->SetNumberOfTerms(0);
  analysis->SetBranching(1);
  ok = btftest::FailsWith(analysis, "Branching 1 (at least 2)") && ok;

  auto onSample = Analysis(source, 4, vtkBTFTextonAnalysis::KMeansTree);
  onSample->SetNumberOfSelectedImages(17);
  ok = btftest::FailsWith(onSample, "between 1 and the sample's 16 images") && ok;

  vtkNew<vtkBTFTextonAnalysis> wrongType;
  vtkNew<vtkPolyData> polyData;
  wrongType->SetInputData(polyData);
  ok = btftest::FailsWith(wrongType, "not vtkPolyData") && ok;

  vtkNew<vtkBTFModel> empty;
  wrongType->SetInputData(empty);
  ok = btftest::FailsWith(wrongType, "the input model is empty") && ok;
  return ok;
}
}

int TestBTFTextonAnalysis(int, char*[])
{
  bool ok = true;
  ok = TestPlantedClusters() && ok;
  ok = TestModel() && ok;
  ok = TestModelAgainstSample() && ok;
  ok = TestTwoRegions() && ok;
  ok = TestDeterminism() && ok;
  ok = TestBadInput() && ok;
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
