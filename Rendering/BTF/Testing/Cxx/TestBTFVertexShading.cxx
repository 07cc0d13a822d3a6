// vtkBTFVertexShading against vtkBTFSoftwareRenderer: on a bumpy sheet
// whose vertices sit on texel centres and carry the model's geometry maps
// of their texel, each vertex's radiance is the texel's. Two lights are the
// sum of each; lights and cameras below the horizon give 0; bad inputs
// fail with their error; AbortExecute empties the output.
#include "BTFMapperTestUtilities.h"
#include "BTFSourcesTestUtilities.h"
#include "BTFVertexShadingTestUtilities.h"

#include "vtkBTFHeightFieldSource.h"
#include "vtkBTFModel.h"
#include "vtkBTFSoftwareRenderer.h"
#include "vtkBTFVertexShading.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCommand.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkUnsignedCharArray.h"

#include <cmath>
#include <iostream>
#include <string>

namespace
{
constexpr int Texels = 32;
constexpr int Terms = 8;

// A 32 x 32 grid of vertices at the texel centres' tcoords ((i + 1/2) / 32,
// exact in binary), on the bump z = h(u, v), with its exact normals, the
// tangents d/du and (flipped: true) bitangents against N x T. Each vertex
// carries the geometry maps of its texel i + 32 j.
vtkSmartPointer<vtkPolyData> Sheet(vtkBTFModel* model, bool flipped)
{
  vtkNew<vtkPlaneSource> plane;
  plane->SetResolution(Texels - 1, Texels - 1);
  plane->Update();
  auto sheet = vtkSmartPointer<vtkPolyData>::New();
  sheet->SetPolys(plane->GetOutput()->GetPolys());
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkDoubleArray> tcoords, normals, tangents, bitangents;
  tcoords->SetNumberOfComponents(2);
  normals->SetNumberOfComponents(3);
  tangents->SetNumberOfComponents(3);
  bitangents->SetNumberOfComponents(3);
  bitangents->SetName("Bitangents");
  for (int j = 0; j < Texels; ++j)
  {
    for (int i = 0; i < Texels; ++i)
    {
      const double u = (i + 0.5) / Texels, v = (j + 0.5) / Texels;
      const double hu = 0.45 * std::cos(3 * u) * std::cos(2 * v);
      const double hv = -0.3 * std::sin(3 * u) * std::sin(2 * v);
      points->InsertNextPoint(u, v, 0.15 * std::sin(3 * u) * std::cos(2 * v));
      tcoords->InsertNextTuple2(u, v);
      double n[3] = { -hu, -hv, 1.0 }, t[3] = { 1.0, 0.0, hu }, b[3];
      vtkMath::Normalize(n);
      vtkMath::Cross(n, t, b);
      const double sign = flipped ? -1.0 : 1.0;
      normals->InsertNextTuple(n);
      tangents->InsertNextTuple(t);
      bitangents->InsertNextTuple3(sign * b[0], sign * b[1], sign * b[2]);
    }
  }
  sheet->SetPoints(points);
  sheet->GetPointData()->SetTCoords(tcoords);
  sheet->GetPointData()->SetNormals(normals);
  sheet->GetPointData()->SetTangents(tangents);
  sheet->GetPointData()->AddArray(bitangents);
  btfvertex::AttachGeometryMaps(sheet, model);
  return sheet;
}

vtkSmartPointer<vtkLight> Light(
  double x, double y, double z, bool positional, double intensity, double r, double g, double b)
{
  auto light = vtkSmartPointer<vtkLight>::New();
  light->SetLightTypeToSceneLight();
  light->SetPositional(positional);
  light->SetPosition(x, y, z);
  light->SetFocalPoint(0, 0, 0);
  light->SetIntensity(intensity);
  light->SetDiffuseColor(r, g, b);
  return light;
}

vtkSmartPointer<vtkLightCollection> Lights(std::initializer_list<vtkLight*> list)
{
  auto lights = vtkSmartPointer<vtkLightCollection>::New();
  for (vtkLight* light : list)
  {
    lights->AddItem(light);
  }
  return lights;
}

// The vertex radiance (a copy) for the camera and lights.
vtkSmartPointer<vtkFloatArray> Shade(vtkBTFVertexShading* shading, vtkLightCollection* lights)
{
  shading->SetLights(lights);
  shading->Update();
  auto radiance = vtkSmartPointer<vtkFloatArray>::New();
  radiance->DeepCopy(shading->GetOutput()->GetPointData()->GetArray("Radiance"));
  return radiance;
}

bool Expect(bool condition, const std::string& what)
{
  if (!condition)
  {
    std::cerr << "FAILED: " << what << "\n";
  }
  return condition;
}

// An error run: fails, with `words` in the message.
bool ExpectError(vtkBTFVertexShading* shading, const std::string& words, const std::string& what)
{
  vtkNew<vtkTest::ErrorObserver> catcher;
  const bool ran = btftest::Run(shading, catcher);
  return Expect(!ran && catcher->GetErrorMessage().find(words) != std::string::npos,
    what + " (message: " + catcher->GetErrorMessage() + ")");
}
}

int TestBTFVertexShading(int, char*[])
{
  bool ok = true;
  auto model = btfmapper::HeightFieldModel(vtkBTFHeightFieldSource::Hole, Texels, 4, Terms);
  auto cosineModel = vtkSmartPointer<vtkBTFModel>::New();
  cosineModel->DeepCopy(model);
  cosineModel->SetLightCosineFactor(true);

  vtkNew<vtkCamera> camera;
  camera->SetPosition(0.3, -0.8, 1.6);
  camera->SetFocalPoint(0.5, 0.5, 0.0);
  auto lightA = Light(-0.6, -0.4, 1.0, false, 1.0, 1.0, 1.0, 1.0);
  auto lightB = Light(1.2, 0.9, 0.8, true, 0.7, 1.0, 0.6, 0.3);
  auto both = Lights({ lightA, lightB });

  // 1. Vertex = texel of the software renderer, radiance and sRGB, for
  //    both handednesses and with the light cosine factor.
  for (const bool flipped : { false, true })
  {
    for (vtkBTFModel* m : { model.Get(), cosineModel.Get() })
    {
      auto sheet = Sheet(m, flipped);
      vtkNew<vtkBTFVertexShading> shading;
      shading->SetInputData(sheet);
      shading->SetBTFData(m);
      shading->SetCamera(camera);
      shading->SetLights(both);
      shading->SetNumberOfTerms(6);
      shading->SetExposure(3.0);
      shading->Update();
      vtkNew<vtkBTFSoftwareRenderer> software;
      software->SetInputData(sheet);
      software->SetBTFData(m);
      software->SetCamera(camera);
      software->SetLights(both);
      software->SetNumberOfTerms(6);
      software->SetExposure(3.0);
      software->SetOutputScalarType(VTK_UNSIGNED_CHAR);
      software->Update();
      vtkPointData* vertices = shading->GetOutput()->GetPointData();
      vtkPointData* texels = software->GetOutput()->GetPointData();
      auto* radiance = vtkFloatArray::SafeDownCast(vertices->GetArray("Radiance"));
      auto* colors = vtkUnsignedCharArray::SafeDownCast(vertices->GetScalars());
      auto* texelRadiance = vtkFloatArray::SafeDownCast(texels->GetArray("Radiance"));
      auto* texelColors = vtkUnsignedCharArray::SafeDownCast(texels->GetScalars());
      if (!Expect(radiance && colors && colors->GetNumberOfComponents() == 3 &&
              std::string(colors->GetName()) == "Colors" && texelRadiance && texelColors &&
              texelRadiance->GetNumberOfTuples() == Texels * Texels,
            "output arrays"))
      {
        return EXIT_FAILURE;
      }
      double worst = 0.0;
      int lit = 0, colourMismatches = 0;
      for (vtkIdType id = 0; id < Texels * Texels; ++id)
      {
        for (int c = 0; c < 3; ++c)
        {
          const double a = radiance->GetComponent(id, c), b = texelRadiance->GetComponent(id, c);
          worst = std::max(worst, std::abs(a - b));
          colourMismatches += colors->GetComponent(id, c) != texelColors->GetComponent(id, c);
        }
        lit += radiance->GetComponent(id, 1) > 0.0f;
      }
      std::cout << "flipped " << flipped << " cosine " << m->GetLightCosineFactor()
                << ": max |vertex - texel| " << worst << ", lit " << lit << " of "
                << Texels * Texels << "\n";
      ok &= Expect(worst < 1e-5, "vertex radiance = texel radiance");
      ok &= Expect(colourMismatches == 0, "vertex Colors = texel sRGB");
      ok &= Expect(lit > Texels * Texels / 2, "most vertices lit");
    }
  }

  // 2. Two lights are the sum of each; a light below every vertex's horizon
  //    adds nothing; so does any light for a camera below the surface.
  auto sheet = Sheet(model, false);
  vtkNew<vtkBTFVertexShading> shading;
  shading->SetInputData(sheet);
  shading->SetBTFData(model);
  shading->SetCamera(camera);
  auto a = Shade(shading, Lights({ lightA }));
  auto b = Shade(shading, Lights({ lightB }));
  auto ab = Shade(shading, both);
  auto below = Light(0.2, 0.1, -1.0, false, 1.0, 1.0, 1.0, 1.0);
  auto belowOnly = Shade(shading, Lights({ below }));
  auto aBelow = Shade(shading, Lights({ lightA, below }));
  double sumError = 0.0, belowMax = 0.0, aBelowError = 0.0, aSum = 0.0;
  for (vtkIdType v = 0; v < ab->GetNumberOfValues(); ++v)
  {
    sumError = std::max(
      sumError, std::abs(static_cast<double>(ab->GetValue(v)) - a->GetValue(v) - b->GetValue(v)));
    belowMax = std::max(belowMax, static_cast<double>(std::abs(belowOnly->GetValue(v))));
    aBelowError =
      std::max(aBelowError, std::abs(static_cast<double>(aBelow->GetValue(v)) - a->GetValue(v)));
    aSum += a->GetValue(v);
  }
  std::cout << "two lights: max |AB - A - B| " << sumError << "\n";
  ok &= Expect(aSum > 0.0 && sumError < 1e-5, "two lights = the sum of each");
  ok &= Expect(belowMax == 0.0 && aBelowError == 0.0, "a light below the horizon adds nothing");
  vtkNew<vtkCamera> underneath;
  underneath->SetPosition(0.5, 0.5, -2.0);
  underneath->SetFocalPoint(0.5, 0.5, 0.0);
  shading->SetCamera(underneath);
  auto fromBelow = Shade(shading, both);
  ok &= Expect(fromBelow->GetRange(-1)[1] == 0.0, "seen from below: black");
  shading->SetCamera(camera);

  // 3. Errors.
  {
    auto bad = vtkSmartPointer<vtkPolyData>::New();
    bad->DeepCopy(sheet);
    bad->GetPointData()->RemoveArray("GeometryMaps");
    shading->SetInputData(bad);
    ok &= ExpectError(shading, "no point array 'GeometryMaps'", "missing geometry maps");
    vtkNew<vtkFloatArray> odd;
    odd->SetName("GeometryMaps");
    odd->SetNumberOfComponents(3 * Terms + 1);
    odd->SetNumberOfTuples(bad->GetNumberOfPoints());
    odd->Fill(0.0);
    bad->GetPointData()->AddArray(odd);
    ok &= ExpectError(shading, "has 25 components, not N x 3", "wrong component count");
    bad->DeepCopy(sheet);
    bad->GetPointData()->SetTangents(nullptr);
    ok &= ExpectError(shading, "needs point Normals and Tangents", "missing tangents");
    shading->SetInputData(sheet);
    auto fewer = btfmapper::HeightFieldModel(vtkBTFHeightFieldSource::Hole, Texels, 4, 4);
    shading->SetBTFData(fewer);
    ok &= ExpectError(shading, "the model has 4 terms, fewer than the 8", "model with fewer terms");
    shading->SetNumberOfTerms(4); // sums only those: fine
    ok &= Expect(btftest::Run(shading), "4 terms of a 4-term model");
    shading->SetNumberOfTerms(40);
    shading->SetBTFData(model);
    shading->SetCamera(nullptr);
    ok &= ExpectError(shading, "no camera", "no camera");
    shading->SetCamera(camera);
  }

  // 4. An abort from the progress observer leaves an empty output.
  {
    vtkNew<vtkCallbackCommand> abort;
    abort->SetCallback([](vtkObject* caller, unsigned long, void*, void*)
      { static_cast<vtkAlgorithm*>(caller)->AbortExecuteOn(); });
    shading->AddObserver(vtkCommand::ProgressEvent, abort);
    shading->Modified();
    shading->Update();
    ok &= Expect(shading->GetOutput()->GetNumberOfPoints() == 0, "aborted: empty output");
  }
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
