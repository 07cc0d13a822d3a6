#include "vtkBTFOpenEXRHelpers.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <system_error>

#ifdef _WIN32
#include <process.h>
#define vtkBTFGetPid _getpid
#else
#include <unistd.h>
#define vtkBTFGetPid getpid
#endif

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
}

//------------------------------------------------------------------------------
CheckedOStream::CheckedOStream(const std::string& name)
  : Imf::OStream(name.c_str())
  , File(name, std::ios::binary | std::ios::out | std::ios::trunc)
{
}

//------------------------------------------------------------------------------
void CheckedOStream::write(const char c[], int n)
{
  this->File.write(c, n);
  this->Check();
}

//------------------------------------------------------------------------------
uint64_t CheckedOStream::tellp()
{
  return static_cast<uint64_t>(this->File.tellp());
}

//------------------------------------------------------------------------------
void CheckedOStream::seekp(uint64_t pos)
{
  this->File.seekp(static_cast<std::streamoff>(pos));
  this->Check();
}

//------------------------------------------------------------------------------
bool CheckedOStream::Close()
{
  this->File.close();
  return !this->Failed && !this->File.fail();
}

//------------------------------------------------------------------------------
void CheckedOStream::Check()
{
  if (!this->File)
  {
    this->Failed = true;
    throw std::runtime_error("writing the file failed (" + std::string(std::strerror(errno)) + ")");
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
std::string WriteAtomically(
  const std::string& name, const std::function<void(Imf::OStream&)>& write)
{
  std::ostringstream tmpName;
  tmpName << name << ".tmp-" << vtkBTFGetPid();
  const std::string tmp = tmpName.str();
  std::string error;
  {
    CheckedOStream stream(tmp);
    if (!stream.IsOpen())
    {
      return "cannot create the temporary file '" + tmp + "' (" + std::strerror(errno) + ")";
    }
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
    if (!stream.Close() && error.empty())
    {
      error = "writing the file failed";
    }
  }
  if (error.empty())
  {
#ifdef _WIN32
    std::remove(name.c_str()); // rename does not replace on Windows
#endif
    if (std::rename(tmp.c_str(), name.c_str()) != 0)
    {
      error = "cannot rename '" + tmp + "' to it (" + std::strerror(errno) + ")";
    }
  }
  if (!error.empty())
  {
    std::remove(tmp.c_str());
  }
  return error;
}

//------------------------------------------------------------------------------
int32_t Int32At(const std::string& bytes, size_t offset)
{
  uint32_t bits = 0;
  for (int b = 0; b < 4; ++b)
  {
    bits |= static_cast<uint32_t>(static_cast<unsigned char>(bytes[offset + b])) << (8 * b);
  }
  return static_cast<int32_t>(bits);
}

//------------------------------------------------------------------------------
std::string ScanHeader(const std::string& name, bool multiPart, const char* fileKind,
  const std::function<bool(const std::string&)>& keep, ScannedHeader& header)
{
  header = ScannedHeader();
  std::error_code ec;
  if (std::filesystem::is_directory(name, ec))
  {
    return "it is a directory, not a file";
  }
  std::ifstream file(name, std::ios::binary);
  if (!file)
  {
    return "the file does not exist or cannot be opened";
  }
  file.seekg(0, std::ios::end);
  const std::streamoff end = file.tellg();
  file.seekg(0, std::ios::beg);
  if (end < 0 || !file)
  {
    return "the file cannot be read";
  }
  header.FileSize = static_cast<uint64_t>(end);
  const uint64_t fileSize = header.FileSize;
  const std::string truncated = "the file is truncated inside its OpenEXR header";

  char start[8];
  if (!file.read(start, 8))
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
  // 0x1000 multi-part.
  if (!multiPart && (version & (0x200 | 0x800 | 0x1000)))
  {
    return "a tiled, deep or multi-part OpenEXR file is not " + std::string(fileKind);
  }
  if (multiPart && !(version & 0x1000))
  {
    return "a single-part OpenEXR file is not " + std::string(fileKind) + ", which has parts";
  }
  if (multiPart && (version & (0x200 | 0x800)))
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
    while (file.get(c))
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
        return file.eof() ? truncated : "an attribute name in the header is too long";
      }
      if (attributeName.empty())
      {
        break; // the end of this header
      }
      empty = false;
      if (!readString(type) || type.empty())
      {
        return file.eof() ? truncated : "attribute '" + attributeName + "' has a bad type name";
      }
      char sizeBytes[4];
      if (!file.read(sizeBytes, 4))
      {
        return truncated;
      }
      const int32_t size = Int32At(std::string(sizeBytes, 4), 0);
      const uint64_t position = static_cast<uint64_t>(file.tellg());
      if (size < 0 || position + static_cast<uint64_t>(size) > fileSize)
      {
        std::ostringstream msg;
        msg << "attribute '" << attributeName << "' claims " << size << " bytes, but the file "
            << (size < 0 ? "cannot hold a negative size" : "ends before them (truncated?)");
        return msg.str();
      }
      if (keep(attributeName))
      {
        if (attributes.count(attributeName))
        {
          return "attribute '" + attributeName + "' appears twice in a header";
        }
        RawAttribute& attribute = attributes[attributeName];
        attribute.Type = type;
        attribute.Bytes.assign(static_cast<size_t>(size), '\0');
        if (size > 0 && !file.read(&attribute.Bytes[0], size))
        {
          return truncated;
        }
      }
      else
      {
        file.seekg(size, std::ios::cur);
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
  header.HeaderEnd = static_cast<uint64_t>(file.tellg());
  return std::string();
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
std::string ChannelTypes(const RawAttribute& attribute, std::map<std::string, int>& types)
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
      break;
    }
    if (pos + 16 > bytes.size())
    {
      return "the channel list is malformed";
    }
    const int32_t type = Int32At(bytes, pos);
    if (Int32At(bytes, pos + 8) != 1 || Int32At(bytes, pos + 12) != 1)
    {
      return "channel " + channel + " is subsampled";
    }
    types[channel] = type;
    pos += 16;
  }
  return std::string();
}
}
