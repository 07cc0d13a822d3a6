/**
 * @class   vtkBTFPolyDataMapper
 * @brief   Real-time rendering of a factorized BTF on a surface (paper 4.3).
 *
 * An OpenGL polydata mapper whose fragment shader evaluates the BTF model
 * (vtkBTFModel) at every pixel: for each light,
 *   f(x, v_q, l_q) = sum over the channels c and the first NumberOfTerms
 *   terms i of G_c(x)[i] * P_c(s_v, t_v, s_l, t_l)[i],
 * decoded to linear RGB by the model's colour model, times cos theta_l for a
 * model with LightCosineFactor, times the light's colour and intensity,
 * summed over the renderer's lights. It computes the same function as
 * vtkBTFSoftwareRenderer, per pixel instead of per texel:
 * - the frame {T, B, N} is the interpolated vertex normal and tangent
 *   (Gram-Schmidt) at the fragment, B = N x T, or T x N where the
 *   surface's optional `Bitangents` array (vtkBTFSurfaceFrames),
 *   interpolated, points the other way; no flipping for back faces;
 *   v_q points to the camera (along the view direction for a parallel
 *   projection), l_q to a directional light or from the fragment to a
 *   positional one (no attenuation, no cone); headlights, camera lights and
 *   scene lights are used, switched-off lights and those of zero intensity
 *   are not. A view or light with v_q.z <= 0 or l_q.z <= 0 (below the
 *   horizon) contributes nothing.
 * - (s, t) = Omega^-1 of the local directions, either analytic in GLSL (as
 *   vtkBTFConcentricMap::DirectionToSquare) or through a 2D lookup texture
 *   (InverseOmega).
 * - the PAFs are quadrilinear between cell centres, clamped at the outermost
 *   centres (vtkBTFAngularGrid::GetInterpolationWeights), or nearest.
 *
 * Input 0 is a surface with point `TCoords` (in BTF tiles; multiplied by
 * TilingFactor), `Normals` and `Tangents` (vtkBTFSurfaceFrames makes them);
 * the actor's property must not use flat interpolation (point normals are
 * needed). Input 1 is the model (SetModelConnection or SetModelData), on a
 * regular angular grid (`AngularGrid`), with 1 or 3 channels.
 *
 * **Textures.** All channels and terms are uploaded once, per model:
 * - the geometry maps as one 2D array texture, four terms of one channel
 *   per RGBA layer (layer c * Q + q holds terms 4q..4q+3 of channel c, Q =
 *   ceil(N / 4)), repeated, mipmapped on the CPU (area average), filtered
 *   by GeometryMapFilter;
 * - the PAFs as one 3D texture: the volume (s_v, t_v, z) with the t_l axis
 *   stacked in z, z = i_tl * n_sl + i_sl (the model's image order, no
 *   reshuffle), one n_sv x n_tv block per layer of the geometry maps, the
 *   blocks side by side in x, then in y. A PAF is read with the paper's two
 *   fetches at z1 = (i_tl + s_l) / n_tl and z2 = (i_tl + 1 + s_l) / n_tl
 *   mixed by w; the coordinates are clamped to the cell centres of their own
 *   block and slab, so trilinear filtering never reads a neighbouring block
 *   or t_l slab.
 * The texture formats follow the model's quantization: RGBA32F (Float32),
 * RGBA16F (Float16), RGBA8_SNORM with the model's per-term scales applied
 * in the shader (Int8).
 *
 * **Progressive rendering.** NumberOfTerms, Exposure, EncodeSRGB,
 * TilingFactor, GeometryMapFilter and DepthPrePass are render-time
 * parameters: changing them re-uploads nothing and recompiles nothing (they
 * do not change the mapper's MTime, which would make the superclass rebuild
 * its buffers); with PAFs per vertex, N across a multiple of 4 recompiles.
 *
 * **Speed.** PAFEvaluation = PerVertex moves the PAF fetches to the vertex
 * stage (the fragments keep the geometry-map fetches and dot products), and
 * DepthPrePass shades only the visible fragments; the mapper benchmark
 * (scripts/benchmark.sh mapper) measures each mode's frame time against a
 * plain textured mapper and its image against per pixel.
 *
 * **Limits.** One pass evaluates every term: the shader loops over the
 * layers that hold a term below N of non-zero scale (at most C * ceil(N /
 * 4), see GetNumberOfEvaluatedLayers). N is limited by GL_MAX_ARRAY_TEXTURE_LAYERS
 * (C * Q layers; at least 256 by the OpenGL 3.3 minimum: N <= 340 for three
 * channels), by GL_MAX_3D_TEXTURE_SIZE for the PAF blocks (floor(size /
 * n_sv) * floor(size / n_tv) blocks) and by the uniform array of per-layer
 * scales (at most MaximumNumberOfLayers, 192, layers: N <= 256 for three
 * channels). MaximumNumberOfTerms caps the terms uploaded; a model beyond
 * the limits is refused with an error. At most 16 lights are used.
 */

#ifndef vtkBTFPolyDataMapper_h
#define vtkBTFPolyDataMapper_h

#include "vtkBTFRenderingModule.h" // For export macro
#include "vtkNew.h"                // For members
#include "vtkOpenGLPolyDataMapper.h"

#include <memory> // For the internal state
#include <string> // For the last error

class vtkBTFModel;
class vtkFloatArray;
class vtkOpenGLRenderWindow;
class vtkTextureObject;

class VTKBTFRENDERING_EXPORT vtkBTFPolyDataMapper : public vtkOpenGLPolyDataMapper
{
public:
  static vtkBTFPolyDataMapper* New();
  vtkTypeMacro(vtkBTFPolyDataMapper, vtkOpenGLPolyDataMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The BTF model (input 1).
   */
  void SetModelConnection(vtkAlgorithmOutput* output);
  void SetModelData(vtkBTFModel* model);
  vtkBTFModel* GetModel();
  ///@}

  enum InverseOmegaModes
  {
    Analytic = 0,
    LookupXY = 1,
    LookupDisk = 2
  };

  ///@{
  /**
   * How the shader computes (s, t) = Omega^-1 of a local direction:
   * - Analytic (default): the concentric map's inverse in GLSL (atan and
   *   four sectors), as vtkBTFConcentricMap::DirectionToSquare.
   * - LookupXY: the paper's dependent texture: (s, t) sampled on a
   *   LookupTableSize^2 grid over (x, y) in [-1, 1]^2, read with bilinear
   *   filtering. Omega^-1 has an infinite slope at the equator in (x, y), so
   *   the error grows near grazing angles.
   * - LookupDisk: the same texture indexed by the concentric disk point
   *   (x, y) / sqrt(1 + z) (one square root in the shader), where the map is
   *   Lipschitz: a small error everywhere, grazing angles included.
   * Changing it recompiles the shader.
   */
  void SetInverseOmega(int mode);
  vtkGetMacro(InverseOmega, int);
  void SetInverseOmegaToAnalytic() { this->SetInverseOmega(Analytic); }
  void SetInverseOmegaToLookupXY() { this->SetInverseOmega(LookupXY); }
  void SetInverseOmegaToLookupDisk() { this->SetInverseOmega(LookupDisk); }
  ///@}

  /**
   * The Omega^-1 lookup table of a mode (LookupXY or LookupDisk): size^2
   * tuples of (s, t), row j, column i at the point (-1 + 2i / (size - 1),
   * -1 + 2j / (size - 1)) of (x, y) or of the disk; the shader reads it
   * bilinearly, so that its texel centres span [-1, 1] exactly.
   */
  static void ComputeInverseOmegaTable(int mode, int size, vtkFloatArray* table);

  ///@{
  /**
   * Texels per side of the Omega^-1 lookup texture (RG32F). Default 256.
   */
  vtkSetClampMacro(LookupTableSize, int, 2, 4096);
  vtkGetMacro(LookupTableSize, int);
  ///@}

  ///@{
  /**
   * Quadrilinear interpolation over the angular grid (default) or nearest
   * cell, as vtkBTFSoftwareRenderer::Interpolate. Recompiles the shader.
   */
  void SetInterpolate(bool interpolate);
  vtkGetMacro(Interpolate, bool);
  void InterpolateOn() { this->SetInterpolate(true); }
  void InterpolateOff() { this->SetInterpolate(false); }
  ///@}

  enum PAFEvaluations
  {
    PerPixel = 0,
    PerVertex = 1
  };

  ///@{
  /**
   * Where the PAFs are evaluated:
   * - PerPixel (default): the fragment stage evaluates everything, as
   *   described above.
   * - PerVertex: the vertex stage evaluates P(v_q, l_q) of every evaluated
   *   layer (four terms of one channel) for every light, and each light's
   *   factor (horizon, cos theta_l), at the vertex; the rasterizer
   *   interpolates them and the fragment stage only reads the geometry maps
   *   and takes the dot products. Exact where the local directions vary
   *   linearly across a triangle; it loses more on coarse meshes, at grazing
   *   angles and near the horizon (a triangle across it is shaded by its
   *   interpolated factor). Each layer and light is a vec4 varying, so
   *   layers x lights is limited by GL_MAX_VERTEX_OUTPUT_COMPONENTS (an
   *   error names the limit), and the shader compiles the number of layers
   *   in: changing NumberOfTerms across a multiple of 4 recompiles it.
   * Changing it recompiles the shader.
   */
  void SetPAFEvaluation(int mode);
  vtkGetMacro(PAFEvaluation, int);
  void SetPAFEvaluationToPerPixel() { this->SetPAFEvaluation(PerPixel); }
  void SetPAFEvaluationToPerVertex() { this->SetPAFEvaluation(PerVertex); }
  ///@}

  ///@{
  /**
   * Depth pre-pass (render time; default off): draw the surface's depth
   * first with a depth-only program (colour writes off), then the BTF with
   * the depth test GL_LEQUAL, so that only the visible fragments evaluate
   * it. Both passes compute gl_Position by the same invariant expression,
   * so the image is the one without the pre-pass. Pays where the surface
   * hides itself (overdraw, e.g. a torus), costs one more vertex pass and
   * rasterization where it does not.
   */
  void SetDepthPrePass(bool prepass);
  vtkGetMacro(DepthPrePass, bool);
  void DepthPrePassOn() { this->SetDepthPrePass(true); }
  void DepthPrePassOff() { this->SetDepthPrePass(false); }
  ///@}

  ///@{
  /**
   * Terms of each channel to sum (render time; clamped to the terms
   * uploaded). Default 40.
   */
  void SetNumberOfTerms(int terms);
  vtkGetMacro(NumberOfTerms, int);
  ///@}

  /**
   * Terms per channel in the textures of the last upload (0 before the
   * first render).
   */
  int GetNumberOfUploadedTerms() const;

  /**
   * How many times the textures were uploaded (each new model, model
   * modification, MaximumNumberOfTerms change or new window), and the
   * internal format of the last upload: "RGBA32F", "RGBA16F" or
   * "RGBA8_SNORM" (empty before the first).
   */
  int GetNumberOfTextureUploads() const;
  const char* GetTextureFormat() const;

  /**
   * The texture layers (four terms of one channel each) the last render
   * evaluated per fragment: those holding a term below NumberOfTerms whose
   * scale, geometry maps and PAFs are not all zero (0 before the first
   * render). Layers of terms beyond N, or of terms that are zero (an Int8
   * term of scale 0, a zero singular value), cost nothing.
   */
  int GetNumberOfEvaluatedLayers() const;

  ///@{
  /**
   * Terms of each channel to upload (at most the model's). Lower it to save
   * texture memory when fewer terms will ever be shown; the mapper asks its
   * model producer for just these (vtkBTFModelAlgorithm::REQUESTED_TERMS),
   * so a factorization upstream computes no more. Default all.
   */
  vtkSetClampMacro(MaximumNumberOfTerms, int, 1, VTK_INT_MAX);
  vtkGetMacro(MaximumNumberOfTerms, int);
  ///@}

  /**
   * The most layers (channels x ceil(terms / 4)) one pass evaluates: the
   * size of the shader's uniform array of per-layer scales.
   */
  static int GetMaximumNumberOfLayers() { return 192; }

  ///@{
  /**
   * The texture coordinates are multiplied by this before the geometry maps
   * are read (render time). Default (1, 1).
   */
  void SetTilingFactor(double u, double v);
  void SetTilingFactor(const double tiling[2]) { this->SetTilingFactor(tiling[0], tiling[1]); }
  vtkGetVector2Macro(TilingFactor, double);
  ///@}

  enum GeometryMapFilters
  {
    Nearest = 0,
    Linear = 1,
    Mipmap = 2
  };

  ///@{
  /**
   * How the geometry maps are sampled (render time): nearest texel,
   * bilinear, or trilinear over the mipmaps (default).
   */
  void SetGeometryMapFilter(int filter);
  vtkGetMacro(GeometryMapFilter, int);
  ///@}

  ///@{
  /**
   * The colour written is Exposure * radiance (render time), encoded to
   * sRGB when EncodeSRGB is on (default, as vtkBTFSoftwareRenderer's
   * unsigned char output) or left linear.
   */
  void SetExposure(double exposure);
  vtkGetMacro(Exposure, double);
  void SetEncodeSRGB(bool encode);
  vtkGetMacro(EncodeSRGB, bool);
  ///@}

  /**
   * Why the last render drew nothing (empty when it drew).
   */
  const char* GetLastError() const { return this->LastError.c_str(); }

  void ReleaseGraphicsResources(vtkWindow* window) override;

  /**
   * Also updates the model's producer.
   */
  void RenderPiece(vtkRenderer* ren, vtkActor* act) override;

protected:
  vtkBTFPolyDataMapper();
  ~vtkBTFPolyDataMapper() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;

  void RenderPieceStart(vtkRenderer* ren, vtkActor* act) override;
  void RenderPieceDraw(vtkRenderer* ren, vtkActor* act) override;
  void RenderPieceFinish(vtkRenderer* ren, vtkActor* act) override;
  void BuildBufferObjects(vtkRenderer* ren, vtkActor* act) override;
  bool GetNeedToRebuildShaders(vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* act) override;
  void ReplaceShaderNormal(
    std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* ren, vtkActor* act) override;
  void ReplaceShaderLight(
    std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* ren, vtkActor* act) override;
  void ReplaceShaderTCoord(
    std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* ren, vtkActor* act) override;
  void ReplaceShaderPositionVC(
    std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* ren, vtkActor* act) override;
  void SetMapperShaderParameters(vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* act) override;
  void SetLightingShaderParameters(
    vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* act) override;

  int InverseOmega = Analytic;
  int LookupTableSize = 256;
  bool Interpolate = true;
  int NumberOfTerms = 40;
  int MaximumNumberOfTerms = VTK_INT_MAX;
  double TilingFactor[2] = { 1.0, 1.0 };
  int GeometryMapFilter = Mipmap;
  double Exposure = 1.0;
  bool EncodeSRGB = true;
  int PAFEvaluation = PerPixel;
  bool DepthPrePass = false;
  std::string LastError;

private:
  vtkBTFPolyDataMapper(const vtkBTFPolyDataMapper&) = delete;
  void operator=(const vtkBTFPolyDataMapper&) = delete;

  // Checks the input and the model; sets LastError.
  bool CheckInputs(vtkBTFModel* model);
  // The texture upload's steps: the layout and format (checked against the
  // GL's limits), the per-term scales, the geometry maps with their mipmaps,
  // the PAF volume, the Omega^-1 lookup table.
  struct TextureLayout;
  bool UploadTextures(vtkRenderer* ren, vtkBTFModel* model);
  bool PlanTextures(
    vtkOpenGLRenderWindow* renWin, vtkBTFModel* model, int terms, TextureLayout& layout);
  void ComputeTermScales(vtkBTFModel* model, const TextureLayout& layout);
  bool UploadGeometryMaps(
    vtkOpenGLRenderWindow* renWin, vtkBTFModel* model, const TextureLayout& layout);
  bool UploadPAFs(vtkOpenGLRenderWindow* renWin, vtkBTFModel* model, const TextureLayout& layout);
  bool UploadOmegaLookup(vtkOpenGLRenderWindow* renWin);
  void UpdateLights(vtkRenderer* ren);
  // The layers to evaluate at the current NumberOfTerms, and their scales.
  void UpdateLayerList();
  void ReportError(const std::string& message);
  // PAFs per vertex: whether their varyings fit (sets LastError).
  bool CheckVaryings(vtkRenderer* ren);
  // The #defines of the BTF shaders.
  std::string GetShaderDefines() const;

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
