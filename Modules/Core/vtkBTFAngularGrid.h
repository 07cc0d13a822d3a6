/**
 * @class   vtkBTFAngularGrid
 * @brief   A regular grid of view and light directions on the Omega square.
 *
 * The grid has n_sv x n_tv view and n_sl x n_tl light samples, each at a
 * cell centre (i + 1/2) / n of the unit square, mapped to the hemisphere by
 * vtkBTFConcentricMap. Image k of a sample on this grid is
 * k = ((i_tl * n_sl + i_sl) * n_tv + i_tv) * n_sv + i_sv (s_v fastest), the
 * layout of the PAF volume texture.
 *
 * The grid is stored in a data object's field data as `AngularGrid` (4 ints)
 * beside the `ViewDirections` and `LightDirections` arrays (M x 3 doubles).
 */

#ifndef vtkBTFAngularGrid_h
#define vtkBTFAngularGrid_h

#include "vtkBTFCoreModule.h" // For export macro
#include "vtkObject.h"

class vtkDataObject;
class vtkFieldData;

class VTKBTFCORE_EXPORT vtkBTFAngularGrid : public vtkObject
{
public:
  static vtkBTFAngularGrid* New();
  vtkTypeMacro(vtkBTFAngularGrid, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Samples per angular dimension, in the order (s_v, t_v, s_l, t_l).
   * Each must be at least 1. Default 8 x 8 x 8 x 8.
   */
  vtkSetVector4Macro(Resolution, int);
  vtkGetVector4Macro(Resolution, int);
  ///@}

  /**
   * Set all four resolutions to n.
   */
  void SetUniformResolution(int n) { this->SetResolution(n, n, n, n); }

  /**
   * True when every resolution is at least 1.
   */
  bool IsValid() const;

  vtkIdType GetNumberOfViews() const;
  vtkIdType GetNumberOfLights() const;
  vtkIdType GetNumberOfImages() const;

  /**
   * Image index of a grid cell, s_v fastest.
   */
  vtkIdType GetImageIndex(int isv, int itv, int isl, int itl) const;

  /**
   * Grid cell (i_sv, i_tv, i_sl, i_tl) of image k.
   */
  void GetImageCell(vtkIdType k, int cell[4]) const;

  ///@{
  /**
   * Unit view and light directions of image k (cell centres through Omega).
   */
  void GetViewDirection(vtkIdType k, double v[3]) const;
  void GetLightDirection(vtkIdType k, double l[3]) const;
  ///@}

  /**
   * Weights of the grid images for the directions v and l (any length;
   * below the horizon they are projected onto it, see vtkBTFConcentricMap).
   * With linear true, quadrilinear interpolation between cell centres in
   * (s_v, t_v, s_l, t_l), clamped to the outermost centres (the value is
   * constant past them); otherwise the nearest cell. Fills up to 16 image
   * indices and weights (summing to 1) and returns how many.
   */
  int GetInterpolationWeights(const double v[3], const double l[3], bool linear,
    vtkIdType images[16], double weights[16]) const;

  /**
   * The same from the Omega square positions (s_v, t_v, s_l, t_l) of the
   * directions, for callers that reuse one direction's position (a view
   * under several lights).
   */
  int GetSquareInterpolationWeights(
    const double square[4], bool linear, vtkIdType images[16], double weights[16]) const;

  /**
   * Write `AngularGrid`, `ViewDirections` and `LightDirections` into the
   * field data of obj, replacing arrays of those names.
   */
  void StoreIn(vtkDataObject* obj) const;

  /**
   * Read the resolution from obj's `AngularGrid` array. Returns false, and
   * leaves this grid unchanged, when obj has no valid grid array.
   */
  bool ReadFrom(vtkDataObject* obj);
  bool ReadFromFieldData(vtkFieldData* fd);

protected:
  vtkBTFAngularGrid() = default;
  ~vtkBTFAngularGrid() override = default;

  int Resolution[4] = { 8, 8, 8, 8 };

private:
  vtkBTFAngularGrid(const vtkBTFAngularGrid&) = delete;
  void operator=(const vtkBTFAngularGrid&) = delete;
};

#endif
