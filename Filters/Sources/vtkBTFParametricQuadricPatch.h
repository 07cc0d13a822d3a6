/**
 * @class   vtkBTFParametricQuadricPatch
 * @brief   The quadric patch z = A x^2 + B y^2 over [-1, 1]^2.
 *
 * The test surface of Liu et al. 2004 (Figs. 2, 4 and 13): the point at the
 * parameters (u, v) is (u, v, A u^2 + B v^2), u and v in [-1, 1]. Evaluate
 * returns the derivatives Du = (1, 0, 2 A u) and Dv = (0, 1, 2 B v), so
 * vtkParametricFunctionSource computes the analytic normal
 * Du x Dv = (-2 A u, -2 B v, 1), which points up (+z); VTK 9.1 leaves it
 * unnormalized, vtkBTFSurfaceFrames normalizes it. ClockwiseOrdering is on
 * (the vtkParametricFunction default), which with these derivatives orders
 * the triangles counter-clockwise seen from above, so that their geometric
 * normals agree with the analytic ones. With GenerateTextureCoordinates on,
 * VTK 9.1 gives the texture coordinates ((u + 1) / 2, (1 - v) / 2): the
 * first grows with u, the second runs against v.
 *
 * EvaluateScalar returns the height z.
 */

#ifndef vtkBTFParametricQuadricPatch_h
#define vtkBTFParametricQuadricPatch_h

#include "vtkBTFSourcesModule.h" // For export macro
#include "vtkParametricFunction.h"

class VTKBTFSOURCES_EXPORT vtkBTFParametricQuadricPatch : public vtkParametricFunction
{
public:
  static vtkBTFParametricQuadricPatch* New();
  vtkTypeMacro(vtkBTFParametricQuadricPatch, vtkParametricFunction);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * A surface: two parameters.
   */
  int GetDimension() override { return 2; }

  ///@{
  /**
   * The coefficients of z = A x^2 + B y^2. Defaults A = 0.5, B = 0.25.
   */
  vtkSetMacro(A, double);
  vtkGetMacro(A, double);
  vtkSetMacro(B, double);
  vtkGetMacro(B, double);
  ///@}

  /**
   * The point Pt at uvw[0..1] = (u, v) and the derivatives Duvw (Du, Dv, Dw).
   */
  void Evaluate(double uvw[3], double Pt[3], double Duvw[9]) override;

  /**
   * The height z of the point.
   */
  double EvaluateScalar(double uvw[3], double Pt[3], double Duvw[9]) override;

protected:
  vtkBTFParametricQuadricPatch();
  ~vtkBTFParametricQuadricPatch() override = default;

  double A = 0.5;
  double B = 0.25;

private:
  vtkBTFParametricQuadricPatch(const vtkBTFParametricQuadricPatch&) = delete;
  void operator=(const vtkBTFParametricQuadricPatch&) = delete;
};

#endif
