// Image test of the rendering harness: the 16 x 16 grid lines of the Omega
// square drawn on the hemisphere (paper Fig. 5d), s lines green, t lines red,
// with the 8 x 8 cell centres as points, against a baseline image.
#include "BTFImageTestUtilities.h"
#include "vtkActor.h"
#include "vtkBTFAngularGrid.h"
#include "vtkBTFConcentricMap.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"

namespace
{
// Grid lines of constant s (along == 1) or constant t (along == 0).
vtkSmartPointer<vtkPolyData> GridLines(int lines, int along)
{
  const int steps = 128;
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> cells;
  for (int i = 0; i <= lines; ++i)
  {
    cells->InsertNextCell(steps + 1);
    for (int j = 0; j <= steps; ++j)
    {
      const double fixed = static_cast<double>(i) / lines;
      const double running = static_cast<double>(j) / steps;
      double d[3];
      vtkBTFConcentricMap::SquareToDirection(along ? fixed : running, along ? running : fixed, d);
      cells->InsertCellPoint(points->InsertNextPoint(d));
    }
  }
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetLines(cells);
  return poly;
}

vtkSmartPointer<vtkActor> Actor(vtkPolyData* poly, double r, double g, double b)
{
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(poly);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(r, g, b);
  actor->GetProperty()->SetLineWidth(2.0);
  actor->GetProperty()->SetPointSize(6.0);
  actor->GetProperty()->LightingOff();
  return actor;
}
}

int TestBTFConcentricMapImage(int argc, char* argv[])
{
  vtkNew<vtkBTFAngularGrid> grid;
  grid->SetUniformResolution(8);
  vtkNew<vtkPoints> centres;
  vtkNew<vtkCellArray> vertices;
  for (vtkIdType k = 0; k < grid->GetNumberOfViews(); ++k)
  {
    double d[3];
    grid->GetViewDirection(k, d);
    vertices->InsertNextCell(1);
    vertices->InsertCellPoint(centres->InsertNextPoint(d));
  }
  vtkNew<vtkPolyData> centrePoly;
  centrePoly->SetPoints(centres);
  centrePoly->SetVerts(vertices);

  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(Actor(GridLines(16, 1), 0.1, 0.8, 0.2));
  renderer->AddActor(Actor(GridLines(16, 0), 0.9, 0.2, 0.1));
  renderer->AddActor(Actor(centrePoly, 1.0, 1.0, 1.0));
  renderer->SetBackground(0.1, 0.1, 0.2);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(2.2, -3.0, 2.6);
  camera->SetFocalPoint(0.0, 0.0, 0.3);
  camera->SetViewUp(0.0, 0.0, 1.0);
  renderer->ResetCameraClippingRange();

  return btfimage::CompareWithBaseline(renderer, argc, argv);
}
