// SCAFFOLD: placeholder until the reader is written.
#ifndef vtkBTFImageFolderReader_h
#define vtkBTFImageFolderReader_h

#include "vtkBTFIOModule.h" // For export macro
#include "vtkImageAlgorithm.h"

class VTKBTFIO_EXPORT vtkBTFImageFolderReader : public vtkImageAlgorithm
{
public:
  static vtkBTFImageFolderReader* New();
  vtkTypeMacro(vtkBTFImageFolderReader, vtkImageAlgorithm);

protected:
  vtkBTFImageFolderReader() { this->SetNumberOfInputPorts(0); }
  ~vtkBTFImageFolderReader() override = default;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkBTFImageFolderReader(const vtkBTFImageFolderReader&) = delete;
  void operator=(const vtkBTFImageFolderReader&) = delete;
};

#endif
