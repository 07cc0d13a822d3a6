// Image order of the angular grid and the directions it stores.
#include "vtkBTFAngularGrid.h"
#include "vtkBTFConcentricMap.h"
#include "vtkBTFSample.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkNew.h"

#include <cmath>
#include <iostream>

int TestBTFAngularGrid(int, char*[])
{
  vtkNew<vtkBTFAngularGrid> grid;
  grid->SetResolution(2, 3, 4, 5);
  if (grid->GetNumberOfViews() != 6 || grid->GetNumberOfLights() != 20 ||
    grid->GetNumberOfImages() != 120)
  {
    std::cerr << "wrong counts\n";
    return EXIT_FAILURE;
  }
  // s_v fastest, then t_v, s_l, t_l; and the cell of an index inverts it.
  vtkIdType expected = 0;
  for (int itl = 0; itl < 5; ++itl)
    for (int isl = 0; isl < 4; ++isl)
      for (int itv = 0; itv < 3; ++itv)
        for (int isv = 0; isv < 2; ++isv, ++expected)
        {
          if (grid->GetImageIndex(isv, itv, isl, itl) != expected)
          {
            std::cerr << "image index of (" << isv << itv << isl << itl << ") is wrong\n";
            return EXIT_FAILURE;
          }
          int cell[4];
          grid->GetImageCell(expected, cell);
          if (cell[0] != isv || cell[1] != itv || cell[2] != isl || cell[3] != itl)
          {
            std::cerr << "cell of image " << expected << " is wrong\n";
            return EXIT_FAILURE;
          }
          // The view direction maps back to the cell centre.
          double v[3], st[2];
          grid->GetViewDirection(expected, v);
          vtkBTFConcentricMap::DirectionToSquare(v, st);
          if (std::abs(st[0] - (isv + 0.5) / 2) > 1e-12 ||
            std::abs(st[1] - (itv + 0.5) / 3) > 1e-12)
          {
            std::cerr << "view direction of image " << expected << " is off its cell centre\n";
            return EXIT_FAILURE;
          }
        }

  // The odd resolution 1 puts the single sample at the pole.
  vtkNew<vtkBTFAngularGrid> single;
  single->SetResolution(1, 1, 1, 1);
  double v[3];
  single->GetViewDirection(0, v);
  if (std::abs(v[2] - 1.0) > 1e-15)
  {
    std::cerr << "a 1 x 1 grid's direction is not the pole\n";
    return EXIT_FAILURE;
  }

  // StoreIn / ReadFrom round trip through a data object's field data.
  vtkNew<vtkImageData> image;
  grid->StoreIn(image);
  vtkNew<vtkBTFAngularGrid> back;
  if (!back->ReadFrom(image) || back->GetResolution()[3] != 5 || back->GetResolution()[0] != 2)
  {
    std::cerr << "ReadFrom does not give back the stored grid\n";
    return EXIT_FAILURE;
  }
  vtkDataArray* lights = image->GetFieldData()->GetArray(vtkBTFSample::LIGHT_DIRECTIONS());
  double l[3], expectedLight[3];
  lights->GetTuple(77, l);
  grid->GetLightDirection(77, expectedLight);
  if (l[0] != expectedLight[0] || l[1] != expectedLight[1] || l[2] != expectedLight[2])
  {
    std::cerr << "stored light direction differs\n";
    return EXIT_FAILURE;
  }
  vtkNew<vtkImageData> empty;
  if (back->ReadFrom(empty) || back->GetResolution()[1] != 3)
  {
    std::cerr << "ReadFrom of an object without a grid must fail and keep the grid\n";
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
