/**
 * @class   vtkBTFOrientationField
 * @brief   A smooth unit tangent field on a surface, aligned with a user's directions.
 *
 * Surface texture synthesis needs a tangent direction at every vertex to
 * orient the texture (Turk 2001, "Texture synthesis on surfaces"). Turk
 * relaxes user directions by repeated neighbour averaging over a mesh
 * hierarchy; this filter finds the relaxed field in one sparse linear solve,
 * the globally optimal formulation of Knöppel, Crane, Pinkall and Schröder
 * (2013, "Globally optimal direction fields"), vertex-based:
 *
 * - each vertex i has a unit normal N_i (the area-weighted normals of its
 *   triangles) and a tangent frame (e1_i, e2_i = N_i x e1_i); a tangent
 *   direction at angle a in that frame is the complex number z = exp(i a),
 *   and an N-direction field (N = Symmetry: 1 for a direction, 2 for a line
 *   field, 4 for a cross field) is z^N;
 * - the connection: a vector moves from vertex i to a neighbour j by the
 *   smallest rotation that takes N_i to N_j, which adds the angle rho_ij to
 *   its angle (rho_ji = -rho_ij); around a triangle these rotations turn a
 *   vector by the signed solid angle its three normals enclose, which sums
 *   to 2 pi chi over a closed surface of Euler characteristic chi;
 * - the user field q_i is the user direction (Direction, or the point
 *   array DirectionArrayName) projected onto the tangent plane, as
 *   |p_i| (p_i / |p_i|)^N: its weight fades where the user direction is
 *   along the normal;
 * - the field u minimizes sum_ij w_ij |u_j - exp(i N rho_ij) u_i|^2 +
 *   (ConstraintWeight / A) sum_i m_i |u_i - q_i|^2 (cotangent weights w_ij,
 *   clamped to [1e-3, 1e3], vertex areas m_i, total area A), a Hermitian
 *   positive definite system solved by a sparse LDL^T factorization
 *   (Eigen). ConstraintWeight is in units of the surface's own modes: a
 *   sphere's smoothest field has the eigenvalue 4 pi / A, so weights well
 *   below 4 pi give nearly the smoothest field, weights far above it follow
 *   the user field closely.
 *
 * The tangent at vertex i is then the direction of u_i^(1/N) (of the N
 * roots, the one closest to the user direction there). Where the surface
 * is flat and the user direction constant the user field is already
 * parallel and comes out unchanged. With Relax off, the tangents are the
 * projected user directions themselves (the frame's e1 where the user
 * direction is along the normal), as a baseline.
 *
 * Singularities: the index of the field around each triangle is
 * (sum of the transported angle differences along its edges + N K) / (2 pi N)
 * with K the triangle's rotation angle of the connection (its normals' solid
 * angle), a multiple of 1/N; on a closed surface the indices sum to the
 * Euler characteristic (Poincaré-Hopf), singularities being allowed
 * wherever the smoothest field puts them.
 *
 * The input goes through vtkBTFCleanSurface first (same checks, repairs and
 * errors; a clean surface keeps its points and triangles). The output is
 * that surface with, in its point data, `Normals` (the N_i above, replacing
 * any input normals), `Tangents` (unit, orthogonal to the normals) and
 * `Bitangents` (N x T); in its cell data `SingularityIndex` (per triangle);
 * and in its field data (one value each):
 * - `OrientationSmoothness`: the mean over edges of the angle between the
 *   tangent at one end and the tangent transported from the other, modulo
 *   the symmetry (2 pi / N), in degrees;
 * - `OrientationDeviation`: the mean angle between the tangents and the
 *   projected user directions, modulo the symmetry, in degrees, over the
 *   vertices where the user direction has a tangential part;
 * - `OrientationSingularities`: the number of triangles with a nonzero
 *   index, and `OrientationIndexSum`, the sum of the indices;
 * - `OrientationSeconds`: the wall time.
 */

#ifndef vtkBTFOrientationField_h
#define vtkBTFOrientationField_h

#include "vtkBTFSynthesisModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

class VTKBTFSYNTHESIS_EXPORT vtkBTFOrientationField : public vtkPolyDataAlgorithm
{
public:
  static vtkBTFOrientationField* New();
  vtkTypeMacro(vtkBTFOrientationField, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Names of the output's arrays.
   */
  static const char* SINGULARITY_INDEX() { return "SingularityIndex"; }
  static const char* SMOOTHNESS() { return "OrientationSmoothness"; }
  static const char* DEVIATION() { return "OrientationDeviation"; }
  static const char* SINGULARITIES() { return "OrientationSingularities"; }
  static const char* INDEX_SUM() { return "OrientationIndexSum"; }
  static const char* SECONDS() { return "OrientationSeconds"; }
  ///@}

  ///@{
  /**
   * The user's global direction (any nonzero finite vector), used when
   * DirectionArrayName is not set. Default (1, 0, 0).
   */
  vtkSetVector3Macro(Direction, double);
  vtkGetVector3Macro(Direction, double);
  ///@}

  ///@{
  /**
   * A 3-component point data array of user directions, one per input
   * point (zero vectors leave a vertex to the relaxation). Not set (the
   * default): Direction everywhere.
   */
  vtkSetStringMacro(DirectionArrayName);
  vtkGetStringMacro(DirectionArrayName);
  ///@}

  ///@{
  /**
   * The rotational symmetry N of the field: 1 (a direction, the default), 2
   * or 4 for textures that look the same turned by a half or a quarter
   * turn. 1 to 6.
   */
  vtkSetMacro(Symmetry, int);
  vtkGetMacro(Symmetry, int);
  ///@}

  ///@{
  /**
   * How strongly the field follows the user's directions (see the class
   * description). Positive and finite; default 10.
   */
  vtkSetMacro(ConstraintWeight, double);
  vtkGetMacro(ConstraintWeight, double);
  ///@}

  ///@{
  /**
   * Relax the projected user field (the default), or output the projection
   * itself.
   */
  vtkSetMacro(Relax, vtkTypeBool);
  vtkGetMacro(Relax, vtkTypeBool);
  vtkBooleanMacro(Relax, vtkTypeBool);
  ///@}

protected:
  vtkBTFOrientationField();
  ~vtkBTFOrientationField() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double Direction[3] = { 1.0, 0.0, 0.0 };
  char* DirectionArrayName = nullptr;
  int Symmetry = 1;
  double ConstraintWeight = 10.0;
  vtkTypeBool Relax = true;

private:
  vtkBTFOrientationField(const vtkBTFOrientationField&) = delete;
  void operator=(const vtkBTFOrientationField&) = delete;
};

#endif
