/**
 * OpenEXR helpers shared by the vtkbtf file writers and readers (private
 * header, not installed, not wrapped).
 *
 * Writing: WriteAtomically() writes through a stream that notices a failed
 * write into `<name>.tmp-<pid>` and renames it onto the name only when the
 * file is complete; MakeOpaque() builds the opaque attributes that hold
 * arrays of doubles and ints.
 *
 * Reading: ScanHeader() walks an OpenEXR header (single-part or multi-part)
 * itself, checking every size against the file's length before OpenEXR
 * opens the file, so that a damaged header cannot make OpenEXR allocate or
 * seek beyond what the file holds. The other functions decode the standard
 * attributes the readers check (data window, compression, channel list).
 */

#ifndef vtkBTFOpenEXRHelpers_h
#define vtkBTFOpenEXRHelpers_h

#include <ImfIO.h>
#include <ImfOpaqueAttribute.h>

#include <cstdint>
#include <fstream>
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
  explicit CheckedOStream(const std::string& name);
  bool IsOpen() const { return this->File.is_open(); }
  void write(const char c[], int n) override;
  uint64_t tellp() override;
  void seekp(uint64_t pos) override;
  /** Close the file; false if any write failed. */
  bool Close();

private:
  void Check();
  std::ofstream File;
  bool Failed = false;
};

/**
 * An opaque attribute of the given type name holding bytes.
 */
Imf::OpaqueAttribute MakeOpaque(const char* type, const std::string& bytes);

/**
 * Run write on a stream into `<name>.tmp-<pid>`, then rename that onto name.
 * Exceptions thrown by write are caught. On any failure the temporary file
 * is removed (an older file called name is left as it was) and the problem
 * is returned; on success an empty string.
 */
std::string WriteAtomically(
  const std::string& name, const std::function<void(Imf::OStream&)>& write);

//------------------------------------------------------------------------------
// Reading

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
 * Walk the header of the OpenEXR file name: magic number, version field,
 * then the attribute list of each part, keeping the attributes for which
 * keep(name) is true (the others are skipped, their sizes checked). With
 * multiPart false, the file must be a single-part scanline file; with
 * multiPart true, a multi-part file without deep or tiled parts in the
 * version field. fileKind names what the file should be in messages
 * ("a vtkbtf sample file"). Returns an empty string or the problem.
 */
std::string ScanHeader(const std::string& name, bool multiPart, const char* fileKind,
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
 * 2 float). Subsampled channels are refused.
 */
std::string ChannelTypes(const RawAttribute& attribute, std::map<std::string, int>& types);
}

#endif
