/**
 * @class   vtkBTFImageFolderReader
 * @brief   Read a BTF sample from a folder of images named by their angles.
 *
 * The folder holds one image per (light, view) pair, named UTIA style by the
 * four angles in degrees, e.g. `tl15_pl0_tv30_pv60.png` or
 * `tl015_pl000_tv030_pv060.png`. A file is used when its name without its
 * last extension contains a match of the regular expression
 *
 *     tl(-?[0-9]+(\.[0-9]+)?)_pl(-?[0-9]+(\.[0-9]+)?)_tv(-?[0-9]+(\.[0-9]+)?)_pv(-?[0-9]+(\.[0-9]+)?)
 *
 * (the first match counts, so a prefix or suffix is allowed). Other files,
 * names starting with `.`, and anything that is not a regular file are
 * ignored and counted in NumberOfIgnoredFiles. theta is the tilt from the normal
 * (+z) and must lie in [0, 90]; phi the azimuth from +x; the directions are
 * (sin theta cos phi, sin theta sin phi, cos theta) in the local frame.
 *
 * Images are ordered by (theta_l, phi_l, theta_v, phi_v), compared as numbers, the last
 * varying fastest: lights outer, views inner, as in the AngularGrid order.
 * The output has no `AngularGrid` array even when the directions happen to
 * form one.
 *
 * Each image is read with OpenImageIO by the format that its extension
 * names (.png, .exr, .hdr, .tif, .jpg, ...: any format OpenImageIO reads); a
 * file whose contents are not of that format is an error, so no file is
 * handed to a decoder it was not named for.
 * 8- and 16-bit (and other integer) images are taken as sRGB and decoded to
 * linear with the exact sRGB transfer function (c <= 0.04045 ? c / 12.92 :
 * ((c + 0.055) / 1.055)^2.4, c = value / max); floating-point images (EXR,
 * HDR) are taken as linear. One- and two-channel images are grey (plus
 * alpha) and replicated to RGB; channels after the third (alpha) are
 * dropped. Image row 0 is the top of the picture, so it becomes texel row
 * Y - 1 (VTK's y runs up, as vtkPNGReader does). The values are then
 * multiplied by Scale.
 *
 * Errors, each naming the folder and the file: a missing directory, no
 * matching image, two files with the same four angles, theta outside [0, 90],
 * an image OpenImageIO cannot read, images of different sizes, a header
 * that claims more pixels than 1100 times its file's bytes (no lossless
 * coding is that compact, see vtkBTFIOUtilities.h: such a header is
 * damaged), a sample larger than the machine's memory, NaN or infinite
 * values, a Scale that is not finite, and, with RequireAllPairs on (the
 * default), a light that lacks an image for one of the views seen with
 * other lights. Every image's header is checked in the information pass,
 * before the sample is allocated; a failed allocation is an error, not an
 * abort.
 */

#ifndef vtkBTFImageFolderReader_h
#define vtkBTFImageFolderReader_h

#include "vtkBTFIOModule.h" // For export macro
#include "vtkImageAlgorithm.h"

#include <string> // For the error messages

class VTKBTFIO_EXPORT vtkBTFImageFolderReader : public vtkImageAlgorithm
{
public:
  static vtkBTFImageFolderReader* New();
  vtkTypeMacro(vtkBTFImageFolderReader, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The folder to read.
   */
  vtkSetFilePathMacro(DirectoryName);
  vtkGetFilePathMacro(DirectoryName);
  ///@}

  /**
   * 1 if name is a folder with at least one file named like an image of
   * this reader (with no tilt outside [0, 90]) and the first of them in the
   * output's order opens as the format its extension names, with a header
   * its file can hold (the image's content: its signature and header, read
   * by that format's decoder), 0 otherwise: a missing folder, a file, a
   * folder with no such image, or whose first image is foreign, truncated
   * before its header ends or damaged. The other images are not opened (an
   * update checks every header). Never throws.
   */
  int CanReadFile(const char* name);

  ///@{
  /**
   * The reader takes a folder, so no file extension is its own (""): the
   * images may be of any format OpenImageIO reads. GetDescriptiveName
   * follows vtkImageReader2's convention.
   */
  const char* GetFileExtensions() { return ""; }
  const char* GetDescriptiveName() { return "vtkbtf BTF image folder (tl_pl_tv_pv images)"; }
  ///@}

  ///@{
  /**
   * Factor applied to every linear value (a calibration of measured data).
   * Default 1.
   */
  vtkSetMacro(Scale, double);
  vtkGetMacro(Scale, double);
  ///@}

  ///@{
  /**
   * Require an image for every pair of a light and a view that occur in the
   * folder (a full measurement, as UTIA's). Default on; turn it off for a
   * sparse set of pairs.
   */
  vtkSetMacro(RequireAllPairs, bool);
  vtkGetMacro(RequireAllPairs, bool);
  vtkBooleanMacro(RequireAllPairs, bool);
  ///@}

  /**
   * Number of images found by the last information pass.
   */
  int GetNumberOfImages() const;

  /**
   * Path of image k in the output's order, or nullptr out of range.
   */
  const char* GetImageFileName(int k) const;

  /**
   * Files of the folder the last information pass ignored (names that do not
   * match, hidden names, non-regular files).
   */
  vtkGetMacro(NumberOfIgnoredFiles, int);

protected:
  vtkBTFImageFolderReader();
  ~vtkBTFImageFolderReader() override;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* DirectoryName = nullptr;
  double Scale = 1.0;
  bool RequireAllPairs = true;
  int NumberOfIgnoredFiles = 0;

private:
  vtkBTFImageFolderReader(const vtkBTFImageFolderReader&) = delete;
  void operator=(const vtkBTFImageFolderReader&) = delete;

  // Allocate output and fill it from the images; "" or the problem.
  std::string ReadImages(vtkImageData* output);

  class vtkInternals;
  vtkInternals* Internals;
};

#endif
