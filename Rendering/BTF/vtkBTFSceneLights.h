// The lights of a scene as the BTF renderers use them (private header of
// vtkbtf::RenderingBTF, shared by vtkBTFSoftwareRenderer and
// vtkBTFPolyDataMapper so that both see the same lights).
#ifndef vtkBTFSceneLights_h
#define vtkBTFSceneLights_h

#include "vtkCamera.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMath.h"

#include <vector>

struct vtkBTFSceneLight
{
  bool Positional;
  double Vector[3]; // world coordinates: unit direction toward the light, or its position
  double Color[3];  // diffuse colour times intensity
};

// The lights that are switched on with a positive intensity, in world
// coordinates: a headlight at the camera, others at their transformed
// position and focal point; directional lights with a zero direction are
// dropped. Positional lights have no attenuation or cone here.
inline std::vector<vtkBTFSceneLight> vtkBTFGetSceneLights(
  vtkLightCollection* lights, vtkCamera* camera)
{
  std::vector<vtkBTFSceneLight> result;
  if (!lights || !camera)
  {
    return result;
  }
  vtkCollectionSimpleIterator it;
  lights->InitTraversal(it);
  while (vtkLight* light = lights->GetNextLight(it))
  {
    if (!light->GetSwitch() || light->GetIntensity() <= 0.0)
    {
      continue;
    }
    double position[3], focal[3];
    if (light->LightTypeIsHeadlight())
    {
      camera->GetPosition(position);
      camera->GetFocalPoint(focal);
    }
    else
    {
      light->GetTransformedPosition(position);
      light->GetTransformedFocalPoint(focal);
    }
    vtkBTFSceneLight l;
    l.Positional = light->GetPositional() != 0;
    for (int c = 0; c < 3; ++c)
    {
      l.Vector[c] = l.Positional ? position[c] : position[c] - focal[c];
      l.Color[c] = light->GetDiffuseColor()[c] * light->GetIntensity();
    }
    if (l.Positional || vtkMath::Normalize(l.Vector) > 0.0)
    {
      result.push_back(l);
    }
  }
  return result;
}

#endif
