#include "vtkBTFFactorize.h"

#include "vtkBTFModel.h"
#include "vtkBTFSample.h"
#include "vtkDataObject.h"
#include "vtkDemandDrivenPipeline.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationIntegerKey.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkSMPTools.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <new>
#include <random>
#include <sstream>
#include <stdexcept>
#include <vector>

extern "C"
{
  void dgesdd_(const char* jobz, const int* m, const int* n, double* a, const int* lda, double* s,
    double* u, const int* ldu, double* vt, const int* ldvt, double* work, const int* lwork,
    int* iwork, int* info);
  void dgeqrf_(const int* m, const int* n, double* a, const int* lda, double* tau, double* work,
    const int* lwork, int* info);
  void dorgqr_(const int* m, const int* n, const int* k, double* a, const int* lda,
    const double* tau, double* work, const int* lwork, int* info);
  void dsyevd_(const char* jobz, const char* uplo, const int* n, double* a, const int* lda,
    double* w, double* work, const int* lwork, int* iwork, const int* liwork, int* info);
}

vtkStandardNewMacro(vtkBTFFactorize);

namespace
{
using Matrix = Eigen::MatrixXd;
using Vector = Eigen::VectorXd;

// Reports the fraction of a computation done, in [0, 1]; throws Aborted
// when an observer aborted the execution.
using Progress = std::function<void(double)>;
struct Aborted
{
};

// The channels of the sample as texels x images matrices A_c: entry (x, k)
// of A_c is sum_j Weight[c][j] * BTF[k][x][j]. Blocks of images are read for
// several channels at once, so that a pass over all channels reads the
// interleaved RGB data once.
struct SampleMatrices
{
  const float* Data;
  vtkIdType Texels;
  vtkIdType Images;
  double Weight[3][3];

  // blocks[i] = columns k0 .. k0 + count - 1 of A_{first + i}, in the
  // precision of the blocks' scalar type.
  template <typename MatrixT>
  void Blocks(vtkIdType k0, vtkIdType count, int first, std::vector<MatrixT>& blocks) const
  {
    using Scalar = typename MatrixT::Scalar;
    const int channels = static_cast<int>(blocks.size());
    for (MatrixT& block : blocks)
    {
      block.resize(this->Texels, count);
    }
    // Images in parallel. A weight row of a single RGB channel (the
    // per-channel mode) is a strided copy, which vectorizes.
    vtkSMPTools::For(0, count,
      [&](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType j = begin; j < end; ++j)
        {
          const float* image = this->Data + 3 * (k0 + j) * this->Texels;
          for (int i = 0; i < channels; ++i)
          {
            const double* w = this->Weight[first + i];
            Scalar* column = blocks[i].col(j).data();
            const int nonzero = (w[0] != 0.0) + (w[1] != 0.0) + (w[2] != 0.0);
            const int only = w[0] != 0.0 ? 0 : w[1] != 0.0 ? 1 : 2;
            if (nonzero <= 1)
            {
              const double scale = w[only];
              const float* source = image + only;
              for (vtkIdType x = 0; x < this->Texels; ++x)
              {
                column[x] = static_cast<Scalar>(scale * source[3 * x]);
              }
              continue;
            }
            const double w0 = w[0], w1 = w[1], w2 = w[2];
            for (vtkIdType x = 0; x < this->Texels; ++x)
            {
              column[x] = static_cast<Scalar>(
                w0 * image[3 * x] + w1 * image[3 * x + 1] + w2 * image[3 * x + 2]);
            }
          }
        }
      });
  }

  Matrix Dense(int c) const
  {
    std::vector<Matrix> blocks(1);
    this->Blocks(0, this->Images, c, blocks);
    return std::move(blocks[0]);
  }
};

// The factors of one channel: A ~ U diag(sigma) V^T, columns sorted by
// decreasing singular value.
struct Factors
{
  Vector Sigma;
  Matrix U;
  Matrix V;
  double Energy = 0.0; // ||A||_F^2
};

// Throws unless a LAPACK routine (or its workspace query) succeeded.
void CheckInfo(const char* routine, int info)
{
  if (info != 0)
  {
    throw std::runtime_error(
      std::string("LAPACK ") + routine + " failed (info " + std::to_string(info) + ")");
  }
}

int ToInt(vtkIdType value, const char* what)
{
  if (value > VTK_INT_MAX)
  {
    throw std::runtime_error(std::string(what) + " exceeds LAPACK's 32-bit sizes");
  }
  return static_cast<int>(value);
}

Factors ExactSVD(const SampleMatrices& a, int c, int terms, const Progress& progress)
{
  Matrix dense = a.Dense(c);
  const double energy = dense.squaredNorm();
  const int m = ToInt(a.Texels, "the number of texels");
  const int n = ToInt(a.Images, "the number of images");
  const int k = std::min(m, n);
  // Operation counts: the copy m n, dgesdd about 4 m n k + 8 k^3.
  const double copy = static_cast<double>(m) * n;
  progress(copy / (copy + 4.0 * copy * k + 8.0 * std::pow(static_cast<double>(k), 3)));
  Vector sigma(k);
  Matrix u(m, k), vt(k, n);
  std::vector<int> iwork(8 * static_cast<size_t>(k));
  int info = 0, lwork = -1;
  double query = 0.0;
  dgesdd_("S", &m, &n, dense.data(), &m, sigma.data(), u.data(), &m, vt.data(), &k, &query, &lwork,
    iwork.data(), &info);
  CheckInfo("dgesdd", info);
  lwork = static_cast<int>(query);
  std::vector<double> work(static_cast<size_t>(std::max(lwork, 1)));
  dgesdd_("S", &m, &n, dense.data(), &m, sigma.data(), u.data(), &m, vt.data(), &k, work.data(),
    &lwork, iwork.data(), &info);
  CheckInfo("dgesdd", info);
  Factors f;
  f.Sigma = sigma;
  f.U = u.leftCols(terms);
  f.V = vt.topRows(terms).transpose();
  f.Energy = energy;
  progress(1.0);
  return f;
}

Factors GramSVD(const SampleMatrices& a, int c, int terms, const Progress& progress)
{
  Matrix dense = a.Dense(c);
  const double energy = dense.squaredNorm();
  const int n = ToInt(a.Images, "the number of images");
  // Operation counts: the copy T n, the Gram matrix T n^2 (in blocks of
  // texels, reported each), dsyevd about 9 n^3, G = A V 2 T n N.
  const double texels = static_cast<double>(a.Texels), images = n;
  const double total = texels * images + texels * images * images + 9.0 * images * images * images +
    2.0 * texels * images * terms;
  double done = texels * images;
  progress(done / total);
  Matrix gram = Matrix::Zero(n, n);
  const vtkIdType rows = std::max<vtkIdType>(1, (a.Texels + 7) / 8);
  for (vtkIdType x0 = 0; x0 < a.Texels; x0 += rows)
  {
    const vtkIdType count = std::min(rows, a.Texels - x0);
    gram.selfadjointView<Eigen::Lower>().rankUpdate(dense.middleRows(x0, count).transpose());
    done += static_cast<double>(count) * images * images;
    progress(done / total);
  }
  Vector eigenvalues(n);
  int info = 0, lwork = -1, liwork = -1, iquery = 0;
  double query = 0.0;
  dsyevd_(
    "V", "L", &n, gram.data(), &n, eigenvalues.data(), &query, &lwork, &iquery, &liwork, &info);
  CheckInfo("dsyevd", info);
  lwork = static_cast<int>(query);
  liwork = iquery;
  std::vector<double> work(static_cast<size_t>(std::max(lwork, 1)));
  std::vector<int> iwork(static_cast<size_t>(std::max(liwork, 1)));
  dsyevd_("V", "L", &n, gram.data(), &n, eigenvalues.data(), work.data(), &lwork, iwork.data(),
    &liwork, &info);
  CheckInfo("dsyevd", info);
  progress((done + 9.0 * images * images * images) / total);
  // dsyevd sorts ascending; the spectrum is the square root, descending.
  const int k = std::min<int>(n, ToInt(a.Texels, "the number of texels"));
  Factors f;
  f.Sigma.resize(k);
  for (int i = 0; i < k; ++i)
  {
    f.Sigma[i] = std::sqrt(std::max(eigenvalues[n - 1 - i], 0.0));
  }
  f.Energy = energy;
  f.V = gram.rowwise().reverse().leftCols(terms);
  // U = A V / sigma; the caller multiplies by sigma again, so keep A V here
  // and divide only where sigma is not zero.
  Matrix av = dense * f.V;
  f.U = Matrix::Zero(a.Texels, terms);
  for (int i = 0; i < terms; ++i)
  {
    if (f.Sigma[i] > 0.0)
    {
      f.U.col(i) = av.col(i) / f.Sigma[i];
    }
  }
  progress(1.0);
  return f;
}

// An orthonormal basis of y's columns: Householder QR by LAPACK (blocked,
// on OpenBLAS), the thin Q formed in place.
Matrix Orthonormalize(Matrix y)
{
  const int m = ToInt(y.rows(), "the number of rows"), n = ToInt(y.cols(), "the number of columns");
  if (m == 0 || n == 0)
  {
    return y;
  }
  std::vector<double> tau(static_cast<size_t>(n));
  int info = 0, lwork = -1;
  double query = 0.0;
  dgeqrf_(&m, &n, y.data(), &m, tau.data(), &query, &lwork, &info);
  CheckInfo("dgeqrf", info);
  lwork = std::max(1, static_cast<int>(query));
  std::vector<double> work(static_cast<size_t>(lwork));
  dgeqrf_(&m, &n, y.data(), &m, tau.data(), work.data(), &lwork, &info);
  CheckInfo("dgeqrf", info);
  lwork = -1;
  dorgqr_(&m, &n, &n, y.data(), &m, tau.data(), &query, &lwork, &info);
  CheckInfo("dorgqr", info);
  lwork = std::max(1, static_cast<int>(query));
  work.resize(static_cast<size_t>(lwork));
  dorgqr_(&m, &n, &n, y.data(), &m, tau.data(), work.data(), &lwork, &info);
  CheckInfo("dorgqr", info);
  return y;
}

// The three channels at once: each pass over A reads every block of images
// once for all channels. The range finder (the test matrix and the power
// iterations) multiplies in single precision: its basis only has to span the
// dominant subspace, and each row of a product is a dot product of one row
// of A, so its relative precision holds at every scale of an HDR sample.
// Each basis is orthonormalized in double, and B = Q^T A, whose SVD gives the
// factors, and the energies are accumulated in double.
std::vector<Factors> RandomizedSVD(const SampleMatrices& a, int terms, int oversampling,
  int iterations, vtkIdType blockSize, unsigned int seed, const Progress& progress)
{
  using MatrixF = Eigen::MatrixXf;
  const vtkIdType k =
    std::min<vtkIdType>(terms + oversampling, std::min<vtkIdType>(a.Texels, a.Images));
  std::vector<MatrixF> omega(3, MatrixF(a.Images, k));
  for (int c = 0; c < 3; ++c)
  {
    std::mt19937_64 generator(seed + 7919u * c);
    std::normal_distribution<double> normal;
    for (vtkIdType j = 0; j < k; ++j)
    {
      for (vtkIdType i = 0; i < a.Images; ++i)
      {
        omega[c](i, j) = static_cast<float>(normal(generator));
      }
    }
  }
  std::vector<MatrixF> blocks(3);
  // Each pass over A (the range finder's, two per power iteration, and the
  // final one) reads every image once: progress is the images read.
  const double total = (2.0 + 2.0 * iterations) * a.Images;
  double done = 0.0;
  auto read = [&](vtkIdType count)
  {
    done += count;
    progress(done / total);
  };
  // Y_c = A_c Z_c and Z_c = A_c^T Q_c, each block of A read once.
  auto multiply = [&](const std::vector<MatrixF>& z)
  {
    std::vector<MatrixF> y(3, MatrixF::Zero(a.Texels, k));
    for (vtkIdType k0 = 0; k0 < a.Images; k0 += blockSize)
    {
      const vtkIdType count = std::min(blockSize, a.Images - k0);
      a.Blocks(k0, count, 0, blocks);
      for (int c = 0; c < 3; ++c)
      {
        y[c].noalias() += blocks[c] * z[c].middleRows(k0, count);
      }
      read(count);
    }
    return y;
  };
  auto multiplyTransposed = [&](const std::vector<MatrixF>& q)
  {
    std::vector<MatrixF> z(3, MatrixF(a.Images, k));
    for (vtkIdType k0 = 0; k0 < a.Images; k0 += blockSize)
    {
      const vtkIdType count = std::min(blockSize, a.Images - k0);
      a.Blocks(k0, count, 0, blocks);
      for (int c = 0; c < 3; ++c)
      {
        z[c].middleRows(k0, count).noalias() = blocks[c].transpose() * q[c];
      }
      read(count);
    }
    return z;
  };
  auto orthonormalize = [](const std::vector<MatrixF>& m)
  {
    std::vector<MatrixF> q;
    for (const MatrixF& block : m)
    {
      q.push_back(Orthonormalize(block.cast<double>()).cast<float>());
    }
    return q;
  };
  std::vector<MatrixF> q = orthonormalize(multiply(omega));
  for (int it = 0; it < iterations; ++it)
  {
    q = orthonormalize(multiply(orthonormalize(multiplyTransposed(q))));
  }
  // In double: B_c = Q_c^T A_c (k x images), stored transposed, and ||A_c||^2.
  std::vector<Factors> factors(3);
  std::vector<Matrix> basis(3), bt(3, Matrix(a.Images, k)), exact(3);
  for (int c = 0; c < 3; ++c)
  {
    basis[c] = Orthonormalize(q[c].cast<double>());
  }
  for (vtkIdType k0 = 0; k0 < a.Images; k0 += blockSize)
  {
    const vtkIdType count = std::min(blockSize, a.Images - k0);
    a.Blocks(k0, count, 0, exact);
    for (int c = 0; c < 3; ++c)
    {
      bt[c].middleRows(k0, count).noalias() = exact[c].transpose() * basis[c];
      factors[c].Energy += exact[c].squaredNorm();
    }
    read(count);
  }
  for (int c = 0; c < 3; ++c)
  {
    Eigen::BDCSVD<Matrix> svd(bt[c], Eigen::ComputeThinU | Eigen::ComputeThinV);
    if (svd.info() != Eigen::Success)
    {
      throw std::runtime_error("the SVD of the projected sample did not converge");
    }
    factors[c].Sigma = svd.singularValues();
    factors[c].V = svd.matrixU().leftCols(terms);
    factors[c].U = basis[c] * svd.matrixV().leftCols(terms);
  }
  return factors;
}

// Principal axes of the sample's colours (uncentred second moments, as the
// SVD is uncentred): rows of an orthonormal transform, largest first, each
// with a positive sum so that the first is a positive luminance.
void DecorrelatingTransform(const float* data, vtkIdType values, double t[9])
{
  Eigen::Matrix3d moments = Eigen::Matrix3d::Zero();
  for (vtkIdType i = 0; i < values; ++i)
  {
    const Eigen::Vector3d c(data[3 * i], data[3 * i + 1], data[3 * i + 2]);
    moments.noalias() += c * c.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(moments);
  for (int r = 0; r < 3; ++r)
  {
    Eigen::Vector3d axis = eigen.eigenvectors().col(2 - r);
    if (axis.sum() < 0.0)
    {
      axis = -axis;
    }
    for (int c = 0; c < 3; ++c)
    {
      t[3 * r + c] = axis[c];
    }
  }
}

// The largest |value| of the sample (finite values; 0 if all are zero).
double MaxAbs(const float* data, vtkIdType count)
{
  const vtkIdType chunk = 1 << 20;
  const vtkIdType chunks = (count + chunk - 1) / chunk;
  std::vector<float> largest(static_cast<size_t>(chunks), 0.0f);
  vtkSMPTools::For(0, chunks,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType i = begin; i < end; ++i)
      {
        const float* first = data + i * chunk;
        const float* last = data + std::min(count, (i + 1) * chunk);
        float m = 0.0f;
        for (const float* v = first; v != last; ++v)
        {
          m = std::max(m, std::abs(*v));
        }
        largest[i] = m;
      }
    });
  return chunks ? *std::max_element(largest.begin(), largest.end()) : 0.0;
}

// Undo the power-of-two scaling of the sample (by 2^-exponent) on the
// singular values and the energy.
void ScaleBack(Factors& f, int exponent)
{
  for (Eigen::Index i = 0; i < f.Sigma.size(); ++i)
  {
    f.Sigma[i] = std::ldexp(f.Sigma[i], exponent);
  }
  f.Energy = std::ldexp(f.Energy, 2 * exponent);
}

// A description of the first value of the factors that is not finite, or
// of a geometry map value beyond float's range; empty if none.
std::string CheckFactors(
  const std::vector<Factors>& factors, int terms, double zero[3], int width, double sampleMax)
{
  std::ostringstream msg;
  for (int c = 0; c < 3; ++c)
  {
    const Factors& f = factors[c];
    if (!std::isfinite(f.Energy) || !f.Sigma.allFinite() || !f.U.leftCols(terms).allFinite() ||
      !f.V.leftCols(terms).allFinite())
    {
      msg << "the factorization of channel " << c << " produced a value that is not finite";
      return msg.str();
    }
    for (int i = 0; i < terms; ++i)
    {
      if (!(f.Sigma[i] > zero[c]))
      {
        continue;
      }
      Eigen::Index x = 0;
      const double g = f.U.col(i).cwiseAbs().maxCoeff(&x) * f.Sigma[i];
      if (!(g <= std::numeric_limits<float>::max()))
      {
        msg << "the geometry map of term " << i << " of channel " << c << " reaches " << g
            << " at texel (" << x % width << ", " << x / width
            << "), beyond the float range of the model; the sample's largest value is " << sampleMax
            << ": scale the sample down";
        return msg.str();
      }
    }
  }
  return std::string();
}

// Make each term's sign deterministic and independent of the method: the
// PAF's entries sum to a non-negative value.
void FixSigns(Factors& f)
{
  for (Eigen::Index i = 0; i < f.V.cols(); ++i)
  {
    if (f.V.col(i).sum() < 0.0)
    {
      f.V.col(i) = -f.V.col(i);
      f.U.col(i) = -f.U.col(i);
    }
  }
}

double Residual(const Vector& sigma, int terms, double energy)
{
  if (!(energy > 0.0))
  {
    return 0.0;
  }
  double kept = 0.0;
  for (int i = 0; i < std::min<int>(terms, static_cast<int>(sigma.size())); ++i)
  {
    kept += sigma[i] * sigma[i];
  }
  return std::max(0.0, energy - kept) / energy;
}
}

//------------------------------------------------------------------------------
vtkBTFFactorize::vtkBTFFactorize() = default;

//------------------------------------------------------------------------------
vtkBTFFactorize::~vtkBTFFactorize() = default;

//------------------------------------------------------------------------------
int vtkBTFFactorize::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

//------------------------------------------------------------------------------
int vtkBTFFactorize::TermsForRequest(int requested)
{
  return std::min(
    requested, this->ResidualBudget > 0.0 ? this->MaximumNumberOfTerms : this->NumberOfTerms);
}

//------------------------------------------------------------------------------
int vtkBTFFactorize::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* sample = vtkImageData::GetData(inputVector[0]);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkBTFModel* model = vtkBTFModel::GetData(outInfo);
  model->Initialize();
  this->ComputedTerms = 0;
  this->RelativeResidual = 0.0;

  const std::string problem = vtkBTFSample::Validate(sample);
  if (!problem.empty())
  {
    vtkErrorMacro(<< "invalid BTF sample: " << problem);
    return 0;
  }
  if (this->NumberOfTerms < 1 && this->ResidualBudget <= 0.0)
  {
    vtkErrorMacro(<< "NumberOfTerms is " << this->NumberOfTerms << "; it must be at least 1");
    return 0;
  }
  int dims[3];
  sample->GetDimensions(dims);
  const vtkIdType texels = static_cast<vtkIdType>(dims[0]) * dims[1];
  const vtkIdType images = dims[2];
  const float* data = vtkBTFSample::GetBTFArray(sample)->GetPointer(0);

  // Terms to compute: the budget's maximum or the fixed number, or fewer if
  // a consumer asks for fewer; never more than the rank allows. Only a
  // number somebody asked for explicitly warns when clamped to the rank.
  int wanted = this->ResidualBudget > 0.0 ? this->MaximumNumberOfTerms : this->NumberOfTerms;
  bool explicitTerms = this->ResidualBudget <= 0.0;
  if (outInfo->Has(REQUESTED_TERMS()))
  {
    const int requested = outInfo->Get(REQUESTED_TERMS());
    if (requested < 1)
    {
      vtkErrorMacro(<< "a consumer requested " << requested << " terms; at least 1 is needed");
      return 0;
    }
    if (requested < wanted)
    {
      wanted = requested;
      explicitTerms = true;
    }
  }
  const vtkIdType rank = std::min(texels, images);
  if (wanted > rank)
  {
    if (explicitTerms)
    {
      vtkWarningMacro(<< wanted << " terms requested, but the sample's rank is at most " << rank
                      << " (" << texels << " texels, " << images << " images); using " << rank);
    }
    wanted = static_cast<int>(rank);
  }

  double transform[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
  if (this->ColorMode == Decorrelated)
  {
    DecorrelatingTransform(data, texels * images, transform);
  }

  // Progress: the passes over the sample (randomized) or each channel's
  // steps (exact, Gram); an abort leaves an empty model.
  auto progress = [this](double done)
  {
    this->UpdateProgress(done);
    if (this->GetAbortExecute())
    {
      throw Aborted();
    }
  };
  // The products run on the sample scaled by a power of two that brings its
  // largest value into [0.5, 1), so that none overflows (values near
  // FLT_MAX) or loses precision to subnormals; the singular values and
  // energies are scaled back.
  const double sampleMax = MaxAbs(data, 3 * texels * images);
  int exponent = 0;
  if (sampleMax > 0.0)
  {
    std::frexp(sampleMax, &exponent);
  }
  std::vector<Factors> factors(3);
  try
  {
    SampleMatrices a{ data, texels, images, {} };
    for (int c = 0; c < 3; ++c)
    {
      for (int j = 0; j < 3; ++j)
      {
        a.Weight[c][j] = std::ldexp(transform[3 * c + j], -exponent);
      }
    }
    if (this->Method == Randomized)
    {
      factors = RandomizedSVD(a, wanted, this->Oversampling, this->PowerIterations, this->BlockSize,
        this->Seed, progress);
    }
    for (int c = 0; c < 3 && this->Method != Randomized; ++c)
    {
      auto channel = [&](double done) { progress((c + done) / 3.0); };
      factors[c] =
        this->Method == Exact ? ExactSVD(a, c, wanted, channel) : GramSVD(a, c, wanted, channel);
    }
    for (Factors& f : factors)
    {
      ScaleBack(f, exponent);
      FixSigns(f);
    }
  }
  catch (const Aborted&)
  {
    return 1;
  }
  catch (const std::bad_alloc&)
  {
    vtkErrorMacro(<< "not enough memory to factorize " << texels << " texels x " << images
                  << " images into " << wanted << " terms");
    return 0;
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< "factorization failed: " << e.what());
    return 0;
  }

  int terms = wanted;
  if (this->ResidualBudget > 0.0)
  {
    for (terms = 1; terms < wanted; ++terms)
    {
      bool within = true;
      for (int c = 0; c < 3; ++c)
      {
        within &= Residual(factors[c].Sigma, terms, factors[c].Energy) <= this->ResidualBudget;
      }
      if (within)
      {
        break;
      }
    }
  }

  // Below this, a singular value is rounding noise of the method: eps for
  // a direct SVD, sqrt(eps) for the square root of a Gram eigenvalue.
  const double noise = this->Method == Gram ? std::sqrt(images * 1e-16) : 1e-13;
  double zero[3];
  for (int c = 0; c < 3; ++c)
  {
    zero[c] = noise * (factors[c].Sigma.size() ? factors[c].Sigma[0] : 0.0);
  }
  const std::string unrepresentable = CheckFactors(factors, terms, zero, dims[0], sampleMax);
  if (!unrepresentable.empty())
  {
    vtkErrorMacro(<< unrepresentable);
    return 0;
  }
  if (!model->Allocate(dims[0], dims[1], images, terms, 3))
  {
    vtkErrorMacro(<< "cannot allocate a model of " << terms << " terms");
    return 0;
  }
  vtkNew<vtkDoubleArray> energyArray;
  energyArray->SetName("TotalEnergy");
  for (int c = 0; c < 3; ++c)
  {
    const Factors& f = factors[c];
    float* g = model->GetGeometryMaps(c)->GetPointer(0);
    float* p = model->GetPAFs(c)->GetPointer(0);
    for (int i = 0; i < terms; ++i)
    {
      const bool kept = f.Sigma[i] > zero[c];
      for (vtkIdType x = 0; x < texels; ++x)
      {
        g[x * terms + i] = kept ? static_cast<float>(f.U(x, i) * f.Sigma[i]) : 0.0f;
      }
      for (vtkIdType k = 0; k < images; ++k)
      {
        p[k * terms + i] = kept ? static_cast<float>(f.V(k, i)) : 0.0f;
      }
    }
    vtkDoubleArray* spectrum = model->GetSpectrum(c);
    spectrum->SetNumberOfTuples(f.Sigma.size());
    for (Eigen::Index i = 0; i < f.Sigma.size(); ++i)
    {
      spectrum->SetValue(i, f.Sigma[i]);
    }
    energyArray->InsertNextValue(f.Energy);
    this->RelativeResidual = std::max(this->RelativeResidual, Residual(f.Sigma, terms, f.Energy));
  }
  if (this->ColorMode == Decorrelated)
  {
    model->SetColorTransform(transform);
    model->SetColorModel(vtkBTFModel::LinearTransform);
  }
  vtkFieldData* fd = model->GetFieldData();
  for (const char* name : { vtkBTFSample::VIEW_DIRECTIONS(), vtkBTFSample::LIGHT_DIRECTIONS(),
         vtkBTFSample::ANGULAR_GRID() })
  {
    if (vtkAbstractArray* array = sample->GetFieldData()->GetAbstractArray(name))
    {
      fd->AddArray(array);
    }
  }
  fd->AddArray(energyArray);
  this->ComputedTerms = terms;
  return 1;
}

//------------------------------------------------------------------------------
void vtkBTFFactorize::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Method: " << this->Method << "\n";
  os << indent << "NumberOfTerms: " << this->NumberOfTerms << "\n";
  os << indent << "ResidualBudget: " << this->ResidualBudget << "\n";
  os << indent << "MaximumNumberOfTerms: " << this->MaximumNumberOfTerms << "\n";
  os << indent << "ColorMode: " << this->ColorMode << "\n";
  os << indent << "Oversampling: " << this->Oversampling << "\n";
  os << indent << "PowerIterations: " << this->PowerIterations << "\n";
  os << indent << "BlockSize: " << this->BlockSize << "\n";
  os << indent << "Seed: " << this->Seed << "\n";
}
