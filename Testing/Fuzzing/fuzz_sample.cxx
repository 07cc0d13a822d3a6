// libFuzzer target: vtkBTFSampleReader (CanReadFile, then an update) on one
// sample file.
#include "vtkBTFFuzzing.h"
#include "vtkBTFSampleReader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  return vtkbtffuzz::UpdateOnFile<vtkBTFSampleReader>(data, size, "input.exr",
    [](vtkBTFSampleReader* reader, const std::string& file) { reader->CanReadFile(file.c_str()); });
}
