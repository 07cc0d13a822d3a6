// libFuzzer target: vtkBTFUBO2014ModelReader (CanReadFile, then an update) on
// one .btf file.
#include "vtkBTFFuzzing.h"
#include "vtkBTFUBO2014ModelReader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  return vtkbtffuzz::UpdateOnFile<vtkBTFUBO2014ModelReader>(data, size, "input.btf",
    [](vtkBTFUBO2014ModelReader* reader, const std::string& file)
    { reader->CanReadFile(file.c_str()); });
}
