/**
 * @class   vtkBTFSample
 * @brief   Conventions and checks for a BTF sample stored in vtkImageData.
 *
 * A BTF sample is a vtkImageData of dimensions (X, Y, M): X x Y texels and
 * M images, one per (view, light) pair. Its point data holds `BTF`, a
 * 3-component float array of linear RGB radiance under a directional light
 * of unit irradiance at normal incidence. Its field data holds
 * `ViewDirections` and `LightDirections` (M x 3 unit vectors in the local
 * frame, z >= 0) and, on a regular Omega grid, `AngularGrid` (see
 * vtkBTFAngularGrid).
 *
 * Every filter calls Validate() on its input and fails with the message.
 */

#ifndef vtkBTFSample_h
#define vtkBTFSample_h

#include "vtkBTFCoreModule.h" // For export macro
#include "vtkObject.h"

#include <string> // For the validation message

class vtkDataArray;
class vtkFieldData;
class vtkFloatArray;
class vtkImageData;
class vtkInformation;

class VTKBTFCORE_EXPORT vtkBTFSample : public vtkObject
{
public:
  static vtkBTFSample* New();
  vtkTypeMacro(vtkBTFSample, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Names of the arrays of a sample.
   */
  static const char* BTF_ARRAY() { return "BTF"; }
  static const char* VIEW_DIRECTIONS() { return "ViewDirections"; }
  static const char* LIGHT_DIRECTIONS() { return "LightDirections"; }
  static const char* ANGULAR_GRID() { return "AngularGrid"; }
  ///@}

  /**
   * Check that sample follows the conventions above: dimensions, the BTF
   * array's type, components and size, every BTF value finite (the message
   * names the first one that is not: texel, image and channel), the
   * direction arrays (finite, unit length within 1e-4, z >= -1e-6), and when
   * `AngularGrid` is present, that its size matches M and that the
   * directions are the grid's cell centres in its image order (within
   * 1e-5). Returns an empty string when the sample is valid, otherwise a
   * message that names the problem.
   */
  static std::string Validate(vtkImageData* sample);

  /**
   * The direction part of Validate(), for any field data (a model's, or
   * arrays read from a file): `ViewDirections` and `LightDirections` of m
   * unit upper directions and, if there is an `AngularGrid`, agreement with
   * it. Returns an empty string or the message.
   */
  static std::string ValidateDirections(vtkFieldData* fd, vtkIdType m);

  /**
   * Check one direction array: 3 components, `count` tuples (any positive
   * number when count < 0), every tuple finite, of unit length within 1e-4
   * and with z >= -1e-6. Returns an empty string or a message naming the
   * array (as `name`) and the first bad tuple.
   */
  static std::string CheckDirections(vtkDataArray* array, const char* name, vtkIdType count);

  /**
   * The pipeline information of a sample of x * y texels and m images that
   * a source or reader announces in RequestInformation: the whole extent,
   * unit spacing, origin 0 and float RGB scalars.
   */
  static void SetOutputInformation(vtkInformation* outInfo, int x, int y, vtkIdType m);

  /**
   * The `BTF` array of a sample, or nullptr if it has none of type float.
   */
  static vtkFloatArray* GetBTFArray(vtkImageData* sample);

  /**
   * Whether a sample of x * y * m texels can be allocated, computed in
   * 64-bit arithmetic without overflow: every dimension at least 1, its
   * 3 x y m values within what a VTK array indexes, and their bytes within
   * this machine's physical memory. Returns an empty string or a message
   * with the sizes.
   */
  static std::string CheckSize(vtkTypeInt64 x, vtkTypeInt64 y, vtkTypeInt64 m);

  /**
   * Give sample the dimensions (x, y, m), unit spacing, and a zeroed `BTF`
   * array of x * y * m RGB tuples. Returns false if CheckSize() refuses the
   * size or an allocation fails (never throws).
   */
  static bool Allocate(vtkImageData* sample, int x, int y, int m);

protected:
  vtkBTFSample() = default;
  ~vtkBTFSample() override = default;

private:
  vtkBTFSample(const vtkBTFSample&) = delete;
  void operator=(const vtkBTFSample&) = delete;
};

#endif
