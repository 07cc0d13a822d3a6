/**
 * @class   vtkBTFSplatGeometryMaps
 * @brief   Per-vertex geometry maps G' splatted into 2D geometry maps over a texture atlas.
 *
 * Liu et al. 2004, section 4.4: the geometry maps G'(x) that surface
 * synthesis (vtkBTFSurfaceSynthesis) leaves on the vertices of a retiled
 * mesh become X' x Y' x N x C texture maps over an atlas of the original
 * mesh (vtkBTFAtlas), so that vtkBTFPolyDataMapper renders the synthesized
 * BTF on the atlas mesh with the model's PAFs untouched.
 *
 * **Inputs.** Port 0: the retiled mesh (vtkPolyData triangles) with the
 * point array GeometryMapsArrayName (default vtkBTFSurfaceSynthesis's
 * `GeometryMaps`: C N_g components, component c N_g + i being term i of
 * channel c). Port 1 (SetAtlasConnection): the atlas mesh, triangles with
 * point texture coordinates `TCoords` (2 components; the active TCoords if
 * there is no array of that name) and optionally the cell array
 * ChartIdArrayName (default `ChartId`, as vtkBTFAtlas writes); without it
 * the charts are the connected components of the atlas mesh (through
 * shared points: an atlas is cut along its seams). Port 2
 * (SetModelConnection): the model the geometry maps came from, with C
 * channels and N >= N_g terms.
 *
 * **Texels.** The output texture has TextureSize[0] x TextureSize[1]
 * texels; texel (i, j) has its centre at (u, v) = ((i + 1/2) / X',
 * (j + 1/2) / Y') and is stored at i + X' j, as the mapper reads it
 * (repeated outside [0, 1]^2).
 *
 * **Charts.** Every texel belongs to one chart: the chart of the atlas
 * triangle that contains its centre; else of a triangle that touches its
 * square (so that every texel a chart touches, e.g. at a sharp corner, is
 * the chart's: with the atlas's gutter no other chart touches it); the
 * other texels (gutters, unused space) take the chart of the nearest such
 * texel (breadth-first over 8-neighbours, periodic, first come in texel
 * order: the Chebyshev distance, so that with a gutter of 2 texels or more
 * every texel a bilinear read inside a chart reaches is the chart's, the
 * one diagonally outside a chart's corner included; over 4-neighbours it
 * could go to the chart across the gutter). A splat only writes
 * texels of its own chart, and the hole filling stays within a chart, so no
 * texel mixes values of two charts: the gutters between charts are filled
 * with each chart's own values up to the middle of the gutter, and a box
 * mipmap level 2^k (the mapper's) mixes two charts only where a 2^k block
 * straddles that middle, i.e. not at the levels whose blocks are narrower
 * than half the atlas's gutter.
 *
 * **Splats.** Each retiled vertex p has an area A_p (a third of its
 * triangles') and a spacing h_p = sqrt(2 A_p / sqrt(3)) (the edge length of
 * an equilateral mesh with that vertex area). Its nearest atlas triangle
 * (CGAL AABB tree) gives its chart; every other chart with a triangle within
 * the splat's support radius R of p (a seam nearby; R includes the texel
 * prefilter's reach, converted to length by the nearest triangle's smallest
 * scale) gets a splat too, from its own nearest triangle, so that both sides
 * of a seam and their gutters see the same vertices. For a triangle with texture-space Jacobian M
 * (2 x 2, texels per unit length, from the plane of the triangle to the texture) the splat is
 * centred at the affine image of p's projection onto the triangle's plane
 * (extrapolated beyond the triangle's edges) and is, with d the offset of a
 * texel centre in texels:
 * - Gaussian (default; EWA, Heckbert 1989, Zwicker et al. 2001): the
 *   reconstruction kernel of standard deviation s h_p (s = FootprintScale)
 *   on the surface mapped through M, convolved with the texel prefilter
 *   (variance 1/4 texel^2): V = s^2 h_p^2 M M^T + I / 4, weight
 *   w = a_p exp(-d^T V^-1 d / 2) / (2 pi sqrt(det V)) for d^T V^-1 d <= 9
 *   (R = 3 sqrt(s^2 h_p^2 + 1/(4 m^2)), m the smallest scale of M);
 * - WindowedSinc (the paper's): a radial Lanczos-2 kernel
 *   sinc(r) sinc(r / 2), r = sqrt(d^T V^-1 d) < 2, with
 *   V = 4 s^2 h_p^2 M M^T + I / 4 (its first zero one spacing away for
 *   s = 1/2), scaled so that it integrates to a_p (R = 2 sqrt(4 s^2 h_p^2 +
 *   1/(4 m^2)));
 * where a_p = A_p |det M| is the vertex's area in texels, so that the
 * weights of a well covered texel sum to about 1. Each texel's value is
 * sum w G' / sum w (accumulated in double).
 *
 * **Holes.** Per chart, a pull-push (Gortler et al. 1996) over the chart's
 * texels: a texel with weight sum W has confidence min(1, 2 W) (W >= 1/2
 * keeps its splatted value exactly; W below 1e-3 counts as empty); each
 * coarser level takes the confidence-weighted mean of its 2 x 2 children of
 * the chart (confidence the clamped sum), and going back down each texel
 * becomes c v + (1 - c) v_up, v_up the bilinear interpolation of the
 * coarser level over its texels of the chart. Every value of this
 * reconstruction T is thus a convex combination of the chart's G' values.
 * A chart that no splat reaches (smaller than the vertex spacing,
 * far from every vertex) takes the G' of the retiled vertex nearest to its
 * first triangle's centroid (counted in SplatEmptyCharts).
 *
 * **Refinements.** The normalized kernel is a local mean of the vertices
 * (a vertex's own weight is about half of its texel's sum for the default
 * Gaussian), so T alone blurs G' at the vertex spacing and its readback
 * error levels off above zero however fine the texture. T is linear in the
 * values splatted (the weights and confidences do not depend on them), so
 * the filter splats coefficients c instead of G': c = G', then Refinements
 * times c <- c + G' - B T c, B the bilinear read at the retiled vertices
 * (the readback below), and outputs T c: Richardson's iteration towards the
 * maps that read back as G' at the vertices. A pass that does not lower
 * sum |G' - B T c|^2 is undone and ends the refinements (the windowed
 * sinc's negative lobes on irregular vertices can make T amplify the
 * residual); `SplatRefinements` counts the passes kept. The output is then
 * no longer a convex combination of G' values (it sharpens), but a
 * constant G' stays exactly constant (its residual is zero).
 *
 * **Output.** A vtkBTFModel of TextureSize with the geometry maps (terms
 * N_g to N - 1 zero) that shares the input model's PAFs, spectra and field
 * data (vtkBTFModel::AllocateSharingPAFs: the same arrays, not copies), with
 * field data arrays (one value each):
 * - `SplatMaximumDistance`: the largest distance of a retiled vertex from
 *   the atlas surface over the atlas's bounding-box diagonal;
 * - `SplatReadbackError`: the maps read back at every retiled vertex
 *   (bilinear, at the texture coordinates of its closest point on its
 *   nearest atlas triangle) against its G': sqrt(sum |read - G'|^2 /
 *   sum |G'|^2) over all vertices and components (the relative RMSE);
 * - `SplatSeamJump`: at the atlas points where charts meet (points of
 *   different charts at the same position), the RMS over pairs of charts of
 *   |read_a - read_b| (all components), read bilinearly at each chart's
 *   texture coordinates of the point; `SplatInteriorJump`: the RMS of
 *   |v_a - v_b| over pairs of horizontally or vertically adjacent texels
 *   whose centres lie in triangles of the same chart (the variation between
 *   interior neighbours one texel apart); 0 when there are no such pairs;
 * - `SplatCoverage`: the share of the texels whose centres lie in atlas
 *   triangles that splats covered (W >= 1/2) before the hole filling;
 * - `SplatEmptyCharts`, `SplatRefinements`, `SplatSeconds`.
 *
 * **Refused** (an error, a failed RequestData, an empty output): a retiled
 * vertex farther from the atlas surface than MaximumDistance (a fraction of
 * the atlas's bounding-box diagonal; the message gives the distance and the
 * vertex); missing or non-finite geometry maps or texture coordinates;
 * polygons that are not triangles; a number of G' components that is not
 * C N_g with N_g <= N for the model's C channels and N terms; a ChartId
 * array of the wrong size or with negative values.
 *
 * The output does not depend on a consumer's terms request (the mapper's
 * MaximumNumberOfTerms): the model input is updated with its own terms.
 *
 * @sa vtkBTFTransferOrientation, which gives the atlas mesh the tangents of
 * the orientation field the synthesis followed.
 */

#ifndef vtkBTFSplatGeometryMaps_h
#define vtkBTFSplatGeometryMaps_h

#include "vtkBTFAtlasModule.h" // For export macro
#include "vtkBTFModelAlgorithm.h"

class vtkBTFModel;
class vtkPolyData;

class VTKBTFATLAS_EXPORT vtkBTFSplatGeometryMaps : public vtkBTFModelAlgorithm
{
public:
  static vtkBTFSplatGeometryMaps* New();
  vtkTypeMacro(vtkBTFSplatGeometryMaps, vtkBTFModelAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Names of the output's field data arrays (see the class description).
   */
  static const char* MAXIMUM_DISTANCE() { return "SplatMaximumDistance"; }
  static const char* READBACK_ERROR() { return "SplatReadbackError"; }
  static const char* SEAM_JUMP() { return "SplatSeamJump"; }
  static const char* INTERIOR_JUMP() { return "SplatInteriorJump"; }
  static const char* COVERAGE() { return "SplatCoverage"; }
  static const char* EMPTY_CHARTS() { return "SplatEmptyCharts"; }
  static const char* REFINEMENTS() { return "SplatRefinements"; }
  static const char* SECONDS() { return "SplatSeconds"; }
  ///@}

  enum Kernels
  {
    Gaussian = 0,
    WindowedSinc = 1
  };

  ///@{
  /**
   * Connections: the retiled mesh (port 0), the atlas mesh (port 1), the
   * model (port 2).
   */
  void SetAtlasConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetAtlasData(vtkPolyData* atlas);
  void SetModelConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(2, output); }
  void SetModelData(vtkBTFModel* model);
  ///@}

  ///@{
  /**
   * The output texture's width and height in texels, 1 to 32768. Default
   * 1024 x 1024 (vtkBTFAtlas's default).
   */
  vtkSetVector2Macro(TextureSize, int);
  vtkGetVector2Macro(TextureSize, int);
  ///@}

  ///@{
  /**
   * The splat kernel: Gaussian (EWA, default) or WindowedSinc.
   */
  vtkSetClampMacro(Kernel, int, Gaussian, WindowedSinc);
  vtkGetMacro(Kernel, int);
  void SetKernelToGaussian() { this->SetKernel(Gaussian); }
  void SetKernelToWindowedSinc() { this->SetKernel(WindowedSinc); }
  ///@}

  ///@{
  /**
   * The kernel's size s on the surface in units of the vertex spacing (the
   * Gaussian's standard deviation; half the windowed sinc's lobe). In
   * [0.05, 4]; default 0.5.
   */
  vtkSetClampMacro(FootprintScale, double, 0.05, 4.0);
  vtkGetMacro(FootprintScale, double);
  ///@}

  ///@{
  /**
   * The number of refinements, 0 to 100: each splats the residual of the
   * texture read back at the retiled vertices (see the class description).
   * Default 8: on bunny00 at 248,281 vertices at 1024^2 with the
   * Gaussian, the synthesized bean's G' (the least coherent of the main
   * job's three) reads back within 3.24 % after 4 passes, 1.77 % after 8
   * and 0.66 % after 16, for 10, 16 and 28 s; the benchmark's
   * texture-scale G' 3.8 % -> 0.96 % after 4. 0 gives the plain normalized
   * splat.
   */
  vtkSetClampMacro(Refinements, int, 0, 100);
  vtkGetMacro(Refinements, int);
  ///@}

  ///@{
  /**
   * The largest distance of a retiled vertex from the atlas surface, as a
   * fraction of the atlas's bounding-box diagonal. Default 0.001.
   */
  vtkSetMacro(MaximumDistance, double);
  vtkGetMacro(MaximumDistance, double);
  ///@}

  ///@{
  /**
   * The retiled mesh's point array of geometry maps. Default
   * `GeometryMaps` (vtkBTFSurfaceSynthesis::GEOMETRY_MAPS()).
   */
  vtkSetStringMacro(GeometryMapsArrayName);
  vtkGetStringMacro(GeometryMapsArrayName);
  ///@}

  ///@{
  /**
   * The atlas mesh's cell array of chart ids. Default `ChartId`
   * (vtkBTFAtlas::CHART_ID()).
   */
  vtkSetStringMacro(ChartIdArrayName);
  vtkGetStringMacro(ChartIdArrayName);
  ///@}

  /**
   * The output does not depend on a terms request: 0.
   */
  int TermsForRequest(int requested) override;

protected:
  vtkBTFSplatGeometryMaps();
  ~vtkBTFSplatGeometryMaps() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestUpdateExtent(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  int TextureSize[2] = { 1024, 1024 };
  int Kernel = Gaussian;
  double FootprintScale = 0.5;
  int Refinements = 8;
  double MaximumDistance = 0.001;
  char* GeometryMapsArrayName = nullptr;
  char* ChartIdArrayName = nullptr;

private:
  vtkBTFSplatGeometryMaps(const vtkBTFSplatGeometryMaps&) = delete;
  void operator=(const vtkBTFSplatGeometryMaps&) = delete;
};

#endif
