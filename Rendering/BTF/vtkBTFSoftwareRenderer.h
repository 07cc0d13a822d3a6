/**
 * @class   vtkBTFSoftwareRenderer
 * @brief   The intermediate texture of paper section 4.1: the BTF evaluated
 *          for the current camera and lights, texel by texel of a surface.
 *
 * Input 0 is a triangle surface with `TCoords`, `Normals` and `Tangents`
 * (vtkBTFSurfaceFrames makes them); its texture coordinates, in units of
 * BTF tiles (they span [0, tiling]), are injective over its triangles of
 * positive area (see below for those of zero area). Input 1
 * is the BTF: a sample on a regular Omega grid (vtkImageData with
 * `AngularGrid`) or a vtkBTFModel on such a grid.
 *
 * The output is a texture of (X * tilesU) x (Y * tilesV) texels, X x Y the
 * BTF's texels and tiles the extent of the tcoords (rounded up), at most
 * 2^26 texels (the surface samples take 100 bytes a texel): larger tcoords
 * are refused with the sizes and the limit, computed in floating point, so
 * that no tcoord overflows an int. Texel
 * (i, j) covers tcoord ((i + 1/2) / X, (j + 1/2) / Y); the surface point q
 * there, and its frame {T, B, N}, are found by rasterizing the
 * surface's triangles in tcoord space (computed once per surface); T is
 * the tangent orthonormalized against N, and B = N x T, or T x N where the
 * surface's optional `Bitangents` array (vtkBTFSurfaceFrames) points the
 * other way (texture coordinates that run against the surface's
 * orientation). Triangles of zero area in space come last and give their
 * frame only to texels that no other triangle covers: the seam strips that
 * vtkParametricFunctionSource adds for JoinU / JoinV (a default
 * vtkParametricTorus) join the points at u = 1 to the same places at u = 0,
 * so in tcoord space they run back across the whole texture, and drawn like
 * the others they would overwrite most texels with frames on the seam;
 * the collapsed triangles at a pole still fill the texels only they cover.
 *
 * Each frame, a texel's value is sum over the lights of intensity * colour *
 * f(x mod (X, Y), v_q, l_q) with v_q, l_q the directions to the camera and
 * the light in q's frame, f interpolated quadrilinearly over the angular
 * grid (or nearest) and, for a model, summed over NumberOfTerms terms.
 * For a model with LightCosineFactor, the value is also multiplied by the
 * cosine of l_q. Directional and positional lights are both used (a positional light's
 * direction is taken from q, without attenuation or cone).
 *
 * Below the horizon (v_q or l_q with z <= 0), a light contributes nothing:
 * the texel is black when seen from behind, and a light behind the surface
 * does not light it. Texels not covered by the surface are black with
 * alpha 0.
 *
 * Non-finite input is refused (RequestData fails with an error naming
 * where) instead of reaching the radiance or silently blackening it: a
 * value of the sample (vtkBTFSample::Validate: texel, image, channel) or of
 * the model's geometry maps or PAFs (channel, texel or image, term); the
 * surface's points, TCoords, Normals, Tangents or Bitangents (point); the
 * camera's position or direction of projection; a light that is on
 * (intensity, diffuse colour, position, focal point; its index in the
 * collection); Exposure. Finite inputs whose radiance at a texel is beyond
 * float (a value times a light's intensity, or a logarithmic colour model's
 * exponential) are refused too, naming the first such texel.
 *
 * The output's point data `Radiance` holds linear RGB (float); with
 * OutputScalarType VTK_UNSIGNED_CHAR the scalars are instead
 * sRGB(Exposure * radiance) as 8-bit RGBA, ready for vtkTexture.
 *
 * Progress (ProgressEvent) is reported row by row of texels, as the
 * fraction of the rows done; a progress observer may set AbortExecute, and
 * then the rows left are skipped and the output is empty.
 */

#ifndef vtkBTFSoftwareRenderer_h
#define vtkBTFSoftwareRenderer_h

#include "vtkBTFRenderingModule.h" // For export macro
#include "vtkImageAlgorithm.h"
#include "vtkSmartPointer.h" // For members

#include <memory> // For the surface samples
#include <vector> // For the scene lights

class vtkBTFAngularGrid;
class vtkCamera;
class vtkFloatArray;
class vtkImageData;
class vtkLightCollection;
class vtkPolyData;
struct vtkBTFSceneLight;

class VTKBTFRENDERING_EXPORT vtkBTFSoftwareRenderer : public vtkImageAlgorithm
{
public:
  static vtkBTFSoftwareRenderer* New();
  vtkTypeMacro(vtkBTFSoftwareRenderer, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The BTF (input 1): a sample on a grid or a model.
   */
  void SetBTFConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetBTFData(vtkDataObject* btf) { this->SetInputDataObject(1, btf); }
  ///@}

  ///@{
  /**
   * The camera and the lights of the scene (a renderer's active camera and
   * light collection). Changing them re-executes.
   */
  void SetCamera(vtkCamera* camera);
  vtkCamera* GetCamera();
  void SetLights(vtkLightCollection* lights);
  vtkLightCollection* GetLights();
  ///@}

  ///@{
  /**
   * Terms of a model to sum (clamped to what the model has). Default 40.
   * The renderer asks its model producer for just these terms
   * (vtkBTFModelAlgorithm::REQUESTED_TERMS), so a factorization upstream
   * computes no more.
   */
  vtkSetClampMacro(NumberOfTerms, int, 1, VTK_INT_MAX);
  vtkGetMacro(NumberOfTerms, int);
  ///@}

  ///@{
  /**
   * Quadrilinear interpolation over the angular grid (default) or nearest.
   */
  vtkSetMacro(Interpolate, bool);
  vtkGetMacro(Interpolate, bool);
  vtkBooleanMacro(Interpolate, bool);
  ///@}

  ///@{
  /**
   * VTK_FLOAT (default: linear radiance) or VTK_UNSIGNED_CHAR (sRGB of
   * Exposure * radiance, RGBA).
   */
  vtkSetMacro(OutputScalarType, int);
  vtkGetMacro(OutputScalarType, int);
  vtkSetMacro(Exposure, double);
  vtkGetMacro(Exposure, double);
  ///@}

  vtkMTimeType GetMTime() override;

protected:
  vtkBTFSoftwareRenderer();
  ~vtkBTFSoftwareRenderer() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  vtkSmartPointer<vtkCamera> Camera;
  vtkSmartPointer<vtkLightCollection> Lights;
  int NumberOfTerms = 40;
  bool Interpolate = true;
  int OutputScalarType = VTK_FLOAT;
  double Exposure = 1.0;

private:
  vtkBTFSoftwareRenderer(const vtkBTFSoftwareRenderer&) = delete;
  void operator=(const vtkBTFSoftwareRenderer&) = delete;

  struct SurfaceSamples;
  std::unique_ptr<SurfaceSamples> Samples;

  ///@{
  /**
   * The steps of RequestData, each false (with its error) when it refuses:
   * the BTF's texels per tile and angular grid; the camera and the lights
   * in world coordinates; the surface samples (redone when the surface or
   * the texels changed); the radiance of every texel (false when aborted);
   * the output's scalars from it.
   */
  bool ReadBTF(vtkDataObject* btf, int texels[2], vtkBTFAngularGrid* grid);
  bool GetScene(std::vector<vtkBTFSceneLight>& lights);
  bool UpdateSurfaceSamples(vtkPolyData* surface, const int texels[2]);
  bool ShadeTexels(vtkDataObject* btf, vtkBTFAngularGrid* grid,
    const std::vector<vtkBTFSceneLight>& lights, float* radiance);
  void StoreScalars(vtkImageData* output, vtkFloatArray* radiance);
  ///@}
};

#endif
