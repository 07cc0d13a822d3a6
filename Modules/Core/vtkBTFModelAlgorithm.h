/**
 * @class   vtkBTFModelAlgorithm
 * @brief   Superclass for algorithms that produce a vtkBTFModel.
 *
 * Like vtkImageAlgorithm for images: it creates vtkBTFModel outputs (VTK's
 * data object factory does not know the type) and dispatches the pipeline
 * passes to RequestInformation, RequestUpdateExtent and RequestData. By
 * default it has one input port accepting a vtkBTFModel and one output
 * port; subclasses change the ports and their information.
 *
 * The pipeline is demand-driven in the number of terms: a consumer of a
 * model (a renderer that sums N terms, say) sets REQUESTED_TERMS() in its
 * request for its input, and a producer that can compute fewer terms
 * (vtkBTFFactorize) computes only those; the value it produced is recorded
 * under DATA_TERMS() in the output's information, so that the pipeline
 * re-executes only when a different number is asked for.
 */

#ifndef vtkBTFModelAlgorithm_h
#define vtkBTFModelAlgorithm_h

#include "vtkAlgorithm.h"
#include "vtkBTFCoreModule.h" // For export macro

class vtkBTFModel;
class vtkInformationIntegerKey;
class vtkInformationIntegerRequestKey;

class VTKBTFCORE_EXPORT vtkBTFModelAlgorithm : public vtkAlgorithm
{
public:
  vtkAbstractTypeMacro(vtkBTFModelAlgorithm, vtkAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The model on an output port.
   */
  vtkBTFModel* GetOutput();
  vtkBTFModel* GetOutput(int port);
  ///@}

  /**
   * Key a consumer sets in its request for a model to ask for only that many
   * terms.
   */
  static vtkInformationIntegerRequestKey* REQUESTED_TERMS();

  /**
   * Key in a produced model's information recording the request it answered.
   */
  static vtkInformationIntegerKey* DATA_TERMS();

  /**
   * Set the input of port 0 without a pipeline connection.
   */
  void SetInputData(vtkDataObject* input);

  vtkTypeBool ProcessRequest(
    vtkInformation* request, vtkInformationVector** inInfo, vtkInformationVector* outInfo) override;

protected:
  vtkBTFModelAlgorithm();
  ~vtkBTFModelAlgorithm() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;

  /**
   * Create a vtkBTFModel on every output port whose type name is
   * vtkBTFModel; other ports get VTK's data object for their type name.
   */
  virtual int RequestDataObject(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector);
  virtual int RequestInformation(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector);
  virtual int RequestUpdateExtent(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector);
  virtual int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) = 0;

private:
  vtkBTFModelAlgorithm(const vtkBTFModelAlgorithm&) = delete;
  void operator=(const vtkBTFModelAlgorithm&) = delete;
};

#endif
