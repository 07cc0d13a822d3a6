// vtkBTFPolyDataMapper, PAFs per vertex: the vertex stage evaluates the
// PAFs (times the layers' scales) of every evaluated layer for every light,
// and the cosines of the view and of each light, at the vertex; they are
// interpolated to the fragments (vtkBTFMapperPerVertexFS), which test the
// interpolated cosines against the horizon. The PAFs are evaluated whether
// or not the directions are above it, so that a triangle across the horizon
// interpolates them linearly.
  {
    vec3 t, b, n;
    btfFrame(normalMatrix * normalMC, normalMatrix * tangentMC, t, b, n);
#if BTF_HANDEDNESS
    if (dot(normalMatrix * bitangentMC, b) < 0.0)
    {
      b = -b;
    }
#endif
    vec3 toEye = cameraParallel == 1 ? vec3(0.0, 0.0, 1.0) : -vertexVC.xyz;
    vec3 v = btfToLocal(toEye, t, b, n);
    vec2 viewCoord = btfViewCoordinate(btfDirectionToSquare(v));
    btfVertexCosines[BTF_LIGHTS / 4][BTF_LIGHTS % 4] = v.z / max(length(v), 1e-30);
    for (int i = 0; i < BTF_LIGHTS; ++i)
    {
      vec3 slabs;
      btfVertexCosines[i / 4][i % 4] = btfLightCos(i, vertexVC.xyz, t, b, n, slabs);
      for (int k = 0; k < BTF_VERTEX_LAYERS; ++k)
      {
        vec2 xy = btfBlockOrigin(btfLayer(k)) + viewCoord;
        btfVertexPAF[k * BTF_LIGHTS + i] = btfPAF(xy, slabs) * btfLayerScale[k];
      }
    }
  }
