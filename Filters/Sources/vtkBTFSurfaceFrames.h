/**
 * @class   vtkBTFSurfaceFrames
 * @brief   Per-vertex BTF frames (normal, tangent) and tiled texture coordinates.
 *
 * The input is a triangle surface with texture coordinates, e.g. the output
 * of vtkParametricFunctionSource with GenerateTextureCoordinates on (the
 * quadric patch vtkBTFParametricQuadricPatch, a torus, an ellipsoid).
 * Polygons other than triangles and strips are triangulated first; vertices
 * and lines are dropped. The output carries in its point data:
 * - `Normals`: the input's point normals, normalized, if it has them;
 *   otherwise (and for input normals that are zero or not finite) those of
 *   vtkPolyDataNormals with splitting off, so that no point is duplicated;
 * - `Tangents`: those of vtkPolyDataTangents (along the direction in which
 *   the first texture coordinate grows), then orthonormalized against the
 *   normal (Gram-Schmidt). Where that tangent cannot be computed (degenerate
 *   triangles, zero texture-coordinate derivatives: a zero or non-finite
 *   result), it is recomputed from the incident triangles that are not
 *   degenerate, and if there are none, replaced by a unit vector
 *   perpendicular to the normal. No tangent is ever NaN;
 * - `Bitangents`: s N x T with the handedness s = +1 or -1 chosen so that
 *   it points the way the second texture coordinate grows. Then (T, B, N)
 *   is the orthonormal local frame of the BTF directions, texel x along T
 *   and texel y along B. Note that vtkParametricFunctionSource (VTK 9.1)
 *   runs its second texture coordinate against v, so there s = -1: a
 *   renderer that assumes B = N x T sees the texture mirrored;
 * - the texture coordinates multiplied by TilingFactor, so that the BTF
 *   repeats TilingFactor times across the [0, 1] parameter range.
 *
 * Progress is reported after vtkPolyDataNormals and vtkPolyDataTangents and
 * after each sixteenth of the triangles and points of the frame and tiling
 * loops; AbortExecute, set by a progress observer, stops at the next report
 * with an empty output.
 */

#ifndef vtkBTFSurfaceFrames_h
#define vtkBTFSurfaceFrames_h

#include "vtkBTFSourcesModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

class VTKBTFSOURCES_EXPORT vtkBTFSurfaceFrames : public vtkPolyDataAlgorithm
{
public:
  static vtkBTFSurfaceFrames* New();
  vtkTypeMacro(vtkBTFSurfaceFrames, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * How many times the BTF repeats across the texture-coordinate range
   * [0, 1]. Must be positive and finite. Default 1.
   */
  vtkSetMacro(TilingFactor, double);
  vtkGetMacro(TilingFactor, double);
  ///@}

  ///@{
  /**
   * Of the last run: triangles of zero area or with zero texture-coordinate
   * derivatives, and tangents that needed the recomputation or the fallback.
   */
  vtkGetMacro(NumberOfDegenerateTriangles, vtkIdType);
  vtkGetMacro(NumberOfRepairedTangents, vtkIdType);
  vtkGetMacro(NumberOfFallbackTangents, vtkIdType);
  ///@}

protected:
  vtkBTFSurfaceFrames() = default;
  ~vtkBTFSurfaceFrames() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double TilingFactor = 1.0;
  vtkIdType NumberOfDegenerateTriangles = 0;
  vtkIdType NumberOfRepairedTangents = 0;
  vtkIdType NumberOfFallbackTangents = 0;

private:
  vtkBTFSurfaceFrames(const vtkBTFSurfaceFrames&) = delete;
  void operator=(const vtkBTFSurfaceFrames&) = delete;
};

#endif
