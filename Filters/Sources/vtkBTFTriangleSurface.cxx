#include "vtkBTFTriangleSurface.h"

#include "vtkCellArray.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkTriangleFilter.h"

//------------------------------------------------------------------------------
vtkSmartPointer<vtkPolyData> vtkBTFTriangleSurface::Triangulate(
  vtkPolyData* input, bool ignoreVertsAndLines)
{
  vtkCellArray* polys = input->GetPolys();
  const bool onlyTriangles = input->GetNumberOfStrips() == 0 &&
    (ignoreVertsAndLines || (input->GetNumberOfVerts() == 0 && input->GetNumberOfLines() == 0)) &&
    polys->GetMaxCellSize() == 3 &&
    3 * input->GetNumberOfPolys() == polys->GetNumberOfConnectivityIds();
  if (onlyTriangles)
  {
    return input;
  }
  vtkNew<vtkTriangleFilter> triangulate;
  triangulate->SetInputData(input);
  triangulate->PassVertsOff();
  triangulate->PassLinesOff();
  triangulate->Update();
  vtkSmartPointer<vtkPolyData> surface = triangulate->GetOutput();
  if (surface->GetNumberOfPoints() != input->GetNumberOfPoints())
  {
    return nullptr;
  }
  return surface;
}
