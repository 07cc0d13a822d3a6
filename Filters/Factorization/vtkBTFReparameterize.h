/**
 * @class   vtkBTFReparameterize
 * @brief   Resample a BTF sample on any direction set onto a regular Omega grid.
 *
 * The output is the sample on an n x n x n x n grid of the elevated
 * concentric map (cell centres; n = Resolution, 2^m in practice: 8 by
 * default, 16 for finer PAFs), with `AngularGrid` set, ready for
 * factorization and for the PAF volume texture.
 *
 * Interpolation is in Omega^-1 space, separately for view and light: the
 * (s, t) = Omega^-1 positions of the distinct view directions are
 * triangulated (Delaunay), and a grid view gets the barycentric weights of
 * the triangle that contains it; for each of those three views, the light
 * directions measured with that view are triangulated the same way. The 4D
 * weight of an input image is the product of its view and light weights,
 * so a product set of directions gives bilinear-like interpolation in both.
 *
 * Outside the convex hull of the samples (e.g. the grazing cells past a
 * measurement's last ring of directions), the value is that of the nearest
 * point of the hull: the barycentric weights of the closest point of the
 * closest triangle (constant extrapolation outward). With fewer than three
 * distinct, non-collinear directions the nearest direction is used.
 *
 * A sample that is already on the requested grid passes through unchanged
 * (its arrays are shared, bit for bit).
 */

#ifndef vtkBTFReparameterize_h
#define vtkBTFReparameterize_h

#include "vtkBTFFactorizationModule.h" // For export macro
#include "vtkImageAlgorithm.h"

class VTKBTFFACTORIZATION_EXPORT vtkBTFReparameterize : public vtkImageAlgorithm
{
public:
  static vtkBTFReparameterize* New();
  vtkTypeMacro(vtkBTFReparameterize, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Samples per angular dimension of the output grid. Default 8.
   */
  vtkSetClampMacro(Resolution, int, 1, 256);
  vtkGetMacro(Resolution, int);
  ///@}

protected:
  vtkBTFReparameterize();
  ~vtkBTFReparameterize() override = default;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Resolution = 8;

private:
  vtkBTFReparameterize(const vtkBTFReparameterize&) = delete;
  void operator=(const vtkBTFReparameterize&) = delete;
};

#endif
