// Benchmark of vtkBTFPolyDataMapper (paper 4.3, Table 3 and Fig. 13; issue
// 11): frames per second at 800 x 600 offscreen, many frames after a
// warm-up, the camera orbiting one degree per frame, against a plain
// textured vtkPolyDataMapper (one RGBA texture, VTK's lighting) on the same
// mesh and window in the same run:
// - the paper's Table 3 mesh sizes (about 1,100 to 48,000 vertices, plus
//   about 250,000) at N = 5, PAFs per pixel;
// - every mode (PAFs per pixel or per vertex, each with and without the
//   depth pre-pass) at N = 1, 5, 12 and 40 on a torus of about 20,000
//   triangles (it hides part of itself: overdraw) and on the quadric patch
//   (no overdraw from the benchmark's views), each frame time as a ratio to
//   the plain mapper's with the PSNR of the mode's image against the
//   per-pixel image (same N, same view) beside it;
// - the three Omega^-1 modes and the three texture formats at N = 12.
//
// With Mesa's llvmpipe (no GPU) every figure is a CPU figure: the shaders
// run on the CPU cores, so ratios matter, not absolute frame rates.
//
// Usage: vtkBTFBenchmarkMapper [output folder] [--quick]
// Writes <output folder>/mapper.json and mapper.png (default:
// build/benchmarks). Renders in windows of vtkBTFOffscreenWindow: without
// an X server where EGL works, else through X (xvfb-run).
#include "BTFMapperTestUtilities.h"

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
  return btfmapper::Surface(torus, resolution, Tiling);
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
  const char* yTitle, bool logY, const std::vector<double>& x,
  const std::vector<std::pair<std::string, std::vector<double>>>& ys)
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
  chart->GetAxis(vtkAxis::LEFT)->SetTitle(yTitle);
  chart->GetAxis(vtkAxis::LEFT)->SetLogScale(logY);
}

// The mapper's modes, in the order of the figures.
struct Mode
{
  const char* Name;
  int Evaluation;
  bool PrePass;
};
const Mode Modes[4] = { { "per pixel", vtkBTFPolyDataMapper::PerPixel, false },
  { "per pixel + depth pre-pass", vtkBTFPolyDataMapper::PerPixel, true },
  { "per vertex", vtkBTFPolyDataMapper::PerVertex, false },
  { "per vertex + depth pre-pass", vtkBTFPolyDataMapper::PerVertex, true } };

// A PSNR as JSON: null where the images are identical.
std::string Decibels(double psnr)
{
  std::ostringstream o;
  if (std::isfinite(psnr))
  {
    o << std::setprecision(4) << psnr;
  }
  else
  {
    o << "null";
  }
  return o.str();
}

// One measured mode.
struct ModeFigure
{
  int Terms = 0;
  int Mode = 0;
  Timing Time;
  double PSNR = 0.0; // against the per-pixel image (infinite: identical)
  std::string Error;
};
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
  const int warmup = quick ? 1 : 3, frames = quick ? 3 : 12;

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
  // The views: the torus seen from above at 40 degrees (its inner side
  // hides behind its outer side), the patch as in the mapper's tests.
  struct View
  {
    double Position[3];
    double Focal[3];
  };
  const View torusView = { { 0.3, -2.9, 2.4 }, { 0.0, 0.0, 0.0 } };
  const View patchView = { { 0.8, -3.9, 4.7 }, { 0.0, 0.0, 0.25 } };
  const View* view = &torusView;
  auto resetCamera = [&]()
  {
    camera->SetPosition(view->Position[0], view->Position[1], view->Position[2]);
    camera->SetFocalPoint(view->Focal[0], view->Focal[1], view->Focal[2]);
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
  // renderer's image at N = 5), VTK's lighting.
  vtkNew<vtkPolyDataMapper> plain;
  vtkNew<vtkTexture> plainTexture;
  plainTexture->InterpolateOn();
  vtkNew<vtkActor> plainActor;
  plainActor->SetMapper(plain);
  plainActor->SetTexture(plainTexture);
  renderer->AddActor(plainActor);
  vtkNew<vtkBTFSoftwareRenderer> software;
  software->SetBTFData(model);
  software->SetCamera(camera);
  software->SetLights(renderer->GetLights());
  software->SetOutputScalarType(VTK_UNSIGNED_CHAR);
  software->SetNumberOfTerms(5);

  auto show = [&](vtkActor* actor)
  {
    btfActor->SetVisibility(actor == btfActor.Get());
    plainActor->SetVisibility(actor == plainActor.Get());
  };
  std::cout << "renderer: " << std::flush;
  show(nullptr);
  window->Render();
  const std::string glRenderer = RendererString(window);
  std::cout << glRenderer << std::endl;

  auto setSurface = [&](vtkPolyData* surface)
  {
    mapper->SetInputData(surface);
    resetCamera();
    software->SetInputData(surface);
    software->Update();
    auto image = vtkSmartPointer<vtkImageData>::New();
    image->DeepCopy(software->GetOutput());
    plainTexture->SetInputData(image);
    plain->SetInputData(Rescaled(surface));
  };
  auto setMode = [&](const Mode& mode)
  {
    mapper->SetPAFEvaluation(mode.Evaluation);
    mapper->SetDepthPrePass(mode.PrePass);
  };

  std::ostringstream meshJson, omegaJson, formatJson;

  // 1. Mesh sizes at N = 5, PAFs per pixel.
  const std::vector<int> resolutions =
    quick ? std::vector<int>{ 33, 100 } : std::vector<int>{ 33, 69, 81, 130, 219, 500 };
  std::vector<double> meshVertices, meshBTF, meshPlain;
  setMode(Modes[0]);
  mapper->SetNumberOfTerms(5);
  for (size_t r = 0; r < resolutions.size(); ++r)
  {
    auto surface = Torus(resolutions[r]);
    setSurface(surface);
    resetCamera();
    show(btfActor);
    const size_t covered = CoveredPixels(window);
    const Timing btf = Measure(window, camera, warmup, frames);
    resetCamera();
    show(plainActor);
    const Timing flat = Measure(window, camera, warmup, frames);
    const vtkIdType vertices = surface->GetNumberOfPoints();
    const vtkIdType triangles = surface->GetNumberOfPolys();
    std::cout << std::fixed << std::setprecision(2) << vertices << " vertices, " << triangles
              << " triangles, " << covered << " pixels: BTF mapper " << btf.Milliseconds << " ms ("
              << btf.FramesPerSecond() << " fps), plain " << flat.Milliseconds << " ms ("
              << btf.Milliseconds / flat.Milliseconds << " x)" << std::endl;
    meshVertices.push_back(static_cast<double>(vertices));
    meshBTF.push_back(btf.Milliseconds);
    meshPlain.push_back(flat.Milliseconds);
    meshJson << (r ? ",\n" : "") << "    {\"vertices\": " << vertices
             << ", \"triangles\": " << triangles << ", \"covered_pixels\": " << covered
             << ", \"terms\": 5, \"against_plain\": "
             << Figure("BTF mapper, per pixel", btf, "plain textured vtkPolyDataMapper", flat)
             << "}";
  }

  // 2. Every mode at N = 1, 5, 12, 40 on the torus (about 20,000 triangles)
  //    and the quadric patch, against the plain mapper and, for the image,
  //    against the per-pixel mode.
  const std::vector<int> terms = { 1, 5, 12, 40 };
  struct Scene
  {
    std::string Name;
    vtkSmartPointer<vtkPolyData> Surface;
    const View* Camera;
    Timing Plain;
    std::vector<ModeFigure> Figures;
  };
  std::vector<Scene> scenes = { { "torus", Torus(100), &torusView, {}, {} },
    { "quadric patch", btfmapper::QuadricPatch(100, Tiling), &patchView, {}, {} } };
  for (Scene& scene : scenes)
  {
    view = scene.Camera;
    setSurface(scene.Surface);
    resetCamera();
    show(plainActor);
    scene.Plain = Measure(window, camera, warmup, frames);
    std::cout << scene.Name << ", " << scene.Surface->GetNumberOfPolys()
              << " triangles: plain textured " << scene.Plain.Milliseconds << " ms" << std::endl;
    show(btfActor);
    for (int n : terms)
    {
      mapper->SetNumberOfTerms(n);
      btfmapper::Capture reference;
      for (int m = 0; m < 4; ++m)
      {
        setMode(Modes[m]);
        resetCamera();
        const btfmapper::Capture image = btfmapper::Grab(window);
        if (m == 0)
        {
          reference = image;
        }
        ModeFigure figure;
        figure.Terms = n;
        figure.Mode = m;
        figure.Error = mapper->GetLastError();
        figure.PSNR = btfmapper::PSNR(image, reference);
        figure.Time = Measure(window, camera, warmup, frames);
        std::cout << scene.Name << ", N = " << n << ", " << Modes[m].Name << ": "
                  << figure.Time.Milliseconds << " ms, "
                  << figure.Time.Milliseconds / scene.Plain.Milliseconds << " x plain, "
                  << figure.PSNR << " dB against per pixel"
                  << (figure.Error.empty() ? "" : " (" + figure.Error + ")") << std::endl;
        scene.Figures.push_back(figure);
      }
    }
  }
  setMode(Modes[0]);

  // The target: some mode at <= 4 x the plain mapper at N = 12 on the torus
  // with >= 40 dB against per pixel.
  const Scene& torus = scenes[0];
  const ModeFigure* best = nullptr;
  for (const ModeFigure& figure : torus.Figures)
  {
    if (figure.Terms == 12 && figure.Error.empty() && figure.PSNR >= 40.0 &&
      (!best || figure.Time.Milliseconds < best->Time.Milliseconds))
    {
      best = &figure;
    }
  }
  const double bestRatio = best ? best->Time.Milliseconds / torus.Plain.Milliseconds : 0.0;
  const bool withinFour = best && bestRatio <= 4.0;

  // 3. Omega^-1 modes and texture formats at N = 12 on the torus, per pixel.
  view = &torusView;
  setSurface(torus.Surface);
  show(btfActor);
  mapper->SetNumberOfTerms(12);
  Timing analytic;
  const char* omegaModes[3] = { "analytic", "lookup (x, y)", "lookup disk" };
  for (int mode = 0; mode < 3; ++mode)
  {
    resetCamera();
    mapper->SetInverseOmega(mode);
    const Timing t = Measure(window, camera, warmup, frames);
    if (mode == 0)
    {
      analytic = t;
    }
    std::cout << "Omega^-1 " << omegaModes[mode] << ": " << t.Milliseconds << " ms" << std::endl;
    omegaJson << (mode ? ",\n" : "") << "    "
              << Figure(std::string("BTF mapper, Omega^-1 ") + omegaModes[mode], t,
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

  // The plot: frame time against mesh size, and for every mode on the torus
  // the frame-time ratio to the plain mapper and the PSNR against per pixel
  // against N (identical images drawn at 100 dB).
  vtkNew<vtkContextView> plot;
  plot->SetRenderWindow(
    vtkSmartPointer<vtkRenderWindow>::Take(vtkBTFOffscreenWindow::NewRenderWindow()));
  plot->GetRenderWindow()->SetSize(1500, 480);
  plot->GetRenderer()->SetBackground(1, 1, 1);
  vtkNew<vtkChartMatrix> matrix;
  matrix->SetSize(vtkVector2i(3, 1));
  matrix->SetGutter(vtkVector2f(70.0, 60.0));
  plot->GetScene()->AddItem(matrix);
  Chart(matrix, 0, "Frame time vs mesh size (N = 5, per pixel)", "vertices", true,
    "ms per frame (log)", true, meshVertices,
    { { "BTF mapper", meshBTF }, { "plain textured", meshPlain } });
  std::vector<double> termsX(terms.begin(), terms.end());
  std::vector<std::pair<std::string, std::vector<double>>> ratios, psnrs;
  for (int m = 0; m < 4; ++m)
  {
    std::vector<double> ratio, psnr;
    for (const ModeFigure& figure : torus.Figures)
    {
      if (figure.Mode == m)
      {
        ratio.push_back(figure.Time.Milliseconds / torus.Plain.Milliseconds);
        psnr.push_back(std::isfinite(figure.PSNR) ? figure.PSNR : 100.0);
      }
    }
    ratios.emplace_back(Modes[m].Name, ratio);
    psnrs.emplace_back(Modes[m].Name, psnr);
  }
  Chart(matrix, 1, "Torus: frame time / plain textured", "terms N", false,
    "ratio to the plain mapper (log)", true, termsX, ratios);
  Chart(matrix, 2, "Torus: PSNR against per pixel", "terms N", false, "dB (identical: 100)", false,
    termsX, psnrs);
  plot->GetRenderWindow()->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(plot->GetRenderWindow());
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
      << ", \"camera\": \"orbits 1 degree per frame\"},\n  \"model\": {\"pattern\": \"hole\", "
      << "\"texels\": [64, 64], \"grid\": [6, 6, 6, 6], \"terms\": " << model->GetNumberOfTerms()
      << ", \"channels\": " << model->GetNumberOfChannels() << "},\n  \"tiling\": " << Tiling
      << ",\n  \"targets\": {\"goal\": \"some mode at N = 12 on the torus within 4 x the plain "
         "mapper with >= 40 dB against per pixel\", \"met\": "
      << (withinFour ? "true" : "false")
      << ", \"best_mode\": " << Quote(best ? Modes[best->Mode].Name : "none")
      << ", \"best_ratio\": " << bestRatio
      << ", \"best_psnr\": " << (best ? Decibels(best->PSNR) : "null")
      << "},\n  \"mesh_sizes\": [\n"
      << meshJson.str() << "\n  ],\n  \"modes\": [\n";
  bool first = true;
  for (const Scene& scene : scenes)
  {
    for (const ModeFigure& figure : scene.Figures)
    {
      out << (first ? "" : ",\n") << "    {\"surface\": " << Quote(scene.Name)
          << ", \"triangles\": " << scene.Surface->GetNumberOfPolys()
          << ", \"terms\": " << figure.Terms << ", \"mode\": " << Quote(Modes[figure.Mode].Name)
          << ", \"psnr_against_per_pixel\": " << Decibels(figure.PSNR)
          << ", \"error\": " << Quote(figure.Error) << ", \"against_plain\": "
          << Figure(std::string("BTF mapper, ") + Modes[figure.Mode].Name, figure.Time,
               "plain textured vtkPolyDataMapper", scene.Plain,
               "psnr_against_per_pixel: null where the images are identical")
          << "}";
      first = false;
    }
  }
  out << "\n  ],\n  \"inverse_omega\": [\n"
      << omegaJson.str() << "\n  ],\n  \"formats\": [\n"
      << formatJson.str() << "\n  ],\n  \"plot\": " << Quote(folder + "/mapper.png") << "\n}\n";
  out.close();
  if (!out)
  {
    std::cerr << "could not write " << path << "\n";
    return EXIT_FAILURE;
  }
  std::cout << "at N = 12 on the torus: "
            << (best ? std::string(Modes[best->Mode].Name) + " at " + std::to_string(bestRatio) +
                     " x the plain textured mapper, " + Decibels(best->PSNR) +
                     " dB against per pixel"
                     : std::string("no mode with >= 40 dB"))
            << " (target <= 4 x with >= 40 dB: " << (withinFour ? "met" : "missed") << ")\nwrote "
            << path << std::endl;
  return EXIT_SUCCESS;
}
