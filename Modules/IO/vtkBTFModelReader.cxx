#include "vtkBTFModelReader.h"

#include "vtkBTFModel.h"
#include "vtkBTFModelFileFormat.h"
#include "vtkBTFOpenEXRHelpers.h"
#include "vtkBTFSample.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"

#include <ImfFrameBuffer.h>
#include <ImfInputPart.h>
#include <ImfMultiPartInputFile.h>
#include <ImfPixelType.h>
#include <ImfThreading.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <map>
#include <new>
#include <set>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

vtkStandardNewMacro(vtkBTFModelReader);

namespace
{
namespace Format = vtkBTFModelFileFormat;
namespace Exr = vtkBTFOpenEXRHelpers;
using Exr::Int32At;
using Exr::RawAttribute;

const char* QuantizationName(int q)
{
  return q == vtkBTFModel::Float32 ? "Float32" : (q == vtkBTFModel::Float16 ? "Float16" : "Int8");
}

// What the reader needs from the headers, every size checked against the
// file.
struct ModelHeader
{
  int Version = 0;
  int Width = 0, Height = 0, Images = 0, Terms = 0, Channels = 0;
  int ColorModel = 0, LightCosineFactor = 0, Quantization = 0;
  double Transform[9];
  double Tiling[2];
  std::vector<std::vector<double>> Spectra, GeometryScales, PAFScales;
  bool HasEnergy = false;
  std::vector<double> Energy;
  bool HasGrid = false;
  int Grid[4] = { 0, 0, 0, 0 };
  std::vector<double> Views, Lights;
  int PAFWidth = 0, PAFHeight = 0;
  int PartIndex[2] = { -1, -1 }; // geometry, pafs
  // The offset tables (CheckChunks).
  uint64_t TablesStart = 0, FileSize = 0, Chunks = 0;
};

const char* const PartNames[2] = { Format::GeometryPart, Format::PAFPart };

// The parts by name: header.PartIndex of each, no other part.
std::string FindParts(const Exr::ScannedHeader& scanned, ModelHeader& header)
{
  std::vector<std::string> seen;
  for (size_t p = 0; p < scanned.Parts.size(); ++p)
  {
    const RawAttribute* attribute = nullptr;
    const std::string problem = Exr::FindAttribute(
      scanned.Parts[p], "name", "string", attribute, "the header of part " + std::to_string(p));
    if (!problem.empty())
    {
      return problem;
    }
    seen.push_back(attribute->Bytes);
  }
  // A missing part first: it says more than the unknown one that took its
  // place.
  for (int q = 0; q < 2; ++q)
  {
    for (size_t p = 0; p < seen.size(); ++p)
    {
      if (seen[p] == PartNames[q])
      {
        if (header.PartIndex[q] >= 0)
        {
          return "the file has two parts '" + seen[p] + "'";
        }
        header.PartIndex[q] = static_cast<int>(p);
      }
    }
    if (header.PartIndex[q] < 0)
    {
      return "the file has no part '" + std::string(PartNames[q]) + "'";
    }
  }
  for (const std::string& partName : seen)
  {
    if (partName != PartNames[0] && partName != PartNames[1])
    {
      return "the file has a part '" + partName + "', which a vtkbtf model file has not";
    }
  }
  return std::string();
}

// Tag, version, the int attributes and the angular grid (part "geometry").
std::string ReadCounts(const Exr::PartHeader& part, ModelHeader& header)
{
  std::string problem =
    part.FormatTag(Format::FormatAttribute, Format::FormatTag, "a vtkbtf model file");
  if (!problem.empty() ||
    !(problem = part.Version(Format::VersionAttribute, Format::OldestVersion, Format::Version,
        "vtkbtf model file", header.Version))
       .empty())
  {
    return problem;
  }
  struct IntField
  {
    const char* Name;
    int* Value;
    int Min, Max;
  };
  const IntField ints[] = { { Format::WidthAttribute, &header.Width, 1, INT_MAX },
    { Format::HeightAttribute, &header.Height, 1, INT_MAX },
    { Format::ImagesAttribute, &header.Images, 1, INT_MAX / 24 },
    { Format::TermsAttribute, &header.Terms, 1, 1000000 },
    { Format::ChannelsAttribute, &header.Channels, 1, 3 },
    { Format::ColorModelAttribute, &header.ColorModel, vtkBTFModel::RGB, vtkBTFModel::LogRGB },
    { Format::LightCosineFactorAttribute, &header.LightCosineFactor, 0, 1 },
    { Format::QuantizationAttribute, &header.Quantization, vtkBTFModel::Float32,
      vtkBTFModel::Int8 } };
  std::ostringstream msg;
  for (const IntField& field : ints)
  {
    if (!(problem = part.Int(field.Name, *field.Value)).empty())
    {
      return problem;
    }
    if (*field.Value < field.Min || *field.Value > field.Max ||
      (field.Value == &header.Channels && header.Channels == 2))
    {
      msg << "the " << field.Name << " attribute is " << *field.Value << ", outside [" << field.Min
          << ", " << field.Max << "]"
          << (field.Value == &header.Channels ? " (a model has 1 or 3 channels)" : "");
      return msg.str();
    }
  }
  if (header.Version < 2 && header.Quantization == vtkBTFModel::Int8)
  {
    msg << "an Int8 model in vtkbtf model file version " << header.Version
        << " (levels stored as halves) is not read any more: this reader reads Int8 models from "
           "version 2 on (one byte a level)";
    return msg.str();
  }
  if (static_cast<int64_t>(header.Terms) * header.Channels > 1000000)
  {
    msg << "the model's " << header.Channels << " x " << header.Terms
        << " terms are more than a file can hold";
    return msg.str();
  }
  problem = part.AngularGrid(Format::AngularGridAttribute, Format::Int32ArrayType, header.Images,
    "the model's", header.HasGrid, header.Grid);
  Format::PAFImageSize(
    header.HasGrid, header.Grid, header.Images, header.PAFWidth, header.PAFHeight);
  return problem;
}

// Both parts' type, data window, compression, chunks and channels, and
// their pixels against the file's length.
std::string CheckPixelParts(const Exr::ScannedHeader& scanned, ModelHeader& header)
{
  const int n = header.Terms, channels = header.Channels;
  const int sizes[2][2] = { { header.Width, header.Height },
    { header.PAFWidth, header.PAFHeight } };
  const bool packed = header.Quantization == vtkBTFModel::Int8;
  const int wantedType = header.Quantization == vtkBTFModel::Float32
    ? Imf::FLOAT
    : (header.Quantization == vtkBTFModel::Float16 ? Imf::HALF : Imf::UINT);
  const char* wantedTypeName =
    wantedType == Imf::FLOAT ? "float" : (wantedType == Imf::HALF ? "half" : "uint");
  const int slots = Format::FileChannels(packed, n);
  uint64_t chunks = 0;
  double minimumPayload = 0.0;
  std::ostringstream msg;
  for (int q = 0; q < 2; ++q)
  {
    const std::string partName = PartNames[q];
    const Exr::PartHeader part(scanned.Parts[header.PartIndex[q]], partName);
    const RawAttribute* attribute = nullptr;
    std::string problem = part.Find("type", "string", attribute);
    if (!problem.empty())
    {
      return problem;
    }
    if (attribute->Bytes != "scanlineimage")
    {
      return "part '" + partName + "' is of type '" + attribute->Bytes +
        "', expected 'scanlineimage'";
    }
    const int pw = sizes[q][0], ph = sizes[q][1];
    int linesPerBlock = 1;
    double maxRatio = 1.0;
    if (!(problem = part.DataWindow(pw, ph, "the model")).empty() ||
      !(problem = part.Compression(linesPerBlock, maxRatio)).empty() ||
      !(problem = part.Find("chunkCount", "int", attribute)).empty())
    {
      return problem;
    }
    const int64_t expectedChunks = (static_cast<int64_t>(ph) + linesPerBlock - 1) / linesPerBlock;
    if (attribute->Bytes.size() != 4 || Int32At(attribute->Bytes, 0) != expectedChunks)
    {
      msg << "part '" << partName << "' claims "
          << (attribute->Bytes.size() == 4 ? Int32At(attribute->Bytes, 0) : -1)
          << " chunks, its data window and compression make " << expectedChunks;
      return msg.str();
    }
    chunks += static_cast<uint64_t>(expectedChunks);
    std::map<std::string, int> types;
    if (!(problem = part.Channels(types)).empty())
    {
      return problem;
    }
    std::set<std::string> expected;
    for (int c = 0; c < channels; ++c)
    {
      for (int j = 0; j < slots; ++j)
      {
        const std::string channel = Format::FileChannelName(packed, c, j, n);
        expected.insert(channel);
        auto it = types.find(channel);
        if (it == types.end())
        {
          return "part '" + partName + "' has no channel " + channel;
        }
        if (it->second != wantedType)
        {
          return "channel " + channel + " of part '" + partName + "' is not of the pixel type of " +
            (packed ? "an " : "a ") + QuantizationName(header.Quantization) + " model (" +
            wantedTypeName + ")";
        }
      }
    }
    for (const auto& channel : types)
    {
      if (!expected.count(channel.first))
      {
        return "part '" + partName + "' has a channel " + channel.first + ", which a model of " +
          std::to_string(channels) + " channels and " + std::to_string(n) + " terms has not";
      }
    }
    minimumPayload += static_cast<double>(pw) * ph * channels * slots *
      (wantedType == Imf::HALF ? 2 : 4) / maxRatio;
  }
  msg << "a model of " << header.Width << " x " << header.Height << " texels, " << header.Images
      << " images and " << n << " terms";
  header.TablesStart = scanned.HeaderEnd;
  header.FileSize = scanned.FileSize;
  header.Chunks = chunks;
  return Exr::CheckPixelData(scanned, chunks, minimumPayload, msg.str());
}

// The arrays of doubles of part "geometry", their sizes given by the
// model's.
std::string ReadArrays(const Exr::PartHeader& part, ModelHeader& header)
{
  const int n = header.Terms, channels = header.Channels;
  const char* type = Format::DoubleArrayType;
  std::vector<double> values;
  std::string problem = part.Doubles(Format::ColorTransformAttribute, type, 9, true, values);
  if (!problem.empty())
  {
    return problem;
  }
  std::copy(values.begin(), values.end(), header.Transform);
  {
    vtkNew<vtkBTFModel> probe;
    if (!probe->SetColorTransform(header.Transform))
    {
      return "the colour transform in the vtkbtfColorTransform attribute is singular";
    }
  }
  if (!(problem = part.Doubles(Format::TilingAttribute, type, 2, true, values)).empty())
  {
    return problem;
  }
  std::copy(values.begin(), values.end(), header.Tiling);
  header.Spectra.resize(channels);
  header.GeometryScales.resize(channels);
  header.PAFScales.resize(channels);
  for (int c = 0; c < channels; ++c)
  {
    if (!(problem = part.Doubles(
            Format::PerChannel(Format::SpectrumAttribute, c), type, -1, true, header.Spectra[c]))
           .empty() ||
      !(problem = part.Doubles(Format::PerChannel(Format::GeometryScalesAttribute, c), type, n,
          true, header.GeometryScales[c]))
         .empty() ||
      !(problem = part.Doubles(
          Format::PerChannel(Format::PAFScalesAttribute, c), type, n, true, header.PAFScales[c]))
         .empty())
    {
      return problem;
    }
    for (int s = 0; header.Quantization == vtkBTFModel::Int8 && s < 2; ++s)
    {
      const std::vector<double>& scales = s == 0 ? header.GeometryScales[c] : header.PAFScales[c];
      for (int i = 0; i < n; ++i)
      {
        if (!(scales[i] > 0.0))
        {
          std::ostringstream msg;
          msg << "the " << (s == 0 ? "geometry" : "PAF") << " scale of term " << i << " of channel "
              << c << " is " << scales[i] << "; an Int8 model needs positive scales";
          return msg.str();
        }
      }
    }
  }
  if (part.Has(Format::TotalEnergyAttribute))
  {
    if (!(problem = part.Doubles(Format::TotalEnergyAttribute, type, channels, true, header.Energy))
           .empty())
    {
      return problem;
    }
    header.HasEnergy = true;
  }
  const int64_t directions = 3 * static_cast<int64_t>(header.Images);
  if (!(problem =
          part.Doubles(Format::ViewDirectionsAttribute, type, directions, true, header.Views))
         .empty())
  {
    return problem;
  }
  return part.Doubles(Format::LightDirectionsAttribute, type, directions, true, header.Lights);
}

// The directions (and grid) as a sample holds them, checked as vtkBTFSample
// checks a sample's.
std::string CheckDirections(ModelHeader& header)
{
  const int m = header.Images;
  vtkNew<vtkFieldData> fd;
  for (int d = 0; d < 2; ++d)
  {
    vtkNew<vtkDoubleArray> directions;
    directions->SetName(
      d == 0 ? vtkBTFSample::VIEW_DIRECTIONS() : vtkBTFSample::LIGHT_DIRECTIONS());
    directions->SetNumberOfComponents(3);
    directions->SetArray(d == 0 ? header.Views.data() : header.Lights.data(), 3 * m, 1);
    fd->AddArray(directions);
  }
  if (header.HasGrid)
  {
    vtkNew<vtkIntArray> grid;
    grid->SetName(vtkBTFSample::ANGULAR_GRID());
    grid->SetNumberOfTuples(4);
    for (int d = 0; d < 4; ++d)
    {
      grid->SetValue(d, header.Grid[d]);
    }
    fd->AddArray(grid);
  }
  const std::string problem = vtkBTFSample::ValidateDirections(fd, m);
  return problem.empty() ? problem
                         : "the file's directions are not those of a BTF sample: " + problem;
}

// Check the headers against the format (vtkBTFModelFileFormat.h) and the
// file's length, step by step.
std::string ParseHeader(Exr::InputStream& stream, ModelHeader& header)
{
  Exr::ScannedHeader scanned;
  std::string problem = Exr::ScanHeader(
    stream, true, "a vtkbtf model file",
    [](const std::string& attributeName)
    {
      return attributeName == "name" || attributeName == "type" || attributeName == "chunkCount" ||
        attributeName == "dataWindow" || attributeName == "compression" ||
        attributeName == "channels" || attributeName.compare(0, 6, "vtkbtf") == 0;
    },
    scanned);
  if (!problem.empty() || !(problem = FindParts(scanned, header)).empty())
  {
    return problem;
  }
  const Exr::PartHeader geometry(scanned.Parts[header.PartIndex[0]], Format::GeometryPart);
  if (!(problem = ReadCounts(geometry, header)).empty() ||
    !(problem = CheckPixelParts(scanned, header)).empty() ||
    !(problem = ReadArrays(geometry, header)).empty())
  {
    return problem;
  }
  return CheckDirections(header);
}

// One part's pixels into the model's arrays, decoding each value.
struct PartTarget
{
  std::vector<vtkFloatArray*> Arrays;
  const std::vector<std::vector<double>>* Scales = nullptr;
  int Width = 0, Height = 0;
  std::function<vtkIdType(int, int)> Tuple;
  std::function<std::string(vtkIdType)> Describe;
  const char* Part = "";
};

// "part 'pafs', channel c0.t01 (term 1 of channel 0) at image 5 has the
// <what>", naming a value of one pixel in messages.
std::string ValueAt(const PartTarget& target, const std::string& channel, int c, int i,
  vtkIdType tuple, const std::string& what)
{
  return "part '" + std::string(target.Part) + "', channel " + channel + " (term " +
    std::to_string(i) + " of channel " + std::to_string(c) + ") at " + target.Describe(tuple) +
    " has the " + what;
}

// The values of colour channel c of one pixel into dst: from float file
// values (FLOAT, or HALF that OpenEXR converts exactly), which must be
// finite.
std::string DecodeFloats(
  const float* src, float* dst, int terms, const PartTarget& target, int c, vtkIdType tuple)
{
  for (int i = 0; i < terms; ++i)
  {
    if (!std::isfinite(src[i]))
    {
      std::ostringstream value;
      value << "value " << src[i] << ", which is not finite";
      return ValueAt(target, Format::ChannelName(c, i), c, i, tuple, value.str());
    }
    dst[i] = src[i];
  }
  return std::string();
}

// The same from Int8 words of four levels (vtkBTFModelFileFormat.h), the
// bytes after the last term 0; each value is the level times its term's
// scale, which must be a finite float.
std::string DecodeLevels(
  const uint32_t* src, float* dst, int terms, const PartTarget& target, int c, vtkIdType tuple)
{
  const std::vector<double>& scales = (*target.Scales)[c];
  for (int i = 0; i < terms; ++i)
  {
    const int j = i / Format::LevelsPerWord;
    const double level = Format::ByteLevel(Format::ByteOf(src[j], i % Format::LevelsPerWord));
    // The same product as vtkBTFQuantize's, so the same float.
    const float value = static_cast<float>(level * scales[i]);
    if (!std::isfinite(value))
    {
      std::ostringstream what;
      what << "level " << level << ", whose value with the term's scale " << scales[i]
           << " overflows a float";
      return ValueAt(target, Format::PackedChannelName(c, j, terms), c, i, tuple, what.str());
    }
    dst[i] = value;
  }
  const int word = Format::Int8Words(terms) - 1;
  for (int b = terms - Format::LevelsPerWord * word; b < Format::LevelsPerWord; ++b)
  {
    if (Format::ByteOf(src[word], b) != 0)
    {
      std::ostringstream msg;
      msg << "part '" << target.Part << "', channel " << Format::PackedChannelName(c, word, terms)
          << " at " << target.Describe(tuple) << " has the byte " << Format::ByteOf(src[word], b)
          << " after its last term (" << terms - 1 << "), where 0 belongs";
      return msg.str();
    }
  }
  return std::string();
}

// One part in blocks of at most 16 scanlines; T is float (Float32, Float16)
// or uint32_t (Int8).
template <typename T>
std::string ReadPart(Imf::InputPart& part, const PartTarget& target, int terms,
  vtkBTFModelReader* self, double progress0, double progress1)
{
  constexpr bool packed = std::is_same<T, uint32_t>::value;
  const int channels = static_cast<int>(target.Arrays.size());
  const int slots = Format::FileChannels(packed, terms);
  const size_t perPixel = static_cast<size_t>(channels) * slots;
  // 16 scanlines at a time (a ZIP block), no more than the part has.
  const int rowsPerBlock = std::min(16, target.Height);
  std::vector<T> buffer(perPixel * target.Width * rowsPerBlock);
  const size_t xStride = perPixel * sizeof(T);
  for (int r0 = 0; r0 < target.Height; r0 += rowsPerBlock)
  {
    const int rows = std::min(rowsPerBlock, target.Height - r0);
    Imf::FrameBuffer frameBuffer;
    for (int c = 0; c < channels; ++c)
    {
      for (int j = 0; j < slots; ++j)
      {
        // OpenEXR converts half to float exactly; UINT is read as it is.
        frameBuffer.insert(Format::FileChannelName(packed, c, j, terms),
          Imf::Slice::Make(packed ? Imf::UINT : Imf::FLOAT,
            buffer.data() + static_cast<size_t>(c) * slots + j, Imath::V2i(0, r0), target.Width,
            rows, xStride, xStride * target.Width));
      }
    }
    part.setFrameBuffer(frameBuffer);
    part.readPixels(r0, r0 + rows - 1);
    for (int r = 0; r < rows; ++r)
    {
      for (int u = 0; u < target.Width; ++u)
      {
        const vtkIdType tuple = target.Tuple(u, r0 + r);
        const T* src = buffer.data() + (static_cast<size_t>(r) * target.Width + u) * perPixel;
        for (int c = 0; c < channels; ++c)
        {
          float* dst = target.Arrays[c]->GetPointer(tuple * terms);
          const T* pixel = src + static_cast<size_t>(c) * slots;
          std::string problem;
          if constexpr (packed)
          {
            problem = DecodeLevels(pixel, dst, terms, target, c, tuple);
          }
          else
          {
            problem = DecodeFloats(pixel, dst, terms, target, c, tuple);
          }
          if (!problem.empty())
          {
            return problem;
          }
        }
      }
    }
    self->UpdateProgress(
      progress0 + (progress1 - progress0) * static_cast<double>(r0 + rows) / target.Height);
  }
  return std::string();
}

template <typename T>
std::string ReadParts(Imf::MultiPartInputFile& file, const int partIndex[2],
  const PartTarget& geometry, const PartTarget& pafs, int terms, vtkBTFModelReader* self)
{
  Imf::InputPart geometryPart(file, partIndex[0]);
  const std::string problem = ReadPart<T>(geometryPart, geometry, terms, self, 0.0, 0.5);
  if (!problem.empty())
  {
    return problem;
  }
  Imf::InputPart pafPart(file, partIndex[1]);
  return ReadPart<T>(pafPart, pafs, terms, self, 0.5, 1.0);
}
}

//------------------------------------------------------------------------------
vtkBTFModelReader::vtkBTFModelReader()
{
  this->SetNumberOfInputPorts(0);
}

//------------------------------------------------------------------------------
vtkBTFModelReader::~vtkBTFModelReader()
{
  this->SetFileName(nullptr);
}

//------------------------------------------------------------------------------
int vtkBTFModelReader::CanReadFile(const char* name)
{
  if (!name)
  {
    return 0;
  }
  Exr::InputStream stream(name);
  ModelHeader header;
  auto parse = [&]
  {
    const std::string problem = ParseHeader(stream, header);
    return problem.empty()
      ? Exr::CheckChunks(stream, header.TablesStart, header.FileSize, header.Chunks, true)
      : problem;
  };
  return Exr::OpenAndParse(stream, parse).empty() ? 1 : 0;
}

//------------------------------------------------------------------------------
int vtkBTFModelReader::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  const std::string name = this->FileName ? this->FileName : "";
  Exr::InputStream stream(name);
  ModelHeader header;
  const std::string problem = name.empty()
    ? "no FileName is set"
    : Exr::OpenAndParse(stream, [&] { return ParseHeader(stream, header); });
  if (!problem.empty())
  {
    vtkErrorMacro(<< "Cannot read model file '" << name << "': " << problem);
    // A failed information pass skips RequestData: do not leave an older
    // model in the output.
    if (vtkBTFModel* output = vtkBTFModel::GetData(outputVector))
    {
      output->Initialize();
    }
    return 0;
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkBTFModelReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkBTFModel* model = vtkBTFModel::GetData(outputVector);
  const std::string name = this->FileName ? this->FileName : "";
  auto fail = [&](const std::string& what)
  {
    vtkErrorMacro(<< "Cannot read model file '" << name << "': " << what);
    if (model)
    {
      model->Initialize();
    }
    return 0;
  };
  if (!model)
  {
    return fail("the output is not a vtkBTFModel");
  }
  model->Initialize();
  if (name.empty())
  {
    return fail("no FileName is set");
  }
  // The file may have changed since RequestInformation.
  Exr::InputStream stream(name);
  ModelHeader header;
  std::string problem = Exr::OpenAndParse(stream, [&] { return ParseHeader(stream, header); });
  if (!problem.empty())
  {
    return fail(problem);
  }
  // The model's size is within what the file can hold (ParseHeader); an
  // allocation may still fail.
  const int w = header.Width, h = header.Height, m = header.Images, n = header.Terms;
  const int channels = header.Channels;
  if (!model->Allocate(w, h, m, n, channels))
  {
    std::ostringstream msg;
    msg << "cannot allocate a model of " << w << " x " << h << " texels, " << m << " images and "
        << n << " terms";
    return fail(msg.str());
  }

  PartTarget geometry, pafs;
  for (int c = 0; c < channels; ++c)
  {
    geometry.Arrays.push_back(model->GetGeometryMaps(c));
    pafs.Arrays.push_back(model->GetPAFs(c));
  }
  geometry.Scales = &header.GeometryScales;
  geometry.Width = w;
  geometry.Height = h;
  geometry.Part = Format::GeometryPart;
  geometry.Tuple = [w, h](int u, int r) { return Format::GeometryTuple(w, h, u, r); };
  geometry.Describe = [w](vtkIdType t)
  { return "texel (" + std::to_string(t % w) + ", " + std::to_string(t / w) + ")"; };
  pafs.Scales = &header.PAFScales;
  pafs.Width = header.PAFWidth;
  pafs.Height = header.PAFHeight;
  pafs.Part = Format::PAFPart;
  const int pafWidth = header.PAFWidth;
  pafs.Tuple = [pafWidth](int u, int r) { return Format::PAFTuple(pafWidth, u, r); };
  pafs.Describe = [](vtkIdType k) { return "image " + std::to_string(k); };
  try
  {
    // No reconstruction of a damaged offset table: such a file is an error.
    stream.seekg(0);
    Imf::MultiPartInputFile file(stream, Imf::globalThreadCount(), false);
    if (file.parts() != 2)
    {
      return fail("OpenEXR sees " + std::to_string(file.parts()) + " parts, expected 2");
    }
    for (int q = 0; q < 2; ++q)
    {
      if (!file.partComplete(header.PartIndex[q]))
      {
        return fail("the file is truncated: some pixel blocks of part '" +
          std::string(q == 0 ? Format::GeometryPart : Format::PAFPart) + "' are missing");
      }
    }
    problem = header.Quantization == vtkBTFModel::Int8
      ? ReadParts<uint32_t>(file, header.PartIndex, geometry, pafs, n, this)
      : ReadParts<float>(file, header.PartIndex, geometry, pafs, n, this);
  }
  catch (const std::bad_alloc&)
  {
    return fail("out of memory");
  }
  catch (const std::exception& e)
  {
    return fail(std::string("OpenEXR: ") + e.what());
  }
  catch (...)
  {
    return fail("OpenEXR failed with an unknown error");
  }
  if (!problem.empty())
  {
    return fail(problem);
  }

  model->SetColorModel(header.ColorModel);
  // The identity is the default; setting it would recompute an inverse
  // that may differ from the default's in the sign of its zeros.
  double current[9];
  model->GetColorTransform(current);
  if (std::memcmp(current, header.Transform, sizeof(current)) != 0)
  {
    model->SetColorTransform(header.Transform);
  }
  model->SetLightCosineFactor(header.LightCosineFactor != 0);
  model->SetQuantization(header.Quantization);
  model->SetTiling(header.Tiling);
  for (int c = 0; c < channels; ++c)
  {
    vtkDoubleArray* spectrum = model->GetSpectrum(c);
    spectrum->SetNumberOfTuples(static_cast<vtkIdType>(header.Spectra[c].size()));
    std::copy(header.Spectra[c].begin(), header.Spectra[c].end(), spectrum->GetPointer(0));
    std::copy(header.GeometryScales[c].begin(), header.GeometryScales[c].end(),
      model->GetGeometryScales(c)->GetPointer(0));
    std::copy(header.PAFScales[c].begin(), header.PAFScales[c].end(),
      model->GetPAFScales(c)->GetPointer(0));
  }
  vtkFieldData* fd = model->GetFieldData();
  for (int d = 0; d < 2; ++d)
  {
    const std::vector<double>& values = d == 0 ? header.Views : header.Lights;
    vtkNew<vtkDoubleArray> directions;
    directions->SetName(
      d == 0 ? vtkBTFSample::VIEW_DIRECTIONS() : vtkBTFSample::LIGHT_DIRECTIONS());
    directions->SetNumberOfComponents(3);
    directions->SetNumberOfTuples(m);
    std::copy(values.begin(), values.end(), directions->GetPointer(0));
    fd->AddArray(directions);
  }
  if (header.HasGrid)
  {
    vtkNew<vtkIntArray> grid;
    grid->SetName(vtkBTFSample::ANGULAR_GRID());
    grid->SetNumberOfTuples(4);
    for (int d = 0; d < 4; ++d)
    {
      grid->SetValue(d, header.Grid[d]);
    }
    fd->AddArray(grid);
  }
  if (header.HasEnergy)
  {
    vtkNew<vtkDoubleArray> energy;
    energy->SetName(Format::TotalEnergyArray);
    energy->SetNumberOfTuples(channels);
    std::copy(header.Energy.begin(), header.Energy.end(), energy->GetPointer(0));
    fd->AddArray(energy);
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkBTFModelReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
}
