#include "vtkBTFReparameterize.h"

#include "vtkBTFAngularGrid.h"
#include "vtkBTFConcentricMap.h"
#include "vtkBTFSample.h"
#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkDelaunay2D.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <vector>

vtkStandardNewMacro(vtkBTFReparameterize);

namespace
{
struct Weight
{
  int Index;
  double Value;
};

// Barycentric interpolation over a Delaunay triangulation of points in the
// Omega square, with nearest-point-of-hull extrapolation.
class SquareInterpolator
{
public:
  explicit SquareInterpolator(const std::vector<std::array<double, 2>>& points)
    : Points(points)
  {
    if (points.size() >= 3)
    {
      vtkNew<vtkPoints> pts;
      for (const auto& p : points)
      {
        pts->InsertNextPoint(p[0], p[1], 0.0);
      }
      vtkNew<vtkPolyData> input;
      input->SetPoints(pts);
      vtkNew<vtkDelaunay2D> delaunay;
      delaunay->SetInputData(input);
      delaunay->SetTolerance(1e-9);
      delaunay->Update();
      vtkCellArray* polys = delaunay->GetOutput()->GetPolys();
      vtkIdType n;
      const vtkIdType* ids;
      for (polys->InitTraversal(); polys->GetNextCell(n, ids);)
      {
        if (n == 3 && std::abs(this->Area(ids[0], ids[1], ids[2])) > 1e-14)
        {
          this->Triangles.push_back(
            { static_cast<int>(ids[0]), static_cast<int>(ids[1]), static_cast<int>(ids[2]) });
        }
      }
    }
  }

  // Up to three (index, weight) pairs summing to one.
  std::vector<Weight> Weights(const double p[2]) const
  {
    if (this->Triangles.empty())
    {
      return { { this->Nearest(p), 1.0 } };
    }
    double best = std::numeric_limits<double>::max();
    std::vector<Weight> result;
    for (const auto& t : this->Triangles)
    {
      double b[3];
      const double distance = this->Closest(t, p, b);
      if (distance < best)
      {
        best = distance;
        result = { { t[0], b[0] }, { t[1], b[1] }, { t[2], b[2] } };
        if (distance == 0.0)
        {
          break;
        }
      }
    }
    return result;
  }

private:
  double Area(vtkIdType a, vtkIdType b, vtkIdType c) const
  {
    const auto &pa = this->Points[a], &pb = this->Points[b], &pc = this->Points[c];
    return 0.5 * ((pb[0] - pa[0]) * (pc[1] - pa[1]) - (pc[0] - pa[0]) * (pb[1] - pa[1]));
  }

  int Nearest(const double p[2]) const
  {
    int best = 0;
    double bestDistance = std::numeric_limits<double>::max();
    for (size_t i = 0; i < this->Points.size(); ++i)
    {
      const double dx = this->Points[i][0] - p[0], dy = this->Points[i][1] - p[1];
      if (dx * dx + dy * dy < bestDistance)
      {
        bestDistance = dx * dx + dy * dy;
        best = static_cast<int>(i);
      }
    }
    return best;
  }

  // Squared distance from p to triangle t, and the barycentric coordinates
  // of the closest point (p itself when inside).
  double Closest(const std::array<int, 3>& t, const double p[2], double b[3]) const
  {
    const auto &a = this->Points[t[0]], &bb = this->Points[t[1]], &c = this->Points[t[2]];
    const double det = (bb[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (bb[1] - a[1]);
    const double l1 = ((p[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (p[1] - a[1])) / det;
    const double l2 = ((bb[0] - a[0]) * (p[1] - a[1]) - (p[0] - a[0]) * (bb[1] - a[1])) / det;
    const double l0 = 1.0 - l1 - l2;
    const double tolerance = -1e-12;
    if (l0 >= tolerance && l1 >= tolerance && l2 >= tolerance)
    {
      b[0] = std::max(l0, 0.0);
      b[1] = std::max(l1, 0.0);
      b[2] = std::max(l2, 0.0);
      const double sum = b[0] + b[1] + b[2];
      b[0] /= sum;
      b[1] /= sum;
      b[2] /= sum;
      return 0.0;
    }
    // Outside: the closest point lies on one of the edges.
    const std::array<std::array<double, 2>, 3> corners = { a, bb, c };
    double best = std::numeric_limits<double>::max();
    for (int e = 0; e < 3; ++e)
    {
      const auto& u = corners[e];
      const auto& v = corners[(e + 1) % 3];
      const double dx = v[0] - u[0], dy = v[1] - u[1];
      const double length2 = dx * dx + dy * dy;
      double s = length2 > 0.0 ? ((p[0] - u[0]) * dx + (p[1] - u[1]) * dy) / length2 : 0.0;
      s = std::min(1.0, std::max(0.0, s));
      const double qx = u[0] + s * dx - p[0], qy = u[1] + s * dy - p[1];
      const double distance = qx * qx + qy * qy;
      if (distance < best)
      {
        best = distance;
        b[e] = 1.0 - s;
        b[(e + 1) % 3] = s;
        b[(e + 2) % 3] = 0.0;
      }
    }
    return best;
  }

  std::vector<std::array<double, 2>> Points;
  std::vector<std::array<int, 3>> Triangles;
};

// Directions are the same when they agree to 1e-9 (a text file or float
// storage may round them); the key quantizes them.
std::array<long long, 3> DirectionKey(const double d[3])
{
  return { std::llround(d[0] * 1e9), std::llround(d[1] * 1e9), std::llround(d[2] * 1e9) };
}

std::array<double, 2> SquareOf(const double d[3])
{
  double st[2];
  vtkBTFConcentricMap::DirectionToSquare(d, st);
  return { st[0], st[1] };
}
}

//------------------------------------------------------------------------------
vtkBTFReparameterize::vtkBTFReparameterize() = default;

//------------------------------------------------------------------------------
int vtkBTFReparameterize::RequestInformation(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  int extent[6];
  inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent);
  const int n = this->Resolution;
  extent[4] = 0;
  extent[5] = n * n * n * n - 1;
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  return 1;
}

//------------------------------------------------------------------------------
int vtkBTFReparameterize::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  // Every input image may contribute: ask for the whole input.
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(),
    inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()), 6);
  return 1;
}

//------------------------------------------------------------------------------
int vtkBTFReparameterize::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* input = vtkImageData::GetData(inputVector[0]);
  vtkImageData* output = vtkImageData::GetData(outputVector);
  const std::string problem = vtkBTFSample::Validate(input);
  if (!problem.empty())
  {
    vtkErrorMacro(<< "invalid BTF sample: " << problem);
    return 0;
  }
  const int n = this->Resolution;
  vtkNew<vtkBTFAngularGrid> grid;
  grid->SetUniformResolution(n);

  vtkNew<vtkBTFAngularGrid> inputGrid;
  if (inputGrid->ReadFrom(input))
  {
    const int* r = inputGrid->GetResolution();
    if (r[0] == n && r[1] == n && r[2] == n && r[3] == n)
    {
      output->ShallowCopy(input);
      return 1;
    }
  }

  int dims[3];
  input->GetDimensions(dims);
  const vtkIdType m = dims[2];
  vtkDataArray* views = input->GetFieldData()->GetArray(vtkBTFSample::VIEW_DIRECTIONS());
  vtkDataArray* lights = input->GetFieldData()->GetArray(vtkBTFSample::LIGHT_DIRECTIONS());

  // Distinct views, and for each the distinct lights measured with it.
  struct ViewSamples
  {
    std::vector<std::array<double, 2>> LightSquares;
    std::vector<vtkIdType> Images;
    std::map<std::array<long long, 3>, int> LightIndex;
  };
  std::map<std::array<long long, 3>, int> viewIndex;
  std::vector<std::array<double, 2>> viewSquares;
  std::vector<ViewSamples> perView;
  for (vtkIdType k = 0; k < m; ++k)
  {
    double v[3], l[3];
    views->GetTuple(k, v);
    lights->GetTuple(k, l);
    auto inserted = viewIndex.emplace(DirectionKey(v), static_cast<int>(viewSquares.size()));
    if (inserted.second)
    {
      viewSquares.push_back(SquareOf(v));
      perView.emplace_back();
    }
    ViewSamples& samples = perView[inserted.first->second];
    if (samples.LightIndex.emplace(DirectionKey(l), static_cast<int>(samples.Images.size())).second)
    {
      samples.LightSquares.push_back(SquareOf(l));
      samples.Images.push_back(k);
    }
  }

  // Weights of input images for every output image: views, then lights.
  const SquareInterpolator viewInterpolator(viewSquares);
  std::vector<SquareInterpolator> lightInterpolators;
  lightInterpolators.reserve(perView.size());
  for (const auto& samples : perView)
  {
    lightInterpolators.emplace_back(samples.LightSquares);
  }
  const vtkIdType outImages = grid->GetNumberOfImages();
  std::vector<std::vector<Weight>> weights(static_cast<size_t>(outImages));
  for (vtkIdType k = 0; k < outImages; ++k)
  {
    int cell[4];
    grid->GetImageCell(k, cell);
    const double vst[2] = { (cell[0] + 0.5) / n, (cell[1] + 0.5) / n };
    const double lst[2] = { (cell[2] + 0.5) / n, (cell[3] + 0.5) / n };
    for (const Weight& wv : viewInterpolator.Weights(vst))
    {
      if (wv.Value == 0.0)
      {
        continue;
      }
      for (const Weight& wl : lightInterpolators[wv.Index].Weights(lst))
      {
        if (wl.Value != 0.0)
        {
          weights[k].push_back(
            { static_cast<int>(perView[wv.Index].Images[wl.Index]), wv.Value * wl.Value });
        }
      }
    }
  }

  if (!vtkBTFSample::Allocate(output, dims[0], dims[1], static_cast<int>(outImages)))
  {
    vtkErrorMacro(<< "cannot allocate the reparameterized sample of " << outImages << " images");
    return 0;
  }
  grid->StoreIn(output);
  const float* in = vtkBTFSample::GetBTFArray(input)->GetPointer(0);
  float* out = vtkBTFSample::GetBTFArray(output)->GetPointer(0);
  const vtkIdType values = 3 * static_cast<vtkIdType>(dims[0]) * dims[1];
  vtkSMPTools::For(0, outImages,
    [&](vtkIdType begin, vtkIdType end)
    {
      std::vector<double> sum(static_cast<size_t>(values));
      for (vtkIdType k = begin; k < end; ++k)
      {
        std::fill(sum.begin(), sum.end(), 0.0);
        for (const Weight& w : weights[k])
        {
          const float* image = in + w.Index * values;
          for (vtkIdType i = 0; i < values; ++i)
          {
            sum[i] += w.Value * image[i];
          }
        }
        std::copy(sum.begin(), sum.end(), out + k * values);
      }
    });
  return 1;
}

//------------------------------------------------------------------------------
void vtkBTFReparameterize::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Resolution: " << this->Resolution << "\n";
}
