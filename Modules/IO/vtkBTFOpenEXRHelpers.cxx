#include "vtkBTFOpenEXRHelpers.h"

#include "vtkBTFSampleFileFormat.h"
#include "vtkErrorCode.h"

#include <Iex.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <map>
#include <new>
#include <random>
#include <sstream>
#include <stdexcept>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace vtkBTFOpenEXRHelpers
{
namespace
{
// OpaqueAttribute can only be filled through readValueFrom, so its bytes
// come from this stream.
class MemoryIStream : public Imf::IStream
{
public:
  explicit MemoryIStream(const std::string& bytes)
    : Imf::IStream("memory")
    , Bytes(bytes)
  {
  }
  bool read(char c[], int n) override
  {
    if (n < 0 || this->Position + static_cast<uint64_t>(n) > this->Bytes.size())
    {
      throw std::runtime_error("attribute buffer overrun");
    }
    if (n > 0)
    {
      std::memcpy(c, this->Bytes.data() + this->Position, static_cast<size_t>(n));
    }
    this->Position += static_cast<uint64_t>(n);
    return this->Position < this->Bytes.size();
  }
  uint64_t tellg() override { return this->Position; }
  void seekg(uint64_t pos) override { this->Position = pos; }

private:
  const std::string& Bytes;
  uint64_t Position = 0;
};

std::string ErrnoText()
{
  return std::strerror(errno);
}

// Create `<name>.tmp-XXXXXX` with a random suffix, exclusively: O_EXCL fails
// on anything already there, a symbolic link included, so nothing planted
// at the name is followed. The mode is the usual 0666 less the umask.
vtkBTFIOUtilities::FilePointer CreateTemporary(const std::string& name, std::string& tmp)
{
  static const char letters[] = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789";
  std::random_device device;
  for (int attempt = 0; attempt < 100; ++attempt)
  {
    tmp = name + ".tmp-";
    for (int k = 0; k < 6; ++k)
    {
      tmp += letters[device() % (sizeof(letters) - 1)];
    }
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
    if (fd < 0)
    {
      if (errno == EEXIST)
      {
        continue;
      }
      return nullptr;
    }
    if (std::FILE* file = ::fdopen(fd, "wb"))
    {
      return vtkBTFIOUtilities::FilePointer(file);
    }
    const int error = errno;
    ::close(fd);
    ::unlink(tmp.c_str());
    errno = error;
    return nullptr;
  }
  errno = EEXIST;
  return nullptr;
}
}

//------------------------------------------------------------------------------
CheckedOStream::CheckedOStream(vtkBTFIOUtilities::FilePointer file, const std::string& name)
  : Imf::OStream(name.c_str())
  , File(std::move(file))
{
}

//------------------------------------------------------------------------------
void CheckedOStream::write(const char c[], int n)
{
  this->Check(n >= 0 &&
    std::fwrite(c, 1, static_cast<size_t>(n), this->File.get()) == static_cast<size_t>(n));
}

//------------------------------------------------------------------------------
uint64_t CheckedOStream::tellp()
{
  const off_t position = ::ftello(this->File.get());
  this->Check(position >= 0);
  return static_cast<uint64_t>(position);
}

//------------------------------------------------------------------------------
void CheckedOStream::seekp(uint64_t pos)
{
  this->Check(::fseeko(this->File.get(), static_cast<off_t>(pos), SEEK_SET) == 0);
}

//------------------------------------------------------------------------------
bool CheckedOStream::Close()
{
  std::FILE* file = this->File.release();
  if (!file)
  {
    return false;
  }
  // A full disk may only show when the buffer is flushed or synced.
  bool ok = std::fflush(file) == 0 && ::fsync(::fileno(file)) == 0;
  const int error = errno;
  ok = std::fclose(file) == 0 && ok;
  if (!ok && error)
  {
    errno = error;
  }
  return ok && !this->Failed;
}

//------------------------------------------------------------------------------
void CheckedOStream::Check(bool ok)
{
  if (!ok)
  {
    this->Failed = true;
    throw std::runtime_error("writing the file failed (" + ErrnoText() + ")");
  }
}

//------------------------------------------------------------------------------
Imf::OpaqueAttribute MakeOpaque(const char* type, const std::string& bytes)
{
  Imf::OpaqueAttribute attribute(type);
  MemoryIStream stream(bytes);
  attribute.readValueFrom(stream, static_cast<int>(bytes.size()), 2);
  return attribute;
}

//------------------------------------------------------------------------------
std::string WriteAtomically(const std::string& name,
  const std::function<void(Imf::OStream&)>& write, unsigned long& errorCode)
{
  errorCode = vtkErrorCode::CannotOpenFileError;
  // rename() would replace a device node or FIFO and fail on a directory;
  // a symbolic link is replaced, not followed.
  struct stat existing;
  if (::lstat(name.c_str(), &existing) == 0 && !S_ISREG(existing.st_mode) &&
    !S_ISLNK(existing.st_mode))
  {
    return std::string("the destination exists and is not a regular file (") +
      (S_ISDIR(existing.st_mode) ? "a directory" : "a FIFO, socket or device") +
      "); it is left as it is";
  }
  std::string tmp;
  vtkBTFIOUtilities::FilePointer file = CreateTemporary(name, tmp);
  if (!file)
  {
    const int reason = errno;
    errorCode = reason == ENOENT || reason == ENOTDIR ? vtkErrorCode::FileNotFoundError
      : reason == ENOSPC || reason == EDQUOT          ? vtkErrorCode::OutOfDiskSpaceError
                                                      : vtkErrorCode::CannotOpenFileError;
    return "cannot create a temporary file '" + name + ".tmp-XXXXXX' (" + ErrnoText() + ")";
  }
  std::string error;
  {
    CheckedOStream stream(std::move(file), tmp);
    try
    {
      write(stream);
    }
    catch (const std::exception& e)
    {
      error = e.what();
    }
    catch (...)
    {
      error = "unknown OpenEXR error";
    }
    errorCode = stream.GetFailed() ? vtkErrorCode::OutOfDiskSpaceError : vtkErrorCode::UnknownError;
    if (!stream.Close() && error.empty())
    {
      error = "writing the file failed (" + ErrnoText() + ")";
      errorCode = vtkErrorCode::OutOfDiskSpaceError;
    }
  }
  if (error.empty() && std::rename(tmp.c_str(), name.c_str()) != 0)
  {
    error = "cannot rename '" + tmp + "' to it (" + ErrnoText() + ")";
    errorCode = vtkErrorCode::CannotOpenFileError;
  }
  if (!error.empty())
  {
    ::unlink(tmp.c_str());
  }
  else
  {
    errorCode = vtkErrorCode::NoError;
  }
  return error;
}

//------------------------------------------------------------------------------
InputStream::InputStream(const std::string& name)
  : Imf::IStream(name.c_str())
  , Name(name)
{
}

//------------------------------------------------------------------------------
std::string InputStream::Open()
{
  return vtkBTFIOUtilities::OpenRegularFile(this->Name, this->File, this->FileSize);
}

//------------------------------------------------------------------------------
bool InputStream::read(char c[], int n)
{
  if (!this->File)
  {
    throw Iex::InputExc("the file is not open");
  }
  if (n < 0 || std::fread(c, 1, static_cast<size_t>(n), this->File.get()) != static_cast<size_t>(n))
  {
    throw Iex::InputExc("unexpected end of file");
  }
  return this->tellg() < this->FileSize;
}

//------------------------------------------------------------------------------
uint64_t InputStream::tellg()
{
  const off_t position = this->File ? ::ftello(this->File.get()) : -1;
  if (position < 0)
  {
    throw Iex::InputExc("cannot tell the position in the file");
  }
  return static_cast<uint64_t>(position);
}

//------------------------------------------------------------------------------
void InputStream::seekg(uint64_t pos)
{
  if (!this->File || pos > static_cast<uint64_t>(INT64_MAX) ||
    ::fseeko(this->File.get(), static_cast<off_t>(pos), SEEK_SET) != 0)
  {
    throw Iex::InputExc("cannot seek in the file");
  }
}

//------------------------------------------------------------------------------
void InputStream::clear()
{
  if (this->File)
  {
    std::clearerr(this->File.get());
  }
}

//------------------------------------------------------------------------------
std::string OpenAndParse(InputStream& stream, const std::function<std::string()>& parse)
{
  try
  {
    const std::string problem = stream.Open();
    return problem.empty() ? parse() : problem;
  }
  catch (const std::bad_alloc&)
  {
    return "out of memory while reading the header";
  }
}

//------------------------------------------------------------------------------
int32_t Int32At(const std::string& bytes, size_t offset)
{
  return vtkBTFIOUtilities::FromLittleEndian<int>(bytes.data() + offset);
}

//------------------------------------------------------------------------------
namespace
{
// The bytes of a stream from its start, every read checked against the
// file's size first, so that only a file that shrinks meanwhile throws.
struct Cursor
{
  InputStream& Stream;
  uint64_t Size;
  uint64_t Position = 0;

  bool Read(char* c, uint64_t n)
  {
    if (n > this->Size - this->Position)
    {
      return false;
    }
    if (n > 0)
    {
      this->Stream.read(c, static_cast<int>(n));
    }
    this->Position += n;
    return true;
  }
  bool Skip(uint64_t n)
  {
    if (n > this->Size - this->Position)
    {
      return false;
    }
    this->Position += n;
    this->Stream.seekg(this->Position);
    return true;
  }
  bool AtEnd() const { return this->Position == this->Size; }
};

// The attribute types whose values OpenEXR 3.1 reads by their layout: the
// value must have exactly the bytes that layout takes.
bool ValueHasLayout(const std::string& type)
{
  return type == "chlist" || type == "stringvector" || type == "preview";
}

// Whether OpenEXR reads the value of attribute name of this type, of size
// bytes (value holds them for ValueHasLayout types), as exactly those bytes.
std::string CheckValue(
  const std::string& name, const std::string& type, const std::string& value, int32_t size)
{
  static const std::map<std::string, int32_t> fixedSizes = { { "box2i", 16 }, { "box2f", 16 },
    { "chromaticities", 32 }, { "compression", 1 }, { "deepImageState", 1 }, { "double", 8 },
    { "envmap", 1 }, { "float", 4 }, { "int", 4 }, { "keycode", 28 }, { "lineOrder", 1 },
    { "m33d", 72 }, { "m33f", 36 }, { "m44d", 128 }, { "m44f", 64 }, { "rational", 8 },
    { "tiledesc", 9 }, { "timecode", 8 }, { "v2d", 16 }, { "v2f", 8 }, { "v2i", 8 }, { "v3d", 24 },
    { "v3f", 12 }, { "v3i", 12 } };
  std::ostringstream msg;
  msg << "attribute '" << name << "' of type " << type << " ";
  auto fixed = fixedSizes.find(type);
  if (fixed != fixedSizes.end())
  {
    if (size != fixed->second)
    {
      msg << "has " << size << " bytes, not " << fixed->second;
      return msg.str();
    }
    return std::string();
  }
  if (type == "floatvector" && size % 4 != 0)
  {
    msg << "has " << size << " bytes, not a whole number of floats";
    return msg.str();
  }
  if (type == "idmanifest")
  {
    msg << "is not read by these readers";
    return msg.str();
  }
  if (type == "preview")
  {
    // Width and height, then 4 bytes a pixel.
    const uint64_t pixels = size >= 8
      ? static_cast<uint64_t>(static_cast<uint32_t>(Int32At(value, 0))) *
        static_cast<uint32_t>(Int32At(value, 4))
      : 0;
    if (size < 8 || 8 + 4 * pixels != static_cast<uint64_t>(size))
    {
      msg << "does not hold the pixels its size says";
      return msg.str();
    }
  }
  else if (type == "stringvector")
  {
    // Each string: its length, then its bytes.
    size_t pos = 0;
    while (pos < value.size())
    {
      const int32_t length = pos + 4 <= value.size() ? Int32At(value, pos) : -1;
      if (length < 0 || pos + 4 + static_cast<size_t>(length) > value.size())
      {
        msg << "has a string that does not fit in its " << size << " bytes";
        return msg.str();
      }
      pos += 4 + static_cast<size_t>(length);
    }
  }
  else if (type == "chlist")
  {
    std::map<std::string, int> types;
    const std::string problem = ChannelTypes(RawAttribute{ type, value }, types, true);
    if (!problem.empty())
    {
      return problem;
    }
  }
  return std::string();
}

std::string ScanAttributes(Cursor& file, bool multiPart, const char* fileKind,
  const std::function<bool(const std::string&)>& keep, ScannedHeader& header)
{
  const uint64_t fileSize = header.FileSize;
  const std::string truncated = "the file is truncated inside its OpenEXR header";

  char start[8];
  if (!file.Read(start, 8))
  {
    return fileSize < 4 ? "the file is too short to be an OpenEXR file" : truncated;
  }
  const std::string bytes(start, 8);
  if (Int32At(bytes, 0) != 20000630)
  {
    return "not an OpenEXR file (wrong magic number)";
  }
  const int32_t version = Int32At(bytes, 4);
  if ((version & 0xff) != 2)
  {
    std::ostringstream msg;
    msg << "OpenEXR file format version " << (version & 0xff) << " is not supported";
    return msg.str();
  }
  // Flags: 0x200 single-part tiled, 0x400 long names, 0x800 deep data,
  // 0x1000 multi-part. Without a fileKind, any kind of file is walked.
  if (!fileKind)
  {
    multiPart = (version & 0x1000) != 0;
  }
  else if (!multiPart && (version & (0x200 | 0x800 | 0x1000)))
  {
    return "a tiled, deep or multi-part OpenEXR file is not " + std::string(fileKind);
  }
  else if (multiPart && !(version & 0x1000))
  {
    return "a single-part OpenEXR file is not " + std::string(fileKind) + ", which has parts";
  }
  else if (multiPart && (version & (0x200 | 0x800)))
  {
    return "an OpenEXR file with tiled or deep parts is not " + std::string(fileKind);
  }
  if (version & ~0x14ff)
  {
    return "the OpenEXR version field has unknown flags";
  }
  const size_t maxName = (version & 0x400) ? 255 : 31;

  auto readString = [&](std::string& out) -> bool
  {
    out.clear();
    char c;
    while (file.Read(&c, 1))
    {
      if (c == '\0')
      {
        return true;
      }
      if (out.size() == maxName)
      {
        return false;
      }
      out.push_back(c);
    }
    return false;
  };
  // A multi-part file is a sequence of headers, each ending with an empty
  // attribute name, closed by an empty header (one more null byte).
  for (;;)
  {
    AttributeMap attributes;
    bool empty = true;
    for (;;)
    {
      std::string attributeName, type;
      if (!readString(attributeName))
      {
        return file.AtEnd() ? truncated : "an attribute name in the header is too long";
      }
      if (attributeName.empty())
      {
        break; // the end of this header
      }
      empty = false;
      if (!readString(type) || type.empty())
      {
        return file.AtEnd() ? truncated : "attribute '" + attributeName + "' has a bad type name";
      }
      char sizeBytes[4];
      if (!file.Read(sizeBytes, 4))
      {
        return truncated;
      }
      const int32_t size = Int32At(std::string(sizeBytes, 4), 0);
      if (size < 0 || file.Position + static_cast<uint64_t>(size) > fileSize)
      {
        std::ostringstream msg;
        msg << "attribute '" << attributeName << "' claims " << size << " bytes, but the file "
            << (size < 0 ? "cannot hold a negative size" : "ends before them (truncated?)");
        return msg.str();
      }
      // OpenEXR reads each value by its type, not its size: a value that
      // disagrees with its type would make OpenEXR read the rest of the
      // header from elsewhere than this walk does.
      const bool kept = keep(attributeName);
      std::string value;
      if (kept || ValueHasLayout(type))
      {
        value.assign(static_cast<size_t>(size), '\0');
        if (size > 0 && !file.Read(&value[0], static_cast<uint64_t>(size)))
        {
          return truncated;
        }
      }
      else if (!file.Skip(static_cast<uint64_t>(size)))
      {
        return truncated;
      }
      const std::string problem = CheckValue(attributeName, type, value, size);
      if (!problem.empty())
      {
        return problem;
      }
      if (kept)
      {
        if (attributes.count(attributeName))
        {
          return "attribute '" + attributeName + "' appears twice in a header";
        }
        attributes[attributeName] = RawAttribute{ type, std::move(value) };
      }
    }
    if (empty)
    {
      if (!multiPart || header.Parts.empty())
      {
        return "the OpenEXR header is empty";
      }
      break; // the empty header that ends a multi-part file's headers
    }
    header.Parts.push_back(std::move(attributes));
    if (!multiPart)
    {
      break;
    }
  }
  header.HeaderEnd = file.Position;
  return std::string();
}
}

//------------------------------------------------------------------------------
std::string ScanHeader(InputStream& stream, bool multiPart, const char* fileKind,
  const std::function<bool(const std::string&)>& keep, ScannedHeader& header)
{
  header = ScannedHeader();
  header.FileSize = stream.Size();
  Cursor file{ stream, header.FileSize };
  try
  {
    stream.clear();
    stream.seekg(0);
    return ScanAttributes(file, multiPart, fileKind, keep, header);
  }
  catch (const std::bad_alloc&)
  {
    throw; // OpenAndParse's message
  }
  catch (const std::exception& e)
  {
    return std::string("the file cannot be read (") + e.what() + "; did it change?)";
  }
}

//------------------------------------------------------------------------------
std::string FindAttribute(const AttributeMap& attributes, const char* name, const char* type,
  const RawAttribute*& out, const std::string& where)
{
  auto it = attributes.find(name);
  if (it == attributes.end())
  {
    return where + " has no " + std::string(name) + " attribute";
  }
  if (it->second.Type != type)
  {
    return "the " + std::string(name) + " attribute in " + where + " is of type '" +
      it->second.Type + "', expected '" + type + "'";
  }
  out = &it->second;
  return std::string();
}

//------------------------------------------------------------------------------
std::string DataWindow(const RawAttribute& attribute, int32_t window[4])
{
  if (attribute.Bytes.size() != 16)
  {
    return "the dataWindow attribute is not 4 ints";
  }
  for (int i = 0; i < 4; ++i)
  {
    window[i] = Int32At(attribute.Bytes, 4 * i);
  }
  return std::string();
}

//------------------------------------------------------------------------------
std::string LosslessCompression(const RawAttribute& attribute, int& linesPerBlock, double& maxRatio)
{
  if (attribute.Bytes.size() != 1)
  {
    return "the compression attribute is not one byte";
  }
  linesPerBlock = 1;
  maxRatio = 1.0;
  const int compression = static_cast<unsigned char>(attribute.Bytes[0]);
  switch (compression)
  {
    case 0: // none
      break;
    case 1: // RLE: at most 128 bytes from 2
      maxRatio = 64.0;
      break;
    case 2: // ZIPS
    case 3: // ZIP; deflate expands at most 1032 times
      linesPerBlock = compression == 3 ? 16 : 1;
      maxRatio = 1100.0;
      break;
    default:
    {
      std::ostringstream msg;
      msg << "OpenEXR compression " << compression
          << " is not one of the lossless ones this reader accepts (none, RLE, ZIPS, ZIP)";
      return msg.str();
    }
  }
  return std::string();
}

//------------------------------------------------------------------------------
std::string ChannelTypes(
  const RawAttribute& attribute, std::map<std::string, int>& types, bool allowSubsampled)
{
  // chlist: per channel a name, then pixel type, pLinear + 3 reserved bytes,
  // x and y sampling; an empty name ends it.
  types.clear();
  const std::string& bytes = attribute.Bytes;
  size_t pos = 0;
  for (;;)
  {
    const size_t nul = bytes.find('\0', pos);
    if (nul == std::string::npos)
    {
      return "the channel list is malformed";
    }
    const std::string channel = bytes.substr(pos, nul - pos);
    pos = nul + 1;
    if (channel.empty())
    {
      // OpenEXR reads the list up to this end, whatever its size says.
      if (pos != bytes.size())
      {
        return "the channel list is malformed";
      }
      break;
    }
    if (channel.size() > 255)
    {
      return "the channel list has a name longer than 255 bytes";
    }
    if (pos + 16 > bytes.size())
    {
      return "the channel list is malformed";
    }
    const int32_t type = Int32At(bytes, pos);
    if (!allowSubsampled && (Int32At(bytes, pos + 8) != 1 || Int32At(bytes, pos + 12) != 1))
    {
      return "channel " + channel + " is subsampled";
    }
    types[channel] = type;
    pos += 16;
  }
  return std::string();
}

//------------------------------------------------------------------------------
PartHeader::PartHeader(const AttributeMap& attributes, const std::string& part)
  : Attributes(attributes)
  , Part(part)
  , WhereText(part.empty() ? "the header" : "the header of part '" + part + "'")
{
}

//------------------------------------------------------------------------------
std::string PartHeader::Find(const char* name, const char* type, const RawAttribute*& out) const
{
  return FindAttribute(this->Attributes, name, type, out, this->WhereText);
}

//------------------------------------------------------------------------------
std::string PartHeader::FormatTag(const char* name, const char* tag, const char* fileKind) const
{
  if (!this->Has(name))
  {
    return "an OpenEXR file without the " + std::string(name) + " tag, not " + fileKind;
  }
  const RawAttribute* attribute = nullptr;
  std::string problem = this->Find(name, "string", attribute);
  if (problem.empty() && attribute->Bytes != tag)
  {
    problem =
      "the " + std::string(name) + " tag is '" + attribute->Bytes + "', expected '" + tag + "'";
  }
  return problem;
}

//------------------------------------------------------------------------------
std::string PartHeader::Version(
  const char* name, int oldest, int newest, const char* format, int& version) const
{
  const RawAttribute* attribute = nullptr;
  const std::string problem = this->Find(name, "int", attribute);
  if (!problem.empty())
  {
    return problem;
  }
  version = attribute->Bytes.size() == 4 ? Int32At(attribute->Bytes, 0) : -1;
  if (version < oldest || version > newest)
  {
    std::ostringstream msg;
    msg << format << " version " << version << " is not supported (this reader reads version";
    if (oldest == newest)
    {
      msg << " " << newest << ")";
    }
    else
    {
      msg << "s " << oldest << " to " << newest << ")";
    }
    return msg.str();
  }
  return std::string();
}

//------------------------------------------------------------------------------
std::string PartHeader::Int(const char* name, int& value) const
{
  const RawAttribute* attribute = nullptr;
  const std::string problem = this->Find(name, "int", attribute);
  if (!problem.empty())
  {
    return problem;
  }
  if (attribute->Bytes.size() != 4)
  {
    return "the " + std::string(name) + " attribute is not one int";
  }
  value = Int32At(attribute->Bytes, 0);
  return std::string();
}

//------------------------------------------------------------------------------
std::string PartHeader::Doubles(const std::string& name, const char* type, int64_t count,
  bool finite, std::vector<double>& values, const std::string& expected) const
{
  const RawAttribute* attribute = nullptr;
  const std::string problem = this->Find(name.c_str(), type, attribute);
  if (!problem.empty())
  {
    return problem;
  }
  const size_t bytes = attribute->Bytes.size();
  if ((count >= 0 && bytes != 8 * static_cast<uint64_t>(count)) || bytes % 8 != 0)
  {
    std::ostringstream msg;
    msg << "the " << name << " attribute holds " << bytes << " bytes, expected ";
    if (count < 0)
    {
      msg << "a whole number of doubles";
    }
    else
    {
      msg << (expected.empty() ? std::to_string(count) + " doubles" : expected) << " (" << 8 * count
          << " bytes)";
    }
    return msg.str();
  }
  values = vtkBTFSampleFileFormat::DecodeDoubles(attribute->Bytes.data(), bytes / 8);
  for (double v : values)
  {
    if (finite && !std::isfinite(v))
    {
      return "the " + name + " attribute holds a value that is not finite";
    }
  }
  return std::string();
}

//------------------------------------------------------------------------------
std::string PartHeader::AngularGrid(
  const char* name, const char* type, int images, const char* whose, bool& has, int grid[4]) const
{
  has = false;
  if (!this->Has(name))
  {
    return std::string();
  }
  const RawAttribute* attribute = nullptr;
  const std::string problem = this->Find(name, type, attribute);
  if (!problem.empty())
  {
    return problem;
  }
  if (attribute->Bytes.size() != 16)
  {
    return "the " + std::string(name) + " attribute is not 4 ints";
  }
  int64_t product = 1;
  for (int d = 0; d < 4; ++d)
  {
    grid[d] = Int32At(attribute->Bytes, 4 * d);
    // Each factor at most the images keeps the product from overflowing.
    if (grid[d] < 1 || grid[d] > images)
    {
      product = -1;
      break;
    }
    product *= grid[d];
  }
  if (product != images)
  {
    std::ostringstream msg;
    msg << "the angular grid " << grid[0] << " x " << grid[1] << " x " << grid[2] << " x "
        << grid[3] << " does not have " << whose << " " << images << " images";
    return msg.str();
  }
  has = true;
  return std::string();
}

//------------------------------------------------------------------------------
std::string PartHeader::DataWindow(int64_t width, int64_t height, const std::string& against) const
{
  const RawAttribute* attribute = nullptr;
  int32_t window[4];
  std::string problem = this->Find("dataWindow", "box2i", attribute);
  if (problem.empty())
  {
    problem = vtkBTFOpenEXRHelpers::DataWindow(*attribute, window);
  }
  if (problem.empty() &&
    (window[0] != 0 || window[1] != 0 || window[2] != width - 1 || window[3] != height - 1))
  {
    std::ostringstream msg;
    msg << "the data window (" << window[0] << ", " << window[1] << ") - (" << window[2] << ", "
        << window[3] << ")" << (this->Part.empty() ? "" : " of part '" + this->Part + "'")
        << " does not match " << against << ", which needs (0, 0) - (" << width - 1 << ", "
        << height - 1 << ")";
    problem = msg.str();
  }
  return problem;
}

//------------------------------------------------------------------------------
std::string PartHeader::Compression(int& linesPerBlock, double& maxRatio) const
{
  const RawAttribute* attribute = nullptr;
  const std::string problem = this->Find("compression", "compression", attribute);
  return problem.empty() ? LosslessCompression(*attribute, linesPerBlock, maxRatio) : problem;
}

//------------------------------------------------------------------------------
std::string PartHeader::Channels(std::map<std::string, int>& types) const
{
  const RawAttribute* attribute = nullptr;
  const std::string problem = this->Find("channels", "chlist", attribute);
  return problem.empty() ? ChannelTypes(*attribute, types) : problem;
}

//------------------------------------------------------------------------------
std::string CheckPixelData(
  const ScannedHeader& header, uint64_t chunks, double pixelBytes, const std::string& claim)
{
  const uint64_t tablesEnd = header.HeaderEnd + 8 * chunks;
  std::ostringstream msg;
  if (tablesEnd > header.FileSize)
  {
    msg << "the file is truncated: it ends inside its offset tables (" << header.FileSize
        << " bytes, the tables of " << chunks << " chunks end at " << tablesEnd << ")";
    return msg.str();
  }
  if (pixelBytes > static_cast<double>(header.FileSize - tablesEnd))
  {
    msg << "the header claims " << claim << ", more than the file's " << header.FileSize
        << " bytes can hold";
    return msg.str();
  }
  return std::string();
}

//------------------------------------------------------------------------------
std::string CheckChunks(
  InputStream& stream, uint64_t tablesStart, uint64_t fileSize, uint64_t chunks, bool multiPart)
{
  const uint64_t tablesEnd = tablesStart + 8 * chunks;
  const uint64_t prefix = multiPart ? 12 : 8;
  std::ostringstream msg;
  if (chunks > fileSize / 8 || tablesEnd > fileSize)
  {
    msg << "the file is truncated: it ends inside its offset tables";
    return msg.str();
  }
  try
  {
    std::vector<char> table(static_cast<size_t>(8 * chunks));
    stream.seekg(tablesStart);
    // Imf::IStream::read takes an int: a table of 2 GiB or more in pieces.
    constexpr size_t piece = size_t(1) << 30;
    for (size_t done = 0; done < table.size(); done += piece)
    {
      stream.read(table.data() + done, static_cast<int>(std::min(piece, table.size() - done)));
    }
    for (uint64_t k = 0; k < chunks; ++k)
    {
      const uint64_t offset = vtkBTFIOUtilities::FromLittleEndian<uint64_t>(&table[8 * k]);
      if (offset < tablesEnd || offset > fileSize || fileSize - offset < prefix)
      {
        msg << "the file is truncated or damaged: chunk " << k << " at offset " << offset
            << " is not within its " << fileSize << " bytes after the offset tables";
        return msg.str();
      }
      char bytes[4];
      stream.seekg(offset + prefix - 4);
      stream.read(bytes, 4);
      const int32_t size = vtkBTFIOUtilities::FromLittleEndian<int32_t>(bytes);
      if (size < 0 || static_cast<uint64_t>(size) > fileSize - offset - prefix)
      {
        msg << "the file is truncated or damaged: chunk " << k << " at offset " << offset
            << " holds " << size << " bytes, more than the file's " << fileSize << " bytes";
        return msg.str();
      }
    }
  }
  catch (const std::exception& e)
  {
    return std::string("the offset tables cannot be read (") + e.what() + ")";
  }
  return std::string();
}

//------------------------------------------------------------------------------
std::string CheckForeignHeader(InputStream& stream, double maxRatio)
{
  ScannedHeader header;
  std::string problem = ScanHeader(
    stream, false, nullptr,
    [](const std::string& name) { return name == "dataWindow" || name == "channels"; }, header);
  for (size_t p = 0; problem.empty() && p < header.Parts.size(); ++p)
  {
    const std::string where = "the header of part " + std::to_string(p);
    const RawAttribute* attribute = nullptr;
    int32_t window[4];
    std::map<std::string, int> types;
    if (!(problem = FindAttribute(header.Parts[p], "dataWindow", "box2i", attribute, where))
           .empty() ||
      !(problem = DataWindow(*attribute, window)).empty() ||
      !(problem = FindAttribute(header.Parts[p], "channels", "chlist", attribute, where)).empty() ||
      !(problem = ChannelTypes(*attribute, types, true)).empty())
    {
      break;
    }
    // In 64 bits: the corners may be anything.
    const int64_t width = static_cast<int64_t>(window[2]) - window[0] + 1;
    const int64_t height = static_cast<int64_t>(window[3]) - window[1] + 1;
    // Two bytes a value at the least (half); this also bounds the offset
    // tables, one entry per chunk of scanlines or tile.
    const double bytes = static_cast<double>(width) * static_cast<double>(height) *
      static_cast<double>(std::max<size_t>(types.size(), 1)) * 2.0;
    if (width < 1 || height < 1 ||
      bytes > maxRatio * static_cast<double>(header.FileSize - header.HeaderEnd))
    {
      std::ostringstream msg;
      msg << "the data window (" << window[0] << ", " << window[1] << ") - (" << window[2] << ", "
          << window[3] << ") of part " << p << " with " << types.size()
          << " channels claims more pixels than the file's " << header.FileSize
          << " bytes can hold: the header is damaged";
      problem = msg.str();
    }
  }
  return problem;
}
}
