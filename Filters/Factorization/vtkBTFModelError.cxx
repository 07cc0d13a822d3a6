#include "vtkBTFModelError.h"

#include "vtkBTFModel.h"
#include "vtkBTFSample.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkObjectFactory.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkBTFModelError);

namespace
{
using RowMatrixF = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
}

//------------------------------------------------------------------------------
bool vtkBTFModelError::Compute(vtkImageData* sample, vtkBTFModel* model, int terms)
{
  this->RMSE = this->RelativeError = 0.0;
  const std::string problem = vtkBTFSample::Validate(sample);
  if (!problem.empty())
  {
    vtkErrorMacro(<< "invalid BTF sample: " << problem);
    return false;
  }
  int dims[3];
  sample->GetDimensions(dims);
  if (!model || model->GetNumberOfChannels() == 0 || model->GetWidth() != dims[0] ||
    model->GetHeight() != dims[1] || model->GetNumberOfImages() != dims[2])
  {
    vtkErrorMacro(<< "the model does not match the sample's " << dims[0] << " x " << dims[1]
                  << " texels and " << dims[2] << " images");
    return false;
  }
  const vtkIdType texels = static_cast<vtkIdType>(dims[0]) * dims[1];
  const vtkIdType images = dims[2];
  const int n = model->GetNumberOfTerms();
  terms = std::max(0, std::min(terms, n));
  const int channels = model->GetNumberOfChannels();
  const float* data = vtkBTFSample::GetBTFArray(sample)->GetPointer(0);
  const int colorModel = model->GetColorModel();
  const bool logarithmic = colorModel == vtkBTFModel::LogYUV || colorModel == vtkBTFModel::LogRGB;
  double transform[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
  if (colorModel == vtkBTFModel::LinearTransform)
  {
    model->GetColorTransform(transform);
  }

  std::vector<Eigen::Map<const RowMatrixF>> maps, pafs;
  for (int c = 0; c < channels; ++c)
  {
    maps.emplace_back(model->GetGeometryMaps(c)->GetPointer(0), texels, n);
    pafs.emplace_back(model->GetPAFs(c)->GetPointer(0), images, n);
  }
  double error = 0.0, energy = 0.0;
  const vtkIdType blockSize = 64;
  Eigen::MatrixXd reconstruction;
  for (vtkIdType k0 = 0; k0 < images; k0 += blockSize)
  {
    const vtkIdType count = std::min(blockSize, images - k0);
    // Model channels for this block of images: texels x count each.
    std::vector<Eigen::MatrixXd> blocks(channels);
    for (int c = 0; c < channels; ++c)
    {
      blocks[c].noalias() = maps[c].leftCols(terms).cast<double>() *
        pafs[c].middleRows(k0, count).leftCols(terms).cast<double>().transpose();
    }
    for (vtkIdType j = 0; j < count; ++j)
    {
      const float* image = data + 3 * (k0 + j) * texels;
      for (vtkIdType x = 0; x < texels; ++x)
      {
        const float* rgb = image + 3 * x;
        energy += static_cast<double>(rgb[0]) * rgb[0] + static_cast<double>(rgb[1]) * rgb[1] +
          static_cast<double>(rgb[2]) * rgb[2];
        if (channels == 1)
        {
          for (int c = 0; c < 3; ++c)
          {
            const double d = rgb[c] - blocks[0](x, j);
            error += d * d;
          }
        }
        else if (logarithmic)
        {
          const double values[3] = { blocks[0](x, j), blocks[1](x, j), blocks[2](x, j) };
          double decoded[3];
          model->ChannelsToRGB(values, decoded);
          for (int c = 0; c < 3; ++c)
          {
            const double d = rgb[c] - decoded[c];
            error += d * d;
          }
        }
        else
        {
          for (int c = 0; c < 3; ++c)
          {
            const double target = transform[3 * c] * rgb[0] + transform[3 * c + 1] * rgb[1] +
              transform[3 * c + 2] * rgb[2];
            const double d = target - blocks[c](x, j);
            error += d * d;
          }
        }
      }
    }
  }
  this->RMSE = std::sqrt(error / (3.0 * texels * images));
  this->RelativeError = energy > 0.0 ? std::sqrt(error / energy) : 0.0;
  return true;
}

//------------------------------------------------------------------------------
void vtkBTFModelError::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "RMSE: " << this->RMSE << "\n";
  os << indent << "RelativeError: " << this->RelativeError << "\n";
}
