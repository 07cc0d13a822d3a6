#include "vtkBTFQuantize.h"

#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkBTFQuantize);

namespace
{
using FloatMatrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using FloatMap = Eigen::Map<FloatMatrix>;

FloatMap Terms(vtkFloatArray* array)
{
  return FloatMap(array->GetPointer(0), array->GetNumberOfTuples(), array->GetNumberOfComponents());
}

// ||G P^T - H Q^T||_F^2 and ||G P^T||_F^2 from N x N Gram matrices.
void DifferenceEnergy(
  const FloatMap& g, const FloatMap& p, const FloatMap& h, const FloatMap& q, double energy[2])
{
  const Eigen::MatrixXd gd = g.cast<double>(), pd = p.cast<double>();
  const Eigen::MatrixXd hd = h.cast<double>(), qd = q.cast<double>();
  const double gp = ((gd.transpose() * gd) * (pd.transpose() * pd)).trace();
  const double cross = ((gd.transpose() * hd) * (qd.transpose() * pd)).trace();
  const double hq = ((hd.transpose() * hd) * (qd.transpose() * qd)).trace();
  energy[0] = std::max(0.0, gp - 2.0 * cross + hq);
  energy[1] = gp;
}

void RoundToHalf(vtkFloatArray* array)
{
  float* values = array->GetPointer(0);
  const vtkIdType count = array->GetNumberOfValues();
  for (vtkIdType i = 0; i < count; ++i)
  {
    values[i] = static_cast<float>(Eigen::half(values[i]));
  }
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
    double largest = 0.0;
    for (Eigen::Index r = 0; r < column.rows(); ++r)
    {
      largest = std::max(largest, std::abs(column(r) * factor));
    }
    scale = largest / 127.0;
    for (Eigen::Index r = 0; r < column.rows(); ++r)
    {
      const double level =
        std::max(-127.0, std::min(127.0, std::round(column(r) * factor / scale)));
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
  for (int c = 0; c < output->GetNumberOfChannels(); ++c)
  {
    vtkFloatArray* maps = output->GetGeometryMaps(c);
    vtkFloatArray* pafs = output->GetPAFs(c);
    if (this->Quantization == vtkBTFModel::Float16)
    {
      RoundToHalf(maps);
      RoundToHalf(pafs);
    }
    else if (this->Quantization == vtkBTFModel::Int8)
    {
      FloatMap g = Terms(maps), p = Terms(pafs);
      for (int i = 0; i < n; ++i)
      {
        double gScale, pScale;
        QuantizeTerm(g, p, i, gScale, pScale);
        output->GetGeometryScales(c)->SetValue(i, gScale);
        output->GetPAFScales(c)->SetValue(i, pScale);
      }
    }
    double energy[2];
    DifferenceEnergy(
      Terms(input->GetGeometryMaps(c)), Terms(input->GetPAFs(c)), Terms(maps), Terms(pafs), energy);
    difference += energy[0];
    total += energy[1];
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
