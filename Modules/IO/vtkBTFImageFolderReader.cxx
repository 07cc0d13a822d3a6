#include "vtkBTFImageFolderReader.h"

#include "vtkBTFIOUtilities.h"
#include "vtkBTFOpenEXRHelpers.h"
#include "vtkBTFSample.h"
#include "vtkBTFVocabulary.h"
#include "vtkDataObject.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <new>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <system_error>
#include <tuple>
#include <utility>
#include <vector>

vtkStandardNewMacro(vtkBTFImageFolderReader);

namespace
{
namespace fs = std::filesystem;
namespace Exr = vtkBTFOpenEXRHelpers;

struct Image
{
  std::string Path;
  double ThetaL, PhiL, ThetaV, PhiV; // degrees
  std::tuple<double, double, double, double> Key() const
  {
    return std::make_tuple(this->ThetaL, this->PhiL, this->ThetaV, this->PhiV);
  }
};

void Direction(double thetaDegrees, double phiDegrees, double d[3])
{
  const double toRadians = vtkMath::Pi() / 180.0;
  const double theta = thetaDegrees * toRadians, phi = phiDegrees * toRadians;
  d[0] = std::sin(theta) * std::cos(phi);
  d[1] = std::sin(theta) * std::sin(phi);
  d[2] = std::cos(theta);
}

std::string Angles(double theta, double phi)
{
  std::ostringstream s;
  s << "(theta " << theta << ", phi " << phi << ")";
  return s.str();
}

std::string OIIOError(const OIIO::ImageInput* in)
{
  std::string message = in ? in->geterror() : std::string();
  const std::string global = OIIO::geterror();
  if (message.empty())
  {
    message = global;
  }
  return message.empty() ? std::string("unknown OpenImageIO error") : message;
}

// Open path with the OpenImageIO format its extension names, and no other:
// a file is never handed to a decoder it was not named for (OpenImageIO's
// own open would try every format on a file that fails its extension's).
// Colour as stored: OpenImageIO would otherwise premultiply an unassociated
// alpha (PNG, TIFF) into it.
std::unique_ptr<OIIO::ImageInput> OpenImage(const std::string& path, std::string& error)
{
  const std::string extension = fs::path(path).extension().string();
  std::unique_ptr<OIIO::ImageInput> in =
    extension.size() > 1 ? OIIO::ImageInput::create(extension.substr(1)) : nullptr;
  if (!in)
  {
    OIIO::geterror(); // clear the message of the failed create
    error = "OpenImageIO has no reader for the extension '" + extension + "'";
    return nullptr;
  }
  OIIO::ImageSpec config, spec;
  config.attribute("oiio:UnassociatedAlpha", 1);
  if (!in->open(path, spec, config))
  {
    error = OIIOError(in.get());
    return nullptr;
  }
  return in;
}

// A PNG file's chunks, walked from the signature to IEND: each must fit in
// the file. libpng reads them through OpenImageIO's read callback, whose
// error path (a read past the end of the file) leaks its message in
// OpenImageIO 2.4 (scripts/lsan.supp); a truncated PNG is refused here, so
// libpng never reads past the end. "" or the problem.
std::string CheckPNGChunks(const std::string& path)
{
  vtkBTFIOUtilities::FilePointer file;
  uint64_t size = 0;
  const std::string problem = vtkBTFIOUtilities::OpenRegularFile(path, file, size);
  if (!problem.empty())
  {
    return problem;
  }
  static const unsigned char signature[8] = { 0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n' };
  unsigned char bytes[8];
  if (std::fread(bytes, 1, 8, file.get()) != 8 || std::memcmp(bytes, signature, 8) != 0)
  {
    return "it does not start with the PNG signature";
  }
  for (uint64_t at = 8;;)
  {
    if (size - at < 12 || std::fread(bytes, 1, 8, file.get()) != 8)
    {
      return "truncated: the chunk at offset " + std::to_string(at) +
        " does not fit in the file, which ends before its IEND chunk";
    }
    const uint64_t length = (uint64_t{ bytes[0] } << 24) | (uint64_t{ bytes[1] } << 16) |
      (uint64_t{ bytes[2] } << 8) | uint64_t{ bytes[3] };
    if (length > size - at - 12)
    {
      return "truncated: the chunk at offset " + std::to_string(at) + " claims " +
        std::to_string(length) + " bytes, more than the file holds";
    }
    if (std::memcmp(bytes + 4, "IEND", 4) == 0)
    {
      return std::string();
    }
    at += 12 + length;
    if (::fseeko(file.get(), static_cast<off_t>(at), SEEK_SET) != 0)
    {
      return "cannot seek to offset " + std::to_string(at);
    }
  }
}

// Open image path (a regular file: a FIFO swapped in would block OpenImageIO)
// and check its header before any pixel is read: a 2D image of at least one
// channel, of width x height pixels like image first (any size if width is
// 0), whose pixels its file can hold. Gives the open image or returns the
// problem.
std::string OpenChecked(const std::string& path, int width, int height, const std::string& first,
  std::unique_ptr<OIIO::ImageInput>& in)
{
  // OpenEXR allocates what a header asks for: its sizes are checked first.
  Exr::InputStream stream(path);
  std::string extension = fs::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  std::string problem = Exr::OpenAndParse(stream,
    [&]
    {
      return extension == ".exr"
        ? Exr::CheckForeignHeader(stream, vtkBTFIOUtilities::MaximumCompressionRatio)
        : std::string();
    });
  const uint64_t fileSize = stream.Size();
  if (problem.empty() && extension == ".png")
  {
    problem = CheckPNGChunks(path);
  }
  if (!problem.empty())
  {
    return "image '" + path + "' cannot be read: " + problem;
  }
  in = OpenImage(path, problem);
  if (!in)
  {
    return "image '" + path + "' cannot be read: " + problem;
  }
  const OIIO::ImageSpec& spec = in->spec();
  std::ostringstream msg;
  msg << "image '" << path << "' is " << spec.width << " x " << spec.height;
  if (spec.depth != 1)
  {
    msg << " x " << spec.depth;
  }
  if (spec.width < 1 || spec.height < 1 || spec.depth != 1)
  {
    msg << " pixels, not a picture";
    return msg.str();
  }
  if (width > 0 && (spec.width != width || spec.height != height))
  {
    msg << ", but '" << first << "' is " << width << " x " << height;
    return msg.str();
  }
  if (spec.nchannels < 1)
  {
    return "image '" + path + "' has no channels";
  }
  if (spec.deep)
  {
    return "image '" + path + "' is a deep image (several samples a pixel), not a picture";
  }
  // In 64 bits: the header's sizes may be anything up to 2^31 - 1 each.
  const double pixelBytes = static_cast<double>(spec.width) * static_cast<double>(spec.height) *
    static_cast<double>(spec.pixel_bytes(true));
  if (pixelBytes > vtkBTFIOUtilities::MaximumCompressionRatio * static_cast<double>(fileSize))
  {
    msg << " pixels of " << spec.nchannels << " channels (" << pixelBytes << " bytes), more than "
        << vtkBTFIOUtilities::MaximumCompressionRatio << " times its " << fileSize
        << " bytes: the header is damaged";
    return msg.str();
  }
  return std::string();
}

// The files of folder dir named like images, in the output's order (sorted
// by their angles), counting the others in ignored; "" or the problem (two
// images with the same four angles are one).
std::string ListImages(const std::string& dir, std::vector<Image>& images, int& ignored)
{
  images.clear();
  ignored = 0;
  if (dir.empty())
  {
    return "no DirectoryName is set";
  }
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
  {
    return fs::exists(dir, ec) ? "it is not a directory" : "the directory does not exist";
  }

  static const std::regex pattern("tl(-?[0-9]+(?:\\.[0-9]+)?)_pl(-?[0-9]+(?:\\.[0-9]+)?)"
                                  "_tv(-?[0-9]+(?:\\.[0-9]+)?)_pv(-?[0-9]+(?:\\.[0-9]+)?)");
  fs::directory_iterator it(dir, ec), end;
  if (ec)
  {
    return "the directory cannot be listed (" + ec.message() + ")";
  }
  for (; it != end; it.increment(ec))
  {
    if (ec)
    {
      return "the directory cannot be listed (" + ec.message() + ")";
    }
    const fs::path& path = it->path();
    const std::string fileName = path.filename().string();
    const std::string stem = path.stem().string();
    std::smatch match;
    if (fileName.empty() || fileName[0] == '.' || !it->is_regular_file(ec) ||
      !std::regex_search(stem, match, pattern))
    {
      ++ignored;
      continue;
    }
    Image image;
    image.Path = path.string();
    // from_chars, unlike strtod, ignores the locale's decimal separator.
    double* angles[4] = { &image.ThetaL, &image.PhiL, &image.ThetaV, &image.PhiV };
    for (int a = 0; a < 4; ++a)
    {
      const std::string text = match[a + 1].str();
      std::from_chars(text.data(), text.data() + text.size(), *angles[a]);
    }
    for (double theta : { image.ThetaL, image.ThetaV })
    {
      if (!(theta >= 0.0 && theta <= 90.0))
      {
        std::ostringstream msg;
        msg << "image '" << image.Path << "' has the tilt theta = " << theta
            << " degrees, outside [0, 90] (below the horizon)";
        return msg.str();
      }
    }
    images.push_back(image);
  }
  if (images.empty())
  {
    return "no file is named like tl<theta>_pl<phi>_tv<theta>_pv<phi> (angles in degrees)";
  }
  std::sort(
    images.begin(), images.end(), [](const Image& a, const Image& b) { return a.Key() < b.Key(); });
  for (size_t k = 1; k < images.size(); ++k)
  {
    if (images[k].Key() == images[k - 1].Key())
    {
      return "images '" + images[k - 1].Path + "' and '" + images[k].Path +
        "' have the same four angles";
    }
  }
  return std::string();
}
}

class vtkBTFImageFolderReader::vtkInternals
{
public:
  std::vector<Image> Images;
  int Width = 0;
  int Height = 0;
};

//------------------------------------------------------------------------------
vtkBTFImageFolderReader::vtkBTFImageFolderReader()
  : Internals(new vtkInternals)
{
  this->SetNumberOfInputPorts(0);
}

//------------------------------------------------------------------------------
vtkBTFImageFolderReader::~vtkBTFImageFolderReader()
{
  this->SetDirectoryName(nullptr);
  delete this->Internals;
}

//------------------------------------------------------------------------------
int vtkBTFImageFolderReader::GetNumberOfImages() const
{
  return static_cast<int>(this->Internals->Images.size());
}

//------------------------------------------------------------------------------
const char* vtkBTFImageFolderReader::GetImageFileName(int k) const
{
  if (k < 0 || k >= this->GetNumberOfImages())
  {
    return nullptr;
  }
  return this->Internals->Images[k].Path.c_str();
}

//------------------------------------------------------------------------------
int vtkBTFImageFolderReader::CanReadFile(const char* name)
{
  try
  {
    std::vector<Image> images;
    int ignored = 0;
    std::unique_ptr<OIIO::ImageInput> in;
    return name && ListImages(name, images, ignored).empty() &&
        OpenChecked(images[0].Path, 0, 0, std::string(), in).empty()
      ? 1
      : 0;
  }
  catch (...)
  {
    return 0;
  }
}

//------------------------------------------------------------------------------
int vtkBTFImageFolderReader::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  std::vector<Image>& images = this->Internals->Images;
  images.clear();
  this->NumberOfIgnoredFiles = 0;
  const std::string dir = this->DirectoryName ? this->DirectoryName : "";
  auto fail = [&](const std::string& what)
  {
    vtkErrorMacro(<< "Cannot read image folder '" << dir << "': " << what);
    this->Internals->Images.clear();
    return 0;
  };
  const std::string listed = ListImages(dir, images, this->NumberOfIgnoredFiles);
  if (!listed.empty())
  {
    return fail(listed);
  }
  if (this->RequireAllPairs)
  {
    std::set<std::pair<double, double>> views, lights, pairsSeen;
    std::set<std::tuple<double, double, double, double>> present;
    for (const Image& image : images)
    {
      views.emplace(image.ThetaV, image.PhiV);
      lights.emplace(image.ThetaL, image.PhiL);
      present.insert(image.Key());
    }
    for (const auto& light : lights)
    {
      for (const auto& view : views)
      {
        if (!present.count(std::make_tuple(light.first, light.second, view.first, view.second)))
        {
          std::ostringstream msg;
          msg << "no image for the light " << Angles(light.first, light.second) << " and the view "
              << Angles(view.first, view.second) << ": the folder has " << images.size()
              << " images for " << lights.size() << " lights and " << views.size()
              << " views, so some are missing (turn RequireAllPairs off for a "
              << "sparse set of pairs)";
          return fail(msg.str());
        }
      }
    }
  }

  if (!std::isfinite(this->Scale))
  {
    std::ostringstream msg;
    msg << "Scale is " << this->Scale << ", which is not finite";
    return fail(msg.str());
  }
  // The size comes from the first image; every header is checked before
  // RequestData allocates the sample (and it checks them again).
  int& width = this->Internals->Width;
  int& height = this->Internals->Height;
  width = height = 0;
  for (const Image& image : images)
  {
    std::unique_ptr<OIIO::ImageInput> in;
    const std::string problem = OpenChecked(image.Path, width, height, images[0].Path, in);
    if (!problem.empty())
    {
      return fail(problem);
    }
    width = in->spec().width;
    height = in->spec().height;
    in->close();
  }
  const std::string tooLarge =
    vtkBTFSample::CheckSize(width, height, static_cast<vtkTypeInt64>(images.size()));
  if (!tooLarge.empty())
  {
    return fail(tooLarge);
  }

  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkBTFSample::SetOutputInformation(outInfo, this->Internals->Width, this->Internals->Height,
    static_cast<vtkIdType>(images.size()));
  return 1;
}

//------------------------------------------------------------------------------
int vtkBTFImageFolderReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkImageData* output = vtkImageData::GetData(outputVector);
  const std::string dir = this->DirectoryName ? this->DirectoryName : "";
  auto fail = [&](const std::string& what)
  {
    vtkErrorMacro(<< "Cannot read image folder '" << dir << "': " << what);
    if (output)
    {
      output->Initialize();
    }
    return 0;
  };
  const std::vector<Image>& images = this->Internals->Images;
  if (!output)
  {
    return fail("the output is not a vtkImageData");
  }
  if (images.empty())
  {
    return fail("no images (the information pass failed)");
  }
  const int width = this->Internals->Width, height = this->Internals->Height;
  const int m = static_cast<int>(images.size());
  try
  {
    const std::string problem = this->ReadImages(output);
    if (!problem.empty())
    {
      return fail(problem);
    }
  }
  catch (const std::bad_alloc&)
  {
    std::ostringstream msg;
    msg << "out of memory for a sample of " << width << " x " << height << " x " << m << " texels";
    return fail(msg.str());
  }

  vtkNew<vtkDoubleArray> views, lights;
  views->SetName(vtkBTFSample::VIEW_DIRECTIONS());
  lights->SetName(vtkBTFSample::LIGHT_DIRECTIONS());
  for (vtkDoubleArray* array : { views.Get(), lights.Get() })
  {
    array->SetNumberOfComponents(3);
    array->SetNumberOfTuples(m);
  }
  for (int k = 0; k < m; ++k)
  {
    double d[3];
    Direction(images[k].ThetaV, images[k].PhiV, d);
    views->SetTypedTuple(k, d);
    Direction(images[k].ThetaL, images[k].PhiL, d);
    lights->SetTypedTuple(k, d);
  }
  output->GetFieldData()->AddArray(views);
  output->GetFieldData()->AddArray(lights);
  const std::string problem = vtkBTFSample::Validate(output);
  if (!problem.empty())
  {
    return fail("the images do not make a valid BTF sample: " + problem);
  }
  return 1;
}

//------------------------------------------------------------------------------
std::string vtkBTFImageFolderReader::ReadImages(vtkImageData* output)
{
  const std::vector<Image>& images = this->Internals->Images;
  const int width = this->Internals->Width, height = this->Internals->Height;
  const int m = static_cast<int>(images.size());
  if (!vtkBTFSample::Allocate(output, width, height, m))
  {
    std::ostringstream msg;
    msg << "cannot allocate a sample of " << width << " x " << height << " x " << m << " texels";
    return msg.str();
  }
  float* btf = vtkBTFSample::GetBTFArray(output)->GetPointer(0);

  // Exact decoding tables for the two common integer depths.
  std::vector<float> table8(256), table16;
  for (int v = 0; v < 256; ++v)
  {
    table8[v] = static_cast<float>(vtkBTFVocabulary::DecodeSRGB(v / 255.0) * this->Scale);
  }

  const size_t texels = static_cast<size_t>(width) * height;
  std::vector<float> linear(3 * texels);
  for (int k = 0; k < m; ++k)
  {
    const std::string& path = images[k].Path;
    std::unique_ptr<OIIO::ImageInput> in;
    const std::string problem = OpenChecked(path, width, height, images[0].Path, in);
    if (!problem.empty())
    {
      return problem;
    }
    const OIIO::ImageSpec spec = in->spec();
    // Grey (plus alpha) is one channel to replicate; otherwise R, G, B.
    const int channels = spec.nchannels >= 3 ? 3 : 1;
    const OIIO::TypeDesc format = spec.format;
    const bool isFloat = format.is_floating_point();
    bool ok = true;
    if (format == OIIO::TypeDesc::UINT8)
    {
      std::vector<uint8_t> raw(channels * texels);
      ok = in->read_image(0, 0, 0, channels, OIIO::TypeDesc::UINT8, raw.data());
      for (size_t i = 0; ok && i < raw.size(); ++i)
      {
        linear[i] = table8[raw[i]];
      }
    }
    else if (format == OIIO::TypeDesc::UINT16)
    {
      if (table16.empty())
      {
        table16.resize(65536);
        for (int v = 0; v < 65536; ++v)
        {
          table16[v] = static_cast<float>(vtkBTFVocabulary::DecodeSRGB(v / 65535.0) * this->Scale);
        }
      }
      std::vector<uint16_t> raw(channels * texels);
      ok = in->read_image(0, 0, 0, channels, OIIO::TypeDesc::UINT16, raw.data());
      for (size_t i = 0; ok && i < raw.size(); ++i)
      {
        linear[i] = table16[raw[i]];
      }
    }
    else
    {
      // Other integer types come normalized to [0, 1] from OpenImageIO.
      ok = in->read_image(0, 0, 0, channels, OIIO::TypeDesc::FLOAT, linear.data());
      for (size_t i = 0; ok && i < channels * texels; ++i)
      {
        const double value = isFloat ? linear[i] : vtkBTFVocabulary::DecodeSRGB(linear[i]);
        linear[i] = static_cast<float>(value * this->Scale);
      }
    }
    if (!ok)
    {
      return "image '" + path + "' cannot be read: " + OIIOError(in.get());
    }
    in->close();

    // Picture row 0 is the top, texel row height - 1.
    float* image = btf + 3 * static_cast<size_t>(k) * texels;
    for (int row = 0; row < height; ++row)
    {
      const int y = height - 1 - row;
      for (int x = 0; x < width; ++x)
      {
        const size_t src = static_cast<size_t>(row) * width + x;
        float* dst = image + 3 * (static_cast<size_t>(y) * width + x);
        for (int c = 0; c < 3; ++c)
        {
          const float value = linear[channels * src + (channels == 3 ? c : 0)];
          if (!std::isfinite(value))
          {
            std::ostringstream msg;
            msg << "image " << k << " ('" << path << "'), texel (" << x << ", " << y
                << "), channel " << c << " has the value " << value << ", which is not finite";
            return msg.str();
          }
          dst[c] = value;
        }
      }
    }
    this->UpdateProgress(static_cast<double>(k + 1) / m);
  }

  return std::string();
}

//------------------------------------------------------------------------------
void vtkBTFImageFolderReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "DirectoryName: " << (this->DirectoryName ? this->DirectoryName : "(none)")
     << "\n";
  os << indent << "Scale: " << this->Scale << "\n";
  os << indent << "RequireAllPairs: " << this->RequireAllPairs << "\n";
  os << indent << "NumberOfImages: " << this->GetNumberOfImages() << "\n";
  os << indent << "NumberOfIgnoredFiles: " << this->NumberOfIgnoredFiles << "\n";
}
