#include "vtkBTFHeightFieldSource.h"

#include "vtkBTFAngularGrid.h"
#include "vtkBTFSample.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <embree3/rtcore.h>
#include <vtksys/SystemInformation.hxx>

#include <algorithm>
#include <array>
#include <atomic>
#include <cctype>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <iomanip>
#include <limits>
#include <map>
#include <new>
#include <sstream>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkBTFHeightFieldSource);

namespace
{
constexpr double Pi = vtkMath::Pi();
const char* const PatternNames[] = { "tube", "hole", "bean", "weave", "user" };

double Fract(double x)
{
  return x - std::floor(x);
}

double Wrap(double x, double period)
{
  double w = x - period * std::floor(x / period);
  // Rounding can land exactly on the period.
  return w < period ? w : 0.0;
}

double SmoothStep(double t)
{
  t = std::min(std::max(t, 0.0), 1.0);
  return t * t * (3.0 - 2.0 * t);
}

// Sizes in 64-bit arithmetic that saturate at UINT64_MAX instead of wrapping.
uint64_t Mul(uint64_t a, uint64_t b)
{
  return (a != 0 && b > UINT64_MAX / a) ? UINT64_MAX : a * b;
}

uint64_t Add(uint64_t a, uint64_t b)
{
  return b > UINT64_MAX - a ? UINT64_MAX : a + b;
}

std::string Bytes(uint64_t bytes)
{
  std::ostringstream o;
  if (bytes == UINT64_MAX)
  {
    o << "more than 1.8e+19 bytes";
  }
  else
  {
    o << std::setprecision(3) << static_cast<double>(bytes) << " bytes";
  }
  return o.str();
}

// What the parts of a run will allocate, checked against the machine's
// memory before anything is allocated.
class MemoryBudget
{
public:
  void Add(uint64_t bytes, const std::string& what)
  {
    this->Total = ::Add(this->Total, bytes);
    if (bytes >= this->LargestBytes)
    {
      this->LargestBytes = bytes;
      this->Largest = what;
    }
  }

  // False, with a message naming the largest part, when the parts do not
  // fit in the machine's physical memory (or overflow 64 bits).
  bool Check(std::string& error) const
  {
    vtksys::SystemInformation info;
    const long long kib = info.GetHostMemoryTotal();
    const uint64_t limit = kib > 0 ? Mul(static_cast<uint64_t>(kib), 1024) : UINT64_MAX - 1;
    if (this->Total < limit)
    {
      return true;
    }
    std::ostringstream msg;
    msg << this->Largest << " needs " << Bytes(this->LargestBytes) << " (" << Bytes(this->Total)
        << " in all), more than the " << Bytes(limit) << " of memory of this machine";
    error = msg.str();
    return false;
  }

private:
  uint64_t Total = 0;
  uint64_t LargestBytes = 0;
  std::string Largest;
};

void SetRGB(double rgb[3], double r, double g, double b)
{
  rgb[0] = r;
  rgb[1] = g;
  rgb[2] = b;
}

//------------------------------------------------------------------------------
// The built-in patterns, analytic in texel units over the period (PX, PY).
// Each returns the height before HeightScale and, if rgb is given, the albedo.
struct Patterns
{
  int Pattern;
  double PX, PY;
  // Orientation (cos, sin) of bean (p, q) of the 4 x 4 grid.
  double BeanAxes[16][2];

  void Initialize(int pattern, double px, double py)
  {
    this->Pattern = pattern;
    this->PX = px;
    this->PY = py;
    for (int q = 0; q < 4; ++q)
    {
      for (int p = 0; p < 4; ++p)
      {
        const double angle = Pi / 180.0 * ((p * 47 + q * 113 + 20) % 180);
        this->BeanAxes[4 * q + p][0] = std::cos(angle);
        this->BeanAxes[4 * q + p][1] = std::sin(angle);
      }
    }
  }

  double Evaluate(double x, double y, double* rgb) const
  {
    x = Wrap(x, this->PX);
    y = Wrap(y, this->PY);
    switch (this->Pattern)
    {
      case vtkBTFHeightFieldSource::Tube:
        return this->Tube(x, rgb);
      case vtkBTFHeightFieldSource::Hole:
        return this->Hole(x, y, rgb);
      case vtkBTFHeightFieldSource::Bean:
        return this->Bean(x, y, rgb);
      default:
        return this->Weave(x, y, rgb);
    }
  }

  // Four half-cylinders along y, radius 0.4 of their spacing.
  double Tube(double x, double* rgb) const
  {
    const double spacing = this->PX / 4.0;
    const double r = 0.4 * spacing;
    const double dx = std::fmod(x, spacing) - 0.5 * spacing;
    const double s = r * r - dx * dx;
    if (rgb)
    {
      if (s > 0.0)
      {
        SetRGB(rgb, 0.80, 0.55, 0.33);
      }
      else
      {
        SetRGB(rgb, 0.22, 0.28, 0.45);
      }
    }
    return s > 0.0 ? std::sqrt(s) : 0.0;
  }

  // A plate with a 4 x 4 grid of round holes and a one-texel bevel.
  double Hole(double x, double y, double* rgb) const
  {
    const double cx = this->PX / 4.0, cy = this->PY / 4.0;
    const double dx = std::fmod(x, cx) - 0.5 * cx;
    const double dy = std::fmod(y, cy) - 0.5 * cy;
    const double d = std::hypot(dx, dy);
    const double r = 0.32 * std::min(cx, cy);
    const double thickness = 0.06 * std::min(this->PX, this->PY);
    const double bevel = 1.0;
    if (rgb)
    {
      if (d < r - 0.5 * bevel)
      {
        SetRGB(rgb, 0.26, 0.20, 0.16);
      }
      else
      {
        SetRGB(rgb, 0.78, 0.74, 0.64);
      }
    }
    return thickness * SmoothStep((d - (r - 0.5 * bevel)) / bevel);
  }

  // 4 x 4 staggered half-ellipsoids at fixed orientations, in four colours.
  double Bean(double x, double y, double* rgb) const
  {
    static const double colours[4][3] = { { 0.66, 0.24, 0.14 }, { 0.86, 0.70, 0.28 },
      { 0.34, 0.56, 0.24 }, { 0.52, 0.32, 0.58 } };
    const double cx = this->PX / 4.0, cy = this->PY / 4.0;
    const double c = std::min(cx, cy);
    const double a = 0.42 * c, b = 0.26 * c, height = 0.22 * c;
    double best = 0.0;
    int bestColour = -1;
    const int q0 = static_cast<int>(std::floor(y / cy));
    for (int q = q0 - 1; q <= q0 + 1; ++q)
    {
      const int qm = ((q % 4) + 4) % 4;
      const double shift = (qm % 2) ? 0.5 : 0.0;
      const int p0 = static_cast<int>(std::floor(x / cx - shift));
      for (int p = p0 - 1; p <= p0 + 1; ++p)
      {
        const int pm = ((p % 4) + 4) % 4;
        const double ca = this->BeanAxes[4 * qm + pm][0], sa = this->BeanAxes[4 * qm + pm][1];
        const double dx = x - (p + 0.5 + shift) * cx;
        const double dy = y - (q + 0.5) * cy;
        const double u = dx * ca + dy * sa;
        const double w = -dx * sa + dy * ca;
        const double s = 1.0 - (u / a) * (u / a) - (w / b) * (w / b);
        if (s > 0.0)
        {
          const double h = height * std::sqrt(s);
          if (h > best)
          {
            best = h;
            bestColour = (pm + 2 * qm + qm / 2) % 4;
          }
        }
      }
    }
    if (rgb)
    {
      if (bestColour >= 0)
      {
        SetRGB(rgb, colours[bestColour][0], colours[bestColour][1], colours[bestColour][2]);
      }
      else
      {
        SetRGB(rgb, 0.16, 0.14, 0.12);
      }
    }
    return best;
  }

  // A plain weave: four threads along x and four along y whose centre lines
  // go over and under in alternation.
  double Weave(double x, double y, double* rgb) const
  {
    const double sx = this->PX / 4.0, sy = this->PY / 4.0;
    const double s = std::min(sx, sy);
    const double amplitude = 0.12 * s, thickness = 0.2 * s, base = amplitude + 0.02 * s;
    // Thread along x number j, at y = (j + 1/2) sy.
    const int j = std::min(static_cast<int>(y / sy), 3);
    const int i = std::min(static_cast<int>(x / sx), 3);
    const double dy = y - (j + 0.5) * sy;
    const double dx = x - (i + 0.5) * sx;
    const double wx = 0.42 * sy, wy = 0.42 * sx;
    double hx = -1.0, hy = -1.0;
    if (std::abs(dy) < wx)
    {
      const double centre = amplitude * std::cos(Pi * (x / sx - 0.5) + Pi * j);
      hx = base + centre + thickness * std::sqrt(1.0 - (dy / wx) * (dy / wx));
    }
    if (std::abs(dx) < wy)
    {
      const double centre = -amplitude * std::cos(Pi * (y / sy - 0.5) + Pi * i);
      hy = base + centre + thickness * std::sqrt(1.0 - (dx / wy) * (dx / wy));
    }
    const double h = std::max(std::max(hx, hy), 0.0);
    if (rgb)
    {
      if (hx <= 0.0 && hy <= 0.0)
      {
        SetRGB(rgb, 0.06, 0.06, 0.08);
      }
      else if (hx >= hy)
      {
        SetRGB(rgb, 0.74, 0.18, 0.14);
      }
      else
      {
        SetRGB(rgb, 0.90, 0.82, 0.56);
      }
    }
    return h;
  }
};

//------------------------------------------------------------------------------
// Bilinear lookup on a periodic node grid: node (i, j) sits at
// ((i + 1/2) dx, (j + 1/2) dy) in texel units.
struct Cell
{
  int I00, I10, I01, I11;
  double FX, FY;
};

struct NodeGrid
{
  int NX = 0, NY = 0;
  double DX = 1.0, DY = 1.0, PX = 1.0, PY = 1.0;

  void Locate(double x, double y, Cell& c) const
  {
    // Node coordinates, wrapped into [0, N) by whole periods.
    double u = x * (this->NX / this->PX) - 0.5;
    double v = y * (this->NY / this->PY) - 0.5;
    u -= this->NX * std::floor(u * (1.0 / this->NX));
    v -= this->NY * std::floor(v * (1.0 / this->NY));
    const double fu = std::floor(u), fv = std::floor(v);
    c.FX = u - fu;
    c.FY = v - fv;
    int i0 = static_cast<int>(fu), j0 = static_cast<int>(fv);
    i0 = i0 < 0 ? i0 + this->NX : (i0 >= this->NX ? i0 - this->NX : i0);
    j0 = j0 < 0 ? j0 + this->NY : (j0 >= this->NY ? j0 - this->NY : j0);
    const int i1 = i0 + 1 < this->NX ? i0 + 1 : 0;
    const int j1 = j0 + 1 < this->NY ? j0 + 1 : 0;
    c.I00 = j0 * this->NX + i0;
    c.I10 = j0 * this->NX + i1;
    c.I01 = j1 * this->NX + i0;
    c.I11 = j1 * this->NX + i1;
  }

  static double Interpolate(const float* values, const Cell& c)
  {
    return (1.0 - c.FY) * ((1.0 - c.FX) * values[c.I00] + c.FX * values[c.I10]) +
      c.FY * ((1.0 - c.FX) * values[c.I01] + c.FX * values[c.I11]);
  }
};

//------------------------------------------------------------------------------
struct HeightField
{
  NodeGrid Grid;
  std::vector<float> H, GX, GY;
  double HMin = 0.0, HMax = 0.0;
  double Step = 0.5;
  double MaxTravel = 8.0;

  Patterns Analytic;
  bool User = false;
  NodeGrid AlbedoGrid;
  std::vector<float> AlbedoRGB[3];
  double ConstantAlbedo = 0.7;

  double Height(double x, double y) const
  {
    Cell c;
    this->Grid.Locate(x, y, c);
    return NodeGrid::Interpolate(this->H.data(), c);
  }

  void Albedo(double x, double y, double rgb[3]) const
  {
    if (!this->User)
    {
      this->Analytic.Evaluate(x, y, rgb);
    }
    else if (this->AlbedoRGB[0].empty())
    {
      rgb[0] = rgb[1] = rgb[2] = this->ConstantAlbedo;
    }
    else
    {
      Cell c;
      this->AlbedoGrid.Locate(x, y, c);
      for (int k = 0; k < 3; ++k)
      {
        rgb[k] = NodeGrid::Interpolate(this->AlbedoRGB[k].data(), c);
      }
    }
  }

  // The slopes, range and march steps of the heights H; false, with a
  // message naming HeightScale, when a slope is beyond the float range.
  bool Finish(double heightScale, std::string& error)
  {
    const int nx = this->Grid.NX, ny = this->Grid.NY;
    this->GX.resize(this->H.size());
    this->GY.resize(this->H.size());
    for (int j = 0; j < ny; ++j)
    {
      const int jm = (j + ny - 1) % ny, jp = (j + 1) % ny;
      for (int i = 0; i < nx; ++i)
      {
        const size_t id = static_cast<size_t>(j) * nx + i;
        const int im = (i + nx - 1) % nx, ip = (i + 1) % nx;
        // The differences in float, as stored.
        const double gx =
          (this->H[static_cast<size_t>(j) * nx + ip] - this->H[static_cast<size_t>(j) * nx + im]) /
          (2.0 * this->Grid.DX);
        const double gy =
          (this->H[static_cast<size_t>(jp) * nx + i] - this->H[static_cast<size_t>(jm) * nx + i]) /
          (2.0 * this->Grid.DY);
        if (!(std::max(std::abs(gx), std::abs(gy)) <= FLT_MAX))
        {
          std::ostringstream msg;
          msg << "HeightScale " << heightScale << " makes the slope at height node (" << i << ", "
              << j << ") " << std::max(std::abs(gx), std::abs(gy))
              << ", beyond the float range of the height grid";
          error = msg.str();
          return false;
        }
        this->GX[id] = static_cast<float>(gx);
        this->GY[id] = static_cast<float>(gy);
      }
    }
    const auto range = std::minmax_element(this->H.begin(), this->H.end());
    this->HMin = *range.first;
    this->HMax = *range.second;
    this->Step = 0.5 * std::min(this->Grid.DX, this->Grid.DY);
    this->MaxTravel = 8.0 * std::max(this->Grid.PX, this->Grid.PY);
    return true;
  }
};

//------------------------------------------------------------------------------
// What a primary ray sees: the cell of the hit on the node grid (shared by
// the visibility maps), the shading normal and albedo / pi; in the exact
// mode also the point and its facet's normal.
struct Hit
{
  Cell Where;
  double N[3];
  double A[3];
  double P[3];
  double NF[3];
};

// The hit's cell, interpolated shading normal and albedo at (x, y).
void Shade(const HeightField& f, double x, double y, Hit& hit)
{
  f.Grid.Locate(x, y, hit.Where);
  const double gx = NodeGrid::Interpolate(f.GX.data(), hit.Where);
  const double gy = NodeGrid::Interpolate(f.GY.data(), hit.Where);
  const double norm = 1.0 / std::sqrt(gx * gx + gy * gy + 1.0);
  hit.N[0] = -gx * norm;
  hit.N[1] = -gy * norm;
  hit.N[2] = norm;
  f.Albedo(x, y, hit.A);
  for (double& a : hit.A)
  {
    a /= Pi;
  }
}

// The fast mode's primary ray from (x0, y0) on the plane z = HMax along -v.
void TracePrimary(const HeightField& f, double x0, double y0, const double v[3], Hit& hit)
{
  const double top = f.HMax;
  const double drop = f.HMax - f.HMin;
  double t = 0.0;
  double g = top - f.Height(x0, y0);
  if (drop > 0.0 && g > 0.0)
  {
    const double vxy = std::hypot(v[0], v[1]);
    double tEnd = drop / v[2];
    double dt = tEnd;
    if (vxy > 0.0)
    {
      // Near the horizon, stop after MaxTravel (8 periods): the ray skims.
      tEnd = std::min(tEnd, f.MaxTravel / vxy);
      dt = std::min(tEnd, f.Step / vxy);
    }
    double tLo = 0.0, tHi = -1.0;
    // The loop ends at tEnd; the count bounds it as well.
    const long steps = static_cast<long>(std::ceil(tEnd / dt)) + 2;
    for (long n = 1; n <= steps; ++n)
    {
      const double tn = std::min(n * dt, tEnd);
      g = top - tn * v[2] - f.Height(x0 - tn * v[0], y0 - tn * v[1]);
      if (g <= 0.0)
      {
        tHi = tn;
        break;
      }
      tLo = tn;
      if (tn >= tEnd)
      {
        break;
      }
    }
    if (tHi < 0.0)
    {
      t = tLo;
    }
    else
    {
      // 16 halvings of a step of half a node spacing: ~1e-5 texel.
      for (int k = 0; k < 16; ++k)
      {
        const double tm = 0.5 * (tLo + tHi);
        g = top - tm * v[2] - f.Height(x0 - tm * v[0], y0 - tm * v[1]);
        (g > 0.0 ? tLo : tHi) = tm;
      }
      t = 0.5 * (tLo + tHi);
    }
  }
  Shade(f, x0 - t * v[0], y0 - t * v[1], hit);
}

// Visibility (0 or 1) toward l of the nodes of rows [j0, j1) of the grid.
void ComputeVisibility(const HeightField& f, const double l[3], int j0, int j1, float* vis)
{
  const NodeGrid& grid = f.Grid;
  const double lxy = std::hypot(l[0], l[1]);
  const double eps = 1e-5 * (1.0 + f.HMax - f.HMin);
  for (int j = j0; j < j1; ++j)
  {
    for (int i = 0; i < grid.NX; ++i)
    {
      const vtkIdType id = static_cast<vtkIdType>(j) * grid.NX + i;
      const double z0 = f.H[id];
      if (!(l[2] > 0.0))
      {
        vis[id] = 0.0f;
        continue;
      }
      if (lxy <= 1e-12 || z0 >= f.HMax)
      {
        vis[id] = 1.0f;
        continue;
      }
      const double rise = l[2] / lxy;
      const double ux = l[0] / lxy, uy = l[1] / lxy;
      // Near the horizon, a ray not blocked within MaxTravel (8 periods) is lit.
      const double dMax = std::min((f.HMax - z0) / rise, f.MaxTravel);
      const double x0 = (i + 0.5) * grid.DX, y0 = (j + 0.5) * grid.DY;
      float visible = 1.0f;
      // The loop ends past dMax; the count bounds it as well.
      const long steps = static_cast<long>(dMax / f.Step) + 2;
      for (long n = 1; n <= steps; ++n)
      {
        const double d = n * f.Step;
        if (d > dMax)
        {
          break;
        }
        if (f.Height(x0 + d * ux, y0 + d * uy) > z0 + d * rise + eps)
        {
          visible = 0.0f;
          break;
        }
      }
      vis[id] = visible;
    }
  }
}

//------------------------------------------------------------------------------
// The exact mode's surface: two triangles per cell of the periodic node grid,
// cell (i, j) split along its diagonal from node (i, j) to node (i + 1, j + 1),
// in an Embree scene of one period, [X0, X0 + PX) x [Y0, Y0 + PY) with X0 and
// Y0 the first node's position. A ray that leaves the period goes on from the
// opposite side. Queries are const and may run from any number of threads.
class ExactSurface
{
public:
  ExactSurface() = default;
  ExactSurface(const ExactSurface&) = delete;
  void operator=(const ExactSurface&) = delete;
  ~ExactSurface()
  {
    if (this->Scene)
    {
      rtcReleaseScene(this->Scene);
    }
    if (this->Device)
    {
      rtcReleaseDevice(this->Device);
    }
  }

  // Build the scene of the field's node grid; false with a message.
  bool Build(const HeightField& f, std::string& error)
  {
    this->Field = &f;
    const NodeGrid& g = f.Grid;
    this->X0 = 0.5 * g.DX;
    this->Y0 = 0.5 * g.DY;
    // Coordinates are floats in Embree: offsets and overlaps of 64 float
    // steps of the largest coordinate.
    const double scale = std::max({ g.PX, g.PY, std::abs(f.HMax), std::abs(f.HMin), 1.0 });
    this->Offset = 64.0 * FLT_EPSILON * scale;
    this->MaxSegments = 2 * static_cast<long>(std::ceil(f.MaxTravel / std::min(g.PX, g.PY))) + 4;
    // Embree's SAH builder makes the same hierarchy, and so the same hits,
    // whatever the number of threads (the tests check it); a device limited
    // to one thread would limit vtkSMPTools' TBB threads too.
    this->Device = rtcNewDevice(nullptr);
    if (!this->Device)
    {
      std::ostringstream msg;
      msg << "the exact mode cannot start Embree (error " << rtcGetDeviceError(nullptr) << ")";
      error = msg.str();
      return false;
    }
    this->Scene = rtcNewScene(this->Device);
    rtcSetSceneFlags(this->Scene, RTC_SCENE_FLAG_ROBUST);
    RTCGeometry mesh = rtcNewGeometry(this->Device, RTC_GEOMETRY_TYPE_TRIANGLE);
    const size_t nx = g.NX, ny = g.NY;
    float* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(
      mesh, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), (nx + 1) * (ny + 1)));
    unsigned* triangles = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
      mesh, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), 2 * nx * ny));
    if (vertices && triangles)
    {
      for (size_t j = 0; j <= ny; ++j)
      {
        for (size_t i = 0; i <= nx; ++i)
        {
          float* p = vertices + 3 * (j * (nx + 1) + i);
          p[0] = static_cast<float>((i + 0.5) * g.DX);
          p[1] = static_cast<float>((j + 0.5) * g.DY);
          p[2] = f.H[(j % ny) * nx + i % nx];
        }
      }
      for (size_t j = 0; j < ny; ++j)
      {
        for (size_t i = 0; i < nx; ++i)
        {
          const unsigned v00 = static_cast<unsigned>(j * (nx + 1) + i), v10 = v00 + 1;
          const unsigned v01 = static_cast<unsigned>(v00 + nx + 1), v11 = v01 + 1;
          unsigned* t = triangles + 6 * (j * nx + i);
          t[0] = v00;
          t[1] = v10;
          t[2] = v11;
          t[3] = v00;
          t[4] = v11;
          t[5] = v01;
        }
      }
      rtcCommitGeometry(mesh);
      rtcAttachGeometry(this->Scene, mesh);
    }
    rtcReleaseGeometry(mesh);
    rtcCommitScene(this->Scene);
    const RTCError code = rtcGetDeviceError(this->Device);
    if (code != RTC_ERROR_NONE || !vertices || !triangles)
    {
      std::ostringstream msg;
      msg << "Embree cannot build the exact mode's " << 2 * nx * ny << " triangles (error " << code
          << (code == RTC_ERROR_OUT_OF_MEMORY ? ": out of memory" : "") << ")";
      error = msg.str();
      return false;
    }
    return true;
  }

  // The plane of triangle prim: unit normal n (n_z > 0) and its first vertex.
  void Facet(unsigned prim, double n[3], double p0[3]) const
  {
    const NodeGrid& g = this->Field->Grid;
    const unsigned cell = prim / 2;
    const int i = static_cast<int>(cell % g.NX), j = static_cast<int>(cell / g.NX);
    const int i1 = i + 1 < g.NX ? i + 1 : 0, j1 = j + 1 < g.NY ? j + 1 : 0;
    const float* h = this->Field->H.data();
    const double h00 = h[static_cast<size_t>(j) * g.NX + i];
    const double h10 = h[static_cast<size_t>(j) * g.NX + i1];
    const double h01 = h[static_cast<size_t>(j1) * g.NX + i];
    const double h11 = h[static_cast<size_t>(j1) * g.NX + i1];
    // z = h00 + a (x - x00) + b (y - y00) over the triangle.
    const double a = prim % 2 ? (h11 - h01) / g.DX : (h10 - h00) / g.DX;
    const double b = prim % 2 ? (h01 - h00) / g.DY : (h11 - h10) / g.DY;
    const double norm = 1.0 / std::sqrt(a * a + b * b + 1.0);
    n[0] = -a * norm;
    n[1] = -b * norm;
    n[2] = norm;
    p0[0] = (i + 0.5) * g.DX;
    p0[1] = (j + 0.5) * g.DY;
    p0[2] = h00;
  }

  // The point p of the surface at (x, y) and its facet's normal n.
  void Below(double x, double y, double p[3], double n[3]) const
  {
    Cell c;
    this->Field->Grid.Locate(x, y, c);
    // Triangle 0 of a cell is the half with fx >= fy.
    const unsigned prim = 2 * static_cast<unsigned>(c.I00) + (c.FX >= c.FY ? 0 : 1);
    double p0[3];
    this->Facet(prim, n, p0);
    const double dx = Wrap(x - p0[0], this->Field->Grid.PX);
    const double dy = Wrap(y - p0[1], this->Field->Grid.PY);
    p[0] = p0[0] + dx;
    p[1] = p0[1] + dy;
    p[2] = p0[2] - (n[0] * dx + n[1] * dy) / n[2];
  }

  // The first hit of o + t d, 0 <= t <= tMax: the point p (in the period)
  // and its facet's unit normal n. False for no hit.
  bool Intersect(const double o[3], const double d[3], double tMax, double p[3], double n[3]) const
  {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    return this->Walk(o, d, tMax,
      [&](const double start[3], double length)
      {
        RTCRayHit ray;
        this->SetRay(ray.ray, start, d, length);
        ray.hit.geomID = RTC_INVALID_GEOMETRY_ID;
        ray.hit.primID = RTC_INVALID_GEOMETRY_ID;
        rtcIntersect1(this->Scene, &context, &ray);
        if (ray.hit.geomID == RTC_INVALID_GEOMETRY_ID)
        {
          return false;
        }
        // The point on the triangle's plane in double, from Embree's t where
        // the ray runs along the plane.
        double p0[3];
        this->Facet(ray.hit.primID, n, p0);
        const double dn = d[0] * n[0] + d[1] * n[1] + d[2] * n[2];
        const double along =
          ((p0[0] - start[0]) * n[0] + (p0[1] - start[1]) * n[1] + (p0[2] - start[2]) * n[2]);
        const double t = std::abs(dn) > 1e-6 ? along / dn : ray.ray.tfar;
        for (int c = 0; c < 3; ++c)
        {
          p[c] = start[c] + t * d[c];
        }
        return true;
      });
  }

  // Whether the surface blocks o + t d for 0 <= t <= tMax.
  bool Occluded(const double o[3], const double d[3], double tMax) const
  {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    return this->Walk(o, d, tMax,
      [&](const double start[3], double length)
      {
        RTCRay ray;
        this->SetRay(ray, start, d, length);
        rtcOccluded1(this->Scene, &context, &ray);
        return ray.tfar < 0.0f;
      });
  }

  // A thread's buffers for the shadow rays of a row of hits.
  struct Stream
  {
    std::vector<RTCRay> Rays;
    std::vector<std::array<double, 3>> Starts;
    std::vector<double> Lengths, Ends;
    std::vector<size_t> Which;
  };

  // The visibility toward l (0 or 1) of the n hits: 0 where the shading
  // normal or the facet faces away, 1 where nothing can be higher than the
  // shadow ray's start, else by the shadow ray, whose pieces in the hit's
  // period go to Embree as one stream (about a tenth faster than one by one;
  // the stream is the row's, so the same for any number of threads).
  void Visibility(
    const Hit* hits, size_t n, const double l[3], double* visible, Stream& stream) const
  {
    const HeightField& f = *this->Field;
    const double lxy = std::hypot(l[0], l[1]);
    stream.Rays.resize(n);
    stream.Starts.resize(n);
    stream.Lengths.resize(n);
    stream.Ends.resize(n);
    stream.Which.resize(n);
    size_t m = 0;
    for (size_t k = 0; k < n; ++k)
    {
      const Hit& hit = hits[k];
      visible[k] = 0.0;
      if (hit.N[0] * l[0] + hit.N[1] * l[1] + hit.N[2] * l[2] <= 0.0 ||
        hit.NF[0] * l[0] + hit.NF[1] * l[1] + hit.NF[2] * l[2] <= 0.0)
      {
        continue;
      }
      visible[k] = 1.0;
      const double o[3] = { hit.P[0] + this->Offset * hit.NF[0],
        hit.P[1] + this->Offset * hit.NF[1], hit.P[2] + this->Offset * hit.NF[2] };
      if (o[2] >= f.HMax)
      {
        continue;
      }
      // Shadow rays end above the highest node, or after MaxTravel.
      double tMax = (f.HMax + this->Offset - o[2]) / l[2];
      if (lxy > 0.0)
      {
        tMax = std::min(tMax, f.MaxTravel / lxy);
      }
      double* p = stream.Starts[m].data();
      this->WrapIn(o, p);
      double tx, ty;
      this->Borders(p, l, tx, ty);
      stream.Lengths[m] = std::min({ tx, ty, tMax });
      stream.Ends[m] = tMax;
      stream.Which[m] = k;
      this->SetRay(stream.Rays[m], p, l, stream.Lengths[m] + this->Offset);
      ++m;
    }
    if (m == 0)
    {
      return;
    }
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    rtcOccluded1M(
      this->Scene, &context, stream.Rays.data(), static_cast<unsigned>(m), sizeof(RTCRay));
    for (size_t q = 0; q < m; ++q)
    {
      if (stream.Rays[q].tfar < 0.0f)
      {
        visible[stream.Which[q]] = 0.0;
      }
      else if (stream.Lengths[q] < stream.Ends[q])
      {
        // On across the border, from Offset before it.
        const double back = std::max(0.0, stream.Lengths[q] - this->Offset);
        const double* p = stream.Starts[q].data();
        const double start[3] = { p[0] + back * l[0], p[1] + back * l[1], p[2] + back * l[2] };
        if (this->Occluded(start, l, stream.Ends[q] - back))
        {
          visible[stream.Which[q]] = 0.0;
        }
      }
    }
  }

  // How far above the surface the rays toward a light start.
  double Offset = 0.0;

private:
  void SetRay(RTCRay& ray, const double start[3], const double d[3], double length) const
  {
    ray.org_x = static_cast<float>(start[0]);
    ray.org_y = static_cast<float>(start[1]);
    ray.org_z = static_cast<float>(start[2]);
    ray.dir_x = static_cast<float>(d[0]);
    ray.dir_y = static_cast<float>(d[1]);
    ray.dir_z = static_cast<float>(d[2]);
    ray.tnear = 0.0f;
    ray.tfar = static_cast<float>(length);
    ray.time = 0.0f;
    ray.mask = ~0u;
    ray.id = 0;
    ray.flags = 0;
  }

  // o wrapped into the period.
  void WrapIn(const double o[3], double p[3]) const
  {
    const NodeGrid& g = this->Field->Grid;
    p[0] = o[0] - g.PX * std::floor((o[0] - this->X0) / g.PX);
    p[1] = o[1] - g.PY * std::floor((o[1] - this->Y0) / g.PY);
    p[2] = o[2];
  }

  // The distances from p (in the period) along d to the period's x and y
  // borders (infinite along a border).
  void Borders(const double p[3], const double d[3], double& tx, double& ty) const
  {
    const NodeGrid& g = this->Field->Grid;
    tx = ty = std::numeric_limits<double>::infinity();
    if (d[0] != 0.0)
    {
      tx = std::max(0.0, ((d[0] > 0.0 ? this->X0 + g.PX : this->X0) - p[0]) / d[0]);
    }
    if (d[1] != 0.0)
    {
      ty = std::max(0.0, ((d[1] > 0.0 ? this->Y0 + g.PY : this->Y0) - p[1]) / d[1]);
    }
  }

  // Trace o + t d, 0 <= t <= tMax, one piece per crossing of the period:
  // trace(start, length) for each piece until it returns true. Pieces after
  // the first start Offset early and end Offset late, so that a hit on the
  // period's border is found on one side or the other.
  template <typename Trace>
  bool Walk(const double o[3], const double d[3], double tMax, Trace&& trace) const
  {
    const NodeGrid& g = this->Field->Grid;
    double p[3];
    this->WrapIn(o, p);
    double t = 0.0;
    for (long piece = 0; piece < this->MaxSegments && t <= tMax; ++piece)
    {
      double tx, ty;
      this->Borders(p, d, tx, ty);
      const double s = std::min({ tx, ty, tMax - t });
      const double back = piece > 0 ? this->Offset : 0.0;
      const double start[3] = { p[0] - back * d[0], p[1] - back * d[1], p[2] - back * d[2] };
      if (trace(start, s + back + this->Offset))
      {
        return true;
      }
      if (s >= tMax - t)
      {
        return false;
      }
      for (int c = 0; c < 3; ++c)
      {
        p[c] += s * d[c];
      }
      t += s;
      if (s == tx)
      {
        p[0] = d[0] > 0.0 ? this->X0 : this->X0 + g.PX;
      }
      if (s == ty)
      {
        p[1] = d[1] > 0.0 ? this->Y0 : this->Y0 + g.PY;
      }
    }
    return false;
  }

  RTCDevice Device = nullptr;
  RTCScene Scene = nullptr;
  const HeightField* Field = nullptr;
  double X0 = 0.0, Y0 = 0.0;
  long MaxSegments = 0;
};

// The exact mode's primary ray through (x0, y0, zRef) along -v: the hit
// point, its facet's normal, and the facet or the interpolated normal.
void TraceExact(const HeightField& f, const ExactSurface& surface, bool facetNormals, double x0,
  double y0, double zRef, const double v[3], Hit& hit)
{
  // Start just above the highest node.
  const double zStart = f.HMax + surface.Offset;
  const double back = (zStart - zRef) / v[2];
  const double o[3] = { x0 + back * v[0], y0 + back * v[1], zStart };
  const double d[3] = { -v[0], -v[1], -v[2] };
  double tMax = (zStart - f.HMin) / v[2] + surface.Offset;
  const double vxy = std::hypot(v[0], v[1]);
  if (vxy > 0.0)
  {
    // Near the horizon, stop after MaxTravel (8 periods): the ray skims.
    tMax = std::min(tMax, f.MaxTravel / vxy);
  }
  if (!surface.Intersect(o, d, tMax, hit.P, hit.NF))
  {
    // A skimming ray takes the surface below its end.
    surface.Below(o[0] + tMax * d[0], o[1] + tMax * d[1], hit.P, hit.NF);
  }
  Shade(f, hit.P[0], hit.P[1], hit);
  if (facetNormals)
  {
    std::copy(hit.NF, hit.NF + 3, hit.N);
  }
}

// The height of the reference plane of the primary rays.
double ReferenceHeight(const HeightField& f, int plane)
{
  if (plane == vtkBTFHeightFieldSource::Base)
  {
    return f.HMin;
  }
  if (plane == vtkBTFHeightFieldSource::Mean)
  {
    double sum = 0.0;
    for (float h : f.H)
    {
      sum += h;
    }
    return sum / static_cast<double>(f.H.size());
  }
  return f.HMax;
}

// splitmix64: a fixed, well-mixed hash for the ray placement.
uint64_t Mix(uint64_t z)
{
  z += 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

double RadicalInverse2(uint32_t bits)
{
  bits = (bits << 16u) | (bits >> 16u);
  bits = ((bits & 0x55555555u) << 1u) | ((bits & 0xAAAAAAAAu) >> 1u);
  bits = ((bits & 0x33333333u) << 2u) | ((bits & 0xCCCCCCCCu) >> 2u);
  bits = ((bits & 0x0F0F0F0Fu) << 4u) | ((bits & 0xF0F0F0F0u) >> 4u);
  bits = ((bits & 0x00FF00FFu) << 8u) | ((bits & 0xFF00FF00u) >> 8u);
  return bits * 2.3283064365386963e-10;
}

// The scalars of a 2D image, or the reason there are none.
vtkDataArray* ImageValues(vtkImageData* image, const char* what, std::string& error)
{
  int dims[3];
  image->GetDimensions(dims);
  std::ostringstream msg;
  if (dims[0] < 1 || dims[1] < 1 || dims[2] != 1)
  {
    msg << "the " << what << " image has dimensions " << dims[0] << " x " << dims[1] << " x "
        << dims[2] << ", expected a 2D image";
    error = msg.str();
    return nullptr;
  }
  vtkDataArray* values = image->GetPointData()->GetScalars();
  if (!values && image->GetPointData()->GetNumberOfArrays() > 0)
  {
    values = image->GetPointData()->GetArray(0);
  }
  if (!values || values->GetNumberOfTuples() != static_cast<vtkIdType>(dims[0]) * dims[1])
  {
    msg << "the " << what << " image has no point scalars";
    error = msg.str();
    return nullptr;
  }
  return values;
}

// The unique directions of m entries (get(k, d) writes entry k) and, per
// entry, the index of its direction.
template <typename Get>
void Unique(
  vtkIdType m, Get&& get, std::vector<std::array<double, 3>>& unique, std::vector<int>& index)
{
  std::map<std::array<double, 3>, int> seen;
  index.resize(m);
  for (vtkIdType k = 0; k < m; ++k)
  {
    std::array<double, 3> d;
    get(k, d.data());
    auto it = seen.find(d);
    if (it == seen.end())
    {
      it = seen.emplace(d, static_cast<int>(unique.size())).first;
      unique.push_back(d);
    }
    index[k] = it->second;
  }
}

// The (view, light) pair of each image, by view: the unique views and
// lights and, per view, the (image, light) pairs it is in.
struct PairList
{
  vtkIdType Images = 0;
  std::vector<std::array<double, 3>> Views, Lights;
  std::vector<std::vector<std::pair<vtkIdType, int>>> ByView;

  // get(k, v, l) writes the view and light of image k.
  template <typename Get>
  void Fill(vtkIdType m, Get&& get)
  {
    this->Images = m;
    std::vector<int> viewIndex, lightIndex;
    double other[3];
    Unique(
      m, [&](vtkIdType k, double* d) { get(k, d, other); }, this->Views, viewIndex);
    Unique(
      m, [&](vtkIdType k, double* d) { get(k, other, d); }, this->Lights, lightIndex);
    this->ByView.assign(this->Views.size(), {});
    for (vtkIdType k = 0; k < m; ++k)
    {
      this->ByView[viewIndex[k]].emplace_back(k, lightIndex[k]);
    }
  }

  // View vi's pairs whose light is in [l0, l1).
  std::vector<std::pair<vtkIdType, int>> InBatch(size_t vi, size_t l0, size_t l1) const
  {
    std::vector<std::pair<vtkIdType, int>> todo;
    for (const auto& p : this->ByView[vi])
    {
      if (p.second >= static_cast<int>(l0) && p.second < static_cast<int>(l1))
      {
        todo.push_back(p);
      }
    }
    return todo;
  }
};

// The positions (x, y in [0, 1)) of the R rays of each of the texels, the
// same for every view. Fixed (jitter off): ((r + 1/2) / R, the radical
// inverse of r shifted by 1/(2R)), a Hammersley pattern. Jittered: in the
// fast mode each ray uniformly at random from a hash of (seed, texel, ray);
// in the exact mode the fixed pattern shifted, with wrap, by one random
// offset per texel from a hash of (seed, texel), so that a texel's rays stay
// stratified (one in each 1/R of x, and for R a power of 2 one in each
// 1/R of y) while the texels' patterns differ.
std::vector<double> PlaceRays(vtkIdType texels, int R, bool jitter, bool stratified, unsigned seed)
{
  std::vector<double> placement(2 * static_cast<size_t>(texels) * R);
  for (vtkIdType t = 0; t < texels; ++t)
  {
    const uint64_t texelHash = Mix((static_cast<uint64_t>(seed) << 32) ^ t);
    const double shift[2] = { (Mix(texelHash) >> 11) * 0x1.0p-53,
      (Mix(Mix(texelHash)) >> 11) * 0x1.0p-53 };
    for (int r = 0; r < R; ++r)
    {
      double* p = &placement[2 * (t * R + r)];
      if (jitter && !stratified)
      {
        const uint64_t h = Mix(texelHash + r);
        p[0] = (h >> 11) * 0x1.0p-53;
        p[1] = (Mix(h) >> 11) * 0x1.0p-53;
        continue;
      }
      p[0] = (r + 0.5) / R;
      p[1] = Fract(RadicalInverse2(static_cast<uint32_t>(r)) + 0.5 / R);
      if (jitter)
      {
        p[0] = Fract(p[0] + shift[0]);
        p[1] = Fract(p[1] + shift[1]);
      }
    }
  }
  return placement;
}

// The shading of a sample, a row of texels at a time: the hits of the row's
// rays toward a view, then for each light the hits' visibility and the
// row's texels, the average of the rays' values.
class RowShader
{
public:
  const HeightField& Field;
  // The exact mode's surface; null in the fast mode.
  const ExactSurface* Surface;
  bool FacetNormals;
  int X, R;
  // The reference plane's height.
  double ZRef;
  const std::vector<double>& Placement;
  double SpecularNorm, Exponent;
  // Below this n.h the lobe is under 1e-9 of its peak: the pow is skipped.
  double LobeCutoff;

  // The hits of row j's rays along -v.
  void Trace(int j, const double v[3], Hit* hits) const
  {
    for (int i = 0; i < this->X; ++i)
    {
      const vtkIdType t = static_cast<vtkIdType>(j) * this->X + i;
      for (int r = 0; r < this->R; ++r)
      {
        const double* p = &this->Placement[2 * (t * this->R + r)];
        Hit& hit = hits[static_cast<size_t>(i) * this->R + r];
        if (this->Surface)
        {
          TraceExact(this->Field, *this->Surface, this->FacetNormals, i + p[0], j + p[1],
            this->ZRef, v, hit);
        }
        else
        {
          // Where the line through the reference plane's point crosses
          // z = HMax.
          const double up = (this->Field.HMax - this->ZRef) / v[2];
          TracePrimary(this->Field, i + p[0] + up * v[0], j + p[1] + up * v[1], v, hit);
        }
      }
    }
  }

  // The visibility toward l of the n hits: the exact mode's shadow rays, or
  // the fast mode's visibility map of l.
  void Light(const Hit* hits, size_t n, const double l[3], const float* map, double* lit,
    ExactSurface::Stream& stream) const
  {
    if (this->Surface)
    {
      this->Surface->Visibility(hits, n, l, lit, stream);
      return;
    }
    for (size_t k = 0; k < n; ++k)
    {
      lit[k] = NodeGrid::Interpolate(map, hits[k].Where);
    }
  }

  // The row's X texels toward v under l from its hits and their visibility.
  void Shade(
    const Hit* hits, const double* lit, const double v[3], const double l[3], float* out) const
  {
    double h[3] = { v[0] + l[0], v[1] + l[1], v[2] + l[2] };
    const double hn = std::sqrt(h[0] * h[0] + h[1] * h[1] + h[2] * h[2]);
    for (double& c : h)
    {
      c /= hn;
    }
    for (int i = 0; i < this->X; ++i)
    {
      double sum[3] = { 0.0, 0.0, 0.0 };
      for (int r = 0; r < this->R; ++r)
      {
        const Hit& hit = hits[static_cast<size_t>(i) * this->R + r];
        const double nl = hit.N[0] * l[0] + hit.N[1] * l[1] + hit.N[2] * l[2];
        if (nl <= 0.0)
        {
          continue;
        }
        const double visible = lit[static_cast<size_t>(i) * this->R + r];
        if (visible <= 0.0)
        {
          continue;
        }
        const double nh = hit.N[0] * h[0] + hit.N[1] * h[1] + hit.N[2] * h[2];
        const double specular = (this->SpecularNorm > 0.0 && nh > this->LobeCutoff)
          ? this->SpecularNorm * std::pow(nh, this->Exponent)
          : 0.0;
        const double w = visible * nl;
        for (int c = 0; c < 3; ++c)
        {
          sum[c] += w * (hit.A[c] + specular);
        }
      }
      for (int c = 0; c < 3; ++c)
      {
        out[3 * i + c] = static_cast<float>(sum[c] / this->R);
      }
    }
  }

  // Rows [j0, j1) of the images of the pairs todo, all with the view v, into
  // the sample btf of the given texels per image; maps holds the fast mode's
  // visibility maps of lights l0 on, nodes floats each. False when the
  // row's buffers cannot be allocated.
  bool Rows(int j0, int j1, const double v[3], const std::vector<std::pair<vtkIdType, int>>& todo,
    const std::vector<std::array<double, 3>>& lights, size_t l0, const float* maps, size_t nodes,
    float* btf, vtkIdType texels) const
  {
    std::vector<Hit> hits;
    std::vector<double> lit;
    ExactSurface::Stream stream;
    try
    {
      hits.resize(static_cast<size_t>(this->X) * this->R);
      lit.resize(hits.size());
    }
    catch (const std::bad_alloc&)
    {
      return false;
    }
    for (int j = j0; j < j1; ++j)
    {
      this->Trace(j, v, hits.data());
      for (const auto& pair : todo)
      {
        const double* l = lights[pair.second].data();
        if (!(l[2] > 0.0))
        {
          continue;
        }
        const float* map = this->Surface ? nullptr : maps + (pair.second - l0) * nodes;
        this->Light(hits.data(), hits.size(), l, map, lit.data(), stream);
        this->Shade(hits.data(), lit.data(), v, l,
          btf + 3 * (pair.first * texels + static_cast<vtkIdType>(j) * this->X));
      }
    }
    return true;
  }

  // Every row of the images of the pairs todo, all with the view v, on
  // vtkSMPTools (nothing above the horizon): see Rows. Throws bad_alloc when
  // a thread cannot allocate its rows.
  void View(int Y, const double v[3], const std::vector<std::pair<vtkIdType, int>>& todo,
    const std::vector<std::array<double, 3>>& lights, size_t l0, const float* maps, size_t nodes,
    float* btf) const
  {
    if (!(v[2] > 0.0))
    {
      return;
    }
    const vtkIdType texels = static_cast<vtkIdType>(this->X) * Y;
    std::atomic<bool> outOfMemory(false);
    vtkSMPTools::For(0, Y,
      [&](int j0, int j1)
      {
        if (!this->Rows(j0, j1, v, todo, lights, l0, maps, nodes, btf, texels))
        {
          outOfMemory = true;
        }
      });
    if (outOfMemory)
    {
      throw std::bad_alloc();
    }
  }
};
}

//------------------------------------------------------------------------------
class vtkBTFHeightFieldSource::Internals
{
public:
  // The texture size, HeightScale and the node grid's dimensions (nx, ny:
  // the height image's, 0 without one, or TextureSize x Oversampling);
  // false with a message when one is out of range.
  static bool CheckField(
    vtkBTFHeightFieldSource* self, uint64_t& nx, uint64_t& ny, std::string& error)
  {
    const int X = self->TextureSize[0], Y = self->TextureSize[1];
    std::ostringstream msg;
    if (X < 1 || Y < 1)
    {
      msg << "the texture size " << X << " x " << Y << " has a dimension below 1";
      error = msg.str();
      return false;
    }
    if (!std::isfinite(self->HeightScale))
    {
      msg << "HeightScale is " << self->HeightScale << ", expected a finite value";
      error = msg.str();
      return false;
    }
    nx = ny = 0;
    if (self->Pattern == User)
    {
      if (self->HeightImage)
      {
        int dims[3];
        self->HeightImage->GetDimensions(dims);
        nx = static_cast<uint64_t>(std::max(dims[0], 0));
        ny = static_cast<uint64_t>(std::max(dims[1], 0));
      }
      return true;
    }
    nx = Mul(static_cast<uint64_t>(X), static_cast<uint64_t>(self->GetEffectiveOversampling()));
    ny = Mul(static_cast<uint64_t>(Y), static_cast<uint64_t>(self->GetEffectiveOversampling()));
    if (nx > VTK_INT_MAX || ny > VTK_INT_MAX)
    {
      msg << "TextureSize " << X << " x " << Y << " with Oversampling "
          << self->GetEffectiveOversampling() << " makes a height grid of " << nx << " x " << ny
          << " nodes, more than " << VTK_INT_MAX << " along a side";
      error = msg.str();
      return false;
    }
    return true;
  }

  // The height grid's share of the memory: heights and slopes, and the
  // User albedo.
  static void AddFieldMemory(
    vtkBTFHeightFieldSource* self, uint64_t nx, uint64_t ny, MemoryBudget& budget)
  {
    std::ostringstream what;
    what << "the height grid of " << nx << " x " << ny << " nodes (";
    if (self->Pattern == User)
    {
      what << "the height image";
    }
    else
    {
      what << "TextureSize " << self->TextureSize[0] << " x " << self->TextureSize[1]
           << ", Oversampling " << self->GetEffectiveOversampling();
    }
    what << ")";
    budget.Add(Mul(Mul(nx, ny), 3 * sizeof(float)), what.str());
    if (self->Pattern == User && self->AlbedoImage)
    {
      int dims[3];
      self->AlbedoImage->GetDimensions(dims);
      budget.Add(Mul(Mul(static_cast<uint64_t>(std::max(dims[0], 0)),
                       static_cast<uint64_t>(std::max(dims[1], 0))),
                   3 * sizeof(float)),
        "the albedo image's copy");
    }
  }

  // The shading parameters: finite, and a peak value within the float
  // range of the sample.
  static bool CheckShading(vtkBTFHeightFieldSource* self, std::string& error)
  {
    std::ostringstream msg;
    for (auto named : { std::make_pair(self->SpecularAlbedo, "SpecularAlbedo"),
           std::make_pair(self->SpecularExponent, "SpecularExponent") })
    {
      if (!std::isfinite(named.first))
      {
        msg << named.second << " is " << named.first << ", expected a finite value";
        error = msg.str();
        return false;
      }
    }
    const double ks = self->SpecularAlbedo, e = self->SpecularExponent;
    const double peak = ks * (e + 8.0) / (8.0 * Pi);
    if (!(peak + 1.0 / Pi <= FLT_MAX))
    {
      msg << "SpecularAlbedo " << ks << " with SpecularExponent " << e
          << " makes the specular peak ks (e + 8) / (8 pi) " << peak
          << ", beyond the float range of the sample";
      error = msg.str();
      return false;
    }
    return true;
  }

  // The number of images of the current directions: the lists' length, or
  // the grid's product (saturating at UINT64_MAX).
  static uint64_t CountImages(vtkBTFHeightFieldSource* self)
  {
    if (self->ViewDirections && self->LightDirections)
    {
      return static_cast<uint64_t>(
        std::max<vtkIdType>(self->ViewDirections->GetNumberOfTuples(), 0));
    }
    uint64_t m = 1;
    for (int n : self->AngularResolution)
    {
      m = Mul(m, static_cast<uint64_t>(std::max(n, 0)));
    }
    return m;
  }

  // GenerateHeightField's work, and RequestData's: false with a message on
  // invalid input (an aborted run succeeds with an empty output).
  static bool FillHeightField(
    vtkBTFHeightFieldSource* self, vtkImageData* image, std::string& error);
  static bool Execute(vtkBTFHeightFieldSource* self, vtkImageData* output, std::string& error);

  // Execute's steps. The parameters, then the (view, light) pairs (their
  // count and its description in from), then the memory all of it needs;
  // false with a message when one is invalid.
  static bool CheckRun(
    vtkBTFHeightFieldSource* self, uint64_t& nx, uint64_t& ny, std::string& error);
  static bool CheckDirections(
    vtkBTFHeightFieldSource* self, uint64_t& images, std::string& from, std::string& error);
  static bool CheckMemory(vtkBTFHeightFieldSource* self, uint64_t nx, uint64_t ny, uint64_t images,
    const std::string& from, std::string& error);
  // The pairs of the explicit lists or of the Omega grid.
  static void ListPairs(vtkBTFHeightFieldSource* self, PairList& pairs);
  // The output sample of m images with its directions.
  static bool AllocateOutput(
    vtkBTFHeightFieldSource* self, vtkImageData* output, vtkIdType m, std::string& error);
  // Every image of the pairs, with progress; an abort empties the output.
  static bool Render(vtkBTFHeightFieldSource* self, const RowShader& shader, const PairList& pairs,
    vtkImageData* output);

  // Build the height field for the current parameters; false with a message
  // on invalid input.
  static bool BuildField(vtkBTFHeightFieldSource* self, HeightField& f, std::string& error)
  {
    uint64_t nx = 0, ny = 0;
    if (!CheckField(self, nx, ny, error))
    {
      return false;
    }
    const int X = self->TextureSize[0], Y = self->TextureSize[1];
    std::ostringstream msg;
    f.Grid.PX = X;
    f.Grid.PY = Y;
    if (self->Pattern != User)
    {
      f.User = false;
      f.Analytic.Initialize(self->Pattern, X, Y);
      f.Grid.NX = X * self->GetEffectiveOversampling();
      f.Grid.NY = Y * self->GetEffectiveOversampling();
      f.Grid.DX = f.Grid.PX / f.Grid.NX;
      f.Grid.DY = f.Grid.PY / f.Grid.NY;
      f.H.resize(static_cast<size_t>(f.Grid.NX) * f.Grid.NY);
      vtkSMPTools::For(0, f.Grid.NY,
        [&](int j0, int j1)
        {
          for (int j = j0; j < j1; ++j)
          {
            for (int i = 0; i < f.Grid.NX; ++i)
            {
              f.H[static_cast<size_t>(j) * f.Grid.NX + i] = static_cast<float>(self->HeightScale *
                f.Analytic.Evaluate((i + 0.5) * f.Grid.DX, (j + 0.5) * f.Grid.DY, nullptr));
            }
          }
        });
      for (size_t k = 0; k < f.H.size(); ++k)
      {
        if (!std::isfinite(f.H[k]))
        {
          const int i = static_cast<int>(k % f.Grid.NX), j = static_cast<int>(k / f.Grid.NX);
          msg << "HeightScale " << self->HeightScale << " makes the height at node (" << i << ", "
              << j << ") "
              << self->HeightScale *
              f.Analytic.Evaluate((i + 0.5) * f.Grid.DX, (j + 0.5) * f.Grid.DY, nullptr)
              << " texels, beyond the float range of the height grid";
          error = msg.str();
          return false;
        }
      }
      return f.Finish(self->HeightScale, error);
    }

    f.User = true;
    if (!self->HeightImage)
    {
      error = "the User pattern needs a height image (SetHeightImage)";
      return false;
    }
    vtkDataArray* heights = ImageValues(self->HeightImage, "height", error);
    if (!heights)
    {
      return false;
    }
    int dims[3];
    self->HeightImage->GetDimensions(dims);
    f.Grid.NX = dims[0];
    f.Grid.NY = dims[1];
    f.Grid.DX = f.Grid.PX / f.Grid.NX;
    f.Grid.DY = f.Grid.PY / f.Grid.NY;
    f.H.resize(static_cast<size_t>(dims[0]) * dims[1]);
    for (vtkIdType k = 0; k < heights->GetNumberOfTuples(); ++k)
    {
      const double h = heights->GetComponent(k, 0);
      if (!std::isfinite(h))
      {
        msg << "the height image has a non-finite value at pixel " << k;
        error = msg.str();
        return false;
      }
      if (!(std::abs(self->HeightScale * h) <= FLT_MAX))
      {
        msg << "HeightScale " << self->HeightScale << " makes the height of pixel " << k << " "
            << self->HeightScale * h << " texels, beyond the float range of the height grid";
        error = msg.str();
        return false;
      }
      f.H[k] = static_cast<float>(self->HeightScale * h);
    }
    if (!f.Finish(self->HeightScale, error))
    {
      return false;
    }

    if (self->AlbedoImage)
    {
      vtkDataArray* albedo = ImageValues(self->AlbedoImage, "albedo", error);
      if (!albedo)
      {
        return false;
      }
      const int nc = albedo->GetNumberOfComponents();
      if (nc != 1 && nc != 3 && nc != 4)
      {
        msg << "the albedo image has " << nc << " components, expected 1, 3 or 4";
        error = msg.str();
        return false;
      }
      const double scale = albedo->GetDataType() == VTK_UNSIGNED_CHAR ? 1.0 / 255.0 : 1.0;
      self->AlbedoImage->GetDimensions(dims);
      f.AlbedoGrid.NX = dims[0];
      f.AlbedoGrid.NY = dims[1];
      f.AlbedoGrid.PX = X;
      f.AlbedoGrid.PY = Y;
      f.AlbedoGrid.DX = f.AlbedoGrid.PX / dims[0];
      f.AlbedoGrid.DY = f.AlbedoGrid.PY / dims[1];
      for (auto& channel : f.AlbedoRGB)
      {
        channel.resize(albedo->GetNumberOfTuples());
      }
      for (vtkIdType k = 0; k < albedo->GetNumberOfTuples(); ++k)
      {
        for (int c = 0; c < 3; ++c)
        {
          const double a = scale * albedo->GetComponent(k, nc == 1 ? 0 : c);
          if (!std::isfinite(a))
          {
            msg << "the albedo image has a non-finite value at pixel " << k;
            error = msg.str();
            return false;
          }
          f.AlbedoRGB[c][k] = static_cast<float>(std::min(std::max(a, 0.0), 1.0));
        }
      }
    }
    return true;
  }
};

//------------------------------------------------------------------------------
vtkBTFHeightFieldSource::vtkBTFHeightFieldSource()
{
  this->SetNumberOfInputPorts(0);
  this->SetNumberOfOutputPorts(1);
}

//------------------------------------------------------------------------------
vtkBTFHeightFieldSource::~vtkBTFHeightFieldSource() = default;

//------------------------------------------------------------------------------
bool vtkBTFHeightFieldSource::SetPatternByName(const char* name)
{
  if (!name)
  {
    return false;
  }
  std::string lower(name);
  std::transform(lower.begin(), lower.end(), lower.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (int p = Tube; p <= User; ++p)
  {
    if (lower == PatternNames[p])
    {
      this->SetPattern(p);
      return true;
    }
  }
  return false;
}

//------------------------------------------------------------------------------
const char* vtkBTFHeightFieldSource::GetPatternName(int pattern)
{
  return pattern >= Tube && pattern <= User ? PatternNames[pattern] : nullptr;
}

//------------------------------------------------------------------------------
void vtkBTFHeightFieldSource::SetViewDirections(vtkDataArray* directions)
{
  if (this->ViewDirections != directions)
  {
    this->ViewDirections = directions;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkBTFHeightFieldSource::SetLightDirections(vtkDataArray* directions)
{
  if (this->LightDirections != directions)
  {
    this->LightDirections = directions;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
vtkDataArray* vtkBTFHeightFieldSource::GetViewDirections()
{
  return this->ViewDirections;
}

//------------------------------------------------------------------------------
vtkDataArray* vtkBTFHeightFieldSource::GetLightDirections()
{
  return this->LightDirections;
}

//------------------------------------------------------------------------------
void vtkBTFHeightFieldSource::SetHeightImage(vtkImageData* image)
{
  if (this->HeightImage != image)
  {
    this->HeightImage = image;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
vtkImageData* vtkBTFHeightFieldSource::GetHeightImage()
{
  return this->HeightImage;
}

//------------------------------------------------------------------------------
void vtkBTFHeightFieldSource::SetAlbedoImage(vtkImageData* image)
{
  if (this->AlbedoImage != image)
  {
    this->AlbedoImage = image;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
vtkImageData* vtkBTFHeightFieldSource::GetAlbedoImage()
{
  return this->AlbedoImage;
}

//------------------------------------------------------------------------------
int vtkBTFHeightFieldSource::GetEffectiveOversampling()
{
  if (this->Oversampling > 0)
  {
    return this->Oversampling;
  }
  return this->Mode == Exact ? 4 : 2;
}

//------------------------------------------------------------------------------
vtkMTimeType vtkBTFHeightFieldSource::GetMTime()
{
  vtkMTimeType t = this->Superclass::GetMTime();
  for (vtkObject* o :
    { static_cast<vtkObject*>(this->ViewDirections), static_cast<vtkObject*>(this->LightDirections),
      static_cast<vtkObject*>(this->HeightImage), static_cast<vtkObject*>(this->AlbedoImage) })
  {
    if (o)
    {
      t = std::max(t, o->GetMTime());
    }
  }
  return t;
}

//------------------------------------------------------------------------------
bool vtkBTFHeightFieldSource::GenerateHeightField(vtkImageData* image)
{
  if (!image)
  {
    vtkErrorMacro("GenerateHeightField: no image given");
    return false;
  }
  uint64_t nx = 0, ny = 0;
  std::string error;
  MemoryBudget budget;
  if (Internals::CheckField(this, nx, ny, error))
  {
    Internals::AddFieldMemory(this, nx, ny, budget);
    budget.Add(Mul(Mul(nx, ny), 4 * sizeof(float)), "the height field image");
  }
  if (!error.empty() || !budget.Check(error))
  {
    vtkErrorMacro(<< error);
    return false;
  }
  try
  {
    if (Internals::FillHeightField(this, image, error))
    {
      return true;
    }
    vtkErrorMacro(<< error);
    return false;
  }
  catch (const std::bad_alloc&)
  {
    image->Initialize();
    vtkErrorMacro(
      "ran out of memory making the height field image of " << nx << " x " << ny << " nodes");
    return false;
  }
}

//------------------------------------------------------------------------------
bool vtkBTFHeightFieldSource::Internals::FillHeightField(
  vtkBTFHeightFieldSource* self, vtkImageData* image, std::string& error)
{
  HeightField f;
  if (!BuildField(self, f, error))
  {
    return false;
  }
  image->Initialize();
  image->SetDimensions(f.Grid.NX, f.Grid.NY, 1);
  image->SetSpacing(f.Grid.DX, f.Grid.DY, 1.0);
  image->SetOrigin(0.5 * f.Grid.DX, 0.5 * f.Grid.DY, 0.0);
  vtkNew<vtkFloatArray> height;
  height->SetName("Height");
  height->SetNumberOfTuples(static_cast<vtkIdType>(f.H.size()));
  vtkNew<vtkFloatArray> albedo;
  albedo->SetName("Albedo");
  albedo->SetNumberOfComponents(3);
  albedo->SetNumberOfTuples(static_cast<vtkIdType>(f.H.size()));
  for (int j = 0; j < f.Grid.NY; ++j)
  {
    for (int i = 0; i < f.Grid.NX; ++i)
    {
      const vtkIdType id = static_cast<vtkIdType>(j) * f.Grid.NX + i;
      height->SetValue(id, f.H[id]);
      double rgb[3];
      f.Albedo((i + 0.5) * f.Grid.DX, (j + 0.5) * f.Grid.DY, rgb);
      albedo->SetTuple(id, rgb);
    }
  }
  image->GetPointData()->SetScalars(height);
  image->GetPointData()->AddArray(albedo);
  return true;
}

//------------------------------------------------------------------------------
int vtkBTFHeightFieldSource::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  // Out-of-range counts are reported by RequestData.
  const uint64_t m = Internals::CountImages(this);
  vtkBTFSample::SetOutputInformation(outputVector->GetInformationObject(0),
    std::max(this->TextureSize[0], 1), std::max(this->TextureSize[1], 1),
    m >= 1 && m <= VTK_INT_MAX ? static_cast<vtkIdType>(m) : 1);
  return 1;
}

//------------------------------------------------------------------------------
int vtkBTFHeightFieldSource::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkImageData* output = vtkImageData::GetData(outputVector);
  output->Initialize();
  this->NumberOfEvaluations = 0.0;
  std::string error;
  bool ok = false;
  try
  {
    ok = Internals::Execute(this, output, error);
  }
  catch (const std::bad_alloc&)
  {
    std::ostringstream msg;
    msg << "ran out of memory generating a sample of TextureSize " << this->TextureSize[0] << " x "
        << this->TextureSize[1] << " with " << Internals::CountImages(this)
        << " images and RaysPerTexel " << this->RaysPerTexel;
    error = msg.str();
  }
  if (!ok)
  {
    vtkErrorMacro(<< error);
    output->Initialize();
    return 0;
  }
  return 1;
}

//------------------------------------------------------------------------------
bool vtkBTFHeightFieldSource::Internals::Execute(
  vtkBTFHeightFieldSource* self, vtkImageData* output, std::string& error)
{
  uint64_t nx = 0, ny = 0, images = 0;
  std::string from;
  if (!CheckRun(self, nx, ny, error) || !CheckDirections(self, images, from, error) ||
    !CheckMemory(self, nx, ny, images, from, error))
  {
    return false;
  }
  PairList pairs;
  ListPairs(self, pairs);
  HeightField field;
  if (!BuildField(self, field, error) || !AllocateOutput(self, output, pairs.Images, error))
  {
    return false;
  }
  const bool exact = self->Mode == Exact;
  ExactSurface surface;
  if (exact && !surface.Build(field, error))
  {
    return false;
  }
  const int X = self->TextureSize[0], Y = self->TextureSize[1];
  const std::vector<double> placement =
    PlaceRays(static_cast<vtkIdType>(X) * Y, self->RaysPerTexel, self->Jitter, exact, self->Seed);
  const double ks = self->SpecularAlbedo, e = self->SpecularExponent;
  const RowShader shader{ field, exact ? &surface : nullptr, self->ShadingNormals == Facet, X,
    self->RaysPerTexel, ReferenceHeight(field, self->ReferencePlane), placement,
    ks * (e + 8.0) / (8.0 * Pi), e, e > 0.0 ? std::pow(1e-9, 1.0 / e) : 0.0 };
  return Render(self, shader, pairs, output);
}

//------------------------------------------------------------------------------
bool vtkBTFHeightFieldSource::Internals::CheckRun(
  vtkBTFHeightFieldSource* self, uint64_t& nx, uint64_t& ny, std::string& error)
{
  if (!CheckField(self, nx, ny, error) || !CheckShading(self, error))
  {
    return false;
  }
  if (self->RaysPerTexel < 1)
  {
    std::ostringstream msg;
    msg << "RaysPerTexel is " << self->RaysPerTexel << ", expected at least 1";
    error = msg.str();
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkBTFHeightFieldSource::Internals::CheckDirections(
  vtkBTFHeightFieldSource* self, uint64_t& images, std::string& from, std::string& error)
{
  std::ostringstream msg, source;
  const int* n = self->AngularResolution;
  if (self->ViewDirections || self->LightDirections)
  {
    if (!self->ViewDirections || !self->LightDirections)
    {
      error = "an explicit direction list needs both ViewDirections and LightDirections";
      return false;
    }
    for (auto named : { std::make_pair(self->ViewDirections.Get(), "ViewDirections"),
           std::make_pair(self->LightDirections.Get(), "LightDirections") })
    {
      const std::string problem = vtkBTFSample::CheckDirections(named.first, named.second, -1);
      if (!problem.empty())
      {
        error = problem;
        return false;
      }
    }
    if (self->LightDirections->GetNumberOfTuples() != self->ViewDirections->GetNumberOfTuples())
    {
      msg << "ViewDirections has " << self->ViewDirections->GetNumberOfTuples()
          << " directions but LightDirections has " << self->LightDirections->GetNumberOfTuples();
      error = msg.str();
      return false;
    }
    source << "the direction lists";
  }
  else
  {
    if (n[0] < 1 || n[1] < 1 || n[2] < 1 || n[3] < 1)
    {
      msg << "the angular resolution " << n[0] << " x " << n[1] << " x " << n[2] << " x " << n[3]
          << " has a dimension below 1";
      error = msg.str();
      return false;
    }
    source << "AngularResolution " << n[0] << " x " << n[1] << " x " << n[2] << " x " << n[3];
  }
  from = source.str();
  images = CountImages(self);
  if (images > VTK_INT_MAX)
  {
    msg << from << " gives " << std::setprecision(6) << static_cast<double>(images)
        << (images == UINT64_MAX ? " or more" : "") << " images, more than the " << VTK_INT_MAX
        << " a sample holds";
    error = msg.str();
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkBTFHeightFieldSource::Internals::CheckMemory(vtkBTFHeightFieldSource* self, uint64_t nx,
  uint64_t ny, uint64_t images, const std::string& from, std::string& error)
{
  const uint64_t X = self->TextureSize[0], Y = self->TextureSize[1];
  const uint64_t R = self->RaysPerTexel;
  const int* n = self->AngularResolution;
  MemoryBudget budget;
  std::ostringstream what;
  what << "the sample of TextureSize " << X << " x " << Y << " with " << images
       << " images (3 floats a texel)";
  budget.Add(Mul(Mul(Mul(X, Y), images), 3 * sizeof(float)), what.str());
  what.str("");
  what << "the " << images << " (view, light) pairs of " << from;
  // Directions (and their copy in the output), indices and pairings.
  budget.Add(
    Mul(images, 4 * 3 * sizeof(double) + 2 * sizeof(int) + sizeof(vtkIdType) + 8), what.str());
  AddFieldMemory(self, nx, ny, budget);
  what.str("");
  if (self->Mode == Exact && Mul(Mul(nx, ny), 2) > UINT32_MAX)
  {
    std::ostringstream msg;
    msg << "the exact mode's 2 x " << nx << " x " << ny
        << " triangles are more than Embree's 4294967295";
    error = msg.str();
    return false;
  }
  if (self->Mode == Exact)
  {
    // Embree's vertices, triangles and hierarchy, about 200 bytes a node.
    what << "the exact mode's triangles of " << nx << " x " << ny << " nodes";
    budget.Add(Mul(Mul(nx + 1, ny + 1), 200), what.str());
  }
  else
  {
    // At least one visibility map, at most the 256 MB batch or one map.
    const bool explicitList = self->ViewDirections && self->LightDirections;
    const uint64_t lightCount = explicitList ? images : Mul(n[2], n[3]);
    const uint64_t map = Mul(Mul(nx, ny), sizeof(float));
    what << "the visibility maps of " << nx << " x " << ny << " nodes";
    budget.Add(std::min(Mul(map, lightCount), std::max(map, uint64_t(256) << 20)), what.str());
  }
  // The ray placements, and each thread's row of hits, their visibility
  // and, in the exact mode, their shadow rays.
  what.str("");
  what << "RaysPerTexel " << R << " over TextureSize " << X << " x " << Y;
  const uint64_t perRay = sizeof(Hit) + sizeof(double) +
    (self->Mode == Exact ? sizeof(RTCRay) + 5 * sizeof(double) + sizeof(size_t) : 0);
  budget.Add(Add(Mul(Mul(Mul(X, Y), R), 2 * sizeof(double)),
               Mul(Mul(Mul(X, R), perRay),
                 static_cast<uint64_t>(vtkSMPTools::GetEstimatedNumberOfThreads()))),
    what.str());
  return budget.Check(error);
}

//------------------------------------------------------------------------------
void vtkBTFHeightFieldSource::Internals::ListPairs(vtkBTFHeightFieldSource* self, PairList& pairs)
{
  if (self->ViewDirections && self->LightDirections)
  {
    vtkDataArray* views = self->ViewDirections;
    vtkDataArray* lights = self->LightDirections;
    pairs.Fill(views->GetNumberOfTuples(),
      [&](vtkIdType k, double* v, double* l)
      {
        views->GetTuple(k, v);
        lights->GetTuple(k, l);
      });
    return;
  }
  vtkNew<vtkBTFAngularGrid> grid;
  grid->SetResolution(self->AngularResolution);
  pairs.Fill(grid->GetNumberOfImages(),
    [&](vtkIdType k, double* v, double* l)
    {
      grid->GetViewDirection(k, v);
      grid->GetLightDirection(k, l);
    });
}

//------------------------------------------------------------------------------
bool vtkBTFHeightFieldSource::Internals::AllocateOutput(
  vtkBTFHeightFieldSource* self, vtkImageData* output, vtkIdType m, std::string& error)
{
  const int X = self->TextureSize[0], Y = self->TextureSize[1];
  if (!vtkBTFSample::Allocate(output, X, Y, static_cast<int>(m)))
  {
    std::ostringstream msg;
    msg << "cannot allocate a sample of " << X << " x " << Y << " x " << m << " texels";
    error = msg.str();
    return false;
  }
  output->GetPointData()->SetActiveScalars(vtkBTFSample::BTF_ARRAY());
  if (self->ViewDirections && self->LightDirections)
  {
    vtkNew<vtkDoubleArray> v, l;
    v->DeepCopy(self->ViewDirections);
    l->DeepCopy(self->LightDirections);
    v->SetName(vtkBTFSample::VIEW_DIRECTIONS());
    l->SetName(vtkBTFSample::LIGHT_DIRECTIONS());
    output->GetFieldData()->AddArray(v);
    output->GetFieldData()->AddArray(l);
  }
  else
  {
    vtkNew<vtkBTFAngularGrid> grid;
    grid->SetResolution(self->AngularResolution);
    grid->StoreIn(output);
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkBTFHeightFieldSource::Internals::Render(vtkBTFHeightFieldSource* self,
  const RowShader& shader, const PairList& pairs, vtkImageData* output)
{
  const HeightField& field = shader.Field;
  const bool exact = shader.Surface != nullptr;
  const int Y = self->TextureSize[1];
  const int R = shader.R;
  const std::vector<std::array<double, 3>>& lights = pairs.Lights;
  float* btf = vtkBTFSample::GetBTFArray(output)->GetPointer(0);
  const vtkIdType texels = static_cast<vtkIdType>(shader.X) * Y;
  const size_t nodes = static_cast<size_t>(field.Grid.NX) * field.Grid.NY;
  // Visibility maps are made for batches of lights that fit in 256 MB; the
  // exact mode has none.
  const size_t batch = exact
    ? lights.size()
    : std::max<size_t>(1, std::min(lights.size(), (size_t(256) << 20) / (nodes * sizeof(float))));
  const size_t maps = exact ? 0 : lights.size();

  // Progress in units of work: a node per light map, a texel-ray per pair.
  const double total =
    static_cast<double>(maps) * nodes + static_cast<double>(pairs.Images) * texels * R;
  double done = 0.0;
  auto aborted = [&](double work)
  {
    done += work;
    self->UpdateProgress(done / total);
    if (self->GetAbortExecute())
    {
      output->Initialize();
      return true;
    }
    return false;
  };
  self->UpdateProgress(0.0);

  std::vector<float> visibility;
  for (size_t l0 = 0; l0 < lights.size(); l0 += batch)
  {
    const size_t l1 = std::min(lights.size(), l0 + batch);
    visibility.resize(std::min(l1 - l0, maps) * nodes);
    for (size_t li = l0; li < std::min(l1, maps); ++li)
    {
      float* vis = visibility.data() + (li - l0) * nodes;
      const double* l = lights[li].data();
      vtkSMPTools::For(
        0, field.Grid.NY, [&](int j0, int j1) { ComputeVisibility(field, l, j0, j1, vis); });
      if (aborted(static_cast<double>(nodes)))
      {
        return true;
      }
    }

    for (size_t vi = 0; vi < pairs.Views.size(); ++vi)
    {
      const std::vector<std::pair<vtkIdType, int>> todo = pairs.InBatch(vi, l0, l1);
      if (todo.empty())
      {
        continue;
      }
      shader.View(Y, pairs.Views[vi].data(), todo, lights, l0, visibility.data(), nodes, btf);
      if (aborted(static_cast<double>(todo.size()) * texels * R))
      {
        return true;
      }
    }
  }
  self->NumberOfEvaluations = static_cast<double>(pairs.Images) * texels * R;
  self->UpdateProgress(1.0);
  return true;
}

//------------------------------------------------------------------------------
void vtkBTFHeightFieldSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Pattern: " << GetPatternName(this->Pattern) << "\n";
  os << indent << "TextureSize: " << this->TextureSize[0] << " x " << this->TextureSize[1] << "\n";
  os << indent << "AngularResolution: " << this->AngularResolution[0] << " x "
     << this->AngularResolution[1] << " x " << this->AngularResolution[2] << " x "
     << this->AngularResolution[3] << "\n";
  os << indent << "ViewDirections: " << this->ViewDirections.Get() << "\n";
  os << indent << "LightDirections: " << this->LightDirections.Get() << "\n";
  os << indent << "RaysPerTexel: " << this->RaysPerTexel << "\n";
  os << indent << "Seed: " << this->Seed << "\n";
  os << indent << "Jitter: " << (this->Jitter ? "On" : "Off") << "\n";
  os << indent << "HeightImage: " << this->HeightImage.Get() << "\n";
  os << indent << "AlbedoImage: " << this->AlbedoImage.Get() << "\n";
  os << indent << "SpecularAlbedo: " << this->SpecularAlbedo << "\n";
  os << indent << "SpecularExponent: " << this->SpecularExponent << "\n";
  os << indent << "HeightScale: " << this->HeightScale << "\n";
  os << indent << "Oversampling: " << this->Oversampling;
  if (this->Oversampling == 0)
  {
    os << " (the mode's: " << this->GetEffectiveOversampling() << ")";
  }
  os << "\n";
  os << indent << "Mode: " << (this->Mode == Exact ? "Exact" : "Fast") << "\n";
  os << indent << "ShadingNormals: " << (this->ShadingNormals == Facet ? "Facet" : "Interpolated")
     << "\n";
  static const char* const planes[] = { "Top", "Mean", "Base" };
  os << indent << "ReferencePlane: " << planes[this->ReferencePlane] << "\n";
}
