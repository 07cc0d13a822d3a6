// Benchmark of vtkBTFPolyDataMapper (paper 4.3, Table 3 and Fig. 13):
// frames per second at 800 x 600 offscreen, many frames after a warm-up,
// the camera orbiting one degree per frame, against baselines measured on
// the same mesh and window in the same run:
// - a plain textured vtkPolyDataMapper (one RGBA texture, VTK's lighting);
// - vtkBTFSoftwareRenderer (paper 4.1): the intermediate texture recomputed
//   for every frame, then drawn as the plain textured mapper does.
// Sweeps: the paper's Table 3 mesh sizes (about 1,100 to 48,000 vertices,
// plus about 250,000) at N = 5; N = 1 ... 40 at about 20,000 triangles; the
// three Omega^-1 modes and the three texture formats at N = 12.
//
// With Mesa's llvmpipe (no GPU) every figure is a CPU figure: the shaders
// run on the CPU cores, so ratios matter, not absolute frame rates.
//
// Usage: vtkBTFBenchmarkMapper [output folder] [--quick]
// Writes <output folder>/mapper.json and mapper.png (default:
// build/benchmarks). Renders in windows of vtkBTFOffscreenWindow: without
// an X server where EGL works, else through X (xvfb-run).
#include "vtkActor.h"
#include "vtkAxis.h"
#include "vtkBTFFactorize.h"
#include "vtkBTFHeightFieldSource.h"
#include "vtkBTFModel.h"
#include "vtkBTFOffscreenWindow.h"
#include "vtkBTFPolyDataMapper.h"
#include "vtkBTFQuantize.h"
#include "vtkBTFSoftwareRenderer.h"
#include "vtkBTFSurfaceFrames.h"
#include "vtkCamera.h"
#include "vtkChart.h"
#include "vtkChartMatrix.h"
#include "vtkChartXY.h"
#include "vtkContextScene.h"
#include "vtkContextView.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkParametricFunctionSource.h"
#include "vtkParametricTorus.h"
#include "vtkPen.h"
#include "vtkPlot.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkTable.h"
#include "vtkTextProperty.h"
#include "vtkTexture.h"
#include "vtkVector.h"
#include "vtkWindowToImageFilter.h"

#include <sys/stat.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace
{
constexpr int Width = 800, Height = 600;
constexpr double Tiling = 4.0;

std::string Quote(const std::string& s)
{
  std::string out = "\"";
  for (char c : s)
  {
    if (c == '"' || c == '\\')
    {
      out += '\\';
    }
    out += (c == '\n' || c == '\t') ? ' ' : c;
  }
  return out + "\"";
}

// A torus of about resolution^2 vertices (seams unjoined) with BTF frames.
vtkSmartPointer<vtkPolyData> Torus(int resolution)
{
  vtkNew<vtkParametricTorus> torus;
  torus->SetRingRadius(1.0);
  torus->SetCrossSectionRadius(0.45);
  torus->JoinUOff();
  torus->JoinVOff();
  vtkNew<vtkParametricFunctionSource> source;
  source->SetParametricFunction(torus);
  source->SetUResolution(resolution);
  source->SetVResolution(resolution);
  source->GenerateTextureCoordinatesOn();
  vtkNew<vtkBTFSurfaceFrames> frames;
  frames->SetInputConnection(source->GetOutputPort());
  frames->SetTilingFactor(Tiling);
  frames->Update();
  auto surface = vtkSmartPointer<vtkPolyData>::New();
  surface->DeepCopy(frames->GetOutput());
  return surface;
}

// The same surface with tcoords over [0, 1] for one texture of all tiles.
vtkSmartPointer<vtkPolyData> Rescaled(vtkPolyData* surface)
{
  auto rescaled = vtkSmartPointer<vtkPolyData>::New();
  rescaled->ShallowCopy(surface);
  vtkNew<vtkFloatArray> tcoords;
  tcoords->DeepCopy(surface->GetPointData()->GetTCoords());
  for (vtkIdType i = 0; i < tcoords->GetNumberOfTuples(); ++i)
  {
    tcoords->SetTuple2(
      i, tcoords->GetComponent(i, 0) / Tiling, tcoords->GetComponent(i, 1) / Tiling);
  }
  tcoords->SetName("TCoords");
  rescaled->GetPointData()->SetTCoords(tcoords);
  return rescaled;
}

struct Timing
{
  double Milliseconds = 0.0; // per frame
  int Frames = 0;
  double FramesPerSecond() const { return 1000.0 / this->Milliseconds; }
};

// Milliseconds per frame over `frames` frames after `warmup`, the camera
// orbiting a degree per frame; perFrame runs before each render (inside
// the timing).
Timing Measure(vtkRenderWindow* window, vtkCamera* camera, int warmup, int frames,
  const std::function<void()>& perFrame = nullptr)
{
  auto frame = [&]()
  {
    camera->Azimuth(1.0);
    if (perFrame)
    {
      perFrame();
    }
    window->Render();
    window->WaitForCompletion();
  };
  for (int i = 0; i < warmup; ++i)
  {
    frame();
  }
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < frames; ++i)
  {
    frame();
  }
  const std::chrono::duration<double, std::milli> elapsed =
    std::chrono::steady_clock::now() - start;
  Timing timing;
  timing.Milliseconds = elapsed.count() / frames;
  timing.Frames = frames;
  return timing;
}

std::string Figure(const std::string& name, const Timing& value, const std::string& baselineName,
  const Timing& baseline, const std::string& note = "")
{
  std::ostringstream o;
  o << std::setprecision(6) << "{\"name\": " << Quote(name) << ", \"value\": " << value.Milliseconds
    << ", \"unit\": \"ms/frame\", \"fps\": " << value.FramesPerSecond()
    << ", \"frames\": " << value.Frames << ", \"baseline\": {\"name\": " << Quote(baselineName)
    << ", \"value\": " << baseline.Milliseconds
    << ", \"unit\": \"ms/frame\", \"fps\": " << baseline.FramesPerSecond()
    << ", \"frames\": " << baseline.Frames
    << "}, \"ratio\": " << value.Milliseconds / baseline.Milliseconds
    << ", \"note\": " << Quote(note) << "}";
  return o.str();
}

size_t CoveredPixels(vtkRenderWindow* window)
{
  window->Render();
  std::vector<float> depth(static_cast<size_t>(Width) * Height);
  window->GetZbufferData(0, 0, Width - 1, Height - 1, depth.data());
  return static_cast<size_t>(
    std::count_if(depth.begin(), depth.end(), [](float z) { return z < 1.0f; }));
}

std::string RendererString(vtkRenderWindow* window)
{
  const std::string report = window->ReportCapabilities();
  const std::string key = "OpenGL renderer string:";
  const size_t at = report.find(key);
  if (at == std::string::npos)
  {
    return "unknown";
  }
  const size_t end = report.find('\n', at);
  std::string value = report.substr(at + key.size(), end - at - key.size());
  value.erase(0, value.find_first_not_of(' '));
  return value;
}

// A line chart of columns x -> ys into matrix cell (i, 0).
void Chart(vtkChartMatrix* matrix, int i, const char* title, const char* xTitle, bool logX,
  const std::vector<double>& x, const std::vector<std::pair<std::string, std::vector<double>>>& ys)
{
  vtkChart* chart = matrix->GetChart(vtkVector2i(i, 0));
  vtkNew<vtkTable> table;
  vtkNew<vtkDoubleArray> column;
  column->SetName(xTitle);
  for (double v : x)
  {
    column->InsertNextValue(v);
  }
  table->AddColumn(column);
  const unsigned char colours[4][3] = { { 200, 40, 40 }, { 40, 90, 200 }, { 40, 150, 60 },
    { 120, 120, 120 } };
  for (size_t k = 0; k < ys.size(); ++k)
  {
    vtkNew<vtkDoubleArray> values;
    values->SetName(ys[k].first.c_str());
    for (double v : ys[k].second)
    {
      values->InsertNextValue(v);
    }
    table->AddColumn(values);
  }
  for (size_t k = 0; k < ys.size(); ++k)
  {
    vtkPlot* line = chart->AddPlot(vtkChart::LINE);
    line->SetInputData(table, 0, static_cast<vtkIdType>(k + 1));
    line->SetColor(colours[k % 4][0], colours[k % 4][1], colours[k % 4][2], 255);
    line->SetWidth(2.0);
  }
  chart->SetTitle(title);
  chart->SetShowLegend(true);
  chart->GetAxis(vtkAxis::BOTTOM)->SetTitle(xTitle);
  chart->GetAxis(vtkAxis::BOTTOM)->SetLogScale(logX);
  chart->GetAxis(vtkAxis::LEFT)->SetTitle("ms per frame (log)");
  chart->GetAxis(vtkAxis::LEFT)->SetLogScale(true);
}
}

int main(int argc, char* argv[])
{
  std::string folder = VTKBTF_BENCHMARK_OUTPUT;
  bool quick = false;
  for (int i = 1; i < argc; ++i)
  {
    if (std::strcmp(argv[i], "--quick") == 0)
    {
      quick = true;
    }
    else
    {
      folder = argv[i];
    }
  }
  const int warmup = quick ? 1 : 3, frames = quick ? 3 : 12, softwareFrames = quick ? 2 : 4;

  // The model: the paper's "hole", 64^2 texels on a 6^4 grid, 40 terms.
  vtkNew<vtkBTFHeightFieldSource> source;
  source->SetPatternToHole();
  source->SetTextureSize(64, 64);
  source->SetAngularResolution(6, 6, 6, 6);
  source->SetRaysPerTexel(1);
  vtkNew<vtkBTFFactorize> factorize;
  factorize->SetInputConnection(source->GetOutputPort());
  factorize->SetNumberOfTerms(40);
  factorize->Update();
  vtkNew<vtkBTFModel> model;
  model->DeepCopy(factorize->GetOutput());
  std::cout << "model: " << model->GetWidth() << " x " << model->GetHeight() << " texels, "
            << model->GetNumberOfImages() << " images, " << model->GetNumberOfTerms() << " terms x "
            << model->GetNumberOfChannels() << " channels" << std::endl;

  auto window = vtkSmartPointer<vtkRenderWindow>::Take(vtkBTFOffscreenWindow::NewRenderWindow());
  if (!window)
  {
    return EXIT_FAILURE;
  }
  window->SetSize(Width, Height);
  window->SetMultiSamples(0);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.1, 0.1, 0.12);
  renderer->AutomaticLightCreationOff();
  vtkNew<vtkLight> light;
  light->SetLightTypeToSceneLight();
  light->SetPosition(0.4, -0.5, 1.0);
  light->SetFocalPoint(0.0, 0.0, 0.0);
  renderer->AddLight(light);
  window->AddRenderer(renderer);
  vtkCamera* camera = renderer->GetActiveCamera();
  auto resetCamera = [&]()
  {
    camera->SetPosition(0.3, -2.9, 2.4);
    camera->SetFocalPoint(0.0, 0.0, 0.0);
    camera->SetViewUp(0.0, 0.0, 1.0);
    camera->SetViewAngle(40.0);
    renderer->ResetCameraClippingRange();
  };

  vtkNew<vtkBTFPolyDataMapper> mapper;
  mapper->SetModelData(model);
  vtkNew<vtkActor> btfActor;
  btfActor->SetMapper(mapper);
  renderer->AddActor(btfActor);

  // The plain textured baseline: a texture of the same tiles (the software
  // renderer's first frame), VTK's lighting.
  vtkNew<vtkPolyDataMapper> plain;
  vtkNew<vtkTexture> plainTexture;
  plainTexture->InterpolateOn();
  vtkNew<vtkActor> plainActor;
  plainActor->SetMapper(plain);
  plainActor->SetTexture(plainTexture);
  renderer->AddActor(plainActor);

  // The software renderer's per-frame texture.
  vtkNew<vtkBTFSoftwareRenderer> software;
  software->SetBTFData(model);
  software->SetCamera(camera);
  software->SetLights(renderer->GetLights());
  software->SetOutputScalarType(VTK_UNSIGNED_CHAR);
  // Its output is copied into the texture's image every frame (a texture
  // connected to the renderer's port would not know the extent, which is
  // only set when the renderer executes).
  vtkNew<vtkImageData> softwareImage;
  auto updateSoftware = [&]()
  {
    software->Update();
    softwareImage->ShallowCopy(software->GetOutput());
  };
  vtkNew<vtkTexture> softwareTexture;
  softwareTexture->SetInputData(softwareImage);
  softwareTexture->InterpolateOn();
  vtkNew<vtkPolyDataMapper> softwareMapper;
  vtkNew<vtkActor> softwareActor;
  softwareActor->SetMapper(softwareMapper);
  softwareActor->SetTexture(softwareTexture);
  softwareActor->GetProperty()->LightingOff();
  renderer->AddActor(softwareActor);

  auto show = [&](vtkActor* actor)
  {
    btfActor->SetVisibility(actor == btfActor.Get());
    plainActor->SetVisibility(actor == plainActor.Get());
    softwareActor->SetVisibility(actor == softwareActor.Get());
  };
  std::cout << "renderer: " << std::flush;
  show(nullptr);
  window->Render();
  const std::string glRenderer = RendererString(window);
  std::cout << glRenderer << std::endl;

  auto setSurface = [&](vtkPolyData* surface)
  {
    mapper->SetInputData(surface);
    software->SetInputData(surface);
    software->SetNumberOfTerms(5);
    software->Update();
    auto image = vtkSmartPointer<vtkImageData>::New();
    image->DeepCopy(software->GetOutput());
    plainTexture->SetInputData(image);
    auto rescaled = Rescaled(surface);
    plain->SetInputData(rescaled);
    softwareMapper->SetInputData(rescaled);
  };

  std::vector<std::string> figures;
  std::ostringstream meshJson, termsJson, omegaJson, formatJson;

  // 1. Mesh sizes at N = 5.
  const std::vector<int> resolutions =
    quick ? std::vector<int>{ 33, 100 } : std::vector<int>{ 33, 69, 81, 130, 219, 500 };
  std::vector<double> meshVertices, meshBTF, meshPlain, meshSoftware;
  for (size_t r = 0; r < resolutions.size(); ++r)
  {
    auto surface = Torus(resolutions[r]);
    setSurface(surface);
    resetCamera();
    show(btfActor);
    mapper->SetNumberOfTerms(5);
    const size_t covered = CoveredPixels(window);
    const Timing btf = Measure(window, camera, warmup, frames);
    resetCamera();
    show(plainActor);
    const Timing flat = Measure(window, camera, warmup, frames);
    resetCamera();
    show(softwareActor);
    software->SetNumberOfTerms(5);
    const Timing cpu = Measure(window, camera, 1, softwareFrames, updateSoftware);
    const vtkIdType vertices = surface->GetNumberOfPoints();
    const vtkIdType triangles = surface->GetNumberOfPolys();
    std::cout << std::fixed << std::setprecision(2) << vertices << " vertices, " << triangles
              << " triangles, " << covered << " pixels: BTF mapper " << btf.Milliseconds << " ms ("
              << btf.FramesPerSecond() << " fps), plain " << flat.Milliseconds << " ms, software "
              << cpu.Milliseconds << " ms" << std::endl;
    meshVertices.push_back(static_cast<double>(vertices));
    meshBTF.push_back(btf.Milliseconds);
    meshPlain.push_back(flat.Milliseconds);
    meshSoftware.push_back(cpu.Milliseconds);
    meshJson << (r ? ",\n" : "") << "    {\"vertices\": " << vertices
             << ", \"triangles\": " << triangles << ", \"covered_pixels\": " << covered
             << ", \"terms\": 5, \"against_plain\": "
             << Figure("BTF mapper", btf, "plain textured vtkPolyDataMapper", flat)
             << ", \"against_software\": "
             << Figure("BTF mapper", btf, "vtkBTFSoftwareRenderer + textured mapper", cpu,
                  "ratio < 1: the mapper is 1 / ratio times faster")
             << "}";
  }

  // 2. N = 1 ... 40 at about 20,000 triangles, the software renderer at a
  //    few N, and the targets at N = 12.
  auto surface = Torus(100);
  setSurface(surface);
  resetCamera();
  show(plainActor);
  const Timing flat = Measure(window, camera, warmup, frames);
  std::vector<double> termsN, termsBTF, termsPlain, termsSoftwareN, termsSoftware;
  Timing at12, software12;
  show(btfActor);
  // The quick sweep keeps N = 12, where the targets are measured.
  const std::vector<int> sweep = quick ? std::vector<int>{ 1, 12, 26, 40 }
                                       : []
  {
    std::vector<int> all;
    for (int n = 1; n <= 40; ++n)
    {
      all.push_back(n);
    }
    return all;
  }();
  for (int n : sweep)
  {
    resetCamera();
    mapper->SetNumberOfTerms(n);
    const Timing btf = Measure(window, camera, warmup, frames);
    std::cout << "N = " << n << ": " << btf.Milliseconds << " ms (" << btf.FramesPerSecond()
              << " fps), " << btf.Milliseconds / flat.Milliseconds << " x plain" << std::endl;
    termsN.push_back(n);
    termsBTF.push_back(btf.Milliseconds);
    termsPlain.push_back(flat.Milliseconds);
    termsJson << (n > 1 ? ",\n" : "") << "    {\"terms\": " << n << ", \"against_plain\": "
              << Figure("BTF mapper", btf, "plain textured vtkPolyDataMapper", flat) << "}";
    if (n == 12)
    {
      at12 = btf;
    }
  }
  show(softwareActor);
  for (int n : { 1, 5, 12, 40 })
  {
    resetCamera();
    software->SetNumberOfTerms(n);
    const Timing cpu = Measure(window, camera, 1, softwareFrames, updateSoftware);
    std::cout << "software renderer, N = " << n << ": " << cpu.Milliseconds << " ms ("
              << cpu.FramesPerSecond() << " fps)" << std::endl;
    termsSoftwareN.push_back(n);
    termsSoftware.push_back(cpu.Milliseconds);
    if (n == 12)
    {
      software12 = cpu;
    }
  }
  figures.push_back(Figure(
    "BTF mapper at N = 12", at12, "plain textured vtkPolyDataMapper", flat, "target: ratio <= 4"));
  figures.push_back(Figure("BTF mapper at N = 12", at12, "vtkBTFSoftwareRenderer at N = 12",
    software12, "target: ratio <= 1/20 (20 x faster)"));
  const bool withinFour = at12.Milliseconds <= 4.0 * flat.Milliseconds;
  const bool twentyTimes = 20.0 * at12.Milliseconds <= software12.Milliseconds;

  // 3. Omega^-1 modes and texture formats at N = 12.
  show(btfActor);
  mapper->SetNumberOfTerms(12);
  Timing analytic;
  const char* modes[3] = { "analytic", "lookup (x, y)", "lookup disk" };
  for (int mode = 0; mode < 3; ++mode)
  {
    resetCamera();
    mapper->SetInverseOmega(mode);
    const Timing t = Measure(window, camera, warmup, frames);
    if (mode == 0)
    {
      analytic = t;
    }
    std::cout << "Omega^-1 " << modes[mode] << ": " << t.Milliseconds << " ms" << std::endl;
    omegaJson << (mode ? ",\n" : "") << "    "
              << Figure(std::string("BTF mapper, Omega^-1 ") + modes[mode], t,
                   "BTF mapper, Omega^-1 analytic", analytic,
                   "error: TestBTFPolyDataMapperInverseOmega (disk table < 1e-3 everywhere, "
                   "(x, y) table 0.012 near the equator, 256^2 texels)");
  }
  mapper->SetInverseOmegaToAnalytic();
  Timing float32;
  const int quantizations[3] = { vtkBTFModel::Float32, vtkBTFModel::Float16, vtkBTFModel::Int8 };
  for (int q = 0; q < 3; ++q)
  {
    vtkNew<vtkBTFQuantize> quantize;
    quantize->SetInputData(model);
    quantize->SetQuantization(quantizations[q]);
    quantize->Update();
    vtkNew<vtkBTFModel> quantized;
    quantized->DeepCopy(quantize->GetOutput());
    mapper->SetModelData(quantized);
    resetCamera();
    const Timing t = Measure(window, camera, warmup, frames);
    if (q == 0)
    {
      float32 = t;
    }
    std::cout << "format " << mapper->GetTextureFormat() << ": " << t.Milliseconds << " ms"
              << std::endl;
    formatJson << (q ? ",\n" : "") << "    "
               << Figure(std::string("BTF mapper, ") + mapper->GetTextureFormat(), t,
                    "BTF mapper, RGBA32F", float32);
  }
  mapper->SetModelData(model);

  // The plot.
  vtkNew<vtkContextView> view;
  view->SetRenderWindow(
    vtkSmartPointer<vtkRenderWindow>::Take(vtkBTFOffscreenWindow::NewRenderWindow()));
  view->GetRenderWindow()->SetSize(1200, 480);
  view->GetRenderer()->SetBackground(1, 1, 1);
  vtkNew<vtkChartMatrix> matrix;
  matrix->SetSize(vtkVector2i(2, 1));
  matrix->SetGutter(vtkVector2f(70.0, 60.0));
  view->GetScene()->AddItem(matrix);
  Chart(matrix, 0, "Frame time vs mesh size (N = 5)", "vertices", true, meshVertices,
    { { "BTF mapper", meshBTF }, { "plain textured", meshPlain },
      { "software renderer", meshSoftware } });
  std::vector<double> softwareLine(termsN.size());
  for (size_t i = 0; i < termsN.size(); ++i)
  {
    // piecewise-linear through the measured N
    const double n = termsN[i];
    size_t k = 0;
    while (k + 2 < termsSoftwareN.size() && termsSoftwareN[k + 1] < n)
    {
      ++k;
    }
    const double t = (n - termsSoftwareN[k]) / (termsSoftwareN[k + 1] - termsSoftwareN[k]);
    softwareLine[i] = termsSoftware[k] +
      std::max(0.0, std::min(1.0, t)) * (termsSoftware[k + 1] - termsSoftware[k]);
  }
  Chart(matrix, 1, "Frame time vs N (about 20,000 triangles)", "terms N", false, termsN,
    { { "BTF mapper", termsBTF }, { "plain textured", termsPlain },
      { "software renderer (measured at 1, 5, 12, 40)", softwareLine } });
  view->GetRenderWindow()->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(view->GetRenderWindow());
  grab->Update();

  mkdir(folder.c_str(), 0755);
  vtkNew<vtkPNGWriter> png;
  png->SetInputConnection(grab->GetOutputPort());
  png->SetFileName((folder + "/mapper.png").c_str());
  png->Write();

  const std::string path = folder + "/mapper.json";
  std::ofstream out(path);
  out << std::setprecision(6) << "{\n  \"benchmark\": \"mapper\",\n  \"command\": "
      << Quote(std::string("vtkBTFBenchmarkMapper ") + folder + (quick ? " --quick" : ""))
      << ",\n  \"machine\": {\"opengl_renderer\": " << Quote(glRenderer)
      << ", \"window\": " << Quote(window->GetClassName()) << ", \"note\": "
      << Quote(glRenderer.find("llvmpipe") != std::string::npos
             ? "Mesa llvmpipe: no GPU, the shaders run on the CPU; every figure is a CPU "
               "figure, compare the ratios"
             : "hardware OpenGL")
      << "},\n  \"window\": [" << Width << ", " << Height
      << "],\n  \"frames\": {\"warmup\": " << warmup << ", \"measured\": " << frames
      << ", \"software_measured\": " << softwareFrames
      << ", \"camera\": \"orbits 1 degree per frame\"},\n  \"model\": {\"pattern\": \"hole\", "
      << "\"texels\": [64, 64], \"grid\": [6, 6, 6, 6], \"terms\": " << model->GetNumberOfTerms()
      << ", \"channels\": " << model->GetNumberOfChannels()
      << "},\n  \"surface\": {\"shape\": \"torus\", \"tiling\": " << Tiling
      << ", \"software_texture_texels\": [" << Tiling * 64 << ", " << Tiling * 64
      << "]},\n  \"targets\": {\"at_12_within_4x_plain\": " << (withinFour ? "true" : "false")
      << ", \"at_12_ratio_to_plain\": " << at12.Milliseconds / flat.Milliseconds
      << ", \"at_12_20x_faster_than_software\": " << (twentyTimes ? "true" : "false")
      << ", \"at_12_speedup_over_software\": " << software12.Milliseconds / at12.Milliseconds
      << "},\n  \"figures\": [\n";
  for (size_t k = 0; k < figures.size(); ++k)
  {
    out << "    " << figures[k] << (k + 1 < figures.size() ? ",\n" : "\n");
  }
  out << "  ],\n  \"mesh_sizes\": [\n"
      << meshJson.str() << "\n  ],\n  \"terms\": [\n"
      << termsJson.str() << "\n  ],\n  \"software_by_terms\": [";
  for (size_t k = 0; k < termsSoftwareN.size(); ++k)
  {
    out << (k ? ", " : "") << "{\"terms\": " << termsSoftwareN[k]
        << ", \"value\": " << termsSoftware[k] << ", \"unit\": \"ms/frame\"}";
  }
  out << "],\n  \"inverse_omega\": [\n"
      << omegaJson.str() << "\n  ],\n  \"formats\": [\n"
      << formatJson.str() << "\n  ],\n  \"plot\": " << Quote(folder + "/mapper.png") << "\n}\n";
  out.close();
  if (!out)
  {
    std::cerr << "could not write " << path << "\n";
    return EXIT_FAILURE;
  }
  std::cout << "at N = 12: " << at12.Milliseconds / flat.Milliseconds
            << " x the plain textured mapper (target <= 4: " << (withinFour ? "met" : "missed")
            << "), " << software12.Milliseconds / at12.Milliseconds
            << " x faster than the software renderer (target >= 20: "
            << (twentyTimes ? "met" : "missed") << ")\nwrote " << path << std::endl;
  return EXIT_SUCCESS;
}
