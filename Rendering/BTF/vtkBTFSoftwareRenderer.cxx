#include "vtkBTFSoftwareRenderer.h"

#include "vtkBTFAngularGrid.h"
#include "vtkBTFConcentricMap.h"
#include "vtkBTFModel.h"
#include "vtkBTFModelAlgorithm.h"
#include "vtkBTFSample.h"
#include "vtkBTFSceneLights.h"
#include "vtkBTFShadingKernel.h"
#include "vtkBTFVocabulary.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationIntegerRequestKey.h"
#include "vtkInformationVector.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMath.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <atomic>
#include <cfloat>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <thread>
#include <vector>

vtkStandardNewMacro(vtkBTFSoftwareRenderer);

// The surface point and frame under every texel of the intermediate texture.
struct vtkBTFSoftwareRenderer::SurfaceSamples
{
  vtkMTimeType SurfaceTime = 0;
  int Texels[2] = { 0, 0 }; // BTF texels per tile
  int Size[2] = { 0, 0 };   // texture size
  std::vector<char> Covered;
  std::vector<double> Frames; // per texel: position, T, B, N (12 doubles)
};

namespace
{

double Interpolate3(const double* a, const double* b, const double* c, const double w[3], int i)
{
  return w[0] * a[i] + w[1] * b[i] + w[2] * c[i];
}

// Whether the triangle has no area in space: twice its area is below 1e-12
// of its squared edges, or below `floor` (for three points that are one up
// to rounding, whose edges are only rounding noise).
bool ZeroArea(vtkPolyData* surface, const vtkIdType ids[3], double floor)
{
  double p[3][3], a[3], b[3], c[3];
  for (int v = 0; v < 3; ++v)
  {
    surface->GetPoint(ids[v], p[v]);
  }
  for (int k = 0; k < 3; ++k)
  {
    a[k] = p[1][k] - p[0][k];
    b[k] = p[2][k] - p[0][k];
  }
  vtkMath::Cross(a, b, c);
  return !(vtkMath::Norm(c) > 1e-12 * (vtkMath::Dot(a, a) + vtkMath::Dot(b, b)) + floor);
}

// The most texels of the texture (its surface samples take 100 bytes each).
constexpr vtkTypeInt64 MaximumTexels = vtkTypeInt64(1) << 26;

// The index of the first value of array that is not finite, or -1.
vtkIdType FirstNonFinite(vtkDataArray* array)
{
  const vtkIdType count = array->GetNumberOfValues();
  if (auto* floats = vtkFloatArray::SafeDownCast(array))
  {
    const float* values = floats->GetPointer(0);
    const float* bad =
      std::find_if(values, values + count, [](float v) { return !std::isfinite(v); });
    return bad == values + count ? -1 : bad - values;
  }
  const int components = array->GetNumberOfComponents();
  for (vtkIdType i = 0; i < count; ++i)
  {
    if (!std::isfinite(array->GetComponent(i / components, i % components)))
    {
      return i;
    }
  }
  return -1;
}

// Whether the three values are finite.
bool Finite3(const double v[3])
{
  return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

// An empty string when every value of the model's geometry maps and PAFs is
// finite, otherwise a message naming the first that is not.
std::string CheckModelFinite(vtkBTFModel* model)
{
  const int terms = model->GetNumberOfTerms();
  for (int c = 0; c < model->GetNumberOfChannels(); ++c)
  {
    for (const bool maps : { true, false })
    {
      vtkFloatArray* array = maps ? model->GetGeometryMaps(c) : model->GetPAFs(c);
      const vtkIdType bad = FirstNonFinite(array);
      if (bad < 0)
      {
        continue;
      }
      const vtkIdType tuple = bad / terms;
      std::ostringstream msg;
      msg << "the model's " << (maps ? "geometry maps" : "PAFs") << " of channel " << c
          << " have a non-finite value (" << array->GetValue(bad) << ") at ";
      if (maps)
      {
        msg << "texel (" << tuple % model->GetWidth() << ", " << tuple / model->GetWidth() << ")";
      }
      else
      {
        msg << "image " << tuple;
      }
      msg << ", term " << bad % terms;
      return msg.str();
    }
  }
  return std::string();
}

// An empty string when every light that is on (lights may be nullptr) has
// a finite intensity, colour, position and focal point, otherwise a message
// naming the first that has not by its index in the collection
// (vtkBTFGetSceneLights would drop a NaN direction, or let a NaN intensity
// through).
std::string CheckLightsFinite(vtkLightCollection* lights)
{
  if (!lights)
  {
    return std::string();
  }
  vtkCollectionSimpleIterator it;
  lights->InitTraversal(it);
  for (int index = 0; vtkLight* light = lights->GetNextLight(it); ++index)
  {
    if (!light->GetSwitch())
    {
      continue;
    }
    std::ostringstream msg;
    msg << "light " << index << " of the collection has a non-finite ";
    if (!std::isfinite(light->GetIntensity()) || !Finite3(light->GetDiffuseColor()))
    {
      msg << "intensity (" << light->GetIntensity() << ") or diffuse colour";
      return msg.str();
    }
    double position[3], focal[3];
    light->GetTransformedPosition(position);
    light->GetTransformedFocalPoint(focal);
    if (!light->LightTypeIsHeadlight() && (!Finite3(position) || !Finite3(focal)))
    {
      msg << "position or focal point";
      return msg.str();
    }
  }
  return std::string();
}

// The surface and the point arrays that rasterization interpolates.
struct SurfaceArrays
{
  vtkPolyData* Surface;
  vtkDataArray* TCoords;
  vtkDataArray* Normals;
  vtkDataArray* Tangents;
  vtkDataArray* Bitangents; // optional: its handedness decides whether B is N x T or T x N
};

// The texture being rasterized: texels per tile, its size, and per texel
// whether a frame covers it and that frame (12 doubles).
struct Raster
{
  const int* Texels;
  const int* Size;
  std::vector<char>& Covered;
  std::vector<double>& Frames;
};

// Texels inside the triangle in tcoord space get its interpolated frame;
// with fillOnly, only those no triangle covered yet.
void RasterizeTriangle(
  const SurfaceArrays& arrays, const vtkIdType ids[3], bool fillOnly, const Raster& raster)
{
  const int* texels = raster.Texels;
  const int* size = raster.Size;
  double uv[3][2], p[3][3], nn[3][3], tt[3][3], bb[3][3] = {};
  for (int v = 0; v < 3; ++v)
  {
    double tc[3];
    arrays.TCoords->GetTuple(ids[v], tc);
    uv[v][0] = tc[0] * texels[0] - 0.5;
    uv[v][1] = tc[1] * texels[1] - 0.5;
    arrays.Surface->GetPoint(ids[v], p[v]);
    arrays.Normals->GetTuple(ids[v], nn[v]);
    arrays.Tangents->GetTuple(ids[v], tt[v]);
    if (arrays.Bitangents)
    {
      arrays.Bitangents->GetTuple(ids[v], bb[v]);
    }
  }
  const double det =
    (uv[1][0] - uv[0][0]) * (uv[2][1] - uv[0][1]) - (uv[2][0] - uv[0][0]) * (uv[1][1] - uv[0][1]);
  if (!(std::abs(det) > 1e-12))
  {
    return; // degenerate in texture space: covers no texel
  }
  const int i0 =
    std::max(0, static_cast<int>(std::ceil(std::min({ uv[0][0], uv[1][0], uv[2][0] }))));
  const int i1 =
    std::min(size[0] - 1, static_cast<int>(std::floor(std::max({ uv[0][0], uv[1][0], uv[2][0] }))));
  const int j0 =
    std::max(0, static_cast<int>(std::ceil(std::min({ uv[0][1], uv[1][1], uv[2][1] }))));
  const int j1 =
    std::min(size[1] - 1, static_cast<int>(std::floor(std::max({ uv[0][1], uv[1][1], uv[2][1] }))));
  for (int j = j0; j <= j1; ++j)
  {
    for (int i = i0; i <= i1; ++i)
    {
      double w[3];
      w[1] =
        ((i - uv[0][0]) * (uv[2][1] - uv[0][1]) - (uv[2][0] - uv[0][0]) * (j - uv[0][1])) / det;
      w[2] =
        ((uv[1][0] - uv[0][0]) * (j - uv[0][1]) - (i - uv[0][0]) * (uv[1][1] - uv[0][1])) / det;
      w[0] = 1.0 - w[1] - w[2];
      if (w[0] < -1e-9 || w[1] < -1e-9 || w[2] < -1e-9)
      {
        continue;
      }
      const size_t texel = static_cast<size_t>(j) * size[0] + i;
      if (fillOnly && raster.Covered[texel])
      {
        continue;
      }
      double position[3], normal[3], tangent[3], handedness[3];
      for (int c = 0; c < 3; ++c)
      {
        position[c] = Interpolate3(p[0], p[1], p[2], w, c);
        normal[c] = Interpolate3(nn[0], nn[1], nn[2], w, c);
        tangent[c] = Interpolate3(tt[0], tt[1], tt[2], w, c);
        handedness[c] = Interpolate3(bb[0], bb[1], bb[2], w, c);
      }
      if (vtkBTFMakeShadingFrame(position, normal, tangent,
            arrays.Bitangents ? handedness : nullptr, &raster.Frames[12 * texel]))
      {
        raster.Covered[texel] = 1;
      }
    }
  }
}

// Every triangle of the surface's polygons, fanned (quads from
// vtkPlaneSource, say). A triangle of zero area holds no surface of its
// own, yet it may span texels that triangles of the surface cover: the seam
// strips that vtkParametricFunctionSource adds for JoinU / JoinV join the
// points at u = 1 to those at u = 0 (the same places), and so run across
// the whole texture in tcoord space. Such triangles come second, and give
// their frame only to texels no triangle of positive area covers (those of
// a collapsed triangle at a pole, say).
void RasterizeSurface(const SurfaceArrays& arrays, const Raster& raster)
{
  vtkPolyData* surface = arrays.Surface;
  vtkCellArray* polys = surface->GetPolys();
  const double diagonal = surface->GetLength();
  const double floor = 1e-24 * diagonal * diagonal;
  for (const bool zeroArea : { false, true })
  {
    vtkIdType n;
    const vtkIdType* ids;
    for (polys->InitTraversal(); polys->GetNextCell(n, ids);)
    {
      for (vtkIdType k = 1; k + 1 < n; ++k)
      {
        const vtkIdType triangle[3] = { ids[0], ids[k], ids[k + 1] };
        if (ZeroArea(surface, triangle, floor) == zeroArea)
        {
          RasterizeTriangle(arrays, triangle, zeroArea, raster);
        }
      }
    }
  }
}

}

//------------------------------------------------------------------------------
vtkBTFSoftwareRenderer::vtkBTFSoftwareRenderer()
  : Samples(new SurfaceSamples)
{
  this->SetNumberOfInputPorts(2);
}

//------------------------------------------------------------------------------
vtkBTFSoftwareRenderer::~vtkBTFSoftwareRenderer() = default;

//------------------------------------------------------------------------------
void vtkBTFSoftwareRenderer::SetCamera(vtkCamera* camera)
{
  if (this->Camera != camera)
  {
    this->Camera = camera;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
vtkCamera* vtkBTFSoftwareRenderer::GetCamera()
{
  return this->Camera;
}

//------------------------------------------------------------------------------
vtkLightCollection* vtkBTFSoftwareRenderer::GetLights()
{
  return this->Lights;
}

//------------------------------------------------------------------------------
void vtkBTFSoftwareRenderer::SetLights(vtkLightCollection* lights)
{
  if (this->Lights != lights)
  {
    this->Lights = lights;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
vtkMTimeType vtkBTFSoftwareRenderer::GetMTime()
{
  return std::max(this->Superclass::GetMTime(), vtkBTFSceneMTime(this->Camera, this->Lights));
}

//------------------------------------------------------------------------------
int vtkBTFSoftwareRenderer::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 0)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  }
  else
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataObject");
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkBTFSoftwareRenderer::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  // The texture's size depends on the surface's tcoords, known only once the
  // data is there; RequestData sets the extent.
  outputVector->GetInformationObject(0)->Remove(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT());
  return 1;
}

//------------------------------------------------------------------------------
int vtkBTFSoftwareRenderer::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  if (vtkInformation* btfInfo = inputVector[1]->GetInformationObject(0))
  {
    btfInfo->Set(vtkBTFModelAlgorithm::REQUESTED_TERMS(), this->NumberOfTerms);
    if (btfInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
    {
      btfInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(),
        btfInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()), 6);
    }
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkBTFSoftwareRenderer::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* surface = vtkPolyData::GetData(inputVector[0]);
  vtkDataObject* btf = vtkDataObject::GetData(inputVector[1]);
  vtkImageData* output = vtkImageData::GetData(outputVector);

  int texels[2];
  vtkNew<vtkBTFAngularGrid> grid;
  std::vector<vtkBTFSceneLight> lights;
  if (!this->ReadBTF(btf, texels, grid) || !this->GetScene(lights) ||
    !this->UpdateSurfaceSamples(surface, texels))
  {
    return 0;
  }

  const int width = this->Samples->Size[0], height = this->Samples->Size[1];
  output->SetExtent(0, width - 1, 0, height - 1, 0, 0);
  output->SetSpacing(1.0, 1.0, 1.0);
  output->SetOrigin(0.0, 0.0, 0.0);
  vtkNew<vtkFloatArray> radiance;
  radiance->SetName(vtkBTFVocabulary::RadianceArray);
  radiance->SetNumberOfComponents(3);
  radiance->SetNumberOfTuples(static_cast<vtkIdType>(width) * height);
  if (!this->ShadeTexels(btf, grid, lights, radiance->GetPointer(0)))
  {
    return 0;
  }
  if (this->GetAbortExecute())
  {
    output->Initialize();
    return 1;
  }
  this->StoreScalars(output, radiance);
  return 1;
}

//------------------------------------------------------------------------------
bool vtkBTFSoftwareRenderer::ReadBTF(vtkDataObject* btf, int texels[2], vtkBTFAngularGrid* grid)
{
  auto* sample = vtkImageData::SafeDownCast(btf);
  auto* model = vtkBTFModel::SafeDownCast(btf);
  if (sample)
  {
    const std::string problem = vtkBTFSample::Validate(sample);
    if (!problem.empty())
    {
      vtkErrorMacro(<< "invalid BTF sample: " << problem);
      return false;
    }
    texels[0] = sample->GetDimensions()[0];
    texels[1] = sample->GetDimensions()[1];
  }
  else if (model && model->GetNumberOfChannels() > 0)
  {
    const std::string problem = CheckModelFinite(model);
    if (!problem.empty())
    {
      vtkErrorMacro(<< "invalid BTF model: " << problem);
      return false;
    }
    texels[0] = model->GetWidth();
    texels[1] = model->GetHeight();
  }
  else
  {
    vtkErrorMacro(<< "input 1 must be a BTF sample (vtkImageData) or a non-empty vtkBTFModel");
    return false;
  }
  if (!grid->ReadFrom(btf))
  {
    vtkErrorMacro(<< "the BTF is not on a regular angular grid (no AngularGrid array); "
                     "resample it with vtkBTFReparameterize");
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkBTFSoftwareRenderer::GetScene(std::vector<vtkBTFSceneLight>& lights)
{
  if (!this->Camera)
  {
    vtkErrorMacro(<< "no camera set");
    return false;
  }
  if (!Finite3(this->Camera->GetPosition()) || !Finite3(this->Camera->GetDirectionOfProjection()))
  {
    vtkErrorMacro(<< "the camera's position or direction of projection is not finite");
    return false;
  }
  if (!std::isfinite(this->Exposure))
  {
    vtkErrorMacro(<< "Exposure (" << this->Exposure << ") is not finite");
    return false;
  }
  const std::string problem = CheckLightsFinite(this->Lights);
  if (!problem.empty())
  {
    vtkErrorMacro(<< problem);
    return false;
  }
  lights = vtkBTFGetSceneLights(this->Lights, this->Camera);
  return true;
}

//------------------------------------------------------------------------------
bool vtkBTFSoftwareRenderer::UpdateSurfaceSamples(vtkPolyData* surface, const int texels[2])
{
  SurfaceSamples& samples = *this->Samples;
  if (samples.SurfaceTime == surface->GetMTime() && samples.Texels[0] == texels[0] &&
    samples.Texels[1] == texels[1])
  {
    return true;
  }
  const SurfaceArrays arrays = { surface, surface->GetPointData()->GetTCoords(),
    surface->GetPointData()->GetNormals(), surface->GetPointData()->GetTangents(),
    surface->GetPointData()->GetArray(vtkBTFVocabulary::BitangentsArray) };
  if (!arrays.TCoords || !arrays.Normals || !arrays.Tangents)
  {
    vtkErrorMacro(<< "the surface needs point TCoords, Normals and Tangents "
                     "(vtkBTFSurfaceFrames computes them)");
    return false;
  }
  const std::pair<const char*, vtkDataArray*> named[] = {
    { "points", surface->GetPoints() ? surface->GetPoints()->GetData() : nullptr },
    { "TCoords", arrays.TCoords }, { "Normals", arrays.Normals }, { "Tangents", arrays.Tangents },
    { "Bitangents", arrays.Bitangents }
  };
  for (const auto& array : named)
  {
    const vtkIdType bad = array.second ? FirstNonFinite(array.second) : -1;
    if (bad >= 0)
    {
      const int components = array.second->GetNumberOfComponents();
      vtkErrorMacro(<< "the surface's " << array.first << " have a non-finite value ("
                    << array.second->GetComponent(bad / components, bad % components)
                    << ") at point " << bad / components);
      return false;
    }
  }
  double range[2][2];
  arrays.TCoords->GetRange(range[0], 0);
  arrays.TCoords->GetRange(range[1], 1);
  if (range[0][0] < -1e-9 || range[1][0] < -1e-9)
  {
    vtkErrorMacro(<< "texture coordinates must be non-negative (tiles of the BTF from 0)");
    return false;
  }
  // The tiles the tcoords span, rounded up, and the texture's size, in
  // double (finite tcoords of any size, no int overflow) until it is known
  // to be within the limit.
  double tiles[2], sides[2];
  for (int d = 0; d < 2; ++d)
  {
    tiles[d] = std::max(1.0, std::ceil(range[d][1] - 1e-9));
    sides[d] = tiles[d] * texels[d];
  }
  if (!(sides[0] * sides[1] <= MaximumTexels))
  {
    std::ostringstream msg;
    msg << std::setprecision(15) << "the texture would be " << sides[0] << " x " << sides[1]
        << " texels (" << tiles[0] << " x " << tiles[1] << " tiles of " << texels[0] << " x "
        << texels[1] << " texels: the extent of the texture coordinates), over the limit of "
        << MaximumTexels << " (2^26) texels";
    vtkErrorMacro(<< msg.str());
    return false;
  }
  const int size[2] = { static_cast<int>(sides[0]), static_cast<int>(sides[1]) };
  samples.Covered.assign(static_cast<size_t>(size[0]) * size[1], 0);
  samples.Frames.assign(12 * samples.Covered.size(), 0.0);
  RasterizeSurface(arrays, { texels, size, samples.Covered, samples.Frames });
  samples.SurfaceTime = surface->GetMTime();
  samples.Texels[0] = texels[0];
  samples.Texels[1] = texels[1];
  samples.Size[0] = size[0];
  samples.Size[1] = size[1];
  return true;
}

//------------------------------------------------------------------------------
bool vtkBTFSoftwareRenderer::ShadeTexels(vtkDataObject* btf, vtkBTFAngularGrid* grid,
  const std::vector<vtkBTFSceneLight>& lights, float* out)
{
  auto* sample = vtkImageData::SafeDownCast(btf);
  auto* model = vtkBTFModel::SafeDownCast(btf);
  const SurfaceSamples& samples = *this->Samples;
  const int* texels = samples.Texels;
  const int width = samples.Size[0], height = samples.Size[1];
  const int terms = model ? std::min(this->NumberOfTerms, model->GetNumberOfTerms()) : 0;
  const int modelTerms = model ? model->GetNumberOfTerms() : 0;
  const int channels = model ? model->GetNumberOfChannels() : 3;
  const float* sampleData = sample ? vtkBTFSample::GetBTFArray(sample)->GetPointer(0) : nullptr;
  std::vector<const float*> maps;
  for (int c = 0; model && c < channels; ++c)
  {
    maps.push_back(model->GetGeometryMaps(c)->GetPointer(0));
  }
  const vtkIdType btfTexels = static_cast<vtkIdType>(texels[0]) * texels[1];
  vtkBTFShadingKernel kernel(this->Camera, lights, grid, this->Interpolate);
  if (model)
  {
    kernel.SetModel(model, terms);
  }

  // Rows in parallel. After each row that the calling thread finishes, the
  // progress is the fraction of all rows done (a count that only grows, and
  // only that thread reports), and once AbortExecute is set the rows left
  // are skipped and the output is empty. (A vtkSMPTools backend whose
  // calling thread only waits, STDThread, reports just the executive's 0
  // and 1.)
  // The first texel whose radiance is beyond float (for the error).
  const std::thread::id caller = std::this_thread::get_id();
  std::atomic<int> rowsDone(0);
  std::atomic<bool> aborted(false);
  std::atomic<vtkIdType> firstOverflow(VTK_ID_MAX);
  vtkSMPTools::For(0, height,
    [&](vtkIdType rowBegin, vtkIdType rowEnd)
    {
      std::vector<double> scratch(kernel.ScratchSize());
      for (vtkIdType j = rowBegin; j < rowEnd && !aborted; ++j)
      {
        for (int i = 0; i < width; ++i)
        {
          const size_t texel = static_cast<size_t>(j) * width + i;
          double rgb[3] = { 0.0, 0.0, 0.0 };
          // Not covered: black.
          if (samples.Covered[texel])
          {
            const vtkIdType x = (i % texels[0]) + static_cast<vtkIdType>(j % texels[1]) * texels[0];
            const float* g[3] = {};
            for (int c = 0; c < channels && model; ++c)
            {
              g[c] = maps[c] + x * modelTerms;
            }
            kernel.Shade(
              &samples.Frames[12 * texel],
              [&](const vtkIdType* images, const double* weights, int count, const double l[3],
                double value[3])
              {
                if (!sampleData)
                {
                  kernel.ModelValue(g, images, weights, count, l, scratch.data(), value);
                  return;
                }
                for (int w = 0; w < count; ++w)
                {
                  const float* f = sampleData + 3 * (images[w] * btfTexels + x);
                  for (int c = 0; c < 3; ++c)
                  {
                    value[c] += weights[w] * f[c];
                  }
                }
              },
              rgb);
          }
          if (!(std::abs(rgb[0]) <= FLT_MAX && std::abs(rgb[1]) <= FLT_MAX &&
                std::abs(rgb[2]) <= FLT_MAX))
          {
            vtkIdType first = firstOverflow;
            const vtkIdType id = static_cast<vtkIdType>(texel);
            while (id < first && !firstOverflow.compare_exchange_weak(first, id))
            {
            }
            std::fill(rgb, rgb + 3, 0.0);
          }
          for (int c = 0; c < 3; ++c)
          {
            out[3 * texel + c] = static_cast<float>(rgb[c]);
          }
        }
        const int done = ++rowsDone;
        if (std::this_thread::get_id() == caller)
        {
          this->UpdateProgress(static_cast<double>(done) / height);
          aborted = this->GetAbortExecute() != 0;
        }
      }
    });
  const vtkIdType overflow = firstOverflow;
  if (!this->GetAbortExecute() && overflow != VTK_ID_MAX)
  {
    vtkErrorMacro(<< "the radiance of texel (" << overflow % width << ", " << overflow / width
                  << ") is beyond float although every input is finite: a BTF value times a "
                     "light's intensity, or the model's colour model, overflows");
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkBTFSoftwareRenderer::StoreScalars(vtkImageData* output, vtkFloatArray* radiance)
{
  output->GetPointData()->Initialize();
  if (this->OutputScalarType != VTK_UNSIGNED_CHAR)
  {
    output->GetPointData()->SetScalars(radiance);
    return;
  }
  const float* out = radiance->GetPointer(0);
  const vtkIdType count = radiance->GetNumberOfTuples();
  vtkNew<vtkUnsignedCharArray> rgba;
  rgba->SetName("sRGBA");
  rgba->SetNumberOfComponents(4);
  rgba->SetNumberOfTuples(count);
  unsigned char* bytes = rgba->GetPointer(0);
  for (vtkIdType t = 0; t < count; ++t)
  {
    for (int c = 0; c < 3; ++c)
    {
      bytes[4 * t + c] = vtkBTFVocabulary::EncodeSRGB8(this->Exposure * out[3 * t + c]);
    }
    bytes[4 * t + 3] = this->Samples->Covered[t] ? 255 : 0;
  }
  output->GetPointData()->SetScalars(rgba);
  output->GetPointData()->AddArray(radiance);
}

//------------------------------------------------------------------------------
void vtkBTFSoftwareRenderer::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfTerms: " << this->NumberOfTerms << "\n";
  os << indent << "Interpolate: " << this->Interpolate << "\n";
  os << indent << "OutputScalarType: " << this->OutputScalarType << "\n";
  os << indent << "Exposure: " << this->Exposure << "\n";
  os << indent << "Camera: " << this->Camera.Get() << "\n";
  os << indent << "Lights: " << this->Lights.Get() << "\n";
}
