#include "vtkBTFSampleReader.h"

#include "vtkBTFSample.h"
#include "vtkBTFSampleFileFormat.h"
#include "vtkDataObject.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <ImfFrameBuffer.h>
#include <ImfInputFile.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

vtkStandardNewMacro(vtkBTFSampleReader);

namespace
{
namespace Format = vtkBTFSampleFileFormat;

// What the reader needs from a header, every size checked against the file.
struct SampleHeader
{
  int X = 0, Y = 0, M = 0;
  bool Half = false;
  bool HasGrid = false;
  int Grid[4] = { 0, 0, 0, 0 };
  std::vector<double> Views, Lights;
};

struct RawAttribute
{
  std::string Type;
  std::string Bytes;
};

int32_t Int32At(const std::string& bytes, size_t offset)
{
  uint32_t bits = 0;
  for (int b = 0; b < 4; ++b)
  {
    bits |= static_cast<uint32_t>(static_cast<unsigned char>(bytes[offset + b])) << (8 * b);
  }
  return static_cast<int32_t>(bits);
}

// Walk the OpenEXR header (magic, version, attribute list) and keep the
// attributes this reader uses. Returns an empty string or the problem.
std::string ScanHeader(const std::string& name, std::map<std::string, RawAttribute>& attributes,
  uint64_t& headerEnd, uint64_t& fileSize)
{
  std::error_code ec;
  if (std::filesystem::is_directory(name, ec))
  {
    return "it is a directory, not a file";
  }
  std::ifstream file(name, std::ios::binary);
  if (!file)
  {
    return "the file does not exist or cannot be opened";
  }
  file.seekg(0, std::ios::end);
  const std::streamoff end = file.tellg();
  file.seekg(0, std::ios::beg);
  if (end < 0 || !file)
  {
    return "the file cannot be read";
  }
  fileSize = static_cast<uint64_t>(end);
  const std::string truncated = "the file is truncated inside its OpenEXR header";

  char start[8];
  if (!file.read(start, 8))
  {
    return fileSize < 4 ? "the file is too short to be an OpenEXR file" : truncated;
  }
  const std::string bytes(start, 8);
  if (Int32At(bytes, 0) != 20000630)
  {
    return "not an OpenEXR file (wrong magic number)";
  }
  const int32_t version = Int32At(bytes, 4);
  if ((version & 0xff) != 2)
  {
    std::ostringstream msg;
    msg << "OpenEXR file format version " << (version & 0xff) << " is not supported";
    return msg.str();
  }
  if (version & (0x200 | 0x800 | 0x1000))
  {
    return "a tiled, deep or multi-part OpenEXR file is not a vtkbtf sample file";
  }
  if (version & ~0x4ff)
  {
    return "the OpenEXR version field has unknown flags";
  }
  const size_t maxName = (version & 0x400) ? 255 : 31;

  auto readString = [&](std::string& out) -> bool
  {
    out.clear();
    char c;
    while (file.get(c))
    {
      if (c == '\0')
      {
        return true;
      }
      if (out.size() == maxName)
      {
        return false;
      }
      out.push_back(c);
    }
    return false;
  };
  for (;;)
  {
    std::string attributeName, type;
    if (!readString(attributeName))
    {
      return file.eof() ? truncated : "an attribute name in the header is too long";
    }
    if (attributeName.empty())
    {
      break; // the end of the header
    }
    if (!readString(type) || type.empty())
    {
      return file.eof() ? truncated : "attribute '" + attributeName + "' has a bad type name";
    }
    char sizeBytes[4];
    if (!file.read(sizeBytes, 4))
    {
      return truncated;
    }
    const int32_t size = Int32At(std::string(sizeBytes, 4), 0);
    const uint64_t position = static_cast<uint64_t>(file.tellg());
    if (size < 0 || position + static_cast<uint64_t>(size) > fileSize)
    {
      std::ostringstream msg;
      msg << "attribute '" << attributeName << "' claims " << size << " bytes, but the file "
          << (size < 0 ? "cannot hold a negative size" : "ends before them (truncated?)");
      return msg.str();
    }
    if (attributeName == "dataWindow" || attributeName == "compression" ||
      attributeName == "channels" || attributeName.compare(0, 6, "vtkbtf") == 0)
    {
      RawAttribute& attribute = attributes[attributeName];
      attribute.Type = type;
      attribute.Bytes.assign(static_cast<size_t>(size), '\0');
      if (size > 0 && !file.read(&attribute.Bytes[0], size))
      {
        return truncated;
      }
    }
    else
    {
      file.seekg(size, std::ios::cur);
    }
  }
  headerEnd = static_cast<uint64_t>(file.tellg());
  return std::string();
}

// Check the header against the format (vtkBTFSampleFileFormat.h) and the
// file's length.
std::string ParseHeader(const std::string& name, SampleHeader& header)
{
  std::map<std::string, RawAttribute> attributes;
  uint64_t headerEnd = 0, fileSize = 0;
  std::string problem = ScanHeader(name, attributes, headerEnd, fileSize);
  if (!problem.empty())
  {
    return problem;
  }
  auto find = [&](const char* attributeName, const char* type, RawAttribute*& out)
  {
    auto it = attributes.find(attributeName);
    if (it == attributes.end())
    {
      return "the header has no " + std::string(attributeName) + " attribute";
    }
    if (it->second.Type != type)
    {
      return "the header's " + std::string(attributeName) + " attribute is of type '" +
        it->second.Type + "', expected '" + type + "'";
    }
    out = &it->second;
    return std::string();
  };
  RawAttribute* attribute = nullptr;
  std::ostringstream msg;

  if (attributes.find(Format::FormatAttribute) == attributes.end())
  {
    return "an OpenEXR file without the vtkbtfFormat tag, not a vtkbtf sample file";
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
  if (attribute->Bytes.size() != 4 || Int32At(attribute->Bytes, 0) != Format::Version)
  {
    msg << "vtkbtf sample file version "
        << (attribute->Bytes.size() == 4 ? Int32At(attribute->Bytes, 0) : -1)
        << " is not supported (this reader reads version " << Format::Version << ")";
    return msg.str();
  }
  if (!(problem = find(Format::DimensionsAttribute, "v3i", attribute)).empty())
  {
    return problem;
  }
  if (attribute->Bytes.size() != 12)
  {
    return "the vtkbtfDimensions attribute is not 3 ints";
  }
  header.X = Int32At(attribute->Bytes, 0);
  header.Y = Int32At(attribute->Bytes, 4);
  header.M = Int32At(attribute->Bytes, 8);
  if (header.X < 1 || header.Y < 1 || header.M < 1)
  {
    msg << "the dimensions " << header.X << " x " << header.Y << " x " << header.M
        << " are not positive";
    return msg.str();
  }
  const int64_t height = static_cast<int64_t>(header.Y) * header.M;
  if (height > INT32_MAX)
  {
    msg << "the dimensions " << header.X << " x " << header.Y << " x " << header.M
        << " overflow an OpenEXR image (Y * M = " << height << ")";
    return msg.str();
  }

  if (!(problem = find("dataWindow", "box2i", attribute)).empty())
  {
    return problem;
  }
  if (attribute->Bytes.size() != 16)
  {
    return "the dataWindow attribute is not 4 ints";
  }
  const int32_t window[4] = { Int32At(attribute->Bytes, 0), Int32At(attribute->Bytes, 4),
    Int32At(attribute->Bytes, 8), Int32At(attribute->Bytes, 12) };
  if (window[0] != 0 || window[1] != 0 || window[2] != header.X - 1 || window[3] != height - 1)
  {
    msg << "the data window (" << window[0] << ", " << window[1] << ") - (" << window[2] << ", "
        << window[3] << ") does not match the dimensions " << header.X << " x " << header.Y << " x "
        << header.M << ", which need (0, 0) - (" << header.X - 1 << ", " << height - 1 << ")";
    return msg.str();
  }

  if (!(problem = find("compression", "compression", attribute)).empty())
  {
    return problem;
  }
  if (attribute->Bytes.size() != 1)
  {
    return "the compression attribute is not one byte";
  }
  // Lossless compressions only, each with its scanlines per block and a
  // bound on how much larger the pixels can be than the file's bytes.
  int linesPerBlock = 1;
  double maxRatio = 1.0;
  switch (static_cast<unsigned char>(attribute->Bytes[0]))
  {
    case 0: // none
      break;
    case 1: // RLE: at most 128 bytes from 2
      maxRatio = 64.0;
      break;
    case 2: // ZIPS
    case 3: // ZIP; deflate expands at most 1032 times
      linesPerBlock = static_cast<unsigned char>(attribute->Bytes[0]) == 3 ? 16 : 1;
      maxRatio = 1100.0;
      break;
    default:
      msg << "OpenEXR compression " << static_cast<int>(attribute->Bytes[0])
          << " is not one of the lossless ones this reader accepts (none, RLE, ZIPS, ZIP)";
      return msg.str();
  }

  if (!(problem = find("channels", "chlist", attribute)).empty())
  {
    return problem;
  }
  // chlist: per channel a name, then pixel type, pLinear + 3 reserved bytes,
  // x and y sampling; an empty name ends it.
  std::map<std::string, int> channelTypes;
  {
    const std::string& bytes = attribute->Bytes;
    size_t pos = 0;
    for (;;)
    {
      const size_t nul = bytes.find('\0', pos);
      if (nul == std::string::npos)
      {
        return "the channel list is malformed";
      }
      const std::string channel = bytes.substr(pos, nul - pos);
      pos = nul + 1;
      if (channel.empty())
      {
        break;
      }
      if (pos + 16 > bytes.size())
      {
        return "the channel list is malformed";
      }
      const int32_t type = Int32At(bytes, pos);
      if (Int32At(bytes, pos + 8) != 1 || Int32At(bytes, pos + 12) != 1)
      {
        return "channel " + channel + " is subsampled";
      }
      channelTypes[channel] = type;
      pos += 16;
    }
  }
  for (const char* channel : { "R", "G", "B" })
  {
    auto it = channelTypes.find(channel);
    if (it == channelTypes.end())
    {
      return "the file has no channel " + std::string(channel) + " (it needs R, G and B)";
    }
    if (it->second != 1 && it->second != 2)
    {
      return "channel " + std::string(channel) + " is not of type half or float";
    }
  }
  if (channelTypes["R"] != channelTypes["G"] || channelTypes["R"] != channelTypes["B"])
  {
    return "the channels R, G and B are not of one pixel type";
  }
  header.Half = channelTypes["R"] == 1;

  // The offset table (8 bytes per block) follows the header; the pixel
  // blocks cannot decode to more than maxRatio times what is left.
  const uint64_t blocks = static_cast<uint64_t>((height + linesPerBlock - 1) / linesPerBlock);
  if (headerEnd + 8 * blocks > fileSize)
  {
    msg << "the file is truncated: it ends inside its offset table (" << fileSize
        << " bytes, the table of " << blocks << " blocks ends at " << headerEnd + 8 * blocks << ")";
    return msg.str();
  }
  const double payload = static_cast<double>(fileSize - headerEnd - 8 * blocks);
  const double rawBytes =
    static_cast<double>(header.X) * static_cast<double>(height) * 3.0 * (header.Half ? 2.0 : 4.0);
  if (rawBytes > maxRatio * payload)
  {
    msg << "the header claims " << header.X << " x " << header.Y << " x " << header.M << " texels ("
        << rawBytes << " bytes of pixels), more than the file's " << fileSize << " bytes can hold";
    return msg.str();
  }

  for (int d = 0; d < 2; ++d)
  {
    const char* directions =
      d == 0 ? Format::ViewDirectionsAttribute : Format::LightDirectionsAttribute;
    if (!(problem = find(directions, Format::DoubleArrayType, attribute)).empty())
    {
      return problem;
    }
    const uint64_t expected = 24 * static_cast<uint64_t>(header.M);
    if (attribute->Bytes.size() != expected)
    {
      msg << "the " << directions << " attribute holds " << attribute->Bytes.size()
          << " bytes, expected 3 doubles for each of the " << header.M << " images (" << expected
          << " bytes)";
      return msg.str();
    }
    (d == 0 ? header.Views : header.Lights) =
      Format::DecodeDoubles(attribute->Bytes.data(), 3 * static_cast<size_t>(header.M));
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
      if (header.Grid[d] < 1 || header.Grid[d] > header.M)
      {
        images = -1;
        break;
      }
      images *= header.Grid[d];
    }
    if (images != header.M)
    {
      msg << "the angular grid " << header.Grid[0] << " x " << header.Grid[1] << " x "
          << header.Grid[2] << " x " << header.Grid[3] << " does not have the file's " << header.M
          << " images";
      return msg.str();
    }
    header.HasGrid = true;
  }
  return std::string();
}
}

//------------------------------------------------------------------------------
vtkBTFSampleReader::vtkBTFSampleReader()
{
  this->SetNumberOfInputPorts(0);
}

//------------------------------------------------------------------------------
vtkBTFSampleReader::~vtkBTFSampleReader()
{
  this->SetFileName(nullptr);
}

//------------------------------------------------------------------------------
int vtkBTFSampleReader::CanReadFile(const char* name)
{
  SampleHeader header;
  return name && ParseHeader(name, header).empty() ? 1 : 0;
}

//------------------------------------------------------------------------------
int vtkBTFSampleReader::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  this->FilePixelType = -1;
  const std::string name = this->FileName ? this->FileName : "";
  if (name.empty())
  {
    vtkErrorMacro(<< "Cannot read sample file '': no FileName is set");
    return 0;
  }
  SampleHeader header;
  const std::string problem = ParseHeader(name, header);
  if (!problem.empty())
  {
    vtkErrorMacro(<< "Cannot read sample file '" << name << "': " << problem);
    return 0;
  }
  this->FilePixelType = header.Half ? 1 : 0;
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  const int extent[6] = { 0, header.X - 1, 0, header.Y - 1, 0, header.M - 1 };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  const double spacing[3] = { 1.0, 1.0, 1.0 };
  const double origin[3] = { 0.0, 0.0, 0.0 };
  outInfo->Set(vtkDataObject::SPACING(), spacing, 3);
  outInfo->Set(vtkDataObject::ORIGIN(), origin, 3);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, VTK_FLOAT, 3);
  return 1;
}

//------------------------------------------------------------------------------
int vtkBTFSampleReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkImageData* output = vtkImageData::GetData(outputVector);
  const std::string name = this->FileName ? this->FileName : "";
  auto fail = [&](const std::string& what)
  {
    vtkErrorMacro(<< "Cannot read sample file '" << name << "': " << what);
    if (output)
    {
      output->Initialize();
    }
    return 0;
  };
  if (!output)
  {
    return fail("the output is not a vtkImageData");
  }
  if (name.empty())
  {
    return fail("no FileName is set");
  }
  // The file may have changed since RequestInformation.
  SampleHeader header;
  std::string problem = ParseHeader(name, header);
  if (!problem.empty())
  {
    return fail(problem);
  }
  const int x = header.X, y = header.Y, m = header.M;
  if (!vtkBTFSample::Allocate(output, x, y, m))
  {
    std::ostringstream msg;
    msg << "cannot allocate a sample of " << x << " x " << y << " x " << m << " texels";
    return fail(msg.str());
  }
  float* btf = vtkBTFSample::GetBTFArray(output)->GetPointer(0);
  try
  {
    Imf::InputFile file(name.c_str());
    if (!file.isComplete())
    {
      return fail("the file is truncated: some of its pixel blocks are missing");
    }
    // OpenEXR converts half to float exactly.
    std::vector<float> buffer(3 * static_cast<size_t>(x) * y);
    const size_t xStride = 3 * sizeof(float);
    for (int k = 0; k < m; ++k)
    {
      Imf::FrameBuffer frameBuffer;
      const char* channels[3] = { "R", "G", "B" };
      for (int c = 0; c < 3; ++c)
      {
        frameBuffer.insert(channels[c],
          Imf::Slice::Make(
            Imf::FLOAT, buffer.data() + c, Imath::V2i(0, k * y), x, y, xStride, xStride * x));
      }
      file.setFrameBuffer(frameBuffer);
      file.readPixels(k * y, k * y + y - 1);
      // File scanlines run down, VTK's rows up.
      const size_t imageStart = static_cast<size_t>(k) * x * y;
      for (int j = 0; j < y; ++j)
      {
        const float* src = buffer.data() + 3 * static_cast<size_t>(y - 1 - j) * x;
        float* dst = btf + 3 * (imageStart + static_cast<size_t>(j) * x);
        for (int i = 0; i < 3 * x; ++i)
        {
          if (!std::isfinite(src[i]))
          {
            std::ostringstream msg;
            msg << "image " << k << ", texel (" << i / 3 << ", " << j << "), channel " << i % 3
                << " has the value " << src[i] << ", which is not finite";
            return fail(msg.str());
          }
          dst[i] = src[i];
        }
      }
      this->UpdateProgress(static_cast<double>(k + 1) / m);
    }
  }
  catch (const std::exception& e)
  {
    return fail(std::string("OpenEXR: ") + e.what());
  }
  catch (...)
  {
    return fail("OpenEXR failed with an unknown error");
  }

  vtkFieldData* fd = output->GetFieldData();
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
  problem = vtkBTFSample::Validate(output);
  if (!problem.empty())
  {
    return fail("the file does not hold a valid BTF sample: " + problem);
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkBTFSampleReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "FilePixelType: " << this->FilePixelType << "\n";
}
