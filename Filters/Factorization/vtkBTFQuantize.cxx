#include "vtkBTFQuantize.h"

#include "vtkBTFVocabulary.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

vtkStandardNewMacro(vtkBTFQuantize);

namespace
{
using FloatMatrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using FloatMap = Eigen::Map<FloatMatrix>;

FloatMap Terms(vtkFloatArray* array)
{
  return FloatMap(array->GetPointer(0), array->GetNumberOfTuples(), array->GetNumberOfComponents());
}

// Reports the fraction of a computation done, in [0, 1]; throws Aborted
// when an observer aborted the execution.
using Progress = std::function<void(double)>;
struct Aborted
{
};

// ||G P^T - H Q^T||_F^2 and ||G P^T||_F^2 from N x N Gram matrices, each
// accumulated over eighths of the rows (progress: the rows of G and P done).
void DifferenceEnergy(const FloatMap& g, const FloatMap& p, const FloatMap& h, const FloatMap& q,
  double energy[2], const Progress& progress)
{
  const Eigen::Index n = g.cols();
  const double rows = static_cast<double>(g.rows() + p.rows());
  double done = 0.0;
  // a^T a, a^T b and b^T b.
  auto grams = [&](const FloatMap& a, const FloatMap& b)
  {
    std::vector<Eigen::MatrixXd> sums(3, Eigen::MatrixXd::Zero(n, n));
    const Eigen::Index block = std::max<Eigen::Index>(1, (a.rows() + 7) / 8);
    for (Eigen::Index r0 = 0; r0 < a.rows(); r0 += block)
    {
      const Eigen::Index count = std::min(block, a.rows() - r0);
      const Eigen::MatrixXd ad = a.middleRows(r0, count).cast<double>();
      const Eigen::MatrixXd bd = b.middleRows(r0, count).cast<double>();
      sums[0].noalias() += ad.transpose() * ad;
      sums[1].noalias() += ad.transpose() * bd;
      sums[2].noalias() += bd.transpose() * bd;
      done += count;
      progress(done / rows);
    }
    return sums;
  };
  const auto gh = grams(g, h), pq = grams(p, q);
  const double gp = (gh[0] * pq[0]).trace();
  const double cross = (gh[1] * pq[1].transpose()).trace();
  const double hq = (gh[2] * pq[2]).trace();
  energy[0] = std::max(0.0, gp - 2.0 * cross + hq);
  energy[1] = gp;
}

// Term i of g and p rounded to half floats.
void RoundToHalf(FloatMap& g, FloatMap& p, int i)
{
  auto round = [](auto column)
  {
    for (Eigen::Index r = 0; r < column.rows(); ++r)
    {
      column(r) = static_cast<float>(Eigen::half(column(r)));
    }
  };
  round(g.col(i));
  round(p.col(i));
}

// Balance term i of g and p to equal mean squares, then round each to
// integers in [-127, 127] times a scale; returns the two scales.
void QuantizeTerm(FloatMap& g, FloatMap& p, int i, double& gScale, double& pScale)
{
  const double gms = g.col(i).cast<double>().squaredNorm() / std::max<Eigen::Index>(1, g.rows());
  const double pms = p.col(i).cast<double>().squaredNorm() / std::max<Eigen::Index>(1, p.rows());
  gScale = pScale = 1.0;
  if (!(gms > 0.0) || !(pms > 0.0))
  {
    g.col(i).setZero();
    p.col(i).setZero();
    return;
  }
  const double s = std::sqrt(std::sqrt(pms / gms));
  auto quantize = [](auto column, double factor, double& scale)
  {
    constexpr double levels = vtkBTFVocabulary::Int8Levels;
    double largest = 0.0;
    for (Eigen::Index r = 0; r < column.rows(); ++r)
    {
      largest = std::max(largest, std::abs(column(r) * factor));
    }
    scale = largest / vtkBTFVocabulary::Int8Levels;
    for (Eigen::Index r = 0; r < column.rows(); ++r)
    {
      const double level =
        std::max(-levels, std::min(levels, std::round(column(r) * factor / scale)));
      column(r) = static_cast<float>(level * scale);
    }
  };
  quantize(g.col(i), s, gScale);
  quantize(p.col(i), 1.0 / s, pScale);
}
}

//------------------------------------------------------------------------------
int vtkBTFQuantize::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkBTFModel* input = vtkBTFModel::GetData(inputVector[0]);
  vtkBTFModel* output = vtkBTFModel::GetData(outputVector);
  this->AddedRMSE = this->AddedRelativeError = 0.0;
  if (!input || input->GetNumberOfChannels() == 0)
  {
    vtkErrorMacro(<< "the input BTF model is empty");
    return 0;
  }
  if (input->GetQuantization() != vtkBTFModel::Float32 &&
    input->GetQuantization() != this->Quantization)
  {
    vtkWarningMacro(<< "the input model is already quantized (mode " << input->GetQuantization()
                    << "); quantizing it again");
  }
  output->DeepCopy(input);
  output->SetQuantization(this->Quantization);
  double difference = 0.0, total = 0.0;
  const int n = input->GetNumberOfTerms();
  const int channels = output->GetNumberOfChannels();
  // Progress after each term and each block of rows of the error, weighted
  // by operation counts per row: a term is O(1), the error's Gram matrices
  // 3 N^2. An abort leaves an empty model.
  const double work = n + 3.0 * n * n;
  auto progress = [&](int c, double done)
  {
    this->UpdateProgress((c * work + done) / (channels * work));
    if (this->GetAbortExecute())
    {
      throw Aborted();
    }
  };
  try
  {
    for (int c = 0; c < channels; ++c)
    {
      FloatMap g = Terms(output->GetGeometryMaps(c)), p = Terms(output->GetPAFs(c));
      for (int i = 0; i < n; ++i)
      {
        if (this->Quantization == vtkBTFModel::Float16)
        {
          RoundToHalf(g, p, i);
        }
        else if (this->Quantization == vtkBTFModel::Int8)
        {
          double gScale, pScale;
          QuantizeTerm(g, p, i, gScale, pScale);
          output->GetGeometryScales(c)->SetValue(i, gScale);
          output->GetPAFScales(c)->SetValue(i, pScale);
        }
        progress(c, i + 1.0);
      }
      double energy[2];
      DifferenceEnergy(Terms(input->GetGeometryMaps(c)), Terms(input->GetPAFs(c)), g, p, energy,
        [&](double rows) { progress(c, n + rows * 3.0 * n * n); });
      difference += energy[0];
      total += energy[1];
    }
  }
  catch (const Aborted&)
  {
    output->Initialize();
    return 1;
  }
  const double count = static_cast<double>(output->GetNumberOfChannels()) * output->GetWidth() *
    output->GetHeight() * output->GetNumberOfImages();
  this->AddedRMSE = std::sqrt(difference / count);
  this->AddedRelativeError = total > 0.0 ? std::sqrt(difference / total) : 0.0;
  return 1;
}

//------------------------------------------------------------------------------
void vtkBTFQuantize::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Quantization: " << this->Quantization << "\n";
}
