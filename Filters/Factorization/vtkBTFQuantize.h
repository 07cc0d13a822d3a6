/**
 * @class   vtkBTFQuantize
 * @brief   Round a BTF model to the precision it is stored in.
 *
 * The output model's values are exactly what a file or a texture of the
 * chosen precision holds, so that what is measured or rendered from it is
 * what the storage gives:
 * - Float32: unchanged.
 * - Float16: every value rounded to the nearest half float.
 * - Int8: the paper's balancing (section 4.3): for each term, the geometry
 *   map is scaled by s and the PAF by 1/s so that both have the same mean
 *   square, then each is divided by its own scale t = max|.| / 127 and
 *   rounded to an integer in [-127, 127] (so no value overflows the signed
 *   byte). The scales t are stored in the model (GetGeometryScales,
 *   GetPAFScales) and the values are the integers times their scale.
 *
 * AddedRMSE is the root mean square, over channels, texels and images, of
 * the difference between the reconstructions of the input and output
 * models (computed exactly from N x N Gram matrices, without forming the
 * BTF).
 *
 * Progress is reported after each term and each eighth of the rows of the
 * error's Gram matrices, per channel; AbortExecute, set by a progress
 * observer, stops at the next report with an empty model.
 */

#ifndef vtkBTFQuantize_h
#define vtkBTFQuantize_h

#include "vtkBTFFactorizationModule.h" // For export macro
#include "vtkBTFModel.h"               // For the quantization enum
#include "vtkBTFModelAlgorithm.h"

class VTKBTFFACTORIZATION_EXPORT vtkBTFQuantize : public vtkBTFModelAlgorithm
{
public:
  static vtkBTFQuantize* New();
  vtkTypeMacro(vtkBTFQuantize, vtkBTFModelAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The storage precision. Default Int8.
   */
  vtkSetClampMacro(Quantization, int, vtkBTFModel::Float32, vtkBTFModel::Int8);
  vtkGetMacro(Quantization, int);
  void SetQuantizationToFloat32() { this->SetQuantization(vtkBTFModel::Float32); }
  void SetQuantizationToFloat16() { this->SetQuantization(vtkBTFModel::Float16); }
  void SetQuantizationToInt8() { this->SetQuantization(vtkBTFModel::Int8); }
  ///@}

  ///@{
  /**
   * The error the last execution added: RMSE, and the same relative to the
   * RMS of the input model's reconstruction.
   */
  vtkGetMacro(AddedRMSE, double);
  vtkGetMacro(AddedRelativeError, double);
  ///@}

protected:
  vtkBTFQuantize() = default;
  ~vtkBTFQuantize() override = default;

  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  int Quantization = vtkBTFModel::Int8;
  double AddedRMSE = 0.0;
  double AddedRelativeError = 0.0;

private:
  vtkBTFQuantize(const vtkBTFQuantize&) = delete;
  void operator=(const vtkBTFQuantize&) = delete;
};

#endif
