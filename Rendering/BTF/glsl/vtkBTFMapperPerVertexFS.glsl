// vtkBTFPolyDataMapper, PAFs per vertex: the fragment stage reads the
// geometry maps and takes their dot products with the interpolated PAFs
// (at //VTK::Light::Impl).
  vec2 btfTC = btfTCoordVS * btfTiling;
  vec3 btfSum[BTF_LIGHTS];
  float btfFactor[BTF_LIGHTS];
  for (int i = 0; i < BTF_LIGHTS; ++i)
  {
    btfSum[i] = vec3(0.0);
    btfFactor[i] = btfLightFactor(
      btfVertexCosines[BTF_LIGHTS / 4][BTF_LIGHTS % 4], btfVertexCosines[i / 4][i % 4]);
  }
  for (int k = 0; k < BTF_VERTEX_LAYERS; ++k)
  {
    int g = btfLayer(k);
    int c = g / BTF_LAYERS_PER_CHANNEL;
    vec4 geometry = texture(btfGeometryMaps, vec3(btfTC, float(g)));
    for (int i = 0; i < BTF_LIGHTS; ++i)
    {
      btfSum[i][c] += dot(geometry, btfVertexPAF[k * BTF_LIGHTS + i]);
    }
  }
  gl_FragData[0] = vec4(btfShade(btfSum, btfFactor), opacity);
