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
 * model (a renderer that sums N terms, say) sets REQUESTED_TERMS() in the
 * information of its input connection for the update it runs (in its
 * RequestUpdateExtent, or right before calling the producer's Update), and
 * a producer that can compute fewer terms (vtkBTFFactorize) computes only
 * those. A request holds for one update: the executive of a model
 * algorithm removes it from the output's information when the update ends,
 * so that a later plain Update() gets the producer's own number of terms.
 * The key is not copied upstream by the executive: a model-to-model filter
 * (vtkBTFQuantize) passes its output's request on to its model inputs in
 * RequestUpdateExtent, and a factorization passes nothing to the sample it
 * reads, so that its source never re-executes for a request. The executive
 * re-executes an algorithm only when TermsForRequest() of the request
 * differs from what it answered last (DATA_TERMS() in the output model's
 * information).
 */

#ifndef vtkBTFModelAlgorithm_h
#define vtkBTFModelAlgorithm_h

#include "vtkAlgorithm.h"
#include "vtkBTFCoreModule.h" // For export macro

class vtkBTFModel;
class vtkExecutive;
class vtkInformationIntegerKey;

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
   * Key a consumer sets in the information of its input connection to ask
   * the producer for only that many terms in this update.
   */
  static vtkInformationIntegerKey* REQUESTED_TERMS();

  /**
   * Key in a produced model's information: TermsForRequest() of the request
   * it answered.
   */
  static vtkInformationIntegerKey* DATA_TERMS();

  /**
   * The number of terms this algorithm is asked to compute when a consumer
   * requests `requested` terms (VTK_INT_MAX when none asks), or 0 when its
   * output does not depend on the request (a reader). Two requests with the
   * same answer give the same output, so changing between them does not
   * re-execute the algorithm. By default, the answer of the first input
   * whose producer is a model algorithm (the request is passed on to it),
   * else 0.
   */
  virtual int TermsForRequest(int requested);

  /**
   * Set the input of port 0 without a pipeline connection.
   */
  void SetInputData(vtkDataObject* input);

  vtkTypeBool ProcessRequest(
    vtkInformation* request, vtkInformationVector** inInfo, vtkInformationVector* outInfo) override;

protected:
  vtkBTFModelAlgorithm();
  ~vtkBTFModelAlgorithm() override;

  /**
   * An executive that honours REQUESTED_TERMS for one update and compares
   * TermsForRequest() with DATA_TERMS().
   */
  vtkExecutive* CreateDefaultExecutive() override;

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
  /**
   * Pass the output's REQUESTED_TERMS (or its absence) on to every input
   * connection whose producer is a model algorithm.
   */
  virtual int RequestUpdateExtent(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector);
  virtual int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) = 0;

private:
  vtkBTFModelAlgorithm(const vtkBTFModelAlgorithm&) = delete;
  void operator=(const vtkBTFModelAlgorithm&) = delete;
};

#endif
