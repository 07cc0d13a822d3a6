#include "vtkBTFIOUtilities.h"

#include <cerrno>
#include <cstring>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace vtkBTFIOUtilities
{
//------------------------------------------------------------------------------
std::string OpenRegularFile(const std::string& name, FilePointer& file, uint64_t& size)
{
  file.reset();
  size = 0;
  // O_NONBLOCK: opening a FIFO for reading would otherwise wait for a writer.
  const int fd = ::open(name.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0)
  {
    return "the file does not exist or cannot be opened (" + std::string(std::strerror(errno)) +
      ")";
  }
  auto fail = [fd](const std::string& what)
  {
    ::close(fd);
    return what;
  };
  auto unreadable = [&fail]()
  { return fail("the file cannot be read (" + std::string(std::strerror(errno)) + ")"); };
  struct stat info;
  if (::fstat(fd, &info) != 0)
  {
    return unreadable();
  }
  if (S_ISDIR(info.st_mode))
  {
    return fail("it is a directory, not a file");
  }
  if (!S_ISREG(info.st_mode))
  {
    return fail("it is not a regular file (a FIFO, socket or device)");
  }
  // Reads of a regular file never block; clear the flag all the same.
  const int flags = ::fcntl(fd, F_GETFL);
  if (flags < 0 || ::fcntl(fd, F_SETFL, flags & ~O_NONBLOCK) != 0)
  {
    return unreadable();
  }
  std::FILE* opened = ::fdopen(fd, "rb");
  if (!opened)
  {
    return unreadable();
  }
  file.reset(opened);
  size = static_cast<uint64_t>(info.st_size);
  return std::string();
}
}
