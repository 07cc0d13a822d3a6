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
#include "vtkBTFOffscreenWindow.h"
#include "vtkBTFParametricQuadricPatch.h"
#include "vtkBTFPolyDataMapper.h"
#include "vtkBTFSoftwareRenderer.h"
#include "vtkBTFSurfaceFrames.h"
#include "vtkBTFVocabulary.h"
#include "vtkCamera.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkParametricFunction.h"
#include "vtkParametricFunctionSource.h"
#include "vtkPlaneSource.h"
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
#include <cstdlib>
#include <iostream>
#include <limits>
#include <string>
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

// A smooth, strictly positive 3-channel model of two terms on a 4^4 grid:
// f_c = G0 P0 + G1 P1 >= 0.24 everywhere, varying with the texel and every
// angular coordinate (for tests where the BTF must not vanish, e.g. at
// grazing angles).
inline vtkSmartPointer<vtkBTFModel> SmoothModel(int texels = 16, int angular = 4)
{
  vtkNew<vtkBTFAngularGrid> grid;
  grid->SetUniformResolution(angular);
  auto model = vtkSmartPointer<vtkBTFModel>::New();
  model->Allocate(texels, texels, grid->GetNumberOfImages(), 2, 3);
  grid->StoreIn(model);
  for (int c = 0; c < 3; ++c)
  {
    float* g = model->GetGeometryMaps(c)->GetPointer(0);
    float* p = model->GetPAFs(c)->GetPointer(0);
    for (int x = 0; x < texels * texels; ++x)
    {
      const double u = static_cast<double>(x % texels) / (texels - 1);
      const double v = static_cast<double>(x / texels) / (texels - 1);
      g[2 * x] = static_cast<float>(0.6 + 0.3 * u + 0.05 * c);
      g[2 * x + 1] = static_cast<float>(0.2 * std::sin(6.0 * v + c));
    }
    for (vtkIdType k = 0; k < grid->GetNumberOfImages(); ++k)
    {
      int cell[4];
      grid->GetImageCell(k, cell);
      double sq[4];
      for (int d = 0; d < 4; ++d)
      {
        sq[d] = (cell[d] + 0.5) / angular;
      }
      p[2 * k] = static_cast<float>(0.5 + 0.3 * sq[0] + 0.1 * sq[1] + 0.2 * sq[2] + 0.4 * sq[3]);
      p[2 * k + 1] = static_cast<float>(0.3 * sq[0] - 0.3 * sq[3] + 0.2 * sq[1] * sq[2]);
    }
  }
  return model;
}

// The square [-1, 1]^2 at z = 0 with normals +z, tangents +x and tcoords
// over [0, tiles].
inline vtkSmartPointer<vtkPolyData> Square(double tiles = 4.0)
{
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(-1, -1, 0);
  plane->SetPoint1(1, -1, 0);
  plane->SetPoint2(-1, 1, 0);
  plane->SetResolution(16, 16);
  plane->Update();
  auto square = vtkSmartPointer<vtkPolyData>::New();
  square->DeepCopy(plane->GetOutput());
  vtkDataArray* tcoords = square->GetPointData()->GetTCoords();
  vtkNew<vtkFloatArray> normals, tangents;
  normals->SetName("Normals");
  tangents->SetName("Tangents");
  normals->SetNumberOfComponents(3);
  tangents->SetNumberOfComponents(3);
  for (vtkIdType i = 0; i < square->GetNumberOfPoints(); ++i)
  {
    tcoords->SetTuple2(i, tiles * tcoords->GetComponent(i, 0), tiles * tcoords->GetComponent(i, 1));
    normals->InsertNextTuple3(0, 0, 1);
    tangents->InsertNextTuple3(1, 0, 0);
  }
  square->GetPointData()->SetNormals(normals);
  square->GetPointData()->SetTangents(tangents);
  return square;
}

inline vtkSmartPointer<vtkPolyData> QuadricPatch(int resolution = 48, double tiling = 2.0)
{
  vtkNew<vtkBTFParametricQuadricPatch> patch;
  return Surface(patch, resolution, tiling);
}

// A renderer with explicit lights (no automatic headlight) in an offscreen
// window (the test fails at once without one).
struct Scene
{
  vtkSmartPointer<vtkRenderWindow> Window =
    vtkSmartPointer<vtkRenderWindow>::Take(vtkBTFOffscreenWindow::NewRenderWindow());
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkActor> Actor;
  vtkNew<vtkBTFPolyDataMapper> Mapper;

  Scene(vtkPolyData* surface, vtkBTFModel* model, int size = 300)
  {
    if (!this->Window)
    {
      std::exit(EXIT_FAILURE); // vtkBTFOffscreenWindow said why
    }
    this->Window->SetSize(size, size);
    this->Window->SetMultiSamples(0);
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

// The quadric patch's view in the progressive, layer and mode tests: one
// scene light, the camera above the patch, exposure 2.
inline void SetQuadricPatchView(Scene& scene)
{
  scene.AddLight(-0.6, 0.8, 0.9);
  const double position[3] = { 0.8, -3.9, 4.7 }, focal[3] = { 0.0, 0.0, 0.25 },
               up[3] = { 0.0, 0.0, 1.0 };
  scene.SetCamera(position, focal, up);
  scene.Mapper->SetExposure(2.0);
}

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

// An image of the surface textured with `image` (an intermediate texture
// of vtkBTFSoftwareRenderer: tcoords [0, tiles] over it) by a plain
// textured mapper, lighting off, so that the framebuffer holds the texels.
// With tiles a power of two the rescaled tcoords select exactly the texel
// that the mapper's do.
inline Capture TexturedImage(
  Scene& scene, vtkPolyData* surface, vtkImageData* image, vtkBTFModel* model, bool nearestTexels)
{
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

  // Hidden, not removed: removing an actor releases its mapper's textures.
  scene.Actor->VisibilityOff();
  scene.Renderer->AddActor(actor);
  Capture capture = Grab(scene.Window);
  scene.Renderer->RemoveActor(actor);
  scene.Actor->VisibilityOn();
  return capture;
}

// The software renderer's image of the scene: its sRGB intermediate texture
// (the mapper's Exposure) on the same surface.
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
  return TexturedImage(scene, surface, software->GetOutput(), model, nearestTexels);
}

// Per pixel, false where the pixel and its software-renderer texel disagree
// on whether the camera and a light are above the horizon, or where either
// sees one of them less than `degrees` above it. Near a silhouette or a
// terminator a texel straddles the horizon: evaluated at its centre it is
// black (or lit) where the pixel's own directions are lit (or black), which
// says nothing about either renderer. Both renderers tell: on a one-term
// model equal to 1, lit by one light at a time (for the view alone: a
// positional light at the eye), the image is 1 where both directions are
// above the horizon and 0 elsewhere; with LightCosineFactor, it is the
// light's cosine (sRGB-encoded, so that small cosines stay distinct).
inline std::vector<char> HorizonMask(
  Scene& scene, vtkPolyData* surface, vtkBTFModel* model, double degrees)
{
  vtkNew<vtkBTFModel> unit;
  unit->Allocate(model->GetWidth(), model->GetHeight(), model->GetNumberOfImages(), 1, 1);
  unit->GetFieldData()->ShallowCopy(model->GetFieldData());
  unit->GetGeometryMaps(0)->Fill(1.0);
  unit->GetPAFs(0)->Fill(1.0);

  std::vector<vtkSmartPointer<vtkLight>> sources, original;
  auto eye = vtkSmartPointer<vtkLight>::New();
  eye->SetLightTypeToSceneLight();
  eye->SetPositional(true);
  eye->SetPosition(scene.Renderer->GetActiveCamera()->GetPosition());
  sources.push_back(eye);
  vtkCollectionSimpleIterator it;
  scene.Renderer->GetLights()->InitTraversal(it);
  while (vtkLight* light = scene.Renderer->GetLights()->GetNextLight(it))
  {
    original.emplace_back(light);
    if (light->GetSwitch() && light->GetIntensity() > 0.0)
    {
      auto white = vtkSmartPointer<vtkLight>::New();
      white->DeepCopy(light);
      white->SetIntensity(1.0);
      white->SetDiffuseColor(1.0, 1.0, 1.0);
      sources.push_back(white);
    }
  }

  vtkSmartPointer<vtkBTFModel> keep = scene.Mapper->GetModel();
  const bool srgb = scene.Mapper->GetEncodeSRGB();
  const double exposure = scene.Mapper->GetExposure();
  scene.Mapper->SetModelData(unit);
  scene.Mapper->SetExposure(1.0);
  const double cosine =
    std::min(1.0, std::max(0.0, std::sin(vtkMath::RadiansFromDegrees(degrees))));
  const int threshold = static_cast<int>(std::ceil(255.0 * vtkBTFVocabulary::EncodeSRGB(cosine)));
  std::vector<char> mask;
  for (vtkLight* source : sources)
  {
    vtkNew<vtkLightCollection> lights;
    lights->AddItem(source);
    Capture cpu[2], gpu[2]; // validity, cosine
    for (int pass = 0; pass < 2; ++pass)
    {
      unit->SetLightCosineFactor(pass == 1);
      unit->Modified();
      vtkNew<vtkBTFSoftwareRenderer> software;
      software->SetInputData(surface);
      software->SetBTFData(unit);
      software->SetCamera(scene.Renderer->GetActiveCamera());
      software->SetLights(lights);
      software->Update();
      vtkImageData* values = software->GetOutput();
      vtkDataArray* radiance = values->GetPointData()->GetScalars();
      vtkNew<vtkImageData> image;
      image->SetDimensions(values->GetDimensions());
      image->AllocateScalars(VTK_UNSIGNED_CHAR, 4);
      auto* bytes = static_cast<unsigned char*>(image->GetScalarPointer());
      for (vtkIdType t = 0; t < radiance->GetNumberOfTuples(); ++t)
      {
        const double value = std::min(1.0, std::max(0.0, radiance->GetComponent(t, 0)));
        bytes[4 * t] = bytes[4 * t + 1] = bytes[4 * t + 2] = static_cast<unsigned char>(
          std::lround(255.0 * (pass == 1 ? vtkBTFVocabulary::EncodeSRGB(value) : value)));
        bytes[4 * t + 3] = 255;
      }
      cpu[pass] = TexturedImage(scene, surface, image, model, true);
      scene.Mapper->SetEncodeSRGB(pass == 1);
      scene.Renderer->RemoveAllLights();
      scene.Renderer->AddLight(source);
      gpu[pass] = Grab(scene.Window);
      scene.Renderer->RemoveAllLights();
      for (vtkLight* light : original)
      {
        scene.Renderer->AddLight(light);
      }
    }
    mask.resize(gpu[0].Depth.size(), 1);
    for (size_t p = 0; p < mask.size(); ++p)
    {
      const bool validCPU = cpu[0].RGB[3 * p] > 127, validGPU = gpu[0].RGB[3 * p] > 127;
      const int low = std::min(cpu[1].RGB[3 * p], gpu[1].RGB[3 * p]);
      if (validCPU != validGPU || (validCPU && low < threshold))
      {
        mask[p] = 0;
      }
    }
  }
  scene.Mapper->SetModelData(keep);
  scene.Mapper->SetEncodeSRGB(srgb);
  scene.Mapper->SetExposure(exposure);
  return mask;
}

// PSNR (dB, 8-bit, peak 255) of a against b over the pixels both cover;
// also the fraction of covered pixels whose largest channel difference
// exceeds `outlier` levels.
inline double PSNR(const Capture& a, const Capture& b, double* outliers = nullptr, int outlier = 32,
  const std::vector<char>* mask = nullptr)
{
  double sum = 0.0;
  size_t count = 0, bad = 0;
  for (size_t p = 0; p < a.Depth.size(); ++p)
  {
    if (!a.Covered(p) || !b.Covered(p) || (mask && !(*mask)[p]))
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

// With BTF_TEST_DEBUG_DIR set, writes a capture there as a PNG (to look at
// the difference of two images: a - b + 128 when b is given).
inline void Write(const Capture& a, const std::string& name, const Capture* b = nullptr)
{
  const char* dir = std::getenv("BTF_TEST_DEBUG_DIR");
  if (!dir)
  {
    return;
  }
  vtkNew<vtkImageData> image;
  image->SetDimensions(a.Width, a.Height, 1);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* out = static_cast<unsigned char*>(image->GetScalarPointer());
  for (size_t i = 0; i < a.RGB.size(); ++i)
  {
    out[i] = b ? static_cast<unsigned char>(
                   std::max(0, std::min(255, 128 + 4 * (int(a.RGB[i]) - int(b->RGB[i])))))
               : a.RGB[i];
  }
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputData(image);
  writer->SetFileName((std::string(dir) + "/" + name + ".png").c_str());
  writer->Write();
}

// The mapper's image (nearest geometry-map texels, see TestBTFPolyDataMapper
// on fairness) against the software renderer's: PSNR >= minimum over the
// covered pixels, no pixel off by more than 32 levels in more than 0.1% of
// them, and at least minimumCovered pixels covered. With grazing > 0, the
// pixels where the texel or the pixel sees the camera or a light less than
// `grazing` degrees above the horizon and the other above it are left out
// (see HorizonMask; at most 5% of the pixels).
inline bool MatchesSoftware(Scene& scene, vtkPolyData* surface, vtkBTFModel* model,
  const char* label, int terms = 40, double minimum = 40.0, size_t minimumCovered = 10000,
  double grazing = 0.0)
{
  const int filter = scene.Mapper->GetGeometryMapFilter();
  const int mapperTerms = scene.Mapper->GetNumberOfTerms();
  scene.Mapper->SetGeometryMapFilter(vtkBTFPolyDataMapper::Nearest);
  scene.Mapper->SetNumberOfTerms(terms);
  const Capture gpu = Grab(scene.Window);
  const Capture cpu =
    SoftwareImage(scene, surface, model, true, terms, scene.Mapper->GetInterpolate());
  scene.Mapper->SetGeometryMapFilter(filter);
  scene.Mapper->SetNumberOfTerms(mapperTerms);
  Write(gpu, std::string(label) + "-gpu");
  Write(cpu, std::string(label) + "-cpu");
  Write(gpu, std::string(label) + "-diff", &cpu);
  std::vector<char> mask;
  size_t kept = gpu.CoveredCount();
  if (grazing > 0.0)
  {
    mask = HorizonMask(scene, surface, model, grazing);
    Capture shown = gpu;
    for (size_t p = 0; p < mask.size(); ++p)
    {
      for (int c = 0; c < 3; ++c)
      {
        shown.RGB[3 * p + c] = mask[p] ? 255 : 0;
      }
    }
    Write(shown, std::string(label) + "-mask");
    kept = 0;
    for (size_t p = 0; p < mask.size(); ++p)
    {
      kept += mask[p] && gpu.Covered(p) ? 1 : 0;
    }
  }
  double outliers = 0.0;
  const double psnr = PSNR(gpu, cpu, &outliers, 32, grazing > 0.0 ? &mask : nullptr);
  std::cout << label << ": " << gpu.CoveredCount() << " covered pixels, " << kept
            << " compared, PSNR " << psnr << " dB, outliers " << outliers;
  if (grazing > 0.0)
  {
    std::cout << " (all covered pixels: " << PSNR(gpu, cpu) << " dB)";
  }
  std::cout << "\n";
  bool ok = true;
  if (kept < 0.95 * gpu.CoveredCount())
  {
    std::cerr << label << ": " << gpu.CoveredCount() - kept
              << " pixels near the horizon left out\n";
    ok = false;
  }
  if (gpu.CoveredCount() < minimumCovered)
  {
    std::cerr << label << ": only " << gpu.CoveredCount() << " pixels covered\n";
    ok = false;
  }
  if (!(psnr >= minimum) || outliers > 1e-3)
  {
    std::cerr << label << ": the mapper's image differs from the software renderer's\n";
    ok = false;
  }
  return ok;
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
