// Helpers shared by the OpenEXR file tests of Modules/IO: running a reader
// with its errors captured, and editing a file's bytes.
#ifndef BTFIOTestUtilities_h
#define BTFIOTestUtilities_h

#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkNew.h"
#include "vtkSmartPointer.h"
#include "vtkTestErrorObserver.h"

#include <cstdint>
#include <fstream>
#include <iostream>
#include <iterator>
#include <map>
#include <string>

namespace btfiotest
{
// A reader's output and the error it reported, if any.
template <typename OutputT>
struct Result
{
  bool Failed = false;
  std::string Message;
  vtkSmartPointer<OutputT> Output;
};

// Update a new ReaderT on file, its errors (and its executive's) captured.
template <typename ReaderT, typename OutputT>
Result<OutputT> Read(const std::string& file)
{
  vtkNew<ReaderT> reader;
  vtkNew<vtkTest::ErrorObserver> errors;
  reader->AddObserver(vtkCommand::ErrorEvent, errors);
  reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
  reader->SetFileName(file.c_str());
  reader->Update();
  Result<OutputT> result;
  result.Failed = errors->GetError();
  result.Message = errors->GetErrorMessage();
  result.Output = reader->GetOutput();
  return result;
}

inline std::string Bytes(const std::string& file)
{
  std::ifstream in(file, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

inline void Save(const std::string& file, const std::string& bytes)
{
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

// Offset of the value of the nth (from 0) attribute `name` of type `type`
// in an OpenEXR file's bytes, or npos.
inline size_t ValueOffset(
  const std::string& bytes, const std::string& name, const std::string& type, int nth = 0)
{
  const std::string key = name + '\0' + type + '\0';
  size_t at = bytes.find(key);
  for (int i = 0; i < nth && at != std::string::npos; ++i)
  {
    at = bytes.find(key, at + 1);
  }
  return at == std::string::npos ? at : at + key.size() + 4;
}

// Every prefix of a file's bytes (lengths 0, stride, 2 stride, ...), saved
// as `prefix`, must fail with an error naming it and leave an empty output
// (isEmpty(output)). Prints how often each kind of message came (the text
// after the file name, up to a digit, quote or parenthesis), to show that
// each stage of the file is hit.
template <typename ReaderT, typename OutputT, typename IsEmpty>
bool EveryTruncationFails(const std::string& bytes, const std::string& prefix, size_t stride,
  const std::string& name, IsEmpty isEmpty)
{
  std::map<std::string, int> kinds;
  for (size_t length = 0; length < bytes.size(); length += stride)
  {
    Save(prefix, bytes.substr(0, length));
    const Result<OutputT> result = Read<ReaderT, OutputT>(prefix);
    if (!result.Failed || !isEmpty(result.Output.Get()) ||
      result.Message.find("'" + prefix + "'") == std::string::npos)
    {
      std::cerr << name << " truncated to " << length << " of " << bytes.size()
                << " bytes: no clean failure (" << result.Message << ")\n";
      return false;
    }
    std::string kind = result.Message.substr(result.Message.find("': ") + 3);
    kind = kind.substr(0, kind.find_first_of("0123456789('\n"));
    ++kinds[kind];
  }
  std::cout << name << " (" << bytes.size() << " bytes) truncations:\n";
  for (const auto& kind : kinds)
  {
    std::cout << "  " << kind.second << " x " << kind.first << "\n";
  }
  return true;
}

// Overwrite 4 bytes at offset with a little-endian int32.
inline void PutInt(std::string& bytes, size_t offset, int32_t value)
{
  const uint32_t bits = static_cast<uint32_t>(value);
  for (int b = 0; b < 4; ++b)
  {
    bytes[offset + b] = static_cast<char>((bits >> (8 * b)) & 0xff);
  }
}
}

#endif
