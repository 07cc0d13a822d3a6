/**
 * @class   vtkBTFSampleWriter
 * @brief   Write a BTF sample to a lossless OpenEXR file.
 *
 * The input is a BTF sample (see vtkBTFSample), checked with
 * vtkBTFSample::Validate before anything is written. The file is one
 * single-part scanline OpenEXR image, ZIP compressed, of X x (Y * M) pixels
 * with channels R, G, B: the M images stacked top to bottom, image 0 first,
 * each upright (its texel row y = 0 is its bottom scanline). The header
 * holds a format tag and version, the dimensions, the view and light
 * directions as doubles and the `AngularGrid` when the sample has one;
 * vtkBTFSampleReader reads it back.
 *
 * With PixelType FLOAT32 the round trip is bit-exact. With HALF each value is
 * rounded to the nearest half (ties to even) and the reader returns exactly
 * that half; values too large for a half (above 65504) are an error, as are
 * non-finite values in either type. The directions are always exact.
 *
 * The file is first written to a new temporary file `<FileName>.tmp-XXXXXX`
 * (a random suffix, created exclusively: nothing planted there is followed)
 * and renamed onto FileName only when complete, so a failed write (a full
 * disk, a file-size limit, a read-only or missing folder) leaves no file and
 * an older file of that name untouched. A FileName that exists and is not a
 * regular file (a FIFO, a device) is refused and left alone.
 *
 * As a vtkWriter, Write() returns 1 on success and 0 on failure, and
 * GetErrorCode() tells the kind of failure: NoFileNameError (no FileName),
 * FileNotFoundError (the folder does not exist), CannotOpenFileError (the
 * destination is refused, or the folder is read-only), OutOfDiskSpaceError
 * (a write failed: a full disk, a file-size limit), UnknownError (no input,
 * an input that is not a valid sample, or a value the pixel type cannot
 * hold); vtkErrorCode::NoError after a success. Each failure also gives an
 * error message naming the file.
 *
 * @sa vtkBTFSampleReader
 */

#ifndef vtkBTFSampleWriter_h
#define vtkBTFSampleWriter_h

#include "vtkBTFIOModule.h" // For export macro
#include "vtkWriter.h"

class VTKBTFIO_EXPORT vtkBTFSampleWriter : public vtkWriter
{
public:
  static vtkBTFSampleWriter* New();
  vtkTypeMacro(vtkBTFSampleWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum PixelTypes
  {
    FLOAT32 = 0,
    HALF = 1
  };

  ///@{
  /**
   * Name of the file to write.
   */
  vtkSetFilePathMacro(FileName);
  vtkGetFilePathMacro(FileName);
  ///@}

  ///@{
  /**
   * Pixel type of the file: FLOAT32 (default, exact) or HALF.
   */
  vtkSetClampMacro(PixelType, int, FLOAT32, HALF);
  vtkGetMacro(PixelType, int);
  void SetPixelTypeToFloat32() { this->SetPixelType(FLOAT32); }
  void SetPixelTypeToHalf() { this->SetPixelType(HALF); }
  ///@}

  /**
   * Write the input to FileName. Returns 1 on success, 0 on failure (with an
   * error message, an ErrorCode, and no file left behind).
   */
  int Write() override;

protected:
  vtkBTFSampleWriter();
  ~vtkBTFSampleWriter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  vtkTypeBool ProcessRequest(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  void WriteData() override;

  char* FileName = nullptr;
  int PixelType = FLOAT32;

private:
  vtkBTFSampleWriter(const vtkBTFSampleWriter&) = delete;
  void operator=(const vtkBTFSampleWriter&) = delete;
};

#endif
