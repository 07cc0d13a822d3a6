// vtkBTFSoftwareRenderer on a flat quad: texel values against the BTF
// evaluated at the exact local view and light directions. On tori: joined
// seams render as unjoined ones; an ellipsoid's collapsed pole triangles
// still cover the texture. Progress row by row, and AbortExecute.
// Non-finite input refused, naming where; textures beyond 2^26 texels
// refused, without int overflow.
#include "BTFMapperTestUtilities.h"
#include "BTFSourcesTestUtilities.h"

#include "vtkBTFAngularGrid.h"
#include "vtkBTFConcentricMap.h"
#include "vtkBTFFactorize.h"
#include "vtkBTFModel.h"
#include "vtkBTFSample.h"
#include "vtkBTFSoftwareRenderer.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCommand.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkParametricEllipsoid.h"
#include "vtkParametricTorus.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkUnsignedCharArray.h"

#include <cmath>
#include <functional>
#include <iostream>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace
{
constexpr int N = 4;        // angular resolution
constexpr int Texels = 4;   // BTF texels per side
constexpr double Tiles = 2; // tcoords span [0, 2]

double Affine(const double sq[4], int x, int c)
{
  return 0.2 + 0.5 * sq[0] - 0.3 * sq[1] + 0.7 * sq[2] + 0.4 * sq[3] + 0.05 * x + 0.1 * c;
}

vtkSmartPointer<vtkImageData> AffineSample()
{
  vtkNew<vtkBTFAngularGrid> grid;
  grid->SetUniformResolution(N);
  auto sample = vtkSmartPointer<vtkImageData>::New();
  vtkBTFSample::Allocate(sample, Texels, Texels, static_cast<int>(grid->GetNumberOfImages()));
  grid->StoreIn(sample);
  float* data = vtkBTFSample::GetBTFArray(sample)->GetPointer(0);
  for (vtkIdType k = 0; k < grid->GetNumberOfImages(); ++k)
  {
    int cell[4];
    grid->GetImageCell(k, cell);
    const double sq[4] = { (cell[0] + 0.5) / N, (cell[1] + 0.5) / N, (cell[2] + 0.5) / N,
      (cell[3] + 0.5) / N };
    for (int x = 0; x < Texels * Texels; ++x)
      for (int c = 0; c < 3; ++c)
        data[3 * (k * Texels * Texels + x) + c] = static_cast<float>(Affine(sq, x, c));
  }
  return sample;
}

// The unit square z = 0 with tcoords over [0, Tiles], normal +z, tangent +x.
vtkSmartPointer<vtkPolyData> Quad()
{
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(0, 0, 0);
  plane->SetPoint1(1, 0, 0);
  plane->SetPoint2(0, 1, 0);
  plane->SetResolution(3, 3);
  plane->Update();
  auto quad = vtkSmartPointer<vtkPolyData>::New();
  quad->DeepCopy(plane->GetOutput());
  vtkDataArray* tcoords = quad->GetPointData()->GetTCoords();
  for (vtkIdType i = 0; i < tcoords->GetNumberOfTuples(); ++i)
  {
    tcoords->SetTuple2(i, Tiles * tcoords->GetComponent(i, 0), Tiles * tcoords->GetComponent(i, 1));
  }
  vtkNew<vtkFloatArray> normals, tangents;
  normals->SetNumberOfComponents(3);
  tangents->SetNumberOfComponents(3);
  for (vtkIdType i = 0; i < quad->GetNumberOfPoints(); ++i)
  {
    normals->InsertNextTuple3(0, 0, 1);
    tangents->InsertNextTuple3(1, 0, 0);
  }
  quad->GetPointData()->SetNormals(normals);
  quad->GetPointData()->SetTangents(tangents);
  return quad;
}

// Texel (i, j) of the texture lies at tcoord ((i + 1/2) / Texels, ...),
// i.e. at the quad point tcoord / Tiles.
void TexelPoint(int i, int j, double q[3])
{
  q[0] = (i + 0.5) / Texels / Tiles;
  q[1] = (j + 0.5) / Texels / Tiles;
  q[2] = 0.0;
}

// The 8-bit texture (alpha: covered) and its radiance, for one surface.
struct Texture
{
  std::vector<unsigned char> RGBA;
  std::vector<float> Radiance;
  double Covered() const
  {
    size_t count = 0;
    for (size_t t = 3; t < this->RGBA.size(); t += 4)
    {
      count += this->RGBA[t] == 255 ? 1 : 0;
    }
    return 4.0 * count / this->RGBA.size();
  }
  double Lit() const
  {
    size_t count = 0;
    for (size_t t = 0; t < this->Radiance.size(); t += 3)
    {
      count += this->Radiance[t] > 0.0f ? 1 : 0;
    }
    return 3.0 * count / this->Radiance.size();
  }
};

Texture Render(vtkBTFSoftwareRenderer* renderer, vtkPolyData* surface)
{
  renderer->SetInputData(surface);
  renderer->SetOutputScalarType(VTK_UNSIGNED_CHAR);
  renderer->Update();
  vtkImageData* image = renderer->GetOutput();
  auto* rgba = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
  auto* radiance = vtkFloatArray::SafeDownCast(image->GetPointData()->GetArray("Radiance"));
  Texture texture;
  if (rgba && radiance)
  {
    texture.RGBA.assign(rgba->GetPointer(0), rgba->GetPointer(0) + rgba->GetNumberOfValues());
    texture.Radiance.assign(
      radiance->GetPointer(0), radiance->GetPointer(0) + radiance->GetNumberOfValues());
  }
  return texture;
}

// Progress events of one execution; sets AbortExecute once the progress
// reaches AbortAt.
struct ProgressLog
{
  std::vector<double> Values;
  double AbortAt = 2.0;

  static void Record(vtkObject* caller, unsigned long, void* client, void*)
  {
    auto* log = static_cast<ProgressLog*>(client);
    auto* algorithm = static_cast<vtkAlgorithm*>(caller);
    log->Values.push_back(algorithm->GetProgress());
    if (algorithm->GetProgress() >= log->AbortAt)
    {
      algorithm->AbortExecuteOn();
    }
  }
};

// Updating the renderer on (surface, btf) fails with an error containing
// expected (the renderer's other inputs as they are).
bool Refuses(
  vtkBTFSoftwareRenderer* renderer, vtkPolyData* surface, vtkDataObject* btf, const char* expected)
{
  renderer->SetInputData(surface);
  renderer->SetBTFData(btf);
  return btftest::FailsWith(renderer, expected);
}

// 9. Non-finite input is refused with an error that names where it is: a
//    sample value, a model's geometry map or PAF value, the camera, a light,
//    the Exposure or a surface array; finite inputs whose radiance is beyond
//    float are refused too. (Before, a NaN reached the radiance, or a NaN
//    light or camera left the texture black, with success.)
bool RefusesNonFinite(vtkImageData* sample, vtkDataObject* model, vtkPolyData* quad,
  vtkCamera* camera, vtkLightCollection* lights)
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  vtkNew<vtkBTFSoftwareRenderer> renderer;
  renderer->SetCamera(camera);
  renderer->SetLights(lights);
  bool ok = true;

  vtkNew<vtkImageData> badSample;
  badSample->DeepCopy(sample);
  vtkBTFSample::GetBTFArray(badSample)->SetComponent(5 * Texels * Texels + 1 + 2 * Texels, 1, nan);
  ok &= Refuses(
    renderer, quad, badSample, "non-finite value (nan) at texel (1, 2), image 5, channel 1");

  vtkNew<vtkBTFModel> badMaps, badPAFs;
  badMaps->DeepCopy(model);
  const int terms = badMaps->GetNumberOfTerms();
  badMaps->GetGeometryMaps(1)->SetComponent(2 + 3 * Texels, 1, nan);
  ok &= Refuses(renderer, quad, badMaps,
    "the model's geometry maps of channel 1 have a non-finite value (nan) at texel (2, 3), term 1");
  badPAFs->DeepCopy(model);
  badPAFs->GetPAFs(2)->SetComponent(7, terms - 1, -inf);
  ok &= Refuses(renderer, quad, badPAFs,
    "the model's PAFs of channel 2 have a non-finite value (-inf) at image 7, term ");

  vtkNew<vtkPolyData> badNormals;
  badNormals->DeepCopy(quad);
  badNormals->GetPointData()->GetNormals()->SetComponent(3, 2, nan);
  ok &= Refuses(
    renderer, badNormals, sample, "the surface's Normals have a non-finite value (nan) at point 3");

  renderer->SetExposure(inf);
  ok &= Refuses(renderer, quad, sample, "Exposure (inf) is not finite");
  renderer->SetExposure(1.0);

  vtkLight* light = vtkLight::SafeDownCast(lights->GetItemAsObject(0));
  const double intensity = light->GetIntensity();
  light->SetIntensity(nan);
  ok &= Refuses(renderer, quad, sample, "light 0 of the collection has a non-finite intensity");
  light->SetIntensity(intensity);
  double position[3];
  light->GetPosition(position);
  light->SetPosition(position[0], nan, position[2]);
  ok &= Refuses(renderer, quad, sample, "light 0 of the collection has a non-finite position");
  light->SetPosition(position);

  double eye[3];
  camera->GetPosition(eye);
  camera->SetPosition(eye[0], eye[1], inf);
  ok &= Refuses(renderer, quad, sample, "the camera's position");
  camera->SetPosition(eye);

  // Finite values whose radiance is not: 3e38 (a float) times intensity 10.
  vtkNew<vtkImageData> bright;
  bright->DeepCopy(sample);
  vtkBTFSample::GetBTFArray(bright)->FillValue(3e38f);
  light->SetIntensity(10.0);
  ok &= Refuses(renderer, quad, bright, "the radiance of texel (");
  light->SetIntensity(intensity);

  // And the renderer still works on the good inputs.
  renderer->SetInputData(quad);
  renderer->SetBTFData(sample);
  ok &= btftest::Run(renderer);
  if (!ok)
  {
    std::cerr << "non-finite input was not refused as it should be\n";
  }
  return ok;
}

// 10. A texture beyond 2^26 texels is refused with its size and the limit,
//     computed without int overflow: 5000^2 tiles of 4^2 texels are 20000^2
//     texels; 2^30 tiles made 2^32 texels a side, which wrapped to a 0 x 0
//     texture and success; 2^70 tiles overflow any integer.
bool RefusesLargeTextures(
  vtkImageData* sample, vtkPolyData* quad, vtkCamera* camera, vtkLightCollection* lights)
{
  vtkNew<vtkBTFSoftwareRenderer> renderer;
  renderer->SetCamera(camera);
  renderer->SetLights(lights);
  bool ok = true;
  const std::pair<double, const char*> cases[] = { { 5000.0, "5000" },
    { 1073741824.0, "1073741824" }, { std::ldexp(1.0, 70), "1.18059162071741e+21" } };
  for (const auto& tiles : cases)
  {
    vtkNew<vtkPolyData> large;
    large->DeepCopy(quad);
    vtkDataArray* tcoords = large->GetPointData()->GetTCoords();
    const double scale = tiles.first / Tiles;
    for (vtkIdType i = 0; i < tcoords->GetNumberOfTuples(); ++i)
    {
      tcoords->SetTuple2(
        i, scale * tcoords->GetComponent(i, 0), scale * tcoords->GetComponent(i, 1));
    }
    const std::string expected = std::string("(") + tiles.second + " x " + tiles.second +
      " tiles of 4 x 4 texels: the extent of the texture coordinates), over the limit of "
      "67108864 (2^26) texels";
    ok &= Refuses(renderer, large, sample, expected.c_str());
  }
  if (!ok)
  {
    std::cerr << "a texture beyond 2^26 texels was not refused as it should be\n";
  }
  return ok;
}

bool InsideCentres(const double sq[4])
{
  for (int d = 0; d < 4; ++d)
  {
    if (sq[d] < 0.5 / N + 1e-9 || sq[d] > 1.0 - 0.5 / N - 1e-9)
    {
      return false;
    }
  }
  return true;
}
}

int TestBTFSoftwareRenderer(int, char*[])
{
  bool ok = true;
  auto sample = AffineSample();
  auto quad = Quad();
  vtkNew<vtkCamera> camera;
  camera->SetPosition(0.3, 0.4, 1.5);
  camera->SetFocalPoint(0.5, 0.5, 0.0);
  vtkNew<vtkLight> light;
  light->SetLightTypeToSceneLight();
  light->SetPosition(0.6, -0.3, 1.0);
  light->SetFocalPoint(0, 0, 0);
  light->SetIntensity(0.8);
  light->SetDiffuseColor(1.0, 0.5, 0.25);
  vtkNew<vtkLightCollection> lights;
  lights->AddItem(light);

  vtkNew<vtkBTFSoftwareRenderer> renderer;
  renderer->SetInputData(quad);
  renderer->SetBTFData(sample);
  renderer->SetCamera(camera);
  renderer->SetLights(lights);
  renderer->Update();
  vtkImageData* texture = renderer->GetOutput();
  int dims[3];
  texture->GetDimensions(dims);
  if (dims[0] != Texels * Tiles || dims[1] != Texels * Tiles)
  {
    std::cerr << "texture is " << dims[0] << " x " << dims[1] << "\n";
    return EXIT_FAILURE;
  }

  // 1. Each texel is the affine BTF at the exact directions (multilinear
  //    interpolation reproduces an affine function inside the cell centres).
  // A copy: the output's arrays are replaced when the renderer re-executes.
  vtkNew<vtkFloatArray> radiance;
  radiance->DeepCopy(texture->GetPointData()->GetArray("Radiance"));
  double lightDirection[3] = { 0.6, -0.3, 1.0 };
  vtkMath::Normalize(lightDirection);
  int checked = 0;
  for (int j = 0; j < dims[1]; ++j)
  {
    for (int i = 0; i < dims[0]; ++i)
    {
      double q[3], v[3];
      TexelPoint(i, j, q);
      for (int c = 0; c < 3; ++c)
      {
        v[c] = camera->GetPosition()[c] - q[c];
      }
      double sq[4];
      vtkBTFConcentricMap::DirectionToSquare(v, sq);
      vtkBTFConcentricMap::DirectionToSquare(lightDirection, sq + 2);
      if (!InsideCentres(sq))
      {
        continue;
      }
      ++checked;
      const int x = (i % Texels) + Texels * (j % Texels);
      for (int c = 0; c < 3; ++c)
      {
        const double expected = 0.8 * light->GetDiffuseColor()[c] * Affine(sq, x, c);
        const double got = radiance->GetComponent(i + dims[0] * j, c);
        if (!(std::abs(got - expected) < 1e-5))
        {
          std::cerr << "texel (" << i << ", " << j << ") channel " << c << " is " << got
                    << ", expected " << expected << "\n";
          ok = false;
        }
      }
    }
  }
  if (checked < dims[0] * dims[1] / 2)
  {
    std::cerr << "only " << checked << " texels could be checked\n";
    ok = false;
  }

  // 2. A model of full rank renders as the sample does.
  vtkNew<vtkBTFFactorize> factorize;
  factorize->SetInputData(sample);
  factorize->SetMethodToExact();
  factorize->SetNumberOfTerms(16);
  factorize->Update();
  vtkNew<vtkBTFSoftwareRenderer> fromModel;
  fromModel->SetInputData(quad);
  fromModel->SetBTFConnection(factorize->GetOutputPort());
  fromModel->SetCamera(camera);
  fromModel->SetLights(lights);
  fromModel->Update();
  auto* modelRadiance =
    vtkFloatArray::SafeDownCast(fromModel->GetOutput()->GetPointData()->GetArray("Radiance"));
  for (vtkIdType t = 0; t < 3 * dims[0] * dims[1]; ++t)
  {
    if (std::abs(modelRadiance->GetValue(t) - radiance->GetValue(t)) > 1e-4)
    {
      std::cerr << "model and sample renderings differ at value " << t << ": "
                << modelRadiance->GetValue(t) << " vs " << radiance->GetValue(t) << "\n";
      ok = false;
      break;
    }
  }

  // 3. Two lights give the sum of the single-light renderings.
  vtkNew<vtkLight> second;
  second->SetLightTypeToSceneLight();
  second->SetPositional(true);
  second->SetPosition(0.2, 0.9, 0.7);
  second->SetIntensity(0.5);
  lights->AddItem(second);
  renderer->Modified();
  renderer->Update();
  vtkNew<vtkFloatArray> both;
  both->DeepCopy(renderer->GetOutput()->GetPointData()->GetArray("Radiance"));
  light->SetSwitch(false);
  renderer->Update();
  auto* secondOnly =
    vtkFloatArray::SafeDownCast(renderer->GetOutput()->GetPointData()->GetArray("Radiance"));
  for (vtkIdType t = 0; t < 3 * dims[0] * dims[1]; ++t)
  {
    if (std::abs(both->GetValue(t) - secondOnly->GetValue(t) - radiance->GetValue(t)) > 1e-5)
    {
      std::cerr << "two lights are not the sum of one and the other at " << t << "\n";
      ok = false;
      break;
    }
  }
  light->SetSwitch(true);
  lights->RemoveItem(second);

  // 4. Grazing and below the horizon: finite, and nothing from below.
  for (double elevation : { 1e-4, 0.0, -0.2 })
  {
    light->SetPosition(1.0, 0.2, elevation);
    renderer->Modified();
    renderer->Update();
    auto* values =
      vtkFloatArray::SafeDownCast(renderer->GetOutput()->GetPointData()->GetArray("Radiance"));
    for (vtkIdType t = 0; t < values->GetNumberOfValues(); ++t)
    {
      const float value = values->GetValue(t);
      if (!std::isfinite(value) || (elevation <= 0.0 && value != 0.0))
      {
        std::cerr << "light at elevation " << elevation << ": value " << value << "\n";
        ok = false;
        break;
      }
    }
  }
  light->SetPosition(0.6, -0.3, 1.0);
  camera->SetPosition(0.5, 0.5, -2.0);
  renderer->Update();
  auto* behind =
    vtkFloatArray::SafeDownCast(renderer->GetOutput()->GetPointData()->GetArray("Radiance"));
  for (vtkIdType t = 0; t < behind->GetNumberOfValues(); ++t)
  {
    if (behind->GetValue(t) != 0.0f)
    {
      std::cerr << "the surface seen from behind is not black\n";
      ok = false;
      break;
    }
  }

  // 5. Nearest: each texel is the sample value of the grid cell that holds
  //    the exact directions (the affine BTF at that cell's centre).
  camera->SetPosition(0.3, 0.4, 1.5);
  light->SetIntensity(1.0);
  light->SetDiffuseColor(1, 1, 1);
  renderer->InterpolateOff();
  renderer->Update();
  auto* nearest =
    vtkFloatArray::SafeDownCast(renderer->GetOutput()->GetPointData()->GetArray("Radiance"));
  for (int j = 0; j < dims[1]; ++j)
  {
    for (int i = 0; i < dims[0]; ++i)
    {
      double q[3], v[3];
      TexelPoint(i, j, q);
      for (int c = 0; c < 3; ++c)
      {
        v[c] = camera->GetPosition()[c] - q[c];
      }
      double sq[4], centre[4];
      vtkBTFConcentricMap::DirectionToSquare(v, sq);
      vtkBTFConcentricMap::DirectionToSquare(lightDirection, sq + 2);
      for (int d = 0; d < 4; ++d)
      {
        centre[d] = (std::min(N - 1, static_cast<int>(sq[d] * N)) + 0.5) / N;
      }
      const int x = (i % Texels) + Texels * (j % Texels);
      for (int c = 0; c < 3; ++c)
      {
        const double expected = Affine(centre, x, c);
        const double got = nearest->GetComponent(i + dims[0] * j, c);
        if (!(std::abs(got - expected) < 1e-5))
        {
          std::cerr << "nearest: texel (" << i << ", " << j << ") channel " << c << " is " << got
                    << ", expected " << expected << "\n";
          ok = false;
          i = dims[0];
          j = dims[1];
          break;
        }
      }
    }
  }
  renderer->InterpolateOn();

  // 6. A default vtkParametricTorus (JoinU and JoinV on) renders as the same
  //    torus with its seams unjoined: the same points and tcoords, plus
  //    triangles of zero area joining u = 1 (v = 1) to u = 0 (v = 0), which
  //    span the texture in tcoord space; drawn as the others, they left most
  //    of it with the frames of the seam (lit 11% vs 40%).
  camera->SetPosition(0.5, -3.6, 3.4);
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  light->SetPosition(-0.6, -0.4, 1.0);
  vtkNew<vtkParametricTorus> joined, unjoined;
  unjoined->JoinUOff();
  unjoined->JoinVOff();
  const int rows = 8 * Texels; // 8 tiles each way
  const Texture torus[2] = { Render(renderer, btfmapper::Surface(joined, 32, 8.0)),
    Render(renderer, btfmapper::Surface(unjoined, 32, 8.0)) };
  std::cout << "torus: joined " << 100.0 * torus[0].Covered() << "% covered, "
            << 100.0 * torus[0].Lit() << "% lit; unjoined " << 100.0 * torus[1].Covered()
            << "% covered, " << 100.0 * torus[1].Lit() << "% lit\n";
  if (torus[0].RGBA.size() != static_cast<size_t>(4 * rows * rows) ||
    torus[0].RGBA.size() != torus[1].RGBA.size() || torus[1].Covered() != 1.0 ||
    !(torus[1].Lit() > 0.3))
  {
    std::cerr << "the unjoined torus does not give a covered, lit 8 x 8 tile texture\n";
    ok = false;
  }
  else
  {
    size_t differ = 0;
    for (size_t t = 0; t < torus[0].Radiance.size(); ++t)
    {
      differ += std::abs(torus[0].Radiance[t] - torus[1].Radiance[t]) > 1e-6f ? 1 : 0;
    }
    if (differ || torus[0].RGBA != torus[1].RGBA)
    {
      std::cerr << "the joined torus differs from the unjoined one in " << differ << " values\n";
      ok = false;
    }
  }

  // 7. An ellipsoid's pole rows collapse: half of their triangles have zero
  //    area and are the only ones over some texels, which they still fill.
  vtkNew<vtkParametricEllipsoid> ellipsoid;
  const Texture pole = Render(renderer, btfmapper::Surface(ellipsoid, 32, 16.0));
  if (pole.Covered() != 1.0)
  {
    std::cerr << "the ellipsoid covers " << 100.0 * pole.Covered() << "% of its texture\n";
    ok = false;
  }

  // 8. Progress row by row. On one thread (the Sequential backend): exactly
  //    0, 1/32, 2/32, ..., 1, the executive's 0 first and its 1 last; set
  //    AbortExecute at 1/2: the events end there and the output is empty;
  //    the next run is whole again. On the default backend's threads (only
  //    the calling thread reports, the rows the others did included): a
  //    growing sequence of multiples of 1/32 that ends at 1, the same texture.
  auto surface = btfmapper::Surface(unjoined, 32, 8.0);
  auto run = [&](double abortAt, ProgressLog& log)
  {
    log.AbortAt = abortAt;
    vtkNew<vtkCallbackCommand> progress;
    progress->SetCallback(ProgressLog::Record);
    progress->SetClientData(&log);
    const unsigned long tag = renderer->AddObserver(vtkCommand::ProgressEvent, progress);
    renderer->Modified();
    const Texture texture = Render(renderer, surface);
    renderer->RemoveObserver(tag);
    return texture;
  };
  const std::string backend = vtkSMPTools::GetBackend();
  if (!vtkSMPTools::SetBackend("Sequential"))
  {
    std::cerr << "no Sequential vtkSMPTools backend\n";
    return EXIT_FAILURE;
  }
  // The executive's 0, each row, and (not after an abort) the executive's 1.
  std::vector<double> expectedWhole = { 0.0 }, expectedHalf;
  for (int k = 1; k <= rows; ++k)
  {
    expectedWhole.push_back(static_cast<double>(k) / rows);
  }
  expectedHalf.assign(expectedWhole.begin(), expectedWhole.begin() + rows / 2 + 1);
  expectedWhole.push_back(1.0);
  ProgressLog whole, half;
  const Texture wholeTexture = run(2.0, whole);
  const Texture halfTexture = run(0.5, half);
  vtkSMPTools::SetBackend(backend.c_str());
  if (whole.Values != expectedWhole || wholeTexture.Radiance != torus[1].Radiance)
  {
    std::cerr << "one thread: " << whole.Values.size() << " progress events for " << rows
              << " rows, or another texture\n";
    ok = false;
  }
  if (half.Values != expectedHalf || !halfTexture.RGBA.empty() ||
    renderer->GetOutput()->GetNumberOfPoints() != 0)
  {
    std::cerr << "abort at 1/2: " << half.Values.size() << " progress events (last "
              << half.Values.back() << "), " << halfTexture.RGBA.size() / 4 << " texels out\n";
    ok = false;
  }
  ProgressLog threads;
  const Texture threadsTexture = run(2.0, threads);
  bool rowsOnly = true;
  for (size_t e = 0; e < threads.Values.size(); ++e)
  {
    const double v = threads.Values[e];
    rowsOnly &=
      std::abs(v * rows - std::round(v * rows)) < 1e-9 && (e == 0 || v >= threads.Values[e - 1]);
  }
  std::cout << "progress: one thread " << whole.Values.size() << " events, aborted at 1/2 after "
            << half.Values.size() << "; " << vtkSMPTools::GetEstimatedNumberOfThreads()
            << " threads (" << backend << ") " << threads.Values.size() << " events\n";
  if (!rowsOnly || threads.Values.back() != 1.0 || threadsTexture.Radiance != torus[1].Radiance)
  {
    std::cerr << backend << ": progress is not a growing sequence of rows up to 1, or the "
              << "texture differs\n";
    ok = false;
  }

  ok &= RefusesNonFinite(sample, factorize->GetOutput(), quad, camera, lights);
  ok &= RefusesLargeTextures(sample, quad, camera, lights);
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
