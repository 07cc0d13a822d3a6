// SCAFFOLD: placeholder until the reader is written.
#ifndef vtkBTFSampleReader_h
#define vtkBTFSampleReader_h

#include "vtkBTFIOModule.h" // For export macro
#include "vtkImageAlgorithm.h"

class VTKBTFIO_EXPORT vtkBTFSampleReader : public vtkImageAlgorithm
{
public:
  static vtkBTFSampleReader* New();
  vtkTypeMacro(vtkBTFSampleReader, vtkImageAlgorithm);

protected:
  vtkBTFSampleReader() { this->SetNumberOfInputPorts(0); }
  ~vtkBTFSampleReader() override = default;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkBTFSampleReader(const vtkBTFSampleReader&) = delete;
  void operator=(const vtkBTFSampleReader&) = delete;
};

#endif
