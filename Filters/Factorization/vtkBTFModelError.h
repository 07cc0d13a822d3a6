/**
 * @class   vtkBTFModelError
 * @brief   How far a BTF model is from the sample it approximates.
 *
 * Compares the model's reconstruction with its first `terms` terms to the
 * sample, exactly (every texel of every image), reading the sample in
 * blocks of images: per channel of the model, the error is
 * ||A_c - G_c P_c^T||_F^2 where A_c is the sample in the model's colour
 * space. For the RGB and linear colour models this is measured in the
 * model's channels (for an orthonormal colour transform, as vtkBTFFactorize's
 * decorrelation is, it equals the RGB error); the logarithmic models are
 * compared in RGB, value by value.
 *
 * Results: RMSE (root mean square over channels, texels and images) and the
 * relative error ||A - A_model||_F / ||A||_F.
 */

#ifndef vtkBTFModelError_h
#define vtkBTFModelError_h

#include "vtkBTFFactorizationModule.h" // For export macro
#include "vtkObject.h"

class vtkBTFModel;
class vtkImageData;

class VTKBTFFACTORIZATION_EXPORT vtkBTFModelError : public vtkObject
{
public:
  static vtkBTFModelError* New();
  vtkTypeMacro(vtkBTFModelError, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Compare; returns false (with an error) if the model and the sample do
   * not match in size. terms is clamped to the model's N.
   */
  bool Compute(vtkImageData* sample, vtkBTFModel* model, int terms);

  vtkGetMacro(RMSE, double);
  vtkGetMacro(RelativeError, double);

protected:
  vtkBTFModelError() = default;
  ~vtkBTFModelError() override = default;

  double RMSE = 0.0;
  double RelativeError = 0.0;

private:
  vtkBTFModelError(const vtkBTFModelError&) = delete;
  void operator=(const vtkBTFModelError&) = delete;
};

#endif
