/**
 * @class   vtkBTFRetile
 * @brief   Dense isotropic retiling of a target surface (paper 3.3).
 *
 * The paper synthesizes the surface geometry maps on the vertices of a
 * densely retiled target surface (about 250,000 vertices). This filter
 * retiles with CGAL's isotropic remeshing
 * (CGAL::Polygon_mesh_processing::isotropic_remeshing: edge splits,
 * collapses, flips, tangential relaxation, projection onto the input) to a
 * uniform edge length, given directly (TargetEdgeLength) or derived from a
 * vertex count (TargetNumberOfVertices).
 *
 * The input first goes through vtkBTFCleanSurface (the same checks, repairs
 * and errors; its field data arrays come along). Every vertex the remeshing
 * creates or moves is projected onto the cleaned input (the closest point on
 * the same connected component), throughout all passes. Borders stay:
 * their edges are split and collapsed along the border only, their vertices
 * slide along it (and go back onto the input's border after each
 * iteration), and the vertices where a border turns by more than 30 degrees
 * (the corners of a patch) do not move at all. With FeatureAngle above 0,
 * edges whose two triangles' normals differ by more than that angle (CGAL's
 * detect_sharp_edges) are kept the same way, the vertices where such edges
 * end or branch being corners: sharp creases and tips survive, at some cost
 * in triangle quality near them. With ProtectBorders on, border (and
 * feature) edges longer than the target are split first and then none is
 * split or collapsed again, and no border vertex moves, so that every input
 * border vertex stays.
 *
 * For a vertex count V, the edge length of a first pass is
 * L = sqrt(c 2 A / (sqrt(3) V)) for the area A (an equilateral mesh of edge L
 * has 2 A / (sqrt(3) L^2) vertices; c = 1.18 is how many more vertices
 * CGAL's thresholds, splits above 4/3 L and collapses below 4/5 L, leave, as
 * measured on bunny00 at 30,000 and 250,000 vertices). While the count is
 * more than VertexCountTolerance away from V, the input is retiled again,
 * at most MaximumNumberOfPasses passes in all, the last one kept. From the
 * second pass on, the input's edges are first split to at most L / 2: on a
 * regular input whose edges are near L, CGAL's band of accepted lengths
 * leaves many as they are and the count hardly follows L, while from split
 * edges it goes as 1 / L^2. The second pass uses the first pass's L, later
 * passes scale it by sqrt(count / V).
 *
 * The output is the retiled surface (triangles, double points) with point
 * normals `Normals` (unit, consistent with the triangles' orientation,
 * outward on closed components) and one-value field data arrays:
 * - `RetileVertexCount` (vtkIdType) and `RetilePasses`;
 * - `RetileTargetEdgeLength` (of the last pass) and `RetileMeanEdgeLength`;
 * - `RetileMinimumAngle`: the smallest angle of any triangle, degrees;
 * - `RetileEdgeLengthSpread`: 3 components, the edge lengths' standard
 *   deviation, minimum and maximum, each over their mean;
 * - `RetileHausdorffDistance`: the symmetric Hausdorff distance between the
 *   retiled and the cleaned input surface over the input's bounding-box
 *   diagonal, by CGAL's approximate_Hausdorff_distance in both directions
 *   (the vertices, and points on a grid of spacing L/2 on the edges and
 *   faces of the mesh sampled);
 * - `RetileSeconds`: the wall time of the retiling and the measurements.
 * The input's point data, which do not carry over to new vertices, are
 * dropped.
 *
 * When the Hausdorff distance is above MaximumHausdorffDistance (a fraction
 * of the diagonal) the output is emptied and an error gives both: the
 * retiling left the input's shape (too coarse an edge length for its
 * detail). A target that would give more than MaximumNumberOfVertices
 * vertices is refused before any work.
 *
 * Progress is reported after each remeshing iteration; an abort between
 * iterations leaves an empty output.
 */

#ifndef vtkBTFRetile_h
#define vtkBTFRetile_h

#include "vtkBTFSynthesisModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

class VTKBTFSYNTHESIS_EXPORT vtkBTFRetile : public vtkPolyDataAlgorithm
{
public:
  static vtkBTFRetile* New();
  vtkTypeMacro(vtkBTFRetile, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Names of the output's field data arrays.
   */
  static const char* VERTEX_COUNT() { return "RetileVertexCount"; }
  static const char* PASSES() { return "RetilePasses"; }
  static const char* TARGET_EDGE_LENGTH() { return "RetileTargetEdgeLength"; }
  static const char* MEAN_EDGE_LENGTH() { return "RetileMeanEdgeLength"; }
  static const char* MINIMUM_ANGLE() { return "RetileMinimumAngle"; }
  static const char* EDGE_LENGTH_SPREAD() { return "RetileEdgeLengthSpread"; }
  static const char* HAUSDORFF_DISTANCE() { return "RetileHausdorffDistance"; }
  static const char* SECONDS() { return "RetileSeconds"; }
  ///@}

  ///@{
  /**
   * The edge length to retile to, in the input's units. 0 (the default)
   * derives it from TargetNumberOfVertices. Must be finite and not negative.
   */
  vtkSetMacro(TargetEdgeLength, double);
  vtkGetMacro(TargetEdgeLength, double);
  ///@}

  ///@{
  /**
   * The vertex count to retile to, used when TargetEdgeLength is 0. Default
   * 250,000 (the paper's "over 250k vertices").
   */
  vtkSetMacro(TargetNumberOfVertices, vtkIdType);
  vtkGetMacro(TargetNumberOfVertices, vtkIdType);
  ///@}

  ///@{
  /**
   * How far the vertex count may be from TargetNumberOfVertices, as a
   * fraction of it, before another pass. In (0, 1); default 0.03.
   */
  vtkSetMacro(VertexCountTolerance, double);
  vtkGetMacro(VertexCountTolerance, double);
  ///@}

  ///@{
  /**
   * Passes at most for a vertex count (1 to 10; default 4). A given
   * TargetEdgeLength takes one pass.
   */
  vtkSetMacro(MaximumNumberOfPasses, int);
  vtkGetMacro(MaximumNumberOfPasses, int);
  ///@}

  ///@{
  /**
   * Remeshing iterations per pass (1 to 100; default 3).
   */
  vtkSetMacro(NumberOfIterations, int);
  vtkGetMacro(NumberOfIterations, int);
  ///@}

  ///@{
  /**
   * Keep edges whose two triangles' normals differ by more than this angle,
   * in degrees, as feature lines (see the class description). 0 (the default) keeps none.
   * In [0, 180).
   */
  vtkSetMacro(FeatureAngle, double);
  vtkGetMacro(FeatureAngle, double);
  ///@}

  ///@{
  /**
   * Keep every input border vertex (see the class description). Default
   * off.
   */
  vtkSetMacro(ProtectBorders, vtkTypeBool);
  vtkGetMacro(ProtectBorders, vtkTypeBool);
  vtkBooleanMacro(ProtectBorders, vtkTypeBool);
  ///@}

  ///@{
  /**
   * The largest Hausdorff distance accepted, as a fraction of the input's
   * bounding-box diagonal. Positive; default 0.001 (0.1 %).
   */
  vtkSetMacro(MaximumHausdorffDistance, double);
  vtkGetMacro(MaximumHausdorffDistance, double);
  ///@}

  ///@{
  /**
   * The largest vertex count a target may ask for (estimated from the
   * area before any work). Default 20,000,000.
   */
  vtkSetMacro(MaximumNumberOfVertices, vtkIdType);
  vtkGetMacro(MaximumNumberOfVertices, vtkIdType);
  ///@}

protected:
  vtkBTFRetile() = default;
  ~vtkBTFRetile() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double TargetEdgeLength = 0.0;
  vtkIdType TargetNumberOfVertices = 250000;
  double VertexCountTolerance = 0.03;
  int MaximumNumberOfPasses = 4;
  int NumberOfIterations = 3;
  double FeatureAngle = 0.0;
  vtkTypeBool ProtectBorders = false;
  double MaximumHausdorffDistance = 0.001;
  vtkIdType MaximumNumberOfVertices = 20000000;

private:
  vtkBTFRetile(const vtkBTFRetile&) = delete;
  void operator=(const vtkBTFRetile&) = delete;
};

#endif
