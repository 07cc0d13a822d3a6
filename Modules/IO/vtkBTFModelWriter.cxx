#include "vtkBTFModelWriter.h"

#include "vtkBTFAngularGrid.h"
#include "vtkBTFModel.h"
#include "vtkBTFModelAlgorithm.h"
#include "vtkBTFModelFileFormat.h"
#include "vtkBTFOpenEXRHelpers.h"
#include "vtkBTFSample.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkErrorCode.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfIntAttribute.h>
#include <ImfMultiPartOutputFile.h>
#include <ImfOutputPart.h>
#include <ImfPartType.h>
#include <ImfStringAttribute.h>
#include <half.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <functional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <type_traits>
#include <vector>

vtkStandardNewMacro(vtkBTFModelWriter);

namespace
{
namespace Format = vtkBTFModelFileFormat;
namespace Exr = vtkBTFOpenEXRHelpers;
using vtkBTFSampleFileFormat::EncodeDoubles;
using vtkBTFSampleFileFormat::EncodeInt32s;

std::vector<double> Values(vtkDataArray* array)
{
  std::vector<double> values(
    static_cast<size_t>(array->GetNumberOfTuples()) * array->GetNumberOfComponents());
  for (vtkIdType t = 0; t < array->GetNumberOfTuples(); ++t)
  {
    array->GetTuple(t, values.data() + t * array->GetNumberOfComponents());
  }
  return values;
}

bool AllFinite(const std::vector<double>& values)
{
  return std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); });
}

bool SameBits(float a, float b)
{
  return std::memcmp(&a, &b, sizeof(float)) == 0;
}

// Everything the file needs, or the first inconsistency.
std::string CheckModel(vtkBTFModel* model)
{
  std::ostringstream msg;
  if (!model || model->GetNumberOfChannels() == 0)
  {
    return "the input BTF model is empty";
  }
  const int w = model->GetWidth(), h = model->GetHeight(), n = model->GetNumberOfTerms();
  const vtkIdType m = model->GetNumberOfImages();
  const int channels = model->GetNumberOfChannels();
  if (w < 1 || h < 1 || n < 1 || m < 1 || (channels != 1 && channels != 3))
  {
    msg << "the model's sizes " << w << " x " << h << " texels, " << m << " images, " << n
        << " terms, " << channels << " channels are not those of a model";
    return msg.str();
  }
  // OpenEXR sizes (scanlines, attribute bytes, channels per pixel) are ints.
  if (m > INT_MAX / 24 || static_cast<long long>(n) * channels > 1000000)
  {
    msg << "a model of " << m << " images and " << n << " terms does not fit an OpenEXR file";
    return msg.str();
  }
  for (int c = 0; c < channels; ++c)
  {
    vtkFloatArray* maps = model->GetGeometryMaps(c);
    vtkFloatArray* pafs = model->GetPAFs(c);
    if (!maps || maps->GetNumberOfComponents() != n ||
      maps->GetNumberOfTuples() != static_cast<vtkIdType>(w) * h)
    {
      msg << "the geometry maps of channel " << c << " are not " << w * static_cast<vtkIdType>(h)
          << " tuples of " << n << " components";
      return msg.str();
    }
    if (!pafs || pafs->GetNumberOfComponents() != n || pafs->GetNumberOfTuples() != m)
    {
      msg << "the PAFs of channel " << c << " are not " << m << " tuples of " << n << " components";
      return msg.str();
    }
    vtkDoubleArray* spectrum = model->GetSpectrum(c);
    if (!spectrum || spectrum->GetNumberOfComponents() != 1 ||
      spectrum->GetNumberOfTuples() > INT_MAX / 8 || !AllFinite(Values(spectrum)))
    {
      msg << "the spectrum of channel " << c << " is not a list of finite values";
      return msg.str();
    }
    for (int s = 0; s < 2; ++s)
    {
      vtkDoubleArray* scales = s == 0 ? model->GetGeometryScales(c) : model->GetPAFScales(c);
      const char* what = s == 0 ? "geometry" : "PAF";
      if (!scales || scales->GetNumberOfComponents() != 1 || scales->GetNumberOfTuples() != n)
      {
        msg << "the " << what << " scales of channel " << c << " are not " << n << " values";
        return msg.str();
      }
      for (int i = 0; i < n; ++i)
      {
        const double scale = scales->GetValue(i);
        const bool int8 = model->GetQuantization() == vtkBTFModel::Int8;
        if (!std::isfinite(scale) || (int8 && !(scale > 0.0)))
        {
          msg << "the " << what << " scale of term " << i << " of channel " << c << " is " << scale
              << (int8 ? "; an Int8 model needs positive finite scales" : ", which is not finite");
          return msg.str();
        }
      }
    }
  }
  double tiling[2];
  model->GetTiling(tiling);
  if (!std::isfinite(tiling[0]) || !std::isfinite(tiling[1]))
  {
    return "the model's tiling is not finite";
  }
  vtkFieldData* fd = model->GetFieldData();
  if (vtkDataArray* energy = fd->GetArray(Format::TotalEnergyArray))
  {
    if (energy->GetNumberOfComponents() != 1 || energy->GetNumberOfTuples() != channels ||
      !AllFinite(Values(energy)))
    {
      msg << "the field data array TotalEnergy is not " << channels
          << " finite values, one per channel";
      return msg.str();
    }
  }
  // The directions (and grid) as a sample holds them.
  for (const char* name : { vtkBTFSample::VIEW_DIRECTIONS(), vtkBTFSample::LIGHT_DIRECTIONS() })
  {
    if (!fd->GetArray(name))
    {
      return "the model has no " + std::string(name) + " field data array";
    }
  }
  const std::string problem = vtkBTFSample::ValidateDirections(fd, m);
  if (!problem.empty())
  {
    return "the model's directions are not those of a BTF sample: " + problem;
  }
  return std::string();
}

// One part's pixels: C channels of N terms per pixel, tuple(u, r) giving
// the array tuple of pixel (u, r), describe(tuple) naming it in messages.
struct PartSource
{
  std::vector<vtkFloatArray*> Arrays;
  std::vector<vtkDoubleArray*> Scales;
  int Width = 0, Height = 0;
  std::function<vtkIdType(int, int)> Tuple;
  std::function<std::string(vtkIdType)> Describe;
  const char* What = "";
};

// Throws naming value v of term i of channel c at tuple and why it cannot
// be written.
[[noreturn]] void Refuse(
  float v, const std::string& why, const PartSource& source, int c, int i, vtkIdType tuple)
{
  std::ostringstream msg;
  msg << source.What << " term " << i << " of channel " << c << " at " << source.Describe(tuple)
      << " has the value " << v << ", " << why;
  throw std::runtime_error(msg.str());
}

// The file value of v (as T) under a float quantization; throws naming the
// value when the model does not hold what its quantization says.
template <typename T>
T Encode(float v, int quantization, const PartSource& source, int c, int i, vtkIdType tuple)
{
  if (!std::isfinite(v))
  {
    Refuse(v, "which is not finite", source, c, i, tuple);
  }
  const T stored = static_cast<T>(v);
  if (quantization == vtkBTFModel::Float16 && !SameBits(static_cast<float>(stored), v))
  {
    Refuse(
      v, "which is not a half although the model is quantized to Float16", source, c, i, tuple);
  }
  return stored;
}

// The Int8 level of v (-0 for -0.0); throws unless v is an integer in
// [-127, 127] times the term's scale.
double Level(float v, double scale, const PartSource& source, int c, int i, vtkIdType tuple)
{
  if (!std::isfinite(v))
  {
    Refuse(v, "which is not finite", source, c, i, tuple);
  }
  // The division is exact enough (|level| <= 127, float rounding 2^-24) for
  // round() to find the level whenever v is on the lattice, and the product
  // check says whether it is.
  const double level = std::round(static_cast<double>(v) / scale);
  if (!(std::abs(level) <= Format::Int8Levels) || !SameBits(static_cast<float>(level * scale), v))
  {
    std::ostringstream why;
    why << "which is not an integer in [-127, 127] times the term's scale " << scale
        << " although the model is quantized to Int8";
    Refuse(v, why.str(), source, c, i, tuple);
  }
  return level;
}

// One part in 16-scanline blocks; T is float (Float32), half (Float16) or
// uint32_t (Int8, four levels a word).
template <typename T>
void WritePart(Imf::OutputPart& part, int quantization, const PartSource& source, int terms,
  vtkBTFModelWriter* self, double progress0, double progress1)
{
  constexpr bool packed = std::is_same<T, uint32_t>::value;
  const Imf::PixelType type =
    packed ? Imf::UINT : (std::is_same<T, half>::value ? Imf::HALF : Imf::FLOAT);
  const int channels = static_cast<int>(source.Arrays.size());
  const int slots = Format::FileChannels(packed, terms);
  const size_t perPixel = static_cast<size_t>(channels) * slots;
  const int rowsPerBlock = 16;
  std::vector<T> buffer(perPixel * source.Width * rowsPerBlock);
  const size_t xStride = perPixel * sizeof(T);
  for (int r0 = 0; r0 < source.Height; r0 += rowsPerBlock)
  {
    const int rows = std::min(rowsPerBlock, source.Height - r0);
    for (int r = 0; r < rows; ++r)
    {
      for (int u = 0; u < source.Width; ++u)
      {
        const vtkIdType tuple = source.Tuple(u, r0 + r);
        T* dst = buffer.data() + (static_cast<size_t>(r) * source.Width + u) * perPixel;
        for (int c = 0; c < channels; ++c)
        {
          const float* src = source.Arrays[c]->GetPointer(tuple * terms);
          T* slot = dst + static_cast<size_t>(c) * slots;
          for (int i = 0; i < terms; ++i)
          {
            if constexpr (packed)
            {
              const int b = i % Format::LevelsPerWord;
              const uint32_t word = b == 0 ? 0u : slot[i / Format::LevelsPerWord];
              const double level =
                Level(src[i], source.Scales[c]->GetValue(i), source, c, i, tuple);
              slot[i / Format::LevelsPerWord] = word | Format::LevelByte(level) << (8 * b);
            }
            else
            {
              slot[i] = Encode<T>(src[i], quantization, source, c, i, tuple);
            }
          }
        }
      }
    }
    Imf::FrameBuffer frameBuffer;
    for (int c = 0; c < channels; ++c)
    {
      for (int j = 0; j < slots; ++j)
      {
        frameBuffer.insert(Format::FileChannelName(packed, c, j, terms),
          Imf::Slice::Make(type, buffer.data() + static_cast<size_t>(c) * slots + j,
            Imath::V2i(0, r0), source.Width, rows, xStride, xStride * source.Width));
      }
    }
    part.setFrameBuffer(frameBuffer);
    part.writePixels(rows);
    self->UpdateProgress(
      progress0 + (progress1 - progress0) * static_cast<double>(r0 + rows) / source.Height);
  }
}

template <typename T>
void WriteParts(Imf::MultiPartOutputFile& file, int quantization, const PartSource& geometry,
  const PartSource& pafs, int terms, vtkBTFModelWriter* self)
{
  Imf::OutputPart geometryPart(file, 0);
  Imf::OutputPart pafPart(file, 1);
  WritePart<T>(geometryPart, quantization, geometry, terms, self, 0.0, 0.5);
  WritePart<T>(pafPart, quantization, pafs, terms, self, 0.5, 1.0);
}

void InsertDoubles(Imf::Header& header, const std::string& name, const std::vector<double>& values)
{
  header.insert(name, Exr::MakeOpaque(Format::DoubleArrayType, EncodeDoubles(values)));
}
}

//------------------------------------------------------------------------------
vtkBTFModelWriter::vtkBTFModelWriter()
{
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(0);
}

//------------------------------------------------------------------------------
vtkBTFModelWriter::~vtkBTFModelWriter()
{
  this->SetFileName(nullptr);
}

//------------------------------------------------------------------------------
vtkTypeInt64 vtkBTFModelWriter::GetRawSampleSize(vtkBTFModel* model)
{
  return model ? static_cast<vtkTypeInt64>(model->GetWidth()) * model->GetHeight() *
      model->GetNumberOfImages() * 3 * static_cast<vtkTypeInt64>(sizeof(float))
               : 0;
}

//------------------------------------------------------------------------------
int vtkBTFModelWriter::Write()
{
  this->FileSize = 0;
  if (this->GetNumberOfInputConnections(0) < 1)
  {
    this->SetErrorCode(vtkErrorCode::UnknownError);
    vtkErrorMacro(<< "Cannot write model file '" << (this->FileName ? this->FileName : "")
                  << "': the writer has no input");
    return 0;
  }
  // WriteData sets the code; a pipeline that fails upstream never reaches it.
  this->SetErrorCode(vtkErrorCode::UnknownError);
  return this->Superclass::Write() && this->GetErrorCode() == vtkErrorCode::NoError ? 1 : 0;
}

//------------------------------------------------------------------------------
int vtkBTFModelWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkBTFModel");
  return 1;
}

//------------------------------------------------------------------------------
vtkTypeBool vtkBTFModelWriter::ProcessRequest(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // No terms request (vtkBTFModelAlgorithm::REQUESTED_TERMS): every term.
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  if (request->Has(vtkStreamingDemandDrivenPipeline::REQUEST_UPDATE_EXTENT()) && inInfo)
  {
    inInfo->Remove(vtkBTFModelAlgorithm::REQUESTED_TERMS());
  }
  return this->Superclass::ProcessRequest(request, inputVector, outputVector);
}

//------------------------------------------------------------------------------
void vtkBTFModelWriter::WriteData()
{
  this->FileSize = 0;
  const std::string name = this->FileName ? this->FileName : "";
  auto fail = [&](unsigned long code, const std::string& what)
  {
    this->SetErrorCode(code);
    vtkErrorMacro(<< "Cannot write model file '" << name << "': " << what);
  };
  if (name.empty())
  {
    return fail(vtkErrorCode::NoFileNameError, "no FileName is set");
  }
  vtkBTFModel* model = vtkBTFModel::SafeDownCast(this->GetInput());
  const std::string problem = CheckModel(model);
  if (!problem.empty())
  {
    return fail(vtkErrorCode::UnknownError, problem);
  }
  const int w = model->GetWidth(), h = model->GetHeight(), n = model->GetNumberOfTerms();
  const int m = static_cast<int>(model->GetNumberOfImages());
  const int channels = model->GetNumberOfChannels();
  const int quantization = model->GetQuantization();
  vtkFieldData* fd = model->GetFieldData();
  vtkNew<vtkBTFAngularGrid> grid;
  const bool hasGrid = grid->ReadFrom(model);
  const int* g = grid->GetResolution();
  int pafWidth, pafHeight;
  Format::PAFImageSize(hasGrid, g, static_cast<int>(m), pafWidth, pafHeight);

  const bool packed = quantization == vtkBTFModel::Int8;
  const Imf::PixelType type = quantization == vtkBTFModel::Float32
    ? Imf::FLOAT
    : (quantization == vtkBTFModel::Float16 ? Imf::HALF : Imf::UINT);
  Imf::Header headers[2] = { Imf::Header(w, h), Imf::Header(pafWidth, pafHeight) };
  for (int p = 0; p < 2; ++p)
  {
    Imf::Header& header = headers[p];
    header.setName(p == 0 ? Format::GeometryPart : Format::PAFPart);
    header.setType(Imf::SCANLINEIMAGE);
    header.compression() = Imf::ZIP_COMPRESSION;
    // The display window is shared by all parts of a file: the texture's.
    header.displayWindow() = headers[0].displayWindow();
    for (int c = 0; c < channels; ++c)
    {
      for (int j = 0; j < Format::FileChannels(packed, n); ++j)
      {
        header.channels().insert(Format::FileChannelName(packed, c, j, n), Imf::Channel(type));
      }
    }
  }
  Imf::Header& header = headers[0];
  header.insert(Format::FormatAttribute, Imf::StringAttribute(Format::FormatTag));
  header.insert(Format::VersionAttribute, Imf::IntAttribute(Format::Version));
  header.insert(Format::WidthAttribute, Imf::IntAttribute(w));
  header.insert(Format::HeightAttribute, Imf::IntAttribute(h));
  header.insert(Format::ImagesAttribute, Imf::IntAttribute(m));
  header.insert(Format::TermsAttribute, Imf::IntAttribute(n));
  header.insert(Format::ChannelsAttribute, Imf::IntAttribute(channels));
  header.insert(Format::ColorModelAttribute, Imf::IntAttribute(model->GetColorModel()));
  header.insert(
    Format::LightCosineFactorAttribute, Imf::IntAttribute(model->GetLightCosineFactor() ? 1 : 0));
  header.insert(Format::QuantizationAttribute, Imf::IntAttribute(quantization));
  std::vector<double> transform(9);
  model->GetColorTransform(transform.data());
  InsertDoubles(header, Format::ColorTransformAttribute, transform);
  std::vector<double> tiling(2);
  model->GetTiling(tiling.data());
  InsertDoubles(header, Format::TilingAttribute, tiling);
  for (int c = 0; c < channels; ++c)
  {
    InsertDoubles(
      header, Format::PerChannel(Format::SpectrumAttribute, c), Values(model->GetSpectrum(c)));
    InsertDoubles(header, Format::PerChannel(Format::GeometryScalesAttribute, c),
      Values(model->GetGeometryScales(c)));
    InsertDoubles(
      header, Format::PerChannel(Format::PAFScalesAttribute, c), Values(model->GetPAFScales(c)));
  }
  if (vtkDataArray* energy = fd->GetArray(Format::TotalEnergyArray))
  {
    InsertDoubles(header, Format::TotalEnergyAttribute, Values(energy));
  }
  if (hasGrid)
  {
    header.insert(Format::AngularGridAttribute,
      Exr::MakeOpaque(Format::Int32ArrayType, EncodeInt32s({ g[0], g[1], g[2], g[3] })));
  }
  InsertDoubles(
    header, Format::ViewDirectionsAttribute, Values(fd->GetArray(vtkBTFSample::VIEW_DIRECTIONS())));
  InsertDoubles(header, Format::LightDirectionsAttribute,
    Values(fd->GetArray(vtkBTFSample::LIGHT_DIRECTIONS())));

  PartSource geometry, pafs;
  for (int c = 0; c < channels; ++c)
  {
    geometry.Arrays.push_back(model->GetGeometryMaps(c));
    geometry.Scales.push_back(model->GetGeometryScales(c));
    pafs.Arrays.push_back(model->GetPAFs(c));
    pafs.Scales.push_back(model->GetPAFScales(c));
  }
  geometry.Width = w;
  geometry.Height = h;
  geometry.What = "geometry map";
  // File scanlines run down, VTK's rows up.
  geometry.Tuple = [w, h](int u, int r) { return Format::GeometryTuple(w, h, u, r); };
  geometry.Describe = [w](vtkIdType t)
  { return "texel (" + std::to_string(t % w) + ", " + std::to_string(t / w) + ")"; };
  pafs.Width = pafWidth;
  pafs.Height = pafHeight;
  pafs.What = "PAF";
  pafs.Tuple = [pafWidth](int u, int r) { return Format::PAFTuple(pafWidth, u, r); };
  pafs.Describe = [](vtkIdType k) { return "image " + std::to_string(k); };

  unsigned long code = vtkErrorCode::NoError;
  const std::string error = Exr::WriteAtomically(
    name,
    [&](Imf::OStream& stream)
    {
      // Single-threaded: the bytes then depend only on the model.
      Imf::MultiPartOutputFile file(stream, headers, 2, false, 0);
      if (type == Imf::FLOAT)
      {
        WriteParts<float>(file, quantization, geometry, pafs, n, this);
      }
      else if (type == Imf::HALF)
      {
        WriteParts<half>(file, quantization, geometry, pafs, n, this);
      }
      else
      {
        WriteParts<uint32_t>(file, quantization, geometry, pafs, n, this);
      }
    },
    code);
  if (!error.empty())
  {
    return fail(code, error);
  }
  std::error_code ec;
  const auto size = std::filesystem::file_size(name, ec);
  this->FileSize = ec ? 0 : static_cast<vtkTypeInt64>(size);
  this->SetErrorCode(vtkErrorCode::NoError);
}

//------------------------------------------------------------------------------
void vtkBTFModelWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "FileSize: " << this->FileSize << "\n";
}
