// Each kind of bad input makes RequestData fail with a message, and leaves
// an empty output; the source works again once the input is fixed.
#include "BTFSourcesTestUtilities.h"
#include "vtkBTFHeightFieldSource.h"

#include <cmath>
#include <functional>
#include <iostream>
#include <limits>
#include <vector>

namespace
{
vtkSmartPointer<vtkBTFHeightFieldSource> Small()
{
  auto source = vtkSmartPointer<vtkBTFHeightFieldSource>::New();
  source->SetTextureSize(8, 8);
  source->SetAngularResolution(2, 2, 1, 1);
  source->SetRaysPerTexel(1);
  return source;
}

bool ExpectFailure(const char* what, const char* fragment,
  const std::function<void(vtkBTFHeightFieldSource*)>& spoil)
{
  auto source = Small();
  spoil(source);
  vtkNew<vtkTest::ErrorObserver> catcher;
  const bool ran = btftest::Run(source, catcher);
  bool ok = true;
  if (ran || !catcher->GetError())
  {
    std::cerr << what << ": expected a failure with an error\n";
    ok = false;
  }
  else if (source->GetOutput()->GetNumberOfPoints() != 0)
  {
    std::cerr << what << ": the output is not empty\n";
    ok = false;
  }
  if (catcher->GetErrorMessage().find(fragment) == std::string::npos)
  {
    std::cerr << what << ": the messages '" << catcher->GetErrorMessage() << "' lack '" << fragment
              << "'\n";
    ok = false;
  }
  return ok;
}

vtkSmartPointer<vtkDoubleArray> Pole(int n)
{
  auto a = vtkSmartPointer<vtkDoubleArray>::New();
  a->SetNumberOfComponents(3);
  for (int k = 0; k < n; ++k)
  {
    a->InsertNextTuple3(0.0, 0.0, 1.0);
  }
  return a;
}
}

int TestBTFHeightFieldSourceBadInput(int, char*[])
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  bool ok = true;
  ok &= ExpectFailure(
    "texture size 0", "texture size", [](vtkBTFHeightFieldSource* s) { s->SetTextureSize(0, 8); });
  ok &= ExpectFailure("negative texture size", "texture size",
    [](vtkBTFHeightFieldSource* s) { s->SetTextureSize(8, -3); });
  ok &= ExpectFailure(
    "no rays", "RaysPerTexel", [](vtkBTFHeightFieldSource* s) { s->SetRaysPerTexel(0); });
  ok &= ExpectFailure(
    "negative rays", "RaysPerTexel", [](vtkBTFHeightFieldSource* s) { s->SetRaysPerTexel(-2); });
  ok &= ExpectFailure("angular resolution 0", "angular resolution",
    [](vtkBTFHeightFieldSource* s) { s->SetAngularResolution(2, 0, 2, 2); });
  ok &= ExpectFailure("views without lights", "both",
    [](vtkBTFHeightFieldSource* s) { s->SetViewDirections(Pole(3)); });
  ok &= ExpectFailure("lists of different lengths", "LightDirections has 2",
    [](vtkBTFHeightFieldSource* s)
    {
      s->SetViewDirections(Pole(3));
      s->SetLightDirections(Pole(2));
    });
  ok &= ExpectFailure("a non-unit light", "not a unit vector",
    [](vtkBTFHeightFieldSource* s)
    {
      s->SetViewDirections(Pole(2));
      auto lights = Pole(2);
      lights->SetTuple3(1, 0.0, 0.0, 2.0);
      s->SetLightDirections(lights);
    });
  ok &= ExpectFailure("a view below the horizon", "below the horizon",
    [](vtkBTFHeightFieldSource* s)
    {
      auto views = Pole(2);
      views->SetTuple3(0, 0.6, 0.0, -0.8);
      s->SetViewDirections(views);
      s->SetLightDirections(Pole(2));
    });
  ok &= ExpectFailure("a NaN view", "not a unit vector",
    [&](vtkBTFHeightFieldSource* s)
    {
      auto views = Pole(2);
      views->SetTuple3(1, nan, 0.0, 1.0);
      s->SetViewDirections(views);
      s->SetLightDirections(Pole(2));
    });
  ok &= ExpectFailure("two-component directions", "expected at least 1 x 3",
    [](vtkBTFHeightFieldSource* s)
    {
      vtkNew<vtkDoubleArray> flat;
      flat->SetNumberOfComponents(2);
      flat->InsertNextTuple2(0.0, 1.0);
      s->SetViewDirections(flat);
      s->SetLightDirections(flat);
    });
  ok &= ExpectFailure("User without a height image", "height image",
    [](vtkBTFHeightFieldSource* s) { s->SetPatternToUser(); });
  ok &= ExpectFailure("a height image with NaN", "non-finite",
    [&](vtkBTFHeightFieldSource* s)
    {
      s->SetPatternToUser();
      s->SetHeightImage(btftest::MakeImage(
        4, 4, 1, [&](int x, int y, int) { return x == 2 && y == 1 ? nan : 1.0; }));
    });
  ok &= ExpectFailure("a height image with infinity", "non-finite",
    [](vtkBTFHeightFieldSource* s)
    {
      s->SetPatternToUser();
      s->SetHeightImage(btftest::MakeImage(4, 4, 1,
        [](int x, int, int) { return x == 3 ? std::numeric_limits<double>::infinity() : 1.0; }));
    });
  ok &= ExpectFailure("a 3D height image", "2D image",
    [](vtkBTFHeightFieldSource* s)
    {
      s->SetPatternToUser();
      auto image = btftest::MakeImage(4, 4, 1, [](int, int, int) { return 1.0; });
      image->SetDimensions(2, 2, 4);
      s->SetHeightImage(image);
    });
  ok &= ExpectFailure("an albedo image with NaN", "non-finite",
    [&](vtkBTFHeightFieldSource* s)
    {
      s->SetPatternToUser();
      s->SetHeightImage(btftest::MakeImage(4, 4, 1, [](int, int, int) { return 1.0; }));
      s->SetAlbedoImage(btftest::MakeImage(
        2, 2, 3, [&](int x, int, int c) { return x == 1 && c == 2 ? nan : 0.5; }));
    });
  ok &= ExpectFailure("a two-channel albedo image", "components",
    [](vtkBTFHeightFieldSource* s)
    {
      s->SetPatternToUser();
      s->SetHeightImage(btftest::MakeImage(4, 4, 1, [](int, int, int) { return 1.0; }));
      s->SetAlbedoImage(btftest::MakeImage(2, 2, 2, [](int, int, int) { return 0.5; }));
    });

  // Sizes beyond what a sample or the machine holds, found from outside
  // (they overflowed 32 or 64 bits, or aborted on std::bad_alloc).
  ok &= ExpectFailure("a texture of (2^31 - 1)^2 texels", "TextureSize 2147483647 x 2147483647",
    [](vtkBTFHeightFieldSource* s) { s->SetTextureSize(VTK_INT_MAX, VTK_INT_MAX); });
  ok &= ExpectFailure("a texture of 100000^2 texels", "the sample of TextureSize 100000 x 100000",
    [](vtkBTFHeightFieldSource* s)
    {
      s->SetTextureSize(100000, 100000);
      s->SetAngularResolution(8, 8, 8, 8);
    });
  ok &= ExpectFailure("an angular resolution of 65536^4",
    "AngularResolution 65536 x 65536 x 65536 x 65536 gives 1.84467e+19 or more images",
    [](vtkBTFHeightFieldSource* s) { s->SetAngularResolution(65536, 65536, 65536, 65536); });
  ok &= ExpectFailure("an angular resolution of 1000^4",
    "AngularResolution 1000 x 1000 x 1000 x 1000 gives 1e+12 images",
    [](vtkBTFHeightFieldSource* s) { s->SetAngularResolution(1000, 1000, 1000, 1000); });
  ok &= ExpectFailure("RaysPerTexel near INT_MAX", "RaysPerTexel 2147483646 over TextureSize 16",
    [](vtkBTFHeightFieldSource* s)
    {
      s->SetTextureSize(16, 16);
      s->SetRaysPerTexel(VTK_INT_MAX - 1);
    });
  ok &= ExpectFailure("more exact-mode triangles than Embree indexes",
    "the exact mode's 2 x 640000 x 640000 triangles",
    [](vtkBTFHeightFieldSource* s)
    {
      s->SetModeToExact();
      s->SetTextureSize(40000, 40000);
      s->SetOversampling(16);
      s->SetAngularResolution(1, 1, 1, 1);
    });
  // Values that must be finite: NaN passes vtkSetClampMacro, and made the
  // shadow rays of a tilted light march forever.
  ok &= ExpectFailure("HeightScale NaN", "HeightScale is nan",
    [&](vtkBTFHeightFieldSource* s)
    {
      s->SetAngularResolution(2, 2, 2, 2);
      s->SetHeightScale(nan);
    });
  ok &= ExpectFailure("HeightScale 1e300", "HeightScale 1e+300 makes the height at node",
    [](vtkBTFHeightFieldSource* s) { s->SetHeightScale(1e300); });
  ok &= ExpectFailure("HeightScale infinity", "HeightScale is inf",
    [](vtkBTFHeightFieldSource* s) { s->SetHeightScale(std::numeric_limits<double>::infinity()); });
  ok &= ExpectFailure("a User height that HeightScale takes beyond float",
    "HeightScale 1e+38 makes the height of pixel 5",
    [](vtkBTFHeightFieldSource* s)
    {
      s->SetPatternToUser();
      s->SetHeightScale(1e38);
      s->SetHeightImage(btftest::MakeImage(
        4, 4, 1, [](int x, int y, int) { return x == 1 && y == 1 ? 5.0 : 1.0; }));
    });
  ok &= ExpectFailure("a User slope beyond float", "makes the slope at height node",
    [](vtkBTFHeightFieldSource* s)
    {
      s->SetPatternToUser();
      s->SetHeightImage(
        btftest::MakeImage(4, 4, 1, [](int x, int, int) { return x == 1 ? 3e38 : -3e38; }));
    });
  ok &= ExpectFailure("SpecularAlbedo 1e300",
    "SpecularAlbedo 1e+300 with SpecularExponent 32 makes the specular peak",
    [](vtkBTFHeightFieldSource* s) { s->SetSpecularAlbedo(1e300); });
  ok &= ExpectFailure("SpecularAlbedo NaN", "SpecularAlbedo is nan",
    [&](vtkBTFHeightFieldSource* s) { s->SetSpecularAlbedo(nan); });
  ok &= ExpectFailure("SpecularExponent NaN", "SpecularExponent is nan",
    [&](vtkBTFHeightFieldSource* s) { s->SetSpecularExponent(nan); });

  // Large values that stay within range give a finite sample.
  for (const auto& extreme :
    std::vector<std::function<void(vtkBTFHeightFieldSource*)>>{ [](vtkBTFHeightFieldSource* s)
      { s->SetHeightScale(1e30); },
      [](vtkBTFHeightFieldSource* s)
      {
        s->SetSpecularAlbedo(1e-300);
        s->SetSpecularExponent(1e300);
      } })
  {
    auto source = Small();
    source->SetAngularResolution(2, 2, 2, 2);
    extreme(source);
    bool finite = btftest::Run(source);
    vtkDataArray* btf = source->GetOutput()->GetPointData()->GetArray("BTF");
    for (vtkIdType k = 0; finite && k < 3 * btf->GetNumberOfTuples(); ++k)
    {
      finite = std::isfinite(btf->GetComponent(k / 3, k % 3));
    }
    if (!finite)
    {
      std::cerr << "large valid parameters gave a failure or a non-finite value\n";
      ok = false;
    }
  }

  // Fixed, it runs.
  auto source = Small();
  source->SetPatternToUser();
  source->SetHeightImage(btftest::MakeImage(4, 4, 1, [](int x, int, int) { return x; }));
  if (!btftest::Run(source) || source->GetOutput()->GetNumberOfPoints() != 8 * 8 * 4)
  {
    std::cerr << "a valid User sample failed\n";
    ok = false;
  }
  vtkNew<vtkImageData> field;
  source->SetHeightImage(nullptr);
  vtkNew<vtkTest::ErrorObserver> catcher;
  source->AddObserver(vtkCommand::ErrorEvent, catcher);
  if (source->GenerateHeightField(field) || btftest::CountMessages(catcher->GetErrorMessage()) != 1)
  {
    std::cerr << "GenerateHeightField accepted a User pattern without an image\n";
    ok = false;
  }
  source->SetPatternToTube();
  source->SetHeightScale(nan);
  if (source->GenerateHeightField(field) ||
    btftest::CountMessages(catcher->GetErrorMessage()) != 2 ||
    catcher->GetErrorMessage().find("HeightScale is nan") == std::string::npos)
  {
    std::cerr << "GenerateHeightField accepted HeightScale NaN\n";
    ok = false;
  }
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
