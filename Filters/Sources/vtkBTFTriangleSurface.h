/**
 * @class   vtkBTFTriangleSurface
 * @brief   The triangles of a surface, triangulated only when needed.
 *
 * One way for the filters that accept any polygonal surface but work on
 * triangles (vtkBTFSurfaceFrames, vtkBTFCleanSurface): a surface that has
 * only triangles is used as it is, anything else goes through
 * vtkTriangleFilter with its vertices and lines dropped.
 */

#ifndef vtkBTFTriangleSurface_h
#define vtkBTFTriangleSurface_h

#include "vtkBTFSourcesModule.h" // For export macro
#include "vtkSmartPointer.h"     // For the returned surface

class vtkPolyData;

class VTKBTFSOURCES_EXPORT vtkBTFTriangleSurface
{
public:
  /**
   * input itself when its polygons are all triangles, it has no strips and,
   * unless ignoreVertsAndLines is true, no vertices or lines; otherwise its
   * polygons and strips triangulated by vtkTriangleFilter, with vertices and
   * lines dropped and the points passed unchanged. nullptr when the
   * triangulation changed the number of points (the caller says so).
   */
  static vtkSmartPointer<vtkPolyData> Triangulate(vtkPolyData* input, bool ignoreVertsAndLines);
};

#endif
