// SCAFFOLD: placeholder until the reader is written.
#include "vtkBTFUBO2014Reader.h"

#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkBTFUBO2014Reader);

int vtkBTFUBO2014Reader::RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*)
{
  vtkErrorMacro("not implemented yet");
  return 0;
}
