// What the libFuzzer targets of the readers share (Testing/Fuzzing, built
// and run by scripts/fuzz.sh): the input as a file, quiet readers, and a
// record of the slowest input.
#ifndef vtkBTFFuzzing_h
#define vtkBTFFuzzing_h

#include "vtkNew.h"

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>

namespace vtkbtffuzz
{
/**
 * Once per process: no error output (every rejected input would print one)
 * and a folder of this process's own for the input files.
 */
void Initialize();

/**
 * The folder of Initialize(), where the input files go.
 */
const std::string& Folder();

/**
 * Write the input to Folder()/name, replacing what was there.
 */
std::string Save(const uint8_t* data, size_t size, const std::string& name);

/**
 * Run read on the input and time it, in wall-clock seconds and in this
 * thread's CPU seconds. When it is the slowest so far in either and
 * VTKBTF_FUZZ_SLOWEST names a file, that file (wall clock) or `<file>.cpu`
 * (CPU time) gets its seconds and `<that file>.input` the input, so that
 * the figures survive however the run ends.
 */
void Timed(const uint8_t* data, size_t size, const std::function<void()>& read);

/**
 * The body of a file reader's target: save the input as Folder()/name and
 * update a new ReaderT on it, timed; prepare(reader, file) runs first (the
 * file name is set).
 */
template <typename ReaderT>
int UpdateOnFile(const uint8_t* data, size_t size, const std::string& name,
  const std::function<void(ReaderT*, const std::string&)>& prepare)
{
  Initialize();
  const std::string file = Save(data, size, name);
  Timed(data, size,
    [&]
    {
      vtkNew<ReaderT> reader;
      reader->SetFileName(file.c_str());
      prepare(reader, file);
      reader->Update();
    });
  return 0;
}
}

#endif
