// SCAFFOLD: placeholder until the reader is written.
#ifndef vtkBTFUBO2014Reader_h
#define vtkBTFUBO2014Reader_h

#include "vtkBTFIOModule.h" // For export macro
#include "vtkImageAlgorithm.h"

class VTKBTFIO_EXPORT vtkBTFUBO2014Reader : public vtkImageAlgorithm
{
public:
  static vtkBTFUBO2014Reader* New();
  vtkTypeMacro(vtkBTFUBO2014Reader, vtkImageAlgorithm);

protected:
  vtkBTFUBO2014Reader() { this->SetNumberOfInputPorts(0); }
  ~vtkBTFUBO2014Reader() override = default;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkBTFUBO2014Reader(const vtkBTFUBO2014Reader&) = delete;
  void operator=(const vtkBTFUBO2014Reader&) = delete;
};

#endif
