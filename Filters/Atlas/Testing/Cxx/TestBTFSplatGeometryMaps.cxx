// vtkBTFSplatGeometryMaps on atlases whose texture coordinates are known:
// the unit square cut at x = 1/2 into two charts (the right one turned by
// 180 degrees in the texture) and two disjoint squares. The retiled mesh is
// a jittered grid over the square with an analytic G' (a smooth function of
// position). Checked: the readback error, computed here from the known
// texture coordinates and against the filter's own figure, small for both
// kernels and falling with the texture size for the Gaussian; a constant G' exactly
// constant in every texel after normalization and pull-push; no texel of
// one chart taking values of another; the seam jump against the interior
// neighbours' jump, and both charts' values at the seam against G'; the
// model's PAFs, spectra and field data shared; a chart no splat reaches
// filled with its nearest vertex's G'; refusals (a retiled mesh off
// the atlas surface, with the distance named; missing or mismatched
// arrays).
#include "vtkBTFModel.h"
#include "vtkBTFSample.h"
#include "vtkBTFSplatGeometryMaps.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include "BTFAtlasTestUtilities.h"
#include "BTFSourcesTestUtilities.h"
#include "BTFSurfaceTestUtilities.h"

#include <cmath>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

namespace
{
constexpr int Channels = 3;
constexpr int SynthesizedTerms = 2;
constexpr int ModelTerms = 3;
constexpr int K = Channels * SynthesizedTerms;

using btftest::Check;

using Field = std::function<double(double, double, int)>;

double Smooth(double x, double y, int k)
{
  return 1.0 + 0.3 * k + 0.5 * std::sin(2.0 * vtkMath::Pi() * x + k) * std::cos(vtkMath::Pi() * y);
}

// Texture coordinates of a point (x, y) of the unit square in the two-chart
// atlas: the left half (chart 0) at 0.8 texture units per unit, the right
// half (chart 1) turned by 180 degrees.
void TwoChartUV(double x, double y, int chart, double uv[2])
{
  if (chart == 0)
  {
    uv[0] = 0.05 + 0.8 * x;
    uv[1] = 0.05 + 0.8 * y;
  }
  else
  {
    uv[0] = 0.95 - 0.8 * (x - 0.5);
    uv[1] = 0.85 - 0.8 * y;
  }
}

// The unit square cut at x = 1/2 into two charts, n x n cells per unit
// (n even), points along the cut duplicated, ChartId on the cells.
vtkSmartPointer<vtkPolyData> TwoChartAtlas(int n, bool chartIds = true)
{
  return btfatlastest::TwoChartGrid(
    n, n,
    [](double s, double t, double p[3])
    {
      p[0] = s;
      p[1] = t;
      p[2] = 0.0;
    },
    TwoChartUV, chartIds);
}

// An m x m grid over [x0, x0 + 1] x [0, 1] at height z, interior points
// jittered by up to a fifth of the spacing, with G' = f at its points.
vtkSmartPointer<vtkPolyData> Retiled(int m, const Field& f, double x0 = 0.0, double z = 0.0)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkFloatArray> g;
  g->SetName("GeometryMaps");
  g->SetNumberOfComponents(K);
  for (int j = 0; j <= m; ++j)
  {
    for (int i = 0; i <= m; ++i)
    {
      double x = i / static_cast<double>(m), y = j / static_cast<double>(m);
      if (i > 0 && i < m && j > 0 && j < m)
      {
        x += 0.2 / m * std::sin(12.9898 * i + 78.233 * j);
        y += 0.2 / m * std::cos(39.3468 * i + 11.135 * j);
      }
      points->InsertNextPoint(x0 + x, y, z);
      for (int k = 0; k < K; ++k)
      {
        g->InsertNextValue(static_cast<float>(f(x, y, k)));
      }
    }
  }
  vtkNew<vtkCellArray> polys;
  btfatlastest::AddGridTriangles(polys, 0, m, m);
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->SetPoints(points);
  mesh->SetPolys(polys);
  mesh->GetPointData()->AddArray(g);
  return mesh;
}

vtkSmartPointer<vtkBTFModel> Model()
{
  auto model = vtkSmartPointer<vtkBTFModel>::New();
  model->Allocate(8, 8, 16, ModelTerms, Channels);
  for (int c = 0; c < Channels; ++c)
  {
    vtkFloatArray* pafs = model->GetPAFs(c);
    for (vtkIdType i = 0; i < pafs->GetNumberOfValues(); ++i)
    {
      pafs->SetValue(i, static_cast<float>(std::sin(0.37 * i + c)));
    }
    model->GetSpectrum(c)->InsertNextValue(3.0);
  }
  vtkNew<vtkDoubleArray> views;
  views->SetName(vtkBTFSample::VIEW_DIRECTIONS());
  views->SetNumberOfComponents(3);
  views->SetNumberOfTuples(16);
  views->Fill(0.0);
  model->GetFieldData()->AddArray(views);
  return model;
}

// The output's value of component k (channel k / N_g, term k % N_g) read
// bilinearly, repeated, at (u, v).
double Read(vtkBTFModel* model, double u, double v, int k)
{
  const int w = model->GetWidth(), h = model->GetHeight(), n = model->GetNumberOfTerms();
  const float* maps = model->GetGeometryMaps(k / SynthesizedTerms)->GetPointer(0);
  const double x = u * w - 0.5, y = v * h - 0.5;
  const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
  double sum = 0.0;
  for (int j = 0; j < 2; ++j)
  {
    for (int i = 0; i < 2; ++i)
    {
      const int xi = ((x0 + i) % w + w) % w, yj = ((y0 + j) % h + h) % h;
      const double weight = (i ? x - x0 : 1 - (x - x0)) * (j ? y - y0 : 1 - (y - y0));
      sum += weight * maps[(xi + w * yj) * n + k % SynthesizedTerms];
    }
  }
  return sum;
}

double FieldValue(vtkBTFModel* model, const char* name)
{
  vtkDataArray* a = model->GetFieldData()->GetArray(name);
  return a ? a->GetComponent(0, 0) : -1.0;
}

vtkSmartPointer<vtkBTFModel> Splat(vtkPolyData* retiled, vtkPolyData* atlas, vtkBTFModel* model,
  int size, int kernel = vtkBTFSplatGeometryMaps::Gaussian, int refinements = 4)
{
  vtkNew<vtkBTFSplatGeometryMaps> splat;
  splat->SetRefinements(refinements);
  splat->SetInputData(retiled);
  splat->SetAtlasData(atlas);
  splat->SetModelData(model);
  splat->SetTextureSize(size, size);
  splat->SetKernel(kernel);
  if (!btftest::Run(splat))
  {
    return nullptr;
  }
  auto out = vtkSmartPointer<vtkBTFModel>::New();
  out->ShallowCopy(splat->GetOutput());
  return out;
}

// The relative RMSE of the maps read back at the retiled vertices (through
// the known texture coordinates) against G'.
double ReadbackError(vtkBTFModel* out, vtkPolyData* retiled)
{
  vtkDataArray* g = retiled->GetPointData()->GetArray("GeometryMaps");
  double error = 0.0, norm = 0.0;
  for (vtkIdType v = 0; v < retiled->GetNumberOfPoints(); ++v)
  {
    double p[3], uv[2];
    retiled->GetPoint(v, p);
    TwoChartUV(p[0], p[1], p[0] <= 0.5 ? 0 : 1, uv);
    for (int k = 0; k < K; ++k)
    {
      const double d = Read(out, uv[0], uv[1], k) - g->GetComponent(v, k);
      error += d * d;
      norm += g->GetComponent(v, k) * g->GetComponent(v, k);
    }
  }
  return std::sqrt(error / norm);
}

void TestAccuracy()
{
  auto model = Model();
  auto atlas = TwoChartAtlas(16);
  auto retiled = Retiled(60, Smooth);
  for (int kernel : { vtkBTFSplatGeometryMaps::Gaussian, vtkBTFSplatGeometryMaps::WindowedSinc })
  {
    double previous = 1.0;
    for (int size : { 32, 64, 128, 256 })
    {
      auto out = Splat(retiled, atlas, model, size, kernel);
      Check(out != nullptr, "splatting failed");
      if (!out)
      {
        return;
      }
      const double mine = ReadbackError(out, retiled);
      const double theirs = FieldValue(out, vtkBTFSplatGeometryMaps::READBACK_ERROR());
      std::cout << "kernel " << kernel << " size " << size << ": readback error " << mine
                << " (filter " << theirs << "), seam jump "
                << FieldValue(out, vtkBTFSplatGeometryMaps::SEAM_JUMP()) << ", interior jump "
                << FieldValue(out, vtkBTFSplatGeometryMaps::INTERIOR_JUMP()) << ", coverage "
                << FieldValue(out, vtkBTFSplatGeometryMaps::COVERAGE()) << "\n";
      // The retiled vertices on the cut (y = 0 and 1) may be read in either
      // chart, here and by the filter: within 0.2 % of each other with the
      // Gaussian, 14 % with the windowed sinc (larger jumps at the cut).
      Check(std::abs(mine - theirs) <= 0.15 * mine,
        "readback error " + std::to_string(mine) + " here, " + std::to_string(theirs) +
          " by the filter");
      // Every refinement pass kept with the Gaussian; the windowed sinc's
      // may stop early, never go beyond.
      const double passes = FieldValue(out, vtkBTFSplatGeometryMaps::REFINEMENTS());
      Check(kernel == vtkBTFSplatGeometryMaps::Gaussian ? passes == 4 : passes >= 0 && passes <= 4,
        "SplatRefinements is " + std::to_string(passes));
      // The Gaussian's error falls with the texture size; the windowed
      // sinc's rises again at 256 texels (its lobes on the jittered vertices
      // stop the refinements early).
      if (kernel == vtkBTFSplatGeometryMaps::Gaussian)
      {
        Check(mine < previous, "the readback error did not fall at " + std::to_string(size));
        // Without refinements the normalized Gaussian is a local mean of the
        // vertices, which blurs G' at their spacing: the error levels off
        // near 0.3 % instead of falling with the texture size.
        auto plain = Splat(retiled, atlas, model, size, kernel, 0);
        const double unrefined = plain ? ReadbackError(plain, retiled) : 0.0;
        Check(plain && FieldValue(plain, vtkBTFSplatGeometryMaps::REFINEMENTS()) == 0,
          "SplatRefinements is not 0 with Refinements 0");
        std::cout << "  without refinements: " << unrefined << "\n";
        Check(size < 128 || mine <= 0.1 * unrefined,
          "the refinements took the readback error only from " + std::to_string(unrefined) +
            " to " + std::to_string(mine) + " at " + std::to_string(size));
      }
      previous = mine;
      Check(mine <= (size >= 128 ? 0.0005 : 0.002),
        "readback error " + std::to_string(mine) + " at " + std::to_string(size));
      if (size == 128 && kernel == vtkBTFSplatGeometryMaps::Gaussian)
      {
        // Seams: both charts' values at points of the cut, against G' there
        // and against each other, and the filter's seam figure against the
        // interior one.
        double worst = 0.0;
        for (int j = 0; j <= 20; ++j)
        {
          const double y = 0.05 + 0.9 * j / 20.0;
          double a[2], b[2];
          TwoChartUV(0.5, y, 0, a);
          TwoChartUV(0.5, y, 1, b);
          for (int k = 0; k < K; ++k)
          {
            const double ra = Read(out, a[0], a[1], k), rb = Read(out, b[0], b[1], k);
            worst = std::max(
              { worst, std::abs(ra - Smooth(0.5, y, k)), std::abs(rb - Smooth(0.5, y, k)) });
          }
        }
        Check(worst <= 0.02,
          "a chart's value at the seam is " + std::to_string(worst) + " from G' there");
        const double seam = FieldValue(out, vtkBTFSplatGeometryMaps::SEAM_JUMP());
        const double interior = FieldValue(out, vtkBTFSplatGeometryMaps::INTERIOR_JUMP());
        Check(seam > 0.0 && interior > 0.0 && seam <= 0.5 * interior,
          "seam jump " + std::to_string(seam) + " against interior jump " +
            std::to_string(interior));
      }
    }
  }
}

void TestConstantAndSharing()
{
  auto model = Model();
  auto atlas = TwoChartAtlas(16);
  const double constants[K] = { 0.7, -1.25, 3.0, 1e-3, 12.5, -0.1 };
  auto retiled = Retiled(30, [&](double, double, int k) { return constants[k]; });
  for (int kernel : { vtkBTFSplatGeometryMaps::Gaussian, vtkBTFSplatGeometryMaps::WindowedSinc })
  {
    auto out = Splat(retiled, atlas, model, 96, kernel);
    Check(out != nullptr, "splatting a constant failed");
    if (!out)
    {
      return;
    }
    vtkIdType wrong = 0;
    for (int c = 0; c < Channels; ++c)
    {
      const float* maps = out->GetGeometryMaps(c)->GetPointer(0);
      for (vtkIdType t = 0; t < 96 * 96; ++t)
      {
        for (int i = 0; i < ModelTerms; ++i)
        {
          const float expected =
            i < SynthesizedTerms ? static_cast<float>(constants[c * SynthesizedTerms + i]) : 0.0f;
          wrong += maps[t * ModelTerms + i] != expected;
        }
      }
    }
    Check(wrong == 0, std::to_string(wrong) + " texel values differ from the constant G'");
    Check(out->GetWidth() == 96 && out->GetHeight() == 96, "output size");
    Check(out->GetNumberOfTerms() == ModelTerms && out->GetNumberOfChannels() == Channels,
      "output terms and channels");
    for (int c = 0; c < Channels; ++c)
    {
      Check(out->GetPAFs(c) == model->GetPAFs(c),
        "the PAFs of channel " + std::to_string(c) + " are not the model's array");
      Check(out->GetSpectrum(c) == model->GetSpectrum(c), "the spectrum is not shared");
      Check(out->GetGeometryMaps(c) != model->GetGeometryMaps(c), "the geometry maps are shared");
    }
    Check(out->GetFieldData()->GetArray(vtkBTFSample::VIEW_DIRECTIONS()) ==
        model->GetFieldData()->GetArray(vtkBTFSample::VIEW_DIRECTIONS()),
      "the view directions are not the model's array");
    Check(!model->GetFieldData()->GetArray(vtkBTFSplatGeometryMaps::SECONDS()),
      "the measurements went into the input model's field data");
  }
}

// Two unit squares far apart, [0, 1]^2 and [2, 3] x [0, 1] at z = 0, n x n
// cells each, as one atlas without ChartId (the charts are its connected
// components), square k's texture coordinates at (s, t) in [0, 1]^2 by uv.
using SquareMapping = std::function<void(int square, double s, double t, double uv[2])>;

vtkSmartPointer<vtkPolyData> TwoSquaresAtlas(int n, const SquareMapping& uv)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkFloatArray> tcoords;
  tcoords->SetNumberOfComponents(2);
  vtkNew<vtkCellArray> polys;
  for (int square = 0; square < 2; ++square)
  {
    const vtkIdType first = points->GetNumberOfPoints();
    for (int j = 0; j <= n; ++j)
    {
      for (int i = 0; i <= n; ++i)
      {
        points->InsertNextPoint(2.0 * square + i / double(n), j / double(n), 0.0);
        double texture[2];
        uv(square, i / double(n), j / double(n), texture);
        tcoords->InsertNextTuple(texture);
      }
    }
    btfatlastest::AddGridTriangles(polys, first, n, n);
  }
  auto atlas = vtkSmartPointer<vtkPolyData>::New();
  atlas->SetPoints(points);
  atlas->SetPolys(polys);
  atlas->GetPointData()->SetTCoords(tcoords);
  return atlas;
}

// The squares' charts side by side, 0.3 texture units a side, in
// [0.1, 0.4] x [0.1, 0.4] and [0.6, 0.9] x [0.1, 0.4].
void SideBySide(int square, double s, double t, double uv[2])
{
  uv[0] = 0.1 + 0.5 * square + 0.3 * s;
  uv[1] = 0.1 + 0.3 * t;
}

// Retiled grids over both squares, G' = a on the first and b on the second.
vtkSmartPointer<vtkPolyData> TwoSquaresRetiled(double a, double b)
{
  auto left = Retiled(24, [a](double, double, int) { return a; });
  auto right = Retiled(
    24, [b](double, double, int) { return b; }, 2.0);
  auto both = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> p;
  p->SetDataTypeToDouble();
  vtkNew<vtkFloatArray> g;
  g->SetName("GeometryMaps");
  g->SetNumberOfComponents(K);
  vtkNew<vtkCellArray> cells;
  for (vtkPolyData* part : { left.Get(), right.Get() })
  {
    const vtkIdType offset = p->GetNumberOfPoints();
    for (vtkIdType i = 0; i < part->GetNumberOfPoints(); ++i)
    {
      p->InsertNextPoint(part->GetPoint(i));
      g->InsertNextTuple(part->GetPointData()->GetArray("GeometryMaps")->GetTuple(i));
    }
    const vtkIdType* ids;
    vtkIdType count;
    for (part->GetPolys()->InitTraversal(); part->GetPolys()->GetNextCell(count, ids);)
    {
      const vtkIdType shifted[3] = { ids[0] + offset, ids[1] + offset, ids[2] + offset };
      cells->InsertNextCell(3, shifted);
    }
  }
  both->SetPoints(p);
  both->SetPolys(cells);
  both->GetPointData()->AddArray(g);
  return both;
}

// Two squares far apart, one chart each, with constant G' a and b: every
// texel is a or b, and a chart's texels and a gutter's half next to it hold
// its own constant.
void TestChartsDoNotMix()
{
  auto model = Model();
  auto atlas = TwoSquaresAtlas(8, SideBySide);
  auto both = TwoSquaresRetiled(1.5, -4.0);
  const int size = 64;
  auto out = Splat(both, atlas, model, size);
  Check(out != nullptr, "splatting two squares failed");
  if (!out)
  {
    return;
  }
  vtkIdType mixed = 0, wrongSide = 0;
  const float* maps = out->GetGeometryMaps(0)->GetPointer(0);
  for (int y = 0; y < size; ++y)
  {
    for (int x = 0; x < size; ++x)
    {
      const float value = maps[(x + size * y) * ModelTerms];
      mixed += value != 1.5f && value != -4.0f;
      const double u = (x + 0.5) / size, v = (y + 0.5) / size;
      const double gap = 2.0 / size; // two texels around each chart
      const bool nearLeft = u > 0.1 - gap && u < 0.4 + gap && v > 0.1 - gap && v < 0.4 + gap;
      const bool nearRight = u > 0.6 - gap && u < 0.9 + gap && v > 0.1 - gap && v < 0.4 + gap;
      wrongSide += (nearLeft && value != 1.5f) || (nearRight && value != -4.0f);
    }
  }
  Check(mixed == 0, std::to_string(mixed) + " texels mix the two charts' values");
  Check(wrongSide == 0, std::to_string(wrongSide) + " texels near a chart hold the other's value");
}

// Two squares, the retiled mesh over the first only: no splat reaches the
// second chart, which takes the G' (not a refined coefficient) of the
// vertex nearest its first triangle's centroid, (2 + 1/12, 1/24): the
// first square's unjittered edge vertex (1, 1/24).
void TestEmptyChart()
{
  auto atlas = TwoSquaresAtlas(8, SideBySide);
  auto out = Splat(Retiled(24, Smooth), atlas, Model(), 64);
  Check(out != nullptr, "splatting with an empty chart failed");
  if (!out)
  {
    return;
  }
  Check(
    FieldValue(out, vtkBTFSplatGeometryMaps::EMPTY_CHARTS()) == 1.0, "SplatEmptyCharts is not 1");
  Check(FieldValue(out, vtkBTFSplatGeometryMaps::REFINEMENTS()) > 0.0,
    "no refinement pass was kept, so the check below cannot tell G' from a refined coefficient");
  double worst = 0.0;
  for (int k = 0; k < K; ++k)
  {
    const double expected = static_cast<float>(Smooth(1.0, 1.0 / 24.0, k));
    for (double s : { 0.1, 0.5, 0.9 })
    {
      worst = std::max(worst, std::abs(Read(out, 0.6 + 0.3 * s, 0.1 + 0.3 * s, k) - expected));
    }
  }
  Check(worst < 1e-6,
    "the empty chart differs from G' of its nearest vertex by " + std::to_string(worst));
}

// A chart's corner on a texel boundary (as vtkBTFAtlas packs them: 0.01
// texel inside) with another chart across a gutter of 2 texels to its left,
// reaching below the corner: a bilinear read at the corner reaches the
// texel diagonally outside it, which breadth-first labelling over 4
// neighbours gave to the other chart (equidistant, earlier in texel order):
// the corner read 0.49^2 of the other chart's value. Every read of the
// chart's own texture coordinates must give its own constant.
void TestCornerTexels()
{
  auto model = Model();
  const int size = 64;
  auto atlas = TwoSquaresAtlas(8,
    [](int square, double s, double t, double uv[2])
    {
      if (square == 0) // texels 20 to 39 in x and y, its corner at 20.01
      {
        uv[0] = (20.01 + 19.98 * s) / size;
        uv[1] = (20.01 + 19.98 * t) / size;
      }
      else // texels 2 to 17 in x, 10 to 49 in y
      {
        uv[0] = (2.01 + 15.98 * s) / size;
        uv[1] = (10.01 + 39.98 * t) / size;
      }
    });
  auto both = TwoSquaresRetiled(1.5, -4.0);
  auto out = Splat(both, atlas, model, size);
  Check(out != nullptr, "splatting two squares failed");
  if (!out)
  {
    return;
  }
  vtkDataArray* tcoords = atlas->GetPointData()->GetTCoords();
  double worst = 0.0;
  for (vtkIdType i = 0; i < atlas->GetNumberOfPoints(); ++i)
  {
    const double expected = atlas->GetPoint(i)[0] < 1.5 ? 1.5 : -4.0;
    worst = std::max(worst,
      std::abs(Read(out, tcoords->GetComponent(i, 0), tcoords->GetComponent(i, 1), 0) - expected));
  }
  std::cout << "corner texels: worst read at the atlas points " << worst
            << " from their chart's G'\n";
  Check(worst <= 1e-6,
    "a read at an atlas point is " + std::to_string(worst) + " from its chart's constant G'");
}

void TestRefusals()
{
  auto model = Model();
  auto atlas = TwoChartAtlas(8);
  vtkNew<vtkBTFSplatGeometryMaps> splat;
  splat->SetAtlasData(atlas);
  splat->SetModelData(model);
  splat->SetTextureSize(32, 32);

  auto lifted = Retiled(10, Smooth, 0.0, 0.05);
  splat->SetInputData(lifted);
  Check(btftest::FailsWith(splat, "does not lie on the atlas surface"), "off-surface mesh");
  Check(btftest::FailsWith(splat, " is 0.05 from it"), "the distance is not named");
  Check(splat->GetOutput()->GetNumberOfChannels() == 0, "a refusal left an output");
  splat->SetMaximumDistance(0.1);
  Check(btftest::Run(splat), "a mesh within a looser MaximumDistance was refused");
  splat->SetMaximumDistance(0.001);

  auto retiled = Retiled(10, Smooth);
  splat->SetInputData(retiled);
  splat->SetGeometryMapsArrayName("Nothing");
  Check(btftest::FailsWith(splat, "has no point array Nothing"), "missing geometry maps");
  splat->SetGeometryMapsArrayName("GeometryMaps");

  vtkNew<vtkPolyData> five;
  five->ShallowCopy(retiled);
  vtkNew<vtkFloatArray> g;
  g->SetName("GeometryMaps");
  g->SetNumberOfComponents(5);
  g->SetNumberOfTuples(retiled->GetNumberOfPoints());
  g->Fill(1.0);
  five->GetPointData()->AddArray(g);
  splat->SetInputData(five);
  Check(btftest::FailsWith(splat, "components, not C N_g"), "mismatched components");

  splat->SetInputData(retiled);
  vtkNew<vtkPolyData> bare;
  bare->SetPoints(atlas->GetPoints());
  bare->SetPolys(atlas->GetPolys());
  splat->SetAtlasData(bare);
  Check(btftest::FailsWith(splat, "no point texture coordinates"), "missing TCoords");

  // A chart number the triangles cannot reach (it would size the per-chart
  // arrays).
  vtkNew<vtkPolyData> renumbered;
  renumbered->DeepCopy(atlas);
  renumbered->GetCellData()->GetArray("ChartId")->SetComponent(0, 0, 2.0e9);
  splat->SetAtlasData(renumbered);
  Check(btftest::FailsWith(splat, "is 2e+09, not a chart number from 0 to"), "a huge ChartId");

  splat->SetAtlasData(atlas);
  Check(btftest::Run(splat), "valid inputs after refusals");
}
}

int TestBTFSplatGeometryMaps(int, char*[])
{
  TestAccuracy();
  TestConstantAndSharing();
  TestChartsDoNotMix();
  TestEmptyChart();
  TestCornerTexels();
  TestRefusals();
  return btftest::Failures() == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
