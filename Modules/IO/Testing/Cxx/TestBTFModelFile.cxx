// vtkBTFModelWriter and vtkBTFModelReader: bit-exact round trips in the
// three quantizations (1 and 3 channels, grid and irregular directions, a
// factorized model), the file's layout checked through OpenEXR itself, the
// size on disk against the sample's, and every kind of bad input (files
// rewritten with OpenEXR or patched byte by byte, every truncation of small
// files, writer failures) rejected with a message, an empty output and no
// file left behind.
#include "BTFIOTestUtilities.h"
#include "vtkBTFAngularGrid.h"
#include "vtkBTFFactorize.h"
#include "vtkBTFModel.h"
#include "vtkBTFModelReader.h"
#include "vtkBTFModelWriter.h"
#include "vtkBTFQuantize.h"
#include "vtkBTFSample.h"
#include "vtkBTFSampleWriter.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationIntegerRequestKey.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkSmartPointer.h"

#include <ImfChannelList.h>
#include <ImfCompressionAttribute.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputPart.h>
#include <ImfIntAttribute.h>
#include <ImfMultiPartInputFile.h>
#include <ImfMultiPartOutputFile.h>
#include <ImfOpaqueAttribute.h>
#include <ImfOutputPart.h>
#include <ImfStringAttribute.h>
#include <half.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <iterator>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#ifdef _WIN32
#include <process.h>
#define getpid _getpid
#else
#include <unistd.h>
#endif

namespace
{
namespace fs = std::filesystem;

fs::path WorkDir;

std::string PathOf(const std::string& name)
{
  return (WorkDir / name).string();
}

uint32_t Next(uint32_t& state)
{
  state = state * 1664525u + 1013904223u;
  return state >> 8;
}

// Uniform in [-1, 1).
float Uniform(uint32_t& state)
{
  return static_cast<float>(Next(state)) / static_cast<float>(1 << 23) - 1.0f;
}

// A model of w x h texels on an n^4 grid (or, with irregular, the same
// directions without the grid and one view moved off it), with every field
// set to something other than its default. With awkward, the float32 values
// start with signed zeros, a subnormal and huge values.
vtkSmartPointer<vtkBTFModel> MakeModel(
  int w, int h, int n, int terms, int channels, bool irregular, bool awkward, uint32_t seed)
{
  vtkNew<vtkBTFAngularGrid> grid;
  grid->SetUniformResolution(n);
  const vtkIdType m = grid->GetNumberOfImages();
  auto model = vtkSmartPointer<vtkBTFModel>::New();
  if (!model->Allocate(w, h, m, terms, channels))
  {
    return nullptr;
  }
  uint32_t state = seed;
  for (int c = 0; c < channels; ++c)
  {
    float* g = model->GetGeometryMaps(c)->GetPointer(0);
    for (vtkIdType i = 0; i < static_cast<vtkIdType>(w) * h * terms; ++i)
    {
      g[i] = 3.0f * Uniform(state);
    }
    float* p = model->GetPAFs(c)->GetPointer(0);
    for (vtkIdType i = 0; i < m * terms; ++i)
    {
      p[i] = 0.5f * Uniform(state);
    }
    vtkDoubleArray* spectrum = model->GetSpectrum(c);
    for (int i = 0; i < terms + 3; ++i)
    {
      spectrum->InsertNextValue(100.0 / (i + 1) + c + 1.0 / 3.0);
    }
  }
  if (awkward)
  {
    const float special[] = { 0.0f, -0.0f, 1e-40f, -1e-45f, 3.0e38f, -65519.0f, 0.1f };
    float* g = model->GetGeometryMaps(channels - 1)->GetPointer(0);
    for (size_t i = 0; i < sizeof(special) / sizeof(float); ++i)
    {
      g[i] = special[i];
    }
    model->GetPAFs(0)->SetValue(m * terms - 1, -0.0f);
  }
  const double transform[9] = { 0.6, 0.3, 0.1, -0.2, 0.7, 1.0 / 3.0, 0.05, -0.4, 0.9 };
  model->SetColorTransform(transform);
  model->SetColorModel(vtkBTFModel::LinearTransform);
  model->SetLightCosineFactor(true);
  model->SetTiling(2.5, 1.0 / 7.0);
  grid->StoreIn(model);
  if (irregular)
  {
    model->GetFieldData()->RemoveArray(vtkBTFSample::ANGULAR_GRID());
    model->GetFieldData()->GetArray(vtkBTFSample::VIEW_DIRECTIONS())->SetTuple3(1, 0.6, 0.0, 0.8);
  }
  vtkNew<vtkDoubleArray> energy;
  energy->SetName("TotalEnergy");
  for (int c = 0; c < channels; ++c)
  {
    energy->InsertNextValue(1234.5 + c / 3.0);
  }
  model->GetFieldData()->AddArray(energy);
  return model;
}

vtkSmartPointer<vtkBTFModel> Quantize(vtkBTFModel* model, int quantization)
{
  vtkNew<vtkBTFQuantize> quantize;
  quantize->SetInputData(model);
  quantize->SetQuantization(quantization);
  quantize->Update();
  auto out = vtkSmartPointer<vtkBTFModel>::New();
  out->DeepCopy(quantize->GetOutput());
  return out;
}

using Result = btfiotest::Result<vtkBTFModel>;

Result Read(const std::string& file)
{
  return btfiotest::Read<vtkBTFModelReader, vtkBTFModel>(file);
}

bool ExpectFailure(const std::string& file, const std::string& fragment, const char* what)
{
  const Result result = Read(file);
  const bool namesFile = result.Message.find("'" + file + "'") != std::string::npos;
  if (!result.Failed || !namesFile || result.Message.find(fragment) == std::string::npos ||
    result.Output->GetNumberOfChannels() != 0)
  {
    std::cerr << what << ": expected an error naming the file with '" << fragment << "', got '"
              << result.Message << "' and " << result.Output->GetNumberOfChannels()
              << " channels\n";
    return false;
  }
  vtkNew<vtkBTFModelReader> reader;
  if (reader->CanReadFile(file.c_str()) && fragment.find("truncated") == std::string::npos &&
    fragment.find("value") == std::string::npos &&
    fragment.find("has the byte") == std::string::npos)
  {
    // Only pixel problems are invisible in the header.
    std::cerr << what << ": CanReadFile accepts the file\n";
    return false;
  }
  return true;
}

int Write(vtkBTFModel* model, const std::string& file, std::string* message,
  vtkTypeInt64* size = nullptr, unsigned long* code = nullptr)
{
  vtkNew<vtkBTFModelWriter> writer;
  vtkNew<vtkTest::ErrorObserver> errors;
  writer->AddObserver(vtkCommand::ErrorEvent, errors);
  writer->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
  writer->SetInputData(model);
  writer->SetFileName(file.c_str());
  const int ok = writer->Write();
  if (message)
  {
    *message = errors->GetErrorMessage();
  }
  if (size)
  {
    *size = writer->GetFileSize();
  }
  if (code)
  {
    *code = writer->GetErrorCode();
  }
  if (ok)
  {
    btfiotest::KeepSeed("model", file);
  }
  return ok;
}

using btfiotest::Bytes;
using btfiotest::PutInt;
using btfiotest::Save;
using btfiotest::ValueOffset;

template <typename T>
bool SameBits(const T* a, const T* b, size_t count)
{
  return count == 0 || std::memcmp(a, b, sizeof(T) * count) == 0;
}

bool SameArray(vtkDataArray* a, vtkDataArray* b)
{
  if (!a || !b || a->GetNumberOfTuples() != b->GetNumberOfTuples() ||
    a->GetNumberOfComponents() != b->GetNumberOfComponents())
  {
    return false;
  }
  for (vtkIdType t = 0; t < a->GetNumberOfTuples(); ++t)
  {
    for (int i = 0; i < a->GetNumberOfComponents(); ++i)
    {
      const double u = a->GetComponent(t, i), v = b->GetComponent(t, i);
      if (!SameBits(&u, &v, 1))
      {
        return false;
      }
    }
  }
  return true;
}

// Empty when b is a's exact copy, else what differs.
std::string Difference(vtkBTFModel* a, vtkBTFModel* b)
{
  if (a->GetWidth() != b->GetWidth() || a->GetHeight() != b->GetHeight() ||
    a->GetNumberOfImages() != b->GetNumberOfImages() ||
    a->GetNumberOfTerms() != b->GetNumberOfTerms() ||
    a->GetNumberOfChannels() != b->GetNumberOfChannels())
  {
    return "sizes";
  }
  if (a->GetColorModel() != b->GetColorModel() ||
    a->GetLightCosineFactor() != b->GetLightCosineFactor() ||
    a->GetQuantization() != b->GetQuantization())
  {
    return "colour model, light cosine flag or quantization";
  }
  double t[2][9], ti[2][9], tiling[2][2];
  a->GetColorTransform(t[0]);
  b->GetColorTransform(t[1]);
  a->GetInverseColorTransform(ti[0]);
  b->GetInverseColorTransform(ti[1]);
  a->GetTiling(tiling[0]);
  b->GetTiling(tiling[1]);
  if (!SameBits(t[0], t[1], 9) || !SameBits(ti[0], ti[1], 9) || !SameBits(tiling[0], tiling[1], 2))
  {
    return "colour transform or tiling";
  }
  for (int c = 0; c < a->GetNumberOfChannels(); ++c)
  {
    vtkFloatArray* g[2] = { a->GetGeometryMaps(c), b->GetGeometryMaps(c) };
    vtkFloatArray* p[2] = { a->GetPAFs(c), b->GetPAFs(c) };
    if (g[0]->GetNumberOfValues() != g[1]->GetNumberOfValues() ||
      !SameBits(g[0]->GetPointer(0), g[1]->GetPointer(0), g[0]->GetNumberOfValues()))
    {
      return "geometry maps of channel " + std::to_string(c);
    }
    if (p[0]->GetNumberOfValues() != p[1]->GetNumberOfValues() ||
      !SameBits(p[0]->GetPointer(0), p[1]->GetPointer(0), p[0]->GetNumberOfValues()))
    {
      return "PAFs of channel " + std::to_string(c);
    }
    if (!SameArray(a->GetSpectrum(c), b->GetSpectrum(c)))
    {
      return "spectrum of channel " + std::to_string(c);
    }
    if (!SameArray(a->GetGeometryScales(c), b->GetGeometryScales(c)) ||
      !SameArray(a->GetPAFScales(c), b->GetPAFScales(c)))
    {
      return "scales of channel " + std::to_string(c);
    }
  }
  for (const char* name : { vtkBTFSample::VIEW_DIRECTIONS(), vtkBTFSample::LIGHT_DIRECTIONS(),
         vtkBTFSample::ANGULAR_GRID(), "TotalEnergy" })
  {
    vtkDataArray* x = a->GetFieldData()->GetArray(name);
    vtkDataArray* y = b->GetFieldData()->GetArray(name);
    if ((x == nullptr) != (y == nullptr) || (x && !SameArray(x, y)))
    {
      return std::string("field data ") + name;
    }
  }
  return std::string();
}

bool RoundTrip(vtkBTFModel* model, const std::string& name, const char* what)
{
  const std::string file = PathOf(name);
  std::string message;
  vtkTypeInt64 size = 0;
  unsigned long code = vtkErrorCode::UnknownError;
  if (!Write(model, file, &message, &size, &code) || code != vtkErrorCode::NoError)
  {
    std::cerr << what << ": write failed: " << message << "\n";
    return false;
  }
  if (size != static_cast<vtkTypeInt64>(fs::file_size(file)))
  {
    std::cerr << what << ": GetFileSize says " << size << ", the file has " << fs::file_size(file)
              << " bytes\n";
    return false;
  }
  const Result result = Read(file);
  const std::string difference = result.Failed ? result.Message : Difference(model, result.Output);
  if (!difference.empty())
  {
    std::cerr << what << ": the round trip differs: " << difference << "\n";
    return false;
  }
  return true;
}

// A sample on an n^4 grid: three separable terms (smooth texture times an
// angular lobe) plus a little deterministic noise.
vtkSmartPointer<vtkImageData> MakeSample(int x, int y, int n)
{
  auto sample = vtkSmartPointer<vtkImageData>::New();
  vtkNew<vtkBTFAngularGrid> grid;
  grid->SetUniformResolution(n);
  const int m = static_cast<int>(grid->GetNumberOfImages());
  vtkBTFSample::Allocate(sample, x, y, m);
  grid->StoreIn(sample);
  float* btf = vtkBTFSample::GetBTFArray(sample)->GetPointer(0);
  uint32_t state = 99;
  for (int k = 0; k < m; ++k)
  {
    double v[3], l[3];
    grid->GetViewDirection(k, v);
    grid->GetLightDirection(k, l);
    const double h[3] = { v[0] + l[0], v[1] + l[1], v[2] + l[2] };
    const double hz = h[2] / std::sqrt(h[0] * h[0] + h[1] * h[1] + h[2] * h[2]);
    const double lobes[3] = { l[2], std::pow(hz, 20.0) * l[2], l[2] * (1.0 - v[2]) };
    for (int j = 0; j < y; ++j)
    {
      for (int i = 0; i < x; ++i)
      {
        const double texture[3] = { 0.5 + 0.3 * std::sin(0.7 * i) * std::cos(0.4 * j),
          0.2 + 0.1 * std::cos(0.3 * (i + j)), 0.1 * ((i / 4 + j / 4) % 2) };
        for (int c = 0; c < 3; ++c)
        {
          double value = 0.0;
          for (int t = 0; t < 3; ++t)
          {
            value += texture[t] * lobes[t] * (1.0 + 0.2 * c * t);
          }
          btf[3 * ((static_cast<size_t>(k) * y + j) * x + i) + c] =
            static_cast<float>(value + 0.002 * Uniform(state));
        }
      }
    }
  }
  return sample;
}

bool TestRoundTrips()
{
  bool ok = true;
  // Float32 with awkward values; 3 and 1 channels; grid and irregular.
  auto awkward = MakeModel(5, 4, 2, 3, 3, false, true, 1);
  ok &= RoundTrip(awkward, "float.exr", "float32, 3 channels, grid");
  ok &= RoundTrip(MakeModel(3, 7, 2, 2, 1, false, true, 2), "gray.exr", "float32, 1 channel");
  ok &= RoundTrip(MakeModel(4, 3, 2, 4, 3, true, true, 3), "irregular.exr", "float32, irregular");
  // The quantizations, through vtkBTFQuantize.
  auto plain = MakeModel(6, 5, 2, 4, 3, false, false, 4);
  auto half16 = Quantize(plain, vtkBTFModel::Float16);
  auto int8 = Quantize(plain, vtkBTFModel::Int8);
  ok &= RoundTrip(half16, "half.exr", "float16");
  ok &= RoundTrip(int8, "int8.exr", "int8");
  ok &= RoundTrip(Quantize(MakeModel(4, 4, 2, 3, 1, true, false, 5), vtkBTFModel::Int8),
    "int8-gray.exr", "int8, 1 channel, irregular");
  ok &= RoundTrip(Quantize(MakeModel(3, 3, 2, 2, 3, true, false, 6), vtkBTFModel::Float16),
    "half-irregular.exr", "float16, irregular");
  // A term that is all zero keeps scales of 1 in Int8.
  auto zeroTerm = MakeModel(4, 4, 2, 3, 3, false, false, 7);
  for (int c = 0; c < 3; ++c)
  {
    zeroTerm->GetGeometryMaps(c)->FillComponent(1, 0.0);
  }
  auto zeroInt8 = Quantize(zeroTerm, vtkBTFModel::Int8);
  ok &= RoundTrip(zeroInt8, "int8-zero.exr", "int8 with a zero term");
  // More than 100 terms (three-digit channel names), an empty spectrum, the
  // other colour models, no TotalEnergy.
  auto many = MakeModel(2, 2, 2, 101, 1, false, false, 8);
  many->GetSpectrum(0)->SetNumberOfTuples(0);
  many->SetColorModel(vtkBTFModel::LogYUV);
  many->GetFieldData()->RemoveArray("TotalEnergy");
  ok &= RoundTrip(many, "many.exr", "101 terms");

  // The bytes depend only on the model.
  const std::string again = PathOf("float-again.exr");
  Write(awkward, again, nullptr);
  if (Bytes(again) != Bytes(PathOf("float.exr")))
  {
    std::cerr << "two writes of one model differ\n";
    ok = false;
  }

  // Int8: the reader's values are exactly vtkBTFQuantize's products.
  const Result read = Read(PathOf("int8.exr"));
  auto onLattice = [&]()
  {
    for (int c = 0; c < 3; ++c)
    {
      vtkFloatArray* g = read.Output->GetGeometryMaps(c);
      for (vtkIdType t = 0; g && t < g->GetNumberOfTuples(); ++t)
      {
        for (int i = 0; i < 4; ++i)
        {
          const double scale = int8->GetGeometryScales(c)->GetValue(i);
          const double level =
            std::round(int8->GetGeometryMaps(c)->GetTypedComponent(t, i) / scale);
          if (std::abs(level) > 127 ||
            g->GetTypedComponent(t, i) != static_cast<float>(level * scale))
          {
            std::cerr << "int8 value of channel " << c << ", texel " << t << ", term " << i
                      << " is not its level times its scale\n";
            return false;
          }
        }
      }
    }
    return true;
  };
  ok &= !read.Failed && onLattice();
  return ok;
}

// The stored value of term i at pixel (u, r) of a part as the model's
// float: read with OpenEXR alone, from a FLOAT or HALF channel c<c>.t<ii>,
// or for Int8 from byte i % 4 of UINT channel c<c>.t<4j>-<4j+3> as level +
// 128 (0 for -0) times the term's scale. Empty when every value is the
// model's.
std::string CheckStoredValues(Imf::InputPart& in, vtkBTFModel* m, int part, int c, int pw, int ph)
{
  const int w = m->GetWidth(), h = m->GetHeight(), n = m->GetNumberOfTerms();
  const bool int8 = m->GetQuantization() == vtkBTFModel::Int8;
  const Imath::Box2i dw(Imath::V2i(0, 0), Imath::V2i(pw - 1, ph - 1));
  std::vector<float> pixels(static_cast<size_t>(pw) * ph);
  std::vector<uint32_t> words(static_cast<size_t>(pw) * ph);
  for (int i = 0; i < n; ++i)
  {
    char channel[32];
    if (int8)
    {
      std::snprintf(
        channel, sizeof(channel), "c%d.t%02d-%02d", c, i / 4 * 4, std::min(i / 4 * 4 + 3, n - 1));
    }
    else
    {
      std::snprintf(channel, sizeof(channel), "c%d.t%02d", c, i);
    }
    Imf::FrameBuffer frameBuffer;
    frameBuffer.insert(channel,
      int8 ? Imf::Slice::Make(Imf::UINT, words.data(), dw, sizeof(uint32_t), sizeof(uint32_t) * pw)
           : Imf::Slice::Make(Imf::FLOAT, pixels.data(), dw, sizeof(float), sizeof(float) * pw));
    in.setFrameBuffer(frameBuffer);
    in.readPixels(0, ph - 1);
    vtkFloatArray* values = part == 0 ? m->GetGeometryMaps(c) : m->GetPAFs(c);
    const double scale =
      part == 0 ? m->GetGeometryScales(c)->GetValue(i) : m->GetPAFScales(c)->GetValue(i);
    for (int r = 0; r < ph; ++r)
    {
      for (int u = 0; u < pw; ++u)
      {
        // Geometry: scanline r is texel row h - 1 - r. PAFs: pixel (u, r) is
        // image r * width + u.
        const vtkIdType tuple = part == 0 ? u + static_cast<vtkIdType>(w) * (h - 1 - r)
                                          : u + static_cast<vtkIdType>(pw) * r;
        const size_t at = static_cast<size_t>(r) * pw + u;
        const int byte = static_cast<int>((words[at] >> (8 * (i % 4))) & 0xff);
        // Past the last term of a word, its bytes are 0.
        const bool padding =
          int8 && i == n - 1 && (i % 4 != 3) && (words[at] >> (8 * (i % 4 + 1))) != 0;
        const double level = byte == 0 ? -0.0 : byte - 128.0;
        const float decoded = int8 ? static_cast<float>(level * scale) : pixels[at];
        const float expected = values->GetTypedComponent(tuple, i);
        if (!SameBits(&decoded, &expected, 1) || padding)
        {
          std::ostringstream msg;
          msg << "part " << part << " channel " << channel << " term " << i << " pixel (" << u
              << ", " << r << ") holds " << (int8 ? byte : pixels[at]) << ", expected " << expected;
          return msg.str();
        }
      }
    }
  }
  return std::string();
}

// The layout, read with OpenEXR alone.
bool TestLayout()
{
  bool ok = true;
  auto model = MakeModel(5, 4, 2, 3, 3, false, true, 1);
  auto half16 = Quantize(MakeModel(6, 5, 2, 4, 3, false, false, 4), vtkBTFModel::Float16);
  auto int8 = Quantize(MakeModel(6, 5, 2, 4, 3, false, false, 4), vtkBTFModel::Int8);
  auto int8Gray = Quantize(MakeModel(4, 4, 2, 3, 1, true, false, 5), vtkBTFModel::Int8);
  auto int8Many = Quantize(MakeModel(3, 2, 2, 10, 3, false, false, 9), vtkBTFModel::Int8);
  auto irregular = MakeModel(4, 3, 2, 4, 3, true, true, 3);
  ok &= RoundTrip(int8Many, "int8-many.exr", "int8, 10 terms");
  struct Case
  {
    vtkBTFModel* Model;
    const char* File;
    int PAFWidth, PAFHeight;
    Imf::PixelType Type;
    std::vector<std::string> Channels; // of colour channel 0
  };
  const Case cases[] = { { model, "float.exr", 4, 4, Imf::FLOAT, { "c0.t00", "c0.t01", "c0.t02" } },
    { half16, "half.exr", 4, 4, Imf::HALF, { "c0.t00", "c0.t01", "c0.t02", "c0.t03" } },
    { int8, "int8.exr", 4, 4, Imf::UINT, { "c0.t00-03" } },
    { int8Gray, "int8-gray.exr", 1, 16, Imf::UINT, { "c0.t00-02" } },
    { int8Many, "int8-many.exr", 4, 4, Imf::UINT, { "c0.t00-03", "c0.t04-07", "c0.t08-09" } },
    { irregular, "irregular.exr", 1, 16, Imf::FLOAT, { "c0.t00", "c0.t01", "c0.t02", "c0.t03" } } };
  for (const Case& test : cases)
  {
    vtkBTFModel* m = test.Model;
    const int w = m->GetWidth(), h = m->GetHeight(), n = m->GetNumberOfTerms();
    const int channels = m->GetNumberOfChannels();
    try
    {
      Imf::MultiPartInputFile file(PathOf(test.File).c_str());
      if (file.parts() != 2 || file.header(0).name() != "geometry" ||
        file.header(1).name() != "pafs")
      {
        std::cerr << test.File << ": the parts are not geometry and pafs\n";
        ok = false;
        continue;
      }
      for (int part = 0; part < 2; ++part)
      {
        const Imf::Header& header = file.header(part);
        const Imath::Box2i dw = header.dataWindow();
        const int pw = dw.max.x + 1, ph = dw.max.y + 1;
        const int wantW = part == 0 ? w : test.PAFWidth, wantH = part == 0 ? h : test.PAFHeight;
        std::vector<std::string> names;
        int count = 0;
        for (auto it = header.channels().begin(); it != header.channels().end(); ++it)
        {
          ++count;
          if (it.channel().type != test.Type)
          {
            std::cerr << test.File << ": channel " << it.name() << " has the wrong type\n";
            ok = false;
          }
          if (it.name()[1] == '0')
          {
            names.push_back(it.name());
          }
        }
        if (pw != wantW || ph != wantH || header.compression() != Imf::ZIP_COMPRESSION ||
          names != test.Channels || count != channels * static_cast<int>(names.size()))
        {
          std::cerr << test.File << ": part " << part << " is " << pw << " x " << ph << " with "
                    << count << " channels, expected " << wantW << " x " << wantH << " with "
                    << channels * test.Channels.size() << " (" << test.Channels.size()
                    << " a colour channel), ZIP\n";
          ok = false;
          continue;
        }
        Imf::InputPart in(file, part);
        for (int c = 0; c < channels; ++c)
        {
          const std::string problem = CheckStoredValues(in, m, part, c, pw, ph);
          if (!problem.empty())
          {
            std::cerr << test.File << ": " << problem << "\n";
            ok = false;
          }
        }
      }
      const Imf::Header& header = file.header(0);
      const auto* tag = header.findTypedAttribute<Imf::StringAttribute>("vtkbtfFormat");
      const auto* version = header.findTypedAttribute<Imf::IntAttribute>("vtkbtfVersion");
      const auto* terms = header.findTypedAttribute<Imf::IntAttribute>("vtkbtfTerms");
      const auto* views = header.findTypedAttribute<Imf::OpaqueAttribute>("vtkbtfViewDirections");
      if (!tag || tag->value() != "vtkbtf.model" || !version || version->value() != 2 || !terms ||
        terms->value() != n || !views || views->dataSize() != 24 * m->GetNumberOfImages())
      {
        std::cerr << test.File << ": the header attributes are not as documented\n";
        ok = false;
      }
    }
    catch (const std::exception& e)
    {
      std::cerr << "OpenEXR cannot read " << test.File << ": " << e.what() << "\n";
      ok = false;
    }
  }
  return ok;
}

// The factorized model of a 32 x 32 sample on a 4^4 grid at 5 terms, in
// the three quantizations, and the sizes on disk.
bool TestFactorizedModel()
{
  bool ok = true;
  auto sample = MakeSample(32, 32, 4);
  vtkNew<vtkBTFFactorize> factorize;
  factorize->SetInputData(sample);
  factorize->SetNumberOfTerms(5);
  factorize->Update();
  vtkBTFModel* model = factorize->GetOutput();
  if (model->GetNumberOfTerms() != 5 || !model->GetFieldData()->GetArray("TotalEnergy"))
  {
    std::cerr << "the factorization did not give a 5-term model\n";
    return false;
  }
  std::string message;
  vtkNew<vtkBTFSampleWriter> sampleWriter;
  sampleWriter->SetInputData(sample);
  sampleWriter->SetFileName(PathOf("sample.exr").c_str());
  sampleWriter->Write();
  const vtkTypeInt64 raw = vtkBTFModelWriter::GetRawSampleSize(model);
  if (raw != 32LL * 32 * 256 * 12)
  {
    std::cerr << "GetRawSampleSize is " << raw << "\n";
    ok = false;
  }
  std::cout << "Size on disk, sample of 32 x 32 texels on a 4^4 grid (256 images):\n"
            << "  raw float32 RGB sample:          " << raw << " bytes\n"
            << "  sample file (float32, ZIP):      " << fs::file_size(PathOf("sample.exr"))
            << " bytes\n";
  // Connected to a producer that another consumer asked for 2 terms, the
  // writer still writes all 5.
  factorize->GetOutputInformation(0)->Set(vtkBTFModelAlgorithm::REQUESTED_TERMS(), 2);
  factorize->Update();
  const int requested = factorize->GetOutput()->GetNumberOfTerms();
  vtkNew<vtkBTFModelWriter> connected;
  connected->SetInputConnection(factorize->GetOutputPort());
  connected->SetFileName(PathOf("connected.exr").c_str());
  const Result all = connected->Write() ? Read(PathOf("connected.exr")) : Result();
  if (requested != 2 || !all.Output || all.Output->GetNumberOfTerms() != 5 ||
    !Difference(model, all.Output).empty())
  {
    std::cerr << "the writer did not ask its producer for every term (the producer gave "
              << requested << " on request, the file has "
              << (all.Output ? all.Output->GetNumberOfTerms() : -1) << ": "
              << (all.Output ? Difference(model, all.Output) : "") << ")\n";
    ok = false;
  }
  const char* names[3] = { "float32", "float16", "int8" };
  for (int q : { vtkBTFModel::Float32, vtkBTFModel::Float16, vtkBTFModel::Int8 })
  {
    auto quantized = Quantize(model, q);
    const std::string file = PathOf(std::string("factorized-") + names[q] + ".exr");
    ok &= RoundTrip(quantized, std::string("factorized-") + names[q] + ".exr", names[q]);
    const auto size = fs::file_size(file);
    std::cout << "  model file, 5 terms, " << names[q] << ":"
              << std::string(10 - strlen(names[q]), ' ') << size << " bytes ("
              << static_cast<double>(raw) / size << " times smaller)\n";
    if (size * 10 > static_cast<uintmax_t>(raw))
    {
      std::cerr << names[q] << ": the model file is not even 10 times smaller than the sample\n";
      ok = false;
    }
  }
  return ok;
}

// Read every part of src with OpenEXR into float pixels per channel (the
// 32-bit words of UINT channels), let edit change headers and pixels, and
// write dst with OpenEXR (each channel in its header's type, zeros for
// channels without pixels).
struct Part
{
  Imf::Header Header;
  std::map<std::string, std::vector<float>> Pixels;
  std::map<std::string, std::vector<uint32_t>> Words;
};

bool Rewrite(const std::string& src, const std::string& dst,
  const std::function<void(std::vector<Part>&)>& edit)
{
  try
  {
    std::vector<Part> parts;
    {
      Imf::MultiPartInputFile in(src.c_str());
      for (int p = 0; p < in.parts(); ++p)
      {
        Part part;
        part.Header = in.header(p);
        const Imath::Box2i dw = part.Header.dataWindow();
        const int w = dw.max.x - dw.min.x + 1, h = dw.max.y - dw.min.y + 1;
        Imf::InputPart input(in, p);
        Imf::FrameBuffer frameBuffer;
        for (auto it = part.Header.channels().begin(); it != part.Header.channels().end(); ++it)
        {
          if (it.channel().type == Imf::UINT)
          {
            std::vector<uint32_t>& words = part.Words[it.name()];
            words.assign(static_cast<size_t>(w) * h, 0u);
            frameBuffer.insert(it.name(),
              Imf::Slice::Make(
                Imf::UINT, words.data(), dw, sizeof(uint32_t), sizeof(uint32_t) * w));
            continue;
          }
          std::vector<float>& pixels = part.Pixels[it.name()];
          pixels.assign(static_cast<size_t>(w) * h, 0.0f);
          frameBuffer.insert(it.name(),
            Imf::Slice::Make(Imf::FLOAT, pixels.data(), dw, sizeof(float), sizeof(float) * w));
        }
        input.setFrameBuffer(frameBuffer);
        input.readPixels(dw.min.y, dw.max.y);
        parts.push_back(std::move(part));
      }
    }
    edit(parts);
    std::vector<Imf::Header> headers;
    for (const Part& part : parts)
    {
      headers.push_back(part.Header);
    }
    Imf::MultiPartOutputFile out(dst.c_str(), headers.data(), static_cast<int>(headers.size()));
    for (size_t p = 0; p < parts.size(); ++p)
    {
      const Imf::Header& header = headers[p];
      const Imath::Box2i dw = header.dataWindow();
      const int w = dw.max.x - dw.min.x + 1, h = dw.max.y - dw.min.y + 1;
      std::map<std::string, std::vector<float>> floats;
      std::map<std::string, std::vector<half>> halves;
      std::map<std::string, std::vector<uint32_t>> words;
      Imf::FrameBuffer frameBuffer;
      for (auto it = header.channels().begin(); it != header.channels().end(); ++it)
      {
        if (it.channel().type == Imf::UINT)
        {
          auto& buffer = words[it.name()];
          buffer.assign(static_cast<size_t>(w) * h, 0u);
          auto found = parts[p].Words.find(it.name());
          if (found != parts[p].Words.end() && found->second.size() == buffer.size())
          {
            buffer = found->second;
          }
          frameBuffer.insert(it.name(),
            Imf::Slice::Make(Imf::UINT, buffer.data(), dw, sizeof(uint32_t), sizeof(uint32_t) * w));
          continue;
        }
        std::vector<float> pixels(static_cast<size_t>(w) * h, 0.0f);
        auto found = parts[p].Pixels.find(it.name());
        if (found != parts[p].Pixels.end() && found->second.size() == pixels.size())
        {
          pixels = found->second;
        }
        if (it.channel().type == Imf::HALF)
        {
          auto& buffer = halves[it.name()];
          buffer.assign(pixels.begin(), pixels.end());
          frameBuffer.insert(it.name(),
            Imf::Slice::Make(Imf::HALF, buffer.data(), dw, sizeof(half), sizeof(half) * w));
        }
        else
        {
          auto& buffer = floats[it.name()];
          buffer = pixels;
          frameBuffer.insert(it.name(),
            Imf::Slice::Make(Imf::FLOAT, buffer.data(), dw, sizeof(float), sizeof(float) * w));
        }
      }
      Imf::OutputPart output(out, static_cast<int>(p));
      output.setFrameBuffer(frameBuffer);
      output.writePixels(h);
    }
  }
  catch (const std::exception& e)
  {
    std::cerr << "rewriting " << src << " failed: " << e.what() << "\n";
    return false;
  }
  return true;
}

bool TestBadFiles()
{
  bool ok = true;
  const std::string good = PathOf("float.exr"); // from TestRoundTrips: 5 x 4, 2^4, 3 terms
  const std::string goodInt8 = PathOf("int8.exr");
  ok &= ExpectFailure(PathOf("missing.exr"), "does not exist", "missing file");
  ok &= ExpectFailure(WorkDir.string(), "is a directory", "a directory");
  // Opening a FIFO would wait for a writer forever.
  const std::string fifo = PathOf("fifo-in.exr");
  if (mkfifo(fifo.c_str(), 0600) != 0)
  {
    std::cerr << "cannot make a FIFO\n";
    return false;
  }
  ok &= ExpectFailure(fifo, "is not a regular file (a FIFO, socket or device)", "a FIFO");
  const std::string text = PathOf("text.exr");
  Save(text, "this is not an image at all\n");
  ok &= ExpectFailure(text, "wrong magic number", "text file");
  Save(text, "v/1");
  ok &= ExpectFailure(text, "too short", "three bytes");
  // A sample file is a single-part OpenEXR file.
  ok &= ExpectFailure(
    PathOf("sample.exr"), "single-part OpenEXR file is not a vtkbtf model file", "a sample file");

  const std::string bytes = Bytes(good);
  const std::string patched = PathOf("patched.exr");
  auto patch = [&](const std::function<void(std::string&)>& edit)
  {
    std::string copy = bytes;
    edit(copy);
    Save(patched, copy);
  };
  patch([](std::string& b) { b[0] = 'X'; });
  ok &= ExpectFailure(patched, "wrong magic number", "wrong magic");
  patch([](std::string& b) { b[5] &= ~0x10; });
  ok &= ExpectFailure(patched, "single-part OpenEXR file", "multi-part flag cleared");
  patch([](std::string& b) { b[5] |= 0x08; });
  ok &= ExpectFailure(patched, "tiled or deep parts", "deep flag");
  const size_t tagAt = ValueOffset(bytes, "vtkbtfFormat", "string");
  const size_t versionAt = ValueOffset(bytes, "vtkbtfVersion", "int");
  const size_t termsAt = ValueOffset(bytes, "vtkbtfTerms", "int");
  const size_t imagesAt = ValueOffset(bytes, "vtkbtfImages", "int");
  const size_t widthAt = ValueOffset(bytes, "vtkbtfWidth", "int");
  const size_t channelsAt = ValueOffset(bytes, "vtkbtfChannels", "int");
  const size_t quantizationAt = ValueOffset(bytes, "vtkbtfQuantization", "int");
  const size_t chunksAt = ValueOffset(bytes, "chunkCount", "int", 1);
  const size_t pafNameAt = ValueOffset(bytes, "name", "string", 1);
  const size_t viewsAt = ValueOffset(bytes, "vtkbtfViewDirections", "vtkbtfDoubleArray");
  const size_t gridAt = ValueOffset(bytes, "vtkbtfAngularGrid", "vtkbtfInt32Array");
  for (size_t at : { tagAt, versionAt, termsAt, imagesAt, widthAt, channelsAt, quantizationAt,
         chunksAt, pafNameAt, viewsAt, gridAt })
  {
    if (at == std::string::npos)
    {
      std::cerr << "cannot find the attributes to patch\n";
      return false;
    }
  }
  patch([&](std::string& b) { b[tagAt + 11] = 'x'; });
  ok &= ExpectFailure(patched, "the vtkbtfFormat tag is 'vtkbtf.modex'", "wrong tag");
  patch([&](std::string& b) { PutInt(b, versionAt, 3); });
  ok &= ExpectFailure(patched, "model file version 3 is not supported", "version 3");
  patch([&](std::string& b) { PutInt(b, versionAt, 0); });
  ok &= ExpectFailure(patched, "model file version 0 is not supported", "version 0");
  patch([&](std::string& b) { b.replace(pafNameAt, 4, "pafx"); });
  ok &= ExpectFailure(patched, "the file has no part 'pafs'", "part renamed");
  patch([&](std::string& b) { PutInt(b, termsAt, 4); });
  ok &= ExpectFailure(patched, "part 'geometry' has no channel c0.t03", "terms + 1");
  patch([&](std::string& b) { PutInt(b, termsAt, 2); });
  ok &= ExpectFailure(patched, "part 'geometry' has a channel c0.t02", "terms - 1");
  patch([&](std::string& b) { PutInt(b, imagesAt, 17); });
  ok &= ExpectFailure(patched, "does not have the model's 17 images", "M + 1");
  patch([&](std::string& b) { PutInt(b, widthAt, 6); });
  ok &= ExpectFailure(patched, "of part 'geometry' does not match the model", "width + 1");
  patch([&](std::string& b) { PutInt(b, channelsAt, 2); });
  ok &= ExpectFailure(patched, "vtkbtfChannels attribute is 2", "2 channels");
  patch([&](std::string& b) { PutInt(b, quantizationAt, 3); });
  ok &= ExpectFailure(patched, "vtkbtfQuantization attribute is 3", "quantization 3");
  patch([&](std::string& b) { PutInt(b, quantizationAt, 1); });
  ok &= ExpectFailure(patched, "is not of the pixel type of a Float16 model (half)",
    "float pixels in a Float16 file");
  patch([&](std::string& b) { PutInt(b, chunksAt, 2); });
  ok &= ExpectFailure(patched, "part 'pafs' claims 2 chunks", "chunk count");
  // The grid 1 x 2 x 2 x 4 has the images, but a PAF image of another shape.
  patch(
    [&](std::string& b)
    {
      PutInt(b, gridAt, 1);
      PutInt(b, gridAt + 12, 4);
    });
  ok &= ExpectFailure(patched, "of part 'pafs' does not match the model", "grid reshaped");
  patch([&](std::string& b) { PutInt(b, viewsAt - 4, 0x7fffff00); });
  ok &= ExpectFailure(patched, "ends before them", "attribute size past the end");
  patch([&](std::string& b) { PutInt(b, viewsAt - 4, -8); });
  ok &= ExpectFailure(patched, "negative size", "negative attribute size");
  // The texture claimed much larger, its data window along with it.
  patch(
    [&](std::string& b)
    {
      PutInt(b, widthAt, 1 << 24);
      PutInt(b, ValueOffset(bytes, "dataWindow", "box2i") + 8, (1 << 24) - 1);
    });
  ok &= ExpectFailure(patched, "more than the file's", "counts exceed the file");

  // Rewritten with OpenEXR, one thing wrong at a time.
  const std::string edited = PathOf("edited.exr");
  auto rewrite = [&](const std::string& src, const std::function<void(std::vector<Part>&)>& edit)
  { return Rewrite(src, edited, edit); };
  // An untouched rewrite reads back (so what follows tests the edits).
  ok &= rewrite(good, [](std::vector<Part>&) {});
  const Result same = Read(edited);
  if (same.Failed || !Difference(Read(good).Output, same.Output).empty())
  {
    std::cerr << "an OpenEXR rewrite of the file does not read back: " << same.Message << "\n";
    ok = false;
  }
  ok &= rewrite(good, [](std::vector<Part>& p) { btfiotest::Erase(p[0].Header, "vtkbtfFormat"); });
  ok &= ExpectFailure(edited, "without the vtkbtfFormat tag", "no tag");
  ok &= rewrite(good,
    [](std::vector<Part>& p)
    { p[0].Header.insert("vtkbtfFormat", Imf::StringAttribute("vtkbtf.sample")); });
  ok &= ExpectFailure(edited, "tag is 'vtkbtf.sample'", "the sample tag");
  ok &= rewrite(good, [](std::vector<Part>& p) { p.pop_back(); });
  ok &= ExpectFailure(edited, "single-part OpenEXR file", "one part only");
  ok &= rewrite(good,
    [](std::vector<Part>& p)
    {
      p.push_back(p[1]);
      p[2].Header.setName("extra");
    });
  ok &= ExpectFailure(edited, "has a part 'extra'", "a third part");
  ok &= rewrite(good,
    [](std::vector<Part>& p)
    {
      std::swap(p[0], p[1]);
      p[1].Header.insert("vtkbtfVersion", Imf::IntAttribute(1)); // harmless
    });
  {
    // The parts are found by name, not by order.
    const Result swapped = Read(edited);
    if (swapped.Failed || !Difference(Read(good).Output, swapped.Output).empty())
    {
      std::cerr << "a file with the parts in the other order does not read: " << swapped.Message
                << "\n";
      ok = false;
    }
  }
  ok &= rewrite(good,
    [](std::vector<Part>& p)
    {
      Imf::ChannelList channels;
      channels.insert("c2.t02", Imf::Channel(Imf::FLOAT));
      p[1].Header.channels() = channels;
    });
  ok &= ExpectFailure(edited, "part 'pafs' has no channel c0.t00", "one PAF channel left");
  ok &= rewrite(good,
    [](std::vector<Part>& p)
    {
      Imf::ChannelList channels;
      for (auto it = p[1].Header.channels().begin(); it != p[1].Header.channels().end(); ++it)
      {
        if (std::string(it.name()) != "c1.t02")
        {
          channels.insert(it.name(), it.channel());
        }
      }
      p[1].Header.channels() = channels;
    });
  ok &= ExpectFailure(edited, "part 'pafs' has no channel c1.t02", "one channel missing");
  ok &= rewrite(good,
    [](std::vector<Part>& p) { p[0].Header.channels().insert("A", Imf::Channel(Imf::FLOAT)); });
  ok &= ExpectFailure(edited, "part 'geometry' has a channel A", "an extra channel");
  ok &= rewrite(good,
    [](std::vector<Part>& p) { p[0].Header.channels().insert("c2.t01", Imf::Channel(Imf::HALF)); });
  ok &= ExpectFailure(edited, "channel c2.t01 of part 'geometry' is not of the pixel type",
    "a half channel in a float file");
  ok &=
    rewrite(good, [](std::vector<Part>& p) { p[1].Header.compression() = Imf::PIZ_COMPRESSION; });
  ok &= ExpectFailure(edited, "compression 4 is not one of the lossless ones", "PIZ");
  ok &=
    rewrite(good, [](std::vector<Part>& p) { btfiotest::Erase(p[0].Header, "vtkbtfSpectrum1"); });
  ok &= ExpectFailure(edited, "has no vtkbtfSpectrum1 attribute", "no spectrum");
  ok &= rewrite(good,
    [](std::vector<Part>& p)
    { p[0].Header.insert("vtkbtfPAFScales2", p[0].Header["vtkbtfTiling"]); });
  ok &= ExpectFailure(
    edited, "vtkbtfPAFScales2 attribute holds 16 bytes, expected 3 doubles", "short scales");
  ok &= rewrite(good,
    [](std::vector<Part>& p)
    { p[0].Header.insert("vtkbtfTotalEnergy", p[0].Header["vtkbtfTiling"]); });
  ok &= ExpectFailure(
    edited, "vtkbtfTotalEnergy attribute holds 16 bytes, expected 3 doubles", "short energy");
  ok &= rewrite(good,
    [](std::vector<Part>& p)
    { p[0].Header.insert("vtkbtfViewDirections", p[0].Header["vtkbtfSpectrum0"]); });
  ok &= ExpectFailure(
    edited, "vtkbtfViewDirections attribute holds 48 bytes, expected 48 doubles", "short views");
  ok &= rewrite(good,
    [](std::vector<Part>& p)
    {
      btfiotest::Erase(p[0].Header, "vtkbtfTiling");
      p[0].Header.insert("vtkbtfTiling", Imf::StringAttribute("2.5 0.14"));
    });
  ok &= ExpectFailure(edited,
    "vtkbtfTiling attribute in the header of part 'geometry' is of type 'string'", "tiling type");
  // Views replaced by the lights: unit vectors, but not the grid's.
  ok &= rewrite(good,
    [](std::vector<Part>& p)
    { p[0].Header.insert("vtkbtfViewDirections", p[0].Header["vtkbtfLightDirections"]); });
  ok &=
    ExpectFailure(edited, "directions are not those of a BTF sample: image 1", "views = lights");
  ok &=
    rewrite(good, [](std::vector<Part>& p) { btfiotest::Erase(p[0].Header, "vtkbtfAngularGrid"); });
  {
    // Without its grid the file is an irregular model, whose PAF image is
    // 1 pixel wide: the 4 x 4 one no longer fits.
    ok &= ExpectFailure(edited, "of part 'pafs' does not match the model", "grid removed");
  }
  // Non-finite values, named by part, channel, term and texel or image:
  // geometry scanline r is texel row 3 - r (H = 4); PAF pixel (u, r) is
  // image 4 r + u.
  ok &= rewrite(good,
    [](std::vector<Part>& p)
    { p[0].Pixels["c1.t02"][1 * 5 + 3] = std::numeric_limits<float>::quiet_NaN(); });
  ok &= ExpectFailure(edited,
    "part 'geometry', channel c1.t02 (term 2 of channel 1) at texel (3, 2) has the value nan",
    "NaN in the geometry maps");
  ok &= rewrite(good,
    [](std::vector<Part>& p)
    { p[1].Pixels["c2.t00"][3 * 4 + 1] = -std::numeric_limits<float>::infinity(); });
  ok &= ExpectFailure(edited,
    "part 'pafs', channel c2.t00 (term 0 of channel 2) at image 13 has "
    "the value -inf, which is not finite",
    "-Inf in the PAFs");
  // Every byte is a level: 1 to 255 are -127 to 127, 0 is -0 (image 5 of
  // the PAFs, terms 0 to 3 of channel 0).
  ok &= rewrite(goodInt8, [](std::vector<Part>& p) { p[1].Words["c0.t00-03"][5] = 0xff800100u; });
  {
    const Result levels = Read(edited);
    vtkFloatArray* pafs = levels.Output->GetPAFs(0);
    vtkDoubleArray* scales = levels.Output->GetPAFScales(0);
    const float expected[4] = { -0.0f, static_cast<float>(-127.0 * scales->GetValue(1)), 0.0f,
      static_cast<float>(127.0 * scales->GetValue(3)) };
    if (levels.Failed || !SameBits(pafs->GetPointer(5 * 4), expected, 4))
    {
      std::cerr << "the bytes 0, 1, 128, 255 do not read as the levels -0, -127, 0, 127: "
                << levels.Message << "\n";
      ok = false;
    }
  }
  // The bytes after the last term are 0 (3 terms: byte 3 is free).
  const std::string goodInt8Gray = PathOf("int8-gray.exr");
  ok &= rewrite(goodInt8Gray, [](std::vector<Part>& p) { p[0].Words["c0.t00-02"][7] |= 1u << 24; });
  ok &= ExpectFailure(edited,
    "part 'geometry', channel c0.t00-02 at texel (3, 2) has the byte 1 after its last term (2)",
    "a byte after the last term");
  ok &= rewrite(goodInt8,
    [](std::vector<Part>& p) { p[0].Header.insert("vtkbtfQuantization", Imf::IntAttribute(0)); });
  ok &= ExpectFailure(
    edited, "part 'geometry' has no channel c0.t00", "an Int8 file said to be Float32");
  ok &= rewrite(goodInt8,
    [](std::vector<Part>& p)
    {
      for (Part& part : p)
      {
        part.Header.channels().insert("c1.t00-03", Imf::Channel(Imf::HALF));
      }
    });
  ok &= ExpectFailure(edited,
    "channel c1.t00-03 of part 'geometry' is not of the pixel type of an Int8 model (uint)",
    "half words");
  ok &= rewrite(good,
    [](std::vector<Part>& p) { p[0].Header.insert("vtkbtfQuantization", Imf::IntAttribute(2)); });
  ok &= ExpectFailure(
    edited, "part 'geometry' has no channel c0.t00-02", "a Float32 file said to be Int8");
  // Version 1 stored Int8 levels as halves: such a file is refused by its
  // version, while a Float32 or Float16 file of version 1 (the same layout)
  // reads.
  ok &= rewrite(goodInt8,
    [](std::vector<Part>& p) { p[0].Header.insert("vtkbtfVersion", Imf::IntAttribute(1)); });
  ok &=
    ExpectFailure(edited, "an Int8 model in vtkbtf model file version 1 (levels stored as halves)",
      "an Int8 file of version 1");
  for (const char* name : { "float.exr", "half.exr" })
  {
    ok &= rewrite(PathOf(name),
      [](std::vector<Part>& p) { p[0].Header.insert("vtkbtfVersion", Imf::IntAttribute(1)); });
    const Result old = Read(edited);
    if (old.Failed || !Difference(Read(PathOf(name)).Output, old.Output).empty())
    {
      std::cerr << name << " as version 1 does not read back: " << old.Message << "\n";
      ok = false;
    }
  }
  // A finite scale whose levels overflow a float (127 x 1.4e306 is a
  // double, but not a float).
  std::string int8Bytes = Bytes(goodInt8);
  const size_t scaleAt = ValueOffset(int8Bytes, "vtkbtfGeometryScales0", "vtkbtfDoubleArray");
  if (scaleAt == std::string::npos)
  {
    std::cerr << "cannot find the geometry scales to patch\n";
    return false;
  }
  const double hugeScale = 1.4e306;
  uint64_t scaleBits;
  std::memcpy(&scaleBits, &hugeScale, 8);
  for (int b = 0; b < 8; ++b)
  {
    int8Bytes[scaleAt + b] = static_cast<char>((scaleBits >> (8 * b)) & 0xff);
  }
  Save(patched, int8Bytes);
  ok &= ExpectFailure(
    patched, "whose value with the term's scale 1.4e+306 overflows a float", "huge Int8 scale");
  return ok;
}

// Resident bytes of this process (field "VmRSS:") or their peak since
// ResetPeak() ("VmHWM:"), from /proc/self/status; -1 if the system does not
// say.
long long StatusBytes(const std::string& field)
{
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
  {
    if (line.rfind(field, 0) == 0)
    {
      return std::stoll(line.substr(field.size())) * 1024;
    }
  }
  return -1;
}

bool ResetPeak()
{
  std::ofstream clear("/proc/self/clear_refs");
  clear << "5";
  clear.close();
  return static_cast<bool>(clear);
}

// Under AddressSanitizer (scripts/sanitize.sh) freed blocks wait in its
// quarantine (256 MiB) and its shadow memory is resident too, so the
// process's peak is not the reader's: 469 MiB there for a 76 MiB model.
#ifdef __SANITIZE_ADDRESS__
constexpr bool AddressSanitizer = true;
#else
constexpr bool AddressSanitizer = false;
#endif

// A model of 100000 x 1 texels and 3 x 67 terms: the reader's buffer was
// sized for 16 scanlines whatever the height, 1.29 GB for an 80 MB model
// from a file of 92 KB. Reading it now takes a few times the model.
bool TestWideModel()
{
  auto model = vtkSmartPointer<vtkBTFModel>::New();
  if (!model->Allocate(100000, 1, 1, 67, 3))
  {
    std::cerr << "cannot allocate the wide model\n";
    return false;
  }
  model->GetGeometryMaps(1)->SetTypedComponent(99999, 66, 0.5f);
  model->GetPAFs(2)->SetTypedComponent(0, 3, -0.25f);
  vtkNew<vtkBTFAngularGrid> grid;
  grid->SetUniformResolution(1);
  grid->StoreIn(model);
  const std::string file = PathOf("wide.exr");
  std::string message;
  if (!Write(model, file, &message))
  {
    std::cerr << "cannot write the wide model: " << message << "\n";
    return false;
  }
  const long long modelBytes = 4LL * 3 * 67 * (100000 + 1);
  const bool measured = !AddressSanitizer && ResetPeak();
  const long long before = StatusBytes("VmRSS:");
  const Result result = Read(file);
  const long long peak = StatusBytes("VmHWM:");
  const std::string difference = result.Failed ? result.Message : Difference(model, result.Output);
  if (!difference.empty())
  {
    std::cerr << "the wide model does not read back: " << difference << "\n";
    return false;
  }
  if (!measured || before < 0 || peak < 0)
  {
    std::cout << "the wide model's peak memory is not measured here\n";
    return true;
  }
  std::cout << "reading the wide model (" << fs::file_size(file) << " bytes) took "
            << (peak - before) / 1048576 << " MiB at its peak, the model is "
            << modelBytes / 1048576 << " MiB\n";
  if (peak - before > 6 * modelBytes)
  {
    std::cerr << "reading the wide model took more than 6 times the model\n";
    return false;
  }
  return true;
}

// Every prefix of a small file (and of a larger one at a stride) fails
// cleanly; the full file reads.
bool TestTruncations(vtkBTFModel* model, const char* name, size_t stride)
{
  const std::string file = PathOf(name);
  std::string message;
  if (!Write(model, file, &message))
  {
    std::cerr << "cannot write " << file << ": " << message << "\n";
    return false;
  }
  const std::string bytes = Bytes(file);
  const std::string prefix = PathOf(std::string("prefix-") + name);
  bool ok = btfiotest::EveryTruncationFails<vtkBTFModelReader, vtkBTFModel>(bytes, prefix, stride,
    name, [](vtkBTFModel* output) { return output->GetNumberOfChannels() == 0; });
  Save(prefix, bytes);
  const Result full = Read(prefix);
  if (full.Failed || !Difference(model, full.Output).empty())
  {
    std::cerr << name << ": the untruncated copy does not read\n";
    ok = false;
  }
  return ok;
}

bool TestWriterFailures()
{
  bool ok = true;
  std::string message;
  auto leftovers = [](const std::string& stem) { return btfiotest::CountFiles(WorkDir, stem); };
  auto expect =
    [&](vtkBTFModel* model, const std::string& name, const std::string& fragment, const char* what)
  {
    vtkTypeInt64 size = -1;
    unsigned long code = vtkErrorCode::NoError;
    if (Write(model, PathOf(name), &message, &size, &code) || code != vtkErrorCode::UnknownError ||
      message.find(fragment) == std::string::npos ||
      message.find("'" + PathOf(name) + "'") == std::string::npos || leftovers(name) != 0 ||
      size != 0)
    {
      std::cerr << what << ": expected a failure with '" << fragment << "', got '" << message
                << "', " << leftovers(name) << " files left\n";
      return false;
    }
    return true;
  };

  auto model = MakeModel(4, 3, 2, 2, 3, false, false, 11);
  const std::string noDir = PathOf("no-such-dir/model.exr");
  unsigned long code = vtkErrorCode::NoError;
  if (Write(model, noDir, &message, nullptr, &code) || code != vtkErrorCode::FileNotFoundError ||
    message.find("cannot create a temporary file") == std::string::npos ||
    fs::exists(PathOf("no-such-dir")))
  {
    std::cerr << "missing directory: '" << message << "'\n";
    ok = false;
  }
  vtkNew<vtkBTFModel> empty;
  ok &= expect(empty, "empty.exr", "the input BTF model is empty", "empty model");

  // A NaN in the last PAF value: the geometry part is written when it is
  // found.
  auto nan = MakeModel(4, 3, 2, 2, 3, false, false, 11);
  nan->GetPAFs(2)->SetValue(16 * 2 - 1, std::nanf(""));
  ok &= expect(nan, "nan.exr",
    "PAF term 1 of channel 2 at image 15 has the value nan, which is not finite", "NaN");
  auto inf = MakeModel(4, 3, 2, 2, 3, false, false, 11);
  inf->GetGeometryMaps(1)->SetTypedComponent(4 * 2 + 3, 0, std::numeric_limits<float>::infinity());
  ok &= expect(
    inf, "inf.exr", "geometry map term 0 of channel 1 at texel (3, 2) has the value inf", "Inf");

  auto notHalf = Quantize(model, vtkBTFModel::Float16);
  notHalf->GetPAFs(0)->SetValue(7, 0.1f);
  ok &=
    expect(notHalf, "nothalf.exr", "which is not a half although the model is quantized to Float16",
      "Float16 model with a float value");
  auto notInt8 = Quantize(model, vtkBTFModel::Int8);
  notInt8->GetGeometryMaps(2)->SetValue(5,
    static_cast<float>(notInt8->GetGeometryMaps(2)->GetValue(5) +
      0.25 * notInt8->GetGeometryScales(2)->GetValue(1)));
  ok &= expect(notInt8, "notint8.exr", "not an integer in [-127, 127] times the term's scale",
    "Int8 model off the lattice");
  auto zeroScale = Quantize(model, vtkBTFModel::Int8);
  zeroScale->GetPAFScales(1)->SetValue(0, 0.0);
  ok &=
    expect(zeroScale, "zeroscale.exr", "an Int8 model needs positive finite scales", "zero scale");
  auto shortPAFs = MakeModel(4, 3, 2, 2, 3, false, false, 11);
  shortPAFs->GetPAFs(1)->SetNumberOfTuples(15);
  ok &= expect(shortPAFs, "short.exr", "the PAFs of channel 1 are not 16 tuples of 2 components",
    "PAF array too short");
  auto noLights = MakeModel(4, 3, 2, 2, 3, false, false, 11);
  noLights->GetFieldData()->RemoveArray(vtkBTFSample::LIGHT_DIRECTIONS());
  ok &= expect(noLights, "nolights.exr", "the model has no LightDirections", "no light directions");
  auto badGrid = MakeModel(4, 3, 2, 2, 3, false, false, 11);
  badGrid->GetFieldData()->GetArray(vtkBTFSample::VIEW_DIRECTIONS())->SetTuple3(2, 0, 0, 1);
  ok &= expect(
    badGrid, "badgrid.exr", "directions are not those of a BTF sample", "directions off the grid");
  auto energy = MakeModel(4, 3, 2, 2, 3, false, false, 11);
  vtkDataArray::SafeDownCast(energy->GetFieldData()->GetArray("TotalEnergy"))->SetNumberOfTuples(2);
  ok &= expect(energy, "energy.exr", "TotalEnergy is not 3 finite values", "TotalEnergy of 2");

  // A failed write leaves an older file of the same name as it was.
  const std::string existing = PathOf("existing.exr");
  if (!Write(model, existing, &message))
  {
    std::cerr << "cannot write " << existing << ": " << message << "\n";
    return false;
  }
  const std::string before = Bytes(existing);
  if (Write(nan, existing, &message) || Bytes(existing) != before || leftovers("existing.exr") != 1)
  {
    std::cerr << "a failed write changed the existing file\n";
    ok = false;
  }

  const fs::path hostile = WorkDir / "hostile";
  fs::create_directories(hostile);
  ok &= btfiotest::WriterResistsHostileFiles(hostile,
    [&](const std::string& file, std::string* what, unsigned long* error)
    { return Write(model, file, what, nullptr, error); });

  vtkNew<vtkBTFModelWriter> writer;
  vtkNew<vtkTest::ErrorObserver> errors;
  writer->AddObserver(vtkCommand::ErrorEvent, errors);
  writer->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
  if (writer->Write() || errors->GetErrorMessage().find("has no input") == std::string::npos ||
    writer->GetErrorCode() != vtkErrorCode::UnknownError)
  {
    std::cerr << "no input: '" << errors->GetErrorMessage() << "'\n";
    ok = false;
  }
  writer->SetInputData(model);
  if (writer->Write() || errors->GetErrorMessage().find("no FileName") == std::string::npos ||
    writer->GetErrorCode() != vtkErrorCode::NoFileNameError)
  {
    std::cerr << "no file name: '" << errors->GetErrorMessage() << "'\n";
    ok = false;
  }
  return ok;
}
}

int TestBTFModelFile(int argc, char* argv[])
{
  WorkDir = btfiotest::WorkFolder("TestBTFModelFile", argc, argv);
  if (WorkDir.empty())
  {
    return EXIT_FAILURE;
  }

  bool ok = TestRoundTrips();
  ok &= TestLayout();
  ok &= TestFactorizedModel();
  ok &= TestBadFiles();
  ok &= TestWriterFailures();
  ok &= TestWideModel();
  // Every prefix of a tiny grid model in float32 and in Int8, and of an
  // irregular one; every 61st of a 16 x 16 model of 4 terms on 2^4.
  ok &= TestTruncations(MakeModel(3, 2, 2, 2, 3, false, true, 21), "tiny.exr", 1);
  ok &= TestTruncations(
    Quantize(MakeModel(2, 2, 2, 2, 1, false, false, 22), vtkBTFModel::Int8), "tiny-int8.exr", 1);
  ok &= TestTruncations(MakeModel(2, 3, 2, 2, 3, true, false, 23), "tiny-irregular.exr", 3);
  ok &= TestTruncations(MakeModel(16, 16, 2, 4, 3, false, false, 24), "big.exr", 61);

  fs::remove_all(WorkDir);
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
