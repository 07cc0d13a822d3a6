/**
 * The vtkbtf model file, shared by vtkBTFModelWriter and vtkBTFModelReader
 * (private header, not installed, not wrapped).
 *
 * Version 2 is a two-part scanline OpenEXR file, both parts ZIP compressed
 * (lossless). Of a model of W x H texels, M images, N terms and C channels
 * (1 or 3), with q its quantization:
 *
 * - Part "geometry": a W x H image whose channel `c<c>.t<ii>` (colour
 *   channel c, term i written with at least two digits: c0.t00, c2.t11) is
 *   geometry map term i of channel c (for Int8, each channel holds four
 *   terms, see below). File scanline r holds texel row
 *   y = H - 1 - r, so that the maps are upright in an EXR viewer (VTK's y
 *   runs up, scanlines run down).
 * - Part "pafs": the PAFs in their volume layout, channels named the same
 *   way. On an AngularGrid (n_sv, n_tv, n_sl, n_tl) it is the PAF volume
 *   texture of the paper (section 4.3) flattened: an image of
 *   (n_sv * n_tv) x (n_sl * n_tl) pixels whose pixel (u, r) is image
 *   k = r * n_sv * n_tv + u, i.e. column u = i_tv * n_sv + i_sv and
 *   scanline r = i_tl * n_sl + i_sl (the slices S_i(s_v, t_v, s_l) of the
 *   paper stacked down the image). Without a grid (irregular directions, as
 *   a UBO2014 model's) it is the M x N table as an image 1 pixel wide and
 *   M scanlines high, scanline k holding image k.
 *
 * Pixel types: FLOAT for q = Float32; HALF for q = Float16 (the model's
 * values are exactly halves); UINT for q = Int8, one byte a level: channel
 * `c<c>.t<ii>-<jj>` holds terms ii to jj (at most four, jj = min(ii + 3,
 * N - 1); c0.t00-03, c0.t04-04 for N = 5), byte b of its 32-bit value (the
 * bits 8 b to 8 b + 7) being term ii + b stored as level + 128, in 1 to 255
 * for the levels -127 to 127, and 0 for the level -0 (vtkBTFQuantize's
 * level of a small negative value, whose value is -0.0: the sign of zero is
 * kept); bytes past jj are 0. The value is static_cast<float>(level *
 * scale) with the term's double scale, exactly as vtkBTFQuantize computes
 * it. A ceil(N / 4)-channel UINT pixel takes a
 * byte a level before compression (HALF levels took two).
 *
 * Version 1 differs only for Int8, whose levels it stored as HALF values in
 * one channel a term; the reader reads Float32 and Float16 files of version
 * 1 and refuses Int8 ones of version 1, naming the version.
 *
 * The header of part "geometry" (all required unless said otherwise):
 * - `vtkbtfFormat` (string) "vtkbtf.model", `vtkbtfVersion` (int) 2
 * - `vtkbtfWidth`, `vtkbtfHeight`, `vtkbtfImages`, `vtkbtfTerms`,
 *   `vtkbtfChannels` (int): W, H, M, N, C
 * - `vtkbtfColorModel` (int, vtkBTFModel::ColorModels),
 *   `vtkbtfLightCosineFactor` (int 0 or 1), `vtkbtfQuantization` (int,
 *   vtkBTFModel::Quantizations)
 * - `vtkbtfColorTransform` (9 doubles, row-major), `vtkbtfTiling` (2)
 * - `vtkbtfSpectrum<c>` (any number of doubles, possibly none) for each
 *   channel
 * - `vtkbtfGeometryScales<c>`, `vtkbtfPAFScales<c>` (N doubles each) for
 *   each channel
 * - `vtkbtfTotalEnergy` (C doubles, optional): the field data array
 *   TotalEnergy (vtkBTFFactorize)
 * - `vtkbtfAngularGrid` (4 int32, optional)
 * - `vtkbtfViewDirections`, `vtkbtfLightDirections` (3 M doubles)
 * Doubles and int32s are opaque attributes of the sample file's types
 * `vtkbtfDoubleArray` and `vtkbtfInt32Array` (little-endian IEEE-754 and
 * two's complement, see vtkBTFSampleFileFormat.h), so every value is exact.
 */

#ifndef vtkBTFModelFileFormat_h
#define vtkBTFModelFileFormat_h

#include "vtkBTFSampleFileFormat.h" // For the array attribute types
#include "vtkType.h"                // For vtkIdType

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>

namespace vtkBTFModelFileFormat
{
constexpr const char* FormatAttribute = vtkBTFSampleFileFormat::FormatAttribute;
constexpr const char* FormatTag = "vtkbtf.model";
constexpr const char* VersionAttribute = vtkBTFSampleFileFormat::VersionAttribute;
constexpr int Version = 2;
// The oldest version read, for Float32 and Float16 models only.
constexpr int OldestVersion = 1;
constexpr const char* GeometryPart = "geometry";
constexpr const char* PAFPart = "pafs";

constexpr const char* WidthAttribute = "vtkbtfWidth";
constexpr const char* HeightAttribute = "vtkbtfHeight";
constexpr const char* ImagesAttribute = "vtkbtfImages";
constexpr const char* TermsAttribute = "vtkbtfTerms";
constexpr const char* ChannelsAttribute = "vtkbtfChannels";
constexpr const char* ColorModelAttribute = "vtkbtfColorModel";
constexpr const char* LightCosineFactorAttribute = "vtkbtfLightCosineFactor";
constexpr const char* QuantizationAttribute = "vtkbtfQuantization";
constexpr const char* ColorTransformAttribute = "vtkbtfColorTransform";
constexpr const char* TilingAttribute = "vtkbtfTiling";
constexpr const char* SpectrumAttribute = "vtkbtfSpectrum";             // + channel
constexpr const char* GeometryScalesAttribute = "vtkbtfGeometryScales"; // + channel
constexpr const char* PAFScalesAttribute = "vtkbtfPAFScales";           // + channel
constexpr const char* TotalEnergyAttribute = "vtkbtfTotalEnergy";
constexpr const char* TotalEnergyArray = "TotalEnergy";
constexpr const char* AngularGridAttribute = vtkBTFSampleFileFormat::AngularGridAttribute;
constexpr const char* ViewDirectionsAttribute = vtkBTFSampleFileFormat::ViewDirectionsAttribute;
constexpr const char* LightDirectionsAttribute = vtkBTFSampleFileFormat::LightDirectionsAttribute;
constexpr const char* DoubleArrayType = vtkBTFSampleFileFormat::DoubleArrayType;
constexpr const char* Int32ArrayType = vtkBTFSampleFileFormat::Int32ArrayType;

// The largest integer level of an Int8 value.
constexpr int Int8Levels = 127;

inline std::string ChannelName(int channel, int term)
{
  char name[32];
  std::snprintf(name, sizeof(name), "c%d.t%02d", channel, term);
  return name;
}

// Int8: the UINT channels a colour channel's N terms take, four levels to
// a channel, and the name of channel word of colour channel channel.
constexpr int LevelsPerWord = 4;
constexpr int LevelOffset = 128;

inline int Int8Words(int terms)
{
  return (terms + LevelsPerWord - 1) / LevelsPerWord;
}

inline std::string PackedChannelName(int channel, int word, int terms)
{
  const int first = LevelsPerWord * word;
  const int last = first + LevelsPerWord - 1 < terms - 1 ? first + LevelsPerWord - 1 : terms - 1;
  char name[48];
  std::snprintf(name, sizeof(name), "c%d.t%02d-%02d", channel, first, last);
  return name;
}

// The file channels of colour channel `channel`: one a term, or for Int8
// (packed) one a word of four terms; slot is the term or the word.
inline int FileChannels(bool packed, int terms)
{
  return packed ? Int8Words(terms) : terms;
}

inline std::string FileChannelName(bool packed, int channel, int slot, int terms)
{
  return packed ? PackedChannelName(channel, slot, terms) : ChannelName(channel, slot);
}

// Byte b of a packed word.
inline unsigned int ByteOf(uint32_t word, int b)
{
  return (word >> (8 * b)) & 0xffu;
}

// The byte of an integer level in [-127, 127] (a double, to tell -0 from
// 0), and the level of a byte.
inline uint32_t LevelByte(double level)
{
  return level == 0.0 && std::signbit(level) ? 0u : static_cast<uint32_t>(level + LevelOffset);
}

inline double ByteLevel(unsigned int byte)
{
  return byte == 0 ? -0.0 : static_cast<double>(static_cast<int>(byte) - LevelOffset);
}

inline std::string PerChannel(const char* attribute, int channel)
{
  return attribute + std::to_string(channel);
}

// The part images' sizes and pixel order (see above): the PAF image is
// (n_sv n_tv) x (n_sl n_tl) on a grid, 1 x M otherwise.
inline void PAFImageSize(bool hasGrid, const int grid[4], int m, int& width, int& height)
{
  width = hasGrid ? grid[0] * grid[1] : 1;
  height = hasGrid ? grid[2] * grid[3] : m;
}

// The texel of pixel (u, r) of the geometry part: upright, so scanline 0 is
// texel row height - 1.
inline vtkIdType GeometryTuple(int width, int height, int u, int r)
{
  return u + static_cast<vtkIdType>(width) * (height - 1 - r);
}

// The image of pixel (u, r) of the PAF part: row-major in image order.
inline vtkIdType PAFTuple(int pafWidth, int u, int r)
{
  return u + static_cast<vtkIdType>(pafWidth) * r;
}
}

#endif
