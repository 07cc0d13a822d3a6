/**
 * The vtkbtf sample file, shared by vtkBTFSampleWriter and
 * vtkBTFSampleReader (private header, not installed, not wrapped).
 *
 * Version 1 is a single-part scanline OpenEXR file, ZIP compressed
 * (lossless), with three channels R, G, B of one pixel type, FLOAT or HALF.
 * The M images of an X x Y x M sample are stacked into one X x (Y * M)
 * picture, image 0 on top: file scanline r = k * Y + (Y - 1 - y) holds texel
 * row y of image k, so each image is upright in an EXR viewer (VTK's y runs
 * up, scanlines run down) and the file streams one image at a time.
 *
 * Header attributes (all required unless said otherwise):
 * - `vtkbtfFormat` (string) "vtkbtf.sample"
 * - `vtkbtfVersion` (int) 1
 * - `vtkbtfDimensions` (v3i) X, Y, M
 * - `vtkbtfViewDirections`, `vtkbtfLightDirections` (opaque type
 *   `vtkbtfDoubleArray`): 3 M little-endian IEEE-754 doubles, (x, y, z) of
 *   image 0, 1, ...; OpenEXR has no double vector attribute, and doubles keep
 *   the directions bit-exact
 * - `vtkbtfAngularGrid` (opaque type `vtkbtfInt32Array`, optional): 4
 *   little-endian int32, the resolution (n_sv, n_tv, n_sl, n_tl)
 */

#ifndef vtkBTFSampleFileFormat_h
#define vtkBTFSampleFileFormat_h

#include "vtkBTFIOUtilities.h" // For the byte-order codec

#include <cstdint>
#include <string>
#include <vector>

namespace vtkBTFSampleFileFormat
{
constexpr const char* FormatAttribute = "vtkbtfFormat";
constexpr const char* FormatTag = "vtkbtf.sample";
constexpr const char* VersionAttribute = "vtkbtfVersion";
constexpr int Version = 1;
constexpr const char* DimensionsAttribute = "vtkbtfDimensions";
constexpr const char* ViewDirectionsAttribute = "vtkbtfViewDirections";
constexpr const char* LightDirectionsAttribute = "vtkbtfLightDirections";
constexpr const char* AngularGridAttribute = "vtkbtfAngularGrid";
constexpr const char* DoubleArrayType = "vtkbtfDoubleArray";
constexpr const char* Int32ArrayType = "vtkbtfInt32Array";

// Little-endian byte strings, independent of the host's byte order.
inline std::string EncodeDoubles(const std::vector<double>& values)
{
  std::string bytes(8 * values.size(), '\0');
  for (size_t i = 0; i < values.size(); ++i)
  {
    vtkBTFIOUtilities::ToLittleEndian(values[i], &bytes[8 * i]);
  }
  return bytes;
}

inline std::vector<double> DecodeDoubles(const char* bytes, size_t count)
{
  std::vector<double> values(count);
  for (size_t i = 0; i < count; ++i)
  {
    values[i] = vtkBTFIOUtilities::FromLittleEndian<double>(bytes + 8 * i);
  }
  return values;
}

inline std::string EncodeInt32s(const std::vector<int32_t>& values)
{
  std::string bytes(4 * values.size(), '\0');
  for (size_t i = 0; i < values.size(); ++i)
  {
    vtkBTFIOUtilities::ToLittleEndian<int>(values[i], &bytes[4 * i]);
  }
  return bytes;
}

}

#endif
