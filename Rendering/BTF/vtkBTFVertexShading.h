/**
 * @class   vtkBTFVertexShading
 * @brief   A synthesized surface shaded at its vertices: f = G'(x)^T P(v_q,
 *          l_q) per vertex, as point colours for an ordinary mapper.
 *
 * Input 0 is a surface with point `Normals`, `Tangents` (and optional
 * `Bitangents`, for the handedness, as vtkBTFSoftwareRenderer uses them)
 * and a point array of per-vertex geometry maps G' (GeometryMapsArrayName,
 * default `GeometryMaps`): N x C components, component c * N + i the term i
 * of channel c, C the model's channels. Input 1 is a vtkBTFModel on a
 * regular Omega grid (`AngularGrid`): its PAFs P, colour model and light
 * cosine factor.
 *
 * At each vertex q, with its frame {T, B, N} (T the tangent orthonormalized
 * against the normal, B = N x T or T x N as the bitangent says), the value
 * is, as a texel of vtkBTFSoftwareRenderer's intermediate texture, the sum
 * over the lights of intensity * colour * f(v_q, l_q): the first
 * min(NumberOfTerms, N) terms of G' times the PAFs interpolated
 * quadrilinearly over the angular grid (or nearest) at (Omega^-1(v_q),
 * Omega^-1(l_q)), decoded to linear RGB by the model's colour model, times
 * cos theta_l with LightCosineFactor. A camera or light below a vertex's
 * horizon contributes nothing; a vertex with a zero normal is black. The
 * filter asks its model producer for NumberOfTerms terms
 * (vtkBTFModelAlgorithm::REQUESTED_TERMS); a model with fewer terms than
 * are summed is an error.
 *
 * The output is the surface with point arrays `Radiance` (linear RGB,
 * float) and `Colors` (the active scalars: 8-bit sRGB of Exposure *
 * radiance, 3 components), to be drawn by a vtkPolyDataMapper with
 * SetColorModeToDirectScalars and lighting off.
 *
 * Progress (ProgressEvent) grows with the vertices done; a progress
 * observer may set AbortExecute, and then the output is empty.
 */

#ifndef vtkBTFVertexShading_h
#define vtkBTFVertexShading_h

#include "vtkBTFRenderingModule.h" // For export macro
#include "vtkBTFVocabulary.h"      // For the array names
#include "vtkPolyDataAlgorithm.h"
#include "vtkSmartPointer.h" // For members

class vtkCamera;
class vtkLightCollection;

class VTKBTFRENDERING_EXPORT vtkBTFVertexShading : public vtkPolyDataAlgorithm
{
public:
  static vtkBTFVertexShading* New();
  vtkTypeMacro(vtkBTFVertexShading, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Names of the output's point arrays.
   */
  static const char* RADIANCE() { return vtkBTFVocabulary::RadianceArray; }
  static const char* COLORS() { return "Colors"; }
  ///@}

  ///@{
  /**
   * The model (input 1).
   */
  void SetBTFConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetBTFData(vtkDataObject* btf) { this->SetInputDataObject(1, btf); }
  ///@}

  ///@{
  /**
   * The camera and the lights of the scene (a renderer's active camera and
   * light collection). Changing them re-executes.
   */
  void SetCamera(vtkCamera* camera);
  vtkCamera* GetCamera();
  void SetLights(vtkLightCollection* lights);
  vtkLightCollection* GetLights();
  ///@}

  ///@{
  /**
   * The point array of per-vertex geometry maps. Default `GeometryMaps`.
   */
  vtkSetStringMacro(GeometryMapsArrayName);
  vtkGetStringMacro(GeometryMapsArrayName);
  ///@}

  ///@{
  /**
   * Terms to sum (at most the N of the geometry maps). Default 40.
   */
  vtkSetClampMacro(NumberOfTerms, int, 1, VTK_INT_MAX);
  vtkGetMacro(NumberOfTerms, int);
  ///@}

  ///@{
  /**
   * Quadrilinear interpolation over the angular grid (default) or nearest.
   */
  vtkSetMacro(Interpolate, bool);
  vtkGetMacro(Interpolate, bool);
  vtkBooleanMacro(Interpolate, bool);
  ///@}

  ///@{
  /**
   * The factor on the radiance before the sRGB encoding of `Colors`.
   * Default 1.
   */
  vtkSetMacro(Exposure, double);
  vtkGetMacro(Exposure, double);
  ///@}

  vtkMTimeType GetMTime() override;

protected:
  vtkBTFVertexShading();
  ~vtkBTFVertexShading() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  vtkSmartPointer<vtkCamera> Camera;
  vtkSmartPointer<vtkLightCollection> Lights;
  char* GeometryMapsArrayName = nullptr;
  int NumberOfTerms = 40;
  bool Interpolate = true;
  double Exposure = 1.0;

private:
  vtkBTFVertexShading(const vtkBTFVertexShading&) = delete;
  void operator=(const vtkBTFVertexShading&) = delete;
};

#endif
