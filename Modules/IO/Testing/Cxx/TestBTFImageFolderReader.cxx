// vtkBTFImageFolderReader on folders of tiny images written here with
// OpenImageIO: exact sRGB decoding of 8- and 16-bit images, grey and alpha
// handling, linear float and half EXR, the angle names, the image order, the
// orientation, and each kind of bad folder.
#include "BTFIOTestUtilities.h"
#include "vtkBTFImageFolderReader.h"
#include "vtkBTFSample.h"
#include "vtkBTFSampleWriter.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkSmartPointer.h"
#include "vtkTestErrorObserver.h"

#include <OpenImageIO/imageio.h>
#include <half.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <sys/stat.h>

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

const int W = 4, H = 3;

// The sRGB transfer function (IEC 61966-2-1), value c in [0, 1].
double SRGB(double c)
{
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

std::string Folder(const std::string& name)
{
  const fs::path dir = WorkDir / name;
  fs::create_directories(dir);
  return dir.string();
}

bool WriteImage(const std::string& path, int w, int h, int channels, OIIO::TypeDesc type,
  const void* data, bool unassociatedAlpha = false)
{
  auto out = OIIO::ImageOutput::create(path);
  OIIO::ImageSpec spec(w, h, channels, type);
  if (unassociatedAlpha)
  {
    spec.attribute("oiio:UnassociatedAlpha", 1);
  }
  if (!out || !out->open(path, spec) || !out->write_image(type, data) || !out->close())
  {
    std::cerr << "cannot write " << path << ": " << OIIO::geterror() << "\n";
    return false;
  }
  btfiotest::KeepSeed("image_folder", path);
  return true;
}

// 8-bit value of picture row `row` (0 = top), column x, channel c, image k.
int Value8(int k, int x, int row, int c)
{
  return (37 * k + 11 * x + 53 * row + 89 * c) % 256;
}

int Value16(int k, int x, int row, int c)
{
  return ((37 * k + 1111 * x + 5353 * row + 8989 * c) * 7) % 65536;
}

template <typename T>
std::vector<T> Pixels(int k, int channels, int (*value)(int, int, int, int), int alpha)
{
  std::vector<T> data;
  for (int row = 0; row < H; ++row)
  {
    for (int x = 0; x < W; ++x)
    {
      for (int c = 0; c < channels; ++c)
      {
        data.push_back(static_cast<T>(c == 3 ? alpha : value(k, x, row, c)));
      }
    }
  }
  return data;
}

struct Result
{
  bool Failed = false;
  std::string Message;
  vtkSmartPointer<vtkImageData> Output;
  int Ignored = 0;
};

Result Read(const std::string& dir, double scale = 1.0, bool allPairs = true)
{
  vtkNew<vtkBTFImageFolderReader> reader;
  vtkNew<vtkTest::ErrorObserver> errors;
  reader->AddObserver(vtkCommand::ErrorEvent, errors);
  reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
  if (!dir.empty())
  {
    reader->SetDirectoryName(dir.c_str());
  }
  reader->SetScale(scale);
  reader->SetRequireAllPairs(allPairs);
  reader->Update();
  Result result;
  result.Failed = errors->GetError();
  result.Message = errors->GetErrorMessage();
  result.Output = reader->GetOutput();
  result.Ignored = reader->GetNumberOfIgnoredFiles();
  return result;
}

bool ExpectFailure(const std::string& dir, const std::string& fragment, const char* what)
{
  const Result result = Read(dir);
  if (!result.Failed || result.Message.find("'" + dir + "'") == std::string::npos ||
    result.Message.find(fragment) == std::string::npos || result.Output->GetNumberOfPoints() != 0)
  {
    std::cerr << what << ": expected an error naming the folder with '" << fragment << "', got '"
              << result.Message << "'\n";
    return false;
  }
  return true;
}

bool Near(const double* a, double x, double y, double z, double tolerance)
{
  return std::abs(a[0] - x) <= tolerance && std::abs(a[1] - y) <= tolerance &&
    std::abs(a[2] - z) <= tolerance;
}

bool TestSRGBFolder()
{
  const std::string dir = Folder("srgb");
  bool ok = true;
  // Sorted by (theta_l, phi_l, theta_v, phi_v), these are images 0 to 3.
  ok &= WriteImage(dir + "/tl0_pl0_tv15_pv0.png", W, H, 3, OIIO::TypeDesc::UINT8,
    Pixels<uint8_t>(0, 3, Value8, 0).data());
  ok &= WriteImage(dir + "/tl0_pl0_tv30_pv60.5.png", W, H, 1, OIIO::TypeDesc::UINT8,
    Pixels<uint8_t>(1, 1, Value8, 0).data());
  ok &= WriteImage(dir + "/meas_tl045_pl090_tv015_pv000_v2.png", W, H, 4, OIIO::TypeDesc::UINT8,
    Pixels<uint8_t>(2, 4, Value8, 100).data(), true);
  ok &= WriteImage(dir + "/tl45_pl90_tv30_pv60.5.png", W, H, 3, OIIO::TypeDesc::UINT16,
    Pixels<uint16_t>(3, 3, Value16, 0).data());
  // Ignored: other names, a hidden file, a directory.
  std::ofstream(dir + "/readme.txt") << "not an image\n";
  std::ofstream(dir + "/tl1_pl2.png") << "half a name\n";
  std::ofstream(dir + "/.tl0_pl0_tv0_pv0.png") << "hidden\n";
  fs::create_directories(dir + "/tl5_pl0_tv5_pv0.d");
  if (!ok)
  {
    return false;
  }

  for (double scale : { 1.0, 0.5 })
  {
    const Result result = Read(dir, scale);
    int dims[3];
    result.Output->GetDimensions(dims);
    if (result.Failed || dims[0] != W || dims[1] != H || dims[2] != 4 || result.Ignored != 4 ||
      !vtkBTFSample::Validate(result.Output).empty())
    {
      std::cerr << "srgb folder: " << result.Message << ", dims " << dims[0] << " x " << dims[1]
                << " x " << dims[2] << ", " << result.Ignored << " ignored\n";
      return false;
    }
    const float* v = vtkBTFSample::GetBTFArray(result.Output)->GetPointer(0);
    for (int k = 0; k < 4; ++k)
    {
      for (int y = 0; y < H; ++y)
      {
        for (int x = 0; x < W; ++x)
        {
          const int row = H - 1 - y; // picture row 0 is the top
          for (int c = 0; c < 3; ++c)
          {
            double expected;
            switch (k)
            {
              case 0:
                expected = SRGB(Value8(0, x, row, c) / 255.0);
                break;
              case 1: // grey, replicated
                expected = SRGB(Value8(1, x, row, 0) / 255.0);
                break;
              case 2: // alpha dropped, colour as stored
                expected = SRGB(Value8(2, x, row, c) / 255.0);
                break;
              default:
                expected = SRGB(Value16(3, x, row, c) / 65535.0);
            }
            const float want = static_cast<float>(expected * scale);
            const float got = v[3 * ((static_cast<size_t>(k) * H + y) * W + x) + c];
            if (got != want)
            {
              std::cerr << "image " << k << " texel (" << x << ", " << y << ") channel " << c
                        << " scale " << scale << ": " << got << ", expected " << want << "\n";
              ok = false;
            }
          }
        }
      }
    }
  }

  vtkNew<vtkBTFImageFolderReader> reader;
  reader->SetDirectoryName(dir.c_str());
  reader->Update();
  vtkImageData* out = reader->GetOutput();
  const char* order[4] = { "tl0_pl0_tv15_pv0.png", "tl0_pl0_tv30_pv60.5.png",
    "meas_tl045_pl090_tv015_pv000_v2.png", "tl45_pl90_tv30_pv60.5.png" };
  for (int k = 0; k < 4; ++k)
  {
    if (!reader->GetImageFileName(k) ||
      fs::path(reader->GetImageFileName(k)).filename() != order[k])
    {
      std::cerr << "image " << k << " is "
                << (reader->GetImageFileName(k) ? reader->GetImageFileName(k) : "none")
                << ", expected " << order[k] << "\n";
      ok = false;
    }
  }
  vtkDataArray* views = out->GetFieldData()->GetArray("ViewDirections");
  vtkDataArray* lights = out->GetFieldData()->GetArray("LightDirections");
  const double pi = 3.14159265358979323846;
  double d[3];
  views->GetTuple(0, d);
  ok &= Near(d, std::sin(pi / 12), 0.0, std::cos(pi / 12), 1e-15);
  views->GetTuple(3, d);
  const double phi = 60.5 * pi / 180.0;
  ok &= Near(d, 0.5 * std::cos(phi), 0.5 * std::sin(phi), std::sqrt(0.75), 1e-15);
  lights->GetTuple(1, d);
  ok &= Near(d, 0.0, 0.0, 1.0, 0.0);
  lights->GetTuple(2, d);
  ok &= Near(d, 0.0, std::sqrt(0.5), std::sqrt(0.5), 1e-15);
  if (!ok)
  {
    std::cerr << "srgb folder: wrong order or directions\n";
  }
  return ok;
}

// All 256 levels in one grey image, against known points of the curve.
bool TestRamp()
{
  const std::string dir = Folder("ramp");
  std::vector<uint8_t> ramp(256);
  for (int i = 0; i < 256; ++i)
  {
    ramp[i] = static_cast<uint8_t>(i);
  }
  if (!WriteImage(dir + "/tl0_pl0_tv0_pv0.png", 16, 16, 1, OIIO::TypeDesc::UINT8, ramp.data()))
  {
    return false;
  }
  const Result result = Read(dir);
  if (result.Failed)
  {
    std::cerr << "ramp: " << result.Message << "\n";
    return false;
  }
  const float* v = vtkBTFSample::GetBTFArray(result.Output)->GetPointer(0);
  auto level = [&](int i) { return v[3 * ((15 - i / 16) * 16 + i % 16)]; };
  bool ok = level(0) == 0.0f && level(255) == 1.0f &&
    level(10) == static_cast<float>(10.0 / 255.0 / 12.92) &&
    std::abs(level(128) - 0.21586050011389926) < 1e-7 &&
    std::abs(level(188) - 0.5028864580325687) < 1e-7;
  for (int i = 1; i < 256; ++i)
  {
    ok &= level(i) > level(i - 1) && level(i) == static_cast<float>(SRGB(i / 255.0));
  }
  if (!ok)
  {
    std::cerr << "ramp: levels 10, 128, 188 decode to " << level(10) << " " << level(128) << " "
              << level(188) << "\n";
  }
  return ok;
}

bool TestEXRFolder()
{
  const std::string dir = Folder("exr");
  std::vector<float> values(3 * W * H);
  for (size_t i = 0; i < values.size(); ++i)
  {
    values[i] = static_cast<float>(i) * 0.37f - 2.0f; // negative, above 1, not sRGB
  }
  values[5] = 1e-30f;
  values[6] = 1234.5f;
  std::vector<half> halves(values.begin(), values.end());
  bool ok =
    WriteImage(dir + "/tl0_pl0_tv10_pv20.exr", W, H, 3, OIIO::TypeDesc::FLOAT, values.data());
  ok &= WriteImage(dir + "/tl60_pl180_tv10_pv20.exr", W, H, 3, OIIO::TypeDesc::HALF, halves.data());
  const Result result = Read(dir);
  if (!ok || result.Failed || result.Output->GetDimensions()[2] != 2)
  {
    std::cerr << "exr folder: " << result.Message << "\n";
    return false;
  }
  const float* v = vtkBTFSample::GetBTFArray(result.Output)->GetPointer(0);
  for (int k = 0; k < 2; ++k)
  {
    for (int y = 0; y < H; ++y)
    {
      for (int x = 0; x < W; ++x)
      {
        for (int c = 0; c < 3; ++c)
        {
          const size_t src = 3 * (static_cast<size_t>(H - 1 - y) * W + x) + c;
          const float want = k == 0 ? values[src] : static_cast<float>(halves[src]);
          if (v[3 * ((static_cast<size_t>(k) * H + y) * W + x) + c] != want)
          {
            std::cerr << "exr image " << k << " texel (" << x << ", " << y << ") is not linear\n";
            return false;
          }
        }
      }
    }
  }
  double light[3];
  result.Output->GetFieldData()->GetArray("LightDirections")->GetTuple(1, light);
  // theta 60, phi 180: (-sin 60, sin 60 * sin 180 ~ 0, cos 60).
  return Near(light, -std::sqrt(0.75), 0.0, 0.5, 1e-15);
}

bool TestBadFolders()
{
  bool ok = true;
  std::vector<uint8_t> grey(W * H, 128), wide((W + 1) * H, 128);

  const std::string missing = Folder("missing");
  for (const char* name :
    { "tl0_pl0_tv15_pv0.png", "tl0_pl0_tv30_pv0.png", "tl45_pl90_tv15_pv0.png" })
  {
    ok &= WriteImage(missing + "/" + name, W, H, 1, OIIO::TypeDesc::UINT8, grey.data());
  }
  ok &= ExpectFailure(missing,
    "no image for the light (theta 45, phi 90) and the view (theta 30, phi 0)", "missing image");
  const Result sparse = Read(missing, 1.0, false);
  if (sparse.Failed || sparse.Output->GetDimensions()[2] != 3)
  {
    std::cerr << "a sparse set with RequireAllPairs off: " << sparse.Message << "\n";
    ok = false;
  }

  const std::string sizes = Folder("sizes");
  ok &= WriteImage(sizes + "/tl0_pl0_tv0_pv0.png", W, H, 1, OIIO::TypeDesc::UINT8, grey.data());
  ok &=
    WriteImage(sizes + "/tl0_pl0_tv10_pv0.png", W + 1, H, 1, OIIO::TypeDesc::UINT8, wide.data());
  ok &= ExpectFailure(sizes,
    "image '" + sizes + "/tl0_pl0_tv10_pv0.png' is 5 x 3, but '" + sizes +
      "/tl0_pl0_tv0_pv0.png' is 4 x 3",
    "mismatched size");

  const std::string dups = Folder("dups");
  ok &= WriteImage(dups + "/tl15_pl0_tv30_pv60.png", W, H, 1, OIIO::TypeDesc::UINT8, grey.data());
  ok &=
    WriteImage(dups + "/tl015_pl000_tv030_pv060.png", W, H, 1, OIIO::TypeDesc::UINT8, grey.data());
  ok &= ExpectFailure(dups, "have the same four angles", "duplicate angles");

  const std::string horizon = Folder("horizon");
  ok &= WriteImage(horizon + "/tl95_pl0_tv0_pv0.png", W, H, 1, OIIO::TypeDesc::UINT8, grey.data());
  ok &= ExpectFailure(horizon, "theta = 95 degrees, outside [0, 90]", "below the horizon");

  const std::string broken = Folder("broken");
  std::ofstream(broken + "/tl0_pl0_tv0_pv0.png") << "not a PNG\n";
  ok &=
    ExpectFailure(broken, "image '" + broken + "/tl0_pl0_tv0_pv0.png' cannot be read", "broken");

  // A PNG cut inside its pixels is refused before libpng reads past its end
  // (OpenImageIO's read callback leaks its message then), and one cut
  // between chunks too: the walk needs IEND.
  const std::string cut = Folder("cut");
  ok &= WriteImage(cut + "/tl0_pl0_tv0_pv0.png", W, H, 1, OIIO::TypeDesc::UINT8, grey.data());
  const std::string whole = btfiotest::Bytes(cut + "/tl0_pl0_tv0_pv0.png");
  btfiotest::Save(cut + "/tl0_pl0_tv0_pv0.png", whole.substr(0, whole.size() - 20));
  ok &= ExpectFailure(cut, "' cannot be read: truncated: the chunk at offset ", "cut PNG");
  btfiotest::Save(cut + "/tl0_pl0_tv0_pv0.png", whole.substr(0, whole.size() - 12));
  ok &= ExpectFailure(cut, "which ends before its IEND chunk", "PNG without IEND");

  const std::string nan = Folder("nan");
  std::vector<float> values(3 * W * H, 0.25f);
  values[3 * 1 + 2] = std::numeric_limits<float>::quiet_NaN(); // picture row 0, x 1, B
  ok &= WriteImage(nan + "/tl0_pl0_tv0_pv0.exr", W, H, 3, OIIO::TypeDesc::FLOAT, values.data());
  ok &= ExpectFailure(nan, "texel (1, 2), channel 2 has the value nan", "NaN");

  ok &= ExpectFailure((WorkDir / "no-such-folder").string(), "does not exist", "missing folder");
  ok &= ExpectFailure(Folder("empty"), "no file is named like", "empty folder");
  ok &= ExpectFailure(missing + "/tl0_pl0_tv15_pv0.png", "not a directory", "a file");
  const Result unset = Read("");
  if (!unset.Failed || unset.Message.find("no DirectoryName") == std::string::npos)
  {
    std::cerr << "no DirectoryName: '" << unset.Message << "'\n";
    ok = false;
  }
  return ok;
}

std::string LittleEndian(uint32_t v, int bytes)
{
  std::string out;
  for (int b = 0; b < bytes; ++b)
  {
    out.push_back(static_cast<char>((v >> (8 * b)) & 0xff));
  }
  return out;
}

std::string BigEndian32(uint32_t v)
{
  const std::string bytes = LittleEndian(v, 4);
  return std::string(bytes.rbegin(), bytes.rend());
}

// A PNG chunk: length, type, data and the CRC-32 of type and data.
std::string PNGChunk(const std::string& type, const std::string& data)
{
  const std::string body = type + data;
  uint32_t crc = 0xffffffffu;
  for (unsigned char byte : body)
  {
    crc ^= byte;
    for (int k = 0; k < 8; ++k)
    {
      crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
    }
  }
  return BigEndian32(static_cast<uint32_t>(data.size())) + body + BigEndian32(~crc);
}

// Tiny images whose headers claim huge sizes, found to crash the reader (a
// sample size overflowing int) or to abort it (std::bad_alloc from
// gigabytes asked for before any pixel is read): each is refused from its
// header, before anything is allocated, with a message.
bool TestHostileImages()
{
  bool ok = true;
  std::string ppm = "P6\n2147483647 2147483647\n255\n";
  ppm.resize(93, '\0');
  std::string hdr = "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 2147483647 +X 2147483647\n";
  hdr.resize(93, '\0');
  // 12,845,060 x -1 (top-down) pixels of 24 bits, 5 bytes of them.
  std::string bmp = "BM" + LittleEndian(59, 4) + LittleEndian(0, 4) + LittleEndian(54, 4) +
    LittleEndian(40, 4) + LittleEndian(12845060, 4) + LittleEndian(0xffffffffu, 4) +
    LittleEndian(1, 2) + LittleEndian(24, 2) + LittleEndian(0, 4) + LittleEndian(0, 4) +
    LittleEndian(2835, 4) + LittleEndian(2835, 4) + LittleEndian(0, 4) + LittleEndian(0, 4);
  bmp.resize(59, '\0');
  // 30000 x 30000 RGB, an empty zlib stream of pixels.
  const std::string ihdr =
    BigEndian32(30000) + BigEndian32(30000) + std::string("\x08\x02\x00\x00\x00", 5);
  const std::string png = "\x89PNG\r\n\x1a\n" + PNGChunk("IHDR", ihdr) +
    PNGChunk("IDAT", std::string("\x78\x9c\x03\x00\x00\x00\x00\x01", 8)) +
    PNGChunk("IEND", std::string());
  const std::pair<const char*, const std::string*> cases[] = { { "ppm", &ppm }, { "hdr", &hdr },
    { "bmp", &bmp }, { "png", &png } };
  for (const auto& item : cases)
  {
    const std::string dir = Folder(std::string("hostile-") + item.first);
    const std::string file = dir + "/tl0_pl0_tv0_pv0." + item.first;
    std::ofstream(file, std::ios::binary) << *item.second;
    btfiotest::KeepSeed("image_folder", file);
    ok &= ExpectFailure(dir, "image '" + file + "' is ", item.first);
    ok &= ExpectFailure(dir, "the header is damaged", item.first);
  }

  // An OpenEXR image whose data window claims 2^30 x 2^30 pixels: OpenEXR
  // would allocate its offset table from the header alone.
  const std::string exr = Folder("hostile-exr");
  std::vector<float> small(3 * W * H, 0.5f);
  ok &= WriteImage(exr + "/tl0_pl0_tv0_pv0.exr", W, H, 3, OIIO::TypeDesc::FLOAT, small.data());
  std::string exrBytes = btfiotest::Bytes(exr + "/tl0_pl0_tv0_pv0.exr");
  const size_t windowAt = btfiotest::ValueOffset(exrBytes, "dataWindow", "box2i");
  if (windowAt == std::string::npos)
  {
    std::cerr << "cannot find the data window to patch\n";
    return false;
  }
  btfiotest::PutInt(exrBytes, windowAt + 8, 1 << 30);
  btfiotest::PutInt(exrBytes, windowAt + 12, 1 << 30);
  btfiotest::Save(exr + "/tl0_pl0_tv0_pv0.exr", exrBytes);
  btfiotest::KeepSeed("image_folder", exr + "/tl0_pl0_tv0_pv0.exr");
  ok &= ExpectFailure(exr, "claims more pixels than the file's", "exr");
  ok &= ExpectFailure(exr, "the header is damaged", "exr");
  // A display window of 1 byte: OpenEXR reads 16, then the next attribute
  // from the wrong place (a fuzzed image asked for 1.9 GB that way).
  ok &= WriteImage(exr + "/tl0_pl0_tv0_pv0.exr", W, H, 3, OIIO::TypeDesc::FLOAT, small.data());
  exrBytes = btfiotest::Bytes(exr + "/tl0_pl0_tv0_pv0.exr");
  btfiotest::PutInt(exrBytes, btfiotest::ValueOffset(exrBytes, "displayWindow", "box2i") - 4, 1);
  btfiotest::Save(exr + "/tl0_pl0_tv0_pv0.exr", exrBytes);
  btfiotest::KeepSeed("image_folder", exr + "/tl0_pl0_tv0_pv0.exr");
  ok &= ExpectFailure(exr, "attribute 'displayWindow' of type box2i has 1 bytes, not 16", "exr");

  // A FIFO named like an image is not a file to read (opening it would
  // wait for a writer forever).
  const std::string fifo = Folder("fifo");
  if (mkfifo((fifo + "/tl0_pl0_tv0_pv0.png").c_str(), 0600) != 0)
  {
    std::cerr << "cannot make a FIFO\n";
    return false;
  }
  const Result onlyFIFO = Read(fifo);
  if (!onlyFIFO.Failed || onlyFIFO.Ignored != 1 ||
    onlyFIFO.Message.find("no file is named like") == std::string::npos)
  {
    std::cerr << "a FIFO: '" << onlyFIFO.Message << "', " << onlyFIFO.Ignored << " ignored\n";
    ok = false;
  }

  std::vector<uint8_t> grey(W * H, 128);
  const std::string scaled = Folder("scaled");
  ok &= WriteImage(scaled + "/tl0_pl0_tv0_pv0.png", W, H, 1, OIIO::TypeDesc::UINT8, grey.data());
  for (double scale : { std::numeric_limits<double>::quiet_NaN(), HUGE_VAL })
  {
    const Result bad = Read(scaled, scale);
    if (!bad.Failed || bad.Message.find("which is not finite") == std::string::npos)
    {
      std::cerr << "Scale " << scale << ": '" << bad.Message << "'\n";
      ok = false;
    }
  }
  return ok;
}
// CanReadFile looks at the folder and at its first image's content: a
// folder of PNG images is accepted; a file, a missing or empty folder, one
// with no image names, one with two images of the same angles, one whose
// first image is garbage or truncated in its header, and one holding only a FIFO named like an
// image (without waiting) are not, nor a vtkbtf sample file.
bool TestCanReadFile()
{
  bool ok = true;
  std::vector<uint8_t> grey(W * H, 128);
  const std::string good = Folder("canread-good");
  ok &= WriteImage(good + "/tl0_pl0_tv0_pv0.png", W, H, 1, OIIO::TypeDesc::UINT8, grey.data());
  ok &= WriteImage(good + "/tl0_pl0_tv30_pv0.png", W, H, 1, OIIO::TypeDesc::UINT8, grey.data());
  const std::string png = btfiotest::Bytes(good + "/tl0_pl0_tv0_pv0.png");

  const std::string garbage = Folder("canread-garbage");
  btfiotest::Save(garbage + "/tl0_pl0_tv0_pv0.png", std::string(100, 'x'));
  // The first image in the output's order is the damaged one.
  const std::string truncated = Folder("canread-truncated");
  btfiotest::Save(truncated + "/tl0_pl0_tv0_pv0.png", png.substr(0, 30));
  ok &=
    WriteImage(truncated + "/tl0_pl0_tv30_pv0.png", W, H, 1, OIIO::TypeDesc::UINT8, grey.data());
  const std::string duplicates = Folder("canread-duplicates");
  btfiotest::Save(duplicates + "/tl0_pl0_tv30_pv0.png", png);
  btfiotest::Save(duplicates + "/tl00_pl0_tv30_pv0.png", png);
  const std::string unnamed = Folder("canread-unnamed");
  btfiotest::Save(unnamed + "/picture.png", png);
  const std::string fifo = Folder("canread-fifo");
  if (mkfifo((fifo + "/tl0_pl0_tv0_pv0.png").c_str(), 0600) != 0)
  {
    std::cerr << "cannot make a FIFO\n";
    return false;
  }
  // A sample file (an OpenEXR image), as a file: the reader takes folders.
  vtkNew<vtkBTFImageFolderReader> source;
  source->SetDirectoryName(good.c_str());
  const std::string sampleFile = (WorkDir / "canread-sample.exr").string();
  vtkNew<vtkBTFSampleWriter> writer;
  writer->SetInputConnection(source->GetOutputPort());
  writer->SetFileName(sampleFile.c_str());
  if (!writer->Write())
  {
    std::cerr << "cannot write a sample file of the good folder\n";
    return false;
  }

  struct Case
  {
    std::string Name;
    int Expected;
    const char* What;
  };
  const Case cases[] = { { good, 1, "a folder of PNG images" },
    { good + "/tl0_pl0_tv0_pv0.png", 0, "an image file" },
    { (WorkDir / "canread-missing").string(), 0, "a missing folder" },
    { Folder("canread-empty"), 0, "an empty folder" }, { garbage, 0, "a garbage image" },
    { truncated, 0, "an image truncated in its header" },
    { unnamed, 0, "a folder without image names" },
    { duplicates, 0, "two images with the same angles" }, { fifo, 0, "a FIFO named like an image" },
    { sampleFile, 0, "a vtkbtf sample file" }, { "", 0, "an empty name" } };
  for (const Case& c : cases)
  {
    vtkNew<vtkBTFImageFolderReader> reader;
    if (reader->CanReadFile(c.Name.c_str()) != c.Expected)
    {
      std::cerr << "CanReadFile on " << c.What << " is not " << c.Expected << "\n";
      ok = false;
    }
  }
  vtkNew<vtkBTFImageFolderReader> reader;
  if (reader->CanReadFile(nullptr) || std::string(reader->GetFileExtensions()) != "" ||
    std::string(reader->GetDescriptiveName()).find("image folder") == std::string::npos)
  {
    std::cerr << "CanReadFile(nullptr), GetFileExtensions or GetDescriptiveName is wrong\n";
    ok = false;
  }
  return ok;
}
}

int TestBTFImageFolderReader(int argc, char* argv[])
{
  WorkDir = btfiotest::WorkFolder("TestBTFImageFolderReader", argc, argv);
  if (WorkDir.empty())
  {
    return EXIT_FAILURE;
  }
  bool ok = TestSRGBFolder();
  ok &= TestRamp();
  ok &= TestEXRFolder();
  ok &= TestBadFolders();
  ok &= TestHostileImages();
  ok &= TestCanReadFile();
  fs::remove_all(WorkDir);
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
