// SCAFFOLD: placeholder until the writer is written.
#ifndef vtkBTFSampleWriter_h
#define vtkBTFSampleWriter_h

#include "vtkBTFIOModule.h" // For export macro
#include "vtkImageAlgorithm.h"

class VTKBTFIO_EXPORT vtkBTFSampleWriter : public vtkImageAlgorithm
{
public:
  static vtkBTFSampleWriter* New();
  vtkTypeMacro(vtkBTFSampleWriter, vtkImageAlgorithm);

protected:
  vtkBTFSampleWriter() = default;
  ~vtkBTFSampleWriter() override = default;

private:
  vtkBTFSampleWriter(const vtkBTFSampleWriter&) = delete;
  void operator=(const vtkBTFSampleWriter&) = delete;
};

#endif
