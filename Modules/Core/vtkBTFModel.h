/**
 * @class   vtkBTFModel
 * @brief   A BTF as N geometry maps times N eigen PAFs per colour channel.
 *
 * The factorized BTF of Liu et al. 2004 (section 3.2, eq. 5): per channel c,
 *   f_c(x, k) = sum_{i < N} G_c(x)[i] * P_c(k)[i],
 * where x is a texel of the Width x Height texture and k an image (a (view,
 * light) pair) of the sample. The singular values are merged into the
 * geometry maps G; the PAFs P are orthonormal columns for an SVD.
 *
 * It holds, per channel: the geometry maps (Width * Height tuples of N
 * components, texel x + Width * y), the PAFs (M tuples of N components, in
 * the sample's image order, so that on a regular grid they are the PAF
 * volume texture), and the spectrum (all singular values computed, not only
 * the N kept). Its field data holds the sample's `ViewDirections`,
 * `LightDirections` and, on a regular grid, `AngularGrid` (vtkBTFSample).
 *
 * The channels are RGB, or linear combinations of RGB given by the colour
 * transform (channels = T * rgb), or one of the two logarithmic models of
 * Bonn's UBO2014 files: log-YUV (DFMF colour model 11, as btflib's
 * undecorrelate.m: Y = exp(c0) - 1e-5, U = c1 exp(c0), V = c2 exp(c0), then
 * rgb = T^-1 * (Y, U, V)) and log-RGB (FMF dynamic range reduction:
 * rgb = exp(c) - 1e-5). Evaluate() undoes each. When LightCosineFactor is
 * on, the decoded value is further multiplied by cos theta_l (the z of the
 * light direction), as for a file that stores values without it.
 */

#ifndef vtkBTFModel_h
#define vtkBTFModel_h

#include "vtkBTFCoreModule.h" // For export macro
#include "vtkDataObject.h"
#include "vtkSmartPointer.h" // For the channel arrays

#include <vector> // For the channel arrays

class vtkDoubleArray;
class vtkFloatArray;
class vtkInformation;
class vtkInformationVector;

class VTKBTFCORE_EXPORT vtkBTFModel : public vtkDataObject
{
public:
  static vtkBTFModel* New();
  vtkTypeMacro(vtkBTFModel, vtkDataObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum ColorModels
  {
    RGB = 0,
    LinearTransform = 1,
    LogYUV = 2,
    LogRGB = 3
  };

  /**
   * Size the model: a width x height texture, m images, n terms and the
   * given number of channels (1 or 3). All arrays are zeroed, the spectra
   * emptied, the colour model set to RGB. Returns false if a size is below 1
   * or an allocation fails.
   */
  bool Allocate(int width, int height, vtkIdType m, int n, int channels = 3);

  /**
   * Make this a model of a width x height texture that shares the source's
   * PAFs, spectra, field data, colour model, tiling and light cosine factor
   * (the same arrays, not copies), with new zeroed geometry maps of the
   * source's terms and channels. The new maps are not quantized: the
   * quantization becomes Float32 and the scales 1 (new arrays; a quantized
   * source's PAFs keep their values, which are exact in float). Returns
   * false (and leaves this model empty) if a size is below 1, the source has
   * no channels, or an allocation fails.
   */
  bool AllocateSharingPAFs(vtkBTFModel* source, int width, int height);

  void Initialize() override;

  vtkGetMacro(Width, int);
  vtkGetMacro(Height, int);
  vtkGetMacro(NumberOfImages, vtkIdType);
  vtkGetMacro(NumberOfTerms, int);
  int GetNumberOfChannels() const { return static_cast<int>(this->GeometryMaps.size()); }

  ///@{
  /**
   * The arrays of channel c (nullptr if c is out of range).
   */
  vtkFloatArray* GetGeometryMaps(int c);
  vtkFloatArray* GetPAFs(int c);
  vtkDoubleArray* GetSpectrum(int c);
  ///@}

  ///@{
  /**
   * How channels relate to linear RGB (see the class description).
   */
  vtkSetClampMacro(ColorModel, int, RGB, LogRGB);
  vtkGetMacro(ColorModel, int);
  ///@}

  ///@{
  /**
   * The 3 x 3 colour transform T, row-major, channels = T * rgb (for
   * LogYUV: (Y, U, V) = T * rgb). Setting it computes T^-1; a singular T is
   * refused (returns false, keeps the old one). Identity by default.
   */
  bool SetColorTransform(const double t[9]);
  void GetColorTransform(double t[9]) const;
  void GetInverseColorTransform(double t[9]) const;
  ///@}

  enum Quantizations
  {
    Float32 = 0,
    Float16 = 1,
    Int8 = 2
  };

  ///@{
  /**
   * The storage precision the values are exact in (vtkBTFQuantize). For
   * Int8, geometry map term i of channel c is an integer in [-127, 127]
   * times GetGeometryScales(c)[i], and likewise for the PAFs; the float
   * arrays hold those products. Default Float32 (scales all 1).
   */
  vtkSetClampMacro(Quantization, int, Float32, Int8);
  vtkGetMacro(Quantization, int);
  vtkDoubleArray* GetGeometryScales(int c);
  vtkDoubleArray* GetPAFScales(int c);
  ///@}

  ///@{
  /**
   * How many times the texture repeats across a unit of the surface's
   * texture coordinates, carried from the sample. Default (1, 1).
   */
  vtkSetVector2Macro(Tiling, double);
  vtkGetVector2Macro(Tiling, double);
  ///@}

  ///@{
  /**
   * Whether decoded values are multiplied by cos theta_l. Default off.
   */
  vtkSetMacro(LightCosineFactor, bool);
  vtkGetMacro(LightCosineFactor, bool);
  ///@}

  /**
   * The model's linear RGB at texel (x, y) for image k, summing the first
   * `terms` terms (clamped to N); with LightCosineFactor, times the z of
   * image k's light direction.
   */
  void Evaluate(int x, int y, vtkIdType k, int terms, double rgb[3]);

  /**
   * Turn the channel values c (3 of them) into linear RGB according to the
   * colour model.
   */
  void ChannelsToRGB(const double channels[3], double rgb[3]) const;

  void ShallowCopy(vtkDataObject* src) override;
  void DeepCopy(vtkDataObject* src) override;
  unsigned long GetActualMemorySize() override;

  ///@{
  /**
   * Retrieve an instance of this class from an information object.
   */
  static vtkBTFModel* GetData(vtkInformation* info);
  static vtkBTFModel* GetData(vtkInformationVector* v, int i = 0);
  ///@}

protected:
  vtkBTFModel();
  ~vtkBTFModel() override;

  void CopyStructure(vtkBTFModel* src);

  int Width = 0;
  int Height = 0;
  vtkIdType NumberOfImages = 0;
  int NumberOfTerms = 0;
  int ColorModel = RGB;
  bool LightCosineFactor = false;
  double ColorTransform[9];
  double InverseColorTransform[9];
  double Tiling[2] = { 1.0, 1.0 };
  std::vector<vtkSmartPointer<vtkFloatArray>> GeometryMaps;
  std::vector<vtkSmartPointer<vtkFloatArray>> PAFs;
  std::vector<vtkSmartPointer<vtkDoubleArray>> Spectra;
  int Quantization = Float32;
  std::vector<vtkSmartPointer<vtkDoubleArray>> GeometryScales;
  std::vector<vtkSmartPointer<vtkDoubleArray>> PAFScales;

private:
  vtkBTFModel(const vtkBTFModel&) = delete;
  void operator=(const vtkBTFModel&) = delete;
};

#endif
