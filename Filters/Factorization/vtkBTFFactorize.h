/**
 * @class   vtkBTFFactorize
 * @brief   Factorize a BTF sample into geometry maps and eigen PAFs.
 *
 * Per colour channel, the sample is the matrix A (texels x images) whose
 * column k is image k. Its truncated SVD A ~ sum_i lambda_i u_i v_i^T gives
 * the model of vtkBTFModel: geometry maps G = U_N Lambda_N (the singular
 * values merged in, paper eq. 5) and eigen PAFs P = V_N.
 *
 * Methods:
 * - Exact: a dense SVD of A in double precision (LAPACK dgesdd on OpenBLAS).
 *   The spectrum holds every singular value.
 * - Gram: the eigen-decomposition of the images x images Gram matrix A^T A
 *   (LAPACK dsyevd), with G = A V_N. Cheaper in memory for many texels, but a
 *   singular value below about sqrt(eps) lambda_1 loses its precision (it is
 *   the square root of an eigenvalue computed to eps lambda_1^2).
 * - Randomized: the randomized truncated SVD of Halko, Martinsson and Tropp
 *   (2011): a Gaussian test matrix with Oversampling extra columns,
 *   PowerIterations subspace iterations re-orthonormalized each half step,
 *   A read in blocks of BlockSize images for all three channels at once, so
 *   that the memory beyond the input is O((texels + images) (N +
 *   Oversampling)). The range finder multiplies in single precision (a
 *   basis of the dominant subspace needs no more); B = Q^T A and the
 *   energies are accumulated in double. The spectrum holds the
 *   N + Oversampling values computed.
 *
 * Terms: NumberOfTerms, or, when ResidualBudget > 0, the smallest N (at most
 * MaximumNumberOfTerms) whose relative residual e = sum_{i>N} lambda_i^2 /
 * sum lambda_i^2 (paper Table 1) is at most the budget in every channel. A
 * downstream consumer may ask for fewer terms through
 * vtkBTFModelAlgorithm::REQUESTED_TERMS() in its update request; then only
 * those are computed, and changing the request re-executes the
 * factorization but nothing upstream of it. N above the rank
 * min(texels, images) is clamped with a warning; terms whose singular value
 * is numerically zero (below 1e-13 lambda_1, or for Gram below
 * sqrt(M * 1e-16) lambda_1) are stored as exact zeros.
 *
 * Colour: PerChannel factorizes R, G and B; Decorrelated first rotates RGB
 * into the principal axes of the sample's colours (an orthonormal transform,
 * the first axis close to luminance) and factorizes those channels, and
 * records the transform in the model.
 *
 * Values are accumulated in double precision. NaN or Inf in the sample is
 * rejected (vtkBTFSample::Validate) with the texel, image and channel named.
 * The products run on the sample scaled by a power of two that brings its
 * largest value into [0.5, 1); a geometry map value beyond float's range
 * (a sample near FLT_MAX) is an error naming the sample's largest value.
 *
 * Progress (ProgressEvent) is reported after each block of images of every
 * pass over the sample (randomized: the range finder, two per power
 * iteration, the final one), or per channel after the copy, the Gram matrix
 * (in eighths of the texels) and the decomposition (exact, Gram), weighted by
 * operation counts. AbortExecute, set by a progress observer, stops the
 * execution at the next report with an empty model.
 */

#ifndef vtkBTFFactorize_h
#define vtkBTFFactorize_h

#include "vtkBTFFactorizationModule.h" // For export macro
#include "vtkBTFModelAlgorithm.h"

class VTKBTFFACTORIZATION_EXPORT vtkBTFFactorize : public vtkBTFModelAlgorithm
{
public:
  static vtkBTFFactorize* New();
  vtkTypeMacro(vtkBTFFactorize, vtkBTFModelAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Methods
  {
    Exact = 0,
    Gram = 1,
    Randomized = 2
  };

  enum ColorModes
  {
    PerChannel = 0,
    Decorrelated = 1
  };

  ///@{
  /**
   * The decomposition used. Default Randomized.
   */
  vtkSetClampMacro(Method, int, Exact, Randomized);
  vtkGetMacro(Method, int);
  void SetMethodToExact() { this->SetMethod(Exact); }
  void SetMethodToGram() { this->SetMethod(Gram); }
  void SetMethodToRandomized() { this->SetMethod(Randomized); }
  ///@}

  ///@{
  /**
   * Number of terms N kept per channel when ResidualBudget is 0. Must be at
   * least 1. Default 12.
   */
  vtkSetMacro(NumberOfTerms, int);
  vtkGetMacro(NumberOfTerms, int);
  ///@}

  ///@{
  /**
   * When positive, choose the smallest N with relative residual at most this
   * value (up to MaximumNumberOfTerms). Default 0 (off).
   */
  vtkSetClampMacro(ResidualBudget, double, 0.0, 1.0);
  vtkGetMacro(ResidualBudget, double);
  vtkSetClampMacro(MaximumNumberOfTerms, int, 1, VTK_INT_MAX);
  vtkGetMacro(MaximumNumberOfTerms, int);
  ///@}

  ///@{
  /**
   * PerChannel (default) or Decorrelated.
   */
  vtkSetClampMacro(ColorMode, int, PerChannel, Decorrelated);
  vtkGetMacro(ColorMode, int);
  void SetColorModeToPerChannel() { this->SetColorMode(PerChannel); }
  void SetColorModeToDecorrelated() { this->SetColorMode(Decorrelated); }
  ///@}

  ///@{
  /**
   * Parameters of the randomized method: extra columns of the test matrix
   * (default 20), subspace iterations (default 3), images per block of A
   * (default 256), and the seed of the Gaussian test matrix (default 1).
   * The defaults bring the residual of 40 terms of the built-in `hole`
   * sample (a flat spectrum, the hard case) within 1.0004 of the exact SVD's;
   * 2 iterations and 10 extra columns give 1.007 in 60% of the time.
   */
  vtkSetClampMacro(Oversampling, int, 0, 1000);
  vtkGetMacro(Oversampling, int);
  vtkSetClampMacro(PowerIterations, int, 0, 50);
  vtkGetMacro(PowerIterations, int);
  vtkSetClampMacro(BlockSize, int, 1, VTK_INT_MAX);
  vtkGetMacro(BlockSize, int);
  vtkSetMacro(Seed, unsigned int);
  vtkGetMacro(Seed, unsigned int);
  ///@}

  /**
   * Terms N and relative residual e(N) of the last execution (the largest
   * residual over the channels).
   */
  vtkGetMacro(ComputedTerms, int);
  vtkGetMacro(RelativeResidual, double);

  /**
   * The terms computed for a request: the smaller of `requested` and
   * NumberOfTerms (MaximumNumberOfTerms with a ResidualBudget).
   */
  int TermsForRequest(int requested) override;

protected:
  vtkBTFFactorize();
  ~vtkBTFFactorize() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  int Method = Randomized;
  int NumberOfTerms = 12;
  double ResidualBudget = 0.0;
  int MaximumNumberOfTerms = 40;
  int ColorMode = PerChannel;
  int Oversampling = 20;
  int PowerIterations = 3;
  int BlockSize = 256;
  unsigned int Seed = 1;
  int ComputedTerms = 0;
  double RelativeResidual = 0.0;

private:
  vtkBTFFactorize(const vtkBTFFactorize&) = delete;
  void operator=(const vtkBTFFactorize&) = delete;
};

#endif
