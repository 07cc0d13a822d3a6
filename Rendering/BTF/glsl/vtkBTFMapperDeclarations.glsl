// vtkBTFPolyDataMapper: the BTF evaluation's uniforms and functions (the
// fragment shader's declarations). The mapper defines BTF_CHANNELS,
// BTF_LAYERS_PER_CHANNEL, BTF_LAYERS, BTF_LIGHTS, BTF_OMEGA, BTF_NEAREST,
// BTF_COLOR_MODEL and the colour-model values BTF_COLOR_* (vtkBTFModel's)
// before it. The G fetches sit outside any branch (their mipmap level needs
// derivatives); per light, only the PAF fetches are conditional.
uniform sampler2DArray btfGeometryMaps;
uniform sampler3D btfPAFs;
#if BTF_OMEGA != 0
uniform sampler2D btfOmegaLookup;
uniform float btfOmegaLookupSize;
#endif
uniform int btfNumberOfTerms;
uniform vec4 btfGrid;
uniform ivec2 btfPAFBlocks;
uniform vec4 btfTermScale[BTF_LAYERS];
uniform int btfNumberOfLights;
uniform vec3 btfLightVector[BTF_LIGHTS];
uniform vec3 btfLightColor[BTF_LIGHTS];
uniform int btfLightPositional[BTF_LIGHTS];
uniform vec2 btfTiling;
uniform float btfExposure;
uniform int btfEncodeSRGB;
uniform vec3 btfInverseColor[3];
uniform int btfLightCosine;

const float btfQuarterPi = 0.78539816339744830962;

// vtkBTFConcentricMap::DiskToSquare
vec2 btfDiskToSquare(vec2 d)
{
  float rho = length(d);
  if (!(rho > 0.0))
  {
    return vec2(0.5);
  }
  rho = min(rho, 1.0);
  float phi = atan(d.y, d.x);
  if (phi < -btfQuarterPi)
  {
    phi += 8.0 * btfQuarterPi;
  }
  vec2 ab;
  if (phi < btfQuarterPi)
  {
    ab = vec2(rho, phi * rho / btfQuarterPi);
  }
  else if (phi < 3.0 * btfQuarterPi)
  {
    ab = vec2(-(phi - 2.0 * btfQuarterPi) * rho / btfQuarterPi, rho);
  }
  else if (phi < 5.0 * btfQuarterPi)
  {
    ab = vec2(-rho, -(phi - 4.0 * btfQuarterPi) * rho / btfQuarterPi);
  }
  else
  {
    ab = vec2((phi - 6.0 * btfQuarterPi) * rho / btfQuarterPi, -rho);
  }
  return clamp(0.5 * (ab + 1.0), 0.0, 1.0);
}

#if BTF_OMEGA != 0
vec2 btfLookup(vec2 p)
{
  // texel centres i / (L - 1) span [-1, 1] exactly
  vec2 u = (0.5 + 0.5 * (p + 1.0) * (btfOmegaLookupSize - 1.0)) / btfOmegaLookupSize;
  return texture(btfOmegaLookup, u).xy;
}
#endif

// Omega^-1 of a direction with z > 0, of any length
// (vtkBTFConcentricMap::DirectionToSquare).
vec2 btfDirectionToSquare(vec3 d)
{
  d = d / max(length(d), 1e-30);
#if BTF_OMEGA == 1
  return btfLookup(d.xy);
#else
  float r2 = min(dot(d.xy, d.xy) / (1.0 + max(d.z, 0.0)), 1.0);
  vec2 disk = d.xy * inversesqrt(2.0 - r2);
#if BTF_OMEGA == 2
  return btfLookup(disk);
#else
  return btfDiskToSquare(disk);
#endif
#endif
}

// vtkBTFModel::ChannelsToRGB
vec3 btfChannelsToRGB(vec3 c)
{
#if BTF_CHANNELS == 1
  return vec3(c.x);
#else
#if BTF_COLOR_MODEL == BTF_COLOR_LOG_RGB
  return exp(c) - 1e-5;
#else
  vec3 linear = c;
#if BTF_COLOR_MODEL == BTF_COLOR_LOG_YUV
  float scale = exp(c.x);
  linear = vec3(scale - 1e-5, c.y * scale, c.z * scale);
#endif
#if BTF_COLOR_MODEL == BTF_COLOR_RGB
  return linear;
#else
  return vec3(dot(btfInverseColor[0], linear), dot(btfInverseColor[1], linear),
    dot(btfInverseColor[2], linear));
#endif
#endif
#endif
}

vec3 btfLinearToSRGB(vec3 c)
{
  c = clamp(c, 0.0, 1.0);
  return mix(12.92 * c, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(vec3(0.0031308), c));
}
