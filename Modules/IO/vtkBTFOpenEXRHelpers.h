/**
 * OpenEXR helpers shared by the vtkbtf file writers and readers (private
 * header, not installed, not wrapped).
 *
 * Writing: WriteAtomically() writes through a stream that notices a failed
 * write into a new temporary file beside the destination and renames it onto
 * the name only when the file is complete; MakeOpaque() builds the opaque
 * attributes that hold arrays of doubles and ints.
 *
 * Reading: InputStream opens a regular file (never a FIFO or device, see
 * vtkBTFIOUtilities) for both the readers' own header walk and OpenEXR, so
 * that OpenEXR reads the very file that was checked. ScanHeader() walks an
 * OpenEXR header (single-part or multi-part) itself, checking every size
 * against the file's length before OpenEXR reads it, so that a damaged
 * header cannot make OpenEXR allocate or seek beyond what the file holds.
 * The other functions decode the standard attributes the readers check
 * (data window, compression, channel list).
 */

#ifndef vtkBTFOpenEXRHelpers_h
#define vtkBTFOpenEXRHelpers_h

#include "vtkBTFIOUtilities.h"

#include <ImfIO.h>
#include <ImfOpaqueAttribute.h>

#include <cstdint>
#include <cstdio>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace vtkBTFOpenEXRHelpers
{
//------------------------------------------------------------------------------
// Writing

/**
 * An output stream that remembers a failure: OpenEXR's output files write
 * their offset tables in their destructors and swallow any exception, so a
 * failed final write (disk full) would otherwise go unnoticed.
 */
class CheckedOStream : public Imf::OStream
{
public:
  /** Write into file, which name names in messages. */
  CheckedOStream(vtkBTFIOUtilities::FilePointer file, const std::string& name);
  void write(const char c[], int n) override;
  uint64_t tellp() override;
  void seekp(uint64_t pos) override;
  /**
   * Flush the file to the disk and close it; false if any write failed
   * (errno tells why).
   */
  bool Close();
  /** Whether a write, tell or seek on the file failed. */
  bool GetFailed() const { return this->Failed; }

private:
  void Check(bool ok);
  vtkBTFIOUtilities::FilePointer File;
  bool Failed = false;
};

/**
 * An opaque attribute of the given type name holding bytes.
 */
Imf::OpaqueAttribute MakeOpaque(const char* type, const std::string& bytes);

/**
 * Run write on a stream into a new temporary file `<name>.tmp-XXXXXX` (a
 * random suffix; created exclusively, so a file or link planted there is
 * never followed or overwritten), then rename that onto name. If name
 * exists, it must be a regular file or a symbolic link (the link is
 * replaced, not followed): a directory, FIFO, socket or device there is
 * refused before anything is written. Exceptions thrown by write are caught. On any failure
 * the temporary file is removed (an older file called name is left as it
 * was) and the problem is returned; on success an empty string.
 *
 * errorCode gets the vtkErrorCode of the result, for the writers'
 * ErrorCode: NoError; FileNotFoundError when the folder does not exist;
 * CannotOpenFileError when the destination is refused or the temporary
 * file cannot be created or renamed (a read-only folder); OutOfDiskSpaceError
 * when a write, flush or sync fails (a full disk, a file-size limit: VTK's
 * writers give this code to any failed write); UnknownError when write
 * itself throws (a value the file cannot hold).
 */
std::string WriteAtomically(const std::string& name,
  const std::function<void(Imf::OStream&)>& write, unsigned long& errorCode);

//------------------------------------------------------------------------------
// Reading

/**
 * A regular file opened for reading, as OpenEXR's input stream.
 */
class InputStream : public Imf::IStream
{
public:
  explicit InputStream(const std::string& name);
  /** Open the file (vtkBTFIOUtilities::OpenRegularFile); "" or the problem. */
  std::string Open();
  /** The file's size when it was opened. */
  uint64_t Size() const { return this->FileSize; }
  bool read(char c[], int n) override;
  uint64_t tellg() override;
  void seekg(uint64_t pos) override;
  void clear() override;

private:
  std::string Name;
  vtkBTFIOUtilities::FilePointer File;
  uint64_t FileSize = 0;
};

/**
 * Open stream, then return parse() (which checks its header), or the
 * problem; a failed allocation is a message too.
 */
std::string OpenAndParse(InputStream& stream, const std::function<std::string()>& parse);

/** The little-endian int32 at offset of bytes (which must hold 4 there). */
int32_t Int32At(const std::string& bytes, size_t offset);

struct RawAttribute
{
  std::string Type;
  std::string Bytes;
};
using AttributeMap = std::map<std::string, RawAttribute>;

struct ScannedHeader
{
  /** The attributes kept, per part (one part for a single-part file). */
  std::vector<AttributeMap> Parts;
  /** Where the offset tables start. */
  uint64_t HeaderEnd = 0;
  uint64_t FileSize = 0;
};

/**
 * Walk the header of the OpenEXR file open in stream (from its start; the
 * stream is left after the header): magic number, version field,
 * then the attribute list of each part, keeping the attributes for which
 * keep(name) is true (the others are skipped, their sizes checked). With
 * multiPart false, the file must be a single-part scanline file; with
 * multiPart true, a multi-part file without deep or tiled parts in the
 * version field. fileKind names what the file should be in messages
 * ("a vtkbtf sample file"); without one (nullptr), any kind of file is
 * walked, multi-part or not as its version field says. Returns an empty
 * string or the problem.
 */
std::string ScanHeader(InputStream& stream, bool multiPart, const char* fileKind,
  const std::function<bool(const std::string&)>& keep, ScannedHeader& header);

/**
 * Find attribute name of the given type in attributes. where names the
 * header in messages ("the header", "the header of part 'pafs'"). Returns an
 * empty string (and sets out) or the problem.
 */
std::string FindAttribute(const AttributeMap& attributes, const char* name, const char* type,
  const RawAttribute*& out, const std::string& where = "the header");

/**
 * Decode a box2i data window: xMin, yMin, xMax, yMax.
 */
std::string DataWindow(const RawAttribute& attribute, int32_t window[4]);

/**
 * Accept only the lossless compressions a reader can bound: none, RLE, ZIPS,
 * ZIP. Gives the scanlines per block and a bound on how many times larger
 * the pixels can be than the bytes that hold them.
 */
std::string LosslessCompression(
  const RawAttribute& attribute, int& linesPerBlock, double& maxRatio);

/**
 * Decode a channel list into channel name -> pixel type (0 uint, 1 half,
 * 2 float). Subsampled channels are refused unless allowSubsampled.
 */
std::string ChannelTypes(
  const RawAttribute& attribute, std::map<std::string, int>& types, bool allowSubsampled = false);

/**
 * The checks the vtkbtf sample and model readers make on one part's
 * attributes, as ScanHeader kept them. Each returns an empty string or the
 * problem, naming the attribute and, in a multi-part file, the part.
 */
class PartHeader
{
public:
  /** part names the part in messages; empty for a single-part file. */
  explicit PartHeader(const AttributeMap& attributes, const std::string& part = std::string());

  bool Has(const char* name) const { return this->Attributes.count(name) != 0; }
  /** "the header" or "the header of part 'pafs'". */
  const std::string& Where() const { return this->WhereText; }

  /** The attribute name of the given type (FindAttribute). */
  std::string Find(const char* name, const char* type, const RawAttribute*& out) const;
  /**
   * The string attribute name is tag; fileKind names the file the tag says
   * ("a vtkbtf model file").
   */
  std::string FormatTag(const char* name, const char* tag, const char* fileKind) const;
  /**
   * The int attribute name is a version in [oldest, newest]; format names
   * the format ("vtkbtf model file").
   */
  std::string Version(
    const char* name, int oldest, int newest, const char* format, int& version) const;
  /** One int. */
  std::string Int(const char* name, int& value) const;
  /**
   * An opaque array of little-endian doubles of the given type: count of
   * them (any whole number when count < 0), each finite when finite is
   * true. expected describes count in messages ("3 doubles for each of the
   * 16 images"); empty, it says "<count> doubles".
   */
  std::string Doubles(const std::string& name, const char* type, int64_t count, bool finite,
    std::vector<double>& values, const std::string& expected = std::string()) const;
  /**
   * The optional angular grid attribute (4 little-endian int32 of the given
   * type): has tells whether there is one; if so, its product must be
   * images, which whose ("the model's") names in messages.
   */
  std::string AngularGrid(const char* name, const char* type, int images, const char* whose,
    bool& has, int grid[4]) const;
  /**
   * The data window is (0, 0) - (width - 1, height - 1); against names what
   * sets that size ("the model", "the dimensions 5 x 4 x 16").
   */
  std::string DataWindow(int64_t width, int64_t height, const std::string& against) const;
  /** A lossless compression (LosslessCompression). */
  std::string Compression(int& linesPerBlock, double& maxRatio) const;
  /** The channel list, channel name -> Imf::PixelType (ChannelTypes). */
  std::string Channels(std::map<std::string, int>& types) const;

private:
  const AttributeMap& Attributes;
  std::string Part;
  std::string WhereText;
};

/**
 * After the headers of a scanned file come its offset tables, 8 bytes per
 * chunk of the given number, then the pixels: the tables must fit in the
 * file, and pixelBytes (the decoded pixels of every part divided by their
 * parts' compression bound) must fit in what is left. claim describes the
 * pixels in messages ("a model of 5 x 4 texels, ...").
 */
std::string CheckPixelData(
  const ScannedHeader& header, uint64_t chunks, double pixelBytes, const std::string& claim);

/**
 * The offset tables of a scanline file open in stream, chunks entries from
 * tablesStart (ScannedHeader::HeaderEnd), and the chunks they point to:
 * each chunk's own header (part number in a multi-part file, first
 * scanline, byte count) and its bytes must lie after the tables and within
 * the file's fileSize bytes. A file cut anywhere after its header fails
 * here (its pixels are not decoded). Returns an empty string or the
 * problem; never throws.
 */
std::string CheckChunks(
  InputStream& stream, uint64_t tablesStart, uint64_t fileSize, uint64_t chunks, bool multiPart);

/**
 * For an OpenEXR file that another library (OpenImageIO) is to read, of any
 * kind (tiled, deep, multi-part): walk its headers as ScanHeader does, every
 * attribute size checked against the file's length, then check each part's
 * data window and channels against what the file can hold (2 bytes a value
 * at the least, at most maxRatio times the bytes after the headers, which
 * also bounds the offset tables), so that OpenEXR allocates nothing a
 * damaged header asks for. Returns an empty string or the problem.
 */
std::string CheckForeignHeader(InputStream& stream, double maxRatio);
}

#endif
