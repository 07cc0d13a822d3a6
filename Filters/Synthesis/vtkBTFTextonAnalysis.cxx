#include "vtkBTFTextonAnalysis.h"

#include "vtkBTFFilterBank.h"
#include "vtkBTFFlannL2.h"
#include "vtkBTFModel.h"
#include "vtkBTFModelAlgorithm.h"
#include "vtkBTFSample.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <flann/flann.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkBTFTextonAnalysis);

namespace
{
using vtkbtf::synthesis::SquaredDistance;
using vtkbtf::synthesis::VectorizedL2;
using FlannIndex = flann::Index<VectorizedL2>;

// A uniform double in [0, 1) from 53 bits of the generator.
double Uniform(std::mt19937_64& rng)
{
  return static_cast<double>(rng() >> 11) * (1.0 / 9007199254740992.0);
}

// A bound test passes when the distance is below this share of the bound:
// a margin far above the float rounding of the distances, so that a test
// never skips a computation whose result could have mattered.
constexpr double BoundMargin = 0.999;

// Per point, the Lloyd iterations' state (Elkan 2003, Hamerly 2010): its
// label, an upper bound on its distance to the labelled centre, for each
// centre c a lower bound on its distance to c, and a lower bound on its
// distance to every centre but its own (distances, not squared). The
// bounds are stored against the centres' drifts so far, so that they move
// with the centres without being touched (see CenterSearch).
struct Assignment
{
  Assignment(vtkIdType n, int k)
    : Centers(k)
    , Labels(n, -1)
    , Upper(n, VTK_DOUBLE_MAX)
    , Lower(static_cast<size_t>(n) * k, 0.0)
    , Others(n, -VTK_DOUBLE_MAX)
  {
  }
  double* LowerOf(vtkIdType i)
  {
    return this->Lower.data() + static_cast<size_t>(i) * this->Centers;
  }
  int Centers;
  std::vector<int> Labels;
  std::vector<double> Upper;  // the bound less the drift of its centre so far
  std::vector<double> Lower;  // point i's bound for c at i k + c, plus c's drift so far
  std::vector<double> Others; // the bound plus the sum of the largest drifts so far
};

// k-means++ seeding: k seeds drawn from rng (see the class description),
// and the exact assignment of every point to its nearest seed with the
// bounds. A point whose nearest seed s lies within half the distance from
// s to a new seed is nearer to s than to the new seed (the triangle
// inequality) and is not compared with it. progress(j) is told of seed j
// now and then and stops the seeding when it returns false.
template <typename Progress>
bool SeedCenters(const float* points, vtkIdType n, int dim, int k, std::mt19937_64& rng,
  Progress&& progress, std::vector<vtkIdType>& seeds, Assignment& state)
{
  std::vector<double> nearest(n, VTK_DOUBLE_MAX); // squared distance to the nearest seed
  std::vector<double> separation;                 // new seed to each earlier one
  vtkIdType seed = std::min<vtkIdType>(n - 1, static_cast<vtkIdType>(Uniform(rng) * n));
  for (int j = 0;; ++j)
  {
    seeds.push_back(seed);
    const float* c = points + seed * dim;
    separation.resize(j);
    for (int s = 0; s < j; ++s)
    {
      separation[s] = std::sqrt(SquaredDistance(points + seeds[s] * dim, c, dim));
    }
    vtkSMPTools::For(0, n,
      [&](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType i = begin; i < end; ++i)
        {
          const int s = state.Labels[i];
          double* lower = state.LowerOf(i);
          if (s >= 0 && state.Upper[i] < BoundMargin * 0.5 * separation[s])
          {
            lower[j] = separation[s] - state.Upper[i];
            continue;
          }
          const double d = SquaredDistance(points + i * dim, c, dim);
          lower[j] = std::sqrt(d);
          if (d < nearest[i])
          {
            nearest[i] = d;
            state.Upper[i] = lower[j];
            state.Labels[i] = j;
          }
        }
      });
    if (j + 1 == k)
    {
      return true;
    }
    if (j % 8 == 0 && !progress(j))
    {
      return false;
    }
    double total = 0.0;
    for (double d : nearest)
    {
      total += d;
    }
    if (total > 0.0)
    {
      const double r = Uniform(rng) * total;
      double sum = 0.0;
      seed = -1;
      for (vtkIdType i = 0; i < n; ++i)
      {
        if (nearest[i] > 0.0)
        {
          seed = i;
          sum += nearest[i];
          if (r < sum)
          {
            break;
          }
        }
      }
    }
    else
    {
      // Every point sits on a centre: any point will do.
      seed = std::min<vtkIdType>(n - 1, static_cast<vtkIdType>(Uniform(rng) * n));
    }
  }
}

// The sums of the points of each centre and their counts, for the means:
// from scratch without previous labels, otherwise moving only the points
// whose label changed from previous (the sums of the others stand). The
// additions are in point order whatever the threads, so the sums are
// deterministic, though moved sums are not rounded as sums from scratch
// would be.
void SumCenters(const float* points, vtkIdType n, int dim, int k, const std::vector<int>& labels,
  const std::vector<int>* previous, std::vector<vtkIdType>& counts, std::vector<double>& sums)
{
  std::vector<vtkIdType> moved;
  if (!previous)
  {
    counts.assign(k, 0);
    sums.assign(static_cast<size_t>(k) * dim, 0.0);
  }
  for (vtkIdType i = 0; i < n; ++i)
  {
    if (!previous || (*previous)[i] != labels[i])
    {
      moved.push_back(i);
      ++counts[labels[i]];
      if (previous)
      {
        --counts[(*previous)[i]];
      }
    }
  }
  auto move = [&](vtkIdType begin, vtkIdType end)
  {
    for (vtkIdType i : moved)
    {
      const float* p = points + i * dim;
      double* to = sums.data() + static_cast<size_t>(labels[i]) * dim;
      for (vtkIdType d = begin; d < end; ++d)
      {
        to[d] += p[d];
      }
      if (previous)
      {
        double* from = sums.data() + static_cast<size_t>((*previous)[i]) * dim;
        for (vtkIdType d = begin; d < end; ++d)
        {
          from[d] -= p[d];
        }
      }
    }
  };
  // The few points that move in the later iterations are not worth the
  // threads' start and idle spinning.
  if (static_cast<double>(moved.size()) * dim < 4.0e6)
  {
    move(0, dim);
  }
  else
  {
    vtkSMPTools::For(0, dim, move);
  }
  // An emptied centre's sums are 0, not the rounding left by the moves.
  for (int j = 0; j < k; ++j)
  {
    if (counts[j] == 0)
    {
      std::fill_n(sums.begin() + static_cast<size_t>(j) * dim, dim, 0.0);
    }
  }
}

// Centres with points to the means of their points.
void UpdateCenters(const std::vector<vtkIdType>& counts, const std::vector<double>& sums, int dim,
  std::vector<double>& centers)
{
  for (size_t j = 0; j < counts.size(); ++j)
  {
    if (counts[j] > 0)
    {
      for (size_t d = j * dim; d < (j + 1) * dim; ++d)
      {
        centers[d] = sums[d] / static_cast<double>(counts[j]);
      }
    }
  }
}

// Empty centres re-seeded at the points farthest from their own centres.
void ReseedEmpty(const float* points, vtkIdType n, int dim, const std::vector<int>& labels,
  const std::vector<vtkIdType>& counts, std::vector<double>& centers)
{
  std::vector<double> distance;
  std::vector<bool> taken;
  for (size_t j = 0; j < counts.size(); ++j)
  {
    if (counts[j] > 0)
    {
      continue;
    }
    if (distance.empty())
    {
      distance.resize(n);
      taken.assign(n, false);
      vtkSMPTools::For(0, n,
        [&](vtkIdType begin, vtkIdType end)
        {
          for (vtkIdType i = begin; i < end; ++i)
          {
            distance[i] = SquaredDistance(
              points + i * dim, centers.data() + static_cast<size_t>(labels[i]) * dim, dim);
          }
        });
    }
    vtkIdType farthest = -1;
    for (vtkIdType i = 0; i < n; ++i)
    {
      if (!taken[i] && (farthest < 0 || distance[i] > distance[farthest]))
      {
        farthest = i;
      }
    }
    taken[farthest] = true;
    std::copy(points + farthest * dim, points + (farthest + 1) * dim, centers.begin() + j * dim);
  }
}

// The assignment step: the nearest centre through a FLANN index over the
// centres, searched only for the points whose bounds do not settle it.
class CenterSearch
{
public:
  CenterSearch(int method, int checks, int trees, int branching)
    : Method(method)
    , Trees(trees)
    , Branching(branching)
    , Params(checks)
  {
    this->Params.cores = 1;
  }

  // The centres, k of dim values (float copies, the ones the distances
  // are measured to); how far each has moved since the first call, and the
  // sum of the largest moves; half the distances between any two, and of
  // each to its nearest other one. A bound b on a distance to centre c
  // stored as b - Drift[c] (an upper one, read plus Drift[c]) or as
  // b + Drift[c] (a lower one, read minus Drift[c]) stays a bound as c
  // moves; a lower bound on the distance to any centre, with LargestDrifts.
  void SetCenters(const std::vector<double>& centers, int k, int dim)
  {
    std::vector<float> previous(centers.begin(), centers.end());
    previous.swap(this->Centers);
    this->Dimension = dim;
    this->Drift.resize(k, 0.0);
    if (previous.size() == this->Centers.size())
    {
      double largest = 0.0;
      for (int c = 0; c < k; ++c)
      {
        const double drift = std::sqrt(
          SquaredDistance(previous.data() + static_cast<size_t>(c) * dim, this->Center(c), dim));
        this->Drift[c] += drift;
        largest = std::max(largest, drift);
      }
      this->LargestDrifts += largest;
    }
    this->HalfSeparation.assign(k, VTK_DOUBLE_MAX);
    this->HalfDistances.assign(static_cast<size_t>(k) * k, 0.0);
    for (int a = 0; a < k; ++a)
    {
      for (int b = a + 1; b < k; ++b)
      {
        const double d = 0.5 * std::sqrt(SquaredDistance(this->Center(a), this->Center(b), dim));
        this->HalfDistances[a * k + b] = this->HalfDistances[b * k + a] = d;
        this->HalfSeparation[a] = std::min(this->HalfSeparation[a], d);
        this->HalfSeparation[b] = std::min(this->HalfSeparation[b], d);
      }
    }
  }

  // Index the centres; FLANN's std::rand is seeded first.
  void BuildIndex(unsigned int seed)
  {
    this->Index.reset();
    flann::Matrix<float> dataset(
      this->Centers.data(), this->Centers.size() / this->Dimension, this->Dimension);
    flann::seed_random(seed);
    if (this->Method == vtkBTFTextonAnalysis::KDTreeForest)
    {
      this->Index.reset(new FlannIndex(dataset, flann::KDTreeIndexParams(this->Trees)));
    }
    else
    {
      this->Index.reset(new FlannIndex(
        dataset, flann::KMeansIndexParams(this->Branching, 11, flann::FLANN_CENTERS_KMEANSPP)));
    }
    this->Index->buildIndex();
  }

  // Points [begin, end) after the last SetCenters: a point keeps its
  // centre a when its distance to a (the upper bound first, then the exact
  // distance) is below its lower bound for all other centres or half the
  // distance from a to the nearest other centre, or else, for every other
  // centre c, below its lower bound for c or half the distance from a to c
  // (Elkan 2003, lemma 1: c is not nearer). With the exact search
  // (Linear), the distances to the other centres c are computed (Elkan's
  // algorithm), the point moving to each strictly nearer one in turn: the
  // exact nearest centre. Otherwise own gets, for each point that needs a
  // search in the index, its squared distance to a (-1 for the others).
  // Returns the points compared with another centre or left for the
  // search.
  vtkIdType Settle(
    const float* points, vtkIdType begin, vtkIdType end, Assignment& state, float* own) const
  {
    const int dim = this->Dimension;
    const int k = static_cast<int>(this->Drift.size());
    const bool exact = this->Method == vtkBTFTextonAnalysis::Linear;
    vtkIdType searches = 0;
    for (vtkIdType i = begin; i < end; ++i)
    {
      own[i] = -1.0f;
      int a = state.Labels[i];
      double upper = state.Upper[i] + this->Drift[a];
      if (upper <
        BoundMargin * std::max(state.Others[i] - this->LargestDrifts, this->HalfSeparation[a]))
      {
        continue;
      }
      const float* p = points + i * dim;
      double* lower = state.LowerOf(i);
      bool tight = false, searched = false;
      for (int c = 0; c < k && upper >= BoundMargin * this->HalfSeparation[a]; ++c)
      {
        const double bound = BoundMargin *
          std::max(lower[c] - this->Drift[c], this->HalfDistances[static_cast<size_t>(a) * k + c]);
        if (c == a || upper < bound)
        {
          continue;
        }
        if (!tight)
        {
          const double d = SquaredDistance(p, this->Center(a), dim);
          upper = std::sqrt(d);
          tight = true;
          if (upper < bound)
          {
            continue;
          }
          if (!exact)
          {
            own[i] = static_cast<float>(d);
            searched = true;
            break;
          }
        }
        searched = true;
        const double distance = std::sqrt(SquaredDistance(p, this->Center(c), dim));
        lower[c] = distance + this->Drift[c];
        if (distance < upper)
        {
          lower[a] = upper + this->Drift[a];
          a = c;
          upper = distance;
        }
      }
      state.Labels[i] = a;
      state.Upper[i] = upper - this->Drift[a];
      state.Others[i] = -VTK_DOUBLE_MAX;
      if (own[i] < 0.0f)
      {
        double others = VTK_DOUBLE_MAX;
        for (int c = 0; c < k; ++c)
        {
          if (c != a)
          {
            others = std::min(others, lower[c] - this->Drift[c]);
          }
        }
        state.Others[i] = others + this->LargestDrifts;
      }
      searches += searched;
    }
    return searches;
  }

  // The points of [begin, end) that Settle left (own[i] >= 0) searched in
  // the index (an approximate method): a point moves only to a strictly
  // nearer centre than its own, so that no assignment raises a point's
  // distance whatever the search's approximation. The lower bounds get
  // the distances to the centre found and to the point's former centre,
  // and otherwise follow from the triangle inequality where that is
  // tighter.
  void Search(
    const float* points, vtkIdType begin, vtkIdType end, Assignment& state, const float* own) const
  {
    const int dim = this->Dimension;
    const int k = static_cast<int>(this->Drift.size());
    std::vector<vtkIdType> searched;
    for (vtkIdType i = begin; i < end; ++i)
    {
      if (own[i] >= 0.0f)
      {
        searched.push_back(i);
      }
    }
    const size_t count = searched.size();
    if (count == 0)
    {
      return;
    }
    std::vector<float> queries(count * dim);
    for (size_t j = 0; j < count; ++j)
    {
      std::copy(
        points + searched[j] * dim, points + (searched[j] + 1) * dim, queries.begin() + j * dim);
    }
    std::vector<size_t> found(count);
    std::vector<float> distances(count);
    flann::Matrix<float> queryMatrix(queries.data(), count, dim);
    flann::Matrix<size_t> indexMatrix(found.data(), count, 1);
    flann::Matrix<float> distanceMatrix(distances.data(), count, 1);
    this->Index->knnSearch(queryMatrix, indexMatrix, distanceMatrix, 1, this->Params);
    for (size_t j = 0; j < count; ++j)
    {
      const vtkIdType i = searched[j];
      const int previous = state.Labels[i];
      double* lower = state.LowerOf(i);
      double upper = std::sqrt(static_cast<double>(own[i]));
      if (distances[j] < own[i])
      {
        state.Labels[i] = static_cast<int>(found[j]);
        upper = std::sqrt(static_cast<double>(distances[j]));
      }
      const int a = state.Labels[i];
      state.Upper[i] = upper - this->Drift[a];
      const double* half = this->HalfDistances.data() + static_cast<size_t>(a) * k;
      for (int c = 0; c < k; ++c)
      {
        lower[c] = std::max(lower[c], 2.0 * half[c] - upper + this->Drift[c]);
      }
      lower[found[j]] = std::sqrt(static_cast<double>(distances[j])) + this->Drift[found[j]];
      lower[previous] = std::sqrt(static_cast<double>(own[i])) + this->Drift[previous];
    }
  }

private:
  const float* Center(int c) const
  {
    return this->Centers.data() + static_cast<size_t>(c) * this->Dimension;
  }

  int Method;
  int Trees;
  int Branching;
  int Dimension = 0;
  flann::SearchParams Params;
  std::vector<float> Centers;
  std::vector<double> Drift; // per centre, since the first SetCenters
  double LargestDrifts = 0.0;
  std::vector<double> HalfSeparation;
  std::vector<double> HalfDistances;
  std::unique_ptr<FlannIndex> Index;
};

// Farthest-point sampling of count images in (view, light) space.
std::vector<vtkIdType> SelectImages(vtkDataArray* views, vtkDataArray* lights, int count)
{
  const vtkIdType m = views->GetNumberOfTuples();
  std::vector<double> directions(6 * m);
  for (vtkIdType k = 0; k < m; ++k)
  {
    views->GetTuple(k, &directions[6 * k]);
    lights->GetTuple(k, &directions[6 * k + 3]);
  }
  std::vector<vtkIdType> chosen;
  vtkIdType first = 0;
  for (vtkIdType k = 1; k < m; ++k)
  {
    if (directions[6 * k + 2] + directions[6 * k + 5] >
      directions[6 * first + 2] + directions[6 * first + 5])
    {
      first = k;
    }
  }
  std::vector<double> nearest(m, VTK_DOUBLE_MAX);
  vtkIdType next = first;
  while (static_cast<int>(chosen.size()) < count)
  {
    chosen.push_back(next);
    vtkIdType farthest = -1;
    for (vtkIdType k = 0; k < m; ++k)
    {
      double d = 0.0;
      for (int j = 0; j < 6; ++j)
      {
        const double t = directions[6 * k + j] - directions[6 * next + j];
        d += t * t;
      }
      nearest[k] = std::min(nearest[k], d);
      if (farthest < 0 || nearest[k] > nearest[farthest])
      {
        farthest = k;
      }
    }
    next = farthest;
  }
  return chosen;
}

template <typename T>
vtkSmartPointer<T> NamedArray(const char* name, int components, vtkIdType tuples)
{
  auto array = vtkSmartPointer<T>::New();
  array->SetName(name);
  array->SetNumberOfComponents(components);
  array->SetNumberOfTuples(tuples);
  return array;
}
}

//------------------------------------------------------------------------------
vtkBTFTextonAnalysis::vtkBTFTextonAnalysis() = default;

//------------------------------------------------------------------------------
int vtkBTFTextonAnalysis::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataObject");
  return 1;
}

//------------------------------------------------------------------------------
int vtkBTFTextonAnalysis::RequestInformation(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  // A sample announces its extent; a model's size is known with its data,
  // and RequestData sets the extent.
  if (inInfo && inInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    int extent[6];
    inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent);
    extent[4] = extent[5] = 0;
    outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  }
  else
  {
    outInfo->Remove(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT());
  }
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, VTK_INT, 1);
  return 1;
}

//------------------------------------------------------------------------------
int vtkBTFTextonAnalysis::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  if (!inInfo)
  {
    return 1;
  }
  if (this->NumberOfTerms > 0)
  {
    inInfo->Set(vtkBTFModelAlgorithm::REQUESTED_TERMS(), this->NumberOfTerms);
  }
  else
  {
    inInfo->Remove(vtkBTFModelAlgorithm::REQUESTED_TERMS());
  }
  if (inInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(),
      inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()), 6);
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkBTFTextonAnalysis::ClusterPoints(
  vtkFloatArray* points, vtkIntArray* labels, vtkDoubleArray* centers)
{
  bool aborted = false;
  return this->Cluster(points, labels, centers, 0.0, aborted);
}

//------------------------------------------------------------------------------
int vtkBTFTextonAnalysis::Cluster(vtkFloatArray* pointsArray, vtkIntArray* labelsArray,
  vtkDoubleArray* centersArray, double progressBegin, bool& aborted)
{
  aborted = false;
  this->Converged = false;
  this->SearchShare = 0.0;
  if (!pointsArray || !labelsArray || !centersArray)
  {
    vtkErrorMacro(<< "clustering needs a points, a labels and a centres array");
    return -1;
  }
  const vtkIdType n = pointsArray->GetNumberOfTuples();
  const int dim = pointsArray->GetNumberOfComponents();
  const int k = this->NumberOfTextons;
  if (n < 1)
  {
    vtkErrorMacro(<< "there are no points to cluster");
    return -1;
  }
  if (k < 1 || k > n)
  {
    vtkErrorMacro(<< "NumberOfTextons must be between 1 and the number of texels (" << n
                  << "), not " << k);
    return -1;
  }
  if (!(this->ConvergenceShare >= 0.0 && this->ConvergenceShare < 1.0))
  {
    vtkErrorMacro(<< "ConvergenceShare " << this->ConvergenceShare << " must be in [0, 1)");
    return -1;
  }
  if (this->MaximumIterations < 0 || this->Checks < 1 || this->Trees < 1 || this->Branching < 2)
  {
    vtkErrorMacro(<< "invalid K-means parameters: MaximumIterations " << this->MaximumIterations
                  << " (at least 0), Checks " << this->Checks << " (at least 1), Trees "
                  << this->Trees << " (at least 1), Branching " << this->Branching
                  << " (at least 2)");
    return -1;
  }
  const float* points = pointsArray->GetPointer(0);
  for (vtkIdType i = 0; i < n * dim; ++i)
  {
    if (!std::isfinite(points[i]))
    {
      vtkErrorMacro(<< "point " << i / dim << " has a non-finite value (component " << i % dim
                    << ")");
      return -1;
    }
  }
  const double progressSpan = 1.0 - progressBegin;
  auto progress = [&](double done)
  {
    this->UpdateProgress(progressBegin + progressSpan * done);
    aborted = this->GetAbortExecute() != 0;
    return !aborted;
  };

  try
  {
    // k-means++ seeding, which also assigns every point to its nearest seed.
    std::mt19937_64 rng(this->Seed);
    std::vector<vtkIdType> seeds;
    Assignment state(n, k);
    if (!SeedCenters(
          points, n, dim, k, rng, [&](int j) { return progress(0.1 * j / k); }, seeds, state))
    {
      return -1;
    }
    std::vector<double> centers(static_cast<size_t>(k) * dim);
    for (int j = 0; j < k; ++j)
    {
      std::copy(points + seeds[j] * dim, points + (seeds[j] + 1) * dim,
        centers.begin() + static_cast<size_t>(j) * dim);
    }

    // Lloyd iterations. Converged when an assignment changes at most
    // ConvergenceShare of the labels.
    CenterSearch search(this->SearchMethod, this->Checks, this->Trees, this->Branching);
    search.SetCenters(centers, k, dim);
    const double stillShare = this->ConvergenceShare * static_cast<double>(n);
    std::vector<float> own(n);
    std::vector<int> previous;
    std::vector<vtkIdType> counts;
    std::vector<double> sums;
    vtkIdType searches = 0;
    int iterations = 0;
    while (iterations < this->MaximumIterations)
    {
      SumCenters(
        points, n, dim, k, state.Labels, iterations > 0 ? &previous : nullptr, counts, sums);
      UpdateCenters(counts, sums, dim, centers);
      ReseedEmpty(points, n, dim, state.Labels, counts, centers);
      ++iterations;
      if (!progress(0.1 + 0.9 * iterations / this->MaximumIterations))
      {
        return -1;
      }
      search.SetCenters(centers, k, dim);
      previous = state.Labels;
      std::atomic<vtkIdType> needed(0);
      vtkSMPTools::For(0, n, 256,
        [&](vtkIdType begin, vtkIdType end)
        { needed += search.Settle(points, begin, end, state, own.data()); });
      if (needed > 0 && this->SearchMethod != Linear)
      {
        search.BuildIndex(this->Seed + static_cast<unsigned int>(iterations));
        vtkSMPTools::For(0, n, 256,
          [&](vtkIdType begin, vtkIdType end)
          { search.Search(points, begin, end, state, own.data()); });
      }
      searches += needed;
      vtkIdType changed = 0;
      for (vtkIdType i = 0; i < n; ++i)
      {
        changed += previous[i] != state.Labels[i];
      }
      if (changed <= stillShare)
      {
        this->Converged = true;
        break;
      }
    }

    this->SearchShare =
      iterations > 0 ? static_cast<double>(searches) / (static_cast<double>(n) * iterations) : 0.0;
    labelsArray->SetNumberOfComponents(1);
    labelsArray->SetNumberOfTuples(n);
    std::copy(state.Labels.begin(), state.Labels.end(), labelsArray->GetPointer(0));
    centersArray->SetNumberOfComponents(dim);
    centersArray->SetNumberOfTuples(k);
    std::copy(centers.begin(), centers.end(), centersArray->GetPointer(0));
    return iterations;
  }
  catch (const std::bad_alloc&)
  {
    // The bounds alone take n k doubles.
    vtkErrorMacro(<< "out of memory clustering " << n << " vectors of " << dim << " values into "
                  << k << " textons (" << static_cast<double>(n) * k * sizeof(double)
                  << " bytes of distance bounds, beside the search's)");
    return -1;
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< "the k-means failed: " << e.what());
    return -1;
  }
}

//------------------------------------------------------------------------------
int vtkBTFTextonAnalysis::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataObject* input = vtkDataObject::GetData(inputVector[0]);
  vtkImageData* output = vtkImageData::GetData(outputVector);
  auto* model = vtkBTFModel::SafeDownCast(input);
  auto* sample = vtkImageData::SafeDownCast(input);
  if (!model && !sample)
  {
    vtkErrorMacro(<< "the input must be a BTF model (vtkBTFModel) or a BTF sample (vtkImageData), "
                  << "not " << (input ? input->GetClassName() : "nothing"));
    return 0;
  }
  if (this->NumberOfTextons < 1)
  {
    vtkErrorMacro(<< "NumberOfTextons must be at least 1, not " << this->NumberOfTextons);
    return 0;
  }

  // The image stack: its size and a way to read image s.
  int width = 0, height = 0, images = 0;
  double origin[3] = { 0.0, 0.0, 0.0 }, spacing[3] = { 1.0, 1.0, 1.0 };
  std::vector<vtkIdType> selected;
  const float* data = nullptr;
  std::vector<const float*> maps;
  int terms = 0, stride = 0;
  if (model)
  {
    if (model->GetNumberOfChannels() < 1 || model->GetNumberOfTerms() < 1)
    {
      vtkErrorMacro(<< "the input model is empty");
      return 0;
    }
    if (this->NumberOfTerms < 0 || this->NumberOfTerms > model->GetNumberOfTerms())
    {
      vtkErrorMacro(<< "NumberOfTerms is " << this->NumberOfTerms << " but the model has "
                    << model->GetNumberOfTerms() << " terms per channel");
      return 0;
    }
    width = model->GetWidth();
    height = model->GetHeight();
    terms = this->NumberOfTerms > 0 ? this->NumberOfTerms : model->GetNumberOfTerms();
    stride = model->GetNumberOfTerms();
    for (int c = 0; c < model->GetNumberOfChannels(); ++c)
    {
      maps.push_back(model->GetGeometryMaps(c)->GetPointer(0));
    }
    images = terms * model->GetNumberOfChannels();
  }
  else
  {
    const std::string problem = vtkBTFSample::Validate(sample);
    if (!problem.empty())
    {
      vtkErrorMacro(<< "invalid BTF sample: " << problem);
      return 0;
    }
    const int* dims = sample->GetDimensions();
    width = dims[0];
    height = dims[1];
    if (this->NumberOfSelectedImages < 1 || this->NumberOfSelectedImages > dims[2])
    {
      vtkErrorMacro(<< "NumberOfSelectedImages must be between 1 and the sample's " << dims[2]
                    << " images, not " << this->NumberOfSelectedImages);
      return 0;
    }
    vtkFieldData* fd = sample->GetFieldData();
    selected = SelectImages(fd->GetArray(vtkBTFSample::VIEW_DIRECTIONS()),
      fd->GetArray(vtkBTFSample::LIGHT_DIRECTIONS()), this->NumberOfSelectedImages);
    data = vtkBTFSample::GetBTFArray(sample)->GetPointer(0);
    images = 3 * this->NumberOfSelectedImages;
    sample->GetOrigin(origin);
    sample->GetSpacing(spacing);
    origin[2] = 0.0;
  }
  const vtkIdType texels = static_cast<vtkIdType>(width) * height;
  if (this->NumberOfTextons > texels)
  {
    vtkErrorMacro(<< "NumberOfTextons (" << this->NumberOfTextons
                  << ") exceeds the number of texels (" << texels << ")");
    return 0;
  }
  auto readImage = [&](int s, double* out)
  {
    if (model)
    {
      const float* g = maps[s / terms];
      const int i = s % terms;
      for (vtkIdType t = 0; t < texels; ++t)
      {
        out[t] = g[t * stride + i];
      }
    }
    else
    {
      const float* image = data + 3 * texels * selected[s / 3];
      const int c = s % 3;
      for (vtkIdType t = 0; t < texels; ++t)
      {
        out[t] = image[3 * t + c];
      }
    }
  };

  // Appearance vectors: the stack through the filter bank.
  const int filters = vtkBTFFilterBank::GetNumberOfFilters();
  const vtkIdType dim = static_cast<vtkIdType>(filters) * images;
  if (dim > VTK_INT_MAX || static_cast<double>(dim) * texels > static_cast<double>(VTK_ID_MAX))
  {
    vtkErrorMacro(<< "the appearance vectors (" << texels << " x " << dim
                  << " values) are too large");
    return 0;
  }
  vtkNew<vtkFloatArray> vectors;
  vectors->SetNumberOfComponents(static_cast<int>(dim));
  if (!vectors->Allocate(texels * dim))
  {
    vtkErrorMacro(<< "cannot allocate the appearance vectors (" << texels << " x " << dim
                  << " floats)");
    return 0;
  }
  vectors->SetNumberOfTuples(texels);
  float* v = vectors->GetPointer(0);
  const vtkBTFFilterBank::Plan plan(width, height);
  const double filterShare = 0.25;
  const int batch = 16;
  for (int first = 0; first < images; first += batch)
  {
    vtkSMPTools::For(first, std::min(images, first + batch),
      [&](vtkIdType begin, vtkIdType end)
      {
        std::vector<double> image(texels);
        for (vtkIdType s = begin; s < end; ++s)
        {
          readImage(static_cast<int>(s), image.data());
          plan.Filter(image.data(), v + filters * s, dim);
        }
      });
    this->UpdateProgress(filterShare * std::min(images, first + batch) / images);
    if (this->GetAbortExecute())
    {
      return 1;
    }
  }

  // Textons.
  vtkNew<vtkIntArray> labels;
  labels->SetName(TEXTON_LABELS());
  auto centers = NamedArray<vtkDoubleArray>(TEXTON_CENTERS(), 1, 0);
  bool aborted = false;
  const int iterations = this->Cluster(vectors, labels, centers, filterShare, aborted);
  if (aborted)
  {
    return 1;
  }
  if (iterations < 0)
  {
    return 0;
  }
  const int k = this->NumberOfTextons;
  const double* t = centers->GetPointer(0);

  // M, the counts and the quantization error.
  auto dots = NamedArray<vtkDoubleArray>(TEXTON_DOT_PRODUCTS(), k, k);
  for (int a = 0; a < k; ++a)
  {
    for (int b = a; b < k; ++b)
    {
      double sum = 0.0;
      for (vtkIdType d = 0; d < dim; ++d)
      {
        sum += t[a * dim + d] * t[b * dim + d];
      }
      dots->SetComponent(a, b, sum);
      dots->SetComponent(b, a, sum);
    }
  }
  auto counts = NamedArray<vtkIdTypeArray>(TEXTON_COUNTS(), 1, k);
  counts->FillValue(0);
  const int* l = labels->GetPointer(0);
  for (vtkIdType p = 0; p < texels; ++p)
  {
    counts->SetValue(l[p], counts->GetValue(l[p]) + 1);
  }
  std::vector<double> mean(dim, 0.0);
  vtkSMPTools::For(0, dim,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType p = 0; p < texels; ++p)
      {
        for (vtkIdType d = begin; d < end; ++d)
        {
          mean[d] += v[p * dim + d];
        }
      }
      for (vtkIdType d = begin; d < end; ++d)
      {
        mean[d] /= static_cast<double>(texels);
      }
    });
  std::vector<double> error(texels), spread(texels);
  vtkSMPTools::For(0, texels,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType p = begin; p < end; ++p)
      {
        const float* vp = v + p * dim;
        error[p] = SquaredDistance(vp, t + l[p] * dim, static_cast<int>(dim));
        spread[p] = SquaredDistance(vp, mean.data(), static_cast<int>(dim));
      }
    });
  double errorSum = 0.0, spreadSum = 0.0;
  for (vtkIdType p = 0; p < texels; ++p)
  {
    errorSum += error[p];
    spreadSum += spread[p];
  }
  const double quantization = errorSum / texels;
  const double relative = spreadSum > 0.0 ? errorSum / spreadSum : 0.0;

  output->SetExtent(0, width - 1, 0, height - 1, 0, 0);
  output->SetOrigin(origin);
  output->SetSpacing(spacing);
  output->GetPointData()->SetScalars(labels);
  vtkFieldData* fd = output->GetFieldData();
  fd->AddArray(centers);
  fd->AddArray(dots);
  fd->AddArray(counts);
  auto scalar = [fd](auto array, const char* name, double value)
  {
    array->SetName(name);
    array->SetNumberOfTuples(1);
    array->SetTuple1(0, value);
    fd->AddArray(array);
  };
  scalar(vtkSmartPointer<vtkDoubleArray>::New(), QUANTIZATION_ERROR(), quantization);
  scalar(vtkSmartPointer<vtkDoubleArray>::New(), RELATIVE_QUANTIZATION_ERROR(), relative);
  scalar(vtkSmartPointer<vtkIntArray>::New(), KMEANS_ITERATIONS(), iterations);
  scalar(vtkSmartPointer<vtkIntArray>::New(), KMEANS_CONVERGED(), this->Converged ? 1 : 0);
  scalar(vtkSmartPointer<vtkDoubleArray>::New(), KMEANS_SEARCH_SHARE(), this->SearchShare);
  if (sample)
  {
    auto selection = NamedArray<vtkIdTypeArray>(SELECTED_IMAGES(), 1, 0);
    for (vtkIdType s : selected)
    {
      selection->InsertNextValue(s);
    }
    fd->AddArray(selection);
  }
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkBTFTextonAnalysis::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfTextons: " << this->NumberOfTextons << "\n";
  os << indent << "NumberOfTerms: " << this->NumberOfTerms << "\n";
  os << indent << "NumberOfSelectedImages: " << this->NumberOfSelectedImages << "\n";
  os << indent << "Seed: " << this->Seed << "\n";
  os << indent << "MaximumIterations: " << this->MaximumIterations << "\n";
  os << indent << "ConvergenceShare: " << this->ConvergenceShare << "\n";
  os << indent << "SearchMethod: "
     << (this->SearchMethod == KMeansTree
            ? "KMeansTree"
            : (this->SearchMethod == KDTreeForest ? "KDTreeForest" : "Linear"))
     << "\n";
  os << indent << "Checks: " << this->Checks << "\n";
  os << indent << "Trees: " << this->Trees << "\n";
  os << indent << "Branching: " << this->Branching << "\n";
  os << indent << "Converged: " << this->Converged << "\n";
  os << indent << "SearchShare: " << this->SearchShare << "\n";
}
