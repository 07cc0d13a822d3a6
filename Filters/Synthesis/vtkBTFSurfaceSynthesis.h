/**
 * @class   vtkBTFSurfaceSynthesis
 * @brief   A surface texton map and the geometry maps G' on a retiled mesh.
 *
 * Surface BTF synthesis (Liu et al. 2004, section 3.3): the sample's 3D
 * texton map t_in is synthesized over the vertices of a densely retiled
 * mesh as in Tong et al. 2002 (after Wei and Levoy 2001, Turk 2001, with
 * k-coherence search), and every vertex then carries the geometry maps of
 * the texel it copies, G'(x) = G(s(x)); the PAFs are untouched, so that
 * f'(x, v, l) = G'(x)^T P(v, l).
 *
 * **Inputs.** Port 0: the mesh (vtkPolyData with polygons, point arrays
 * `Normals` and `Tangents`, 3 components each, e.g. from
 * vtkBTFOrientationField, vtkPolyDataTangents or vtkBTFSurfaceFrames);
 * the bitangent is N x T after T is made orthogonal to N. Port 1: the
 * output of vtkBTFTextonAnalysis (point array `TextonLabels`, field array
 * `TextonDotProducts` M). Port 2: the BTF model, of the texton map's size,
 * for its geometry maps; with NumberOfTerms > 0 the filter asks for just
 * those terms (vtkBTFModelAlgorithm::REQUESTED_TERMS).
 *
 * **Sample space.** A sample coordinate s = (x, y) is a continuous texel
 * position in [0, W) x [0, H), periodic (the sample tiles); texel (i, j)
 * has its centre at s = (i, j). The texton of s is that of the nearest
 * texel; G(s) is the bilinear interpolation of the four texels around s
 * (periodic).
 *
 * **Texton distance.** dist(a, b) = M_aa + M_bb - 2 M_ab = |t_a - t_b|^2,
 * from M alone (no appearance vectors). For the approximate search, the
 * textons are embedded by their coordinates on the leading principal
 * components of the sample's texels (see EmbeddingEnergy), whose Euclidean
 * distances approximate these (exactly, with all components, for the
 * textons the sample holds).
 *
 * **Flattened neighbourhoods.** The neighbours of a vertex v are the
 * vertices of its level within a 3D distance of R / Scale (R the radius in
 * texels at that level); neighbour n sits at the sample offset
 * o_n = Scale ((x_n - x_v) . T_v, (x_n - x_v) . B_v), in texels.
 * The cost of a sample coordinate p at v is the mean over its neighbours
 * of dist(t_in(s_n), t_in(p + o_n)), s_n being the neighbour's current
 * sample coordinate.
 *
 * **Hierarchy.** Of the L levels (NumberOfLevels, or the sample's own
 * with 0), level L - 1 (the finest) holds all vertices;
 * each coarser level is a Poisson-disk subset of the next finer one with
 * radius h 2^k (h the mean edge length, k levels above the finest), chosen
 * greedily in a seeded order. At k levels above the finest the
 * neighbourhood radius is NeighbourhoodRadius 2^k texels, so that every
 * level sees about the same number of neighbours, at larger scales. The
 * coarsest level starts from uniformly random sample coordinates (Seed);
 * each finer level starts from the nearest vertex c of the coarser one,
 * s_v = s_c + o_v (v's offset in c's frame).
 *
 * **Passes.** The vertices of a level are coloured greedily (in a seeded
 * order) so that no vertex shares its colour with a vertex of its
 * neighbourhood or one whose neighbourhood holds it. NumberOfPasses passes
 * per level visit the colours in a seeded order, the vertices of one
 * colour at the same time (vtkSMPTools; none reads another's assignment),
 * so that later colours see the new assignments (Gauss-Seidel), and give
 * each vertex the best of these candidates:
 * - its current coordinate;
 * - k-coherence: for every neighbour n, the coherent coordinate
 *   b = s_n - o_n and, with q the texel nearest b, q' + (b - q) for the
 *   KCoherence texels q' most similar to q (per level, by comparing the
 *   sample's own neighbourhoods of the level's grid: the textons at the
 *   integer offsets g 2^k with |g| <= NeighbourhoodRadius; a FLANN search
 *   in the index below, made when a vertex first needs q's set, so only
 *   for the texels that the level's vertices reach);
 * - FLANN: the texels whose grid neighbourhoods are nearest (a FLANN
 *   k-means tree, Checks leaves visited, FLANNNeighbours results) to the
 *   vertex's neighbourhood resampled on that grid (at each grid offset the
 *   texton of the neighbour nearest to it, within 0.75 2^k texels, else
 *   the mean embedding of the sample's textons); the search is made only
 *   where the best candidate above costs more than a threshold (see
 *   SearchThreshold).
 * Ties keep the first candidate in this order. With CandidateMode
 * Exhaustive, the candidates are instead the current coordinate and every
 * texel of the sample (Wei and Levoy 2001's exhaustive search, the
 * baseline of k-coherence), each at its full cost. The result is deterministic:
 * it depends on the inputs, the parameters and Seed only (FLANN's random
 * numbers are seeded from Seed), not on the number of threads: a vertex's
 * update reads only vertices of other colours.
 *
 * **Output.** The mesh (points, cells and arrays shared) with point arrays
 * - `SampleCoordinates` (double, 2 components): s(x) in texels;
 * - `TextonLabels` (int): t_in(s(x));
 * - `GeometryMaps` (float, C N components): G'(x), component c N + i being
 *   term i of channel c (N = NumberOfTerms, or all of the model's);
 * - `NeighbourhoodError` (double): the vertex's final cost at the finest
 *   level, the mean texton distance from its neighbourhood to the sample
 *   neighbourhood it copies;
 * and field arrays (one tuple each)
 * - `SynthesisNeighbourhoodErrorMean`, `SynthesisNeighbourhoodErrorP95`:
 *   the mean and the 95th percentile (nearest rank) over the finest
 *   level's vertices of their final cost;
 * - `SynthesisSampleErrorMean`, `SynthesisSampleErrorP95`: the same
 *   figures for the sample itself: for every texel q, the least mean
 *   texton distance between its finest-level grid neighbourhood (the
 *   textons at the integer offsets g, 0 < |g| <= NeighbourhoodRadius) and
 *   that of another texel p, over all p farther than NeighbourhoodRadius
 *   from q (periodic; itself and the texels whose neighbourhoods overlap
 *   it most are excluded), found exactly (a branch-and-bound scan of all
 *   texels); NaN if no texel is that far;
 * - `SynthesisRandomErrorMean`, `SynthesisRandomErrorP95`: the same
 *   figures as the neighbourhood error for a random assignment (uniform
 *   sample coordinates, from Seed) of the finest level;
 * - `SynthesisTextonHistogramChiSquared`: the chi-squared distance
 *   0.5 sum_t (h_t - g_t)^2 / (h_t + g_t) (from 0 to 1) between the
 *   histogram h of the output's TextonLabels over the vertices and the
 *   sample's texton histogram g (both normalized to sum 1);
 *   `SynthesisRandomTextonHistogramChiSquared`: the same for the random
 *   assignment (near 0, a random assignment copies the sample's histogram:
 *   the histogram alone does not tell a synthesis from noise);
 * - `SynthesisSearches` (vtkIdType): the FLANN searches made;
 *   `SynthesisSearchSeconds`: their time summed over threads;
 * - with CompareSearch on, `SynthesisLinearSearchSeconds`: the time of the
 *   same searches as a linear scan (FLANN's brute-force index), summed
 *   over threads; `SynthesisSearchIdenticalShare`: the share of searches
 *   whose results are the linear scan's texels (as a set);
 *   `SynthesisSearchEqualDistanceShare`: the share whose result distances
 *   all equal the linear scan's (the periodic sample has many equally
 *   near texels, so this is the share of exact answers) (NaN without
 *   searches);
 * - `SynthesisMeasureSeconds`: the time of the quality figures above (part
 *   of SynthesisSeconds), and `SynthesisMeasureCPUSeconds` the process's CPU
 *   time (all threads) over the same part;
 * - `SynthesisSampleSeconds`: the time of what depends on the sample and
 *   the parameters only (the levels' grid neighbourhoods of the sample and
 *   their FLANN indices; part of SynthesisSeconds), which a synthesis of
 *   several meshes from one sample could share (the k-coherence sets depend
 *   on the sample only too, but are searched for during the passes, where
 *   needed, and counted there); it runs on a thread of its own beside the
 *   mesh's hierarchy, so SynthesisSeconds less it undercounts the rest;
 * - `SynthesisCoherence`: the share of the finest level's neighbour pairs
 *   (v, n) whose sample coordinates differ by the offset o_n within half a
 *   texel (periodic);
 * - `SynthesisLevelSizes` (vtkIdType, one component per level, coarse to
 *   fine): the vertices of each level;
 * - `SynthesisEmbeddingSize` (int): the principal components kept for the
 *   searches (see EmbeddingEnergy);
 * - `SynthesisLevels`, `SynthesisPasses` (int), `SynthesisSeconds`.
 */

#ifndef vtkBTFSurfaceSynthesis_h
#define vtkBTFSurfaceSynthesis_h

#include "vtkBTFSynthesisModule.h" // For export macro
#include "vtkBTFVocabulary.h"      // For the array names
#include "vtkPolyDataAlgorithm.h"

class VTKBTFSYNTHESIS_EXPORT vtkBTFSurfaceSynthesis : public vtkPolyDataAlgorithm
{
public:
  static vtkBTFSurfaceSynthesis* New();
  vtkTypeMacro(vtkBTFSurfaceSynthesis, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Names of the output's arrays (see the class description).
   */
  static const char* SAMPLE_COORDINATES() { return vtkBTFVocabulary::SampleCoordinatesArray; }
  static const char* TEXTON_LABELS() { return vtkBTFVocabulary::TextonLabelsArray; }
  static const char* GEOMETRY_MAPS() { return vtkBTFVocabulary::GeometryMapsArray; }
  static const char* NEIGHBOURHOOD_ERROR() { return "NeighbourhoodError"; }
  static const char* NEIGHBOURHOOD_ERROR_MEAN() { return "SynthesisNeighbourhoodErrorMean"; }
  static const char* NEIGHBOURHOOD_ERROR_P95() { return "SynthesisNeighbourhoodErrorP95"; }
  static const char* COHERENCE() { return "SynthesisCoherence"; }
  static const char* LEVEL_SIZES() { return "SynthesisLevelSizes"; }
  static const char* LEVELS() { return "SynthesisLevels"; }
  static const char* PASSES() { return "SynthesisPasses"; }
  static const char* SECONDS() { return "SynthesisSeconds"; }
  static const char* SAMPLE_ERROR_MEAN() { return "SynthesisSampleErrorMean"; }
  static const char* SAMPLE_ERROR_P95() { return "SynthesisSampleErrorP95"; }
  static const char* RANDOM_ERROR_MEAN() { return "SynthesisRandomErrorMean"; }
  static const char* RANDOM_ERROR_P95() { return "SynthesisRandomErrorP95"; }
  static const char* HISTOGRAM_CHI_SQUARED() { return "SynthesisTextonHistogramChiSquared"; }
  static const char* RANDOM_HISTOGRAM_CHI_SQUARED()
  {
    return "SynthesisRandomTextonHistogramChiSquared";
  }
  static const char* SEARCHES() { return "SynthesisSearches"; }
  static const char* SEARCH_SECONDS() { return "SynthesisSearchSeconds"; }
  static const char* LINEAR_SEARCH_SECONDS() { return "SynthesisLinearSearchSeconds"; }
  static const char* SEARCH_IDENTICAL_SHARE() { return "SynthesisSearchIdenticalShare"; }
  static const char* SEARCH_EQUAL_DISTANCE_SHARE() { return "SynthesisSearchEqualDistanceShare"; }
  static const char* MEASURE_SECONDS() { return "SynthesisMeasureSeconds"; }
  static const char* MEASURE_CPU_SECONDS() { return "SynthesisMeasureCPUSeconds"; }
  static const char* SAMPLE_SECONDS() { return "SynthesisSampleSeconds"; }
  static const char* EMBEDDING_SIZE() { return "SynthesisEmbeddingSize"; }
  ///@}

  ///@{
  /**
   * Connections: the mesh (port 0), the texton analysis (port 1), the
   * model (port 2).
   */
  void SetTextonConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetModelConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(2, output); }
  ///@}

  ///@{
  /**
   * Sample texels per unit length of the surface, positive. Default 1.
   * The mesh's mean edge length times Scale (texels per edge) must be at
   * least 0.5 (less is less than a texel per triangle), at most
   * NeighbourhoodRadius (more leaves the neighbourhoods empty) and below
   * the sample's width and height (the whole sample within one triangle).
   */
  vtkSetMacro(Scale, double);
  vtkGetMacro(Scale, double);
  ///@}

  ///@{
  /**
   * The neighbourhood radius at the finest level, in texels, from 1 to 8.
   * Default 2.
   */
  vtkSetMacro(NeighbourhoodRadius, double);
  vtkGetMacro(NeighbourhoodRadius, double);
  ///@}

  ///@{
  /**
   * Levels of the mesh hierarchy, from 3 to 12, or 0 (the default) for the
   * levels the sample needs: the fewest, at least 3 and at most 12, whose
   * coarsest neighbourhood, of radius NeighbourhoodRadius 2^(L - 1) texels,
   * reaches a quarter of the sample's larger side s:
   * L = 1 + ceil(log2(s / (4 NeighbourhoodRadius))). The neighbourhoods are
   * measured in texels, so L does not depend on Scale. With fewer, the
   * coarse levels see less than a feature of the sample and the synthesis
   * can settle on one texton everywhere (3 levels collapse a 128 x 128
   * `hole` sample to its flat part). The levels used are in the output's
   * field array SynthesisLevels.
   */
  vtkSetMacro(NumberOfLevels, int);
  vtkGetMacro(NumberOfLevels, int);
  ///@}

  /**
   * The levels that NumberOfLevels 0 takes for a width x height sample and
   * a NeighbourhoodRadius (see NumberOfLevels); 0 if the sizes are not
   * positive or the radius is not from 1 to 8.
   */
  static int LevelsForSample(int width, int height, double radius);

  ///@{
  /**
   * Passes per level, from 2 to 64. Default 2.
   */
  vtkSetMacro(NumberOfPasses, int);
  vtkGetMacro(NumberOfPasses, int);
  ///@}

  ///@{
  /**
   * k of the k-coherence search, from 0 to 64. Default 4.
   */
  vtkSetMacro(KCoherence, int);
  vtkGetMacro(KCoherence, int);
  ///@}

  ///@{
  /**
   * FLANN's leaves visited per search (at least 1, default 32) and the
   * results it gives per vertex (0 to 64, default 2; 0 skips the search).
   */
  vtkSetMacro(Checks, int);
  vtkGetMacro(Checks, int);
  vtkSetMacro(FLANNNeighbours, int);
  vtkGetMacro(FLANNNeighbours, int);
  ///@}

  enum CandidateModes
  {
    KCoherenceAndFLANN = 0,
    Exhaustive = 1
  };

  ///@{
  /**
   * The candidates of a vertex (see Passes in the class description):
   * KCoherenceAndFLANN (default) or Exhaustive, every texel of the sample
   * (the baseline that k-coherence replaces; slower by about the sample's
   * texels over the k-coherence candidates).
   */
  vtkSetClampMacro(CandidateMode, int, KCoherenceAndFLANN, Exhaustive);
  vtkGetMacro(CandidateMode, int);
  void SetCandidateModeToKCoherenceAndFLANN() { this->SetCandidateMode(KCoherenceAndFLANN); }
  void SetCandidateModeToExhaustive() { this->SetCandidateMode(Exhaustive); }
  ///@}

  ///@{
  /**
   * Whether every FLANN search is repeated as a linear scan, to measure the
   * approximate search (its share of exact answers and its speed-up; see
   * the field arrays). Results are the same as without. Default off.
   */
  vtkSetMacro(CompareSearch, bool);
  vtkGetMacro(CompareSearch, bool);
  vtkBooleanMacro(CompareSearch, bool);
  ///@}

  ///@{
  /**
   * The share of the sample's texton variance that the FLANN searches'
   * embedding keeps, in (0, 1]. Default 0.9.
   *
   * The searches compare the textons through a Euclidean embedding of M:
   * the principal components of the sample's texels in texton space (from
   * M and the sample's texton histogram alone), of which the leading ones
   * holding this share of the variance are kept. Each search vector has
   * that many values per grid offset, so fewer components make the index
   * and every search proportionally cheaper; the candidates found are
   * still judged by their exact cost through M. With 1, distances in the
   * embedding are the texton distances exactly for the textons the sample
   * holds (a texton of no texel is projected onto their components). A
   * value outside (0, 1] is refused by RequestData.
   */
  vtkSetMacro(EmbeddingEnergy, double);
  vtkGetMacro(EmbeddingEnergy, double);
  ///@}

  ///@{
  /**
   * Where the FLANN search is made, from 0 to 1. Default 0.1.
   *
   * A vertex is searched for only where the best of its k-coherence
   * candidates (and its current coordinate) costs more than SearchThreshold
   * times the mean texton distance of two random texels of the sample (the
   * expected cost of a random assignment, sum_ab g_a g_b dist(a, b), g the
   * sample's texton histogram): k-coherence first, and FLANN where it
   * fails. With 0, every vertex is searched for unless a candidate matches
   * exactly (cost 0), where the search's candidates could only tie.
   */
  vtkSetMacro(SearchThreshold, double);
  vtkGetMacro(SearchThreshold, double);
  ///@}

  ///@{
  /**
   * Terms N of every channel in G'; 0 takes all of the model's. Default 0.
   */
  vtkSetMacro(NumberOfTerms, int);
  vtkGetMacro(NumberOfTerms, int);
  ///@}

  ///@{
  /**
   * The seed of the initial assignment, the orders and FLANN. Default 1.
   */
  vtkSetMacro(Seed, unsigned int);
  vtkGetMacro(Seed, unsigned int);
  ///@}

protected:
  vtkBTFSurfaceSynthesis();
  ~vtkBTFSurfaceSynthesis() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestUpdateExtent(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  double Scale = 1.0;
  double NeighbourhoodRadius = 2.0;
  int NumberOfLevels = 0;
  int NumberOfPasses = 2;
  int KCoherence = 4;
  int Checks = 32;
  int FLANNNeighbours = 2;
  double EmbeddingEnergy = 0.9;
  double SearchThreshold = 0.1;
  int NumberOfTerms = 0;
  unsigned int Seed = 1;
  int CandidateMode = KCoherenceAndFLANN;
  bool CompareSearch = false;

private:
  vtkBTFSurfaceSynthesis(const vtkBTFSurfaceSynthesis&) = delete;
  void operator=(const vtkBTFSurfaceSynthesis&) = delete;
};

#endif
