/**
 * @class   vtkBTFTextonAnalysis
 * @brief   3D textons, the texton map and the dot-product matrix of a BTF.
 *
 * Surface texton extraction (Liu et al. 2004, section 3.1, after Leung and
 * Malik 2001 and Tong et al. 2002): a stack of images of the sample's
 * geometry plane is filtered with the 48 filters of vtkBTFFilterBank
 * (periodic boundaries: samples tile); the responses at a texel, over all
 * images of the stack, form its appearance vector; K-means clusters the
 * appearance vectors into NumberOfTextons textons t_1..t_nt (the cluster
 * centres); every texel gets the label of its nearest texton, which makes
 * the texton map t_in; and M_ij = t_i . t_j is the dot-product matrix of
 * eq. 2.
 *
 * **The image stack.** The input (port 0) is either
 * - a BTF model (vtkBTFModel): the geometry maps, as section 3.3 does (G(x)
 *   "as a stack of images"): image c N + i is term i of channel c, for the
 *   N = NumberOfTerms first terms (0: all the model has) of every channel.
 *   With NumberOfTerms > 0 the filter asks its producer for just those
 *   terms (vtkBTFModelAlgorithm::REQUESTED_TERMS), so that a factorization
 *   upstream computes no more; a model with fewer is an error. Since the
 *   singular values are merged into the geometry maps and the PAFs are
 *   orthonormal, distances between these appearance vectors equal the
 *   distances between the appearance vectors of the N-term BTF over all of
 *   its images;
 * - a BTF sample (vtkImageData, see vtkBTFSample), for comparison with the
 *   analysis on the full BTF (Tong et al. 2002): NumberOfSelectedImages
 *   images of it, each as its three RGB channels, image 3 j + c being
 *   channel c of the j-th selected image. The selection is spread evenly
 *   over the (view, light) directions by farthest-point sampling: first the
 *   image whose view and light are nearest the normal (largest v_z + l_z),
 *   then each time the image farthest from those already chosen in
 *   |v - v'|^2 + |l - l'|^2 (ties: the lowest image index). Their indices
 *   are in the output's `SelectedImages`.
 * Component 48 s + f of an appearance vector is filter f on image s of the
 * stack.
 *
 * **K-means.** k-means++ seeding from Seed (a 64-bit Mersenne twister; the
 * first centre is a uniformly drawn texel, each next one a texel drawn with
 * probability proportional to its squared distance to the nearest centre
 * so far), which also assigns every texel to its nearest seed; then Lloyd
 * iterations: every centre to the mean of its texels, every texel to its
 * nearest centre, until an assignment changes at most ConvergenceShare of
 * the labels (none, with 0) or MaximumIterations updates were made. The
 * labels are always those of a final assignment to the final centres. A
 * centre left without texels is re-seeded at the texel farthest from its
 * own (updated) centre (then the next farthest for the next empty one;
 * ties: lowest index); with fewer distinct appearance vectors than textons
 * some textons stay empty (TextonCounts 0).
 *
 * The triangle inequality spares most distances without changing a
 * result (Elkan 2003): the seeding does not compare a texel with a new
 * seed when its nearest seed lies within half the distance to the new
 * one; in an assignment, each texel carries an upper bound on its distance
 * to its centre and, for every other centre, a lower bound on the distance
 * to it, all moved by the centres' drifts, and keeps its centre without a
 * search when, for every other centre c, the upper bound (or else its
 * exact distance) is below the lower bound for c or below half the
 * distance between the two centres. The others are searched, and a texel
 * moves only to a strictly nearer centre than its own (so that no
 * assignment raises a texel's distance, whatever the search's
 * approximation). The share of texels searched is in `KMeansSearchShare`.
 * SearchMethod picks the search:
 * - Linear (default): exact, Elkan's algorithm: the texel is compared
 *   with just the centres that its bounds do not rule out, moving to each
 *   strictly nearer one in turn (the result of a linear scan over all
 *   centres, without FLANN). On the hole geometry maps (128 x 128 texels,
 *   N = 12, 64 textons) 10 % of the texels needed a comparison per
 *   assignment, and the whole analysis took a fifth of the CPU time of
 *   KMeansTree with the same labels;
 * - KMeansTree: FLANN's hierarchical k-means tree (Branching, k-means++
 *   centres), comparing about Checks centres per texel (FLANN stops after
 *   the leaf in which the count reaches Checks); the lower bounds then
 *   follow from the triangle inequality only (35 % searched on the same
 *   maps);
 * - KDTreeForest: FLANN's randomized kd-trees (Trees of them; one centre
 *   per leaf), comparing Checks centres per texel. Debian's FLANN 1.9.2
 *   shuffles the points with std::random_device before building each
 *   tree, so this method's results may differ from run to run (slightly,
 *   as an approximate search does); the other two are deterministic.
 * FLANN's indices here use the filter's vectorized squared distance
 * (FLANN's own L2 is a scalar loop).
 * FLANN's own random numbers (std::rand) are seeded from Seed and the
 * iteration before each index is built. Everything else is computed so
 * that the same input and parameters give the same bytes on any number of
 * threads.
 *
 * **Output.** A vtkImageData of X x Y x 1 texels (the input's geometry
 * plane) whose point data holds `TextonLabels` (int, 0..nt-1, texel
 * x + X y). Its field data holds:
 * - `TextonCenters`: nt tuples of the appearance-vector dimension
 *   (48 x the stack's images), the textons' appearance vectors (double);
 * - `TextonDotProducts`: nt tuples of nt components, M (double);
 * - `TextonCounts`: nt tuples, the texels of each texton (vtkIdType);
 * - `QuantizationError`: the mean over texels of |v(p) - t_in(p)|^2;
 * - `RelativeQuantizationError`: that divided by the mean of
 *   |v(p) - mean v|^2 (0 when every appearance vector is the same);
 * - `KMeansIterations` (int): the centre updates made, and
 *   `KMeansConverged` (int, 1 or 0): whether the last assignment changed
 *   at most ConvergenceShare of the labels;
 * - `KMeansSearchShare` (double): the share of the assignments (texels
 *   times updates) that needed a search (0 without updates);
 * - for a sample input, `SelectedImages` (vtkIdType): the images used.
 */

#ifndef vtkBTFTextonAnalysis_h
#define vtkBTFTextonAnalysis_h

#include "vtkBTFSynthesisModule.h" // For export macro
#include "vtkBTFVocabulary.h"      // For the array names
#include "vtkImageAlgorithm.h"

class vtkDoubleArray;
class vtkFloatArray;
class vtkIntArray;

class VTKBTFSYNTHESIS_EXPORT vtkBTFTextonAnalysis : public vtkImageAlgorithm
{
public:
  static vtkBTFTextonAnalysis* New();
  vtkTypeMacro(vtkBTFTextonAnalysis, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Names of the output's arrays (see the class description).
   */
  static const char* TEXTON_LABELS() { return vtkBTFVocabulary::TextonLabelsArray; }
  static const char* TEXTON_CENTERS() { return "TextonCenters"; }
  static const char* TEXTON_DOT_PRODUCTS() { return "TextonDotProducts"; }
  static const char* TEXTON_COUNTS() { return "TextonCounts"; }
  static const char* QUANTIZATION_ERROR() { return "QuantizationError"; }
  static const char* RELATIVE_QUANTIZATION_ERROR() { return "RelativeQuantizationError"; }
  static const char* KMEANS_ITERATIONS() { return "KMeansIterations"; }
  static const char* KMEANS_CONVERGED() { return "KMeansConverged"; }
  static const char* KMEANS_SEARCH_SHARE() { return "KMeansSearchShare"; }
  static const char* SELECTED_IMAGES() { return "SelectedImages"; }
  ///@}

  ///@{
  /**
   * The number of textons n_t, from 1 to the number of texels. Default 64.
   */
  vtkSetMacro(NumberOfTextons, int);
  vtkGetMacro(NumberOfTextons, int);
  ///@}

  ///@{
  /**
   * For a model input: the number of terms N of each channel in the image
   * stack, requested from the producer; 0 uses all of the model's.
   * Default 0.
   */
  vtkSetMacro(NumberOfTerms, int);
  vtkGetMacro(NumberOfTerms, int);
  ///@}

  ///@{
  /**
   * For a sample input: the number n_s of images selected, from 1 to the
   * sample's. Default 12.
   */
  vtkSetMacro(NumberOfSelectedImages, int);
  vtkGetMacro(NumberOfSelectedImages, int);
  ///@}

  ///@{
  /**
   * The seed of k-means++ and of FLANN's random numbers. Default 1.
   */
  vtkSetMacro(Seed, unsigned int);
  vtkGetMacro(Seed, unsigned int);
  ///@}

  ///@{
  /**
   * The most Lloyd updates. Default 100.
   */
  vtkSetMacro(MaximumIterations, int);
  vtkGetMacro(MaximumIterations, int);
  ///@}

  ///@{
  /**
   * The share of the labels, from 0 to below 1, that an assignment may
   * still change when the Lloyd iterations stop as converged. Default
   * 0.001; 0 iterates until no label changes. On 128 x 128 texels the
   * assignment changes fewer than 0.15 % of the labels from about the 24th
   * iteration on, but some for another 25 (a few texels between two
   * centres).
   */
  vtkSetMacro(ConvergenceShare, double);
  vtkGetMacro(ConvergenceShare, double);
  ///@}

  enum SearchMethods
  {
    KMeansTree = 0,
    KDTreeForest = 1,
    Linear = 2
  };

  ///@{
  /**
   * How the assignment step finds the nearest centre (see the class
   * description). Default Linear.
   */
  vtkSetClampMacro(SearchMethod, int, KMeansTree, Linear);
  vtkGetMacro(SearchMethod, int);
  void SetSearchMethodToKMeansTree() { this->SetSearchMethod(KMeansTree); }
  void SetSearchMethodToKDTreeForest() { this->SetSearchMethod(KDTreeForest); }
  void SetSearchMethodToLinear() { this->SetSearchMethod(Linear); }
  ///@}

  ///@{
  /**
   * FLANN's search parameters: Checks, the centres compared per search
   * (KMeansTree and KDTreeForest), at least 1 (default 32); Trees, the
   * kd-trees of the forest, at least 1 (default 4); Branching, the k-means
   * tree's branching factor, at least 2 (default 16).
   */
  vtkSetMacro(Checks, int);
  vtkGetMacro(Checks, int);
  vtkSetMacro(Trees, int);
  vtkGetMacro(Trees, int);
  vtkSetMacro(Branching, int);
  vtkGetMacro(Branching, int);
  ///@}

  /**
   * K-means of the tuples of points (one point per tuple) into
   * NumberOfTextons clusters with this object's Seed, MaximumIterations and
   * search, exactly as RequestData clusters the appearance vectors: labels
   * gets one label per point and centers NumberOfTextons tuples of the
   * centres. Returns the number of centre updates made, or -1 (with an
   * error) when the parameters or the points do not allow it.
   */
  int ClusterPoints(vtkFloatArray* points, vtkIntArray* labels, vtkDoubleArray* centers);

  /**
   * Whether the last clustering (ClusterPoints or an update) ended with an
   * assignment that changed at most ConvergenceShare of the labels.
   */
  vtkGetMacro(Converged, bool);

  /**
   * The share of the last clustering's assignments (texels times
   * assignments) that needed a search, the others settled by the triangle
   * inequality (see the class description).
   */
  vtkGetMacro(SearchShare, double);

protected:
  vtkBTFTextonAnalysis();
  ~vtkBTFTextonAnalysis() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestUpdateExtent(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  int NumberOfTextons = 64;
  int NumberOfTerms = 0;
  int NumberOfSelectedImages = 12;
  unsigned int Seed = 1;
  int MaximumIterations = 100;
  double ConvergenceShare = 0.001;
  int SearchMethod = Linear;
  int Checks = 32;
  int Trees = 4;
  int Branching = 16;
  bool Converged = false;
  double SearchShare = 0.0;

private:
  vtkBTFTextonAnalysis(const vtkBTFTextonAnalysis&) = delete;
  void operator=(const vtkBTFTextonAnalysis&) = delete;

  // ClusterPoints with progress over [progressBegin, 1]; aborted tells
  // whether AbortExecute stopped it.
  int Cluster(vtkFloatArray* points, vtkIntArray* labels, vtkDoubleArray* centers,
    double progressBegin, bool& aborted);
};

#endif
