// SCAFFOLD: placeholder until the reader is written.
#include "vtkBTFSampleReader.h"

#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkBTFSampleReader);

int vtkBTFSampleReader::RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*)
{
  vtkErrorMacro("not implemented yet");
  return 0;
}
