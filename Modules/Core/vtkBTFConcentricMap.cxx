#include "vtkBTFConcentricMap.h"

#include "vtkMath.h"
#include "vtkObjectFactory.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkBTFConcentricMap);

namespace
{
constexpr double Pi = vtkMath::Pi();
constexpr double QuarterPi = Pi / 4.0;

double Clamp01(double x)
{
  // NaN compares false and would pass std::clamp; map it to 0 as well.
  return x >= 0.0 ? std::min(x, 1.0) : 0.0;
}

// Omega^-1 of a unit direction with z >= 0. rho^2 = 1 - z is written as
// d^2 / (1 + z), which keeps its precision both at the pole (small d) and at
// the equator (small z).
void UnitDirectionToSquare(double x, double y, double z, double st[2])
{
  const double r2 = std::min((x * x + y * y) / (1.0 + z), 1.0);
  const double scale = 1.0 / std::sqrt(2.0 - r2);
  vtkBTFConcentricMap::DiskToSquare(x * scale, y * scale, st);
}
}

//------------------------------------------------------------------------------
void vtkBTFConcentricMap::SquareToDisk(double s, double t, double uv[2])
{
  const double a = 2.0 * Clamp01(s) - 1.0;
  const double b = 2.0 * Clamp01(t) - 1.0;
  double r, phi;
  if (a == 0.0 && b == 0.0)
  {
    r = 0.0;
    phi = 0.0;
  }
  else if (std::abs(a) > std::abs(b))
  {
    r = a;
    phi = QuarterPi * (b / a);
  }
  else
  {
    r = b;
    phi = 2.0 * QuarterPi - QuarterPi * (a / b);
  }
  // r is signed, which puts the point in the opposite quadrant when negative.
  uv[0] = r * std::cos(phi);
  uv[1] = r * std::sin(phi);
}

//------------------------------------------------------------------------------
void vtkBTFConcentricMap::DiskToSquare(double u, double v, double st[2])
{
  double rho = std::hypot(u, v);
  if (!(rho > 0.0))
  {
    st[0] = st[1] = 0.5;
    return;
  }
  rho = std::min(rho, 1.0);
  double phi = std::atan2(v, u);
  if (phi < -QuarterPi)
  {
    phi += 2.0 * Pi;
  }
  double a, b;
  if (phi < QuarterPi)
  {
    a = rho;
    b = phi * a / QuarterPi;
  }
  else if (phi < 3.0 * QuarterPi)
  {
    b = rho;
    a = -(phi - 2.0 * QuarterPi) * b / QuarterPi;
  }
  else if (phi < 5.0 * QuarterPi)
  {
    a = -rho;
    b = (phi - Pi) * a / QuarterPi;
  }
  else
  {
    b = -rho;
    a = -(phi - 6.0 * QuarterPi) * b / QuarterPi;
  }
  st[0] = Clamp01(0.5 * (a + 1.0));
  st[1] = Clamp01(0.5 * (b + 1.0));
}

//------------------------------------------------------------------------------
void vtkBTFConcentricMap::SquareToDirection(double s, double t, double dir[3])
{
  double uv[2];
  vtkBTFConcentricMap::SquareToDisk(s, t, uv);
  const double r2 = std::min(uv[0] * uv[0] + uv[1] * uv[1], 1.0);
  const double scale = std::sqrt(2.0 - r2);
  dir[0] = uv[0] * scale;
  dir[1] = uv[1] * scale;
  dir[2] = 1.0 - r2;
}

//------------------------------------------------------------------------------
void vtkBTFConcentricMap::XYToSquare(double x, double y, double st[2])
{
  if (!std::isfinite(x) || !std::isfinite(y))
  {
    st[0] = st[1] = 0.5;
    return;
  }
  const double d2 = x * x + y * y;
  if (d2 > 1.0)
  {
    const double d = std::sqrt(d2);
    UnitDirectionToSquare(x / d, y / d, 0.0, st);
    return;
  }
  UnitDirectionToSquare(x, y, std::sqrt(1.0 - d2), st);
}

//------------------------------------------------------------------------------
void vtkBTFConcentricMap::DirectionToSquare(const double dir[3], double st[2])
{
  double x = dir[0], y = dir[1], z = dir[2];
  const double length = std::sqrt(x * x + y * y + z * z);
  if (!(length > 0.0) || !std::isfinite(length))
  {
    st[0] = st[1] = 0.5;
    return;
  }
  x /= length;
  y /= length;
  z /= length;
  if (z < 0.0)
  {
    const double d = std::hypot(x, y);
    if (d > 0.0)
    {
      x /= d;
      y /= d;
    }
    else
    {
      x = 1.0;
      y = 0.0;
    }
    z = 0.0;
  }
  UnitDirectionToSquare(x, y, z, st);
}

//------------------------------------------------------------------------------
void vtkBTFConcentricMap::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
