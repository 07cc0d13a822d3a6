#include "vtkBTFUBO2014Reader.h"

#include "vtkBTFIOUtilities.h"
#include "vtkBTFSample.h"
#include "vtkDemandDrivenPipeline.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"

#include <half.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <new>
#include <sstream>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkBTFUBO2014Reader);

namespace
{
// btflib's drr_eps default (undecorrelate.m, restore_dynamic_range.m).
constexpr double DynamicRangeEpsilon = 1e-5;
// cos(theta) below this is under the horizon (vtkBTFSample's tolerance).
constexpr double HorizonTolerance = 1e-6;

struct ParseError
{
  std::string What;
};

[[noreturn]] void Fail(const std::string& what)
{
  throw ParseError{ what };
}

// a * b, failing with a message when it does not fit in 64 bits.
uint64_t CheckedProduct(uint64_t a, uint64_t b, const std::string& what)
{
  if (a != 0 && b > std::numeric_limits<uint64_t>::max() / a)
  {
    Fail(what + ": " + std::to_string(a) + " x " + std::to_string(b) + " overflows");
  }
  return a * b;
}

uint64_t CheckedSum(uint64_t a, uint64_t b, const std::string& what)
{
  if (b > std::numeric_limits<uint64_t>::max() - a)
  {
    Fail(what + ": " + std::to_string(a) + " + " + std::to_string(b) + " overflows");
  }
  return a + b;
}

using vtkBTFIOUtilities::FromLittleEndian;

// IEEE 754 binary16 to float (exact), through Imath's half.
float HalfToFloat(const unsigned char* p)
{
  half value;
  value.setBits(FromLittleEndian<unsigned short>(p));
  return value;
}

double DecodeScalar(const unsigned char* p, int scalarSize)
{
  switch (scalarSize)
  {
    case 2:
      return HalfToFloat(p);
    case 4:
      return FromLittleEndian<float>(p);
    default:
      return FromLittleEndian<double>(p);
  }
}

// The file, read front to back; every read is checked against the bytes
// that are left.
class Source
{
public:
  void Open(const char* name)
  {
    const std::string problem = vtkBTFIOUtilities::OpenRegularFile(name, this->File, this->Size);
    if (!problem.empty())
    {
      Fail(problem);
    }
  }

  uint64_t Left() const { return this->Size - this->Position; }

  void Need(uint64_t bytes, const std::string& what) const
  {
    if (bytes > this->Left())
    {
      std::ostringstream msg;
      msg << "truncated: " << what << " needs " << bytes << " bytes at offset " << this->Position
          << ", but only " << this->Left() << " are left (file size " << this->Size << ")";
      Fail(msg.str());
    }
  }

  // Checks that count items of at least itemBytes each fit in the rest of
  // the file, before anything is allocated for them.
  void NeedCount(uint64_t count, uint64_t itemBytes, const std::string& what) const
  {
    const uint64_t bytes = CheckedProduct(count, itemBytes, what);
    if (bytes > this->Left())
    {
      std::ostringstream msg;
      msg << "truncated or corrupt: " << what << " (" << count << " x " << itemBytes
          << " bytes) needs " << bytes << " bytes at offset " << this->Position << ", but only "
          << this->Left() << " are left (file size " << this->Size << ")";
      Fail(msg.str());
    }
  }

  void Read(void* destination, uint64_t bytes, const std::string& what)
  {
    this->Need(bytes, what);
    if (bytes && std::fread(destination, 1, static_cast<size_t>(bytes), this->File.get()) != bytes)
    {
      Fail("read error in " + what + " at offset " + std::to_string(this->Position));
    }
    this->Position += bytes;
  }

  void Skip(uint64_t bytes, const std::string& what)
  {
    this->Need(bytes, what);
    this->Position += bytes;
    this->Seek(what);
  }

  // Up to count bytes from the current position, without consuming them.
  std::string Peek(uint64_t count)
  {
    std::string bytes(static_cast<size_t>(std::min(count, this->Left())), '\0');
    if (!bytes.empty())
    {
      const size_t got = std::fread(&bytes[0], 1, bytes.size(), this->File.get());
      bytes.resize(got);
      this->Seek("the signature");
    }
    return bytes;
  }

  uint8_t U8(const std::string& what)
  {
    unsigned char byte;
    this->Read(&byte, 1, what);
    return byte;
  }

  uint32_t U32(const std::string& what)
  {
    unsigned char bytes[4];
    this->Read(bytes, 4, what);
    return FromLittleEndian<unsigned int>(bytes);
  }

  int32_t I32(const std::string& what)
  {
    unsigned char bytes[4];
    this->Read(bytes, 4, what);
    return FromLittleEndian<int>(bytes);
  }

  float F32(const std::string& what)
  {
    unsigned char bytes[4];
    this->Read(bytes, 4, what);
    return FromLittleEndian<float>(bytes);
  }

  std::string Chars(uint64_t count, const std::string& what)
  {
    std::string text(static_cast<size_t>(count), '\0');
    if (count)
    {
      this->Read(&text[0], count, what);
    }
    return text;
  }

  vtkBTFIOUtilities::FilePointer File;
  uint64_t Size = 0;
  uint64_t Position = 0;

private:
  void Seek(const std::string& what)
  {
    if (::fseeko(this->File.get(), static_cast<off_t>(this->Position), SEEK_SET) != 0)
    {
      Fail("read error in " + what + " at offset " + std::to_string(this->Position));
    }
  }
};

enum class Format
{
  DFMF,
  FMF
};

struct Header
{
  std::string Signature;
  Format Kind = Format::DFMF;
  bool HasRotations = false;
  bool ExtendedFMF = false;

  uint32_t Size = 0;
  uint32_t Version = 0;
  std::string MeasurementSetup, ImageSensor, LightSource;
  float PixelsPerMillimeter = 0;
  float RGBScaleFactor[3] = { 0, 0, 0 };
  uint32_t CosineFlag = 0;
  bool HasXML = false;
  std::string XML;
  uint32_t Channels = 3;
  std::vector<std::string> ChannelNames;

  uint32_t Views = 0;
  uint32_t Lights = 0;
  std::vector<double> ViewDirections;  // Views x 3
  std::vector<double> LightDirections; // Views x Lights x 3
  uint32_t Width = 0;
  uint32_t Height = 0;
  uint64_t Images = 0;          // Views x Lights
  uint64_t Texels = 0;          // Width x Height
  std::vector<float> Rotations; // n x 9

  // DFMF
  uint32_t MaximumComponents = 0;
  int32_t ColorModel = 0;
  float ColorMean[3] = { 0, 0, 0 };
  float ColorTransform[9] = { 0, 0, 0, 0, 0, 0, 0, 0, 0 };

  // FMF
  int FMFHeaderVersion = -1;
  uint32_t DynamicRangeReduction = 0;
  uint32_t HeightMapSize[2] = { 0, 0 };
  std::vector<float> HeightMap;
  uint32_t FMFComponents = 0;
};

struct Block
{
  int ScalarSize = 0;
  uint32_t Components = 0;
  uint32_t Rows = 0;
  uint32_t Columns = 0;
  vtkSmartPointer<vtkDataArray> SingularValues;
  vtkSmartPointer<vtkDataArray> U;
  vtkSmartPointer<vtkDataArray> SxV;
};

std::string Printable(const std::string& bytes)
{
  std::ostringstream out;
  for (unsigned char c : bytes)
  {
    if (c >= 32 && c < 127)
    {
      out << c;
    }
    else
    {
      static const char digits[] = "0123456789abcdef";
      out << "\\x" << digits[c >> 4] << digits[c & 15];
    }
  }
  return out.str();
}

std::string TrimAtNul(const std::string& text)
{
  const size_t end = text.find('\0');
  return end == std::string::npos ? text : text.substr(0, end);
}

void ReadSignature(Source& source, Header& header)
{
  if (source.Size == 0)
  {
    Fail("truncated: the file is empty");
  }
  const std::string first = source.Chars(1, "the signature");
  if (first[0] != '!')
  {
    Fail("wrong magic: the file starts with '" + Printable(first) +
      "', a UBO2014 .btf file starts with '!' (signatures !DFMF08FC, !FMF12FCE, !FMF06FC, "
      "each with an optional R)");
  }
  struct Known
  {
    const char* Text;
    bool Supported;
    Format Kind;
    bool Extended;
    const char* Name;
  };
  static const Known known[] = {
    { "DFMF08FC", true, Format::DFMF, false, "DFMF" },
    { "FMF12FCE", true, Format::FMF, true, "FMF1" },
    { "FMF06FC", true, Format::FMF, false, "FMF0" },
    { "PVF06FC", false, Format::FMF, false, "PVF" },
    { "BDIF06R2!", false, Format::FMF, false, "BDI" },
  };
  const std::string ahead = source.Peek(9);
  const Known* match = nullptr;
  for (const Known& candidate : known)
  {
    if (ahead.compare(0, std::strlen(candidate.Text), candidate.Text) == 0)
    {
      match = &candidate;
      break;
    }
  }
  if (!match)
  {
    for (const Known& candidate : known)
    {
      if (ahead.size() < std::strlen(candidate.Text) &&
        std::string(candidate.Text).compare(0, ahead.size(), ahead) == 0)
      {
        Fail("truncated: the file ends inside the signature '!" + Printable(ahead) + "'");
      }
    }
    Fail("unknown signature '!" + Printable(ahead.substr(0, 8)) +
      "' (expected !DFMF08FC, !FMF12FCE or !FMF06FC, each with an optional R)");
  }
  if (!match->Supported)
  {
    Fail(std::string("the signature '!") + match->Text + "' is Bonn's " + match->Name +
      " format, which this reader does not read (it reads DFMF and FMF files)");
  }
  source.Skip(std::strlen(match->Text), "the signature");
  header.Signature = std::string("!") + match->Text;
  header.Kind = match->Kind;
  header.ExtendedFMF = match->Extended;
  if (source.Peek(1) == "R")
  {
    source.Skip(1, "the signature's R");
    header.HasRotations = true;
    header.Signature += "R";
  }
}

void ReadMetaData(Source& source, Header& header)
{
  const uint64_t start = source.Position;
  header.Size = source.U32("the header's Size field");
  if (header.Size > source.Size - start)
  {
    std::ostringstream msg;
    msg << "truncated or corrupt: the header's Size field says " << header.Size
        << " bytes from offset " << start << ", but only " << source.Size - start
        << " are left in the file";
    Fail(msg.str());
  }
  header.Version = source.U32("the header version");
  if (header.Version > 4)
  {
    Fail("header version " + std::to_string(header.Version) +
      " is not supported (versions up to 4 are)");
  }
  header.MeasurementSetup = TrimAtNul(source.Chars(80, "the measurement setup name"));
  header.ImageSensor = TrimAtNul(source.Chars(80, "the image sensor name"));
  header.LightSource = TrimAtNul(source.Chars(80, "the light source name"));
  header.PixelsPerMillimeter = source.F32("the pixels per millimetre");
  for (float& scale : header.RGBScaleFactor)
  {
    scale = source.F32("the RGB scale factor");
  }
  if (header.Version > 1)
  {
    header.CosineFlag = source.U32("the cosine flag");
  }
  if (header.Version > 2)
  {
    const uint32_t length = source.U32("the XML string's length");
    source.NeedCount(length, 1, "the XML string");
    header.XML = source.Chars(length, "the XML string");
    header.HasXML = true;
  }
  if (header.Version > 3)
  {
    header.Channels = source.U32("the channel count");
    if (header.Channels == 0)
    {
      Fail("the header declares 0 colour channels");
    }
    source.NeedCount(header.Channels, 4, "the channel names");
    for (uint32_t c = 0; c < header.Channels; ++c)
    {
      const std::string what = "the name of channel " + std::to_string(c);
      const uint32_t length = source.U32(what + "'s length");
      source.NeedCount(length, 1, what);
      header.ChannelNames.push_back(source.Chars(length, what));
    }
  }
  else
  {
    header.ChannelNames = { "R", "G", "B" };
  }
  const uint64_t consumed = source.Position - start;
  if (consumed != header.Size)
  {
    std::ostringstream msg;
    msg << "Size mismatch: the header's Size field says " << header.Size
        << " bytes, but the version " << header.Version << " header it starts has " << consumed;
    Fail(msg.str());
  }
}

// Unit vector of (theta, phi) in radians; fails below the horizon.
void Direction(float theta, float phi, const std::string& what, double* out)
{
  if (!std::isfinite(theta) || !std::isfinite(phi))
  {
    std::ostringstream msg;
    msg << what << " has non-finite angles (theta, phi) = (" << theta << ", " << phi << ")";
    Fail(msg.str());
  }
  const double t = theta, p = phi;
  out[0] = std::sin(t) * std::cos(p);
  out[1] = std::sin(t) * std::sin(p);
  out[2] = std::cos(t);
  if (out[2] < -HorizonTolerance)
  {
    std::ostringstream msg;
    msg << what << " has polar angle " << theta
        << " rad, below the horizon (angles are in radians, theta <= pi/2)";
    Fail(msg.str());
  }
}

void ReadSampling(Source& source, Header& header)
{
  header.Views = source.U32("the view count");
  if (header.Views == 0)
  {
    Fail("the file has no views (view count 0)");
  }
  // Each view has at least its two angles and its light count.
  source.NeedCount(header.Views, 12, "the view list");
  header.ViewDirections.resize(3 * static_cast<size_t>(header.Views));
  std::vector<unsigned char> bytes;
  for (uint32_t v = 0; v < header.Views; ++v)
  {
    const std::string view = "view " + std::to_string(v);
    const float viewTheta = source.F32(view + "'s polar angle");
    const float viewPhi = source.F32(view + "'s azimuth");
    Direction(viewTheta, viewPhi, view, &header.ViewDirections[3 * static_cast<size_t>(v)]);
    const uint32_t lights = source.U32(view + "'s light count");
    if (v == 0)
    {
      if (lights == 0)
      {
        Fail("view 0 has no lights (light count 0)");
      }
      header.Lights = lights;
      // View 0's lights, then the other views with as many lights each.
      const uint64_t lightBytes = 8 * static_cast<uint64_t>(lights);
      const uint64_t listBytes = CheckedSum(lightBytes,
        CheckedProduct(header.Views - 1, 12 + lightBytes, "the view list"), "the view list");
      source.NeedCount(listBytes, 1,
        "the light lists of " + std::to_string(header.Views) + " views with " +
          std::to_string(lights) + " lights each");
      const uint64_t images = static_cast<uint64_t>(header.Views) * lights;
      header.LightDirections.resize(3 * static_cast<size_t>(images));
    }
    else if (lights != header.Lights)
    {
      Fail(view + " has " + std::to_string(lights) + " lights, but view 0 has " +
        std::to_string(header.Lights) + " (every view needs the same number of lights)");
    }
    bytes.resize(8 * static_cast<size_t>(lights));
    source.Read(bytes.data(), bytes.size(), "the light list of " + view);
    for (uint32_t l = 0; l < lights; ++l)
    {
      const float theta = FromLittleEndian<float>(&bytes[8 * static_cast<size_t>(l)]);
      const float phi = FromLittleEndian<float>(&bytes[8 * static_cast<size_t>(l) + 4]);
      const size_t image = static_cast<size_t>(v) * header.Lights + l;
      Direction(theta, phi, "light " + std::to_string(l) + " of " + view,
        &header.LightDirections[3 * image]);
    }
  }
  header.Images = static_cast<uint64_t>(header.Views) * header.Lights;
  if (header.Images > static_cast<uint64_t>(std::numeric_limits<int>::max()))
  {
    Fail(std::to_string(header.Views) + " views x " + std::to_string(header.Lights) +
      " lights is more images than a VTK extent holds");
  }

  header.Width = source.U32("the width");
  header.Height = source.U32("the height");
  if (header.Width == 0 || header.Height == 0)
  {
    Fail("the images are " + std::to_string(header.Width) + " x " + std::to_string(header.Height) +
      " texels, which is empty");
  }
  if (header.Width > static_cast<uint32_t>(std::numeric_limits<int>::max()) ||
    header.Height > static_cast<uint32_t>(std::numeric_limits<int>::max()))
  {
    Fail("the image size " + std::to_string(header.Width) + " x " + std::to_string(header.Height) +
      " exceeds what a VTK extent holds");
  }
  header.Texels = static_cast<uint64_t>(header.Width) * header.Height;
  if (header.Texels > std::numeric_limits<uint32_t>::max())
  {
    Fail("width x height = " + std::to_string(header.Width) + " x " +
      std::to_string(header.Height) + " overflows the format's 32-bit column count");
  }

  if (header.HasRotations)
  {
    const uint32_t count = source.U32("the rotation count");
    source.NeedCount(count, 36, "the rotation block");
    header.Rotations.resize(9 * static_cast<size_t>(count));
    for (size_t k = 0; k < header.Rotations.size(); ++k)
    {
      const std::string what = "rotation " + std::to_string(k / 9);
      header.Rotations[k] = source.F32(what);
      if (!std::isfinite(header.Rotations[k]))
      {
        Fail(what + " has a non-finite entry (" + std::to_string(k % 9) + ")");
      }
    }
  }
}

// Reads or skips the height map of an FMF1 header.
void ReadHeightMap(Source& source, Header& header, bool read)
{
  header.HeightMapSize[0] = source.U32("the height map's first dimension");
  header.HeightMapSize[1] = source.U32("the height map's second dimension");
  const uint64_t count =
    CheckedProduct(header.HeightMapSize[0], header.HeightMapSize[1], "the height map");
  source.NeedCount(count, 2, "the height map");
  if (!read)
  {
    source.Skip(2 * count, "the height map");
    return;
  }
  std::vector<unsigned char> bytes(static_cast<size_t>(2 * count));
  if (count)
  {
    source.Read(bytes.data(), bytes.size(), "the height map");
  }
  header.HeightMap.resize(static_cast<size_t>(count));
  for (size_t k = 0; k < header.HeightMap.size(); ++k)
  {
    header.HeightMap[k] = HalfToFloat(&bytes[2 * k]);
    if (!std::isfinite(header.HeightMap[k]))
    {
      Fail("the height map value " + std::to_string(k) + " is not finite");
    }
  }
}

// Everything up to the first SVD block. With readAll false the height map
// is skipped rather than read.
void ReadHeader(Source& source, Header& header, bool readAll)
{
  ReadSignature(source, header);
  ReadMetaData(source, header);
  ReadSampling(source, header);
  if (header.Kind == Format::DFMF)
  {
    header.MaximumComponents = source.U32("the DFMF component count");
    header.ColorModel = source.I32("the colour model");
    for (float& value : header.ColorMean)
    {
      value = source.F32("the colour mean");
    }
    for (float& value : header.ColorTransform)
    {
      value = source.F32("the colour transformation");
    }
  }
  else
  {
    if (header.ExtendedFMF)
    {
      header.FMFHeaderVersion = source.U8("the FMF header version");
      if (header.FMFHeaderVersion > 2)
      {
        Fail("FMF header version " + std::to_string(header.FMFHeaderVersion) +
          " is not supported (0 to 2 are)");
      }
      if (header.FMFHeaderVersion >= 1)
      {
        header.DynamicRangeReduction = source.U32("the dynamic range reduction method");
      }
      if (header.FMFHeaderVersion >= 2)
      {
        ReadHeightMap(source, header, readAll);
      }
    }
    header.FMFComponents = source.U32("the FMF component count");
  }
}

template <typename T>
void ReadValues(Source& source, uint64_t count, int scalarSize, T* out, const std::string& label,
  const std::string& matrix, uint32_t components, uint32_t width)
{
  constexpr uint64_t chunkValues = 1 << 16;
  std::vector<unsigned char> bytes;
  for (uint64_t first = 0; first < count; first += chunkValues)
  {
    const uint64_t n = std::min(chunkValues, count - first);
    bytes.resize(static_cast<size_t>(n * scalarSize));
    source.Read(bytes.data(), bytes.size(), label + ": " + matrix);
    for (uint64_t k = 0; k < n; ++k)
    {
      const double value = DecodeScalar(&bytes[static_cast<size_t>(k * scalarSize)], scalarSize);
      if (!std::isfinite(value))
      {
        const uint64_t index = first + k;
        std::ostringstream msg;
        msg << label << ": ";
        if (matrix == "singular values")
        {
          msg << "singular value " << index;
        }
        else if (matrix == "U")
        {
          msg << "U[row " << index / components << ", component " << index % components << "]";
        }
        else
        {
          const uint64_t texel = index / components;
          msg << "S*V^T[texel " << texel << " (x " << texel % width << ", stored row "
              << texel / width << "), component " << index % components << "]";
        }
        msg << " is " << (std::isnan(value) ? "NaN" : "infinite") << " (offset "
            << source.Position - bytes.size() + k * scalarSize << ")";
        Fail(msg.str());
      }
      out[first + k] = static_cast<T>(value);
    }
  }
}

vtkSmartPointer<vtkDataArray> NewArray(int scalarSize)
{
  if (scalarSize == 8)
  {
    return vtkSmartPointer<vtkDoubleArray>::New();
  }
  return vtkSmartPointer<vtkFloatArray>::New();
}

void Allocate(vtkDataArray* array, int components, uint64_t tuples, const std::string& what)
{
  array->SetNumberOfComponents(components);
  bool ok = false;
  try
  {
    array->SetNumberOfTuples(static_cast<vtkIdType>(tuples));
    ok = array->GetNumberOfTuples() == static_cast<vtkIdType>(tuples);
  }
  catch (const std::bad_alloc&)
  {
    ok = false;
  }
  if (!ok)
  {
    Fail("out of memory for " + what);
  }
}

vtkSmartPointer<vtkDataArray> ReadMatrix(Source& source, int scalarSize, uint64_t rows,
  uint32_t components, const std::string& label, const std::string& matrix, uint32_t width)
{
  vtkSmartPointer<vtkDataArray> array = NewArray(scalarSize);
  Allocate(array, matrix == "singular values" ? 1 : static_cast<int>(components),
    matrix == "singular values" ? components : rows, label + ": " + matrix);
  const uint64_t count = matrix == "singular values" ? components : rows * components;
  if (scalarSize == 8)
  {
    ReadValues(source, count, scalarSize, vtkDoubleArray::SafeDownCast(array)->GetPointer(0), label,
      matrix, components, width);
  }
  else
  {
    ReadValues(source, count, scalarSize, vtkFloatArray::SafeDownCast(array)->GetPointer(0), label,
      matrix, components, width);
  }
  return array;
}

// One SVD block; with read false its values are skipped, not read.
Block ReadBlock(
  Source& source, const Header& header, const std::string& label, uint64_t rows, bool read)
{
  Block block;
  block.ScalarSize = source.U8(label + ": the scalar size");
  if (block.ScalarSize != 2 && block.ScalarSize != 4 && block.ScalarSize != 8)
  {
    Fail(label + ": scalar size " + std::to_string(block.ScalarSize) +
      " is not 2 (half), 4 (float) or 8 (double)");
  }
  block.Components = source.U32(label + ": the component count");
  block.Rows = source.U32(label + ": the row count");
  block.Columns = source.U32(label + ": the column count");
  if (block.Components == 0)
  {
    Fail(label + ": the component count is 0");
  }
  if (block.Components > static_cast<uint32_t>(std::numeric_limits<int>::max()))
  {
    Fail(label + ": the component count " + std::to_string(block.Components) + " is too large");
  }
  if (block.Rows != rows)
  {
    std::ostringstream msg;
    msg << label << ": the block has " << block.Rows << " rows, expected " << rows << " ("
        << header.Views << " views x " << header.Lights << " lights";
    if (header.Kind == Format::FMF)
    {
      msg << " x " << header.Channels << " channels";
    }
    msg << ")";
    if (block.Rows == header.Texels && block.Columns == rows)
    {
      msg << "; the transposed layout (texels as rows) is not supported";
    }
    Fail(msg.str());
  }
  if (block.Columns != header.Texels)
  {
    Fail(label + ": the block has " + std::to_string(block.Columns) + " columns, expected " +
      std::to_string(header.Texels) + " (" + std::to_string(header.Width) + " x " +
      std::to_string(header.Height) + " texels)");
  }
  const std::string what = label + ": the singular values, U and S*V^T";
  const uint64_t values = CheckedSum(
    CheckedSum(block.Components, CheckedProduct(block.Rows, block.Components, what), what),
    CheckedProduct(block.Columns, block.Components, what), what);
  source.NeedCount(values, static_cast<uint64_t>(block.ScalarSize), what);
  if (!read)
  {
    source.Skip(values * block.ScalarSize, what);
    return block;
  }

  block.SingularValues = ReadMatrix(
    source, block.ScalarSize, 1, block.Components, label, "singular values", header.Width);
  block.U =
    ReadMatrix(source, block.ScalarSize, block.Rows, block.Components, label, "U", header.Width);
  block.SxV = ReadMatrix(
    source, block.ScalarSize, block.Columns, block.Components, label, "S*V^T", header.Width);
  return block;
}

std::string ChannelLabel(const Header& header, uint32_t c)
{
  std::string label = "channel " + std::to_string(c);
  if (c < header.ChannelNames.size() && !header.ChannelNames[c].empty())
  {
    label += " ('" + Printable(header.ChannelNames[c]) + "')";
  }
  return label;
}

// Every block after the header, and the end of the file right after the
// last; with read false the values are skipped (the file's structure only).
std::vector<Block> ReadBlocks(Source& source, const Header& header, bool read)
{
  std::vector<Block> blocks;
  if (header.Kind == Format::DFMF)
  {
    for (uint32_t c = 0; c < header.Channels; ++c)
    {
      blocks.push_back(ReadBlock(source, header, ChannelLabel(header, c), header.Images, read));
    }
  }
  else
  {
    blocks.push_back(ReadBlock(source, header, "the FMF block",
      CheckedProduct(header.Images, header.Channels, "the FMF row count"), read));
  }
  if (source.Left() != 0)
  {
    Fail(std::to_string(source.Left()) + " trailing bytes after the last block (the file " +
      "should end at offset " + std::to_string(source.Position) + ")");
  }
  return blocks;
}

// Reorders the stored rows of S*V^T (top row first) in place to VTK's
// point order (bottom row first).
void Unflip(vtkDataArray* array, uint32_t width, uint32_t height)
{
  const size_t row =
    static_cast<size_t>(width) * array->GetNumberOfComponents() * array->GetDataTypeSize();
  unsigned char* data = static_cast<unsigned char*>(array->GetVoidPointer(0));
  for (uint32_t j = 0; j < height / 2; ++j)
  {
    std::swap_ranges(data + row * j, data + row * (j + 1), data + row * (height - 1 - j));
  }
}

// FMF's U interleaves the channels (row = image * N + c); this picks one.
vtkSmartPointer<vtkDataArray> ChannelRows(vtkDataArray* u, uint32_t channels, uint32_t c)
{
  vtkSmartPointer<vtkDataArray> array = NewArray(u->GetDataTypeSize() == 8 ? 8 : 4);
  const int components = u->GetNumberOfComponents();
  const vtkIdType images = u->GetNumberOfTuples() / channels;
  Allocate(array, components, images, "the angular factors");
  const size_t row = static_cast<size_t>(components) * u->GetDataTypeSize();
  const unsigned char* from = static_cast<const unsigned char*>(u->GetVoidPointer(0));
  unsigned char* to = static_cast<unsigned char*>(array->GetVoidPointer(0));
  for (vtkIdType m = 0; m < images; ++m)
  {
    std::memcpy(to + row * m, from + row * (static_cast<size_t>(m) * channels + c), row);
  }
  return array;
}

vtkSmartPointer<vtkDoubleArray> DirectionArray(const char* name, const std::vector<double>& values)
{
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName(name);
  array->SetNumberOfComponents(3);
  array->SetNumberOfTuples(static_cast<vtkIdType>(values.size() / 3));
  std::copy(values.begin(), values.end(), array->GetPointer(0));
  return array;
}

std::vector<double> ViewPerImage(const Header& header)
{
  std::vector<double> views(3 * static_cast<size_t>(header.Images));
  for (size_t m = 0; m < header.Images; ++m)
  {
    std::copy_n(&header.ViewDirections[3 * (m / header.Lights)], 3, &views[3 * m]);
  }
  return views;
}

void AddDirections(const Header& header, vtkFieldData* fd)
{
  fd->AddArray(DirectionArray(vtkBTFSample::VIEW_DIRECTIONS(), ViewPerImage(header)));
  fd->AddArray(DirectionArray(vtkBTFSample::LIGHT_DIRECTIONS(), header.LightDirections));
}

void AddInt(vtkFieldData* fd, const char* name, int value)
{
  vtkNew<vtkIntArray> array;
  array->SetName(name);
  array->InsertNextValue(value);
  fd->AddArray(array);
}

void AddFloats(vtkFieldData* fd, const char* name, int components, const float* values, size_t n)
{
  vtkNew<vtkFloatArray> array;
  array->SetName(name);
  array->SetNumberOfComponents(components);
  array->SetNumberOfTuples(static_cast<vtkIdType>(n / components));
  std::copy_n(values, n, array->GetPointer(0));
  fd->AddArray(array);
}

void AddStrings(vtkFieldData* fd, const char* name, const std::vector<std::string>& values)
{
  vtkNew<vtkStringArray> array;
  array->SetName(name);
  for (const std::string& value : values)
  {
    array->InsertNextValue(value);
  }
  fd->AddArray(array);
}

void BuildFactors(const Header& header, std::vector<Block>& blocks, vtkImageData* out)
{
  out->Initialize();
  out->SetDimensions(static_cast<int>(header.Width), static_cast<int>(header.Height), 1);
  out->SetSpacing(1.0, 1.0, 1.0);
  out->SetOrigin(0.0, 0.0, 0.0);
  vtkPointData* pd = out->GetPointData();
  vtkFieldData* fd = out->GetFieldData();
  for (uint32_t c = 0; c < header.Channels; ++c)
  {
    const std::string suffix = std::to_string(c);
    vtkSmartPointer<vtkDataArray> spatial, angular, singular;
    if (header.Kind == Format::DFMF)
    {
      Unflip(blocks[c].SxV, header.Width, header.Height);
      spatial = blocks[c].SxV;
      angular = blocks[c].U;
      singular = blocks[c].SingularValues;
    }
    else
    {
      if (c == 0)
      {
        Unflip(blocks[0].SxV, header.Width, header.Height);
      }
      // One block serves all channels: share its buffers.
      spatial = NewArray(blocks[0].ScalarSize == 8 ? 8 : 4);
      spatial->ShallowCopy(blocks[0].SxV);
      singular = NewArray(blocks[0].ScalarSize == 8 ? 8 : 4);
      singular->ShallowCopy(blocks[0].SingularValues);
      angular = ChannelRows(blocks[0].U, header.Channels, c);
    }
    spatial->SetName(("SpatialFactors" + suffix).c_str());
    angular->SetName(("AngularFactors" + suffix).c_str());
    singular->SetName(("SingularValues" + suffix).c_str());
    pd->AddArray(spatial);
    fd->AddArray(angular);
    fd->AddArray(singular);
  }
  AddInt(fd, "ColorModel", header.Kind == Format::DFMF ? header.ColorModel : 0);
  AddDirections(header, fd);
  AddStrings(fd, "Signature", { header.Signature });
  AddInt(fd, "HeaderVersion", static_cast<int>(header.Version));
  AddInt(fd, "CosineFlag", static_cast<int>(header.CosineFlag));
  AddStrings(fd, "ChannelNames", header.ChannelNames);
  AddStrings(fd, "MeasurementSetup", { header.MeasurementSetup });
  AddStrings(fd, "ImageSensor", { header.ImageSensor });
  AddStrings(fd, "LightSource", { header.LightSource });
  if (header.HasXML)
  {
    AddStrings(fd, "XML", { header.XML });
  }
  AddFloats(fd, "PixelsPerMillimeter", 1, &header.PixelsPerMillimeter, 1);
  AddFloats(fd, "RGBScaleFactor", 3, header.RGBScaleFactor, 3);
  if (header.HasRotations)
  {
    AddFloats(fd, "Rotations", 9, header.Rotations.data(), header.Rotations.size());
  }
  if (header.Kind == Format::DFMF)
  {
    AddFloats(fd, "ColorMean", 3, header.ColorMean, 3);
    AddFloats(fd, "ColorTransform", 9, header.ColorTransform, 9);
  }
  else
  {
    AddInt(fd, "DynamicRangeReduction", static_cast<int>(header.DynamicRangeReduction));
    if (header.FMFHeaderVersion >= 2)
    {
      vtkNew<vtkIntArray> size;
      size->SetName("HeightMapDimensions");
      size->InsertNextValue(static_cast<int>(header.HeightMapSize[0]));
      size->InsertNextValue(static_cast<int>(header.HeightMapSize[1]));
      fd->AddArray(size);
      AddFloats(fd, "HeightMap", 1, header.HeightMap.data(), header.HeightMap.size());
    }
  }
}

template <typename T>
void Accumulate(const T* angular, const T* spatial, int components, vtkIdType texels, double* out)
{
  for (vtkIdType t = 0; t < texels; ++t)
  {
    const T* s = spatial + static_cast<size_t>(t) * components;
    double sum = 0.0;
    for (int k = 0; k < components; ++k)
    {
      sum += static_cast<double>(angular[k]) * static_cast<double>(s[k]);
    }
    out[3 * t] = sum;
  }
}

void Decode(
  const Header& header, vtkImageData* factors, vtkImageData* sample, vtkTypeInt64 maximumBytes)
{
  if (header.Channels != 3)
  {
    Fail("the decoded sample needs 3 colour channels, the file has " +
      std::to_string(header.Channels) + " (output port 1 gives the factors)");
  }
  const bool logYUV = header.Kind == Format::DFMF && header.ColorModel == 11;
  if (header.Kind == Format::DFMF && header.ColorModel != 0 && !logYUV)
  {
    Fail("colour model " + std::to_string(header.ColorModel) +
      " is not supported for decoding (0 = RGB and 11 = log-YUV are; output port 1 gives the "
      "factors)");
  }
  const bool restoreRange = header.Kind == Format::FMF && header.DynamicRangeReduction != 0;
  const vtkIdType texels = static_cast<vtkIdType>(header.Texels);
  const vtkIdType images = static_cast<vtkIdType>(header.Images);
  const uint64_t values = CheckedProduct(
    CheckedProduct(header.Texels, header.Images, "the decoded sample"), 3, "the decoded sample");
  const uint64_t bytes = CheckedProduct(values, 4, "the decoded sample");
  if (maximumBytes > 0 && bytes > static_cast<uint64_t>(maximumBytes))
  {
    std::ostringstream msg;
    msg << "the decoded sample of " << header.Width << " x " << header.Height << " texels x "
        << header.Images << " images needs " << bytes
        << " bytes, more than the MaximumSampleSize of " << maximumBytes
        << " bytes (output port 1 gives the factors, about the file's size)";
    Fail(msg.str());
  }
  const std::string tooLarge = vtkBTFSample::CheckSize(header.Width, header.Height, header.Images);
  if (!tooLarge.empty())
  {
    Fail("the decoded sample is too large: " + tooLarge);
  }
  if (!vtkBTFSample::Allocate(sample, static_cast<int>(header.Width),
        static_cast<int>(header.Height), static_cast<int>(header.Images)))
  {
    Fail("out of memory for the decoded sample (" + std::to_string(bytes) + " bytes)");
  }
  float* btf = vtkBTFSample::GetBTFArray(sample)->GetPointer(0);
  std::vector<double> image(3 * static_cast<size_t>(texels));
  for (vtkIdType m = 0; m < images; ++m)
  {
    for (int c = 0; c < 3; ++c)
    {
      const std::string suffix = std::to_string(c);
      vtkDataArray* angular =
        factors->GetFieldData()->GetArray(("AngularFactors" + suffix).c_str());
      vtkDataArray* spatial =
        factors->GetPointData()->GetArray(("SpatialFactors" + suffix).c_str());
      const int components = spatial->GetNumberOfComponents();
      if (auto* a = vtkDoubleArray::SafeDownCast(angular))
      {
        Accumulate(a->GetPointer(static_cast<vtkIdType>(m) * components),
          vtkDoubleArray::SafeDownCast(spatial)->GetPointer(0), components, texels, &image[c]);
      }
      else
      {
        Accumulate(
          vtkFloatArray::SafeDownCast(angular)->GetPointer(static_cast<vtkIdType>(m) * components),
          vtkFloatArray::SafeDownCast(spatial)->GetPointer(0), components, texels, &image[c]);
      }
    }
    const double cosine = header.CosineFlag ? 1.0 : header.LightDirections[3 * m + 2];
    for (vtkIdType t = 0; t < texels; ++t)
    {
      double* v = &image[3 * t];
      if (logYUV)
      {
        const double y = std::exp(v[0]) - DynamicRangeEpsilon;
        const double u = v[1] * (y + DynamicRangeEpsilon);
        const double w = v[2] * (y + DynamicRangeEpsilon);
        v[0] = y + 1.13983 * w;
        v[1] = y - 0.39465 * u - 0.5806 * w;
        v[2] = y + 2.03211 * u;
      }
      float* out = btf + 3 * (static_cast<size_t>(m) * texels + t);
      for (int c = 0; c < 3; ++c)
      {
        double value = v[c];
        if (restoreRange)
        {
          value = std::exp(value) - DynamicRangeEpsilon;
        }
        out[c] = static_cast<float>(value * cosine);
        if (!std::isfinite(out[c]))
        {
          std::ostringstream msg;
          msg << "decoding gives a non-finite value at texel (" << t % header.Width << ", "
              << t / header.Width << "), image " << m << ", channel " << c;
          Fail(msg.str());
        }
      }
    }
  }
  AddDirections(header, sample->GetFieldData());
  const std::string problem = vtkBTFSample::Validate(sample);
  if (!problem.empty())
  {
    Fail("the decoded sample is invalid: " + problem);
  }
}
}

//------------------------------------------------------------------------------
vtkBTFUBO2014Reader::vtkBTFUBO2014Reader()
{
  this->SetNumberOfInputPorts(0);
  this->SetNumberOfOutputPorts(2);
}

//------------------------------------------------------------------------------
vtkBTFUBO2014Reader::~vtkBTFUBO2014Reader()
{
  this->SetFileName(nullptr);
}

//------------------------------------------------------------------------------
void vtkBTFUBO2014Reader::ReportError(const std::string& what)
{
  vtkErrorMacro(<< "UBO2014 file '" << (this->FileName ? this->FileName : "") << "': " << what);
}

//------------------------------------------------------------------------------
void vtkBTFUBO2014Reader::ResetHeaderInformation()
{
  this->Signature.clear();
  this->HeaderVersion = 0;
  this->Width = 0;
  this->Height = 0;
  this->NumberOfViews = 0;
  this->NumberOfLights = 0;
  this->NumberOfChannels = 0;
  this->ColorModel = 0;
  this->CosineFlag = 0;
}

//------------------------------------------------------------------------------
int vtkBTFUBO2014Reader::CanReadFile(const char* name)
{
  if (!name || !*name)
  {
    return 0;
  }
  try
  {
    Source source;
    source.Open(name);
    Header header;
    ReadHeader(source, header, false);
    ReadBlocks(source, header, false);
    return 1;
  }
  catch (...)
  {
    return 0;
  }
}

//------------------------------------------------------------------------------
vtkTypeBool vtkBTFUBO2014Reader::ProcessRequest(
  vtkInformation* request, vtkInformationVector** inputs, vtkInformationVector* outputs)
{
  if (request->Has(vtkDemandDrivenPipeline::REQUEST_DATA_NOT_GENERATED()))
  {
    // A request for the factors alone leaves the decoded sample alone.
    if (request->Has(vtkExecutive::FROM_OUTPUT_PORT()) &&
      request->Get(vtkExecutive::FROM_OUTPUT_PORT()) == 1)
    {
      outputs->GetInformationObject(0)->Set(vtkDemandDrivenPipeline::DATA_NOT_GENERATED(), 1);
    }
    return 1;
  }
  return this->Superclass::ProcessRequest(request, inputs, outputs);
}

//------------------------------------------------------------------------------
int vtkBTFUBO2014Reader::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputs)
{
  this->ResetHeaderInformation();
  Header header;
  try
  {
    if (!this->FileName || !*this->FileName)
    {
      Fail("no FileName is set");
    }
    Source source;
    source.Open(this->FileName);
    ReadHeader(source, header, false);
  }
  catch (const ParseError& error)
  {
    this->ReportError(error.What);
    return 0;
  }
  catch (const std::bad_alloc&)
  {
    this->ReportError("out of memory while reading the header");
    return 0;
  }
  this->Signature = header.Signature;
  this->HeaderVersion = static_cast<int>(header.Version);
  this->Width = static_cast<int>(header.Width);
  this->Height = static_cast<int>(header.Height);
  this->NumberOfViews = static_cast<int>(header.Views);
  this->NumberOfLights = static_cast<int>(header.Lights);
  this->NumberOfChannels = static_cast<int>(header.Channels);
  this->ColorModel = header.Kind == Format::DFMF ? header.ColorModel : 0;
  this->CosineFlag = static_cast<int>(header.CosineFlag);

  const double spacing[3] = { 1.0, 1.0, 1.0 };
  const double origin[3] = { 0.0, 0.0, 0.0 };
  for (int port = 0; port < 2; ++port)
  {
    vtkInformation* info = outputs->GetInformationObject(port);
    const int extent[6] = { 0, this->Width - 1, 0, this->Height - 1, 0,
      port == 0 ? static_cast<int>(header.Images) - 1 : 0 };
    info->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
    info->Set(vtkDataObject::SPACING(), spacing, 3);
    info->Set(vtkDataObject::ORIGIN(), origin, 3);
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkBTFUBO2014Reader::RequestData(
  vtkInformation* request, vtkInformationVector**, vtkInformationVector* outputs)
{
  const bool factorsOnly = request->Has(vtkExecutive::FROM_OUTPUT_PORT()) &&
    request->Get(vtkExecutive::FROM_OUTPUT_PORT()) == 1;
  vtkImageData* sample = vtkImageData::GetData(outputs, 0);
  vtkImageData* factors = vtkImageData::GetData(outputs, 1);
  try
  {
    if (!this->FileName || !*this->FileName)
    {
      Fail("no FileName is set");
    }
    if (this->MaximumSampleSize < 0)
    {
      Fail("MaximumSampleSize is " + std::to_string(this->MaximumSampleSize) +
        ", which is negative (0 is no cap)");
    }
    Source source;
    source.Open(this->FileName);
    Header header;
    ReadHeader(source, header, true);
    std::vector<Block> blocks = ReadBlocks(source, header, true);
    BuildFactors(header, blocks, factors);
    blocks.clear();
    if (!factorsOnly)
    {
      Decode(header, factors, sample, this->MaximumSampleSize);
    }
  }
  catch (const ParseError& error)
  {
    this->ReportError(error.What);
    factors->Initialize();
    if (!factorsOnly)
    {
      sample->Initialize();
    }
    return 0;
  }
  catch (const std::bad_alloc&)
  {
    this->ReportError("out of memory");
    factors->Initialize();
    if (!factorsOnly)
    {
      sample->Initialize();
    }
    return 0;
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkBTFUBO2014Reader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "MaximumSampleSize: " << this->MaximumSampleSize << "\n";
  os << indent << "Signature: " << this->Signature << "\n";
  os << indent << "HeaderVersion: " << this->HeaderVersion << "\n";
  os << indent << "Width: " << this->Width << "\n";
  os << indent << "Height: " << this->Height << "\n";
  os << indent << "NumberOfViews: " << this->NumberOfViews << "\n";
  os << indent << "NumberOfLights: " << this->NumberOfLights << "\n";
  os << indent << "NumberOfChannels: " << this->NumberOfChannels << "\n";
  os << indent << "ColorModel: " << this->ColorModel << "\n";
  os << indent << "CosineFlag: " << this->CosineFlag << "\n";
}
