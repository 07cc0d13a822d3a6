// The UBO2014 reader: tiny files of every signature variant and scalar size,
// written here from known factors, decode to exactly U * (S V^T) (with the
// y-flip, log-YUV and the cosine rule); port 1 gives the stored factors;
// every truncation and each kind of corruption fails with a clear error.
#include "BTFIOTestUtilities.h"
#include "vtkBTFImageFolderReader.h"
#include "vtkBTFModel.h"
#include "vtkBTFModelReader.h"
#include "vtkBTFModelWriter.h"
#include "vtkBTFSample.h"
#include "vtkBTFSampleReader.h"
#include "vtkBTFSampleWriter.h"
#include "vtkBTFUBO2014ModelReader.h"
#include "vtkBTFUBO2014Reader.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkIntArray.h"
#include "vtkLogger.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"
#include "vtkStringOutputWindow.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <string>
#include <vector>

#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

// GCC says __SANITIZE_ADDRESS__, clang __has_feature(address_sanitizer).
#if defined(__SANITIZE_ADDRESS__)
#define VTKBTF_ADDRESS_SANITIZER
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define VTKBTF_ADDRESS_SANITIZER
#endif
#endif

namespace
{
//------------------------------------------------------------------------------
// A little-endian byte writer.
struct Bytes
{
  std::string Data;

  size_t Offset() const { return this->Data.size(); }
  void U8(unsigned v) { this->Data.push_back(static_cast<char>(v & 0xff)); }
  void U32(uint32_t v)
  {
    for (int b = 0; b < 4; ++b)
    {
      this->U8((v >> (8 * b)) & 0xff);
    }
  }
  void I32(int32_t v)
  {
    uint32_t bits;
    std::memcpy(&bits, &v, 4);
    this->U32(bits);
  }
  void F32(float v)
  {
    uint32_t bits;
    std::memcpy(&bits, &v, 4);
    this->U32(bits);
  }
  void F64(double v)
  {
    uint64_t bits;
    std::memcpy(&bits, &v, 8);
    this->U32(static_cast<uint32_t>(bits));
    this->U32(static_cast<uint32_t>(bits >> 32));
  }
  void Chars(const std::string& s, size_t n)
  {
    std::string padded = s;
    padded.resize(n, '\0');
    this->Data += padded;
  }
};

void PutU32(std::string& data, size_t offset, uint32_t v)
{
  for (int b = 0; b < 4; ++b)
  {
    data[offset + b] = static_cast<char>((v >> (8 * b)) & 0xff);
  }
}

void PutF32(std::string& data, size_t offset, float v)
{
  uint32_t bits;
  std::memcpy(&bits, &v, 4);
  PutU32(data, offset, bits);
}

// Half bits of a value that a half holds exactly (zero or normal); the test
// only uses such values.
uint16_t HalfBits(double v, bool& exact)
{
  if (v == 0.0)
  {
    return std::signbit(v) ? 0x8000 : 0;
  }
  const uint16_t sign = v < 0 ? 0x8000 : 0;
  int e;
  const double m = std::frexp(std::fabs(v), &e); // |v| = m 2^e, m in [0.5, 1)
  const int exponent = e - 1 + 15;
  const double fraction = (m * 2.0 - 1.0) * 1024.0;
  exact = exact && exponent >= 1 && exponent <= 30 && fraction == std::floor(fraction);
  return static_cast<uint16_t>(sign | (exponent << 10) | static_cast<int>(fraction));
}

//------------------------------------------------------------------------------
// A file to write: the header fields and the factors, in the order of the
// format (see vtkBTFUBO2014Reader.h).
struct Factors
{
  int ScalarSize = 4;
  uint32_t Components = 1;
  std::vector<double> S, U, SV; // C, rows x C, columns x C (stored order)
};

struct Spec
{
  std::string Magic = "!DFMF08FC"; // or !FMF12FCE, !FMF06FC
  bool Rotations = true;
  uint32_t Version = 4;
  uint32_t Cosine = 1;
  std::string XML = "<measurement/>";
  std::vector<std::string> ChannelNames = { "R", "G", "B" };
  uint32_t Views = 2, Lights = 3;
  std::vector<float> ViewAngles;  // Views x (theta, phi)
  std::vector<float> LightAngles; // Views x Lights x (theta, phi)
  uint32_t Width = 3, Height = 2;
  std::vector<float> RotationValues; // n x 9
  int32_t ColorModel = 0;
  int FMFHeaderVersion = 2;
  uint32_t DynamicRange = 0;
  uint32_t HeightMapSize[2] = { 0, 0 };
  std::vector<double> HeightMap;
  std::vector<Factors> Blocks; // one per channel (DFMF) or one (FMF)

  bool IsDFMF() const { return this->Magic == "!DFMF08FC"; }
  uint32_t Channels() const
  {
    return this->Version > 3 ? static_cast<uint32_t>(this->ChannelNames.size()) : 3;
  }
  uint32_t Images() const { return this->Views * this->Lights; }
  uint32_t Texels() const { return this->Width * this->Height; }
};

// Offsets of the fields the corruption tests patch.
struct Layout
{
  size_t Size = 0, Version = 0, XMLLength = 0, ChannelCount = 0, ViewCount = 0, View0Theta = 0,
         LightCount0 = 0, LightCount1 = 0, Light0Theta = 0, Width = 0, Height = 0, Rotation0 = 0,
         FMFHeaderVersion = 0, HeightMap = 0, ColorModel = 0;
  std::vector<size_t> BlockScalar, BlockComponents, BlockRows, BlockColumns, S, U, SV;
};

void WriteValue(Bytes& out, int scalarSize, double v)
{
  if (scalarSize == 2)
  {
    bool exact = true;
    const uint16_t bits = HalfBits(v, exact);
    if (!exact)
    {
      std::cerr << "test bug: " << v << " is not exactly a half\n";
    }
    out.U8(bits & 0xff);
    out.U8(bits >> 8);
  }
  else if (scalarSize == 4)
  {
    out.F32(static_cast<float>(v));
  }
  else
  {
    out.F64(v);
  }
}

std::string Write(const Spec& spec, Layout* layout = nullptr, int sizeDelta = 0)
{
  Layout local;
  Layout& at = layout ? *layout : local;
  Bytes out;
  out.Data = spec.Magic;
  if (spec.Rotations)
  {
    out.Data += "R";
  }
  const size_t start = out.Offset();
  at.Size = out.Offset();
  out.U32(0); // patched below
  at.Version = out.Offset();
  out.U32(spec.Version);
  out.Chars("UBO test dome", 80);
  out.Chars("no sensor", 80);
  out.Chars("LED", 80);
  out.F32(20.0f);
  out.F32(1.0f);
  out.F32(1.0f);
  out.F32(1.0f);
  if (spec.Version > 1)
  {
    out.U32(spec.Cosine);
  }
  if (spec.Version > 2)
  {
    at.XMLLength = out.Offset();
    out.U32(static_cast<uint32_t>(spec.XML.size()));
    out.Data += spec.XML;
  }
  if (spec.Version > 3)
  {
    at.ChannelCount = out.Offset();
    out.U32(static_cast<uint32_t>(spec.ChannelNames.size()));
    for (const std::string& name : spec.ChannelNames)
    {
      out.U32(static_cast<uint32_t>(name.size()));
      out.Data += name;
    }
  }
  PutU32(out.Data, start, static_cast<uint32_t>(out.Offset() - start + sizeDelta));

  at.ViewCount = out.Offset();
  out.U32(spec.Views);
  for (uint32_t v = 0; v < spec.Views; ++v)
  {
    if (v == 0)
    {
      at.View0Theta = out.Offset();
    }
    out.F32(spec.ViewAngles[2 * v]);
    out.F32(spec.ViewAngles[2 * v + 1]);
    if (v < 2)
    {
      (v == 0 ? at.LightCount0 : at.LightCount1) = out.Offset();
    }
    out.U32(spec.Lights);
    if (v == 0)
    {
      at.Light0Theta = out.Offset();
    }
    for (uint32_t l = 0; l < spec.Lights; ++l)
    {
      out.F32(spec.LightAngles[2 * (v * spec.Lights + l)]);
      out.F32(spec.LightAngles[2 * (v * spec.Lights + l) + 1]);
    }
  }
  at.Width = out.Offset();
  out.U32(spec.Width);
  at.Height = out.Offset();
  out.U32(spec.Height);
  if (spec.Rotations)
  {
    out.U32(static_cast<uint32_t>(spec.RotationValues.size() / 9));
    at.Rotation0 = out.Offset();
    for (float r : spec.RotationValues)
    {
      out.F32(r);
    }
  }
  if (spec.IsDFMF())
  {
    uint32_t maximum = 0;
    for (const Factors& f : spec.Blocks)
    {
      maximum = std::max(maximum, f.Components);
    }
    out.U32(maximum);
    at.ColorModel = out.Offset();
    out.I32(spec.ColorModel);
    for (int k = 0; k < 3; ++k)
    {
      out.F32(0.0f);
    }
    for (int k = 0; k < 9; ++k)
    {
      out.F32(k % 4 == 0 ? 1.0f : 0.0f);
    }
  }
  else
  {
    if (spec.Magic == "!FMF12FCE")
    {
      at.FMFHeaderVersion = out.Offset();
      out.U8(static_cast<unsigned>(spec.FMFHeaderVersion));
      if (spec.FMFHeaderVersion >= 1)
      {
        out.U32(spec.DynamicRange);
      }
      if (spec.FMFHeaderVersion >= 2)
      {
        out.U32(spec.HeightMapSize[0]);
        out.U32(spec.HeightMapSize[1]);
        at.HeightMap = out.Offset();
        for (double h : spec.HeightMap)
        {
          WriteValue(out, 2, h);
        }
      }
    }
    out.U32(spec.Blocks[0].Components);
  }
  for (const Factors& f : spec.Blocks)
  {
    at.BlockScalar.push_back(out.Offset());
    out.U8(static_cast<unsigned>(f.ScalarSize));
    at.BlockComponents.push_back(out.Offset());
    out.U32(f.Components);
    at.BlockRows.push_back(out.Offset());
    out.U32(static_cast<uint32_t>(f.U.size() / f.Components));
    at.BlockColumns.push_back(out.Offset());
    out.U32(static_cast<uint32_t>(f.SV.size() / f.Components));
    at.S.push_back(out.Offset());
    for (double v : f.S)
    {
      WriteValue(out, f.ScalarSize, v);
    }
    at.U.push_back(out.Offset());
    for (double v : f.U)
    {
      WriteValue(out, f.ScalarSize, v);
    }
    at.SV.push_back(out.Offset());
    for (double v : f.SV)
    {
      WriteValue(out, f.ScalarSize, v);
    }
  }
  return out.Data;
}

// Deterministic factor values: multiples of 1/16 (exact in every scalar
// type), plus a part below float precision for double blocks.
double Value(int seed, size_t i, int scalarSize, double scale)
{
  const double base = static_cast<double>(static_cast<int>((i * 37 + seed * 11) % 23) - 11) / 16.0;
  return scale * base + (scalarSize == 8 ? 1e-10 * static_cast<double>(i + 1) : 0.0);
}

Factors MakeFactors(int seed, int scalarSize, uint32_t components, uint32_t rows, uint32_t columns,
  double scale = 1.0)
{
  Factors f;
  f.ScalarSize = scalarSize;
  f.Components = components;
  for (uint32_t k = 0; k < components; ++k)
  {
    f.S.push_back(static_cast<double>(components - k) + (scalarSize == 8 ? 1e-12 : 0.0));
  }
  for (size_t i = 0; i < static_cast<size_t>(rows) * components; ++i)
  {
    f.U.push_back(Value(seed, i, scalarSize, 1.0));
  }
  for (size_t i = 0; i < static_cast<size_t>(columns) * components; ++i)
  {
    f.SV.push_back(Value(seed + 5, i, scalarSize, scale));
  }
  return f;
}

// A spec with directions, optional rotations and factors for the format;
// scalarSizes has one entry per channel block (DFMF) or one (FMF).
Spec MakeSpec(const std::string& magic, bool rotations, uint32_t version,
  const std::vector<int>& scalarSizes, const std::vector<uint32_t>& components)
{
  Spec spec;
  spec.Magic = magic;
  spec.Rotations = rotations;
  spec.Version = version;
  for (uint32_t v = 0; v < spec.Views; ++v)
  {
    spec.ViewAngles.push_back(0.1f + 0.4f * static_cast<float>(v));
    spec.ViewAngles.push_back(0.5f * static_cast<float>(v));
    for (uint32_t l = 0; l < spec.Lights; ++l)
    {
      // Each view's light list differs a little.
      spec.LightAngles.push_back(0.2f + 0.3f * static_cast<float>(l));
      spec.LightAngles.push_back(
        1.0f + 0.7f * static_cast<float>(l) + 0.1f * static_cast<float>(v));
    }
  }
  if (rotations)
  {
    spec.RotationValues = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
  }
  if (spec.IsDFMF())
  {
    for (size_t c = 0; c < scalarSizes.size(); ++c)
    {
      spec.Blocks.push_back(MakeFactors(
        static_cast<int>(c), scalarSizes[c], components[c], spec.Images(), spec.Texels()));
    }
  }
  else
  {
    spec.Blocks.push_back(MakeFactors(
      0, scalarSizes[0], components[0], spec.Images() * spec.Channels(), spec.Texels()));
  }
  return spec;
}

//------------------------------------------------------------------------------
// The reference decoding, written from the format description, independent
// of the reader.
double StoredValue(const Spec& spec, uint32_t c, uint32_t m, uint32_t i, uint32_t j)
{
  const uint32_t stored = i + spec.Width * (spec.Height - 1 - j); // the y-flip
  const Factors& f = spec.IsDFMF() ? spec.Blocks[c] : spec.Blocks[0];
  const uint32_t row = spec.IsDFMF() ? m : m * spec.Channels() + c;
  double sum = 0.0;
  for (uint32_t k = 0; k < f.Components; ++k)
  {
    sum += f.U[row * f.Components + k] * f.SV[stored * f.Components + k];
  }
  return sum;
}

void ExpectedRGB(const Spec& spec, uint32_t m, uint32_t i, uint32_t j, double rgb[3])
{
  double v[3];
  for (uint32_t c = 0; c < 3; ++c)
  {
    v[c] = StoredValue(spec, c, m, i, j);
  }
  if (spec.IsDFMF() && spec.ColorModel == 11)
  {
    const double y = std::exp(v[0]) - 1e-5;
    const double u = v[1] * (y + 1e-5);
    const double w = v[2] * (y + 1e-5);
    v[0] = y + 1.13983 * w;
    v[1] = y - 0.39465 * u - 0.5806 * w;
    v[2] = y + 2.03211 * u;
  }
  const bool cosineInData = spec.Version > 1 && spec.Cosine != 0;
  const double cosine = cosineInData ? 1.0 : std::cos(static_cast<double>(spec.LightAngles[2 * m]));
  for (int c = 0; c < 3; ++c)
  {
    double value = v[c];
    if (!spec.IsDFMF() && spec.Magic == "!FMF12FCE" && spec.FMFHeaderVersion >= 1 &&
      spec.DynamicRange != 0)
    {
      value = std::exp(value) - 1e-5;
    }
    rgb[c] = value * cosine;
  }
}

void Direction(float theta, float phi, double d[3])
{
  d[0] = std::sin(static_cast<double>(theta)) * std::cos(static_cast<double>(phi));
  d[1] = std::sin(static_cast<double>(theta)) * std::sin(static_cast<double>(phi));
  d[2] = std::cos(static_cast<double>(theta));
}

//------------------------------------------------------------------------------
struct Run
{
  vtkSmartPointer<vtkBTFUBO2014Reader> Reader;
  int Ok = 0;
  bool Failed = false;
  std::string Message;
};

std::string Folder;

std::string PathOf(const std::string& name)
{
  return Folder + "/ubo2014_" + name + ".btf";
}

std::string Save(const std::string& name, const std::string& data)
{
  const std::string path = PathOf(name);
  std::ofstream file(path, std::ios::binary | std::ios::trunc);
  file.write(data.data(), static_cast<std::streamsize>(data.size()));
  return path;
}

// Updates the given port; port -1 only updates the information.
Run Read(const std::string& path, int port, vtkBTFUBO2014Reader* existing = nullptr)
{
  Run run;
  run.Reader = existing;
  if (!run.Reader)
  {
    run.Reader = vtkSmartPointer<vtkBTFUBO2014Reader>::New();
  }
  run.Reader->SetFileName(path.empty() ? nullptr : path.c_str());
  vtkNew<vtkTest::ErrorObserver> errors, executiveErrors;
  const unsigned long tag = run.Reader->AddObserver(vtkCommand::ErrorEvent, errors);
  const unsigned long executiveTag =
    run.Reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, executiveErrors);
  run.Ok = port < 0 ? run.Reader->GetExecutive()->UpdateInformation()
                    : run.Reader->GetExecutive()->Update(port);
  run.Reader->RemoveObserver(tag);
  run.Reader->GetExecutive()->RemoveObserver(executiveTag);
  run.Failed = errors->GetError();
  run.Message = errors->GetErrorMessage();
  return run;
}

bool ExpectFailure(
  const std::string& what, const std::string& data, const std::string& fragment, int port = 0)
{
  const Run run = Read(Save("corrupt", data), port);
  if (run.Ok || !run.Failed || run.Message.find("UBO2014 file '") == std::string::npos ||
    run.Message.find(fragment) == std::string::npos)
  {
    std::cerr << what << ": expected a failed update with an error naming '" << fragment
              << "', got ok=" << run.Ok << ", errors '" << run.Message << "'\n";
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
bool Near(double actual, double expected, double tolerance)
{
  return std::fabs(actual - expected) <= tolerance * std::max(1.0, std::fabs(expected));
}

bool CheckSample(const std::string& what, const Spec& spec, vtkImageData* sample)
{
  const std::string problem = vtkBTFSample::Validate(sample);
  if (!problem.empty())
  {
    std::cerr << what << ": the sample is invalid: " << problem << "\n";
    return false;
  }
  int dims[3];
  sample->GetDimensions(dims);
  if (dims[0] != static_cast<int>(spec.Width) || dims[1] != static_cast<int>(spec.Height) ||
    dims[2] != static_cast<int>(spec.Images()))
  {
    std::cerr << what << ": dimensions " << dims[0] << " x " << dims[1] << " x " << dims[2] << "\n";
    return false;
  }
  if (sample->GetFieldData()->GetAbstractArray(vtkBTFSample::ANGULAR_GRID()))
  {
    std::cerr << what << ": irregular directions must not have an AngularGrid\n";
    return false;
  }
  vtkFloatArray* btf = vtkBTFSample::GetBTFArray(sample);
  for (uint32_t m = 0; m < spec.Images(); ++m)
  {
    for (uint32_t j = 0; j < spec.Height; ++j)
    {
      for (uint32_t i = 0; i < spec.Width; ++i)
      {
        double expected[3];
        ExpectedRGB(spec, m, i, j, expected);
        const vtkIdType t = i + spec.Width * (j + static_cast<vtkIdType>(spec.Height) * m);
        for (int c = 0; c < 3; ++c)
        {
          const double actual = btf->GetTypedComponent(t, c);
          if (!Near(actual, expected[c], 2e-6))
          {
            std::cerr << what << ": BTF at texel (" << i << ", " << j << "), image " << m
                      << ", channel " << c << " is " << actual << ", expected " << expected[c]
                      << "\n";
            return false;
          }
        }
      }
    }
  }
  vtkDataArray* views = sample->GetFieldData()->GetArray(vtkBTFSample::VIEW_DIRECTIONS());
  vtkDataArray* lights = sample->GetFieldData()->GetArray(vtkBTFSample::LIGHT_DIRECTIONS());
  for (uint32_t m = 0; m < spec.Images(); ++m)
  {
    const uint32_t v = m / spec.Lights;
    double view[3], light[3];
    Direction(spec.ViewAngles[2 * v], spec.ViewAngles[2 * v + 1], view);
    Direction(spec.LightAngles[2 * m], spec.LightAngles[2 * m + 1], light);
    for (int c = 0; c < 3; ++c)
    {
      if (!Near(views->GetComponent(m, c), view[c], 1e-12) ||
        !Near(lights->GetComponent(m, c), light[c], 1e-12))
      {
        std::cerr << what << ": the directions of image " << m << " are wrong\n";
        return false;
      }
    }
  }
  return true;
}

bool CheckFactors(const std::string& what, const Spec& spec, vtkImageData* factors)
{
  int dims[3];
  factors->GetDimensions(dims);
  if (dims[0] != static_cast<int>(spec.Width) || dims[1] != static_cast<int>(spec.Height) ||
    dims[2] != 1)
  {
    std::cerr << what << ": factor image dimensions " << dims[0] << " x " << dims[1] << " x "
              << dims[2] << "\n";
    return false;
  }
  vtkFieldData* fd = factors->GetFieldData();
  for (uint32_t c = 0; c < spec.Channels(); ++c)
  {
    const std::string suffix = std::to_string(c);
    const Factors& f = spec.IsDFMF() ? spec.Blocks[c] : spec.Blocks[0];
    vtkDataArray* spatial = factors->GetPointData()->GetArray(("SpatialFactors" + suffix).c_str());
    vtkDataArray* angular = fd->GetArray(("AngularFactors" + suffix).c_str());
    vtkDataArray* singular = fd->GetArray(("SingularValues" + suffix).c_str());
    if (!spatial || !angular || !singular)
    {
      std::cerr << what << ": channel " << c << " lacks a factor array\n";
      return false;
    }
    const int type = f.ScalarSize == 8 ? VTK_DOUBLE : VTK_FLOAT;
    if (spatial->GetDataType() != type || angular->GetDataType() != type ||
      singular->GetDataType() != type)
    {
      std::cerr << what << ": channel " << c << " factors are not of the stored precision\n";
      return false;
    }
    const int C = static_cast<int>(f.Components);
    if (spatial->GetNumberOfComponents() != C ||
      spatial->GetNumberOfTuples() != static_cast<vtkIdType>(spec.Texels()) ||
      angular->GetNumberOfComponents() != C ||
      angular->GetNumberOfTuples() != static_cast<vtkIdType>(spec.Images()) ||
      singular->GetNumberOfTuples() != C)
    {
      std::cerr << what << ": channel " << c << " factor arrays have the wrong shape\n";
      return false;
    }
    // Stored values, unchanged: exact comparisons (float files: the float
    // that was written).
    auto stored = [&](double v) { return f.ScalarSize == 8 ? v : static_cast<float>(v); };
    for (int k = 0; k < C; ++k)
    {
      if (singular->GetComponent(k, 0) != stored(f.S[k]))
      {
        std::cerr << what << ": SingularValues" << c << "[" << k << "] differs\n";
        return false;
      }
      for (uint32_t m = 0; m < spec.Images(); ++m)
      {
        const uint32_t row = spec.IsDFMF() ? m : m * spec.Channels() + c;
        if (angular->GetComponent(m, k) != stored(f.U[row * C + k]))
        {
          std::cerr << what << ": AngularFactors" << c << "[" << m << "][" << k << "] differs\n";
          return false;
        }
      }
      for (uint32_t j = 0; j < spec.Height; ++j)
      {
        for (uint32_t i = 0; i < spec.Width; ++i)
        {
          const uint32_t s = i + spec.Width * (spec.Height - 1 - j);
          if (spatial->GetComponent(i + spec.Width * j, k) != stored(f.SV[s * C + k]))
          {
            std::cerr << what << ": SpatialFactors" << c << " at texel (" << i << ", " << j
                      << ") differs\n";
            return false;
          }
        }
      }
    }
  }
  vtkIntArray* model = vtkIntArray::SafeDownCast(fd->GetArray("ColorModel"));
  if (!model || model->GetValue(0) != (spec.IsDFMF() ? spec.ColorModel : 0))
  {
    std::cerr << what << ": ColorModel is missing or wrong\n";
    return false;
  }
  if (!fd->GetArray("ViewDirections") || !fd->GetArray("LightDirections") ||
    fd->GetArray("ViewDirections")->GetNumberOfTuples() != spec.Images())
  {
    std::cerr << what << ": the factors lack the directions\n";
    return false;
  }
  vtkStringArray* signature = vtkStringArray::SafeDownCast(fd->GetAbstractArray("Signature"));
  const std::string expectedSignature = spec.Magic + (spec.Rotations ? "R" : "");
  if (!signature || signature->GetValue(0) != expectedSignature)
  {
    std::cerr << what << ": Signature is missing or wrong\n";
    return false;
  }
  return true;
}

bool CheckValid(const std::string& what, const Spec& spec)
{
  const std::string path = Save(what, Write(spec));
  btfiotest::KeepSeed("ubo2014", path);
  btfiotest::KeepSeed("ubo2014_model", path);
  Run run = Read(path, 0);
  if (!run.Ok || run.Failed)
  {
    std::cerr << what << ": reading failed: " << run.Message << "\n";
    return false;
  }
  bool ok = CheckSample(what, spec, run.Reader->GetOutput(0));
  // Port 0's update also produced port 1.
  ok &= CheckFactors(what + " (port 1 with port 0)", spec, run.Reader->GetOutput(1));
  Run factors = Read(path, 1);
  if (!factors.Ok || factors.Failed)
  {
    std::cerr << what << ": reading the factors failed: " << factors.Message << "\n";
    return false;
  }
  ok &= CheckFactors(what + " (port 1)", spec, factors.Reader->GetFactorsOutput());
  if (run.Reader->GetWidth() != static_cast<int>(spec.Width) ||
    run.Reader->GetHeight() != static_cast<int>(spec.Height) ||
    run.Reader->GetNumberOfViews() != static_cast<int>(spec.Views) ||
    run.Reader->GetNumberOfLights() != static_cast<int>(spec.Lights) ||
    run.Reader->GetNumberOfChannels() != static_cast<int>(spec.Channels()) ||
    std::string(run.Reader->GetSignature()) != spec.Magic + (spec.Rotations ? "R" : ""))
  {
    std::cerr << what << ": the header information getters are wrong\n";
    ok = false;
  }
  std::remove(path.c_str());
  return ok;
}

//------------------------------------------------------------------------------
// Every prefix of a valid file fails with a "truncated" error, and
// CanReadFile of both readers refuses it.
bool CheckTruncations(const std::string& what, const std::string& data, int port)
{
  const std::string path = PathOf("prefix");
  for (size_t n = 0; n < data.size(); ++n)
  {
    Save("prefix", data.substr(0, n));
    const Run run = Read(path, port);
    vtkNew<vtkBTFUBO2014Reader> probe;
    vtkNew<vtkBTFUBO2014ModelReader> modelProbe;
    if (run.Ok || !run.Failed || run.Message.find("UBO2014 file '") == std::string::npos ||
      run.Message.find("truncated") == std::string::npos || probe->CanReadFile(path.c_str()) ||
      modelProbe->CanReadFile(path.c_str()))
    {
      std::cerr << what << ": the prefix of " << n << " of " << data.size()
                << " bytes gave ok=" << run.Ok << ", errors '" << run.Message << "'\n";
      std::remove(path.c_str());
      return false;
    }
  }
  std::remove(path.c_str());
  return true;
}

//------------------------------------------------------------------------------
// CanReadFile of both UBO2014 readers looks at the content: a valid file is
// accepted under any name; garbage, trailing bytes, a missing file, a
// directory, a FIFO (without waiting) and the vtkbtf sample and model files
// made from the same data are not. The other readers refuse the .btf file.
bool CheckCanReadFile()
{
  bool ok = true;
  const Spec spec = MakeSpec("!DFMF08FC", true, 4, { 4, 4, 4 }, { 2, 1, 3 });
  const std::string data = Write(spec);
  const std::string valid = Save("canread", data);
  const std::string renamed = Folder + "/ubo2014_canread.dat";
  btfiotest::Save(renamed, data);
  const std::string garbage = Save("garbage", std::string(300, 'x'));
  const std::string trailing = Save("trailing", data + "x");
  const std::string fifo = PathOf("canread_fifo");
  std::remove(fifo.c_str());
  if (mkfifo(fifo.c_str(), 0600) != 0)
  {
    std::cerr << "cannot make a FIFO\n";
    return false;
  }

  // The same data as a vtkbtf sample file and model file.
  const std::string sampleFile = Folder + "/ubo2014_canread_sample.exr";
  const std::string modelFile = Folder + "/ubo2014_canread_model.exr";
  vtkNew<vtkBTFUBO2014Reader> sampleSource;
  sampleSource->SetFileName(valid.c_str());
  vtkNew<vtkBTFSampleWriter> sampleWriter;
  sampleWriter->SetInputConnection(sampleSource->GetOutputPort(0));
  sampleWriter->SetFileName(sampleFile.c_str());
  vtkNew<vtkBTFUBO2014ModelReader> modelSource;
  modelSource->SetFileName(valid.c_str());
  vtkNew<vtkBTFModelWriter> modelWriter;
  modelWriter->SetInputConnection(modelSource->GetOutputPort());
  modelWriter->SetFileName(modelFile.c_str());
  if (!sampleWriter->Write() || !modelWriter->Write())
  {
    std::cerr << "cannot write the sample and model files of the UBO2014 file\n";
    return false;
  }

  auto expect = [&](const std::string& file, int expected, const char* what)
  {
    vtkNew<vtkBTFUBO2014Reader> reader;
    vtkNew<vtkBTFUBO2014ModelReader> modelReader;
    const int got = reader->CanReadFile(file.c_str());
    const int gotModel = modelReader->CanReadFile(file.c_str());
    if (got != expected || gotModel != expected)
    {
      std::cerr << "CanReadFile on " << what << ": " << got << " (model reader " << gotModel
                << "), expected " << expected << "\n";
      ok = false;
    }
  };
  expect(valid, 1, "a valid file");
  expect(renamed, 1, "a valid file named .dat");
  expect(garbage, 0, "garbage");
  expect(trailing, 0, "a valid file with a trailing byte");
  expect(PathOf("no_such_file"), 0, "a missing file");
  expect(Folder, 0, "a directory");
  expect(fifo, 0, "a FIFO");
  expect("", 0, "an empty name");
  expect(sampleFile, 0, "a vtkbtf sample file");
  expect(modelFile, 0, "a vtkbtf model file");
  vtkNew<vtkBTFUBO2014Reader> reader;
  vtkNew<vtkBTFUBO2014ModelReader> modelReader;
  if (reader->CanReadFile(nullptr) || modelReader->CanReadFile(nullptr) ||
    std::string(reader->GetFileExtensions()) != ".btf" ||
    std::string(modelReader->GetFileExtensions()) != ".btf" ||
    std::string(reader->GetDescriptiveName()).find("UBO2014") == std::string::npos ||
    std::string(modelReader->GetDescriptiveName()).find("UBO2014") == std::string::npos)
  {
    std::cerr << "CanReadFile(nullptr), GetFileExtensions or GetDescriptiveName is wrong\n";
    ok = false;
  }

  // The other readers: the .btf file is not theirs, their own files are.
  vtkNew<vtkBTFSampleReader> sampleReader;
  vtkNew<vtkBTFModelReader> modelFileReader;
  vtkNew<vtkBTFImageFolderReader> folderReader;
  const std::string folder = Folder + "/ubo2014_canread_folder";
  std::filesystem::create_directories(folder);
  btfiotest::Save(folder + "/tl0_pl0_tv0_pv0.png", data);
  if (sampleReader->CanReadFile(valid.c_str()) || modelFileReader->CanReadFile(valid.c_str()) ||
    folderReader->CanReadFile(valid.c_str()) || folderReader->CanReadFile(folder.c_str()) ||
    !sampleReader->CanReadFile(sampleFile.c_str()) ||
    !modelFileReader->CanReadFile(modelFile.c_str()) ||
    sampleReader->CanReadFile(modelFile.c_str()) ||
    modelFileReader->CanReadFile(sampleFile.c_str()) || sampleReader->CanReadFile(Folder.c_str()) ||
    modelFileReader->CanReadFile(Folder.c_str()) || sampleReader->CanReadFile(fifo.c_str()) ||
    modelFileReader->CanReadFile(fifo.c_str()) ||
    sampleReader->CanReadFile(PathOf("no_such_file").c_str()) ||
    modelFileReader->CanReadFile(PathOf("no_such_file").c_str()) ||
    sampleReader->CanReadFile(garbage.c_str()) || modelFileReader->CanReadFile(garbage.c_str()))
  {
    std::cerr << "the sample, model or image folder reader is wrong on the .btf, sample, model, "
                 "garbage or missing file, a directory or a FIFO\n";
    ok = false;
  }
  std::filesystem::remove_all(folder);
  for (const std::string& file : { valid, renamed, garbage, trailing, fifo, sampleFile, modelFile })
  {
    std::remove(file.c_str());
  }
  return ok;
}

//------------------------------------------------------------------------------
bool CheckLazyPorts()
{
  bool ok = true;
  Spec spec = MakeSpec("!DFMF08FC", true, 4, { 4, 4, 4 }, { 2, 2, 2 });
  Layout layout;
  const std::string data = Write(spec, &layout);
  const std::string path = Save("lazy", data);

  // Information only: the whole extents, from the header.
  Run info = Read(path, -1);
  int extent[6];
  info.Reader->GetOutputInformation(0)->Get(
    vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent);
  const int expected0[6] = { 0, 2, 0, 1, 0, 5 };
  int extent1[6];
  info.Reader->GetOutputInformation(1)->Get(
    vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent1);
  const int expected1[6] = { 0, 2, 0, 1, 0, 0 };
  if (!info.Ok || !std::equal(extent, extent + 6, expected0) ||
    !std::equal(extent1, extent1 + 6, expected1))
  {
    std::cerr << "lazy: wrong WHOLE_EXTENT from the header\n";
    ok = false;
  }

  // The header alone suffices for the information: a file cut inside the
  // first block still gives its extent, and fails on update.
  const std::string cut = Save("cut", data.substr(0, layout.U[0] + 3));
  Run cutInfo = Read(cut, -1);
  cutInfo.Reader->GetOutputInformation(0)->Get(
    vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent);
  if (!cutInfo.Ok || cutInfo.Failed || !std::equal(extent, extent + 6, expected0))
  {
    std::cerr << "lazy: RequestInformation read more than the header\n";
    ok = false;
  }
  Run cutData = Read(cut, 0, cutInfo.Reader);
  if (cutData.Ok || cutData.Message.find("truncated") == std::string::npos)
  {
    std::cerr << "lazy: the cut file did not fail on update\n";
    ok = false;
  }
  std::remove(cut.c_str());

  // Port 1 alone does not decode.
  Run factors = Read(path, 1);
  if (!factors.Ok || factors.Reader->GetOutput(0)->GetNumberOfPoints() != 0 ||
    vtkBTFSample::GetBTFArray(factors.Reader->GetOutput(0)))
  {
    std::cerr << "lazy: updating port 1 decoded the sample\n";
    ok = false;
  }
  ok &= CheckFactors("lazy port 1", spec, factors.Reader->GetOutput(1));
  // ... and port 0 then decodes.
  Run decoded = Read(path, 0, factors.Reader);
  if (!decoded.Ok || !CheckSample("lazy port 0 after port 1", spec, decoded.Reader->GetOutput(0)))
  {
    std::cerr << "lazy: port 0 after port 1 failed\n";
    ok = false;
  }
  // A colour model that cannot be decoded still gives its factors.
  spec.ColorModel = 5;
  const std::string model = Save("model5", Write(spec));
  ok &= ExpectFailure("colour model 5 on port 0", Write(spec), "colour model 5");
  Run model1 = Read(model, 1);
  if (!model1.Ok || model1.Failed ||
    !CheckFactors("colour model 5 port 1", spec, model1.Reader->GetOutput(1)))
  {
    std::cerr << "lazy: port 1 of a colour model 5 file failed: " << model1.Message << "\n";
    ok = false;
  }
  std::remove(model.c_str());
  std::remove(path.c_str());
  return ok;
}

bool CheckCorruptions()
{
  bool ok = true;
  // DFMF float with rotations, version 4.
  Spec spec = MakeSpec("!DFMF08FC", true, 4, { 4, 4, 4 }, { 2, 1, 3 });
  Layout at;
  const std::string valid = Write(spec, &at);
  std::string d;

  d = valid;
  d[0] = '?';
  ok &= ExpectFailure("wrong magic", d, "wrong magic");
  d = valid;
  d.replace(1, 8, "XYZW08FC");
  ok &= ExpectFailure("unknown signature", d, "unknown signature");
  d = valid;
  d.replace(1, 8, "PVF06FCR");
  ok &= ExpectFailure("PVF signature", d, "PVF");

  ok &= ExpectFailure("Size + 1", Write(spec, nullptr, 1), "Size mismatch");
  ok &= ExpectFailure("Size - 1", Write(spec, nullptr, -1), "Size mismatch");
  d = valid;
  PutU32(d, at.Size, 0xfffffff0u);
  ok &= ExpectFailure("Size past the end", d, "Size field says 4294967280");
  d = valid;
  PutU32(d, at.Version, 5);
  ok &= ExpectFailure("header version 5", d, "header version 5");

  d = valid;
  PutU32(d, at.XMLLength, 0x7fffffffu);
  ok &= ExpectFailure("huge XML length", d, "the XML string");
  d = valid;
  PutU32(d, at.ChannelCount, 0xffffffffu);
  ok &= ExpectFailure("huge channel count", d, "the channel names");
  d = valid;
  PutU32(d, at.ChannelCount, 0);
  ok &= ExpectFailure("no channels", d, "0 colour channels");
  d = valid;
  PutU32(d, at.ViewCount, 0xffffffffu);
  ok &= ExpectFailure("huge view count", d, "the view list");
  d = valid;
  PutU32(d, at.ViewCount, 0);
  ok &= ExpectFailure("no views", d, "no views");
  d = valid;
  PutU32(d, at.LightCount0, 0x7fffffffu);
  ok &= ExpectFailure("huge light count", d, "the light lists");
  d = valid;
  PutU32(d, at.LightCount1, spec.Lights + 1);
  ok &= ExpectFailure("light counts differ", d, "view 1 has 4 lights");
  d = valid;
  PutF32(d, at.View0Theta, std::numeric_limits<float>::quiet_NaN());
  ok &= ExpectFailure("NaN view angle", d, "view 0 has non-finite angles");
  d = valid;
  PutF32(d, at.Light0Theta, 2.0f);
  ok &= ExpectFailure("light below the horizon", d, "light 0 of view 0 has polar angle 2");
  d = valid;
  PutU32(d, at.Width, 65536);
  PutU32(d, at.Height, 65536);
  ok &= ExpectFailure("width x height overflow", d, "overflows");
  d = valid;
  PutU32(d, at.Width, 0);
  ok &= ExpectFailure("zero width", d, "empty");
  d = valid;
  PutU32(d, at.Width, 0x80000000u);
  ok &= ExpectFailure("width beyond int", d, "exceeds what a VTK extent holds");
  d = valid;
  PutF32(d, at.Rotation0 + 4 * 4, std::numeric_limits<float>::infinity());
  ok &= ExpectFailure("infinite rotation", d, "rotation 0 has a non-finite entry");

  d = valid;
  d[at.BlockScalar[1]] = 3;
  ok &= ExpectFailure("scalar size 3", d, "channel 1 ('G'): scalar size 3");
  d = valid;
  PutU32(d, at.BlockComponents[0], 1000000);
  ok &=
    ExpectFailure("component count beyond the file", d, "truncated or corrupt: channel 0 ('R')");
  d = valid;
  PutU32(d, at.BlockComponents[2], 0xffffffffu);
  ok &= ExpectFailure("huge component count", d, "channel 2 ('B'): the component count 4294967295");
  d = valid;
  PutU32(d, at.BlockComponents[0], 0);
  ok &= ExpectFailure("no components", d, "the component count is 0");
  d = valid;
  PutU32(d, at.BlockRows[0], spec.Images() + 1);
  ok &= ExpectFailure("row count", d, "7 rows, expected 6 (2 views x 3 lights)");
  d = valid;
  PutU32(d, at.BlockColumns[1], spec.Texels() - 1);
  ok &= ExpectFailure("column count", d, "5 columns, expected 6 (3 x 2 texels)");

  d = valid;
  PutF32(d, at.U[1] + 4 * 3, std::numeric_limits<float>::quiet_NaN());
  ok &= ExpectFailure("NaN in U", d, "channel 1 ('G'): U[row 3, component 0] is NaN");
  d = valid;
  PutF32(d, at.SV[2] + 4 * (3 * 4 + 1), -std::numeric_limits<float>::infinity());
  ok &= ExpectFailure("Inf in S*V^T", d,
    "channel 2 ('B'): S*V^T[texel 4 (x 1, stored row 1), component 1] is infinite");
  d = valid;
  PutF32(d, at.S[0] + 4, std::numeric_limits<float>::quiet_NaN());
  ok &= ExpectFailure("NaN singular value", d, "channel 0 ('R'): singular value 1 is NaN");

  ok &= ExpectFailure("one trailing byte", valid + "x", "1 trailing bytes");
  ok &= ExpectFailure("trailing garbage", valid + std::string(100, '\0'), "100 trailing bytes");
  {
    const Run missing = Read(PathOf("does_not_exist"), 0);
    if (missing.Ok || missing.Message.find("does not exist") == std::string::npos)
    {
      std::cerr << "missing file: got '" << missing.Message << "'\n";
      ok = false;
    }
    const Run unset = Read("", 0);
    if (unset.Ok || unset.Message.find("no FileName") == std::string::npos)
    {
      std::cerr << "no file name: got '" << unset.Message << "'\n";
      ok = false;
    }
  }

  {
    // Opening a FIFO would wait for a writer forever.
    const std::string fifo = PathOf("fifo");
    std::remove(fifo.c_str());
    const bool made = mkfifo(fifo.c_str(), 0600) == 0;
    const Run run = made ? Read(fifo, 0) : Run();
    if (!made || run.Ok || run.Message.find("is not a regular file") == std::string::npos)
    {
      std::cerr << "a FIFO: got '" << run.Message << "'\n";
      ok = false;
    }
    std::remove(fifo.c_str());
  }

  // Half NaN/Inf, double NaN.
  Spec half = MakeSpec("!DFMF08FC", false, 3, { 2, 2, 2 }, { 2, 2, 2 });
  Layout halfAt;
  d = Write(half, &halfAt);
  d[halfAt.SV[0]] = 0x00;
  d[halfAt.SV[0] + 1] = 0x7c; // +Inf
  ok &= ExpectFailure("half Inf", d, "channel 0 ('R'): S*V^T[texel 0");
  Spec dbl = MakeSpec("!DFMF08FC", true, 2, { 8, 8, 8 }, { 1, 1, 1 });
  Layout dblAt;
  d = Write(dbl, &dblAt);
  d.replace(dblAt.U[2], 8, std::string("\x01\x00\x00\x00\x00\x00\xf8\x7f", 8)); // NaN
  ok &= ExpectFailure("double NaN", d, "channel 2 ('B'): U[row 0, component 0] is NaN");

  // Two channels (version 4): port 1 reads, port 0 needs RGB.
  Spec two = MakeSpec("!DFMF08FC", true, 4, { 4, 4 }, { 1, 2 });
  two.ChannelNames = { "470", "550" };
  const std::string twoPath = Save("two", Write(two));
  ok &= ExpectFailure("two channels on port 0", Write(two), "needs 3 colour channels");
  const Run twoFactors = Read(twoPath, 1);
  if (!twoFactors.Ok || !CheckFactors("two channels port 1", two, twoFactors.Reader->GetOutput(1)))
  {
    std::cerr << "two channels: port 1 failed: " << twoFactors.Message << "\n";
    ok = false;
  }
  std::remove(twoPath.c_str());

  // Decoding that overflows float (log-YUV of a large Y).
  Spec hot = MakeSpec("!DFMF08FC", true, 4, { 4, 4, 4 }, { 1, 1, 1 });
  hot.ColorModel = 11;
  std::fill(hot.Blocks[0].U.begin(), hot.Blocks[0].U.end(), 16.0);
  std::fill(hot.Blocks[0].SV.begin(), hot.Blocks[0].SV.end(), 16.0);
  ok &= ExpectFailure("float overflow", Write(hot), "non-finite value");

  // A factor that a double holds and a float does not: the decoded value
  // overflows, and so does the model's copy of the factor.
  Spec wide = MakeSpec("!DFMF08FC", true, 4, { 8, 8, 8 }, { 1, 1, 1 });
  wide.Blocks[1].SV[4] = 9.9e86;
  ok &= ExpectFailure("a factor beyond float", Write(wide), "non-finite value");
  {
    vtkNew<vtkBTFUBO2014ModelReader> reader;
    vtkNew<vtkTest::ErrorObserver> errors, executiveErrors;
    reader->AddObserver(vtkCommand::ErrorEvent, errors);
    reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, executiveErrors);
    reader->SetFileName(Save("wide", Write(wide)).c_str());
    reader->Update();
    // Stored texel 4 is x 1 of file row 1, the bottom one: VTK texel (1, 0).
    if (!errors->GetError() ||
      errors->GetErrorMessage().find(
        "S*V^T at texel 1, component 0 of channel 1 is 9.9e+86, beyond the range "
        "of the model's floats") == std::string::npos ||
      reader->GetOutput()->GetNumberOfChannels() != 0)
    {
      std::cerr << "a factor beyond float in the model reader: '" << errors->GetErrorMessage()
                << "'\n";
      ok = false;
    }
    std::remove(PathOf("wide").c_str());
  }

  // FMF header fields.
  Spec fmf = MakeSpec("!FMF12FCE", true, 4, { 4 }, { 2 });
  fmf.HeightMapSize[0] = 2;
  fmf.HeightMapSize[1] = 3;
  fmf.HeightMap = { 0.5, 0.25, 0.0, 1.0, -0.5, 2.0 };
  Layout fmfAt;
  const std::string fmfValid = Write(fmf, &fmfAt);
  d = fmfValid;
  d[fmfAt.FMFHeaderVersion] = 3;
  ok &= ExpectFailure("FMF header version 3", d, "FMF header version 3");
  d = fmfValid;
  d[fmfAt.HeightMap + 2] = 0x01;
  d[fmfAt.HeightMap + 3] = 0x7e; // half NaN
  ok &= ExpectFailure("NaN height map", d, "the height map value 1 is not finite");
  d = fmfValid;
  PutU32(d, fmfAt.HeightMap - 8, 0xffffffffu);
  PutU32(d, fmfAt.HeightMap - 4, 0xffffffffu);
  ok &= ExpectFailure("huge height map", d, "the height map");
  d = fmfValid;
  PutU32(d, fmfAt.BlockRows[0], fmf.Images());
  ok &= ExpectFailure("FMF rows", d, "x 3 channels");
  return ok;
}

// A factorized file decodes to far more than its size (here 43 KB to 48 MB):
// MaximumSampleSize caps it, with an error that gives the size; the
// factors are not capped. A failed allocation is an error, not an abort.
bool CheckSampleSizeCap()
{
  bool ok = true;
  Spec spec = MakeSpec("!DFMF08FC", false, 4, { 2, 2, 2 }, { 1, 1, 1 });
  spec.Views = 10;
  spec.Lights = 20;
  spec.Width = 200;
  spec.Height = 100;
  spec.ViewAngles.clear();
  spec.LightAngles.clear();
  for (uint32_t v = 0; v < spec.Views; ++v)
  {
    spec.ViewAngles.insert(spec.ViewAngles.end(), { 0.1f * static_cast<float>(v), 0.5f });
    for (uint32_t l = 0; l < spec.Lights; ++l)
    {
      spec.LightAngles.insert(spec.LightAngles.end(), { 0.05f * static_cast<float>(l), 1.0f });
    }
  }
  spec.Blocks.clear();
  for (int c = 0; c < 3; ++c)
  {
    spec.Blocks.push_back(MakeFactors(c, 2, 1, spec.Images(), spec.Texels()));
  }
  const std::string path = Save("large", Write(spec));
  const uint64_t bytes = 12ull * spec.Images() * spec.Texels();
  auto reader = vtkSmartPointer<vtkBTFUBO2014Reader>::New();
  reader->SetMaximumSampleSize(static_cast<vtkTypeInt64>(bytes) - 1);
  Run capped = Read(path, 0, reader);
  if (capped.Ok ||
    capped.Message.find("the decoded sample of 200 x 100 texels x 200 images needs 48000000 bytes, "
                        "more than the MaximumSampleSize of 47999999 bytes") == std::string::npos ||
    reader->GetOutput(0)->GetNumberOfPoints() != 0)
  {
    std::cerr << "cap: got '" << capped.Message << "'\n";
    ok = false;
  }
  Run factors = Read(path, 1, reader);
  if (!factors.Ok || !CheckFactors("capped port 1", spec, reader->GetOutput(1)))
  {
    std::cerr << "cap: the factors did not read: " << factors.Message << "\n";
    ok = false;
  }
  reader->SetMaximumSampleSize(static_cast<vtkTypeInt64>(bytes));
  Run exact = Read(path, 0, reader);
  if (!exact.Ok || !CheckSample("at the cap", spec, reader->GetOutput(0)))
  {
    std::cerr << "cap: a sample of exactly the cap did not read: " << exact.Message << "\n";
    ok = false;
  }
  reader->SetMaximumSampleSize(-1);
  Run negative = Read(path, 0, reader);
  if (negative.Ok ||
    negative.Message.find("MaximumSampleSize is -1, which is negative") == std::string::npos)
  {
    std::cerr << "cap: a negative cap gave '" << negative.Message << "'\n";
    ok = false;
  }

#ifndef VTKBTF_ADDRESS_SANITIZER
  // In a child whose address space leaves no room for the sample (a
  // sanitizer's shadow memory cannot live under such a limit).
  const pid_t child = fork();
  if (child == 0)
  {
    long long used = 0;
    std::ifstream statm("/proc/self/statm");
    statm >> used;
    used *= sysconf(_SC_PAGESIZE);
    const rlim_t room = static_cast<rlim_t>(used) + 16 * 1024 * 1024;
    const struct rlimit limit = { room, room };
    auto starvedReader = vtkSmartPointer<vtkBTFUBO2014Reader>::New();
    // The arrays that fail to allocate say so too: not to the test's output.
    vtkNew<vtkStringOutputWindow> quiet;
    vtkOutputWindow::SetInstance(quiet);
    vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
    Run starved;
    if (used > 0 && setrlimit(RLIMIT_AS, &limit) == 0)
    {
      starved = Read(path, 0, starvedReader);
    }
    const bool said = !starved.Ok && starved.Message.find("out of memory") != std::string::npos;
    if (!said)
    {
      std::cerr << "under an address space limit: ok=" << starved.Ok << ", '" << starved.Message
                << "'\n";
    }
    _exit(said ? 0 : 1);
  }
  int status = -1;
  if (child < 0 || waitpid(child, &status, 0) != child || !WIFEXITED(status) ||
    WEXITSTATUS(status) != 0)
  {
    std::cerr << "an allocation that fails did not give an error (status " << status << ")\n";
    ok = false;
  }
#endif
  std::remove(path.c_str());
  return ok;
}
}

int TestBTFUBO2014Reader(int argc, char* argv[])
{
  const auto work = btfiotest::WorkFolder("TestBTFUBO2014Reader", argc, argv);
  if (work.empty())
  {
    return EXIT_FAILURE;
  }
  Folder = work.string();
  bool ok = true;

  // Every signature variant, each scalar size, mixed sizes, both colour
  // models, every header version, the cosine flag set and not set.
  {
    Spec spec = MakeSpec("!DFMF08FC", true, 4, { 4, 4, 4 }, { 2, 1, 3 });
    ok &= CheckValid("dfmf_r_float_v4", spec);
  }
  {
    Spec spec = MakeSpec("!DFMF08FC", false, 3, { 2, 2, 2 }, { 2, 2, 2 });
    spec.ColorModel = 11;
    // Keep exp(Y) moderate.
    for (double& v : spec.Blocks[0].SV)
    {
      v /= 4.0;
    }
    ok &= CheckValid("dfmf_half_logyuv_v3", spec);
  }
  {
    Spec spec = MakeSpec("!DFMF08FC", true, 2, { 8, 2, 4 }, { 3, 1, 2 });
    spec.Cosine = 0;
    spec.RotationValues.clear();
    ok &= CheckValid("dfmf_r_mixed_cosine0_v2", spec);
  }
  {
    Spec spec = MakeSpec("!DFMF08FC", false, 1, { 8, 8, 8 }, { 1, 2, 1 });
    spec.ColorModel = 11;
    for (double& v : spec.Blocks[0].SV)
    {
      v /= 4.0;
    }
    ok &= CheckValid("dfmf_double_logyuv_v1", spec);
  }
  {
    Spec spec = MakeSpec("!FMF12FCE", true, 4, { 4 }, { 2 });
    spec.DynamicRange = 1;
    spec.HeightMapSize[0] = 2;
    spec.HeightMapSize[1] = 3;
    spec.HeightMap = { 0.5, 0.25, 0.0, 1.0, -0.5, 2.0 };
    ok &= CheckValid("fmf1_r_float_drr_heightmap", spec);
    const Run run = Read(Save("heightmap", Write(spec)), 1);
    vtkDataArray* map = run.Reader->GetOutput(1)->GetFieldData()->GetArray("HeightMap");
    vtkDataArray* drr = run.Reader->GetOutput(1)->GetFieldData()->GetArray("DynamicRangeReduction");
    if (!run.Ok || !map || map->GetNumberOfTuples() != 6 || map->GetComponent(4, 0) != -0.5 ||
      !drr || drr->GetComponent(0, 0) != 1)
    {
      std::cerr << "fmf1: the height map or the dynamic range flag is not in port 1\n";
      ok = false;
    }
    std::remove(PathOf("heightmap").c_str());
  }
  {
    Spec spec = MakeSpec("!FMF12FCE", false, 4, { 2 }, { 3 });
    spec.FMFHeaderVersion = 0;
    ok &= CheckValid("fmf1_half_hv0", spec);
  }
  {
    Spec spec = MakeSpec("!FMF12FCE", false, 3, { 8 }, { 1 });
    spec.FMFHeaderVersion = 1;
    spec.DynamicRange = 0;
    ok &= CheckValid("fmf1_double_hv1", spec);
  }
  {
    Spec spec = MakeSpec("!FMF06FC", true, 1, { 8 }, { 2 });
    ok &= CheckValid("fmf0_r_double_v1", spec);
  }
  {
    Spec spec = MakeSpec("!FMF06FC", false, 4, { 4 }, { 2 });
    ok &= CheckValid("fmf0_float_v4", spec);
  }

  ok &= CheckLazyPorts();
  ok &= CheckCanReadFile();
  ok &= CheckCorruptions();
  ok &= CheckSampleSizeCap();

  // Every truncation point, both ports, for each format.
  {
    Spec dfmf = MakeSpec("!DFMF08FC", true, 4, { 4, 2, 8 }, { 2, 1, 2 });
    const std::string data = Write(dfmf);
    ok &= CheckTruncations("dfmf port 0", data, 0);
    ok &= CheckTruncations("dfmf port 1", data, 1);
    Spec plain = MakeSpec("!DFMF08FC", false, 1, { 2, 2, 2 }, { 1, 1, 1 });
    ok &= CheckTruncations("dfmf without R, v1", Write(plain), 0);
    Spec fmf1 = MakeSpec("!FMF12FCE", true, 4, { 2 }, { 2 });
    fmf1.HeightMapSize[0] = 1;
    fmf1.HeightMapSize[1] = 2;
    fmf1.HeightMap = { 0.5, 0.25 };
    ok &= CheckTruncations("fmf1 port 0", Write(fmf1), 0);
    ok &= CheckTruncations("fmf1 port 1", Write(fmf1), 1);
    Spec fmf0 = MakeSpec("!FMF06FC", false, 2, { 8 }, { 1 });
    ok &= CheckTruncations("fmf0", Write(fmf0), 0);
  }
  std::remove(PathOf("corrupt").c_str());

  std::filesystem::remove_all(work);
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
