/**
 * @class   vtkBTFFilterBank
 * @brief   The 48 filters of Leung and Malik (2001) with periodic boundaries.
 *
 * The filter bank of the 3D textons (Leung and Malik, IJCV 2001; Liu et al.
 * 2004, section 3.1.1), as LM's makeLMfilters builds it on a 49 x 49
 * support, in its order:
 * - filters 0-17: first derivatives of an elongated Gaussian, 3 scales
 *   sigma = sqrt(2)^k (k = 1, 2, 3) times 6 orientations theta = pi o / 6
 *   (o = 0..5), filter 6 (k - 1) + o: G(x'; 3 sigma) G'(y'; sigma) with
 *   x' = cos(theta) x - sin(theta) y, y' = sin(theta) x + cos(theta) y;
 * - filters 18-35: the second derivatives G(x'; 3 sigma) G''(y'; sigma),
 *   in the same order;
 * - filters 36-47: for sigma = sqrt(2)^k (k = 1..4), filter 36 + 3 (k - 1)
 *   is a Gaussian of sigma, 37 + 3 (k - 1) a Laplacian of Gaussian of sigma
 *   and 38 + 3 (k - 1) one of 3 sigma.
 * Derivatives and Laplacians are made zero-mean over the support and
 * divided by their L1 norm, as LM's normalise(). The Gaussians are scaled
 * to unit sum; LM's code also subtracts their mean, which would make them
 * blind to the mean intensity (the first geometry map is mostly albedo), so
 * this bank does not. Kernel offsets are in texels, x along the image's
 * x axis and y along its y axis.
 *
 * A response is the circular convolution of the image with the kernel,
 * r(p) = sum_t k(t) I(p - t), with the image taken as periodic (BTF samples
 * tile): the kernel is wrapped onto the image size (taps that fall on the
 * same texel add up, so images smaller than the support are fine) and the
 * convolution is computed with FFTs (Eigen's kissfft, in double precision).
 *
 * The algorithm filters every component of the input's point scalars, a
 * 2D image (one slice in z), and outputs an image of the same structure
 * whose point scalars `FilterResponses` (float) have 48 components per
 * input component: component 48 c + f is filter f on input component c.
 */

#ifndef vtkBTFFilterBank_h
#define vtkBTFFilterBank_h

#include "vtkBTFSynthesisModule.h" // For export macro
#include "vtkImageAlgorithm.h"

#include <memory> // For the plan's internals

class vtkDoubleArray;

class VTKBTFSYNTHESIS_EXPORT vtkBTFFilterBank : public vtkImageAlgorithm
{
public:
  static vtkBTFFilterBank* New();
  vtkTypeMacro(vtkBTFFilterBank, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Name of the output's response array.
   */
  static const char* RESPONSES_ARRAY() { return "FilterResponses"; }

  enum FilterKinds
  {
    FirstDerivative = 0,
    SecondDerivative = 1,
    Gaussian = 2,
    LaplacianOfGaussian = 3
  };

  ///@{
  /**
   * The bank: 48 filters on a 49 x 49 support.
   */
  static int GetNumberOfFilters() { return 48; }
  static int GetSupport() { return 49; }
  ///@}

  ///@{
  /**
   * What filter f is (see the class description): its kind, its sigma (for
   * the oriented filters the one across, y'; along, x', it is 3 times
   * that) and its orientation theta in radians (0 for the isotropic ones).
   * Out-of-range filters give -1.
   */
  static int GetFilterKind(int f);
  static double GetFilterSigma(int f);
  static double GetFilterOrientation(int f);
  ///@}

  /**
   * Fill taps with filter f's 49 x 49 kernel: tap i + 49 j is the weight at
   * offset (i - 24, j - 24). Returns false for an out-of-range filter.
   */
  static bool GetKernel(int f, vtkDoubleArray* taps);

#ifndef __VTK_WRAP__
  /**
   * The bank prepared for single-channel images of one size (the kernels'
   * FFTs), for C++ callers that filter many images. Filter() is const and
   * can run on several threads at once.
   */
  class VTKBTFSYNTHESIS_EXPORT Plan
  {
  public:
    /**
     * Prepare for width x height images (both at least 1).
     */
    Plan(int width, int height);
    ~Plan();
    Plan(const Plan&) = delete;
    Plan& operator=(const Plan&) = delete;

    /**
     * Filter one image (texel x + width y) with the 48 filters: response f
     * at texel p goes to out[p * stride + f].
     */
    void Filter(const double* image, float* out, vtkIdType stride) const;

  private:
    struct Internals;
    std::unique_ptr<Internals> I;
  };
#endif

protected:
  vtkBTFFilterBank();
  ~vtkBTFFilterBank() override = default;

  int RequestInformation(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestUpdateExtent(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

private:
  vtkBTFFilterBank(const vtkBTFFilterBank&) = delete;
  void operator=(const vtkBTFFilterBank&) = delete;
};

#endif
