/**
 * @class   vtkBTFModelReader
 * @brief   Read a BTF model written by vtkBTFModelWriter.
 *
 * The output is the vtkBTFModel exactly as written: every geometry map and
 * PAF value bit-identical (for Int8, each value is rebuilt as
 * static_cast<float>(level * scale), as vtkBTFQuantize makes it), the
 * spectra, scales, colour model and transform, light-cosine flag,
 * quantization and tiling, and in the field data `ViewDirections`,
 * `LightDirections` (doubles), `AngularGrid` and `TotalEnergy` when the
 * file has them. RequestInformation reads only the file's header.
 *
 * Every inconsistency is an error that names the file and the problem, and
 * the output is left empty: a file that is not OpenEXR, not multi-part, or
 * without the vtkbtf model tag or of another version (version 1, whose
 * Int8 models held half levels, is read for Float32 and Float16 models
 * only; an Int8 model of version 1 is refused, naming the version); a
 * missing part,
 * channel or attribute; attributes of the wrong type or size (for the
 * model's sizes); a data window, pixel type or chunk count that does not
 * match; counts that claim more data than the file holds; a truncated
 * file; NaN or infinite values (named by part, channel, term and texel or
 * image); nonzero bytes after an Int8 model's last term; and directions
 * that are not those of a BTF sample (vtkBTFSample::Validate).
 *
 * Before OpenEXR sees the file, the reader walks all its headers itself and
 * checks every size in them against the file's length, so the memory it
 * takes is bounded by the file: a few times the model (the pixels of a
 * ZIP-compressed file can be up to about 1100 times its bytes). Only a
 * regular file is read (a FIFO or device is refused without waiting), and
 * OpenEXR reads the very file that was checked. A failed allocation is an
 * error, not an abort. An Int8 level whose value with its term's scale
 * overflows a float is an error.
 *
 * @sa vtkBTFModelWriter
 */

#ifndef vtkBTFModelReader_h
#define vtkBTFModelReader_h

#include "vtkBTFIOModule.h" // For export macro
#include "vtkBTFModelAlgorithm.h"

class VTKBTFIO_EXPORT vtkBTFModelReader : public vtkBTFModelAlgorithm
{
public:
  static vtkBTFModelReader* New();
  vtkTypeMacro(vtkBTFModelReader, vtkBTFModelAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Name of the file to read.
   */
  vtkSetFilePathMacro(FileName);
  vtkGetFilePathMacro(FileName);
  ///@}

  /**
   * 1 if name's header is that of a readable vtkbtf model file, checked as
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
  const char* GetDescriptiveName() { return "vtkbtf BTF model file (OpenEXR)"; }

protected:
  vtkBTFModelReader();
  ~vtkBTFModelReader() override;

  int RequestInformation(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  char* FileName = nullptr;

private:
  vtkBTFModelReader(const vtkBTFModelReader&) = delete;
  void operator=(const vtkBTFModelReader&) = delete;
};

#endif
