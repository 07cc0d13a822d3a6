/**
 * @file   vtkBTFVocabulary.h
 * @brief  The names and constants that every vtkbtf module shares.
 *
 * One place for what the modules must agree on (DESIGN, data conventions):
 * the point-array names of a surface and of a synthesized surface, the
 * levels of an 8-bit model, the epsilon of the logarithmic colour models,
 * and the sRGB transfer function. Header only and not wrapped; the sample's
 * own array names stay on vtkBTFSample (BTF_ARRAY() and the others), which
 * Python reaches.
 */

#ifndef vtkBTFVocabulary_h
#define vtkBTFVocabulary_h

#include <algorithm>
#include <cmath>

namespace vtkBTFVocabulary
{
// Point arrays of a surface's local frame (unit vectors).
constexpr const char* NormalsArray = "Normals";
constexpr const char* TangentsArray = "Tangents";
constexpr const char* BitangentsArray = "Bitangents";
constexpr const char* TCoordsArray = "TCoords";

// Geometry maps: per texel in a vtkBTFModel, per vertex on a synthesized
// surface (N x C components, term i of channel c at c N + i).
constexpr const char* GeometryMapsArray = "GeometryMaps";

// Per-vertex results of surface synthesis and shading.
constexpr const char* SampleCoordinatesArray = "SampleCoordinates";
constexpr const char* TextonLabelsArray = "TextonLabels";
constexpr const char* RadianceArray = "Radiance";

// An 8-bit model stores each value as an integer level in
// [-Int8Levels, Int8Levels] times its term's scale.
constexpr int Int8Levels = 127;

// The logarithmic colour models (UBO2014's log-YUV and log-RGB) store
// log(value + LogEpsilon), so that zero radiance has a finite logarithm.
constexpr double LogEpsilon = 1e-5;

// The sRGB transfer function (IEC 61966-2-1) for values in [0, 1].
inline double EncodeSRGB(double linear)
{
  return linear <= 0.0031308 ? 12.92 * linear : 1.055 * std::pow(linear, 1.0 / 2.4) - 0.055;
}

inline double DecodeSRGB(double encoded)
{
  return encoded <= 0.04045 ? encoded / 12.92 : std::pow((encoded + 0.055) / 1.055, 2.4);
}

// 8-bit sRGB of a linear value, clamped to [0, 1] first.
inline unsigned char EncodeSRGB8(double linear)
{
  linear = std::min(1.0, std::max(0.0, linear));
  return static_cast<unsigned char>(std::lround(255.0 * static_cast<float>(EncodeSRGB(linear))));
}
}

#endif
