#include "vtkBTFSampleWriter.h"

#include "vtkBTFAngularGrid.h"
#include "vtkBTFOpenEXRHelpers.h"
#include "vtkBTFSample.h"
#include "vtkBTFSampleFileFormat.h"
#include "vtkDataArray.h"
#include "vtkErrorCode.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfIntAttribute.h>
#include <ImfOutputFile.h>
#include <ImfStringAttribute.h>
#include <ImfVecAttribute.h>
#include <half.h>

#include <climits>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkBTFSampleWriter);

namespace
{
namespace Format = vtkBTFSampleFileFormat;
using vtkBTFOpenEXRHelpers::MakeOpaque;

std::vector<double> Directions(vtkImageData* input, const char* name, int m)
{
  vtkDataArray* array = input->GetFieldData()->GetArray(name);
  std::vector<double> values(3 * static_cast<size_t>(m));
  for (int k = 0; k < m; ++k)
  {
    array->GetTuple(k, &values[3 * static_cast<size_t>(k)]);
  }
  return values;
}

// Copy image k of the sample into a buffer of file scanlines (top row
// first), converting to T; throws with the texel on a value T cannot hold
// (the values are finite: the sample was validated).
template <typename T>
void FillImage(const float* btf, int x, int y, int k, std::vector<T>& buffer)
{
  const size_t imageStart = static_cast<size_t>(k) * x * y;
  for (int j = 0; j < y; ++j)
  {
    const float* src = btf + 3 * (imageStart + static_cast<size_t>(j) * x);
    T* dst = buffer.data() + 3 * static_cast<size_t>(y - 1 - j) * x;
    for (int i = 0; i < 3 * x; ++i)
    {
      const float value = src[i];
      const T converted = static_cast<T>(value);
      if (!std::isfinite(static_cast<float>(converted)))
      {
        std::ostringstream msg;
        msg << "image " << k << ", texel (" << i / 3 << ", " << j << "), channel " << i % 3
            << " has the value " << value << ", which overflows a half";
        throw std::runtime_error(msg.str());
      }
      dst[i] = converted;
    }
  }
}

template <typename T>
void WriteImages(Imf::OutputFile& file, Imf::PixelType type, const float* btf, int x, int y, int m,
  vtkBTFSampleWriter* self)
{
  std::vector<T> buffer(3 * static_cast<size_t>(x) * y);
  const size_t xStride = 3 * sizeof(T);
  for (int k = 0; k < m; ++k)
  {
    FillImage(btf, x, y, k, buffer);
    Imf::FrameBuffer frameBuffer;
    const char* names[3] = { "R", "G", "B" };
    for (int c = 0; c < 3; ++c)
    {
      frameBuffer.insert(names[c],
        Imf::Slice::Make(
          type, buffer.data() + c, Imath::V2i(0, k * y), x, y, xStride, xStride * x));
    }
    file.setFrameBuffer(frameBuffer);
    file.writePixels(y);
    self->UpdateProgress(static_cast<double>(k + 1) / m);
  }
}
}

//------------------------------------------------------------------------------
vtkBTFSampleWriter::vtkBTFSampleWriter()
{
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(0);
}

//------------------------------------------------------------------------------
vtkBTFSampleWriter::~vtkBTFSampleWriter()
{
  this->SetFileName(nullptr);
}

//------------------------------------------------------------------------------
int vtkBTFSampleWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

//------------------------------------------------------------------------------
int vtkBTFSampleWriter::Write()
{
  if (this->GetNumberOfInputConnections(0) < 1)
  {
    this->SetErrorCode(vtkErrorCode::UnknownError);
    vtkErrorMacro(<< "Cannot write sample file '" << (this->FileName ? this->FileName : "")
                  << "': the writer has no input");
    return 0;
  }
  // WriteData sets the code; a pipeline that fails upstream never reaches it.
  this->SetErrorCode(vtkErrorCode::UnknownError);
  return this->Superclass::Write() && this->GetErrorCode() == vtkErrorCode::NoError ? 1 : 0;
}

//------------------------------------------------------------------------------
vtkTypeBool vtkBTFSampleWriter::ProcessRequest(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // The file holds the whole sample.
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  if (request->Has(vtkStreamingDemandDrivenPipeline::REQUEST_UPDATE_EXTENT()) && inInfo &&
    inInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(),
      inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()), 6);
    return 1;
  }
  return this->Superclass::ProcessRequest(request, inputVector, outputVector);
}

//------------------------------------------------------------------------------
void vtkBTFSampleWriter::WriteData()
{
  const std::string name = this->FileName ? this->FileName : "";
  auto fail = [&](unsigned long code, const std::string& what)
  {
    this->SetErrorCode(code);
    vtkErrorMacro(<< "Cannot write sample file '" << name << "': " << what);
  };
  if (name.empty())
  {
    return fail(vtkErrorCode::NoFileNameError, "no FileName is set");
  }
  vtkImageData* input = vtkImageData::SafeDownCast(this->GetInput());
  const std::string problem = vtkBTFSample::Validate(input);
  if (!problem.empty())
  {
    return fail(vtkErrorCode::UnknownError, "the input is not a valid BTF sample: " + problem);
  }
  int dims[3];
  input->GetDimensions(dims);
  const int x = dims[0], y = dims[1], m = dims[2];
  // The stacked picture's height and the direction attributes' byte counts
  // are ints in OpenEXR.
  if (static_cast<long long>(y) * m > INT_MAX || 24LL * m > INT_MAX)
  {
    std::ostringstream msg;
    msg << "a sample of " << x << " x " << y << " x " << m
        << " does not fit one OpenEXR image (Y * M must stay below 2^31)";
    return fail(vtkErrorCode::UnknownError, msg.str());
  }

  Imf::Header header(x, y * m);
  header.compression() = Imf::ZIP_COMPRESSION;
  const Imf::PixelType type = this->PixelType == HALF ? Imf::HALF : Imf::FLOAT;
  header.channels().insert("R", Imf::Channel(type));
  header.channels().insert("G", Imf::Channel(type));
  header.channels().insert("B", Imf::Channel(type));
  header.insert(Format::FormatAttribute, Imf::StringAttribute(Format::FormatTag));
  header.insert(Format::VersionAttribute, Imf::IntAttribute(Format::Version));
  header.insert(Format::DimensionsAttribute, Imf::V3iAttribute(Imath::V3i(x, y, m)));
  header.insert(Format::ViewDirectionsAttribute,
    MakeOpaque(Format::DoubleArrayType,
      Format::EncodeDoubles(Directions(input, vtkBTFSample::VIEW_DIRECTIONS(), m))));
  header.insert(Format::LightDirectionsAttribute,
    MakeOpaque(Format::DoubleArrayType,
      Format::EncodeDoubles(Directions(input, vtkBTFSample::LIGHT_DIRECTIONS(), m))));
  vtkNew<vtkBTFAngularGrid> grid;
  if (grid->ReadFrom(input))
  {
    const int* n = grid->GetResolution();
    header.insert(Format::AngularGridAttribute,
      MakeOpaque(Format::Int32ArrayType, Format::EncodeInt32s({ n[0], n[1], n[2], n[3] })));
  }

  unsigned long code = vtkErrorCode::NoError;
  const std::string error = vtkBTFOpenEXRHelpers::WriteAtomically(
    name,
    [&](Imf::OStream& stream)
    {
      // The offset table is written when the OutputFile goes out of scope.
      Imf::OutputFile file(stream, header);
      const float* btf = vtkBTFSample::GetBTFArray(input)->GetPointer(0);
      if (type == Imf::HALF)
      {
        WriteImages<half>(file, type, btf, x, y, m, this);
      }
      else
      {
        WriteImages<float>(file, type, btf, x, y, m, this);
      }
    },
    code);
  if (!error.empty())
  {
    return fail(code, error);
  }
  this->SetErrorCode(vtkErrorCode::NoError);
}

//------------------------------------------------------------------------------
void vtkBTFSampleWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "PixelType: " << (this->PixelType == HALF ? "HALF" : "FLOAT32") << "\n";
}
