/**
 * @class   vtkBTFTransferOrientation
 * @brief   Carry an orientation field (Tangents) from one surface to the points of another.
 *
 * Surface synthesis lays the texture out along an orientation field on the
 * retiled mesh (vtkBTFOrientationField's `Tangents`): the sample's x axis
 * follows the field. When the synthesized geometry maps are splatted into
 * an atlas of the original mesh (vtkBTFSplatGeometryMaps), the mapper's
 * frame on the atlas mesh must be that same field; tangents derived from
 * the atlas's texture coordinates (vtkPolyDataTangents) turn with every
 * chart's rotation in the texture and jump at the seams. This filter gives
 * each point of its input (port 0, the atlas mesh) the field of the source
 * (port 1, SetSourceConnection: a triangle mesh with point `Tangents`, e.g.
 * the retiled mesh), so that points duplicated along a seam get the same
 * frame:
 *
 * - the closest point of the source's surface (CGAL AABB tree) and the
 *   barycentric interpolation of the source's tangents at it (with Symmetry
 *   N > 1, each corner's tangent first turned by the multiple of 2 pi / N,
 *   about the normal, that brings it closest to the tangent of the corner
 *   with the largest weight, so that an N-direction field is interpolated
 *   as such);
 * - the normal: the input's point `Normals` if it has them, else the
 *   source's `Normals` interpolated the same way (normalized), else the
 *   normal of the source triangle;
 * - the output `Tangents`: the interpolated tangent projected onto the
 *   plane orthogonal to that normal, normalized (where it is along the
 *   normal, the projected tangent of the corner with the largest weight,
 *   else any unit vector orthogonal to the normal; counted);
 * - `Bitangents` = N x T (the mapper's default handedness, the one the
 *   synthesis used), and `Normals` when they came from the source.
 *
 * The output is the input with those point arrays (points, cells and other
 * arrays shared), and field data arrays (one value each):
 * `OrientationTransferMaximumDistance` (the largest distance of an input
 * point from the source surface over the source's bounding-box diagonal)
 * and `OrientationTransferDegenerate` (the points whose interpolated
 * tangent was along the normal).
 *
 * Refused (an error, an empty output): an input point farther from the
 * source surface than MaximumDistance (a fraction of the source's
 * bounding-box diagonal; the message gives the distance and the point), a
 * source without triangles or without 3-component `Tangents`, non-finite
 * tangents, a Symmetry outside 1 to 6.
 */

#ifndef vtkBTFTransferOrientation_h
#define vtkBTFTransferOrientation_h

#include "vtkBTFAtlasModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

class VTKBTFATLAS_EXPORT vtkBTFTransferOrientation : public vtkPolyDataAlgorithm
{
public:
  static vtkBTFTransferOrientation* New();
  vtkTypeMacro(vtkBTFTransferOrientation, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Names of the output's field data arrays.
   */
  static const char* MAXIMUM_DISTANCE() { return "OrientationTransferMaximumDistance"; }
  static const char* DEGENERATE() { return "OrientationTransferDegenerate"; }
  ///@}

  ///@{
  /**
   * The surface that carries the field (port 1).
   */
  void SetSourceConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetSourceData(vtkPolyData* source);
  ///@}

  ///@{
  /**
   * The rotational symmetry N of the field (vtkBTFOrientationField's
   * Symmetry), 1 to 6. Default 1.
   */
  vtkSetMacro(Symmetry, int);
  vtkGetMacro(Symmetry, int);
  ///@}

  ///@{
  /**
   * The largest distance of an input point from the source surface, as a
   * fraction of the source's bounding-box diagonal. Default 0.01: the
   * original vertices stand off a retiled surface by up to the retiling's
   * Hausdorff distance (vtkBTFRetile bounds it at 0.001 of the diagonal by
   * default, and lifts that bound on request).
   */
  vtkSetMacro(MaximumDistance, double);
  vtkGetMacro(MaximumDistance, double);
  ///@}

protected:
  vtkBTFTransferOrientation();
  ~vtkBTFTransferOrientation() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Symmetry = 1;
  double MaximumDistance = 0.01;

private:
  vtkBTFTransferOrientation(const vtkBTFTransferOrientation&) = delete;
  void operator=(const vtkBTFTransferOrientation&) = delete;
};

#endif
