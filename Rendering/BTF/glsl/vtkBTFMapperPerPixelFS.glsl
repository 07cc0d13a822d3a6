// vtkBTFPolyDataMapper: the fragment shader's BTF evaluation per pixel (at
// //VTK::Light::Impl, after the frame btfT, btfB, btfN). The G fetches sit
// outside any branch (their mipmap level needs derivatives); per light, only
// the PAF fetches are conditional.
  vec3 btfToEye = cameraParallel == 1 ? vec3(0.0, 0.0, 1.0) : -vertexVC.xyz;
  vec3 btfV = btfToLocal(btfToEye, btfT, btfB, btfN);
  // the PAF coordinates inside a block come from the view alone
  vec2 btfViewCoord = btfViewCoordinate(btfDirectionToSquare(btfV));

  // Loops over the lights have a constant bound (the shader is rebuilt when
  // the number of lights changes), so that they unroll and the arrays stay
  // in registers.
  vec3 btfSlabs[BTF_LIGHTS];
  float btfFactor[BTF_LIGHTS];
  vec3 btfSum[BTF_LIGHTS];
  for (int i = 0; i < BTF_LIGHTS; ++i)
  {
    btfFactor[i] =
      btfLightFactor(btfV.z, btfLightCos(i, vertexVC.xyz, btfT, btfB, btfN, btfSlabs[i]));
    btfSum[i] = vec3(0.0);
  }

  vec2 btfTC = btfTCoordVS * btfTiling;
  for (int k = 0; k < btfLayerCount; ++k)
  {
    int g = btfLayer(k);
    int c = g / BTF_LAYERS_PER_CHANNEL;
    vec4 geometry = texture(btfGeometryMaps, vec3(btfTC, float(g))) * btfLayerScale[k];
    vec2 xy = btfBlockOrigin(g) + btfViewCoord;
    for (int i = 0; i < BTF_LIGHTS; ++i)
    {
      if (btfFactor[i] > 0.0)
      {
        btfSum[i][c] += dot(geometry, btfPAF(xy, btfSlabs[i]));
      }
    }
  }
  gl_FragData[0] = vec4(btfShade(btfSum, btfFactor), opacity);
