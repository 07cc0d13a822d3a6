#include "vtkBTFSampleReader.h"

#include "vtkBTFOpenEXRHelpers.h"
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
#include <ImfPixelType.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdint>
#include <map>
#include <new>
#include <sstream>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkBTFSampleReader);

namespace
{
namespace Format = vtkBTFSampleFileFormat;
namespace Exr = vtkBTFOpenEXRHelpers;
using Exr::Int32At;
using Exr::RawAttribute;

// What the reader needs from a header, every size checked against the file.
struct SampleHeader
{
  int X = 0, Y = 0, M = 0;
  bool Half = false;
  bool HasGrid = false;
  int Grid[4] = { 0, 0, 0, 0 };
  std::vector<double> Views, Lights;
  // The offset tables (CheckChunks).
  uint64_t TablesStart = 0, FileSize = 0, Chunks = 0;
};

// Check the header against the format (vtkBTFSampleFileFormat.h) and the
// file's length.
std::string ParseHeader(Exr::InputStream& stream, SampleHeader& header)
{
  Exr::ScannedHeader scanned;
  std::string problem = Exr::ScanHeader(
    stream, false, "a vtkbtf sample file",
    [](const std::string& attributeName)
    {
      return attributeName == "dataWindow" || attributeName == "compression" ||
        attributeName == "channels" || attributeName.compare(0, 6, "vtkbtf") == 0;
    },
    scanned);
  if (!problem.empty())
  {
    return problem;
  }
  const Exr::PartHeader part(scanned.Parts[0]);
  const RawAttribute* attribute = nullptr;
  std::ostringstream msg;
  int version = 0;
  if (!(problem =
          part.FormatTag(Format::FormatAttribute, Format::FormatTag, "a vtkbtf sample file"))
         .empty() ||
    !(problem = part.Version(
        Format::VersionAttribute, Format::Version, Format::Version, "vtkbtf sample file", version))
       .empty() ||
    !(problem = part.Find(Format::DimensionsAttribute, "v3i", attribute)).empty())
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
  msg << "the dimensions " << header.X << " x " << header.Y << " x " << header.M;
  const std::string dimensions = msg.str();
  if (header.X < 1 || header.Y < 1 || header.M < 1)
  {
    return dimensions + " are not positive";
  }
  const int64_t height = static_cast<int64_t>(header.Y) * header.M;
  if (height > INT32_MAX)
  {
    return dimensions + " overflow an OpenEXR image (Y * M = " + std::to_string(height) + ")";
  }
  // Lossless compressions only, each with its scanlines per block and a
  // bound on how much larger the pixels can be than the file's bytes.
  int linesPerBlock = 1;
  double maxRatio = 1.0;
  std::map<std::string, int> channelTypes;
  if (!(problem = part.DataWindow(header.X, height, dimensions)).empty() ||
    !(problem = part.Compression(linesPerBlock, maxRatio)).empty() ||
    !(problem = part.Channels(channelTypes)).empty())
  {
    return problem;
  }
  for (const char* channel : { "R", "G", "B" })
  {
    auto it = channelTypes.find(channel);
    if (it == channelTypes.end())
    {
      return "the file has no channel " + std::string(channel) + " (it needs R, G and B)";
    }
    if (it->second != Imf::HALF && it->second != Imf::FLOAT)
    {
      return "channel " + std::string(channel) + " is not of type half or float";
    }
  }
  if (channelTypes["R"] != channelTypes["G"] || channelTypes["R"] != channelTypes["B"])
  {
    return "the channels R, G and B are not of one pixel type";
  }
  header.Half = channelTypes["R"] == Imf::HALF;

  // The offset table (8 bytes per block) follows the header; the pixel
  // blocks cannot decode to more than maxRatio times what is left.
  const uint64_t blocks = static_cast<uint64_t>((height + linesPerBlock - 1) / linesPerBlock);
  const double rawBytes =
    static_cast<double>(header.X) * static_cast<double>(height) * 3.0 * (header.Half ? 2.0 : 4.0);
  msg.str("");
  msg << header.X << " x " << header.Y << " x " << header.M << " texels (" << rawBytes
      << " bytes of pixels)";
  if (!(problem = Exr::CheckPixelData(scanned, blocks, rawBytes / maxRatio, msg.str())).empty())
  {
    return problem;
  }
  header.TablesStart = scanned.HeaderEnd;
  header.FileSize = scanned.FileSize;
  header.Chunks = blocks;
  const std::string perImage = "3 doubles for each of the " + std::to_string(header.M) + " images";
  if (!(problem = part.Doubles(Format::ViewDirectionsAttribute, Format::DoubleArrayType,
          3 * static_cast<int64_t>(header.M), false, header.Views, perImage))
         .empty() ||
    !(problem = part.Doubles(Format::LightDirectionsAttribute, Format::DoubleArrayType,
        3 * static_cast<int64_t>(header.M), false, header.Lights, perImage))
       .empty())
  {
    return problem;
  }
  return part.AngularGrid(Format::AngularGridAttribute, Format::Int32ArrayType, header.M,
    "the file's", header.HasGrid, header.Grid);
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
  if (!name)
  {
    return 0;
  }
  Exr::InputStream stream(name);
  SampleHeader header;
  auto parse = [&]
  {
    const std::string problem = ParseHeader(stream, header);
    return problem.empty()
      ? Exr::CheckChunks(stream, header.TablesStart, header.FileSize, header.Chunks, false)
      : problem;
  };
  return Exr::OpenAndParse(stream, parse).empty() ? 1 : 0;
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
  Exr::InputStream stream(name);
  SampleHeader header;
  std::string problem = Exr::OpenAndParse(stream, [&] { return ParseHeader(stream, header); });
  if (!problem.empty())
  {
    vtkErrorMacro(<< "Cannot read sample file '" << name << "': " << problem);
    return 0;
  }
  this->FilePixelType = header.Half ? 1 : 0;
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkBTFSample::SetOutputInformation(outInfo, header.X, header.Y, header.M);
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
  Exr::InputStream stream(name);
  SampleHeader header;
  std::string problem = Exr::OpenAndParse(stream, [&] { return ParseHeader(stream, header); });
  if (!problem.empty())
  {
    return fail(problem);
  }
  const int x = header.X, y = header.Y, m = header.M;
  // The header's counts are within what the file can hold (ParseHeader), so
  // the sample is too, unless the machine cannot hold it.
  problem = vtkBTFSample::CheckSize(x, y, m);
  if (!problem.empty())
  {
    return fail(problem);
  }
  try
  {
    if (!vtkBTFSample::Allocate(output, x, y, m))
    {
      std::ostringstream msg;
      msg << "cannot allocate a sample of " << x << " x " << y << " x " << m << " texels";
      return fail(msg.str());
    }
    float* btf = vtkBTFSample::GetBTFArray(output)->GetPointer(0);
    stream.seekg(0);
    Imf::InputFile file(stream);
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
