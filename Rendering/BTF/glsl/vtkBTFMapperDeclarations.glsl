// vtkBTFPolyDataMapper: the BTF evaluation's uniforms and functions, in the
// fragment shader and, for PAFs per vertex, in the vertex shader too. The
// mapper defines BTF_CHANNELS, BTF_LAYERS_PER_CHANNEL, BTF_LAYERS,
// BTF_LIGHTS, BTF_OMEGA, BTF_NEAREST, BTF_COLOR_MODEL, the colour-model
// values BTF_COLOR_* (vtkBTFModel's) and BTF_LOG_EPSILON before it.
uniform sampler2DArray btfGeometryMaps;
uniform sampler3D btfPAFs;
#if BTF_OMEGA != 0
uniform sampler2D btfOmegaLookup;
uniform float btfOmegaLookupSize;
#endif
uniform vec4 btfGrid;
uniform ivec2 btfPAFBlocks;
// The layers to evaluate (those with a term below N of non-zero scale), four
// per ivec4, and their per-term scales (0 beyond N).
uniform int btfLayerCount;
uniform ivec4 btfLayerList[(BTF_LAYERS + 3) / 4];
uniform vec4 btfLayerScale[BTF_LAYERS];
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
  return exp(c) - BTF_LOG_EPSILON;
#else
  vec3 linear = c;
#if BTF_COLOR_MODEL == BTF_COLOR_LOG_YUV
  float scale = exp(c.x);
  linear = vec3(scale - BTF_LOG_EPSILON, c.y * scale, c.z * scale);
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

// The frame as vtkBTFSoftwareRenderer builds it from the interpolated normal
// and tangent (Gram-Schmidt), B = N x T; no flip for back faces (seen from
// behind, the view is below the horizon).
void btfFrame(vec3 normal, vec3 tangent, out vec3 t, out vec3 b, out vec3 n)
{
  n = normalize(normal);
  t = tangent - dot(tangent, n) * n;
  if (!(length(t) > 0.0))
  {
    t = abs(n.x) < 0.9 ? cross(n, vec3(1.0, 0.0, 0.0)) : cross(n, vec3(0.0, 1.0, 0.0));
  }
  t = normalize(t);
  b = cross(n, t);
}

// The layer of the k-th evaluated layer.
int btfLayer(int k)
{
  return btfLayerList[k / 4][k % 4];
}

// A vector in the local frame {T, B, N}.
vec3 btfToLocal(vec3 d, vec3 t, vec3 b, vec3 n)
{
  return vec3(dot(d, t), dot(d, b), dot(d, n));
}

// Where a view with square coordinates sq reads inside every PAF block (the
// block's own cell centres bound it, so trilinear filtering never reads a
// neighbouring block).
vec2 btfViewCoordinate(vec2 sq)
{
  vec2 blockScale = 1.0 / (btfGrid.xy * vec2(btfPAFBlocks));
#if BTF_NEAREST
  vec2 cell = min(floor(sq * btfGrid.xy), btfGrid.xy - 1.0) + 0.5;
#else
  vec2 cell = clamp(sq * btfGrid.xy, vec2(0.5), btfGrid.xy - 0.5);
#endif
  return cell * blockScale;
}

// The two t_l slabs (z1, z2) of a light with square coordinates sq and the
// weight w of z2: w = t_l - floor(t_l) is in [0, 1), and 0 (one fetch) at
// the outermost cell centres and for nearest cells.
vec3 btfLightSlabs(vec2 sq)
{
  float depth = btfGrid.z * btfGrid.w;
#if BTF_NEAREST
  vec2 u = min(floor(sq * btfGrid.zw), btfGrid.zw - 1.0) + 0.5;
#else
  vec2 u = clamp(sq * btfGrid.zw, vec2(0.5), btfGrid.zw - 0.5);
#endif
  float tl = u.y - 0.5;
  float i0 = floor(tl);
  float i1 = min(i0 + 1.0, btfGrid.w - 1.0);
  return vec3((i0 * btfGrid.z + u.x) / depth, (i1 * btfGrid.z + u.x) / depth, tl - i0);
}

// The origin of layer g's PAF block.
vec2 btfBlockOrigin(int g)
{
  return vec2(float(g % btfPAFBlocks.x), float(g / btfPAFBlocks.x)) / vec2(btfPAFBlocks);
}

// Four PAF terms at xy (block origin + view coordinate) for a light's slabs:
// the second slab is read only where its weight is not 0.
vec4 btfPAF(vec2 xy, vec3 slabs)
{
  vec4 paf = texture(btfPAFs, vec3(xy, slabs.x));
  if (slabs.z > 0.0)
  {
    paf = mix(paf, texture(btfPAFs, vec3(xy, slabs.y)), slabs.z);
  }
  return paf;
}

// Light i at a point (view coordinates) of frame {T, B, N}: its slabs, and
// its cos theta_l (signed; -1 for an unused light).
float btfLightCos(int i, vec3 position, vec3 t, vec3 b, vec3 n, out vec3 slabs)
{
  vec3 toLight = btfLightPositional[i] != 0 ? btfLightVector[i] - position : btfLightVector[i];
  vec3 l = btfToLocal(toLight, t, b, n);
  slabs = btfLightSlabs(btfDirectionToSquare(l));
  return i < btfNumberOfLights ? l.z / max(length(l), 1e-30) : -1.0;
}

// The factor of a light's decoded radiance: 0 where the view (of local z
// viewZ) or the light is below the horizon, cos theta_l for a model with
// LightCosineFactor, else 1.
float btfLightFactor(float viewZ, float lightCos)
{
  bool on = viewZ > 0.0 && lightCos > 0.0;
  return on ? (btfLightCosine != 0 ? lightCos : 1.0) : 0.0;
}

// The colour written for the lights' channel sums and factors.
vec3 btfShade(vec3 sums[BTF_LIGHTS], float factors[BTF_LIGHTS])
{
  vec3 radiance = vec3(0.0);
  for (int i = 0; i < BTF_LIGHTS; ++i)
  {
    if (factors[i] > 0.0)
    {
      radiance += btfLightColor[i] * (btfChannelsToRGB(sums[i]) * factors[i]);
    }
  }
  vec3 color = btfExposure * radiance;
  if (btfEncodeSRGB != 0)
  {
    color = btfLinearToSRGB(color);
  }
  return color;
}
