/**
 * @class   vtkBTFUBO2014Reader
 * @brief   Reads a BTF in the University of Bonn's `.btf` format (UBO2014).
 *
 * The UBO2014 data sets are stored as a matrix factorization: for each colour
 * channel, the matrix of all images (one row per view x light pair, one
 * column per texel) is replaced by its truncated SVD. The reader offers
 * two outputs:
 *
 * - **Port 0**, the decoded BTF sample (see vtkBTFSample): a vtkImageData of
 *   dimensions X x Y x M (M = views x lights), point data `BTF` (float RGB,
 *   linear), field data `ViewDirections` / `LightDirections` (M x 3 unit
 *   vectors in the local frame). There is no `AngularGrid`: the measured
 *   directions are irregular. Image m = v * L + l is view v under light l
 *   (light fastest), the order of the file's rows.
 * - **Port 1**, the factorization as stored, not decoded: a vtkImageData of
 *   dimensions X x Y x 1 whose point data holds, for each channel c,
 *   `SpatialFactors<c>` (C_c components per texel: that texel's row of
 *   S*V^T), and whose field data holds `AngularFactors<c>` (M tuples x C_c
 *   components: U), `SingularValues<c>` (C_c values), `ColorModel` (int),
 *   `ViewDirections`, `LightDirections`, and the rest of the header (see
 *   below). Channel c of image m at texel t is
 *   sum_k AngularFactors<c>[m][k] * SpatialFactors<c>[t][k] before the
 *   colour model is undone. Arrays are float for half and float files,
 *   double for double files; the values are the stored ones, unchanged.
 *
 * Only the port that is asked for is produced: updating port 1 reads the
 * factors without decoding (port 0 is left as it was); updating port 0
 * (the default of Update()) decodes and also fills port 1, which costs
 * nothing more. RequestInformation reads only the header (no payload) and
 * gives WHOLE_EXTENT (0, X-1, 0, Y-1, 0, M-1) on port 0 and
 * (0, X-1, 0, Y-1, 0, 0) on port 1.
 *
 * @par Texel order (y-flip)
 * The file stores each image top row first: texel s = x + X * y_file with
 * y_file = 0 the top row (btflib's MATLAB decoders reshape S*V^T to an
 * image whose first row is y_file = 0; the Free BTF Library flips the rows
 * on load for the same reason). VTK's y axis points up, so both ports use
 * VTK texel (i, j) = stored texel s = i + X * (Y - 1 - j): texel (0, 0) is
 * the bottom-left texel of the image, i.e. the first texel of the file's
 * last row. `SpatialFactors<c>` is reordered the same way (the rows of
 * S*V^T, values unchanged), so the two ports agree texel by texel.
 *
 * @par File layout (as implemented)
 * All numbers little-endian, no padding; u8/u32/i32 integers, f16/f32/f64
 * IEEE floats; "chars" are bytes. Sources: btflib (github.com/cgbonn/btflib,
 * matlab/@btf/private: ubo_btf_signatures.m, identify_signature.m,
 * read_common_header.m, read_meta_data.m, read_bidir_sampling.m,
 * read_ubo_dfmf.m, read_ubo_fmf.m, size_to_type.m, undecorrelate.m,
 * restore_dynamic_range.m, matlab/utils/fread_matrix.m, and the write_*.m
 * counterparts), cross-checked with Zdravko Velinov's MIT "Free BTF
 * Library" (btf.hh, LoadBTF) and S. Merzbach's pysmtb reader.
 * -# Signature: `!` then one of `DFMF08FC` (DFMF), `FMF12FCE` (called FMF1:
 *    FMF with the extended header) or `FMF06FC` (FMF0), then an optional
 *    `R` that announces the rotation block. `!PVF06FC[R]` and `!BDIF06R2!`
 *    are other Bonn formats, rejected as unsupported.
 * -# Common header, starting with its own size: u32 Size (bytes from the
 *    first byte of Size to the end of this header; checked), u32 Version,
 *    chars[80] measurement setup, chars[80] image sensor, chars[80] light
 *    source (NUL padded), f32 pixels per mm, f32[3] RGB scale factor;
 *    Version > 1: u32 cosine flag; Version > 2: u32 n, chars[n] XML;
 *    Version > 3: u32 channel count N, then N times (u32 n, chars[n] name);
 *    otherwise N = 3 (R, G, B). Versions above 4 are rejected.
 * -# View list: u32 V; V times: f32 theta, f32 phi (the view's polar angle
 *    from the normal and its azimuth, in radians), u32 L, L times
 *    (f32 theta, f32 phi) for that view's lights. Direction =
 *    (sin theta cos phi, sin theta sin phi, cos theta). Every view must have
 *    the same L (both references require it). Each view's own light list is
 *    used for its images (the references keep only the first view's list;
 *    the lists are identical in the published files).
 * -# u32 X (width), u32 Y (height).
 * -# If the signature ends in R: u32 n, then n times 9 f32 (a 3x3 matrix,
 *    row after row: tangent, binormal, normal in the Free BTF Library).
 *    UNCERTAIN: btflib's reader calls a missing read_matrix() here and
 *    pysmtb reads only 3 floats per rotation, but btflib's writer and the
 *    Free BTF Library use 9 floats; published files have n = 0. The
 *    matrices are kept (port 1 `Rotations`) but not applied.
 * -# DFMF: u32 maximum component count, i32 colour model, f32[3] colour
 *    mean, f32[9] colour transformation (row after row); then N channel
 *    blocks.
 *    FMF1: u8 header version h (0..2); h >= 1: u32 dynamic range reduction
 *    method; h >= 2: u32 w, u32 h, then w*h f16 height map values. FMF0 has
 *    none of these. Then u32 component count and a single block for all
 *    channels.
 * -# Block: u8 scalar size (2 = f16, 4 = f32, 8 = f64), u32 C (component
 *    count), u32 rows, u32 columns, then C singular values, U (rows x C,
 *    row after row: the C components of a row are contiguous) and S*V^T
 *    stored as columns x C, row after row (the C components of one texel
 *    are contiguous; btflib reads it with fread_matrix(cols, C)). For DFMF
 *    rows = V * L with row = v * L + l (light fastest) and columns = X * Y
 *    with column = x + X * y_file. For FMF rows = N * V * L with row =
 *    (v * L + l) * N + c (channel fastest) and the same columns. The
 *    transposed layout that btflib's decoder also accepts (rows = X * Y) is
 *    rejected.
 * -# The file must end right after the last block.
 *
 * @par Decoding (port 0)
 * value_c = U_c[row] . (S*V^T)_c[texel] (the singular values are already in
 * S*V^T and are not applied again), accumulated in double, then:
 * - colour model 0 (RGB): as is; colour model 11 (log-YUV, btflib's
 *   undecorrelate.m, case 11 "Ylog_UdivY_VdivY"): Y = exp(c0) - 1e-5,
 *   U = c1 * (Y + 1e-5), V = c2 * (Y + 1e-5), then
 *   R = Y + 1.13983 V, G = Y - 0.39465 U - 0.5806 V, B = Y + 2.03211 U
 *   (no clamping; the Free BTF Library's variant clamps to [0, 1] and adds
 *   1e-5 after the product, which btflib does not). Other colour models are
 *   an error on port 0 (port 1 still reads them). DFMF files only.
 * - FMF with a non-zero dynamic range reduction method: v = exp(v) - 1e-5
 *   per channel (btflib's restore_dynamic_range.m).
 * - vtkBTFSample stores radiance under a light of unit irradiance at normal
 *   incidence, which includes the cosine of the light's polar angle. If
 *   the header's cosine flag is set, the data already include it and are
 *   kept; if it is 0 (or absent, Version < 2) the values are multiplied by
 *   cos theta_light. (btflib divides by the cosine when the flag is set, to
 *   return the BTF without it.)
 * - The RGB scale factor of the header is not applied (neither reference
 *   applies it); it is in port 1's field data.
 * Port 0 needs N = 3 channels.
 *
 * @par Checks
 * Every count is checked against the bytes left in the file before
 * anything is allocated, products are checked for overflow, rows and
 * columns must match V * L (times N for FMF) and X * Y, NaN or infinite
 * payload values (and angles, rotations, height map values) are errors
 * naming the channel, matrix and position, and so are trailing bytes,
 * a Size field that disagrees with the header, a missing or unset file, a
 * file that is not a regular one (a FIFO or device is refused without
 * waiting). The decoded sample (12 bytes per texel and image, far more than
 * the file holds) is checked against MaximumSampleSize and the machine's
 * memory before it is allocated; a failed allocation is an error, not an
 * abort.
 * Every error is reported as "UBO2014 file '<name>': <problem>" and makes
 * the request fail.
 *
 * @par Known ambiguity
 * Without the `R` the byte after the signature is the first byte of Size;
 * a header whose Size is 82 mod 256 would be taken for the `R`. Both
 * references resolve it the same way (the longest signature wins).
 */

#ifndef vtkBTFUBO2014Reader_h
#define vtkBTFUBO2014Reader_h

#include "vtkBTFIOModule.h" // For export macro
#include "vtkImageAlgorithm.h"

#include <string> // For the signature

class VTKBTFIO_EXPORT vtkBTFUBO2014Reader : public vtkImageAlgorithm
{
public:
  static vtkBTFUBO2014Reader* New();
  vtkTypeMacro(vtkBTFUBO2014Reader, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The `.btf` file to read.
   */
  vtkSetFilePathMacro(FileName);
  vtkGetFilePathMacro(FileName);
  ///@}

  /**
   * 1 if name is a regular file laid out as a supported UBO2014 file: the
   * signature, every header field and each matrix block's sizes checked as
   * an update checks them, the blocks' values skipped, not read, and the
   * file ending right after the last block. 0 otherwise: a missing,
   * truncated or foreign file, a directory, a FIFO or a device (refused
   * without waiting). Never throws. A file it accepts may still fail to
   * read on its values (NaN, a colour model port 0 cannot decode).
   */
  int CanReadFile(const char* name);

  ///@{
  /**
   * The format's file extension and name (the conventions of
   * vtkImageReader2).
   */
  const char* GetFileExtensions() { return ".btf"; }
  const char* GetDescriptiveName() { return "UBO2014 BTF (University of Bonn .btf)"; }
  ///@}

  ///@{
  /**
   * The largest decoded sample (output port 0) to allocate, in bytes; 0,
   * the default, for no cap but the machine's physical memory. The format
   * stores a factorization, so a file of a few hundred kilobytes may decode
   * to gigabytes (12 bytes per texel and image): a larger sample is an error
   * that gives its size. The factors (output port 1, never larger than about
   * twice the file) are not capped. A negative value is an error.
   */
  vtkSetMacro(MaximumSampleSize, vtkTypeInt64);
  vtkGetMacro(MaximumSampleSize, vtkTypeInt64);
  ///@}

  /**
   * The factorization as stored (output port 1); GetOutput() or
   * GetOutput(0) is the decoded sample.
   */
  vtkImageData* GetFactorsOutput() { return this->GetOutput(1); }

  ///@{
  /**
   * Header information of the last file whose header was read
   * (UpdateInformation or Update); zero or empty before that or after a
   * failure.
   */
  const char* GetSignature() const { return this->Signature.c_str(); }
  vtkGetMacro(HeaderVersion, int);
  vtkGetMacro(Width, int);
  vtkGetMacro(Height, int);
  vtkGetMacro(NumberOfViews, int);
  vtkGetMacro(NumberOfLights, int);
  vtkGetMacro(NumberOfChannels, int);
  vtkGetMacro(ColorModel, int);
  vtkGetMacro(CosineFlag, int);
  ///@}

protected:
  vtkBTFUBO2014Reader();
  ~vtkBTFUBO2014Reader() override;

  vtkTypeBool ProcessRequest(
    vtkInformation* request, vtkInformationVector** inputs, vtkInformationVector* outputs) override;
  int RequestInformation(
    vtkInformation* request, vtkInformationVector** inputs, vtkInformationVector* outputs) override;
  int RequestData(
    vtkInformation* request, vtkInformationVector** inputs, vtkInformationVector* outputs) override;

  char* FileName = nullptr;
  vtkTypeInt64 MaximumSampleSize = 0;
  std::string Signature;
  int HeaderVersion = 0;
  int Width = 0;
  int Height = 0;
  int NumberOfViews = 0;
  int NumberOfLights = 0;
  int NumberOfChannels = 0;
  int ColorModel = 0;
  int CosineFlag = 0;

private:
  vtkBTFUBO2014Reader(const vtkBTFUBO2014Reader&) = delete;
  void operator=(const vtkBTFUBO2014Reader&) = delete;

  void ResetHeaderInformation();
  void ReportError(const std::string& what);
};

#endif
