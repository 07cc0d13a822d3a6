#include "vtkBTFSurfaceSynthesis.h"

#include "vtkBTFFlannL2.h"
#include "vtkBTFMetrics.h"
#include "vtkBTFModel.h"
#include "vtkBTFModelAlgorithm.h"
#include "vtkBTFTextonAnalysis.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMath.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPThreadLocalObject.h"
#include "vtkSMPTools.h"
#include "vtkStaticPointLocator.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <Eigen/Dense>
#include <flann/flann.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <ctime>
#include <future>
#include <limits>
#include <memory>
#include <numeric>
#include <random>
#include <sstream>
#include <vector>

vtkStandardNewMacro(vtkBTFSurfaceSynthesis);

namespace
{
using FlannIndex = flann::Index<vtkbtf::synthesis::VectorizedL2>;

// A uniform double in [0, 1) from 53 bits of the generator.
double Uniform(std::mt19937_64& rng)
{
  return static_cast<double>(rng() >> 11) * (1.0 / 9007199254740992.0);
}

// 0..n-1 in a seeded order (Fisher-Yates on the generator's raw bits).
std::vector<vtkIdType> Permutation(vtkIdType n, std::mt19937_64& rng)
{
  std::vector<vtkIdType> order(n);
  std::iota(order.begin(), order.end(), vtkIdType(0));
  for (vtkIdType i = n - 1; i > 0; --i)
  {
    std::swap(order[i], order[static_cast<vtkIdType>(rng() % static_cast<uint64_t>(i + 1))]);
  }
  return order;
}

int WrapIndex(long long i, int n)
{
  const long long r = i % n;
  return static_cast<int>(r < 0 ? r + n : r);
}

double WrapCoordinate(double x, int n)
{
  double r = std::fmod(x, static_cast<double>(n));
  if (r < 0.0)
  {
    r += n;
  }
  return r >= n ? 0.0 : r;
}

// The periodic sample: texton labels, distances and embedding.
struct Sample
{
  int Width = 0;
  int Height = 0;
  const int* Labels = nullptr;
  int Textons = 0;
  std::vector<double> Distance; // Textons x Textons, M_aa + M_bb - 2 M_ab
  int EmbeddingSize = 0;
  std::vector<float> Embedding; // Textons x EmbeddingSize, rows of U L^(1/2)
  std::vector<float> MeanEmbedding;
  double SearchAbove = 0.0; // the cost above which a vertex is searched for

  int Texel(double x, double y) const
  {
    return WrapIndex(static_cast<long long>(std::floor(x + 0.5)), this->Width) +
      this->Width * WrapIndex(static_cast<long long>(std::floor(y + 0.5)), this->Height);
  }
  int Label(double x, double y) const { return this->Labels[this->Texel(x, y)]; }
  double Dist(int a, int b) const { return this->Distance[a * this->Textons + b]; }
};

// One level of the mesh hierarchy: its vertices (mesh ids), their
// neighbours (level-local, compressed rows) and flattened offsets.
struct Level
{
  std::vector<vtkIdType> Vertices;
  std::vector<vtkIdType> Start;
  std::vector<vtkIdType> Neighbours;
  std::vector<double> Offsets; // 2 per neighbour entry
  double Spread = 1.0;         // 2^k, k levels above the finest
  // The sample's grid neighbourhoods at this level and their index.
  std::vector<std::pair<int, int>> Grid;
  std::vector<float> Vectors;
  std::unique_ptr<FlannIndex> Index;
  std::unique_ptr<FlannIndex> Linear;          // the brute-force scan, with CompareSearch
  std::vector<std::vector<vtkIdType>> Colours; // level-local vertices
  // The k-coherence sets (see SimilarTexels): every texel's representative
  // (the first texel of the same grid labels, so of the same vector), the
  // representatives' searches (KCoherence + 1 texels each, -1 where fewer
  // were found), made when a vertex first needs one (mutable: filled in by
  // the passes), and whether each is ready.
  std::vector<int> Representative;
  mutable std::vector<int> Found;
  mutable std::unique_ptr<std::atomic<unsigned char>[]> FoundState;
  int K = 0;
  flann::SearchParams SimilarParams;

  bool HasSimilar(int q) const
  {
    return this->FoundState &&
      this->FoundState[this->Representative[q]].load(std::memory_order_acquire) == Ready;
  }
  static constexpr unsigned char Ready = 2;
};

// The frame (T, B) of every vertex: T orthogonal to N, B = N x T.
bool Frames(
  vtkDataArray* normals, vtkDataArray* tangents, std::vector<double>& frames, vtkIdType& bad)
{
  const vtkIdType n = normals->GetNumberOfTuples();
  frames.resize(6 * n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    double nv[3], t[3];
    normals->GetTuple(i, nv);
    tangents->GetTuple(i, t);
    if (vtkMath::Normalize(nv) < 1e-12)
    {
      bad = i;
      return false;
    }
    const double d = vtkMath::Dot(t, nv);
    for (int c = 0; c < 3; ++c)
    {
      t[c] -= d * nv[c];
    }
    if (!(vtkMath::Normalize(t) > 1e-8))
    {
      bad = i;
      return false;
    }
    double b[3];
    vtkMath::Cross(nv, t, b);
    std::copy(t, t + 3, &frames[6 * i]);
    std::copy(b, b + 3, &frames[6 * i + 3]);
  }
  return true;
}

void Offset(
  const double* frames, vtkPoints* points, vtkIdType from, vtkIdType to, double scale, double o[2])
{
  double a[3], b[3], d[3];
  points->GetPoint(from, a);
  points->GetPoint(to, b);
  vtkMath::Subtract(b, a, d);
  o[0] = scale * vtkMath::Dot(d, frames + 6 * from);
  o[1] = scale * vtkMath::Dot(d, frames + 6 * from + 3);
}

vtkSmartPointer<vtkStaticPointLocator> Locator(vtkPoints* all, const std::vector<vtkIdType>& ids)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(ids.size()));
  for (size_t i = 0; i < ids.size(); ++i)
  {
    points->SetPoint(static_cast<vtkIdType>(i), all->GetPoint(ids[i]));
  }
  vtkNew<vtkPolyData> cloud;
  cloud->SetPoints(points);
  auto locator = vtkSmartPointer<vtkStaticPointLocator>::New();
  locator->SetDataSet(cloud);
  locator->BuildLocator();
  return locator;
}

// The nearest point to x; of equally near ones the lowest id (the
// locator's own answer among ties may depend on the number of threads that
// sorted its buckets).
vtkIdType Closest(vtkStaticPointLocator* locator, const double x[3], vtkIdList* around)
{
  const vtkIdType first = locator->FindClosestPoint(x);
  vtkDataSet* cloud = locator->GetDataSet();
  const double d2 = vtkMath::Distance2BetweenPoints(x, cloud->GetPoint(first));
  locator->FindPointsWithinRadius(std::sqrt(d2) * (1.0 + 1e-9), x, around);
  vtkIdType best = first;
  double bestD2 = d2;
  for (vtkIdType j = 0; j < around->GetNumberOfIds(); ++j)
  {
    const vtkIdType id = around->GetId(j);
    const double e2 = vtkMath::Distance2BetweenPoints(x, cloud->GetPoint(id));
    if (e2 < bestD2 || (e2 == bestD2 && id < best))
    {
      best = id;
      bestD2 = e2;
    }
  }
  return best;
}

// The neighbours of every vertex of a level within radius (3D). Each
// vertex's query is independent of the others' (the static locator is
// thread safe once built): in parallel, then gathered in vertex order.
void Neighbourhoods(
  Level& level, vtkPoints* points, const std::vector<double>& frames, double radius, double scale)
{
  auto locator = Locator(points, level.Vertices);
  const vtkIdType n = static_cast<vtkIdType>(level.Vertices.size());
  std::vector<std::vector<vtkIdType>> found(n);
  vtkSMPThreadLocalObject<vtkIdList> lists;
  vtkSMPTools::For(0, n,
    [&](vtkIdType first, vtkIdType last)
    {
      vtkIdList* list = lists.Local();
      for (vtkIdType i = first; i < last; ++i)
      {
        double x[3];
        points->GetPoint(level.Vertices[i], x);
        locator->FindPointsWithinRadius(radius, x, list);
        std::vector<vtkIdType>& ids = found[i];
        for (vtkIdType j = 0; j < list->GetNumberOfIds(); ++j)
        {
          if (list->GetId(j) != i)
          {
            ids.push_back(list->GetId(j));
          }
        }
        std::sort(ids.begin(), ids.end());
      }
    });
  level.Start.assign(n + 1, 0);
  for (vtkIdType i = 0; i < n; ++i)
  {
    level.Start[i + 1] = level.Start[i] + static_cast<vtkIdType>(found[i].size());
  }
  level.Neighbours.resize(level.Start[n]);
  level.Offsets.resize(2 * level.Start[n]);
  vtkSMPTools::For(0, n,
    [&](vtkIdType first, vtkIdType last)
    {
      for (vtkIdType i = first; i < last; ++i)
      {
        vtkIdType entry = level.Start[i];
        for (vtkIdType j : found[i])
        {
          level.Neighbours[entry] = j;
          Offset(frames.data(), points, level.Vertices[i], level.Vertices[j], scale,
            &level.Offsets[2 * entry]);
          ++entry;
        }
      }
    });
}

// For every texel, the first texel whose row of labels (size each) is the
// same as its own.
std::vector<int> Representatives(const std::vector<int>& labels, size_t size, int texels)
{
  std::vector<int> order(texels);
  std::iota(order.begin(), order.end(), 0);
  const auto row = [&](int q) { return labels.begin() + q * size; };
  // Rows in order, and the same rows by texel.
  std::sort(order.begin(), order.end(),
    [&](int a, int b)
    {
      const auto m = std::mismatch(row(a), row(a) + size, row(b));
      return m.first == row(a) + size ? a < b : *m.first < *m.second;
    });
  std::vector<int> representative(texels);
  for (int i = 0; i < texels; ++i)
  {
    const bool same = i > 0 && std::equal(row(order[i]), row(order[i]) + size, row(order[i - 1]));
    representative[order[i]] = same ? representative[order[i - 1]] : order[i];
  }
  return representative;
}

// The sample's grid neighbourhood offsets of a level; with search, also
// their vectors, FLANN index (and linear scan) and room for the k-coherence
// sets (see SimilarTexels).
void SampleNeighbourhoods(Level& level, const Sample& sample, double radius, int k, int checks,
  unsigned int seed, bool search, bool linear)
{
  const int r = static_cast<int>(std::floor(radius));
  level.Grid.clear();
  for (int gy = -r; gy <= r; ++gy)
  {
    for (int gx = -r; gx <= r; ++gx)
    {
      if ((gx != 0 || gy != 0) && gx * gx + gy * gy <= radius * radius)
      {
        level.Grid.emplace_back(gx, gy);
      }
    }
  }
  if (!search)
  {
    return;
  }
  const int texels = sample.Width * sample.Height;
  const int e = sample.EmbeddingSize;
  const size_t dim = level.Grid.size() * e;
  const size_t gridSize = level.Grid.size();
  level.Vectors.assign(static_cast<size_t>(texels) * dim, 0.0f);
  std::vector<int> labels(static_cast<size_t>(texels) * gridSize);
  for (int q = 0; q < texels; ++q)
  {
    const int x = q % sample.Width;
    const int y = q / sample.Width;
    for (size_t g = 0; g < gridSize; ++g)
    {
      const int label = sample.Label(
        x + level.Spread * level.Grid[g].first, y + level.Spread * level.Grid[g].second);
      labels[q * gridSize + g] = label;
      std::copy(sample.Embedding.begin() + label * e, sample.Embedding.begin() + (label + 1) * e,
        level.Vectors.begin() + q * dim + g * e);
    }
  }
  flann::Matrix<float> dataset(level.Vectors.data(), texels, dim);
  flann::seed_random(seed);
  // The k-means tree. Its branching b: a node of b or more texels is split
  // into b, so with b^3 about the texels (b = 16 for 64 x 64) the leaves
  // would hold one texel each and every check would cost a descent (about
  // 3 b distances); b = (2 n)^(1/3) leaves about b / 2 texels in a leaf.
  // 1 k-means iteration per node after the k-means++ seeding (FLANN's
  // default 11 made the index cost more than the searches; 3 cost a third
  // more than 1 for the same neighbourhood error, 1.65 +- 0.1 over seeds
  // 1-3 on bunny00 at 10k vertices, hole 64^2).
  const int branching = std::max(
    8, std::min(64, static_cast<int>(std::cbrt(2.0 * static_cast<double>(texels)) + 1e-9)));
  level.Index.reset(
    new FlannIndex(dataset, flann::KMeansIndexParams(branching, 1, flann::FLANN_CENTERS_KMEANSPP)));
  level.Index->buildIndex();
  if (linear)
  {
    level.Linear.reset(new FlannIndex(dataset, flann::LinearIndexParams()));
    level.Linear->buildIndex();
  }
  level.K = k;
  level.SimilarParams = flann::SearchParams(checks);
  level.SimilarParams.cores = 1;
  level.Representative = Representatives(labels, gridSize, texels);
  level.Found.assign(static_cast<size_t>(texels) * (k + 1), -1);
  level.FoundState.reset(new std::atomic<unsigned char>[texels]);
  for (int q = 0; q < texels; ++q)
  {
    level.FoundState[q].store(0, std::memory_order_relaxed);
  }
}

// The KCoherence + 1 texels whose grid neighbourhoods are nearest to texel
// q's, into found (-1 where fewer are found): a FLANN search of q's own
// vector.
void SearchFound(const Level& level, int q, int* found, std::vector<size_t>& indices,
  std::vector<float>& distances)
{
  const int want = std::min(level.K + 1, static_cast<int>(level.Index->size()));
  const size_t dim = level.Index->veclen();
  indices.resize(want);
  distances.resize(want);
  // (FLANN's matrices take no const data; the query is only read.)
  flann::Matrix<float> query(
    const_cast<float*>(level.Vectors.data()) + static_cast<size_t>(q) * dim, 1, dim);
  flann::Matrix<size_t> indexMatrix(indices.data(), 1, want);
  flann::Matrix<float> distanceMatrix(distances.data(), 1, want);
  const int got =
    level.Index->knnSearch(query, indexMatrix, distanceMatrix, want, level.SimilarParams);
  std::fill(found, found + level.K + 1, -1);
  for (int j = 0; j < got; ++j)
  {
    found[j] = static_cast<int>(indices[j]);
  }
}

// Texel q's k-coherence set, from the search of a texel of the same vector
// (so the same search): its KCoherence first texels other than q, then q
// where fewer.
void SetFromFound(const Level& level, int q, const int* found, int* set)
{
  int filled = 0;
  for (int j = 0; j <= level.K && found[j] >= 0 && filled < level.K; ++j)
  {
    if (found[j] != q)
    {
      set[filled++] = found[j];
    }
  }
  for (; filled < level.K; ++filled)
  {
    set[filled] = q;
  }
}

// The k-coherence set of texel q (the KCoherence texels whose grid
// neighbourhoods are nearest to its own, itself left out), into set. The
// search is made once per vector (the texels of the same grid labels share
// it: 505 to 518 vectors for the 4096 texels of hole 64^2 at the four
// levels) and when a vertex first needs it (the vertices reach 15 % to all
// of the texels, fewer at the coarse levels). A search depends on the index
// and the vector only, so which thread makes it first does not change it: a
// thread that finds it being made by another makes it too, into spare.
void SimilarTexels(const Level& level, int q, int* set, std::vector<int>& spare,
  std::vector<size_t>& indices, std::vector<float>& distances)
{
  const int r = level.Representative[q];
  int* found = level.Found.data() + static_cast<size_t>(r) * (level.K + 1);
  std::atomic<unsigned char>& state = level.FoundState[r];
  unsigned char expected = 0;
  if (state.load(std::memory_order_acquire) != Level::Ready)
  {
    if (state.compare_exchange_strong(expected, 1, std::memory_order_acq_rel))
    {
      SearchFound(level, r, found, indices, distances);
      state.store(Level::Ready, std::memory_order_release);
    }
    else
    {
      spare.resize(level.K + 1);
      SearchFound(level, r, spare.data(), indices, distances);
      found = spare.data();
    }
  }
  SetFromFound(level, q, found, set);
}

// The mean texton distance over the neighbours of local vertex i for the
// sample coordinate (x, y); labels are the neighbours' current textons.
double Cost(const Level& level, const Sample& sample, vtkIdType i, const std::vector<int>& labels,
  double x, double y)
{
  const vtkIdType begin = level.Start[i];
  const vtkIdType end = level.Start[i + 1];
  if (begin == end)
  {
    return 0.0;
  }
  double sum = 0.0;
  for (vtkIdType j = begin; j < end; ++j)
  {
    sum += sample.Dist(
      labels[j - begin], sample.Label(x + level.Offsets[2 * j], y + level.Offsets[2 * j + 1]));
  }
  return sum / static_cast<double>(end - begin);
}
// The current textons of the neighbours of local vertex i.
void NeighbourLabels(const Level& level, const Sample& sample, vtkIdType i,
  const std::vector<double>& coordinates, std::vector<int>& labels)
{
  const vtkIdType begin = level.Start[i];
  const vtkIdType end = level.Start[i + 1];
  labels.resize(end - begin);
  for (vtkIdType j = begin; j < end; ++j)
  {
    const vtkIdType nb = level.Neighbours[j];
    labels[j - begin] = sample.Label(coordinates[2 * nb], coordinates[2 * nb + 1]);
  }
}

// The final cost of every local vertex for the sample coordinates given.
std::vector<double> Costs(
  const Level& level, const Sample& sample, const std::vector<double>& coordinates)
{
  const vtkIdType n = static_cast<vtkIdType>(level.Vertices.size());
  std::vector<double> costs(n);
  std::vector<int> labels;
  for (vtkIdType i = 0; i < n; ++i)
  {
    NeighbourLabels(level, sample, i, coordinates, labels);
    costs[i] = Cost(level, sample, i, labels, coordinates[2 * i], coordinates[2 * i + 1]);
  }
  return costs;
}

// The 95th percentile (nearest rank) of values.
double Percentile95(std::vector<double> values)
{
  const size_t rank = static_cast<size_t>(std::ceil(0.95 * static_cast<double>(values.size()))) - 1;
  std::nth_element(values.begin(), values.begin() + rank, values.end());
  return values[rank];
}

// The texton histogram of the sample coordinates given, normalized.
std::vector<double> Histogram(const Sample& sample, const std::vector<double>& coordinates)
{
  std::vector<double> histogram(sample.Textons, 0.0);
  const size_t n = coordinates.size() / 2;
  for (size_t i = 0; i < n; ++i)
  {
    histogram[sample.Label(coordinates[2 * i], coordinates[2 * i + 1])] += 1.0 / n;
  }
  return histogram;
}

// 0.5 sum_t (h_t - g_t)^2 / (h_t + g_t) of two normalized histograms.
double ChiSquared(const std::vector<double>& h, const std::vector<double>& g)
{
  double sum = 0.0;
  for (size_t t = 0; t < h.size(); ++t)
  {
    if (h[t] + g[t] > 0.0)
    {
      sum += (h[t] - g[t]) * (h[t] - g[t]) / (h[t] + g[t]);
    }
  }
  return 0.5 * sum;
}

// The sample's own neighbourhood error of every texel (see the class
// description): the least mean texton distance between its grid
// neighbourhood at the finest level and that of a texel farther than
// radius, by a scan of all texels that drops a texel as soon as its partial
// sum exceeds the best (exact; the k most similar texels first, where the
// passes searched for them, for an early bound).
std::vector<double> SampleErrors(const Level& finest, const Sample& sample, double radius, int k)
{
  const int width = sample.Width;
  const int height = sample.Height;
  const int texels = width * height;
  const size_t g = finest.Grid.size();
  std::vector<int> table(static_cast<size_t>(texels) * g);
  for (int q = 0; q < texels; ++q)
  {
    for (size_t o = 0; o < g; ++o)
    {
      table[q * g + o] =
        sample.Label(q % width + finest.Grid[o].first, q / width + finest.Grid[o].second);
    }
  }
  const bool similar = finest.FoundState && k > 0;
  std::vector<double> errors(texels, std::numeric_limits<double>::quiet_NaN());
  vtkSMPTools::For(0, texels,
    [&](int first, int last)
    {
      std::vector<int> set(k);
      for (int q = first; q < last; ++q)
      {
        const int* mine = table.data() + q * g;
        const int qx = q % width;
        const int qy = q / width;
        double best = std::numeric_limits<double>::infinity();
        auto consider = [&](int p)
        {
          int dx = std::abs(p % width - qx);
          int dy = std::abs(p / width - qy);
          dx = std::min(dx, width - dx);
          dy = std::min(dy, height - dy);
          if (dx * dx + dy * dy <= radius * radius)
          {
            return;
          }
          const int* theirs = table.data() + p * g;
          double sum = 0.0;
          for (size_t o = 0; o < g && sum <= best; ++o)
          {
            sum += sample.Dist(mine[o], theirs[o]);
          }
          best = std::min(best, sum);
        };
        if (similar && finest.HasSimilar(q))
        {
          SetFromFound(finest, q,
            finest.Found.data() + static_cast<size_t>(finest.Representative[q]) * (k + 1),
            set.data());
          for (int p : set)
          {
            consider(p);
          }
        }
        for (int p = 0; p < texels; ++p)
        {
          consider(p);
        }
        if (best < std::numeric_limits<double>::infinity())
        {
          errors[q] = best / static_cast<double>(g);
        }
      }
    });
  return errors;
}

struct Scratch
{
  std::vector<int> Labels;
  std::vector<int> Similar;
  std::vector<int> SimilarSpare;
  std::vector<size_t> SimilarIndices;
  std::vector<float> SimilarDistances;
  std::vector<double> Candidates;
  std::vector<float> Query;
  std::vector<size_t> Indices;
  std::vector<float> Distances;
  std::vector<size_t> LinearIndices;
  std::vector<float> LinearDistances;
  // The searches of this thread: count, seconds, and with a linear scan
  // beside, its seconds and the searches with its texels and distances.
  vtkIdType Searches = 0;
  double SearchSeconds = 0.0;
  double LinearSeconds = 0.0;
  vtkIdType Identical = 0;
  vtkIdType EqualDistance = 0;
};

// The approximate search of one query, and with level.Linear the linear
// scan beside it, counted in scratch; the approximate results are in
// scratch.Indices, and their number is returned.
int Search(
  const Level& level, int want, size_t dim, const flann::SearchParams& params, Scratch& scratch)
{
  flann::Matrix<float> queryMatrix(scratch.Query.data(), 1, dim);
  flann::Matrix<size_t> indexMatrix(scratch.Indices.data(), 1, want);
  flann::Matrix<float> distanceMatrix(scratch.Distances.data(), 1, want);
  auto start = std::chrono::steady_clock::now();
  const int got = level.Index->knnSearch(queryMatrix, indexMatrix, distanceMatrix, want, params);
  scratch.SearchSeconds += vtkBTFMetrics::SecondsSince(start);
  ++scratch.Searches;
  if (level.Linear)
  {
    scratch.LinearIndices.resize(want);
    scratch.LinearDistances.resize(want);
    flann::Matrix<size_t> linearIndices(scratch.LinearIndices.data(), 1, want);
    flann::Matrix<float> linearDistances(scratch.LinearDistances.data(), 1, want);
    start = std::chrono::steady_clock::now();
    const int exact =
      level.Linear->knnSearch(queryMatrix, linearIndices, linearDistances, want, params);
    scratch.LinearSeconds += vtkBTFMetrics::SecondsSince(start);
    std::vector<size_t> a(scratch.Indices.begin(), scratch.Indices.begin() + got);
    std::vector<size_t> b(scratch.LinearIndices.begin(), scratch.LinearIndices.begin() + exact);
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    scratch.Identical += a == b ? 1 : 0;
    bool equal = got == exact;
    for (int s = 0; s < got && equal; ++s)
    {
      equal = scratch.Distances[s] <=
        scratch.LinearDistances[s] + 1e-6f * std::abs(scratch.LinearDistances[s]);
    }
    scratch.EqualDistance += equal ? 1 : 0;
  }
  return got;
}

// With CandidateMode Exhaustive: vertex i (level-local) takes the best of
// its current coordinate and every texel.
void VisitExhaustive(const Level& level, const Sample& sample, vtkIdType i,
  std::vector<double>& coordinates, Scratch& scratch)
{
  if (level.Start[i] == level.Start[i + 1])
  {
    return;
  }
  std::vector<int>& labels = scratch.Labels;
  NeighbourLabels(level, sample, i, coordinates, labels);
  double bestX = coordinates[2 * i];
  double bestY = coordinates[2 * i + 1];
  double bestCost = Cost(level, sample, i, labels, bestX, bestY);
  for (int y = 0; y < sample.Height; ++y)
  {
    for (int x = 0; x < sample.Width; ++x)
    {
      const double cost = Cost(level, sample, i, labels, x, y);
      if (cost < bestCost)
      {
        bestCost = cost;
        bestX = x;
        bestY = y;
      }
    }
  }
  coordinates[2 * i] = bestX;
  coordinates[2 * i + 1] = bestY;
}

// Vertex i (level-local) takes the best of its candidates (see the class
// description).
void Visit(const Level& level, const Sample& sample, vtkIdType i, int k, int flannNeighbours,
  const flann::SearchParams& params, std::vector<double>& coordinates, Scratch& scratch)
{
  std::vector<int>& labels = scratch.Labels;
  std::vector<double>& candidates = scratch.Candidates;
  std::vector<float>& query = scratch.Query;
  std::vector<size_t>& indices = scratch.Indices;
  const int width = sample.Width;
  const int height = sample.Height;
  const int e = sample.EmbeddingSize;
  const size_t dim = level.Grid.size() * e;
  query.resize(dim);
  indices.resize(std::max(1, flannNeighbours));
  scratch.Distances.resize(indices.size());
  const vtkIdType begin = level.Start[i];
  const vtkIdType end = level.Start[i + 1];
  if (begin == end)
  {
    return;
  }
  NeighbourLabels(level, sample, i, coordinates, labels);
  candidates.assign(coordinates.begin() + 2 * i, coordinates.begin() + 2 * i + 2);
  for (vtkIdType j = begin; j < end; ++j)
  {
    const vtkIdType nb = level.Neighbours[j];
    const double bx = coordinates[2 * nb] - level.Offsets[2 * j];
    const double by = coordinates[2 * nb + 1] - level.Offsets[2 * j + 1];
    candidates.push_back(bx);
    candidates.push_back(by);
    const double qx = std::floor(bx + 0.5);
    const double qy = std::floor(by + 0.5);
    const int q = sample.Texel(qx, qy);
    scratch.Similar.resize(k);
    if (k > 0)
    {
      SimilarTexels(level, q, scratch.Similar.data(), scratch.SimilarSpare, scratch.SimilarIndices,
        scratch.SimilarDistances);
    }
    for (int s = 0; s < k; ++s)
    {
      const int similar = scratch.Similar[s];
      candidates.push_back(similar % width + (bx - qx));
      candidates.push_back(similar / width + (by - qy));
    }
  }
  size_t chosen = 0;
  double bestCost = Cost(level, sample, i, labels, candidates[0], candidates[1]);
  auto choose = [&](size_t from)
  {
    for (size_t c = from; 2 * c < candidates.size() && bestCost > 0.0; ++c)
    {
      const double cost = Cost(level, sample, i, labels, candidates[2 * c], candidates[2 * c + 1]);
      if (cost < bestCost)
      {
        bestCost = cost;
        chosen = c;
      }
    }
  };
  choose(1);
  // The search, unless a candidate already costs at most SearchAbove (0:
  // unless one matches exactly, when the search's candidates, which come
  // last, could only tie).
  if (flannNeighbours > 0 && bestCost > sample.SearchAbove)
  {
    for (size_t g = 0; g < level.Grid.size(); ++g)
    {
      const double gx = level.Spread * level.Grid[g].first;
      const double gy = level.Spread * level.Grid[g].second;
      double best = 0.75 * level.Spread;
      best *= best;
      vtkIdType nearest = -1;
      for (vtkIdType j = begin; j < end; ++j)
      {
        const double dx = level.Offsets[2 * j] - gx;
        const double dy = level.Offsets[2 * j + 1] - gy;
        if (dx * dx + dy * dy <= best)
        {
          best = dx * dx + dy * dy;
          nearest = j;
        }
      }
      const float* source = nearest >= 0 ? sample.Embedding.data() + labels[nearest - begin] * e
                                         : sample.MeanEmbedding.data();
      std::copy(source, source + e, query.begin() + g * e);
    }
    const int got = Search(level, std::min(flannNeighbours, width * height), dim, params, scratch);
    const size_t searched = candidates.size() / 2;
    for (int s = 0; s < got; ++s)
    {
      candidates.push_back(static_cast<double>(indices[s] % width));
      candidates.push_back(static_cast<double>(indices[s] / width));
    }
    choose(searched);
  }
  coordinates[2 * i] = WrapCoordinate(candidates[2 * chosen], width);
  coordinates[2 * i + 1] = WrapCoordinate(candidates[2 * chosen + 1], height);
}

// Colours such that no two vertices that read each other (either is in the
// other's neighbourhood) share one: greedy, in a seeded order.
void Colour(Level& level, std::mt19937_64& rng)
{
  const vtkIdType n = static_cast<vtkIdType>(level.Vertices.size());
  std::vector<std::vector<vtkIdType>> adjacent(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    for (vtkIdType j = level.Start[i]; j < level.Start[i + 1]; ++j)
    {
      adjacent[i].push_back(level.Neighbours[j]);
      adjacent[level.Neighbours[j]].push_back(i);
    }
  }
  std::vector<int> colour(n, -1);
  std::vector<vtkIdType> stamp;
  for (vtkIdType i : Permutation(n, rng))
  {
    for (vtkIdType u : adjacent[i])
    {
      if (colour[u] >= 0)
      {
        stamp[colour[u]] = i + 1;
      }
    }
    int c = 0;
    while (c < static_cast<int>(stamp.size()) && stamp[c] == i + 1)
    {
      ++c;
    }
    if (c == static_cast<int>(stamp.size()))
    {
      stamp.push_back(0);
    }
    colour[i] = c;
  }
  level.Colours.assign(stamp.size(), {});
  for (vtkIdType i = 0; i < n; ++i)
  {
    level.Colours[colour[i]].push_back(i);
  }
}
}

//------------------------------------------------------------------------------
vtkBTFSurfaceSynthesis::vtkBTFSurfaceSynthesis()
{
  this->SetNumberOfInputPorts(3);
}

//------------------------------------------------------------------------------
int vtkBTFSurfaceSynthesis::LevelsForSample(int width, int height, double radius)
{
  if (width < 1 || height < 1 || !(radius >= 1.0 && radius <= 8.0))
  {
    return 0;
  }
  const double reach = std::max(width, height) / (4.0 * radius);
  const int levels = 1 + static_cast<int>(std::ceil(std::log2(std::max(1.0, reach))));
  return std::min(12, std::max(3, levels));
}

//------------------------------------------------------------------------------
void vtkBTFSurfaceSynthesis::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Scale: " << this->Scale << "\n";
  os << indent << "NeighbourhoodRadius: " << this->NeighbourhoodRadius << "\n";
  os << indent << "NumberOfLevels: " << this->NumberOfLevels << "\n";
  os << indent << "NumberOfPasses: " << this->NumberOfPasses << "\n";
  os << indent << "KCoherence: " << this->KCoherence << "\n";
  os << indent << "Checks: " << this->Checks << "\n";
  os << indent << "FLANNNeighbours: " << this->FLANNNeighbours << "\n";
  os << indent << "EmbeddingEnergy: " << this->EmbeddingEnergy << "\n";
  os << indent << "SearchThreshold: " << this->SearchThreshold << "\n";
  os << indent << "NumberOfTerms: " << this->NumberOfTerms << "\n";
  os << indent << "Seed: " << this->Seed << "\n";
  os << indent << "CandidateMode: "
     << (this->CandidateMode == Exhaustive ? "Exhaustive" : "KCoherenceAndFLANN") << "\n";
  os << indent << "CompareSearch: " << (this->CompareSearch ? "on" : "off") << "\n";
}

//------------------------------------------------------------------------------
int vtkBTFSurfaceSynthesis::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 0)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  }
  else if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  }
  else
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkBTFModel");
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkBTFSurfaceSynthesis::RequestUpdateExtent(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (!this->Superclass::RequestUpdateExtent(request, inputVector, outputVector))
  {
    return 0;
  }
  for (int port = 1; port < 3; ++port)
  {
    vtkInformation* inInfo = inputVector[port]->GetInformationObject(0);
    if (!inInfo)
    {
      continue;
    }
    if (inInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
    {
      inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(),
        inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()), 6);
    }
    if (port == 2)
    {
      if (this->NumberOfTerms > 0)
      {
        inInfo->Set(vtkBTFModelAlgorithm::REQUESTED_TERMS(), this->NumberOfTerms);
      }
      else
      {
        inInfo->Remove(vtkBTFModelAlgorithm::REQUESTED_TERMS());
      }
    }
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkBTFSurfaceSynthesis::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  const auto started = std::chrono::steady_clock::now();
  vtkPolyData* mesh = vtkPolyData::GetData(inputVector[0]);
  vtkImageData* textons = vtkImageData::GetData(inputVector[1]);
  vtkBTFModel* model = vtkBTFModel::GetData(inputVector[2]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  if (!mesh || !textons || !model)
  {
    vtkErrorMacro(<< "needs a mesh (port 0), a texton analysis (port 1) and a model (port 2)");
    return 0;
  }

  // Parameters.
  if (!(this->Scale > 0.0) || !std::isfinite(this->Scale))
  {
    vtkErrorMacro(<< "Scale " << this->Scale << " must be positive and finite");
    return 0;
  }
  if (!(this->NeighbourhoodRadius >= 1.0 && this->NeighbourhoodRadius <= 8.0))
  {
    vtkErrorMacro(<< "NeighbourhoodRadius " << this->NeighbourhoodRadius
                  << " must be from 1 to 8 texels");
    return 0;
  }
  if (this->NumberOfLevels != 0 && (this->NumberOfLevels < 3 || this->NumberOfLevels > 12))
  {
    vtkErrorMacro(<< "NumberOfLevels " << this->NumberOfLevels
                  << " must be from 3 to 12, or 0 for the sample's own");
    return 0;
  }
  if (this->NumberOfPasses < 2 || this->NumberOfPasses > 64)
  {
    vtkErrorMacro(<< "NumberOfPasses " << this->NumberOfPasses << " must be from 2 to 64");
    return 0;
  }
  if (!(this->SearchThreshold >= 0.0 && this->SearchThreshold <= 1.0))
  {
    vtkErrorMacro(<< "SearchThreshold " << this->SearchThreshold << " must be from 0 to 1");
    return 0;
  }
  if (!(this->EmbeddingEnergy > 0.0 && this->EmbeddingEnergy <= 1.0))
  {
    vtkErrorMacro(<< "EmbeddingEnergy " << this->EmbeddingEnergy << " must be in (0, 1]");
    return 0;
  }
  if (this->KCoherence < 0 || this->KCoherence > 64 || this->FLANNNeighbours < 0 ||
    this->FLANNNeighbours > 64 || this->Checks < 1)
  {
    vtkErrorMacro(<< "KCoherence " << this->KCoherence << " and FLANNNeighbours "
                  << this->FLANNNeighbours << " must be from 0 to 64 and Checks " << this->Checks
                  << " at least 1");
    return 0;
  }

  // The model and the texton map.
  const int width = model->GetWidth();
  const int height = model->GetHeight();
  const int modelTerms = model->GetNumberOfTerms();
  const int channels = model->GetNumberOfChannels();
  if (width < 1 || height < 1 || modelTerms < 1 || channels < 1)
  {
    vtkErrorMacro(<< "the input model is empty");
    return 0;
  }
  if (this->NumberOfTerms > modelTerms)
  {
    vtkErrorMacro(<< "NumberOfTerms " << this->NumberOfTerms << " but the model has " << modelTerms
                  << " terms");
    return 0;
  }
  const int terms = this->NumberOfTerms > 0 ? this->NumberOfTerms : modelTerms;
  int dims[3];
  textons->GetDimensions(dims);
  auto* labelArray = vtkIntArray::SafeDownCast(
    textons->GetPointData()->GetArray(vtkBTFTextonAnalysis::TEXTON_LABELS()));
  auto* dotArray = textons->GetFieldData()->GetArray(vtkBTFTextonAnalysis::TEXTON_DOT_PRODUCTS());
  if (!labelArray || !dotArray)
  {
    vtkErrorMacro(<< "the texton input has no int point array "
                  << vtkBTFTextonAnalysis::TEXTON_LABELS() << " or no field array "
                  << vtkBTFTextonAnalysis::TEXTON_DOT_PRODUCTS());
    return 0;
  }
  if (dims[0] != width || dims[1] != height || dims[2] != 1 ||
    labelArray->GetNumberOfTuples() != static_cast<vtkIdType>(width) * height)
  {
    vtkErrorMacro(<< "the texton map is " << dims[0] << " x " << dims[1] << " x " << dims[2]
                  << " texels but the model is " << width << " x " << height);
    return 0;
  }
  Sample sample;
  sample.Width = width;
  sample.Height = height;
  sample.Labels = labelArray->GetPointer(0);
  sample.Textons = static_cast<int>(dotArray->GetNumberOfTuples());
  const int nt = sample.Textons;
  if (nt < 1 || dotArray->GetNumberOfComponents() != nt)
  {
    vtkErrorMacro(<< "TextonDotProducts must be n x n, not " << dotArray->GetNumberOfTuples()
                  << " x " << dotArray->GetNumberOfComponents());
    return 0;
  }
  for (vtkIdType q = 0; q < labelArray->GetNumberOfTuples(); ++q)
  {
    if (sample.Labels[q] < 0 || sample.Labels[q] >= nt)
    {
      vtkErrorMacro(<< "texton label " << sample.Labels[q] << " at texel " << q << " is outside 0.."
                    << nt - 1);
      return 0;
    }
  }
  Eigen::MatrixXd m(nt, nt);
  for (int a = 0; a < nt; ++a)
  {
    for (int b = 0; b < nt; ++b)
    {
      m(a, b) = dotArray->GetComponent(a, b);
    }
  }
  if (!m.allFinite())
  {
    vtkErrorMacro(<< "TextonDotProducts holds values that are not finite");
    return 0;
  }
  m = 0.5 * (m + m.transpose()).eval();
  sample.Distance.resize(static_cast<size_t>(nt) * nt);
  for (int a = 0; a < nt; ++a)
  {
    for (int b = 0; b < nt; ++b)
    {
      sample.Distance[a * nt + b] = std::max(0.0, m(a, a) + m(b, b) - 2.0 * m(a, b));
    }
  }
  {
    // The principal components of the sample's texels in texton space, from
    // M alone: with w the sample's texton histogram and Mc = (I - 1 w^T) M
    // (I - w 1^T) the dot products of the textons less their weighted mean,
    // W^(1/2) Mc W^(1/2) = V L V^T, and texton a's coordinate on component j
    // is (Mc W^(1/2) v_j)_a / sqrt(l_j). The leading components holding
    // EmbeddingEnergy of the variance are kept.
    Eigen::VectorXd w = Eigen::VectorXd::Zero(nt);
    for (int q = 0; q < width * height; ++q)
    {
      w(sample.Labels[q]) += 1.0;
    }
    w /= static_cast<double>(width * height);
    const Eigen::MatrixXd centring =
      Eigen::MatrixXd::Identity(nt, nt) - Eigen::VectorXd::Ones(nt) * w.transpose();
    const Eigen::MatrixXd mc = centring * m * centring.transpose();
    const Eigen::VectorXd root = w.cwiseSqrt();
    const Eigen::MatrixXd weighted = root.asDiagonal() * mc * root.asDiagonal();
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(0.5 * (weighted + weighted.transpose()));
    const Eigen::VectorXd values = eigen.eigenvalues().cwiseMax(0.0);
    const double largest = values.maxCoeff();
    const double total = values.sum();
    std::vector<int> kept;
    double energy = 0.0;
    for (int j = nt - 1; j >= 0 && largest > 0.0; --j)
    {
      if (values(j) > 1e-12 * largest && energy < this->EmbeddingEnergy * total)
      {
        kept.push_back(j);
        energy += values(j);
      }
    }
    sample.EmbeddingSize = std::max(1, static_cast<int>(kept.size()));
    sample.Embedding.assign(static_cast<size_t>(nt) * sample.EmbeddingSize, 0.0f);
    for (size_t d = 0; d < kept.size(); ++d)
    {
      const Eigen::VectorXd coordinates =
        mc * root.asDiagonal() * eigen.eigenvectors().col(kept[d]) / std::sqrt(values(kept[d]));
      for (int a = 0; a < nt; ++a)
      {
        sample.Embedding[a * sample.EmbeddingSize + d] = static_cast<float>(coordinates(a));
      }
    }
    // Searches where the best k-coherence candidate costs more than
    // SearchThreshold times the mean distance of two random texels.
    double randomCost = 0.0;
    for (int a = 0; a < nt; ++a)
    {
      for (int b = 0; b < nt; ++b)
      {
        randomCost += w(a) * w(b) * sample.Dist(a, b);
      }
    }
    sample.SearchAbove = this->SearchThreshold * randomCost;
    sample.MeanEmbedding.assign(sample.EmbeddingSize, 0.0f);
    std::vector<double> mean(sample.EmbeddingSize, 0.0);
    for (int q = 0; q < width * height; ++q)
    {
      for (int d = 0; d < sample.EmbeddingSize; ++d)
      {
        mean[d] += sample.Embedding[sample.Labels[q] * sample.EmbeddingSize + d];
      }
    }
    for (int d = 0; d < sample.EmbeddingSize; ++d)
    {
      sample.MeanEmbedding[d] = static_cast<float>(mean[d] / (width * height));
    }
  }

  // The mesh.
  vtkPoints* points = mesh->GetPoints();
  const vtkIdType nv = mesh->GetNumberOfPoints();
  vtkCellArray* polys = mesh->GetPolys();
  if (!points || nv < 1 || !polys || polys->GetNumberOfCells() < 1)
  {
    vtkErrorMacro(<< "the mesh has no points or no polygons");
    return 0;
  }
  vtkDataArray* normals = mesh->GetPointData()->GetArray("Normals");
  vtkDataArray* tangents = mesh->GetPointData()->GetArray("Tangents");
  if (!normals || normals->GetNumberOfComponents() != 3 || normals->GetNumberOfTuples() != nv)
  {
    vtkErrorMacro(<< "the mesh has no point array Normals of 3 components");
    return 0;
  }
  if (!tangents || tangents->GetNumberOfComponents() != 3 || tangents->GetNumberOfTuples() != nv)
  {
    vtkErrorMacro(<< "the mesh has no point array Tangents of 3 components (the orientation "
                     "field, e.g. vtkBTFOrientationField or vtkPolyDataTangents)");
    return 0;
  }
  std::vector<double> frames;
  vtkIdType bad = -1;
  if (!Frames(normals, tangents, frames, bad))
  {
    vtkErrorMacro(<< "vertex " << bad << " has a zero normal or a tangent along its normal");
    return 0;
  }
  double edgeSum = 0.0;
  vtkIdType edges = 0;
  {
    auto iter = vtk::TakeSmartPointer(polys->NewIterator());
    for (iter->GoToFirstCell(); !iter->IsDoneWithTraversal(); iter->GoToNextCell())
    {
      vtkIdType size;
      const vtkIdType* ids;
      iter->GetCurrentCell(size, ids);
      for (vtkIdType j = 0; j < size && size > 1; ++j)
      {
        double a[3], b[3];
        points->GetPoint(ids[j], a);
        points->GetPoint(ids[(j + 1) % size], b);
        edgeSum += std::sqrt(vtkMath::Distance2BetweenPoints(a, b));
        ++edges;
      }
    }
  }
  const double meanEdge = edges > 0 ? edgeSum / edges : 0.0;
  const double edgeTexels = meanEdge * this->Scale;
  if (edgeTexels >= std::min(width, height))
  {
    vtkErrorMacro(<< "Scale " << this->Scale << " puts the whole " << width << " x " << height
                  << " sample within one triangle (the mean edge is " << edgeTexels
                  << " texels); lower Scale or retile the mesh more densely");
    return 0;
  }
  if (edgeTexels > this->NeighbourhoodRadius)
  {
    vtkErrorMacro(<< "Scale " << this->Scale << " makes the mean edge " << edgeTexels
                  << " texels, more than the NeighbourhoodRadius " << this->NeighbourhoodRadius
                  << ": the neighbourhoods would be empty; lower Scale or retile more densely");
    return 0;
  }
  if (edgeTexels < 0.5)
  {
    vtkErrorMacro(<< "Scale " << this->Scale << " makes the mean edge " << edgeTexels
                  << " texels: less than a texel per triangle (at least 0.5 per edge); raise "
                     "Scale or retile the mesh more coarsely");
    return 0;
  }

  // The hierarchy, coarse (0) to fine (L - 1).
  const int nl = this->NumberOfLevels > 0
    ? this->NumberOfLevels
    : LevelsForSample(width, height, this->NeighbourhoodRadius);
  std::mt19937_64 rng(this->Seed);
  std::vector<Level> levels(nl);
  for (int l = 0; l < nl; ++l)
  {
    levels[l].Spread = std::ldexp(1.0, nl - 1 - l);
  }
  // The sample's part of every level (grid vectors and FLANN index; serial,
  // FLANN's seeding draws from the C library's one generator) on a thread of
  // its own, beside the mesh's part below (the hierarchy, neighbourhoods and
  // colours, which use the other fields of the levels and no FLANN): the
  // same results, and a serial step less. The future waits for it when
  // destroyed, on any return; where no thread can be started, it runs at
  // get() instead (deferred).
  const bool exhaustive = this->CandidateMode == Exhaustive;
  std::future<double> sampleSeconds = std::async(std::launch::async | std::launch::deferred,
    [&]()
    {
      const auto sampleStarted = std::chrono::steady_clock::now();
      for (int l = 0; l < nl; ++l)
      {
        SampleNeighbourhoods(levels[l], sample, this->NeighbourhoodRadius,
          exhaustive ? 0 : this->KCoherence, this->Checks,
          this->Seed + static_cast<unsigned int>(l), !exhaustive, this->CompareSearch);
      }
      return vtkBTFMetrics::SecondsSince(sampleStarted);
    });
  levels[nl - 1].Vertices.resize(nv);
  std::iota(levels[nl - 1].Vertices.begin(), levels[nl - 1].Vertices.end(), vtkIdType(0));
  {
    vtkNew<vtkStaticPointLocator> all;
    all->SetDataSet(mesh);
    all->BuildLocator();
    std::vector<char> accepted(nv, 0);
    vtkNew<vtkIdList> found;
    for (int l = nl - 2; l >= 0; --l)
    {
      const double radius = meanEdge * std::ldexp(1.0, nl - 1 - l);
      const std::vector<vtkIdType>& finer = levels[l + 1].Vertices;
      std::fill(accepted.begin(), accepted.end(), 0);
      for (vtkIdType i : Permutation(static_cast<vtkIdType>(finer.size()), rng))
      {
        const vtkIdType v = finer[i];
        all->FindPointsWithinRadius(radius, points->GetPoint(v), found);
        bool free = true;
        for (vtkIdType j = 0; j < found->GetNumberOfIds() && free; ++j)
        {
          free = !accepted[found->GetId(j)];
        }
        if (free)
        {
          accepted[v] = 1;
          levels[l].Vertices.push_back(v);
        }
      }
      std::sort(levels[l].Vertices.begin(), levels[l].Vertices.end());
    }
  }
  for (int l = 0; l < nl; ++l)
  {
    Level& level = levels[l];
    Neighbourhoods(
      level, points, frames, this->NeighbourhoodRadius * level.Spread / this->Scale, this->Scale);
    Colour(level, rng);
    if (this->GetAbortExecute())
    {
      output->Initialize();
      return 1;
    }
  }
  double samplePartSeconds = 0.0;
  try
  {
    samplePartSeconds = sampleSeconds.get();
  }
  catch (const std::bad_alloc&)
  {
    vtkErrorMacro(<< "not enough memory for the sample's neighbourhoods and their FLANN indices ("
                  << sample.Width << " x " << sample.Height << " texels, " << nl << " levels)");
    output->Initialize();
    return 0;
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< "the sample's neighbourhoods failed: " << e.what());
    output->Initialize();
    return 0;
  }

  // Synthesis.
  std::vector<double> coordinates; // 2 per level vertex
  {
    const size_t n = levels[0].Vertices.size();
    coordinates.resize(2 * n);
    for (size_t i = 0; i < n; ++i)
    {
      coordinates[2 * i] = WrapCoordinate(Uniform(rng) * width, width);
      coordinates[2 * i + 1] = WrapCoordinate(Uniform(rng) * height, height);
    }
  }
  const int k = this->KCoherence;
  flann::SearchParams params(this->Checks);
  params.cores = 1;
  vtkSMPThreadLocal<Scratch> scratch;
  const double workTotal = static_cast<double>(nl) * this->NumberOfPasses;
  for (int l = 0; l < nl; ++l)
  {
    const Level& level = levels[l];
    const vtkIdType n = static_cast<vtkIdType>(level.Vertices.size());
    if (l > 0)
    {
      // Upsample from the nearest vertex of the coarser level.
      const Level& coarse = levels[l - 1];
      auto locator = Locator(points, coarse.Vertices);
      std::vector<double> finer(2 * n);
      vtkNew<vtkIdList> around;
      for (vtkIdType i = 0; i < n; ++i)
      {
        const vtkIdType v = level.Vertices[i];
        const vtkIdType c = Closest(locator, points->GetPoint(v), around);
        double o[2];
        Offset(frames.data(), points, coarse.Vertices[c], v, this->Scale, o);
        finer[2 * i] = WrapCoordinate(coordinates[2 * c] + o[0], width);
        finer[2 * i + 1] = WrapCoordinate(coordinates[2 * c + 1] + o[1], height);
      }
      coordinates.swap(finer);
    }
    for (int pass = 0; pass < this->NumberOfPasses; ++pass)
    {
      this->UpdateProgress((l * this->NumberOfPasses + pass) / workTotal);
      for (vtkIdType c : Permutation(static_cast<vtkIdType>(level.Colours.size()), rng))
      {
        if (this->GetAbortExecute())
        {
          output->Initialize();
          return 1;
        }
        const std::vector<vtkIdType>& members = level.Colours[c];
        vtkSMPTools::For(0, static_cast<vtkIdType>(members.size()),
          [&](vtkIdType first, vtkIdType last)
          {
            Scratch& local = scratch.Local();
            for (vtkIdType m = first; m < last; ++m)
            {
              if (this->CandidateMode == Exhaustive)
              {
                VisitExhaustive(level, sample, members[m], coordinates, local);
              }
              else
              {
                Visit(
                  level, sample, members[m], k, this->FLANNNeighbours, params, coordinates, local);
              }
            }
          });
      }
    }
  }

  // Metrics on the finest level (all vertices, local = mesh ids).
  const auto measureStarted = std::chrono::steady_clock::now();
  const std::clock_t measureCPUStarted = std::clock(); // the process's, all threads
  const Level& finest = levels[nl - 1];
  vtkIdType pairs = 0, coherent = 0;
  for (vtkIdType i = 0; i < nv; ++i)
  {
    for (vtkIdType j = finest.Start[i]; j < finest.Start[i + 1]; ++j)
    {
      const vtkIdType nb = finest.Neighbours[j];
      double dx = coordinates[2 * nb] - coordinates[2 * i] - finest.Offsets[2 * j];
      double dy = coordinates[2 * nb + 1] - coordinates[2 * i + 1] - finest.Offsets[2 * j + 1];
      dx -= width * std::round(dx / width);
      dy -= height * std::round(dy / height);
      coherent += (std::abs(dx) <= 0.5 && std::abs(dy) <= 0.5) ? 1 : 0;
      ++pairs;
    }
  }
  const std::vector<double> costs = Costs(finest, sample, coordinates);
  const double meanCost = std::accumulate(costs.begin(), costs.end(), 0.0) / nv;
  const double p95 = Percentile95(costs);
  // A random assignment of the finest level, from its own generator.
  std::vector<double> random(2 * static_cast<size_t>(nv));
  {
    std::mt19937_64 randomRng(this->Seed ^ 0x9e3779b97f4a7c15ULL);
    for (vtkIdType i = 0; i < nv; ++i)
    {
      random[2 * i] = WrapCoordinate(Uniform(randomRng) * width, width);
      random[2 * i + 1] = WrapCoordinate(Uniform(randomRng) * height, height);
    }
  }
  const std::vector<double> randomCosts = Costs(finest, sample, random);
  // The sample's own error and histogram.
  std::vector<double> sampleErrors =
    SampleErrors(finest, sample, this->NeighbourhoodRadius, this->KCoherence);
  sampleErrors.erase(std::remove_if(sampleErrors.begin(), sampleErrors.end(),
                       [](double x) { return std::isnan(x); }),
    sampleErrors.end());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double sampleMean = sampleErrors.empty()
    ? nan
    : std::accumulate(sampleErrors.begin(), sampleErrors.end(), 0.0) / sampleErrors.size();
  const double sampleP95 = sampleErrors.empty() ? nan : Percentile95(sampleErrors);
  std::vector<double> sampleHistogram(nt, 0.0);
  for (int q = 0; q < width * height; ++q)
  {
    sampleHistogram[sample.Labels[q]] += 1.0 / (width * height);
  }
  vtkIdType searches = 0, identical = 0, equalDistance = 0;
  double searchSeconds = 0.0, linearSeconds = 0.0;
  for (Scratch& local : scratch)
  {
    searches += local.Searches;
    identical += local.Identical;
    equalDistance += local.EqualDistance;
    searchSeconds += local.SearchSeconds;
    linearSeconds += local.LinearSeconds;
  }
  const double measureSeconds = vtkBTFMetrics::SecondsSince(measureStarted);
  const double measureCPUSeconds =
    static_cast<double>(std::clock() - measureCPUStarted) / CLOCKS_PER_SEC;

  // Outputs.
  vtkNew<vtkDoubleArray> sampleCoordinates;
  sampleCoordinates->SetName(SAMPLE_COORDINATES());
  sampleCoordinates->SetNumberOfComponents(2);
  sampleCoordinates->SetNumberOfTuples(nv);
  std::copy(coordinates.begin(), coordinates.end(), sampleCoordinates->GetPointer(0));
  vtkNew<vtkIntArray> textonLabels;
  textonLabels->SetName(TEXTON_LABELS());
  textonLabels->SetNumberOfTuples(nv);
  vtkNew<vtkFloatArray> geometry;
  geometry->SetName(GEOMETRY_MAPS());
  geometry->SetNumberOfComponents(channels * terms);
  geometry->SetNumberOfTuples(nv);
  vtkNew<vtkDoubleArray> errors;
  errors->SetName(NEIGHBOURHOOD_ERROR());
  errors->SetNumberOfTuples(nv);
  std::copy(costs.begin(), costs.end(), errors->GetPointer(0));
  std::vector<const float*> maps(channels);
  for (int c = 0; c < channels; ++c)
  {
    maps[c] = model->GetGeometryMaps(c)->GetPointer(0);
  }
  float* g = geometry->GetPointer(0);
  for (vtkIdType i = 0; i < nv; ++i)
  {
    const double x = coordinates[2 * i];
    const double y = coordinates[2 * i + 1];
    textonLabels->SetValue(i, sample.Label(x, y));
    const double fx = std::floor(x);
    const double fy = std::floor(y);
    const double wx = x - fx;
    const double wy = y - fy;
    const int x0 = WrapIndex(static_cast<long long>(fx), width);
    const int y0 = WrapIndex(static_cast<long long>(fy), height);
    const int x1 = (x0 + 1) % width;
    const int y1 = (y0 + 1) % height;
    const vtkIdType t00 = x0 + static_cast<vtkIdType>(width) * y0;
    const vtkIdType t10 = x1 + static_cast<vtkIdType>(width) * y0;
    const vtkIdType t01 = x0 + static_cast<vtkIdType>(width) * y1;
    const vtkIdType t11 = x1 + static_cast<vtkIdType>(width) * y1;
    for (int c = 0; c < channels; ++c)
    {
      for (int t = 0; t < terms; ++t)
      {
        const double value = (1.0 - wy) *
            ((1.0 - wx) * maps[c][t00 * modelTerms + t] + wx * maps[c][t10 * modelTerms + t]) +
          wy * ((1.0 - wx) * maps[c][t01 * modelTerms + t] + wx * maps[c][t11 * modelTerms + t]);
        g[static_cast<size_t>(i) * channels * terms + c * terms + t] = static_cast<float>(value);
      }
    }
  }
  output->ShallowCopy(mesh);
  output->GetPointData()->AddArray(sampleCoordinates);
  output->GetPointData()->AddArray(textonLabels);
  output->GetPointData()->AddArray(geometry);
  output->GetPointData()->AddArray(errors);

  vtkFieldData* fd = output->GetFieldData();
  auto addValue = [fd](const char* name, double value) { vtkBTFMetrics::Add(fd, name, value); };
  addValue(NEIGHBOURHOOD_ERROR_MEAN(), meanCost);
  addValue(NEIGHBOURHOOD_ERROR_P95(), p95);
  addValue(COHERENCE(), pairs > 0 ? static_cast<double>(coherent) / pairs : 0.0);
  addValue(SAMPLE_ERROR_MEAN(), sampleMean);
  addValue(SAMPLE_ERROR_P95(), sampleP95);
  addValue(RANDOM_ERROR_MEAN(),
    std::accumulate(randomCosts.begin(), randomCosts.end(), 0.0) / static_cast<double>(nv));
  addValue(RANDOM_ERROR_P95(), Percentile95(randomCosts));
  addValue(HISTOGRAM_CHI_SQUARED(), ChiSquared(Histogram(sample, coordinates), sampleHistogram));
  addValue(RANDOM_HISTOGRAM_CHI_SQUARED(), ChiSquared(Histogram(sample, random), sampleHistogram));
  {
    vtkNew<vtkIdTypeArray> count;
    count->SetName(SEARCHES());
    count->InsertNextValue(searches);
    output->GetFieldData()->AddArray(count);
  }
  addValue(SEARCH_SECONDS(), searchSeconds);
  if (this->CompareSearch)
  {
    addValue(LINEAR_SEARCH_SECONDS(), linearSeconds);
    addValue(
      SEARCH_IDENTICAL_SHARE(), searches > 0 ? static_cast<double>(identical) / searches : nan);
    addValue(SEARCH_EQUAL_DISTANCE_SHARE(),
      searches > 0 ? static_cast<double>(equalDistance) / searches : nan);
  }
  vtkNew<vtkIdTypeArray> sizes;
  sizes->SetName(LEVEL_SIZES());
  sizes->SetNumberOfComponents(nl);
  sizes->SetNumberOfTuples(1);
  for (int l = 0; l < nl; ++l)
  {
    sizes->SetComponent(0, l, static_cast<double>(levels[l].Vertices.size()));
  }
  output->GetFieldData()->AddArray(sizes);
  for (const char* name : { LEVELS(), PASSES(), EMBEDDING_SIZE() })
  {
    vtkNew<vtkIntArray> array;
    array->SetName(name);
    array->InsertNextValue(
      name == LEVELS() ? nl : (name == PASSES() ? this->NumberOfPasses : sample.EmbeddingSize));
    output->GetFieldData()->AddArray(array);
  }
  addValue(MEASURE_SECONDS(), measureSeconds);
  addValue(MEASURE_CPU_SECONDS(), measureCPUSeconds);
  addValue(SAMPLE_SECONDS(), samplePartSeconds);
  addValue(SECONDS(), vtkBTFMetrics::SecondsSince(started));
  this->UpdateProgress(1.0);
  return 1;
}
