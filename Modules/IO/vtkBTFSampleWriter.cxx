// SCAFFOLD: placeholder until the writer is written.
#include "vtkBTFSampleWriter.h"

#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkBTFSampleWriter);
