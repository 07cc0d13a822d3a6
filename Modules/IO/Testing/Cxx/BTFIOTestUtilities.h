// Helpers shared by the OpenEXR file tests of Modules/IO: running a reader
// with its errors captured, editing a file's bytes and headers, and the
// writers' behaviour next to hostile files.
#ifndef BTFIOTestUtilities_h
#define BTFIOTestUtilities_h

#include "vtkCommand.h"
#include "vtkErrorCode.h"
#include "vtkExecutive.h"
#include "vtkNew.h"
#include "vtkSmartPointer.h"
#include "vtkTestErrorObserver.h"

#include <ImfHeader.h>

#include <cerrno>
#include <csignal>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <iterator>
#include <map>
#include <string>
#include <system_error>

#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/wait.h>
#include <unistd.h>

namespace btfiotest
{
// The folder for a test's files: a fresh subfolder, named after the test
// and its process, of the folder ctest gives the test (-T: the build's
// Testing/Temporary, where the Python tests write too), which the test
// removes at its end. Empty, with the reason on std::cerr, when it cannot be
// made.
inline std::filesystem::path WorkFolder(const std::string& test, int argc, char* argv[])
{
  std::filesystem::path base = ".";
  for (int i = 1; i + 1 < argc; ++i)
  {
    if (std::string(argv[i]) == "-T")
    {
      base = argv[i + 1];
    }
  }
  const auto folder = base / (test + "-" + std::to_string(getpid()));
  std::error_code error;
  std::filesystem::remove_all(folder, error);
  std::filesystem::create_directories(folder, error);
  if (error)
  {
    std::cerr << "cannot make " << folder << ": " << error.message() << "\n";
    return {};
  }
  return folder;
}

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
// (isEmpty(output)), and ReaderT::CanReadFile must refuse it. Prints how often each kind of message
// came (the text after the file name, up to a digit, quote or parenthesis), to show that each stage
// of the file is hit.
template <typename ReaderT, typename OutputT, typename IsEmpty>
bool EveryTruncationFails(const std::string& bytes, const std::string& prefix, size_t stride,
  const std::string& name, IsEmpty isEmpty)
{
  std::map<std::string, int> kinds;
  for (size_t length = 0; length < bytes.size(); length += stride)
  {
    Save(prefix, bytes.substr(0, length));
    const Result<OutputT> result = Read<ReaderT, OutputT>(prefix);
    vtkNew<ReaderT> probe;
    if (!result.Failed || !isEmpty(result.Output.Get()) ||
      result.Message.find("'" + prefix + "'") == std::string::npos ||
      probe->CanReadFile(prefix.c_str()))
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

// With VTKBTF_FUZZ_SEEDS set (scripts/fuzz.sh sets it), a copy of file
// (up to 64 KiB, the fuzz runs' input size) goes into that folder's
// subfolder target, as a seed of the fuzz target of that name
// (Testing/Fuzzing), named by a hash of its bytes.
inline void KeepSeed(const std::string& target, const std::string& file)
{
  const char* seeds = std::getenv("VTKBTF_FUZZ_SEEDS");
  if (!seeds || !*seeds)
  {
    return;
  }
  const std::string bytes = Bytes(file);
  if (bytes.empty() || bytes.size() > 65536)
  {
    return;
  }
  const std::filesystem::path dir = std::filesystem::path(seeds) / target;
  std::filesystem::create_directories(dir);
  Save((dir / std::to_string(std::hash<std::string>()(bytes))).string(), bytes);
}

// header without its attribute name. Imf::Header::erase would do, but in
// OpenEXR 3.1.5 it does not free the attribute (LeakSanitizer reports it).
inline void Erase(Imf::Header& header, const std::string& name)
{
  Imf::Header kept;
  for (auto it = header.begin(); it != header.end(); ++it)
  {
    if (name != it.name())
    {
      kept.insert(it.name(), it.attribute());
    }
  }
  header = kept;
}

// The files in dir whose names start with stem.
inline int CountFiles(const std::filesystem::path& dir, const std::string& stem)
{
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
  {
    count += entry.path().filename().string().rfind(stem, 0) == 0 ? 1 : 0;
  }
  return count;
}

// A writer, write(file, &message, &code) giving its result, its error
// message and its ErrorCode, next to hostile files in dir: a symbolic link
// planted at the old predictable temporary name `<file>.tmp-<pid>` is not
// followed (and the write gives vtkErrorCode::NoError); a FIFO or (as root)
// a device node at the destination is refused and left as it is
// (CannotOpenFileError); under a file-size limit (in a child process:
// OutOfDiskSpaceError) and, unless root, in a read-only folder
// (CannotOpenFileError) the write fails with the system's reason and leaves
// the older file as it was.
inline bool WriterResistsHostileFiles(const std::filesystem::path& dir,
  const std::function<int(const std::string&, std::string*, unsigned long*)>& write)
{
  namespace fs = std::filesystem;
  bool ok = true;
  std::string message;
  unsigned long code = vtkErrorCode::UnknownError;

  const std::string victim = (dir / "victim.txt").string();
  Save(victim, "keep me");
  const std::string linked = (dir / "linked.exr").string();
  const std::string planted = linked + ".tmp-" + std::to_string(getpid());
  fs::create_symlink(victim, planted);
  if (!write(linked, &message, &code) || code != vtkErrorCode::NoError ||
    Bytes(victim) != "keep me" || !fs::is_symlink(planted) ||
    !fs::is_regular_file(fs::symlink_status(linked)))
  {
    std::cerr << "a link at the old temporary name was followed or the write failed: '" << message
              << "'\n";
    ok = false;
  }
  fs::remove(planted);

  auto refused = [&](const std::string& file, const char* what, fs::file_type type)
  {
    const bool failed = !write(file, &message, &code);
    if (!failed || code != vtkErrorCode::CannotOpenFileError ||
      message.find("the destination exists and is not a regular file") == std::string::npos ||
      fs::symlink_status(file).type() != type ||
      CountFiles(dir, fs::path(file).filename().string()) != 1)
    {
      std::cerr << "writing onto " << what << ": '" << message << "'\n";
      return false;
    }
    return true;
  };
  const std::string fifo = (dir / "fifo.exr").string();
  if (mkfifo(fifo.c_str(), 0600) != 0)
  {
    std::cerr << "cannot make a FIFO: " << std::strerror(errno) << "\n";
    return false;
  }
  ok &= refused(fifo, "a FIFO", fs::file_type::fifo);
  const std::string device = (dir / "null.exr").string();
  if (mknod(device.c_str(), S_IFCHR | 0666, makedev(1, 3)) == 0)
  {
    ok &= refused(device, "a device node", fs::file_type::character);
  }
  else
  {
    std::cout << "no device node test (mknod: " << std::strerror(errno) << ")\n";
  }

  const std::string limited = (dir / "limited.exr").string();
  if (!write(limited, &message, &code))
  {
    std::cerr << "cannot write " << limited << ": " << message << "\n";
    return false;
  }
  const std::string before = Bytes(limited);
  const pid_t child = fork();
  if (child == 0)
  {
    // Past the limit a write fails with EFBIG (SIGXFSZ would kill).
    std::signal(SIGXFSZ, SIG_IGN);
    const rlim_t half = static_cast<rlim_t>(before.size() / 2);
    const struct rlimit limit = { half, half };
    const bool failed = setrlimit(RLIMIT_FSIZE, &limit) == 0 && !write(limited, &message, &code);
    const bool said = message.find(std::strerror(EFBIG)) != std::string::npos &&
      code == vtkErrorCode::OutOfDiskSpaceError;
    if (!failed || !said)
    {
      std::cerr << "under a file-size limit: '" << message << "', ErrorCode " << code << "\n";
    }
    _exit(failed && said ? 0 : 1);
  }
  int status = -1;
  if (child < 0 || waitpid(child, &status, 0) != child || !WIFEXITED(status) ||
    WEXITSTATUS(status) != 0 || Bytes(limited) != before || CountFiles(dir, "limited.exr") != 1)
  {
    std::cerr << "a write under a file-size limit did not fail cleanly\n";
    ok = false;
  }

  if (geteuid() != 0)
  {
    const fs::path readOnly = dir / "read-only";
    fs::create_directories(readOnly);
    const std::string file = (readOnly / "file.exr").string();
    fs::permissions(readOnly, fs::perms::owner_read | fs::perms::owner_exec);
    if (write(file, &message, &code) || code != vtkErrorCode::CannotOpenFileError ||
      message.find(std::strerror(EACCES)) == std::string::npos ||
      CountFiles(readOnly, "file.exr") != 0)
    {
      std::cerr << "a read-only folder: '" << message << "'\n";
      ok = false;
    }
    fs::permissions(readOnly, fs::perms::owner_all);
  }
  return ok;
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
