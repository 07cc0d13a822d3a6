/**
 * @class   vtkBTFUBO2014ModelReader
 * @brief   Reads a UBO2014 `.btf` file as a vtkBTFModel, without decoding.
 *
 * A UBO2014 file is itself a factorization (see vtkBTFUBO2014Reader): per
 * channel, U (images x C) and S V^T (texels x C). This reader maps it onto
 * the model: the PAFs are the rows of U, the geometry maps the rows of
 * S V^T (singular values already merged, as in the model), the spectrum the
 * stored singular values. Channels with fewer components than the largest
 * are padded with zero terms. The colour model follows the file: RGB, Bonn's
 * log-YUV (DFMF colour model 11), or log-RGB (FMF with dynamic range
 * reduction); when the file's values lack the light cosine (cosine flag 0),
 * the model's LightCosineFactor is on, so that the model evaluates to what
 * vtkBTFUBO2014Reader decodes. The directions are the file's irregular ones
 * (no AngularGrid): reparameterize a decoded sample to render on the GPU.
 *
 * Values are converted to float; double files lose their extra precision,
 * and a value beyond the range of a float is an error naming it.
 */

#ifndef vtkBTFUBO2014ModelReader_h
#define vtkBTFUBO2014ModelReader_h

#include "vtkBTFIOModule.h" // For export macro
#include "vtkBTFModelAlgorithm.h"

class VTKBTFIO_EXPORT vtkBTFUBO2014ModelReader : public vtkBTFModelAlgorithm
{
public:
  static vtkBTFUBO2014ModelReader* New();
  vtkTypeMacro(vtkBTFUBO2014ModelReader, vtkBTFModelAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The `.btf` file to read.
   */
  vtkSetFilePathMacro(FileName);
  vtkGetFilePathMacro(FileName);
  ///@}

  /**
   * 1 if name's header reads as a supported UBO2014 file, 0 otherwise
   * (vtkBTFUBO2014Reader::CanReadFile: the content, never only the name).
   */
  int CanReadFile(const char* name);

  ///@{
  /**
   * The format's file extension and name (the conventions of
   * vtkImageReader2).
   */
  const char* GetFileExtensions() { return ".btf"; }
  const char* GetDescriptiveName() { return "UBO2014 BTF (University of Bonn .btf) as a model"; }
  ///@}

protected:
  vtkBTFUBO2014ModelReader();
  ~vtkBTFUBO2014ModelReader() override;

  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  char* FileName = nullptr;

private:
  vtkBTFUBO2014ModelReader(const vtkBTFUBO2014ModelReader&) = delete;
  void operator=(const vtkBTFUBO2014ModelReader&) = delete;
};

#endif
