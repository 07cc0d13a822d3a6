// Per-vertex geometry maps for the vtkBTFVertexShading tests: the model's
// G sampled at each vertex's tcoord texel, as vtkBTFSurfaceSynthesis lays
// them out (component c * N + i = term i of channel c).
#ifndef BTFVertexShadingTestUtilities_h
#define BTFVertexShadingTestUtilities_h

#include "vtkBTFModel.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include <cmath>
#include <vector>

namespace btfvertex
{
// Adds the point array `GeometryMaps` to the surface: vertex p carries the
// model's geometry maps at texel floor(tcoord * (width, height)), wrapped.
inline void AttachGeometryMaps(vtkPolyData* surface, vtkBTFModel* model)
{
  vtkDataArray* tcoords = surface->GetPointData()->GetTCoords();
  const int terms = model->GetNumberOfTerms(), channels = model->GetNumberOfChannels();
  const int size[2] = { model->GetWidth(), model->GetHeight() };
  vtkNew<vtkFloatArray> maps;
  maps->SetName("GeometryMaps");
  maps->SetNumberOfComponents(terms * channels);
  maps->SetNumberOfTuples(surface->GetNumberOfPoints());
  std::vector<float> g(static_cast<size_t>(terms * channels));
  for (vtkIdType p = 0; p < surface->GetNumberOfPoints(); ++p)
  {
    int texel[2];
    for (int d = 0; d < 2; ++d)
    {
      const long k = static_cast<long>(std::floor(tcoords->GetComponent(p, d) * size[d]));
      texel[d] = static_cast<int>(((k % size[d]) + size[d]) % size[d]);
    }
    const vtkIdType x = texel[0] + static_cast<vtkIdType>(size[0]) * texel[1];
    for (int c = 0; c < channels; ++c)
    {
      for (int i = 0; i < terms; ++i)
      {
        g[c * terms + i] = model->GetGeometryMaps(c)->GetValue(x * terms + i);
      }
    }
    maps->SetTypedTuple(p, g.data());
  }
  surface->GetPointData()->AddArray(maps);
}
}

#endif
