/**
 * @class   vtkBTFConcentricMap
 * @brief   The elevated concentric map Omega and its inverse.
 *
 * Omega takes the unit square [0,1]^2 to the upper unit hemisphere
 * (Shirley and Chiu 1997; Liu et al. 2004, section 4.2): (s, t) -> (a, b) =
 * (2s - 1, 2t - 1) -> the concentric disk point (rho, phi) -> the direction
 * (rho sqrt(2 - rho^2) cos phi, rho sqrt(2 - rho^2) sin phi, 1 - rho^2).
 * The map is equal-area: a region of the square of area A covers a solid
 * angle of 2 pi A.
 *
 * Both directions are defined on their whole closed domains, the pole,
 * the equator, the square's corners, edges and diagonals included. Inputs a
 * little outside the domain (rounding) are clamped onto it, so no input
 * gives NaN: square coordinates are clamped to [0,1], an (x, y) outside the
 * unit disk is pulled radially onto its rim, and a direction below the
 * horizon is projected onto the horizon (straight down maps to azimuth 0);
 * a zero or non-finite input maps to the pole.
 */

#ifndef vtkBTFConcentricMap_h
#define vtkBTFConcentricMap_h

#include "vtkBTFCoreModule.h" // For export macro
#include "vtkObject.h"

class VTKBTFCORE_EXPORT vtkBTFConcentricMap : public vtkObject
{
public:
  static vtkBTFConcentricMap* New();
  vtkTypeMacro(vtkBTFConcentricMap, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Omega: the square point (s, t) to the unit direction dir (z >= 0).
   */
  static void SquareToDirection(double s, double t, double dir[3]);

  /**
   * Omega^-1 from the x, y components of a direction (paper eq. 9). Near the
   * equator z = sqrt(1 - x^2 - y^2) is ill-conditioned, so a rounding error
   * of e in x, y moves the result by about sqrt(e); DirectionToSquare, which
   * is given z, keeps full precision there.
   */
  static void XYToSquare(double x, double y, double st[2]);

  /**
   * Omega^-1 of a direction of any length; it is normalized first and, if it
   * points below the horizon, projected onto the horizon.
   */
  static void DirectionToSquare(const double dir[3], double st[2]);

  /**
   * The concentric map alone: square (s, t) to the unit disk point (u, v),
   * and back.
   */
  static void SquareToDisk(double s, double t, double uv[2]);
  static void DiskToSquare(double u, double v, double st[2]);

protected:
  vtkBTFConcentricMap() = default;
  ~vtkBTFConcentricMap() override = default;

private:
  vtkBTFConcentricMap(const vtkBTFConcentricMap&) = delete;
  void operator=(const vtkBTFConcentricMap&) = delete;
};

#endif
