// Omega and its inverse: round trip, equal area, and clamping at the borders.
#include "vtkBTFConcentricMap.h"
#include "vtkMath.h"

#include <cmath>
#include <iostream>
#include <limits>
#include <vector>

namespace
{
constexpr double Pi = vtkMath::Pi();

bool CheckRoundTrip()
{
  // A dense grid through the corners, edges, diagonals and the pole (0.5).
  const int n = 400;
  double worst = 0.0;
  for (int i = 0; i <= n; ++i)
  {
    for (int j = 0; j <= n; ++j)
    {
      const double s = static_cast<double>(i) / n;
      const double t = static_cast<double>(j) / n;
      double d[3], st[2];
      vtkBTFConcentricMap::SquareToDirection(s, t, d);
      const double length = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
      if (std::abs(length - 1.0) > 1e-14 || d[2] < 0.0)
      {
        std::cerr << "Omega(" << s << ", " << t << ") is not a unit upper direction\n";
        return false;
      }
      vtkBTFConcentricMap::DirectionToSquare(d, st);
      double e = std::max(std::abs(st[0] - s), std::abs(st[1] - t));
      worst = std::max(worst, e);
      // From x, y alone the equator is ill-conditioned (error ~ sqrt(eps)).
      double xy[2];
      vtkBTFConcentricMap::XYToSquare(d[0], d[1], xy);
      const double exy = std::max(std::abs(xy[0] - s), std::abs(xy[1] - t));
      if (exy > (d[2] > 0.1 ? 1e-12 : 1e-7))
      {
        std::cerr << "XYToSquare round trip at (" << s << ", " << t << ") is off by " << exy
                  << "\n";
        return false;
      }
      if (e > 1e-12)
      {
        std::cerr << "round trip at (" << s << ", " << t << ") gives (" << st[0] << ", " << st[1]
                  << "), error " << e << "\n";
        return false;
      }
    }
  }
  std::cout << "round trip worst error " << worst << "\n";
  return true;
}

// Solid angle of a cell by the midpoint rule on |dOmega/ds x dOmega/dt|, with
// central differences; the Jacobian is constant (2 pi) if Omega is equal-area.
double CellSolidAngle(double s0, double t0, double size, int m)
{
  const double h = 1e-7;
  double total = 0.0;
  const double du = size / m;
  for (int i = 0; i < m; ++i)
  {
    for (int j = 0; j < m; ++j)
    {
      const double s = s0 + (i + 0.5) * du;
      const double t = t0 + (j + 0.5) * du;
      double a[3], b[3], c[3], d[3];
      vtkBTFConcentricMap::SquareToDirection(s + h, t, a);
      vtkBTFConcentricMap::SquareToDirection(s - h, t, b);
      vtkBTFConcentricMap::SquareToDirection(s, t + h, c);
      vtkBTFConcentricMap::SquareToDirection(s, t - h, d);
      double ds[3], dt[3];
      for (int k = 0; k < 3; ++k)
      {
        ds[k] = (a[k] - b[k]) / (2 * h);
        dt[k] = (c[k] - d[k]) / (2 * h);
      }
      const double cx = ds[1] * dt[2] - ds[2] * dt[1];
      const double cy = ds[2] * dt[0] - ds[0] * dt[2];
      const double cz = ds[0] * dt[1] - ds[1] * dt[0];
      total += std::sqrt(cx * cx + cy * cy + cz * cz) * du * du;
    }
  }
  return total;
}

bool CheckEqualArea()
{
  for (int n : { 4, 8, 16 })
  {
    const double expected = 2.0 * Pi / (n * n);
    double sum = 0.0;
    for (int i = 0; i < n; ++i)
    {
      for (int j = 0; j < n; ++j)
      {
        const double omega =
          CellSolidAngle(static_cast<double>(i) / n, static_cast<double>(j) / n, 1.0 / n, 24);
        sum += omega;
        if (std::abs(omega - expected) > 1e-6 * expected)
        {
          std::cerr << "cell (" << i << ", " << j << ") of " << n << " x " << n << " covers "
                    << omega << " sr, expected " << expected << "\n";
          return false;
        }
      }
    }
    if (std::abs(sum - 2.0 * Pi) > 1e-6)
    {
      std::cerr << "the " << n << " x " << n << " cells cover " << sum << " sr, not 2 pi\n";
      return false;
    }
  }
  return true;
}

bool Finite(const double* v, int n)
{
  for (int i = 0; i < n; ++i)
  {
    if (!std::isfinite(v[i]))
    {
      return false;
    }
  }
  return true;
}

bool CheckClamping()
{
  const double eps = 1e-15;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  double d[3], st[2];
  // Square inputs a rounding error outside [0,1].
  for (double s : { -eps, 1.0 + eps, -1.0, 2.0, nan })
  {
    for (double t : { -eps, 0.5, 1.0 + eps, nan })
    {
      vtkBTFConcentricMap::SquareToDirection(s, t, d);
      if (!Finite(d, 3) || d[2] < 0.0)
      {
        std::cerr << "Omega(" << s << ", " << t << ") is not finite\n";
        return false;
      }
    }
  }
  // (x, y) a rounding error outside the disk maps onto the square's boundary.
  const double outside = 1.0 + 1e-12;
  vtkBTFConcentricMap::XYToSquare(outside, 0.0, st);
  if (!Finite(st, 2) || std::abs(st[0] - 1.0) > 1e-12 || std::abs(st[1] - 0.5) > 1e-12)
  {
    std::cerr << "XYToSquare outside the disk gives (" << st[0] << ", " << st[1] << ")\n";
    return false;
  }
  // Below the horizon: projected onto it, azimuth kept.
  const double below[3] = { 0.0, 1.0, -0.3 };
  vtkBTFConcentricMap::DirectionToSquare(below, st);
  if (!Finite(st, 2) || std::abs(st[0] - 0.5) > 1e-12 || std::abs(st[1] - 1.0) > 1e-12)
  {
    std::cerr << "below the horizon gives (" << st[0] << ", " << st[1] << ")\n";
    return false;
  }
  const double down[3] = { 0.0, 0.0, -1.0 };
  vtkBTFConcentricMap::DirectionToSquare(down, st);
  if (!Finite(st, 2) || std::abs(st[0] - 1.0) > 1e-12 || std::abs(st[1] - 0.5) > 1e-12)
  {
    std::cerr << "straight down gives (" << st[0] << ", " << st[1] << ")\n";
    return false;
  }
  // The pole, and a direction that needs normalizing.
  const double up[3] = { 0.0, 0.0, 2.0 };
  vtkBTFConcentricMap::DirectionToSquare(up, st);
  if (st[0] != 0.5 || st[1] != 0.5)
  {
    std::cerr << "the pole gives (" << st[0] << ", " << st[1] << ")\n";
    return false;
  }
  // Tiny (x, y) near the pole keep their precision.
  vtkBTFConcentricMap::SquareToDirection(0.5 + 1e-9, 0.5, d);
  vtkBTFConcentricMap::XYToSquare(d[0], d[1], st);
  if (std::abs(st[0] - (0.5 + 1e-9)) > 1e-15 || std::abs(st[1] - 0.5) > 1e-15)
  {
    std::cerr << "near the pole the round trip gives (" << st[0] << ", " << st[1] << ")\n";
    return false;
  }
  // Every equator point lies on the square's boundary.
  for (int k = 0; k < 64; ++k)
  {
    const double phi = 2.0 * Pi * k / 64.0;
    const double equator[3] = { std::cos(phi), std::sin(phi), 0.0 };
    vtkBTFConcentricMap::DirectionToSquare(equator, st);
    const double border = std::max(std::abs(2 * st[0] - 1), std::abs(2 * st[1] - 1));
    if (std::abs(border - 1.0) > 1e-12)
    {
      std::cerr << "equator point " << k << " maps inside the square\n";
      return false;
    }
  }
  return true;
}
}

int TestBTFConcentricMap(int, char*[])
{
  if (!CheckRoundTrip() || !CheckEqualArea() || !CheckClamping())
  {
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
