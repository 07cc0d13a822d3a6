/**
 * @class   vtkBTFModelWriter
 * @brief   Write a BTF model to a lossless multi-part OpenEXR file.
 *
 * The input is a vtkBTFModel (vtkBTFFactorize, vtkBTFQuantize,
 * vtkBTFUBO2014ModelReader). The file has two parts: "geometry", the
 * geometry maps as a Width x Height image with one channel per colour
 * channel and term (`c0.t00`, `c0.t01`, ..., `c2.t04`), and "pafs", the
 * PAFs in their volume layout (on an AngularGrid the paper's PAF volume
 * texture as a (n_sv n_tv) x (n_sl n_tl) image; for irregular directions a
 * 1 x M image, one scanline per image). The header holds everything else:
 * format tag and version, sizes, colour model and transform, light-cosine
 * flag, quantization, tiling, the full spectrum of every channel, the
 * per-term scales, the field data's TotalEnergy when present, the
 * AngularGrid when present and the view and light directions as doubles.
 * vtkBTFModelFileFormat.h describes the layout; vtkBTFModelReader reads it
 * back.
 *
 * The pixel type follows the model's quantization, and the round trip is
 * bit-exact in each: FLOAT for Float32; HALF for Float16; for Int8, one
 * byte a level, four levels packed into each 32-bit UINT channel (the sign
 * of a zero kept), with the double scales in the header. A
 * Float16 model must hold only half values, and an Int8 model only values
 * that are an integer in [-127, 127] times their term's scale (what
 * vtkBTFQuantize produces); anything else is an error, as are NaN or
 * infinite values and arrays whose sizes disagree with the model's.
 *
 * The file is first written to a new temporary file `<FileName>.tmp-XXXXXX`
 * (a random suffix, created exclusively: nothing planted there is followed)
 * and renamed onto FileName only when complete, so a failed write (a full
 * disk, a file-size limit, a read-only or missing folder) leaves no file and
 * an older file of that name untouched. A FileName that exists and is not a
 * regular file (a FIFO, a device) is refused and left alone. Other field
 * data arrays of the model are not stored. The bytes written depend only on
 * the model. The writer
 * makes no terms request (vtkBTFModelAlgorithm::REQUESTED_TERMS), so its
 * input gives every term, whatever another consumer asked for before.
 *
 * As a vtkWriter, Write() returns 1 on success and 0 on failure, and
 * GetErrorCode() tells the kind of failure: NoFileNameError (no FileName),
 * FileNotFoundError (the folder does not exist), CannotOpenFileError (the
 * destination is refused, or the folder is read-only), OutOfDiskSpaceError
 * (a write failed: a full disk, a file-size limit), UnknownError (no input,
 * or a model the file cannot hold: see above); vtkErrorCode::NoError after
 * a success. Each failure also gives an error message naming the file.
 *
 * @sa vtkBTFModelReader vtkBTFModel
 */

#ifndef vtkBTFModelWriter_h
#define vtkBTFModelWriter_h

#include "vtkBTFIOModule.h" // For export macro
#include "vtkWriter.h"

class vtkBTFModel;

class VTKBTFIO_EXPORT vtkBTFModelWriter : public vtkWriter
{
public:
  static vtkBTFModelWriter* New();
  vtkTypeMacro(vtkBTFModelWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Name of the file to write.
   */
  vtkSetFilePathMacro(FileName);
  vtkGetFilePathMacro(FileName);
  ///@}

  /**
   * Write the input to FileName. Returns 1 on success, 0 on failure (with an
   * error message, an ErrorCode, and no file left behind).
   */
  int Write() override;

  /**
   * Size on disk in bytes of the file the last successful Write() produced;
   * 0 before and after a failure.
   */
  vtkGetMacro(FileSize, vtkTypeInt64);

  /**
   * Bytes a BTF sample of the model's size takes uncompressed in float32 RGB
   * (Width * Height * M * 3 * 4), to compare the file size with.
   */
  static vtkTypeInt64 GetRawSampleSize(vtkBTFModel* model);

protected:
  vtkBTFModelWriter();
  ~vtkBTFModelWriter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  vtkTypeBool ProcessRequest(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  void WriteData() override;

  char* FileName = nullptr;
  vtkTypeInt64 FileSize = 0;

private:
  vtkBTFModelWriter(const vtkBTFModelWriter&) = delete;
  void operator=(const vtkBTFModelWriter&) = delete;
};

#endif
