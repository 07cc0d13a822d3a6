// Helpers shared by the vtkBTFPolyDataMapper tests: small models, tiled
// test surfaces, a scene, screen captures, and the software renderer's image
// of the same scene (its intermediate texture mapped on the same surface).
#ifndef BTFMapperTestUtilities_h
#define BTFMapperTestUtilities_h

#include "vtkActor.h"
#include "vtkBTFAngularGrid.h"
#include "vtkBTFFactorize.h"
#include "vtkBTFHeightFieldSource.h"
#include "vtkBTFModel.h"
#include "vtkBTFParametricQuadricPatch.h"
#include "vtkBTFPolyDataMapper.h"
#include "vtkBTFSoftwareRenderer.h"
#include "vtkBTFSurfaceFrames.h"
#include "vtkCamera.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkNew.h"
#include "vtkParametricFunction.h"
#include "vtkParametricFunctionSource.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkTexture.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <vector>

namespace btfmapper
{
// A ray-traced height-field sample factorized into `terms` terms per
// channel (exact SVD).
inline vtkSmartPointer<vtkBTFModel> HeightFieldModel(
  int pattern = vtkBTFHeightFieldSource::Tube, int texels = 32, int angular = 4, int terms = 8)
{
  vtkNew<vtkBTFHeightFieldSource> source;
  source->SetPattern(pattern);
  source->SetTextureSize(texels, texels);
  source->SetAngularResolution(angular, angular, angular, angular);
  source->SetRaysPerTexel(1);
  vtkNew<vtkBTFFactorize> factorize;
  factorize->SetInputConnection(source->GetOutputPort());
  factorize->SetMethodToExact();
  factorize->SetNumberOfTerms(terms);
  factorize->Update();
  auto model = vtkSmartPointer<vtkBTFModel>::New();
  model->DeepCopy(factorize->GetOutput());
  return model;
}

// A parametric surface with BTF frames and tcoords over [0, tiling].
inline vtkSmartPointer<vtkPolyData> Surface(
  vtkParametricFunction* function, int resolution, double tiling)
{
  vtkNew<vtkParametricFunctionSource> source;
  source->SetParametricFunction(function);
  source->SetUResolution(resolution);
  source->SetVResolution(resolution);
  source->GenerateTextureCoordinatesOn();
  vtkNew<vtkBTFSurfaceFrames> frames;
  frames->SetInputConnection(source->GetOutputPort());
  frames->SetTilingFactor(tiling);
  frames->Update();
  auto surface = vtkSmartPointer<vtkPolyData>::New();
  surface->DeepCopy(frames->GetOutput());
  return surface;
}

inline vtkSmartPointer<vtkPolyData> QuadricPatch(int resolution = 48, double tiling = 2.0)
{
  vtkNew<vtkBTFParametricQuadricPatch> patch;
  return Surface(patch, resolution, tiling);
}

// A renderer with explicit lights (no automatic headlight) in an offscreen
// window.
struct Scene
{
  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkActor> Actor;
  vtkNew<vtkBTFPolyDataMapper> Mapper;

  Scene(vtkPolyData* surface, vtkBTFModel* model, int size = 300)
  {
    this->Window->SetSize(size, size);
    this->Window->SetMultiSamples(0);
    this->Window->OffScreenRenderingOn();
    this->Window->AddRenderer(this->Renderer);
    this->Renderer->SetBackground(0, 0, 0);
    this->Renderer->AutomaticLightCreationOff();
    this->Mapper->SetInputData(surface);
    this->Mapper->SetModelData(model);
    this->Actor->SetMapper(this->Mapper);
    this->Renderer->AddActor(this->Actor);
  }

  vtkLight* AddLight(double x, double y, double z, bool positional = false, double intensity = 1.0,
    double r = 1.0, double g = 1.0, double b = 1.0)
  {
    vtkNew<vtkLight> light;
    light->SetLightTypeToSceneLight();
    light->SetPositional(positional);
    light->SetPosition(x, y, z);
    light->SetFocalPoint(0, 0, 0);
    light->SetIntensity(intensity);
    light->SetDiffuseColor(r, g, b);
    this->Renderer->AddLight(light);
    return light;
  }

  void SetCamera(const double position[3], const double focal[3], const double up[3])
  {
    vtkCamera* camera = this->Renderer->GetActiveCamera();
    camera->SetPosition(position[0], position[1], position[2]);
    camera->SetFocalPoint(focal[0], focal[1], focal[2]);
    camera->SetViewUp(up[0], up[1], up[2]);
    camera->SetViewAngle(30.0);
    this->Renderer->ResetCameraClippingRange();
  }
};

// An RGB image and the depth buffer of a rendered window.
struct Capture
{
  int Width = 0;
  int Height = 0;
  std::vector<unsigned char> RGB;
  std::vector<float> Depth;

  bool Covered(size_t pixel) const { return this->Depth[pixel] < 1.0f; }
  size_t CoveredCount() const
  {
    size_t count = 0;
    for (size_t p = 0; p < this->Depth.size(); ++p)
    {
      count += this->Covered(p) ? 1 : 0;
    }
    return count;
  }
};

inline Capture Grab(vtkRenderWindow* window)
{
  window->Render();
  Capture capture;
  const int* size = window->GetSize();
  capture.Width = size[0];
  capture.Height = size[1];
  vtkNew<vtkUnsignedCharArray> pixels;
  window->GetPixelData(0, 0, size[0] - 1, size[1] - 1, 0, pixels);
  capture.RGB.assign(pixels->GetPointer(0), pixels->GetPointer(0) + 3 * size[0] * size[1]);
  capture.Depth.resize(static_cast<size_t>(size[0]) * size[1]);
  window->GetZbufferData(0, 0, size[0] - 1, size[1] - 1, capture.Depth.data());
  return capture;
}

// The software renderer's image of the scene: its sRGB intermediate texture
// (Exposure as the mapper's) on the same surface with a plain textured
// mapper, lighting off, so that the framebuffer holds the texels. The
// texture covers tcoords [0, tiles] with tiles a power of two, so the
// rescaled tcoords select exactly the texel that the mapper's do.
inline Capture SoftwareImage(Scene& scene, vtkPolyData* surface, vtkBTFModel* model,
  bool nearestTexels, int terms = 40, bool interpolate = true)
{
  vtkNew<vtkBTFSoftwareRenderer> software;
  software->SetInputData(surface);
  software->SetBTFData(model);
  software->SetCamera(scene.Renderer->GetActiveCamera());
  software->SetLights(scene.Renderer->GetLights());
  software->SetNumberOfTerms(terms);
  software->SetInterpolate(interpolate);
  software->SetOutputScalarType(VTK_UNSIGNED_CHAR);
  software->SetExposure(scene.Mapper->GetExposure());
  software->Update();
  vtkImageData* image = software->GetOutput();
  int dims[3];
  image->GetDimensions(dims);
  const double tiles[2] = { static_cast<double>(dims[0]) / model->GetWidth(),
    static_cast<double>(dims[1]) / model->GetHeight() };

  auto rescaled = vtkSmartPointer<vtkPolyData>::New();
  rescaled->ShallowCopy(surface);
  vtkNew<vtkFloatArray> tcoords;
  tcoords->DeepCopy(surface->GetPointData()->GetTCoords());
  for (vtkIdType i = 0; i < tcoords->GetNumberOfTuples(); ++i)
  {
    tcoords->SetTuple2(
      i, tcoords->GetComponent(i, 0) / tiles[0], tcoords->GetComponent(i, 1) / tiles[1]);
  }
  tcoords->SetName("TCoords");
  rescaled->GetPointData()->SetTCoords(tcoords);

  vtkNew<vtkTexture> texture;
  texture->SetInputData(image);
  texture->SetInterpolate(!nearestTexels);
  texture->RepeatOff();
  texture->EdgeClampOn();
  vtkNew<vtkPolyDataMapper> plain;
  plain->SetInputData(rescaled);
  plain->ScalarVisibilityOff();
  vtkNew<vtkActor> actor;
  actor->SetMapper(plain);
  actor->SetTexture(texture);
  actor->GetProperty()->LightingOff();
  actor->GetProperty()->SetColor(1, 1, 1);
  actor->GetProperty()->SetAmbient(0.0);
  actor->GetProperty()->SetDiffuse(1.0);

  scene.Renderer->RemoveActor(scene.Actor);
  scene.Renderer->AddActor(actor);
  Capture capture = Grab(scene.Window);
  scene.Renderer->RemoveActor(actor);
  scene.Renderer->AddActor(scene.Actor);
  return capture;
}

// PSNR (dB, 8-bit, peak 255) of a against b over the pixels both cover;
// also the fraction of covered pixels whose largest channel difference
// exceeds `outlier` levels.
inline double PSNR(const Capture& a, const Capture& b, double* outliers = nullptr, int outlier = 32)
{
  double sum = 0.0;
  size_t count = 0, bad = 0;
  for (size_t p = 0; p < a.Depth.size(); ++p)
  {
    if (!a.Covered(p) || !b.Covered(p))
    {
      continue;
    }
    int worst = 0;
    for (int c = 0; c < 3; ++c)
    {
      const int d = static_cast<int>(a.RGB[3 * p + c]) - static_cast<int>(b.RGB[3 * p + c]);
      sum += d * d;
      worst = std::max(worst, std::abs(d));
    }
    bad += worst > outlier ? 1 : 0;
    ++count;
  }
  if (outliers)
  {
    *outliers = count ? static_cast<double>(bad) / count : 1.0;
  }
  if (count == 0)
  {
    return 0.0;
  }
  const double mse = sum / (3.0 * count);
  return mse > 0.0 ? 10.0 * std::log10(255.0 * 255.0 / mse)
                   : std::numeric_limits<double>::infinity();
}

// Mean of the covered pixels (all channels), to check an image is not black.
inline double CoveredMean(const Capture& a)
{
  double sum = 0.0;
  size_t count = 0;
  for (size_t p = 0; p < a.Depth.size(); ++p)
  {
    if (a.Covered(p))
    {
      sum += a.RGB[3 * p] + a.RGB[3 * p + 1] + a.RGB[3 * p + 2];
      count += 3;
    }
  }
  return count ? sum / count : 0.0;
}
}

#endif
