// SCAFFOLD: placeholder until the reader is written.
#include "vtkBTFImageFolderReader.h"

#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkBTFImageFolderReader);

int vtkBTFImageFolderReader::RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*)
{
  vtkErrorMacro("not implemented yet");
  return 0;
}
