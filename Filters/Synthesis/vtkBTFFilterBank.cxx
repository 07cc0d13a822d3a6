#include "vtkBTFFilterBank.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <unsupported/Eigen/FFT>

#include <array>
#include <cmath>
#include <complex>
#include <vector>

vtkStandardNewMacro(vtkBTFFilterBank);

namespace
{
constexpr int NumberOfFilters = 48;
constexpr int Support = 49;
constexpr int HalfSupport = Support / 2;
constexpr int Orientations = 6;
constexpr int OrientedFilters = 3 * Orientations; // per derivative order

using Complex = std::complex<double>;

// LM's gauss1d: a 1D Gaussian of sigma at x, or its first or second derivative.
double Gauss1D(double sigma, double x, int order)
{
  const double variance = sigma * sigma;
  double g = std::exp(-x * x / (2.0 * variance)) / std::sqrt(2.0 * vtkMath::Pi() * variance);
  if (order == 1)
  {
    g *= -x / variance;
  }
  else if (order == 2)
  {
    g *= (x * x - variance) / (variance * variance);
  }
  return g;
}

// LM's normalise: zero mean, unit L1 norm.
void ZeroMeanUnitL1(std::vector<double>& taps)
{
  double mean = 0.0;
  for (double t : taps)
  {
    mean += t;
  }
  mean /= static_cast<double>(taps.size());
  double l1 = 0.0;
  for (double& t : taps)
  {
    t -= mean;
    l1 += std::abs(t);
  }
  for (double& t : taps)
  {
    t /= l1;
  }
}

std::vector<double> MakeKernel(int f)
{
  std::vector<double> taps(Support * Support);
  const int kind = vtkBTFFilterBank::GetFilterKind(f);
  const double sigma = vtkBTFFilterBank::GetFilterSigma(f);
  const double theta = vtkBTFFilterBank::GetFilterOrientation(f);
  const double c = std::cos(theta), s = std::sin(theta);
  for (int j = 0; j < Support; ++j)
  {
    const double y = j - HalfSupport;
    for (int i = 0; i < Support; ++i)
    {
      const double x = i - HalfSupport;
      double& tap = taps[i + Support * j];
      if (kind == vtkBTFFilterBank::FirstDerivative || kind == vtkBTFFilterBank::SecondDerivative)
      {
        const double along = c * x - s * y, across = s * x + c * y;
        tap = Gauss1D(3.0 * sigma, along, 0) *
          Gauss1D(sigma, across, kind == vtkBTFFilterBank::FirstDerivative ? 1 : 2);
      }
      else
      {
        tap = std::exp(-(x * x + y * y) / (2.0 * sigma * sigma));
      }
    }
  }
  if (kind == vtkBTFFilterBank::Gaussian)
  {
    double sum = 0.0;
    for (double t : taps)
    {
      sum += t;
    }
    for (double& t : taps)
    {
      t /= sum;
    }
  }
  else if (kind == vtkBTFFilterBank::LaplacianOfGaussian)
  {
    // MATLAB's fspecial('log'): the normalized Gaussian times
    // (r^2 - 2 sigma^2) / sigma^4; the zero mean comes with normalise.
    double sum = 0.0;
    for (double t : taps)
    {
      sum += t;
    }
    const double s2 = sigma * sigma;
    for (int j = 0; j < Support; ++j)
    {
      for (int i = 0; i < Support; ++i)
      {
        const double x = i - HalfSupport, y = j - HalfSupport;
        taps[i + Support * j] *= (x * x + y * y - 2.0 * s2) / (s2 * s2 * sum);
      }
    }
    ZeroMeanUnitL1(taps);
  }
  else
  {
    ZeroMeanUnitL1(taps);
  }
  return taps;
}

// In-place 2D DFT of a width x height complex image (x fastest); the inverse
// is scaled by 1 / (width height).
void Transform2D(Eigen::FFT<double>& fft, std::vector<Complex>& data, int width, int height,
  bool inverse, std::vector<Complex>& line, std::vector<Complex>& result)
{
  const auto run = [&](int n)
  {
    if (n == 1)
    {
      result = line;
    }
    else if (inverse)
    {
      fft.inv(result, line);
    }
    else
    {
      fft.fwd(result, line);
    }
  };
  line.resize(width);
  for (int y = 0; y < height; ++y)
  {
    std::copy(data.begin() + static_cast<size_t>(y) * width,
      data.begin() + static_cast<size_t>(y + 1) * width, line.begin());
    run(width);
    std::copy(result.begin(), result.end(), data.begin() + static_cast<size_t>(y) * width);
  }
  line.resize(height);
  for (int x = 0; x < width; ++x)
  {
    for (int y = 0; y < height; ++y)
    {
      line[y] = data[x + static_cast<size_t>(y) * width];
    }
    run(height);
    for (int y = 0; y < height; ++y)
    {
      data[x + static_cast<size_t>(y) * width] = result[y];
    }
  }
}
}

//------------------------------------------------------------------------------
struct vtkBTFFilterBank::Plan::Internals
{
  int Width;
  int Height;
  // Spectra of the wrapped kernels, two filters per array: filter 2p in the
  // real part of the kernel and 2p + 1 in the imaginary part.
  std::array<std::vector<Complex>, NumberOfFilters / 2> Pairs;
};

//------------------------------------------------------------------------------
vtkBTFFilterBank::Plan::Plan(int width, int height)
  : I(new Internals)
{
  this->I->Width = width;
  this->I->Height = height;
  const size_t texels = static_cast<size_t>(width) * height;
  Eigen::FFT<double> fft;
  std::vector<Complex> line, result;
  for (int p = 0; p < NumberOfFilters / 2; ++p)
  {
    std::vector<Complex>& pair = this->I->Pairs[p];
    pair.assign(texels, Complex(0.0, 0.0));
    for (int half = 0; half < 2; ++half)
    {
      const std::vector<double> taps = MakeKernel(2 * p + half);
      for (int j = 0; j < Support; ++j)
      {
        const int y = ((j - HalfSupport) % height + height) % height;
        for (int i = 0; i < Support; ++i)
        {
          const int x = ((i - HalfSupport) % width + width) % width;
          const double tap = taps[i + Support * j];
          pair[x + static_cast<size_t>(y) * width] += half ? Complex(0.0, tap) : Complex(tap, 0.0);
        }
      }
    }
    Transform2D(fft, pair, width, height, false, line, result);
  }
}

//------------------------------------------------------------------------------
vtkBTFFilterBank::Plan::~Plan() = default;

//------------------------------------------------------------------------------
void vtkBTFFilterBank::Plan::Filter(const double* image, float* out, vtkIdType stride) const
{
  const int width = this->I->Width, height = this->I->Height;
  const size_t texels = static_cast<size_t>(width) * height;
  Eigen::FFT<double> fft;
  std::vector<Complex> line, result;
  std::vector<Complex> spectrum(texels), product(texels);
  for (size_t t = 0; t < texels; ++t)
  {
    spectrum[t] = Complex(image[t], 0.0);
  }
  Transform2D(fft, spectrum, width, height, false, line, result);
  for (int p = 0; p < NumberOfFilters / 2; ++p)
  {
    const std::vector<Complex>& pair = this->I->Pairs[p];
    for (size_t t = 0; t < texels; ++t)
    {
      product[t] = spectrum[t] * pair[t];
    }
    Transform2D(fft, product, width, height, true, line, result);
    for (size_t t = 0; t < texels; ++t)
    {
      out[t * stride + 2 * p] = static_cast<float>(product[t].real());
      out[t * stride + 2 * p + 1] = static_cast<float>(product[t].imag());
    }
  }
}

//------------------------------------------------------------------------------
vtkBTFFilterBank::vtkBTFFilterBank() = default;

//------------------------------------------------------------------------------
int vtkBTFFilterBank::GetFilterKind(int f)
{
  if (f < 0 || f >= NumberOfFilters)
  {
    return -1;
  }
  if (f < 2 * OrientedFilters)
  {
    return f < OrientedFilters ? FirstDerivative : SecondDerivative;
  }
  return (f - 2 * OrientedFilters) % 3 == 0 ? Gaussian : LaplacianOfGaussian;
}

//------------------------------------------------------------------------------
double vtkBTFFilterBank::GetFilterSigma(int f)
{
  if (f < 0 || f >= NumberOfFilters)
  {
    return -1.0;
  }
  if (f < 2 * OrientedFilters)
  {
    return std::pow(std::sqrt(2.0), 1 + (f % OrientedFilters) / Orientations);
  }
  const int i = f - 2 * OrientedFilters;
  const double sigma = std::pow(std::sqrt(2.0), 1 + i / 3);
  return i % 3 == 2 ? 3.0 * sigma : sigma;
}

//------------------------------------------------------------------------------
double vtkBTFFilterBank::GetFilterOrientation(int f)
{
  if (f < 0 || f >= NumberOfFilters)
  {
    return -1.0;
  }
  if (f < 2 * OrientedFilters)
  {
    return vtkMath::Pi() * (f % Orientations) / Orientations;
  }
  return 0.0;
}

//------------------------------------------------------------------------------
bool vtkBTFFilterBank::GetKernel(int f, vtkDoubleArray* taps)
{
  if (f < 0 || f >= NumberOfFilters || !taps)
  {
    return false;
  }
  const std::vector<double> kernel = MakeKernel(f);
  taps->SetNumberOfComponents(1);
  taps->SetNumberOfTuples(static_cast<vtkIdType>(kernel.size()));
  std::copy(kernel.begin(), kernel.end(), taps->GetPointer(0));
  return true;
}

//------------------------------------------------------------------------------
int vtkBTFFilterBank::RequestInformation(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  int components = 1;
  if (vtkInformation* scalars = vtkDataObject::GetActiveFieldInformation(
        inInfo, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS))
  {
    if (scalars->Has(vtkDataObject::FIELD_NUMBER_OF_COMPONENTS()))
    {
      components = scalars->Get(vtkDataObject::FIELD_NUMBER_OF_COMPONENTS());
    }
  }
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, VTK_FLOAT, NumberOfFilters * components);
  return 1;
}

//------------------------------------------------------------------------------
int vtkBTFFilterBank::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  // Periodic filtering needs the whole image.
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  if (inInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(),
      inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()), 6);
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkBTFFilterBank::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* input = vtkImageData::GetData(inputVector[0]);
  vtkImageData* output = vtkImageData::GetData(outputVector);
  if (!input)
  {
    vtkErrorMacro(<< "no input image");
    return 0;
  }
  vtkDataArray* scalars = input->GetPointData()->GetScalars();
  const int* dims = input->GetDimensions();
  if (!scalars || scalars->GetNumberOfTuples() < 1)
  {
    vtkErrorMacro(<< "the input image has no point scalars to filter");
    return 0;
  }
  if (dims[2] != 1)
  {
    vtkErrorMacro(<< "the input must be a 2D image (one slice in z), not " << dims[0] << " x "
                  << dims[1] << " x " << dims[2]);
    return 0;
  }
  const int width = dims[0], height = dims[1];
  const int components = scalars->GetNumberOfComponents();
  const vtkIdType texels = static_cast<vtkIdType>(width) * height;

  output->CopyStructure(input);
  vtkNew<vtkFloatArray> responses;
  responses->SetName(RESPONSES_ARRAY());
  responses->SetNumberOfComponents(NumberOfFilters * components);
  responses->SetNumberOfTuples(texels);
  const Plan plan(width, height);
  float* out = responses->GetPointer(0);
  std::vector<double> images(static_cast<size_t>(texels) * components);
  for (int c = 0; c < components; ++c)
  {
    for (vtkIdType t = 0; t < texels; ++t)
    {
      images[c * texels + t] = scalars->GetComponent(t, c);
    }
  }
  vtkSMPTools::For(0, components,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType c = begin; c < end; ++c)
      {
        plan.Filter(&images[c * texels], out + NumberOfFilters * c, NumberOfFilters * components);
      }
    });
  output->GetPointData()->SetScalars(responses);
  return 1;
}

//------------------------------------------------------------------------------
void vtkBTFFilterBank::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfFilters: " << NumberOfFilters << "\n";
  os << indent << "Support: " << Support << "\n";
}
