// libFuzzer target: vtkBTFImageFolderReader (CanReadFile, then an update) on
// a folder of one image, the input, named with the extension its first
// bytes suggest (the reader uses the extension's format only); TGA, which
// has no signature, otherwise.
#include "vtkBTFFuzzing.h"
#include "vtkBTFImageFolderReader.h"
#include "vtkNew.h"

#include <OpenImageIO/imageio.h>

#include <cstdio>
#include <cstring>
#include <string>

namespace
{
const char* Extension(const uint8_t* data, size_t size)
{
  struct Magic
  {
    const char* Bytes;
    size_t Length;
    const char* Extension;
  };
  static const Magic magics[] = { { "\x89PNG", 4, "png" }, { "BM", 2, "bmp" }, { "#?", 2, "hdr" },
    { "\x76\x2f\x31\x01", 4, "exr" }, { "II*", 3, "tif" }, { "MM\0*", 4, "tif" },
    { "\xff\xd8", 2, "jpg" }, { "P", 1, "ppm" } };
  for (const Magic& magic : magics)
  {
    if (size >= magic.Length && std::memcmp(data, magic.Bytes, magic.Length) == 0)
    {
      return magic.Extension;
    }
  }
  return "tga";
}
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  static bool once = false;
  if (!once)
  {
    once = true;
    vtkbtffuzz::Initialize();
    // No thread pool: one input at a time, its work on this thread.
    OIIO::attribute("threads", 1);
    OIIO::attribute("exr_threads", 1);
  }
  static std::string previous;
  if (!previous.empty())
  {
    std::remove(previous.c_str());
  }
  previous = vtkbtffuzz::Save(data, size, std::string("tl0_pl0_tv0_pv0.") + Extension(data, size));
  vtkbtffuzz::Timed(data, size,
    [&]
    {
      vtkNew<vtkBTFImageFolderReader> reader;
      reader->CanReadFile(vtkbtffuzz::Folder().c_str());
      reader->SetDirectoryName(vtkbtffuzz::Folder().c_str());
      reader->Update();
    });
  return 0;
}
