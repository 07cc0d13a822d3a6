/**
 * @class   vtkBTFHeightFieldSource
 * @brief   A BTF sample ray-traced from a periodic height field with an albedo.
 *
 * The source has no input. Its output is a BTF sample (see vtkBTFSample):
 * a vtkImageData of dimensions (X, Y, M) with the point data array `BTF`
 * (float RGB) and the field data `ViewDirections`, `LightDirections` and,
 * on a regular grid, `AngularGrid`.
 *
 * **Patterns.** The built-ins follow Table 2 of Liu et al. 2004, each with
 * its own RGB albedo so that sheets of the sample are readable:
 * - Tube: four parallel half-cylinders along y (radius 0.1 X) on a blue-grey
 *   floor.
 * - Hole: a plate of thickness 0.06 min(X, Y) with a 4 x 4 grid of round
 *   holes (radius 0.32 of the cell, a bevel one texel wide) over a dark floor.
 * - Bean: 4 x 4 staggered half-ellipsoids (semi-axes 0.42, 0.26 and 0.22 of
 *   the cell) at fixed orientations, in four colours, on a dark floor.
 * - Weave: a plain weave of four threads along x (red) and four along y
 *   (cream), elliptical cross-sections whose centre lines go over and under
 *   each other in alternation, over a dark floor.
 * - User: the height image (point scalars, first component, in texel units)
 *   and the optional albedo image (RGB in [0, 1]; unsigned char images are
 *   divided by 255; a single component is grey; without an image the albedo
 *   is 0.7 grey). Each image spans one period, which is the whole sample;
 *   pixel (p, q) of a W x H image is the node at ((p + 1/2) X / W,
 *   (q + 1/2) Y / H) in texel units.
 * Built-ins are sampled on a periodic node grid of Oversampling nodes per
 * texel (by default 2 in the fast mode, 4 in the exact mode); their albedo
 * is evaluated analytically at the hit point (the albedo image is for User
 * only). All heights are multiplied by HeightScale. The specular lobe
 * (SpecularAlbedo 0.1, SpecularExponent 32 by default) is the same for every
 * pattern.
 *
 * **Geometry.** Texel (i, j) covers [i, i+1] x [j, j+1] in texel units, with
 * height in texel units along +z. The fast mode's surface is the bilinear
 * interpolant of the node heights, periodic in x and y; its shading normal
 * is normalize(-gx, -gy, 1), where the gradient (gx, gy) is the bilinear
 * interpolant of per-node central differences (smooth shading over the
 * bilinear geometry). A primary ray for texel (i, j) runs along -v through a
 * point of the texel on the reference plane z = z_ref: with ReferencePlane
 * Top (the default) the highest node height, so flat tops stay still and
 * lower parts show parallax; with Mean the mean node height (the mean of the
 * surface); with Base the lowest. With Jitter off, a texel's rays are placed
 * on a fixed Hammersley pattern (one ray sits at the texel centre). With
 * Jitter on, the fast mode places each uniformly at random in the texel from
 * a hash of (Seed, texel, ray); the exact mode shifts the fixed pattern, with
 * wrap, by a random offset per texel from a hash of (Seed, texel), so that
 * the rays stay stratified (on Hole at 4 rays, 1.6 dB closer to a converged
 * reference than uniform rays). The same placement serves every view, and
 * every value depends only on its own (texel, view, light), so the output is
 * bit for bit the same for any number of threads.
 *
 * **Ray marching (Mode Fast, the default).** Primary rays march in steps of
 * half a node spacing (horizontally) from where they cross the highest node
 * height down to the lowest height, and the first crossing is refined by 16
 * bisections. The hit depends on (texel, view, ray) only, so it is traced
 * once per view and reused for every light.
 *
 * **Shadows (the fast mode's approximation).** For each light the visibility
 * of every node of the height grid is computed once by marching its shadow
 * ray (half a node spacing per step, periodic wrap, exit as soon as the ray
 * is above the maximum height). The visibility V at a hit is the bilinear
 * interpolation of those node values, so a shadow edge is placed to within
 * one node spacing (half a texel for built-ins) and drawn with a soft edge
 * of that width.
 *
 * **Exact mode (Mode Exact).** The surface is two triangles per cell of
 * the node grid, the cell of nodes (i, j) to (i + 1, j + 1) split along its
 * diagonal from node (i, j) to node (i + 1, j + 1): the piecewise-linear
 * interpolant of the same nodes, ray cast with Embree (robust, watertight
 * intersection), periodic (a ray leaving the period goes on from the
 * opposite side). A primary ray's first hit gives the point and its facet;
 * the shading normal is the facet's (ShadingNormals Facet, the default) or
 * the fast mode's interpolated normal (Interpolated). The point is lit by a
 * light where its facet faces the light and a shadow ray from it (offset
 * along the facet normal by 64 float steps of the field's size) meets no
 * triangle before it rises above the highest node or has gone 8 periods
 * horizontally: V is 0 or 1 per ray, so masking and shadows are exact for
 * the triangulated surface, within float precision, and only the average
 * over the texel's rays softens them. Embree builds the same hierarchy for
 * any number of threads, so the output is the same bit for bit for any
 * number of threads here too. The cost is a shadow ray per (texel, view,
 * light, ray) rather than one march per (node, light). The User pattern's
 * surface is the height image's own triangulation (it is not oversampled);
 * the built-ins' is that of their Oversampling nodes per texel, which
 * bounds how close either mode comes to the analytic pattern: at 2 nodes
 * per texel Hole's one-texel bevels keep the exact mode at 31.6 dB from a
 * converged reference however many rays, hence the exact mode's 4 (38 dB
 * with 64 rays), for 1.0 to 1.3 times the CPU time of 2 (Hole, Tube).
 *
 * **Shading.** A value is the radiance toward v under unit irradiance from
 * the direction l at normal incidence: for a hit with unit normal n and
 * albedo a,
 *
 *   f = V(l) max(0, n.l) [a / pi + ks (e + 8) / (8 pi) max(0, n.h)^e],
 *
 * with h = normalize(v + l), ks = SpecularAlbedo, e = SpecularExponent,
 * averaged over the rays of the texel. A flat field thus gives
 * a cos(theta_l) / pi plus the specular term. A view or light with z <= 0
 * gives 0.
 *
 * **Directions.** By default the output is the regular Omega grid of
 * AngularResolution (n_sv, n_tv, n_sl, n_tl), in the image order of
 * vtkBTFAngularGrid. With both ViewDirections and LightDirections set (M x 3
 * arrays, unit vectors, z >= -1e-6), image k is the pair (view k, light k)
 * and the output has no `AngularGrid`.
 *
 * Invalid parameters (texture size or angular resolution below 1, rays per
 * texel below 1, direction arrays missing one of the two, of other shapes or
 * lengths, non-unit or below the horizon, a User pattern without a height
 * image, non-finite heights or albedos) make RequestData fail with an error.
 * So do HeightScale, SpecularAlbedo or SpecularExponent not finite (the
 * setters clamp below at 0 only), a height or slope after HeightScale or a
 * specular peak ks (e + 8) / (8 pi) beyond the float range, more than
 * VTK_INT_MAX images or height nodes along a side, and sizes that need more
 * than the machine's physical memory: every size is checked in 64-bit
 * arithmetic before anything is allocated, and the message names the
 * parameter and the size. Running out of memory anyway is an error too,
 * never an abort.
 *
 * The work runs on vtkSMPTools over the node rows of each light's
 * visibility map, then over the texel rows of each view; progress is
 * reported, and AbortExecute checked, from the calling thread between
 * lights and between views. An aborted run leaves an empty output. The
 * cost of the default sample (128^2 texels x 4,096 images x 4 rays, 268 M
 * evaluations) in both modes, and both modes' error against exact
 * references at near-normal and grazing directions, are measured by
 * `scripts/benchmark.sh heightfield`.
 */

#ifndef vtkBTFHeightFieldSource_h
#define vtkBTFHeightFieldSource_h

#include "vtkBTFSourcesModule.h" // For export macro
#include "vtkImageAlgorithm.h"
#include "vtkSmartPointer.h" // For the image and direction members

#include <limits> // For the setters' upper bounds

class vtkDataArray;
class vtkImageData;

class VTKBTFSOURCES_EXPORT vtkBTFHeightFieldSource : public vtkImageAlgorithm
{
public:
  static vtkBTFHeightFieldSource* New();
  vtkTypeMacro(vtkBTFHeightFieldSource, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum PatternType
  {
    Tube = 0,
    Hole = 1,
    Bean = 2,
    Weave = 3,
    User = 4
  };

  ///@{
  /**
   * The height field: one of the built-ins or User. Default Tube.
   */
  vtkSetClampMacro(Pattern, int, Tube, User);
  vtkGetMacro(Pattern, int);
  void SetPatternToTube() { this->SetPattern(Tube); }
  void SetPatternToHole() { this->SetPattern(Hole); }
  void SetPatternToBean() { this->SetPattern(Bean); }
  void SetPatternToWeave() { this->SetPattern(Weave); }
  void SetPatternToUser() { this->SetPattern(User); }
  ///@}

  /**
   * Set the pattern by its name ("tube", "hole", "bean", "weave" or "user",
   * any case). Returns false, leaving the pattern unchanged, for another name.
   */
  bool SetPatternByName(const char* name);

  /**
   * The lower-case name of a pattern, or nullptr for an invalid value.
   */
  static const char* GetPatternName(int pattern);
  const char* GetPatternAsString() { return GetPatternName(this->Pattern); }

  ///@{
  /**
   * Texels of the sample, X x Y. Default 128 x 128.
   */
  vtkSetVector2Macro(TextureSize, int);
  vtkGetVector2Macro(TextureSize, int);
  ///@}

  ///@{
  /**
   * The regular Omega grid (n_sv, n_tv, n_sl, n_tl) used when no explicit
   * direction list is set. Default 8 x 8 x 8 x 8 = 4,096 images.
   */
  vtkSetVector4Macro(AngularResolution, int);
  vtkGetVector4Macro(AngularResolution, int);
  ///@}

  ///@{
  /**
   * An explicit list of (view, light) pairs: two M x 3 arrays of unit
   * directions. When both are set they replace the grid. Set both to nullptr
   * to go back to the grid.
   */
  virtual void SetViewDirections(vtkDataArray* directions);
  virtual void SetLightDirections(vtkDataArray* directions);
  vtkDataArray* GetViewDirections();
  vtkDataArray* GetLightDirections();
  ///@}

  ///@{
  /**
   * Primary rays per texel. Default 4.
   */
  vtkSetMacro(RaysPerTexel, int);
  vtkGetMacro(RaysPerTexel, int);
  ///@}

  ///@{
  /**
   * Seed of the ray placement. Default 1.
   */
  vtkSetMacro(Seed, unsigned int);
  vtkGetMacro(Seed, unsigned int);
  ///@}

  ///@{
  /**
   * Jitter the rays uniformly inside the texel (on, the default) or place
   * them on a fixed pattern (off).
   */
  vtkSetMacro(Jitter, bool);
  vtkGetMacro(Jitter, bool);
  vtkBooleanMacro(Jitter, bool);
  ///@}

  ///@{
  /**
   * The height image of the User pattern (2D, point scalars in texel units).
   */
  virtual void SetHeightImage(vtkImageData* image);
  vtkImageData* GetHeightImage();
  ///@}

  ///@{
  /**
   * The optional albedo image of the User pattern (2D, RGB in [0, 1]).
   */
  virtual void SetAlbedoImage(vtkImageData* image);
  vtkImageData* GetAlbedoImage();
  ///@}

  ///@{
  /**
   * Specular albedo ks of the normalized Blinn-Phong lobe. Default 0.1.
   */
  vtkSetClampMacro(SpecularAlbedo, double, 0.0, std::numeric_limits<double>::infinity());
  vtkGetMacro(SpecularAlbedo, double);
  ///@}

  ///@{
  /**
   * Specular exponent e. Default 32.
   */
  vtkSetClampMacro(SpecularExponent, double, 0.0, std::numeric_limits<double>::infinity());
  vtkGetMacro(SpecularExponent, double);
  ///@}

  ///@{
  /**
   * Factor on every height (the relief). Default 1.
   */
  vtkSetClampMacro(HeightScale, double, 0.0, std::numeric_limits<double>::infinity());
  vtkGetMacro(HeightScale, double);
  ///@}

  ///@{
  /**
   * Height-grid nodes per texel for the built-in patterns, 1 to 16, or 0
   * (the default) for the mode's own: 2 in the fast mode, 4 in the exact
   * mode.
   */
  vtkSetClampMacro(Oversampling, int, 0, 16);
  vtkGetMacro(Oversampling, int);
  ///@}

  /**
   * The nodes per texel a run uses: Oversampling, or for 0 the mode's own.
   */
  int GetEffectiveOversampling();

  enum ModeType
  {
    Fast = 0,
    Exact = 1
  };

  ///@{
  /**
   * How rays meet the surface: Fast (ray marching, visibility interpolated
   * from the height nodes; the default) or Exact (ray casting against the
   * triangles of the node grid with Embree, a shadow ray per hit).
   */
  vtkSetClampMacro(Mode, int, Fast, Exact);
  vtkGetMacro(Mode, int);
  void SetModeToFast() { this->SetMode(Fast); }
  void SetModeToExact() { this->SetMode(Exact); }
  ///@}

  enum NormalsType
  {
    Interpolated = 0,
    Facet = 1
  };

  ///@{
  /**
   * The shading normal of the exact mode: Facet (the normal of the hit
   * triangle; the default) or Interpolated (the fast mode's normal, from the
   * bilinear interpolant of per-node central differences). The fast mode
   * always interpolates.
   */
  vtkSetClampMacro(ShadingNormals, int, Interpolated, Facet);
  vtkGetMacro(ShadingNormals, int);
  void SetShadingNormalsToInterpolated() { this->SetShadingNormals(Interpolated); }
  void SetShadingNormalsToFacet() { this->SetShadingNormals(Facet); }
  ///@}

  enum ReferencePlaneType
  {
    Top = 0,
    Mean = 1,
    Base = 2
  };

  ///@{
  /**
   * The plane the primary rays are rectified to: texel (i, j)'s rays go
   * through points of [i, i+1] x [j, j+1] on z = the highest node height
   * (Top, the default: flat tops stay still), the mean node height (Mean:
   * the surface's mean, parallax on both sides) or the lowest (Base).
   */
  vtkSetClampMacro(ReferencePlane, int, Top, Base);
  vtkGetMacro(ReferencePlane, int);
  void SetReferencePlaneToTop() { this->SetReferencePlane(Top); }
  void SetReferencePlaneToMean() { this->SetReferencePlane(Mean); }
  void SetReferencePlaneToBase() { this->SetReferencePlane(Base); }
  ///@}

  /**
   * Fill image with the height field as the source sees it: the node grid
   * (dimensions NX x NY x 1, origin and spacing in texel units), point data
   * `Height` (float, after HeightScale) and `Albedo` (float RGB at the
   * nodes). Returns false, with an error, when the parameters are invalid.
   */
  bool GenerateHeightField(vtkImageData* image);

  /**
   * Number of (texel, view, light, ray) evaluations of the last run.
   */
  vtkGetMacro(NumberOfEvaluations, double);

  vtkMTimeType GetMTime() override;

protected:
  vtkBTFHeightFieldSource();
  ~vtkBTFHeightFieldSource() override;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Pattern = Tube;
  int TextureSize[2] = { 128, 128 };
  int AngularResolution[4] = { 8, 8, 8, 8 };
  int RaysPerTexel = 4;
  unsigned int Seed = 1;
  bool Jitter = true;
  double SpecularAlbedo = 0.1;
  double SpecularExponent = 32.0;
  double HeightScale = 1.0;
  int Oversampling = 0;
  int Mode = Fast;
  int ShadingNormals = Facet;
  int ReferencePlane = Top;
  double NumberOfEvaluations = 0.0;

  vtkSmartPointer<vtkDataArray> ViewDirections;
  vtkSmartPointer<vtkDataArray> LightDirections;
  vtkSmartPointer<vtkImageData> HeightImage;
  vtkSmartPointer<vtkImageData> AlbedoImage;

private:
  vtkBTFHeightFieldSource(const vtkBTFHeightFieldSource&) = delete;
  void operator=(const vtkBTFHeightFieldSource&) = delete;

  class Internals;
};

#endif
