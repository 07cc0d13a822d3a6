/**
 * @class   vtkBTFCleanSurface
 * @brief   Checks and repairs a triangle surface for retiling and direction fields.
 *
 * The surface checks that vtkBTFRetile and vtkBTFOrientationField run on
 * their input, as a filter of its own. The input is a vtkPolyData surface;
 * the output is a consistently oriented, edge-manifold triangle surface.
 *
 * Refused, with an error naming the problem (and RequestData failing):
 * - an empty input (no points, or no polygons or strips);
 * - a point with a coordinate that is not finite;
 * - non-manifold edges (an edge shared by more than two triangles): the
 *   message gives their number;
 * - a surface that cannot be oriented (a Möbius band);
 * - an input where no triangle of nonzero area is left after the repairs.
 *
 * Repaired, in this order, each counted (see the Get methods and the field
 * data arrays below):
 * 1. polygons and strips are triangulated (vtkTriangleFilter); vertex and
 *    line cells are dropped (CleanDroppedCells);
 * 2. points closer than MergeTolerance times the bounding-box diagonal are
 *    merged into the one of lowest id (CleanMergedPoints), which stitches the
 *    seams of parametric surfaces and the cracks of a soup;
 * 3. triangles with a repeated corner after the merge are removed
 *    (CleanCollapsedTriangles), and of triangles on the same three points all
 *    but the first (CleanDuplicateTriangles);
 * 4. points that no triangle uses are removed (CleanUnreferencedPoints);
 * 5. triangles are flipped to a consistent orientation over each connected
 *    component (CleanFlippedTriangles): the orientation that most of the
 *    component's triangles already have is kept, except that a closed
 *    component is oriented to enclose a positive volume (outward normals);
 * 6. a non-manifold vertex (two or more fans of triangles meeting at one
 *    point) is split into one point per fan (CleanSplitVertices; CGAL's
 *    orient_polygon_soup);
 * 7. triangles of zero area (collinear corners) are removed by edge
 *    collapses and flips that keep the surface closed where it was
 *    (CGAL::Polygon_mesh_processing::remove_degenerate_faces;
 *    CleanDegenerateTriangles). Should CGAL leave some, a warning says how
 *    many.
 *
 * Open surfaces keep their borders (CleanBorderEdges counts the border
 * edges) and surfaces of several pieces keep all of them (CleanComponents).
 * A surface that needs none of the repairs comes out with the same points in
 * the same order and the same triangles.
 *
 * The output's points keep the input's precision and order (less the
 * merged and removed ones, split vertices appended at the end). Point data
 * come from the input point each output point stands for; when any triangle
 * was flipped, the input's normals no longer match and are dropped. Cell
 * data are dropped. The field data are the input's plus one-value arrays
 * named by the constants below (vtkIdTypeArray).
 */

#ifndef vtkBTFCleanSurface_h
#define vtkBTFCleanSurface_h

#include "vtkBTFSynthesisModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

#include <string> // For Problem

class VTKBTFSYNTHESIS_EXPORT vtkBTFCleanSurface : public vtkPolyDataAlgorithm
{
public:
  static vtkBTFCleanSurface* New();
  vtkTypeMacro(vtkBTFCleanSurface, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Names of the output's field data arrays (one value each).
   */
  static const char* DROPPED_CELLS() { return "CleanDroppedCells"; }
  static const char* MERGED_POINTS() { return "CleanMergedPoints"; }
  static const char* COLLAPSED_TRIANGLES() { return "CleanCollapsedTriangles"; }
  static const char* DUPLICATE_TRIANGLES() { return "CleanDuplicateTriangles"; }
  static const char* UNREFERENCED_POINTS() { return "CleanUnreferencedPoints"; }
  static const char* FLIPPED_TRIANGLES() { return "CleanFlippedTriangles"; }
  static const char* SPLIT_VERTICES() { return "CleanSplitVertices"; }
  static const char* DEGENERATE_TRIANGLES() { return "CleanDegenerateTriangles"; }
  static const char* COMPONENTS() { return "CleanComponents"; }
  static const char* BORDER_EDGES() { return "CleanBorderEdges"; }
  ///@}

  ///@{
  /**
   * Points closer than this fraction of the bounding-box diagonal are
   * merged. 0 merges only points at exactly the same place. Must be finite
   * and in [0, 0.01]. Default 1e-9.
   */
  vtkSetMacro(MergeTolerance, double);
  vtkGetMacro(MergeTolerance, double);
  ///@}

  /**
   * Cleans input into output as the filter does, for other filters to run
   * the same checks: false when the input is refused, with the reason in
   * GetProblem() (nothing is printed).
   */
  bool CleanSurface(vtkPolyData* input, vtkPolyData* output);

  /**
   * Why the last run refused its input; empty after a success.
   */
  const char* GetProblem() const { return this->Problem.c_str(); }

  ///@{
  /**
   * Of the last run, as in the field data arrays of the same names.
   */
  vtkGetMacro(NumberOfDroppedCells, vtkIdType);
  vtkGetMacro(NumberOfMergedPoints, vtkIdType);
  vtkGetMacro(NumberOfCollapsedTriangles, vtkIdType);
  vtkGetMacro(NumberOfDuplicateTriangles, vtkIdType);
  vtkGetMacro(NumberOfUnreferencedPoints, vtkIdType);
  vtkGetMacro(NumberOfFlippedTriangles, vtkIdType);
  vtkGetMacro(NumberOfSplitVertices, vtkIdType);
  vtkGetMacro(NumberOfDegenerateTriangles, vtkIdType);
  vtkGetMacro(NumberOfComponents, vtkIdType);
  vtkGetMacro(NumberOfBorderEdges, vtkIdType);
  vtkGetMacro(NumberOfNonManifoldEdges, vtkIdType);
  ///@}

protected:
  vtkBTFCleanSurface() = default;
  ~vtkBTFCleanSurface() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double MergeTolerance = 1e-9;
  vtkIdType NumberOfDroppedCells = 0;
  vtkIdType NumberOfMergedPoints = 0;
  vtkIdType NumberOfCollapsedTriangles = 0;
  vtkIdType NumberOfDuplicateTriangles = 0;
  vtkIdType NumberOfUnreferencedPoints = 0;
  vtkIdType NumberOfFlippedTriangles = 0;
  vtkIdType NumberOfSplitVertices = 0;
  vtkIdType NumberOfDegenerateTriangles = 0;
  vtkIdType NumberOfComponents = 0;
  vtkIdType NumberOfBorderEdges = 0;
  vtkIdType NumberOfNonManifoldEdges = 0;
  std::string Problem;

private:
  vtkBTFCleanSurface(const vtkBTFCleanSurface&) = delete;
  void operator=(const vtkBTFCleanSurface&) = delete;
};

#endif
