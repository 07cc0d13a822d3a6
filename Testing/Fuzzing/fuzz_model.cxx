// libFuzzer target: vtkBTFModelReader (CanReadFile, then an update) on one
// model file.
#include "vtkBTFFuzzing.h"
#include "vtkBTFModelReader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  return vtkbtffuzz::UpdateOnFile<vtkBTFModelReader>(data, size, "input.exr",
    [](vtkBTFModelReader* reader, const std::string& file) { reader->CanReadFile(file.c_str()); });
}
