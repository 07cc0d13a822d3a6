// libFuzzer target: vtkBTFUBO2014Reader (CanReadFile, then an update) on one
// .btf file, both outputs (the decoded sample on port 0 also produces the
// factors on port 1).
#include "vtkBTFFuzzing.h"
#include "vtkBTFUBO2014Reader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  return vtkbtffuzz::UpdateOnFile<vtkBTFUBO2014Reader>(data, size, "input.btf",
    [](vtkBTFUBO2014Reader* reader, const std::string& file)
    {
      reader->CanReadFile(file.c_str());
      // A factorized file decodes to far more than its size; the cap keeps
      // a valid but huge sample below libFuzzer's memory limit.
      reader->SetMaximumSampleSize(256 << 20);
    });
}
