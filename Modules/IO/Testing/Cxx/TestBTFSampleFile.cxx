// vtkBTFSampleWriter and vtkBTFSampleReader: exact round trips in float32
// and half, the file's layout checked through OpenEXR itself, and every kind
// of bad input (files rewritten with OpenEXR or patched byte by byte, every
// truncation of small files) rejected with a message and an empty output.
#include "BTFIOTestUtilities.h"
#include "vtkBTFAngularGrid.h"
#include "vtkBTFSample.h"
#include "vtkBTFSampleReader.h"
#include "vtkBTFSampleWriter.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"

#include <ImfChannelList.h>
#include <ImfCompressionAttribute.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfIntAttribute.h>
#include <ImfOutputFile.h>
#include <ImfStringAttribute.h>
#include <ImfVecAttribute.h>
#include <half.h>

#include <climits>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <iterator>
#include <limits>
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

// A sample on a 2^4 grid (or with the grid array removed) whose values are
// a deterministic mix with the awkward floats in front.
vtkSmartPointer<vtkImageData> MakeSample(int x, int y, bool withGrid, bool halfRange)
{
  auto sample = vtkSmartPointer<vtkImageData>::New();
  vtkBTFSample::Allocate(sample, x, y, 16);
  vtkNew<vtkBTFAngularGrid> grid;
  grid->SetResolution(2, 2, 2, 2);
  grid->StoreIn(sample);
  if (!withGrid)
  {
    sample->GetFieldData()->RemoveArray(vtkBTFSample::ANGULAR_GRID());
    // Irregular directions are fine without a grid.
    sample->GetFieldData()->GetArray(vtkBTFSample::VIEW_DIRECTIONS())->SetTuple3(3, 0.6, 0, 0.8);
  }
  float* v = vtkBTFSample::GetBTFArray(sample)->GetPointer(0);
  const size_t n = 3 * static_cast<size_t>(x) * y * 16;
  uint32_t state = 12345u;
  for (size_t i = 0; i < n; ++i)
  {
    state = state * 1664525u + 1013904223u;
    v[i] = static_cast<float>(state >> 8) / static_cast<float>(1 << 24) * (halfRange ? 4.0f : 7.0f);
  }
  const float special[] = { 0.0f, -0.0f, 1e-40f, 1e-7f, 65504.0f, 2049.0f, 2051.0f, 65519.0f,
    3.0e38f, 0.1f };
  for (size_t i = 0; i < sizeof(special) / sizeof(float) && i < n; ++i)
  {
    v[i] = (halfRange && special[i] > 65519.0f) ? 1.0f : special[i];
  }
  return sample;
}

using Result = btfiotest::Result<vtkImageData>;

Result Read(const std::string& file)
{
  return btfiotest::Read<vtkBTFSampleReader, vtkImageData>(file);
}

bool ExpectFailure(const std::string& file, const std::string& fragment, const char* what)
{
  const Result result = Read(file);
  const bool namesFile = result.Message.find("'" + file + "'") != std::string::npos;
  if (!result.Failed || !namesFile || result.Message.find(fragment) == std::string::npos ||
    result.Output->GetNumberOfPoints() != 0)
  {
    std::cerr << what << ": expected an error naming the file with '" << fragment << "', got '"
              << result.Message << "' and " << result.Output->GetNumberOfPoints() << " points\n";
    return false;
  }
  return true;
}

int Write(vtkImageData* sample, const std::string& file, int pixelType, std::string* message,
  unsigned long* code = nullptr)
{
  vtkNew<vtkBTFSampleWriter> writer;
  vtkNew<vtkTest::ErrorObserver> errors;
  writer->AddObserver(vtkCommand::ErrorEvent, errors);
  writer->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
  writer->SetInputData(sample);
  writer->SetFileName(file.c_str());
  writer->SetPixelType(pixelType);
  const int ok = writer->Write();
  if (message)
  {
    *message = errors->GetErrorMessage();
  }
  if (code)
  {
    *code = writer->GetErrorCode();
  }
  if (ok)
  {
    btfiotest::KeepSeed("sample", file);
  }
  return ok;
}

using btfiotest::Bytes;
using btfiotest::PutInt;
using btfiotest::Save;
using btfiotest::ValueOffset;

// Read src with OpenEXR, let edit change its header and pixels (float RGB,
// file scanline order), and write dst with OpenEXR.
bool Rewrite(const std::string& src, const std::string& dst,
  const std::function<void(Imf::Header&, std::vector<float>&, int)>& edit)
{
  try
  {
    Imf::InputFile in(src.c_str());
    Imf::Header header = in.header();
    const Imath::Box2i dw = header.dataWindow();
    const int w = dw.max.x - dw.min.x + 1, h = dw.max.y - dw.min.y + 1;
    std::vector<float> pixels(3 * static_cast<size_t>(w) * h);
    Imf::FrameBuffer frameBuffer;
    const char* names[3] = { "R", "G", "B" };
    for (int c = 0; c < 3; ++c)
    {
      frameBuffer.insert(names[c],
        Imf::Slice::Make(
          Imf::FLOAT, pixels.data() + c, dw, 3 * sizeof(float), 3 * sizeof(float) * w));
    }
    in.setFrameBuffer(frameBuffer);
    in.readPixels(dw.min.y, dw.max.y);
    edit(header, pixels, w);
    // OpenEXR writes only from buffers of the channels' own types.
    std::vector<half> halves(pixels.begin(), pixels.end());
    Imf::FrameBuffer outBuffer;
    for (int c = 0; c < 3; ++c)
    {
      const Imf::Channel* channel = header.channels().findChannel(names[c]);
      if (channel && channel->type == Imf::HALF)
      {
        outBuffer.insert(names[c],
          Imf::Slice::Make(
            Imf::HALF, halves.data() + c, dw, 3 * sizeof(half), 3 * sizeof(half) * w));
      }
      else
      {
        outBuffer.insert(names[c],
          Imf::Slice::Make(
            Imf::FLOAT, pixels.data() + c, dw, 3 * sizeof(float), 3 * sizeof(float) * w));
      }
    }
    Imf::OutputFile out(dst.c_str(), header);
    out.setFrameBuffer(outBuffer);
    out.writePixels(h);
  }
  catch (const std::exception& e)
  {
    std::cerr << "rewriting " << src << " failed: " << e.what() << "\n";
    return false;
  }
  return true;
}

bool SameBits(vtkImageData* a, vtkImageData* b)
{
  vtkFloatArray* x = vtkBTFSample::GetBTFArray(a);
  vtkFloatArray* y = vtkBTFSample::GetBTFArray(b);
  return x && y && x->GetNumberOfValues() == y->GetNumberOfValues() &&
    std::memcmp(x->GetPointer(0), y->GetPointer(0), sizeof(float) * x->GetNumberOfValues()) == 0;
}

bool SameDirections(vtkImageData* a, vtkImageData* b)
{
  for (const char* name : { vtkBTFSample::VIEW_DIRECTIONS(), vtkBTFSample::LIGHT_DIRECTIONS() })
  {
    vtkDataArray* x = a->GetFieldData()->GetArray(name);
    vtkDataArray* y = b->GetFieldData()->GetArray(name);
    if (!x || !y || x->GetNumberOfTuples() != y->GetNumberOfTuples())
    {
      return false;
    }
    for (vtkIdType k = 0; k < x->GetNumberOfTuples(); ++k)
    {
      double u[3], v[3];
      x->GetTuple(k, u);
      y->GetTuple(k, v);
      if (std::memcmp(u, v, sizeof(u)) != 0)
      {
        return false;
      }
    }
  }
  return true;
}

bool TestRoundTrips()
{
  bool ok = true;
  // float32, with grid: bit-identical values and directions.
  auto sample = MakeSample(5, 4, true, false);
  const std::string file = PathOf("float.exr");
  std::string message;
  if (!Write(sample, file, vtkBTFSampleWriter::FLOAT32, &message))
  {
    std::cerr << "float32 write failed: " << message << "\n";
    return false;
  }
  Result result = Read(file);
  int dims[3];
  result.Output->GetDimensions(dims);
  if (result.Failed || dims[0] != 5 || dims[1] != 4 || dims[2] != 16 ||
    !SameBits(sample, result.Output) || !SameDirections(sample, result.Output))
  {
    std::cerr << "float32 round trip is not exact: " << result.Message << "\n";
    ok = false;
  }
  vtkNew<vtkBTFAngularGrid> grid;
  if (!grid->ReadFrom(result.Output) || grid->GetResolution()[0] != 2 ||
    grid->GetResolution()[3] != 2 || !vtkBTFSample::Validate(result.Output).empty())
  {
    std::cerr << "the angular grid did not round-trip\n";
    ok = false;
  }

  // The layout, read with OpenEXR alone: an X x (Y * M) RGB picture whose
  // scanline k * Y + (Y - 1 - y) is texel row y of image k.
  try
  {
    Imf::InputFile in(file.c_str());
    const Imath::Box2i dw = in.header().dataWindow();
    const int w = dw.max.x + 1, h = dw.max.y + 1;
    std::vector<float> pixels(3 * static_cast<size_t>(w) * h);
    Imf::FrameBuffer frameBuffer;
    const char* names[3] = { "R", "G", "B" };
    for (int c = 0; c < 3; ++c)
    {
      frameBuffer.insert(names[c],
        Imf::Slice::Make(Imf::FLOAT, pixels.data() + c, dw, 12, 12 * static_cast<size_t>(w)));
    }
    in.setFrameBuffer(frameBuffer);
    in.readPixels(0, h - 1);
    if (w != 5 || h != 4 * 16 || in.header().compression() != Imf::ZIP_COMPRESSION)
    {
      std::cerr << "the file is " << w << " x " << h << ", expected 5 x 64, ZIP\n";
      ok = false;
    }
    const float* v = vtkBTFSample::GetBTFArray(sample)->GetPointer(0);
    for (int k = 0; k < 16 && ok; ++k)
    {
      for (int y = 0; y < 4; ++y)
      {
        for (int x = 0; x < 5; ++x)
        {
          const int row = k * 4 + (4 - 1 - y);
          for (int c = 0; c < 3; ++c)
          {
            if (pixels[3 * (row * 5 + x) + c] != v[3 * ((k * 4 + y) * 5 + x) + c])
            {
              std::cerr << "file scanline " << row << " is not texel row " << y << " of image " << k
                        << "\n";
              ok = false;
            }
          }
        }
      }
    }
  }
  catch (const std::exception& e)
  {
    std::cerr << "OpenEXR cannot read our file: " << e.what() << "\n";
    ok = false;
  }

  // half: each value is exactly the nearest half, ties to even.
  auto halfSample = MakeSample(5, 4, true, true);
  const std::string halfFile = PathOf("half.exr");
  if (!Write(halfSample, halfFile, vtkBTFSampleWriter::HALF, &message))
  {
    std::cerr << "half write failed: " << message << "\n";
    return false;
  }
  vtkNew<vtkBTFSampleReader> halfReader;
  halfReader->SetFileName(halfFile.c_str());
  halfReader->Update();
  if (halfReader->GetFilePixelType() != vtkBTFSampleWriter::HALF)
  {
    std::cerr << "the half file does not say HALF\n";
    ok = false;
  }
  vtkFloatArray* read = vtkBTFSample::GetBTFArray(halfReader->GetOutput());
  vtkFloatArray* written = vtkBTFSample::GetBTFArray(halfSample);
  if (!read || read->GetNumberOfValues() != written->GetNumberOfValues())
  {
    std::cerr << "half read failed\n";
    return false;
  }
  for (vtkIdType i = 0; i < read->GetNumberOfValues(); ++i)
  {
    const float expected = static_cast<float>(half(written->GetValue(i)));
    if (std::memcmp(&expected, read->GetPointer(i), sizeof(float)) != 0)
    {
      std::cerr << "half value " << i << " is " << read->GetValue(i) << ", expected " << expected
                << "\n";
      ok = false;
      break;
    }
  }
  // The rounding itself, known by hand: 2049 and 2051 are ties at spacing 2,
  // 65519 is just below the overflow threshold, 1e-7 a subnormal half.
  const float* h = read->GetPointer(0);
  if (h[5] != 2048.0f || h[6] != 2052.0f || h[7] != 65504.0f || h[4] != 65504.0f ||
    h[3] != std::ldexp(2.0f, -24) || !std::signbit(h[1]))
  {
    std::cerr << "half rounding: " << h[3] << " " << h[5] << " " << h[6] << " " << h[7] << "\n";
    ok = false;
  }
  if (!SameDirections(halfSample, halfReader->GetOutput()))
  {
    std::cerr << "half file: directions differ\n";
    ok = false;
  }

  // Without a grid: no AngularGrid array comes back.
  auto irregular = MakeSample(3, 2, false, false);
  const std::string irregularFile = PathOf("irregular.exr");
  Write(irregular, irregularFile, vtkBTFSampleWriter::FLOAT32, nullptr);
  result = Read(irregularFile);
  if (result.Failed || !SameBits(irregular, result.Output) ||
    !SameDirections(irregular, result.Output) ||
    result.Output->GetFieldData()->GetAbstractArray(vtkBTFSample::ANGULAR_GRID()))
  {
    std::cerr << "the sample without a grid did not round-trip: " << result.Message << "\n";
    ok = false;
  }

  // The reader accepts the other lossless compressions (a NO_COMPRESSION
  // copy rewritten with OpenEXR reads back identically).
  const std::string plain = PathOf("plain.exr");
  ok &= Rewrite(file, plain,
    [](Imf::Header& header, std::vector<float>&, int)
    { header.compression() = Imf::NO_COMPRESSION; });
  result = Read(plain);
  if (result.Failed || !SameBits(sample, result.Output))
  {
    std::cerr << "an uncompressed copy did not read back: " << result.Message << "\n";
    ok = false;
  }
  return ok;
}

bool TestBadFiles()
{
  bool ok = true;
  const std::string good = PathOf("float.exr"); // from TestRoundTrips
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
  vtkNew<vtkBTFSampleReader> probe;
  if (probe->CanReadFile(fifo.c_str()) || !probe->CanReadFile(good.c_str()))
  {
    std::cerr << "CanReadFile is wrong on a FIFO or a good file\n";
    ok = false;
  }

  const std::string text = PathOf("text.exr");
  Save(text, "this is not an image at all\n");
  ok &= ExpectFailure(text, "wrong magic number", "text file");
  Save(text, "v/");
  ok &= ExpectFailure(text, "too short", "two bytes");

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
  patch([](std::string& b) { b[5] |= 0x02; });
  ok &= ExpectFailure(patched, "tiled, deep or multi-part", "tiled flag");

  const size_t dimsAt = ValueOffset(bytes, "vtkbtfDimensions", "v3i");
  const size_t windowAt = ValueOffset(bytes, "dataWindow", "box2i");
  const size_t viewsAt = ValueOffset(bytes, "vtkbtfViewDirections", "vtkbtfDoubleArray");
  if (dimsAt == std::string::npos || windowAt == std::string::npos || viewsAt == std::string::npos)
  {
    std::cerr << "cannot find the attributes to patch\n";
    return false;
  }
  patch(
    [&](std::string& b)
    {
      PutInt(b, dimsAt + 4, 1 << 20);
      PutInt(b, dimsAt + 8, 1 << 20);
    });
  ok &= ExpectFailure(patched, "overflow an OpenEXR image", "Y * M overflows");
  patch([&](std::string& b) { PutInt(b, dimsAt + 8, 0); });
  ok &= ExpectFailure(patched, "are not positive", "M = 0");
  patch([&](std::string& b) { PutInt(b, dimsAt + 8, 17); });
  ok &= ExpectFailure(patched, "does not match the dimensions 5 x 4 x 17", "M + 1");
  patch(
    [&](std::string& b)
    {
      PutInt(b, dimsAt, 1 << 24);
      PutInt(b, windowAt + 8, (1 << 24) - 1);
    });
  ok &= ExpectFailure(patched, "more than the file's", "counts exceed the file");
  patch([&](std::string& b) { PutInt(b, viewsAt - 4, 0x7fffff00); });
  ok &= ExpectFailure(patched, "ends before them", "attribute size past the end");
  patch([&](std::string& b) { PutInt(b, viewsAt - 4, -8); });
  ok &= ExpectFailure(patched, "negative size", "negative attribute size");
  // OpenEXR reads a box2i as 16 bytes whatever its size says, and would
  // read the rest of the header from 15 bytes further than the size does
  // (in a fuzzed image, into an attribute of 1.9 GB).
  const size_t displayAt = ValueOffset(bytes, "displayWindow", "box2i");
  patch([&](std::string& b) { PutInt(b, displayAt - 4, 1); });
  ok &= ExpectFailure(
    patched, "attribute 'displayWindow' of type box2i has 1 bytes, not 16", "a box2i of 1 byte");
  // Y and M swapped for a product kept: the data window still matches, the
  // direction attributes are now twice too long.
  patch(
    [&](std::string& b)
    {
      PutInt(b, dimsAt + 4, 8);
      PutInt(b, dimsAt + 8, 8);
    });
  ok &= ExpectFailure(
    patched, "vtkbtfViewDirections attribute holds 384 bytes, expected", "direction sizes");

  // Rewritten with OpenEXR, one thing wrong at a time.
  const std::string edited = PathOf("edited.exr");
  auto rewrite = [&](const std::function<void(Imf::Header&, std::vector<float>&, int)>& edit)
  { return Rewrite(good, edited, edit); };
  ok &=
    rewrite([](Imf::Header& h, std::vector<float>&, int) { btfiotest::Erase(h, "vtkbtfFormat"); });
  ok &= ExpectFailure(edited, "without the vtkbtfFormat tag", "no tag");
  ok &= rewrite([](Imf::Header& h, std::vector<float>&, int)
    { h.insert("vtkbtfFormat", Imf::StringAttribute("something.else")); });
  ok &= ExpectFailure(edited, "tag is 'something.else'", "wrong tag");
  ok &= rewrite([](Imf::Header& h, std::vector<float>&, int)
    { h.insert("vtkbtfVersion", Imf::IntAttribute(2)); });
  ok &= ExpectFailure(edited, "version 2 is not supported", "version 2");
  ok &= rewrite(
    [](Imf::Header& h, std::vector<float>&, int) { btfiotest::Erase(h, "vtkbtfLightDirections"); });
  ok &= ExpectFailure(edited, "no vtkbtfLightDirections attribute", "no light directions");
  ok &= rewrite(
    [](Imf::Header& h, std::vector<float>&, int)
    {
      btfiotest::Erase(h, "vtkbtfDimensions");
      h.insert("vtkbtfDimensions", Imf::StringAttribute("5 4 16"));
    });
  ok &= ExpectFailure(edited, "is of type 'string', expected 'v3i'", "dimensions as a string");
  ok &= rewrite([](Imf::Header& h, std::vector<float>&, int)
    { h.insert("vtkbtfDimensions", Imf::V3iAttribute(Imath::V3i(5, 4, 15))); });
  ok &= ExpectFailure(edited, "does not match the dimensions 5 x 4 x 15", "Size mismatch");
  ok &= rewrite(
    [](Imf::Header& h, std::vector<float>&, int) { h.compression() = Imf::PIZ_COMPRESSION; });
  ok &= ExpectFailure(edited, "compression 4 is not one of the lossless ones", "PIZ");
  ok &= rewrite(
    [](Imf::Header& h, std::vector<float>&, int)
    {
      Imf::ChannelList channels;
      channels.insert("R", Imf::Channel(Imf::FLOAT));
      channels.insert("B", Imf::Channel(Imf::FLOAT));
      h.channels() = channels;
    });
  ok &= ExpectFailure(edited, "no channel G", "no G channel");
  // Views replaced by the lights: unit vectors, but not the grid's.
  ok &= rewrite([](Imf::Header& h, std::vector<float>&, int)
    { h.insert("vtkbtfViewDirections", h["vtkbtfLightDirections"]); });
  ok &= ExpectFailure(edited, "does not hold a valid BTF sample: image 1", "views = lights");
  // Non-finite payloads, named by image, texel and channel: scanline
  // k * Y + (Y - 1 - y) holds texel row y of image k (Y = 4, X = 5).
  ok &= rewrite([](Imf::Header&, std::vector<float>& p, int w)
    { p[3 * ((5 * 4 + (3 - 1)) * w + 2) + 1] = std::numeric_limits<float>::quiet_NaN(); });
  ok &= ExpectFailure(edited, "image 5, texel (2, 1), channel 1 has the value nan", "NaN");
  ok &= rewrite([](Imf::Header&, std::vector<float>& p, int w)
    { p[3 * ((15 * 4 + 3) * w + 4) + 2] = -std::numeric_limits<float>::infinity(); });
  ok &= ExpectFailure(edited, "image 15, texel (4, 0), channel 2 has the value -inf", "-Inf");
  ok &= rewrite(
    [](Imf::Header& h, std::vector<float>& p, int)
    {
      for (const char* c : { "R", "G", "B" })
      {
        h.channels().insert(c, Imf::Channel(Imf::HALF));
      }
      for (float& v : p)
      {
        v = v > 60000.0f ? 1.0f : v;
      }
      p[0] = 1e6f; // overflows to +Inf in a half channel
    });
  ok &= ExpectFailure(edited, "image 0, texel (0, 3), channel 0 has the value inf", "half Inf");
  return ok;
}

// Every prefix of a small file (and of a larger one at a stride) fails
// cleanly; the full file reads.
bool TestTruncations(vtkImageData* sample, int pixelType, const char* name, size_t stride)
{
  const std::string file = PathOf(name);
  if (!Write(sample, file, pixelType, nullptr))
  {
    std::cerr << "cannot write " << file << "\n";
    return false;
  }
  const std::string bytes = Bytes(file);
  const std::string prefix = PathOf(std::string("prefix-") + name);
  bool ok = btfiotest::EveryTruncationFails<vtkBTFSampleReader, vtkImageData>(bytes, prefix, stride,
    name, [](vtkImageData* output) { return output->GetNumberOfPoints() == 0; });
  // The untruncated copy gives back the sample (rounded to half for HALF).
  vtkNew<vtkImageData> expected;
  expected->DeepCopy(sample);
  if (pixelType == vtkBTFSampleWriter::HALF)
  {
    vtkFloatArray* values = vtkBTFSample::GetBTFArray(expected);
    for (vtkIdType i = 0; i < values->GetNumberOfValues(); ++i)
    {
      values->SetValue(i, static_cast<float>(half(values->GetValue(i))));
    }
  }
  Save(prefix, bytes);
  const Result full = Read(prefix);
  if (full.Failed || !SameBits(full.Output, expected) || !SameDirections(full.Output, sample))
  {
    std::cerr << name << ": the untruncated copy does not read\n";
    ok = false;
  }
  return ok;
}

bool TestWriterFailures()
{
  bool ok = true;
  {
    vtkNew<vtkBTFSampleWriter> writer;
    vtkNew<vtkTest::ErrorObserver> errors;
    writer->AddObserver(vtkCommand::ErrorEvent, errors);
    writer->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
    if (writer->Write() || errors->GetErrorMessage().find("has no input") == std::string::npos ||
      writer->GetErrorCode() != vtkErrorCode::UnknownError)
    {
      std::cerr << "no input: '" << errors->GetErrorMessage() << "'\n";
      ok = false;
    }
  }
  auto sample = MakeSample(4, 3, true, false);
  std::string message;
  unsigned long code = vtkErrorCode::NoError;
  auto leftovers = [](const std::string& stem) { return btfiotest::CountFiles(WorkDir, stem); };

  const std::string noDir = PathOf("no-such-dir/sample.exr");
  if (Write(sample, noDir, vtkBTFSampleWriter::FLOAT32, &message, &code) ||
    code != vtkErrorCode::FileNotFoundError ||
    message.find("cannot create a temporary file") == std::string::npos ||
    message.find(noDir) == std::string::npos || fs::exists(PathOf("no-such-dir")))
  {
    std::cerr << "missing directory: '" << message << "'\n";
    ok = false;
  }

  auto invalid = MakeSample(4, 3, true, false);
  invalid->GetFieldData()->RemoveArray(vtkBTFSample::LIGHT_DIRECTIONS());
  if (Write(invalid, PathOf("invalid.exr"), vtkBTFSampleWriter::FLOAT32, &message, &code) ||
    code != vtkErrorCode::UnknownError ||
    message.find("not a valid BTF sample") == std::string::npos || leftovers("invalid.exr") != 0)
  {
    std::cerr << "invalid input: '" << message << "'\n";
    ok = false;
  }

  // A NaN in the last image: the sample check refuses it before anything
  // is written.
  auto nan = MakeSample(4, 3, true, false);
  vtkBTFSample::GetBTFArray(nan)->SetComponent(15 * 12 + 2 * 4 + 1, 0, std::nan(""));
  if (Write(nan, PathOf("nan.exr"), vtkBTFSampleWriter::FLOAT32, &message) ||
    message.find("not a valid BTF sample: the sample has a non-finite value (nan) at texel "
                 "(1, 2), image 15, channel 0") == std::string::npos ||
    leftovers("nan.exr") != 0)
  {
    std::cerr << "NaN input: '" << message << "', " << leftovers("nan.exr") << " files left\n";
    ok = false;
  }

  auto big = MakeSample(4, 3, true, true);
  vtkBTFSample::GetBTFArray(big)->SetComponent(7, 2, 70000.0);
  if (Write(big, PathOf("big.exr"), vtkBTFSampleWriter::HALF, &message, &code) ||
    code != vtkErrorCode::UnknownError ||
    message.find("image 0, texel (3, 1), channel 2 has the value 70000, which overflows a half") ==
      std::string::npos ||
    leftovers("big.exr") != 0)
  {
    std::cerr << "half overflow: '" << message << "'\n";
    ok = false;
  }
  // The same sample is fine in float32.
  if (!Write(big, PathOf("big.exr"), vtkBTFSampleWriter::FLOAT32, &message, &code) ||
    code != vtkErrorCode::NoError)
  {
    std::cerr << "float32 write of 70000 failed: " << message << "\n";
    ok = false;
  }

  // A failed write leaves an older file of the same name as it was.
  const std::string before = Bytes(PathOf("big.exr"));
  if (Write(nan, PathOf("big.exr"), vtkBTFSampleWriter::FLOAT32, &message) ||
    Bytes(PathOf("big.exr")) != before || leftovers("big.exr") != 1)
  {
    std::cerr << "a failed write changed the existing file\n";
    ok = false;
  }

  const fs::path hostile = WorkDir / "hostile";
  fs::create_directories(hostile);
  ok &= btfiotest::WriterResistsHostileFiles(hostile,
    [&](const std::string& file, std::string* what, unsigned long* error)
    { return Write(sample, file, vtkBTFSampleWriter::FLOAT32, what, error); });

  vtkNew<vtkBTFSampleWriter> writer;
  vtkNew<vtkTest::ErrorObserver> errors;
  writer->AddObserver(vtkCommand::ErrorEvent, errors);
  writer->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
  writer->SetInputData(sample);
  if (writer->Write() || errors->GetErrorMessage().find("no FileName") == std::string::npos ||
    writer->GetErrorCode() != vtkErrorCode::NoFileNameError)
  {
    std::cerr << "no file name: '" << errors->GetErrorMessage() << "'\n";
    ok = false;
  }
  return ok;
}

// The checks the readers rely on before and after reading: sizes in 64
// bits (2^31 - 1 squared texels overflowed int and crashed a reader) and
// finite values.
bool TestSampleChecks()
{
  bool ok = true;
  auto sample = MakeSample(3, 2, true, false);
  const std::string overflow = vtkBTFSample::CheckSize(INT_MAX, INT_MAX, 2);
  const std::string tooLarge = vtkBTFSample::CheckSize(1 << 20, 1 << 20, 1 << 10);
  if (overflow !=
      "a sample of 2147483647 x 2147483647 x 2 texels has more values than a VTK "
      "array holds" ||
    tooLarge.find("a sample of 1048576 x 1048576 x 1024 texels needs 13510798882111488 bytes, "
                  "more than this machine's") != 0 ||
    vtkBTFSample::CheckSize(0, 1, 1) != "a sample of 0 x 1 x 1 texels is empty" ||
    !vtkBTFSample::CheckSize(3, 2, 16).empty())
  {
    std::cerr << "CheckSize: '" << overflow << "', '" << tooLarge << "'\n";
    ok = false;
  }
  if (vtkBTFSample::Allocate(sample, INT_MAX, INT_MAX, 2) ||
    vtkBTFSample::Allocate(sample, 1 << 20, 1 << 20, 1 << 10) || sample->GetDimensions()[0] != 3 ||
    !vtkBTFSample::Validate(sample).empty())
  {
    std::cerr << "Allocate accepted an impossible size or changed the sample\n";
    ok = false;
  }
  vtkBTFSample::GetBTFArray(sample)->SetComponent(7 * 6 + 1 * 3 + 2, 1, HUGE_VAL);
  const std::string infinite = vtkBTFSample::Validate(sample);
  if (infinite != "the sample has a non-finite value (inf) at texel (2, 1), image 7, channel 1")
  {
    std::cerr << "Validate on an infinite value: '" << infinite << "'\n";
    ok = false;
  }
  return ok;
}
}

int TestBTFSampleFile(int argc, char* argv[])
{
  WorkDir = btfiotest::WorkFolder("TestBTFSampleFile", argc, argv);
  if (WorkDir.empty())
  {
    return EXIT_FAILURE;
  }

  bool ok = TestSampleChecks();
  ok &= TestRoundTrips();
  ok &= TestBadFiles();
  ok &= TestWriterFailures();
  // Two ZIP blocks of 16 scanlines (3 x 2 x 16): every prefix in float32,
  // every 7th in half; and a file of 16 x 16 x 16 texels, every 97th prefix.
  ok &= TestTruncations(MakeSample(3, 2, true, false), vtkBTFSampleWriter::FLOAT32, "tiny.exr", 1);
  ok &= TestTruncations(MakeSample(3, 2, true, true), vtkBTFSampleWriter::HALF, "tiny-half.exr", 7);
  ok &=
    TestTruncations(MakeSample(16, 16, true, false), vtkBTFSampleWriter::FLOAT32, "big.exr", 97);

  fs::remove_all(WorkDir);
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
