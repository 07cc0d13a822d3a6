/**
 * @class   vtkBTFSampleReader
 * @brief   Read a BTF sample written by vtkBTFSampleWriter.
 *
 * The output is a BTF sample (see vtkBTFSample): dimensions (X, Y, M), the
 * `BTF` float RGB array, the `ViewDirections` and `LightDirections` arrays
 * exactly as written (doubles) and the `AngularGrid` when the file has one.
 * RequestInformation reads only the file's header.
 *
 * Every inconsistency is an error that names the file and the problem, and
 * the output is left empty: a file that is not OpenEXR, an OpenEXR file
 * without the vtkbtf tag or of another version, missing or ill-sized
 * attributes, a data window that does not match the dimensions, counts that
 * overflow or claim more data than the file holds, a truncated file, NaN or
 * infinite values (the error names the image, texel and channel), and
 * directions that are not unit vectors on the upper hemisphere or do not
 * match the `AngularGrid` (vtkBTFSample::Validate).
 *
 * Before OpenEXR sees the file, the reader walks the header itself and checks
 * every size in it against the file's length, so a damaged header cannot make
 * OpenEXR allocate or seek beyond what the file holds (the pixels of a
 * ZIP-compressed file can be up to about 1100 times its bytes), and the
 * sample against the machine's memory (vtkBTFSample::CheckSize). Only a
 * regular file is read (a FIFO or device is refused without waiting), and
 * OpenEXR reads the very file that was checked. A failed allocation is an
 * error, not an abort.
 *
 * @sa vtkBTFSampleWriter
 */

#ifndef vtkBTFSampleReader_h
#define vtkBTFSampleReader_h

#include "vtkBTFIOModule.h" // For export macro
#include "vtkImageAlgorithm.h"

class VTKBTFIO_EXPORT vtkBTFSampleReader : public vtkImageAlgorithm
{
public:
  static vtkBTFSampleReader* New();
  vtkTypeMacro(vtkBTFSampleReader, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Name of the file to read.
   */
  vtkSetFilePathMacro(FileName);
  vtkGetFilePathMacro(FileName);
  ///@}

  /**
   * 1 if name's header is that of a readable vtkbtf sample file, checked as
   * an update checks it, and its offset tables point to chunks that lie
   * within the file (a file cut anywhere is refused; the pixels are not
   * decoded), else 0 (no error message). A missing file, a directory or a
   * FIFO (refused without waiting) is 0. Never throws.
   */
  int CanReadFile(const char* name);

  /**
   * The file name extension (".exr") and a description of the format, as
   * VTK's readers give them.
   */
  const char* GetFileExtensions() { return ".exr"; }
  const char* GetDescriptiveName() { return "vtkbtf BTF sample file (OpenEXR)"; }

  /**
   * Pixel type of the file seen by the last information pass:
   * vtkBTFSampleWriter::FLOAT32 (0) or HALF (1); -1 before or after a failure.
   */
  vtkGetMacro(FilePixelType, int);

protected:
  vtkBTFSampleReader();
  ~vtkBTFSampleReader() override;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName = nullptr;
  int FilePixelType = -1;

private:
  vtkBTFSampleReader(const vtkBTFSampleReader&) = delete;
  void operator=(const vtkBTFSampleReader&) = delete;
};

#endif
