// vtkBTFPolyDataMapper: the fragment shader's BTF evaluation per pixel (at
// //VTK::Light::Impl, after the frame btfT, btfB, btfN).
  // the local view direction
  vec3 btfToEye = cameraParallel == 1 ? vec3(0.0, 0.0, 1.0) : -vertexVC.xyz;
  vec3 btfV = vec3(dot(btfToEye, btfT), dot(btfToEye, btfB), dot(btfToEye, btfN));
  vec2 btfViewSquare = btfDirectionToSquare(btfV);
  vec4 btfN4 = btfGrid;
  vec2 btfBlockScale = 1.0 / (btfN4.xy * vec2(btfPAFBlocks));
  float btfDepth = btfN4.z * btfN4.w;
  // the PAF coordinates inside a block come from the view alone
#if BTF_NEAREST
  vec2 btfViewCell = min(floor(btfViewSquare * btfN4.xy), btfN4.xy - 1.0) + 0.5;
#else
  vec2 btfViewCell = clamp(btfViewSquare * btfN4.xy, vec2(0.5), btfN4.xy - 0.5);
#endif
  vec2 btfViewCoord = btfViewCell * btfBlockScale;

  // per light: the two t_l slabs (z1, z2) and their weight
  vec2 btfLightCoord[BTF_LIGHTS];
  float btfLightWeight[BTF_LIGHTS];
  float btfLightCos[BTF_LIGHTS];
  bool btfLightOn[BTF_LIGHTS];
  vec3 btfSum[BTF_LIGHTS];
  // Loops over the lights have a constant bound (the shader is rebuilt when
  // the number of lights changes), so that they unroll and the arrays stay
  // in registers.
  for (int i = 0; i < BTF_LIGHTS; ++i)
  {
    vec3 toLight = btfLightPositional[i] != 0 ? btfLightVector[i] - vertexVC.xyz : btfLightVector[i];
    vec3 l = vec3(dot(toLight, btfT), dot(toLight, btfB), dot(toLight, btfN));
    btfLightOn[i] = i < btfNumberOfLights && btfV.z > 0.0 && l.z > 0.0;
    btfSum[i] = vec3(0.0);
    btfLightCos[i] = l.z / max(length(l), 1e-30);
    vec2 sq = btfDirectionToSquare(l);
#if BTF_NEAREST
    vec2 u = min(floor(sq * btfN4.zw), btfN4.zw - 1.0) + 0.5;
#else
    vec2 u = clamp(sq * btfN4.zw, vec2(0.5), btfN4.zw - 0.5);
#endif
    float tl = u.y - 0.5;
    float i0 = floor(tl);
    float i1 = min(i0 + 1.0, btfN4.w - 1.0);
    btfLightWeight[i] = tl - i0;
    btfLightCoord[i] = vec2((i0 * btfN4.z + u.x) / btfDepth, (i1 * btfN4.z + u.x) / btfDepth);
  }

  vec2 btfTC = btfTCoordVS * btfTiling;
  int btfLayersUsed = (btfNumberOfTerms + 3) / 4;
  for (int c = 0; c < BTF_CHANNELS; ++c)
  {
    for (int q = 0; q < btfLayersUsed; ++q)
    {
      int g = c * BTF_LAYERS_PER_CHANNEL + q;
      vec4 mask = clamp(vec4(float(btfNumberOfTerms - 4 * q)) - vec4(0.0, 1.0, 2.0, 3.0), 0.0, 1.0);
      vec4 geometry = texture(btfGeometryMaps, vec3(btfTC, float(g))) * btfTermScale[g] * mask;
      vec2 xy = vec2(float(g % btfPAFBlocks.x), float(g / btfPAFBlocks.x)) / vec2(btfPAFBlocks) +
        btfViewCoord;
      for (int i = 0; i < BTF_LIGHTS; ++i)
      {
        if (btfLightOn[i])
        {
          vec4 paf = texture(btfPAFs, vec3(xy, btfLightCoord[i].x));
          if (btfLightWeight[i] > 0.0)
          {
            paf = mix(paf, texture(btfPAFs, vec3(xy, btfLightCoord[i].y)), btfLightWeight[i]);
          }
          btfSum[i][c] += dot(geometry, paf);
        }
      }
    }
  }

  vec3 btfRadiance = vec3(0.0);
  for (int i = 0; i < BTF_LIGHTS; ++i)
  {
    if (btfLightOn[i])
    {
      vec3 rgb = btfChannelsToRGB(btfSum[i]);
      if (btfLightCosine != 0)
      {
        rgb *= btfLightCos[i];
      }
      btfRadiance += btfLightColor[i] * rgb;
    }
  }
  vec3 btfColor = btfExposure * btfRadiance;
  if (btfEncodeSRGB != 0)
  {
    btfColor = btfLinearToSRGB(btfColor);
  }
  gl_FragData[0] = vec4(btfColor, opacity);
