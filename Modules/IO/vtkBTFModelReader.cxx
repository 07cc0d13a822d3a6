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
};

// Check the headers against the format (vtkBTFModelFileFormat.h) and the
// file's length.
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
  if (!problem.empty())
  {
    return problem;
  }
  std::ostringstream msg;
  const RawAttribute* attribute = nullptr;

  // The parts, by name.
  const char* partNames[2] = { Format::GeometryPart, Format::PAFPart };
  std::vector<std::string> partNamesSeen;
  for (size_t p = 0; p < scanned.Parts.size(); ++p)
  {
    msg.str("");
    msg << "the header of part " << p;
    if (!(problem = Exr::FindAttribute(scanned.Parts[p], "name", "string", attribute, msg.str()))
           .empty())
    {
      return problem;
    }
    partNamesSeen.push_back(attribute->Bytes);
  }
  // A missing part first: it says more than the unknown one that took its
  // place.
  for (int q = 0; q < 2; ++q)
  {
    for (size_t p = 0; p < partNamesSeen.size(); ++p)
    {
      if (partNamesSeen[p] == partNames[q])
      {
        if (header.PartIndex[q] >= 0)
        {
          return "the file has two parts '" + partNamesSeen[p] + "'";
        }
        header.PartIndex[q] = static_cast<int>(p);
      }
    }
    if (header.PartIndex[q] < 0)
    {
      return "the file has no part '" + std::string(partNames[q]) + "'";
    }
  }
  for (const std::string& partName : partNamesSeen)
  {
    if (partName != partNames[0] && partName != partNames[1])
    {
      return "the file has a part '" + partName + "', which a vtkbtf model file has not";
    }
  }
  const Exr::AttributeMap& attributes = scanned.Parts[header.PartIndex[0]];
  const std::string where = "the header of part 'geometry'";
  auto find = [&](const char* attributeName, const char* type, const RawAttribute*& out)
  { return Exr::FindAttribute(attributes, attributeName, type, out, where); };

  if (attributes.find(Format::FormatAttribute) == attributes.end())
  {
    return "an OpenEXR file without the vtkbtfFormat tag, not a vtkbtf model file";
  }
  if (!(problem = find(Format::FormatAttribute, "string", attribute)).empty())
  {
    return problem;
  }
  if (attribute->Bytes != Format::FormatTag)
  {
    return "the vtkbtfFormat tag is '" + attribute->Bytes + "', expected '" + Format::FormatTag +
      "'";
  }
  if (!(problem = find(Format::VersionAttribute, "int", attribute)).empty())
  {
    return problem;
  }
  header.Version = attribute->Bytes.size() == 4 ? Int32At(attribute->Bytes, 0) : -1;
  if (header.Version < Format::OldestVersion || header.Version > Format::Version)
  {
    msg.str("");
    msg << "vtkbtf model file version " << header.Version
        << " is not supported (this reader reads versions " << Format::OldestVersion << " to "
        << Format::Version << ")";
    return msg.str();
  }

  auto readInt = [&](const char* attributeName, int& out) -> std::string
  {
    std::string error = find(attributeName, "int", attribute);
    if (!error.empty())
    {
      return error;
    }
    if (attribute->Bytes.size() != 4)
    {
      return "the " + std::string(attributeName) + " attribute is not one int";
    }
    out = Int32At(attribute->Bytes, 0);
    return std::string();
  };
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
  for (const IntField& field : ints)
  {
    if (!(problem = readInt(field.Name, *field.Value)).empty())
    {
      return problem;
    }
    if (*field.Value < field.Min || *field.Value > field.Max ||
      (field.Value == &header.Channels && header.Channels == 2))
    {
      msg.str("");
      msg << "the " << field.Name << " attribute is " << *field.Value << ", outside [" << field.Min
          << ", " << field.Max << "]"
          << (field.Value == &header.Channels ? " (a model has 1 or 3 channels)" : "");
      return msg.str();
    }
  }
  if (header.Version < 2 && header.Quantization == vtkBTFModel::Int8)
  {
    msg.str("");
    msg << "an Int8 model in vtkbtf model file version " << header.Version
        << " (levels stored as halves) is not read any more: this reader reads Int8 models from "
           "version 2 on (one byte a level)";
    return msg.str();
  }
  const int w = header.Width, h = header.Height, m = header.Images, n = header.Terms;
  const int channels = header.Channels;
  if (static_cast<int64_t>(n) * channels > 1000000)
  {
    msg.str("");
    msg << "the model's " << channels << " x " << n << " terms are more than a file can hold";
    return msg.str();
  }

  if (attributes.count(Format::AngularGridAttribute))
  {
    if (!(problem = find(Format::AngularGridAttribute, Format::Int32ArrayType, attribute)).empty())
    {
      return problem;
    }
    if (attribute->Bytes.size() != 16)
    {
      return "the vtkbtfAngularGrid attribute is not 4 ints";
    }
    int64_t images = 1;
    for (int d = 0; d < 4; ++d)
    {
      header.Grid[d] = Int32At(attribute->Bytes, 4 * d);
      // Each factor at most M keeps the product from overflowing.
      if (header.Grid[d] < 1 || header.Grid[d] > m)
      {
        images = -1;
        break;
      }
      images *= header.Grid[d];
    }
    if (images != m)
    {
      msg.str("");
      msg << "the angular grid " << header.Grid[0] << " x " << header.Grid[1] << " x "
          << header.Grid[2] << " x " << header.Grid[3] << " does not have the model's " << m
          << " images";
      return msg.str();
    }
    header.HasGrid = true;
  }
  Format::PAFImageSize(header.HasGrid, header.Grid, m, header.PAFWidth, header.PAFHeight);

  // Both parts: type, data window, compression, chunks, channels.
  const int sizes[2][2] = { { w, h }, { header.PAFWidth, header.PAFHeight } };
  const bool packed = header.Quantization == vtkBTFModel::Int8;
  const int wantedType = header.Quantization == vtkBTFModel::Float32
    ? Imf::FLOAT
    : (header.Quantization == vtkBTFModel::Float16 ? Imf::HALF : Imf::UINT);
  const char* wantedTypeName =
    wantedType == Imf::FLOAT ? "float" : (wantedType == Imf::HALF ? "half" : "uint");
  const int slots = Format::FileChannels(packed, n);
  uint64_t chunks = 0;
  double minimumPayload = 0.0;
  for (int q = 0; q < 2; ++q)
  {
    const Exr::AttributeMap& part = scanned.Parts[header.PartIndex[q]];
    const std::string partWhere = "the header of part '" + std::string(partNames[q]) + "'";
    auto findIn = [&](const char* attributeName, const char* type)
    { return Exr::FindAttribute(part, attributeName, type, attribute, partWhere); };
    if (!(problem = findIn("type", "string")).empty())
    {
      return problem;
    }
    if (attribute->Bytes != "scanlineimage")
    {
      return "part '" + std::string(partNames[q]) + "' is of type '" + attribute->Bytes +
        "', expected 'scanlineimage'";
    }
    if (!(problem = findIn("dataWindow", "box2i")).empty())
    {
      return problem;
    }
    int32_t window[4];
    if (!(problem = Exr::DataWindow(*attribute, window)).empty())
    {
      return problem;
    }
    const int pw = sizes[q][0], ph = sizes[q][1];
    if (window[0] != 0 || window[1] != 0 || window[2] != pw - 1 || window[3] != ph - 1)
    {
      msg.str("");
      msg << "the data window (" << window[0] << ", " << window[1] << ") - (" << window[2] << ", "
          << window[3] << ") of part '" << partNames[q]
          << "' does not match the model, which needs (0, 0) - (" << pw - 1 << ", " << ph - 1
          << ")";
      return msg.str();
    }
    if (!(problem = findIn("compression", "compression")).empty())
    {
      return problem;
    }
    int linesPerBlock = 1;
    double maxRatio = 1.0;
    if (!(problem = Exr::LosslessCompression(*attribute, linesPerBlock, maxRatio)).empty())
    {
      return problem;
    }
    if (!(problem = findIn("chunkCount", "int")).empty())
    {
      return problem;
    }
    const int64_t expectedChunks = (static_cast<int64_t>(ph) + linesPerBlock - 1) / linesPerBlock;
    if (attribute->Bytes.size() != 4 || Int32At(attribute->Bytes, 0) != expectedChunks)
    {
      msg.str("");
      msg << "part '" << partNames[q] << "' claims "
          << (attribute->Bytes.size() == 4 ? Int32At(attribute->Bytes, 0) : -1)
          << " chunks, its data window and compression make " << expectedChunks;
      return msg.str();
    }
    chunks += static_cast<uint64_t>(expectedChunks);
    if (!(problem = findIn("channels", "chlist")).empty())
    {
      return problem;
    }
    std::map<std::string, int> types;
    if (!(problem = Exr::ChannelTypes(*attribute, types)).empty())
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
          return "part '" + std::string(partNames[q]) + "' has no channel " + channel;
        }
        if (it->second != wantedType)
        {
          return "channel " + channel + " of part '" + partNames[q] +
            "' is not of the pixel type of " + (packed ? "an " : "a ") +
            QuantizationName(header.Quantization) + " model (" + wantedTypeName + ")";
        }
      }
    }
    for (const auto& channel : types)
    {
      if (!expected.count(channel.first))
      {
        return "part '" + std::string(partNames[q]) + "' has a channel " + channel.first +
          ", which a model of " + std::to_string(channels) + " channels and " + std::to_string(n) +
          " terms has not";
      }
    }
    minimumPayload += static_cast<double>(pw) * ph * channels * slots *
      (wantedType == Imf::HALF ? 2 : 4) / maxRatio;
  }

  // The offset tables (8 bytes per chunk) follow the headers; the chunks
  // cannot decode to more than maxRatio times what is left.
  const uint64_t tablesEnd = scanned.HeaderEnd + 8 * chunks;
  if (tablesEnd > scanned.FileSize)
  {
    msg.str("");
    msg << "the file is truncated: it ends inside its offset tables (" << scanned.FileSize
        << " bytes, the tables of " << chunks << " chunks end at " << tablesEnd << ")";
    return msg.str();
  }
  if (minimumPayload > static_cast<double>(scanned.FileSize - tablesEnd))
  {
    msg.str("");
    msg << "the header claims a model of " << w << " x " << h << " texels, " << m << " images and "
        << n << " terms, more than the file's " << scanned.FileSize << " bytes can hold";
    return msg.str();
  }

  // The arrays of doubles, their sizes given by the model's.
  auto readDoubles = [&](const std::string& attributeName, int64_t count,
                       std::vector<double>& out) -> std::string
  {
    std::string error = find(attributeName.c_str(), Format::DoubleArrayType, attribute);
    if (!error.empty())
    {
      return error;
    }
    const size_t bytes = attribute->Bytes.size();
    if ((count >= 0 && bytes != 8 * static_cast<uint64_t>(count)) || bytes % 8 != 0)
    {
      std::ostringstream sizes;
      sizes << "the " << attributeName << " attribute holds " << bytes << " bytes, expected ";
      if (count >= 0)
      {
        sizes << count << " doubles (" << 8 * count << " bytes)";
      }
      else
      {
        sizes << "a whole number of doubles";
      }
      return sizes.str();
    }
    out = vtkBTFSampleFileFormat::DecodeDoubles(attribute->Bytes.data(), bytes / 8);
    for (double v : out)
    {
      if (!std::isfinite(v))
      {
        return "the " + attributeName + " attribute holds a value that is not finite";
      }
    }
    return std::string();
  };
  std::vector<double> values;
  if (!(problem = readDoubles(Format::ColorTransformAttribute, 9, values)).empty())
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
  if (!(problem = readDoubles(Format::TilingAttribute, 2, values)).empty())
  {
    return problem;
  }
  std::copy(values.begin(), values.end(), header.Tiling);
  header.Spectra.resize(channels);
  header.GeometryScales.resize(channels);
  header.PAFScales.resize(channels);
  for (int c = 0; c < channels; ++c)
  {
    if (!(problem =
            readDoubles(Format::PerChannel(Format::SpectrumAttribute, c), -1, header.Spectra[c]))
           .empty() ||
      !(problem = readDoubles(
          Format::PerChannel(Format::GeometryScalesAttribute, c), n, header.GeometryScales[c]))
         .empty() ||
      !(problem =
          readDoubles(Format::PerChannel(Format::PAFScalesAttribute, c), n, header.PAFScales[c]))
         .empty())
    {
      return problem;
    }
    if (header.Quantization == vtkBTFModel::Int8)
    {
      for (int s = 0; s < 2; ++s)
      {
        const std::vector<double>& scales = s == 0 ? header.GeometryScales[c] : header.PAFScales[c];
        for (int i = 0; i < n; ++i)
        {
          if (!(scales[i] > 0.0))
          {
            msg.str("");
            msg << "the " << (s == 0 ? "geometry" : "PAF") << " scale of term " << i
                << " of channel " << c << " is " << scales[i]
                << "; an Int8 model needs positive scales";
            return msg.str();
          }
        }
      }
    }
  }
  if (attributes.count(Format::TotalEnergyAttribute))
  {
    if (!(problem = readDoubles(Format::TotalEnergyAttribute, channels, header.Energy)).empty())
    {
      return problem;
    }
    header.HasEnergy = true;
  }
  if (!(problem =
          readDoubles(Format::ViewDirectionsAttribute, 3 * static_cast<int64_t>(m), header.Views))
         .empty() ||
    !(problem =
        readDoubles(Format::LightDirectionsAttribute, 3 * static_cast<int64_t>(m), header.Lights))
       .empty())
  {
    return problem;
  }
  // The directions (and grid) as a sample holds them, checked as vtkBTFSample
  // checks a sample's.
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
  problem = vtkBTFSample::ValidateDirections(fd, m);
  if (!problem.empty())
  {
    return "the file's directions are not those of a BTF sample: " + problem;
  }
  return std::string();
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
  return Exr::OpenAndParse(stream, [&] { return ParseHeader(stream, header); }).empty() ? 1 : 0;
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
