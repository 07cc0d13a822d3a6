/**
 * @class   vtkBTFAtlas
 * @brief   Automatic texture atlas of a triangle mesh: disk charts, each
 *          parameterized with CGAL and packed into [0, 1]^2 with a gutter.
 *
 * The input is a vtkPolyData surface. It first goes through
 * vtkBTFCleanSurface::CleanSurface: what that refuses (an empty input,
 * coordinates that are not finite, non-manifold edges, a surface that cannot
 * be oriented) this filter refuses with the same one-line message, and what
 * it repairs (isolated vertices dropped, points merged, zero-area and
 * duplicate triangles removed, orientation made consistent, non-manifold
 * vertices split) is repaired and counted in the output's Clean* field data
 * arrays (see vtkBTFCleanSurface).
 *
 * Charts:
 * 1. Seams: an edge whose two triangles' normals differ by more than
 *    SeamAngle (degrees) is never crossed by a chart, nor is a border edge.
 * 2. Growth: a chart grows from a seed triangle over the edges that are not
 *    seams, cheapest first (cost 1 - n.N, N the chart's area-weighted mean
 *    normal), taking a triangle only if its normal is within
 *    MaximumChartAngle of N (a normal cone). Triangles left over seed new
 *    charts, in id order.
 * 3. NumberOfLloydIterations times (as in D-charts / variational shape
 *    approximation): every chart is reseeded at its most central triangle
 *    (deepest from its boundary, then closest to its mean normal) and all
 *    charts regrow together against their fixed mean normals, cheapest first
 *    (cost 1 - n.N plus Compactness times the squared distance from the
 *    seed over the chart's area / pi, for round charts).
 * 4. Border teeth: a face with two or three of its neighbours (across
 *    edges that are not seams) in one other chart moves there when its
 *    normal is in that chart's cone and it is not its chart's last face, up
 *    to 4 passes; growth on a coarse mesh leaves such one-face teeth, which
 *    cost texture room.
 * 5. Merging: neighbouring charts are merged, smallest first and into the
 *    neighbour with the longest shared (non-seam) boundary, while all the
 *    triangles of the union stay within MaximumChartAngle of its mean normal
 *    and the union is no less round (perimeter^2 / area) than the less round
 *    of the two.
 * 6. Disks: a chart is kept only if it is a topological disk (edge-connected,
 *    Euler characteristic V - E + F = 1, one boundary loop that passes each
 *    of its vertices once); any other chart is split in two (triangles
 *    assigned to the nearer of its two most distant triangles, by hops across
 *    its edges) until every piece is a disk.
 *
 * Parameterization: each chart is flattened with CGAL's
 * Surface_mesh_parameterization, by Method: LSCM (LSCM_parameterizer_3,
 * free border on two far vertices), ARAP (ARAP_parameterizer_3, lambda 1000,
 * 50 iterations) or BEST (default: both, keeping the one with the smaller
 * chart L2 stretch; a method that flips a triangle, whose flattened border
 * meets itself (a chart winding over itself with no triangle flipped, as a
 * spiral ramp does) or that fails loses). A chart that neither method
 * flattens so is split in two (as above) and tried again (counted in
 * AtlasSplitCharts).
 *
 * Packing: every chart is scaled so that its area in the plane equals its
 * 3D area (a uniform texel density) and rotated to its minimum-area bounding
 * rectangle. The charts are placed one by one, largest first (by the longer
 * side of their rectangles, by the rectangles' areas or by the shorter
 * side), into a TextureSize x TextureSize texture, each in the best of its
 * four 90-degree orientations among the positions where its texels
 * (rasterized conservatively as a column profile: the runs of texels it
 * touches in each column, so that its own mouths and bays stay free) are
 * free: the texture keeps the taken rows of each column as intervals, so a
 * chart nests into the hollows of the ones below and drops into the holes
 * under their overhangs and inside their bends. Best is where the chart's
 * middle row comes lowest, or its bottom row, or its top row (three
 * placement rules), then leftmost. Of the nine layouts (three orders, three
 * rules), the one that fits at the largest common scale is kept (bisection
 * for the first; each later one only when it fits just above the best scale
 * so far).
 * Between the texels that two charts touch there are then at least Gutter
 * texels that no chart touches, and Gutter texels at the texture's border.
 *
 * Refused (an error and a failed RequestData, with an empty output): what
 * vtkBTFCleanSurface refuses; a TextureSize too small for the charts and the
 * gutter (the message gives the smallest TextureSize that works); a
 * connected component that would cover less than one texel (the message
 * gives its triangle count, its texel area and about the TextureSize that
 * would give it one, estimated from the scale at this size); parameters out
 * of range.
 *
 * Output: the cleaned mesh cut along the chart seams: one output point per
 * (chart, cleaned point) pair, the points of chart 0 first; the triangles in
 * the cleaned mesh's order, on the points of their chart. Point data: the
 * cleaned mesh's (from the point each output point stands for), the texture
 * coordinates TCOORDS() (float, 2 components, in [0, 1]^2, set as the active
 * TCoords) and ORIGINAL_POINT_IDS() (vtkIdTypeArray): for each output point
 * the id of the input point it stands for (for merged points, the lowest id
 * of those merged). Cell data: CHART_ID() (vtkIntArray, 0 to charts - 1).
 * Field data: the input's, the cleaning counts, and one-value
 * vtkDoubleArrays named by the constants below.
 *
 * Stretch (Sander et al. 2001): for a triangle with Jacobian J of the map
 * from texture to surface, L2 = sqrt((G^2 + g^2) / 2) and Linf = G, G >= g
 * the singular values of J; over the mesh L2 = sqrt(sum A L2^2 / sum A)
 * weighted by 3D area A, Linf the largest; both multiplied by
 * sqrt(total texture area / total 3D area), so that a map that is an
 * isometry up to one global scale gives 1 (and L2 >= 1 for any map).
 */

#ifndef vtkBTFAtlas_h
#define vtkBTFAtlas_h

#include "vtkBTFAtlasModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

class VTKBTFATLAS_EXPORT vtkBTFAtlas : public vtkPolyDataAlgorithm
{
public:
  static vtkBTFAtlas* New();
  vtkTypeMacro(vtkBTFAtlas, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Names of the output's arrays: point texture coordinates, the input point
   * of each output point, the chart of each triangle.
   */
  static const char* TCOORDS() { return "TCoords"; }
  static const char* ORIGINAL_POINT_IDS() { return "OriginalPointIds"; }
  static const char* CHART_ID() { return "ChartId"; }
  ///@}

  ///@{
  /**
   * Names of the output's field data arrays (one value each):
   * - CHARTS: the number of charts;
   * - UTILIZATION: the charts' area in texels over the texture's
   *   (TextureSize^2);
   * - STRETCH_L2, STRETCH_LINF: Sander et al.'s stretch (see above);
   * - TEXELS_PER_UNIT_LENGTH: texels per unit of length on the surface
   *   (the same in every chart);
   * - LSCM_CHARTS, ARAP_CHARTS: charts flattened by each method;
   * - SPLIT_CHARTS: splits of charts that were not disks or could not be
   *   flattened without flipped triangles or an overlapping border;
   * - FLIPPED_TRIANGLES: triangles of negative or zero area in texture
   *   space (0 unless a chart of one triangle degenerates);
   * - SECONDS: the wall-clock time of the whole filter.
   */
  static const char* CHARTS() { return "AtlasCharts"; }
  static const char* UTILIZATION() { return "AtlasUtilization"; }
  static const char* STRETCH_L2() { return "AtlasStretchL2"; }
  static const char* STRETCH_LINF() { return "AtlasStretchLInf"; }
  static const char* TEXELS_PER_UNIT_LENGTH() { return "AtlasTexelsPerUnitLength"; }
  static const char* LSCM_CHARTS() { return "AtlasLSCMCharts"; }
  static const char* ARAP_CHARTS() { return "AtlasARAPCharts"; }
  static const char* SPLIT_CHARTS() { return "AtlasSplitCharts"; }
  static const char* FLIPPED_TRIANGLES() { return "AtlasFlippedTriangles"; }
  static const char* SECONDS() { return "AtlasSeconds"; }
  ///@}

  enum
  {
    BEST = 0,
    LSCM = 1,
    ARAP = 2
  };

  ///@{
  /**
   * The texture's width and height in texels. 1 to 32768; default 1024.
   */
  vtkSetMacro(TextureSize, int);
  vtkGetMacro(TextureSize, int);
  ///@}

  ///@{
  /**
   * Texels kept free between charts and at the texture's border. 0 to 64;
   * default 2.
   */
  vtkSetMacro(Gutter, int);
  vtkGetMacro(Gutter, int);
  ///@}

  ///@{
  /**
   * Half-angle (degrees) of a chart's normal cone. In (0, 90); default 75.
   */
  vtkSetMacro(MaximumChartAngle, double);
  vtkGetMacro(MaximumChartAngle, double);
  ///@}

  ///@{
  /**
   * Edges whose triangles' normals differ by more than this (degrees) are
   * seams. In (0, 180]; default 90 (180: no seams but the borders).
   */
  vtkSetMacro(SeamAngle, double);
  vtkGetMacro(SeamAngle, double);
  ///@}

  ///@{
  /**
   * Weight of the distance from the seed in the cost of the Lloyd regrowth:
   * cost = 1 - n.N + Compactness d^2 / (A / pi), d the distance between the
   * triangle's and the seed's centroids, A the chart's area before the
   * iteration. Rounder charts fill their bounding rectangles better. 0 to
   * 100; default 0.2 (0: by normals alone).
   */
  vtkSetMacro(Compactness, double);
  vtkGetMacro(Compactness, double);
  ///@}

  ///@{
  /**
   * Reseed-and-regrow iterations of the charting. 0 to 20; default 3.
   */
  vtkSetMacro(NumberOfLloydIterations, int);
  vtkGetMacro(NumberOfLloydIterations, int);
  ///@}

  ///@{
  /**
   * How charts are flattened: BEST (default), LSCM or ARAP.
   */
  vtkSetClampMacro(Method, int, BEST, ARAP);
  vtkGetMacro(Method, int);
  void SetMethodToBest() { this->SetMethod(BEST); }
  void SetMethodToLSCM() { this->SetMethod(LSCM); }
  void SetMethodToARAP() { this->SetMethod(ARAP); }
  ///@}

protected:
  vtkBTFAtlas() = default;
  ~vtkBTFAtlas() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int TextureSize = 1024;
  int Gutter = 2;
  double MaximumChartAngle = 75.0;
  double SeamAngle = 90.0;
  double Compactness = 0.2;
  int NumberOfLloydIterations = 3;
  int Method = BEST;

private:
  vtkBTFAtlas(const vtkBTFAtlas&) = delete;
  void operator=(const vtkBTFAtlas&) = delete;
};

#endif
