// The BTF evaluated at one surface point for a camera and the scene lights
// (private header of vtkbtf::RenderingBTF, shared by vtkBTFSoftwareRenderer,
// per texel, and vtkBTFVertexShading, per vertex, so that both shade alike).
#ifndef vtkBTFShadingKernel_h
#define vtkBTFShadingKernel_h

#include "vtkBTFAngularGrid.h"
#include "vtkBTFConcentricMap.h"
#include "vtkBTFModel.h"
#include "vtkBTFSceneLights.h"
#include "vtkCamera.h"
#include "vtkFloatArray.h"
#include "vtkMath.h"

#include <algorithm>
#include <cmath>
#include <vector>

// A surface point's shading frame, 12 doubles: the position q, then T, B, N.
// N is the normal normalized, T the tangent orthonormalized against it (any
// perpendicular where they are parallel), B = N x T, negated where
// `handedness` (the surface's optional Bitangents; nullptr if none) points
// the other way. False (frame incomplete) where the normal is zero.
inline bool vtkBTFMakeShadingFrame(const double position[3], double normal[3], double tangent[3],
  const double* handedness, double frame[12])
{
  std::copy(position, position + 3, frame);
  if (vtkMath::Normalize(normal) == 0.0)
  {
    return false;
  }
  const double along = vtkMath::Dot(tangent, normal);
  for (int c = 0; c < 3; ++c)
  {
    tangent[c] -= along * normal[c];
  }
  if (vtkMath::Normalize(tangent) == 0.0)
  {
    vtkMath::Perpendiculars(normal, tangent, nullptr, 0.0);
  }
  double bitangent[3];
  vtkMath::Cross(normal, tangent, bitangent);
  if (handedness && vtkMath::Dot(handedness, bitangent) < 0.0)
  {
    for (double& component : bitangent)
    {
      component = -component;
    }
  }
  std::copy(tangent, tangent + 3, frame + 3);
  std::copy(bitangent, bitangent + 3, frame + 6);
  std::copy(normal, normal + 3, frame + 9);
  return true;
}

// The latest modification time of the camera, the light collection and its
// lights (either may be nullptr), for an algorithm that shades with them.
inline vtkMTimeType vtkBTFSceneMTime(vtkCamera* camera, vtkLightCollection* lights)
{
  vtkMTimeType time = 0;
  if (camera)
  {
    time = std::max(time, camera->GetMTime());
  }
  if (lights)
  {
    time = std::max(time, lights->GetMTime());
    vtkCollectionSimpleIterator it;
    lights->InitTraversal(it);
    while (vtkLight* light = lights->GetNextLight(it))
    {
      time = std::max(time, light->GetMTime());
    }
  }
  return time;
}

class vtkBTFShadingKernel
{
public:
  // The camera, the grid and the lights must outlive the kernel.
  vtkBTFShadingKernel(vtkCamera* camera, const std::vector<vtkBTFSceneLight>& lights,
    vtkBTFAngularGrid* grid, bool interpolate)
    : Lights(lights)
    , Grid(grid)
    , Interpolate(interpolate)
  {
    camera->GetPosition(this->Eye);
    this->Parallel = camera->GetParallelProjection() != 0;
    camera->GetDirectionOfProjection(this->ViewDirection);
  }

  // Shade with `terms` terms of the model's PAFs (ModelValue).
  void SetModel(vtkBTFModel* model, int terms)
  {
    this->Model = model;
    this->Terms = terms;
    this->ModelTerms = model->GetNumberOfTerms();
    this->Channels = model->GetNumberOfChannels();
    this->PAFs.clear();
    for (int c = 0; c < this->Channels; ++c)
    {
      this->PAFs.push_back(model->GetPAFs(c)->GetPointer(0));
    }
  }

  // Size of the scratch that ModelValue needs.
  size_t ScratchSize() const { return static_cast<size_t>(std::max(this->Terms, 1)); }

  // Adds to rgb the sum over the lights of light colour * f(v_q, l_q), for
  // v_q, l_q the directions to the eye and the light in the point's frame;
  // nothing where either is below the horizon. f is
  //   btf(images, weights, count, l_q, value)
  // which sets value (zeroed before) from the angular grid's `count`
  // images and interpolation weights at (Omega^-1(v_q), Omega^-1(l_q)).
  template <typename BTF>
  void Shade(const double frame[12], BTF&& btf, double rgb[3]) const
  {
    double toEye[3];
    for (int c = 0; c < 3; ++c)
    {
      toEye[c] = this->Parallel ? -this->ViewDirection[c] : this->Eye[c] - frame[c];
    }
    const double v[3] = { vtkMath::Dot(toEye, frame + 3), vtkMath::Dot(toEye, frame + 6),
      vtkMath::Dot(toEye, frame + 9) };
    if (!(v[2] > 0.0))
    {
      return;
    }
    // The view's Omega^-1 position serves every light.
    double square[4];
    vtkBTFConcentricMap::DirectionToSquare(v, square);
    for (const vtkBTFSceneLight& light : this->Lights)
    {
      double toLight[3];
      for (int c = 0; c < 3; ++c)
      {
        toLight[c] = light.Positional ? light.Vector[c] - frame[c] : light.Vector[c];
      }
      const double l[3] = { vtkMath::Dot(toLight, frame + 3), vtkMath::Dot(toLight, frame + 6),
        vtkMath::Dot(toLight, frame + 9) };
      if (!(l[2] > 0.0))
      {
        continue;
      }
      vtkBTFConcentricMap::DirectionToSquare(l, square + 2);
      vtkIdType images[16];
      double weights[16];
      const int count =
        this->Grid->GetSquareInterpolationWeights(square, this->Interpolate, images, weights);
      double value[3] = { 0.0, 0.0, 0.0 };
      btf(images, static_cast<const double*>(weights), count, l, value);
      for (int c = 0; c < 3; ++c)
      {
        rgb[c] += light.Color[c] * value[c];
      }
    }
  }

  // The model's linear RGB for geometry maps g[c] (the terms of channel c
  // at the point) and the PAFs interpolated with the weights, decoded by
  // the colour model, times the cosine of l with LightCosineFactor.
  // `scratch` holds ScratchSize() doubles.
  void ModelValue(const float* const* g, const vtkIdType* images, const double* weights, int count,
    const double l[3], double* scratch, double value[3]) const
  {
    double channelValues[3] = { 0.0, 0.0, 0.0 };
    for (int c = 0; c < this->Channels; ++c)
    {
      std::fill(scratch, scratch + this->ScratchSize(), 0.0);
      for (int w = 0; w < count; ++w)
      {
        const float* p = this->PAFs[c] + images[w] * this->ModelTerms;
        for (int t = 0; t < this->Terms; ++t)
        {
          scratch[t] += weights[w] * p[t];
        }
      }
      for (int t = 0; t < this->Terms; ++t)
      {
        channelValues[c] += g[c][t] * scratch[t];
      }
    }
    if (this->Channels == 1)
    {
      value[0] = value[1] = value[2] = channelValues[0];
    }
    else
    {
      this->Model->ChannelsToRGB(channelValues, value);
    }
    if (this->Model->GetLightCosineFactor())
    {
      const double cosine = l[2] / vtkMath::Norm(l);
      for (int c = 0; c < 3; ++c)
      {
        value[c] *= cosine;
      }
    }
  }

private:
  const std::vector<vtkBTFSceneLight>& Lights;
  vtkBTFAngularGrid* Grid;
  bool Interpolate;
  double Eye[3];
  bool Parallel;
  double ViewDirection[3];
  vtkBTFModel* Model = nullptr;
  int Terms = 0;
  int ModelTerms = 0;
  int Channels = 0;
  std::vector<const float*> PAFs;
};

#endif
