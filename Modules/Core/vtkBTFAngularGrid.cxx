#include "vtkBTFAngularGrid.h"

#include "vtkBTFConcentricMap.h"
#include "vtkBTFSample.h"
#include "vtkDataObject.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"

#include <algorithm>

vtkStandardNewMacro(vtkBTFAngularGrid);

//------------------------------------------------------------------------------
bool vtkBTFAngularGrid::IsValid() const
{
  for (int n : this->Resolution)
  {
    if (n < 1)
    {
      return false;
    }
  }
  return true;
}

//------------------------------------------------------------------------------
vtkIdType vtkBTFAngularGrid::GetNumberOfViews() const
{
  return static_cast<vtkIdType>(this->Resolution[0]) * this->Resolution[1];
}

//------------------------------------------------------------------------------
vtkIdType vtkBTFAngularGrid::GetNumberOfLights() const
{
  return static_cast<vtkIdType>(this->Resolution[2]) * this->Resolution[3];
}

//------------------------------------------------------------------------------
vtkIdType vtkBTFAngularGrid::GetNumberOfImages() const
{
  return this->GetNumberOfViews() * this->GetNumberOfLights();
}

//------------------------------------------------------------------------------
vtkIdType vtkBTFAngularGrid::GetImageIndex(int isv, int itv, int isl, int itl) const
{
  const int* n = this->Resolution;
  return ((static_cast<vtkIdType>(itl) * n[2] + isl) * n[1] + itv) * n[0] + isv;
}

//------------------------------------------------------------------------------
void vtkBTFAngularGrid::GetImageCell(vtkIdType k, int cell[4]) const
{
  for (int d = 0; d < 4; ++d)
  {
    cell[d] = static_cast<int>(k % this->Resolution[d]);
    k /= this->Resolution[d];
  }
}

//------------------------------------------------------------------------------
void vtkBTFAngularGrid::GetViewDirection(vtkIdType k, double v[3]) const
{
  int cell[4];
  this->GetImageCell(k, cell);
  vtkBTFConcentricMap::SquareToDirection(
    (cell[0] + 0.5) / this->Resolution[0], (cell[1] + 0.5) / this->Resolution[1], v);
}

//------------------------------------------------------------------------------
void vtkBTFAngularGrid::GetLightDirection(vtkIdType k, double l[3]) const
{
  int cell[4];
  this->GetImageCell(k, cell);
  vtkBTFConcentricMap::SquareToDirection(
    (cell[2] + 0.5) / this->Resolution[2], (cell[3] + 0.5) / this->Resolution[3], l);
}

//------------------------------------------------------------------------------
int vtkBTFAngularGrid::GetInterpolationWeights(
  const double v[3], const double l[3], bool linear, vtkIdType images[16], double weights[16]) const
{
  double square[4];
  vtkBTFConcentricMap::DirectionToSquare(v, square);
  vtkBTFConcentricMap::DirectionToSquare(l, square + 2);
  return this->GetSquareInterpolationWeights(square, linear, images, weights);
}

//------------------------------------------------------------------------------
int vtkBTFAngularGrid::GetSquareInterpolationWeights(
  const double square[4], bool linear, vtkIdType images[16], double weights[16]) const
{
  // Per dimension: the two neighbouring cells and the weight of the upper.
  int lower[4], upper[4];
  double t[4];
  for (int d = 0; d < 4; ++d)
  {
    const int n = this->Resolution[d];
    const double u = std::min(std::max(square[d] * n - 0.5, 0.0), n - 1.0);
    if (!linear)
    {
      lower[d] = upper[d] = std::min(n - 1, static_cast<int>(square[d] * n));
      t[d] = 0.0;
      continue;
    }
    lower[d] = std::min(static_cast<int>(u), n - 1);
    upper[d] = std::min(lower[d] + 1, n - 1);
    t[d] = u - lower[d];
  }
  int count = 0;
  for (int corner = 0; corner < 16; ++corner)
  {
    double w = 1.0;
    int cell[4];
    for (int d = 0; d < 4; ++d)
    {
      const bool high = (corner >> d) & 1;
      w *= high ? t[d] : 1.0 - t[d];
      cell[d] = high ? upper[d] : lower[d];
    }
    if (w > 0.0)
    {
      images[count] = this->GetImageIndex(cell[0], cell[1], cell[2], cell[3]);
      weights[count] = w;
      ++count;
    }
  }
  return count;
}

//------------------------------------------------------------------------------
void vtkBTFAngularGrid::StoreIn(vtkDataObject* obj) const
{
  vtkFieldData* fd = obj->GetFieldData();
  vtkNew<vtkIntArray> grid;
  grid->SetName(vtkBTFSample::ANGULAR_GRID());
  grid->SetNumberOfTuples(4);
  for (int d = 0; d < 4; ++d)
  {
    grid->SetValue(d, this->Resolution[d]);
  }
  const vtkIdType m = this->GetNumberOfImages();
  vtkNew<vtkDoubleArray> views;
  views->SetName(vtkBTFSample::VIEW_DIRECTIONS());
  views->SetNumberOfComponents(3);
  views->SetNumberOfTuples(m);
  vtkNew<vtkDoubleArray> lights;
  lights->SetName(vtkBTFSample::LIGHT_DIRECTIONS());
  lights->SetNumberOfComponents(3);
  lights->SetNumberOfTuples(m);
  for (vtkIdType k = 0; k < m; ++k)
  {
    double d[3];
    this->GetViewDirection(k, d);
    views->SetTypedTuple(k, d);
    this->GetLightDirection(k, d);
    lights->SetTypedTuple(k, d);
  }
  fd->RemoveArray(grid->GetName());
  fd->RemoveArray(views->GetName());
  fd->RemoveArray(lights->GetName());
  fd->AddArray(grid);
  fd->AddArray(views);
  fd->AddArray(lights);
}

//------------------------------------------------------------------------------
bool vtkBTFAngularGrid::ReadFrom(vtkDataObject* obj)
{
  return obj && this->ReadFromFieldData(obj->GetFieldData());
}

//------------------------------------------------------------------------------
bool vtkBTFAngularGrid::ReadFromFieldData(vtkFieldData* fd)
{
  vtkDataArray* grid = fd ? fd->GetArray(vtkBTFSample::ANGULAR_GRID()) : nullptr;
  if (!grid || grid->GetNumberOfComponents() * grid->GetNumberOfTuples() != 4)
  {
    return false;
  }
  int n[4];
  for (int d = 0; d < 4; ++d)
  {
    const double value =
      grid->GetComponent(d / grid->GetNumberOfComponents(), d % grid->GetNumberOfComponents());
    if (!(value >= 1.0) || value > 1 << 20)
    {
      return false;
    }
    n[d] = static_cast<int>(value);
  }
  this->SetResolution(n);
  return true;
}

//------------------------------------------------------------------------------
void vtkBTFAngularGrid::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Resolution: " << this->Resolution[0] << " x " << this->Resolution[1] << " x "
     << this->Resolution[2] << " x " << this->Resolution[3] << "\n";
}
