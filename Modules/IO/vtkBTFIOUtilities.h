/**
 * File helpers shared by the vtkbtf readers (private header, not installed,
 * not wrapped).
 *
 * OpenRegularFile() opens a file for reading only if it is a regular file:
 * the open does not block (a FIFO would wait for a writer forever), and the
 * opened descriptor is checked, so that what is read is what was checked.
 *
 * FromLittleEndian() and ToLittleEndian() are the readers' and writers'
 * one byte-order codec (vtkByteSwap) for the little-endian values of the
 * file formats.
 */

#ifndef vtkBTFIOUtilities_h
#define vtkBTFIOUtilities_h

#include "vtkByteSwap.h"

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>

namespace vtkBTFIOUtilities
{
struct FileCloser
{
  void operator()(std::FILE* file) const { std::fclose(file); }
};
using FilePointer = std::unique_ptr<std::FILE, FileCloser>;

/**
 * Open name for reading. A directory, FIFO, socket or device is refused
 * (without blocking), and so is a missing or unreadable file. Gives the
 * open file and its size in bytes; returns an empty string or the problem
 * ("it is a directory, not a file", "it is not a regular file (a FIFO,
 * socket or device)", "the file does not exist or cannot be opened (...)").
 */
std::string OpenRegularFile(const std::string& name, FilePointer& file, uint64_t& size);

/**
 * The largest number of times a lossless coding that the readers meet can
 * shrink pixels: deflate (PNG, OpenEXR ZIP) stays below 1032:1. A header
 * that claims more pixels than this times its file's bytes is damaged.
 */
constexpr double MaximumCompressionRatio = 1100.0;

/**
 * The value of type T (an integer or floating-point type vtkByteSwap knows)
 * stored little-endian in the sizeof(T) bytes at bytes.
 */
template <typename T>
T FromLittleEndian(const void* bytes)
{
  T value;
  std::memcpy(&value, bytes, sizeof(T));
  vtkByteSwap::SwapLE(&value);
  return value;
}

/**
 * Store value little-endian in the sizeof(T) bytes at bytes.
 */
template <typename T>
void ToLittleEndian(T value, void* bytes)
{
  vtkByteSwap::SwapLE(&value);
  std::memcpy(bytes, &value, sizeof(T));
}
}

#endif
