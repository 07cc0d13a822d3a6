#include "vtkBTFCleanSurface.h"

#include "vtkBTFTriangleSurface.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStaticPointLocator.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_degeneracies.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <sstream>
#include <utility>
#include <vector>

vtkStandardNewMacro(vtkBTFCleanSurface);

// Keeps the message of a refusal for the caller to report, and fails.
#define vtkBTFRefuse(x)                                                                            \
  do                                                                                               \
  {                                                                                                \
    std::ostringstream vtkBTFMessage;                                                              \
    vtkBTFMessage << x;                                                                            \
    this->Problem = vtkBTFMessage.str();                                                           \
    return false;                                                                                  \
  } while (false)

namespace
{
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
using Triangle = std::array<std::size_t, 3>;
namespace PMP = CGAL::Polygon_mesh_processing;

// Records the points that orient_polygon_soup adds to split non-manifold
// vertices, and any triangle it reverses (none, on a soup oriented here).
struct SplitVisitor : public PMP::Default_orientation_visitor
{
  std::vector<std::pair<std::size_t, std::size_t>>* Duplicated = nullptr;
  std::size_t* Reversed = nullptr;
  void duplicated_vertex(std::size_t original, std::size_t copy)
  {
    this->Duplicated->emplace_back(original, copy);
  }
  void polygon_orientation_reversed(std::size_t) { ++*this->Reversed; }
};

vtkSmartPointer<vtkIdTypeArray> Count(const char* name, vtkIdType value)
{
  auto array = vtkSmartPointer<vtkIdTypeArray>::New();
  array->SetName(name);
  array->InsertNextValue(value);
  return array;
}
}

//------------------------------------------------------------------------------
int vtkBTFCleanSurface::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (!this->CleanSurface(vtkPolyData::GetData(inputVector[0]), vtkPolyData::GetData(outputVector)))
  {
    vtkErrorMacro(<< this->Problem);
    return 0;
  }
  return 1;
}

//------------------------------------------------------------------------------
bool vtkBTFCleanSurface::CleanSurface(vtkPolyData* input, vtkPolyData* output)
{
  this->Problem.clear();
  this->NumberOfDroppedCells = this->NumberOfMergedPoints = 0;
  this->NumberOfCollapsedTriangles = this->NumberOfDuplicateTriangles = 0;
  this->NumberOfUnreferencedPoints = this->NumberOfFlippedTriangles = 0;
  this->NumberOfSplitVertices = this->NumberOfDegenerateTriangles = 0;
  this->NumberOfComponents = this->NumberOfBorderEdges = this->NumberOfNonManifoldEdges = 0;

  if (!std::isfinite(this->MergeTolerance) || this->MergeTolerance < 0.0 ||
    this->MergeTolerance > 0.01)
  {
    vtkBTFRefuse(
      "MergeTolerance is " << this->MergeTolerance << ", expected a number in [0, 0.01]");
  }
  if (!input || input->GetNumberOfPoints() < 1)
  {
    vtkBTFRefuse("the input surface is empty (no points)");
  }
  if (input->GetNumberOfPolys() + input->GetNumberOfStrips() < 1)
  {
    vtkBTFRefuse("the input surface has no triangles (no polygons or strips)");
  }
  this->NumberOfDroppedCells = input->GetNumberOfVerts() + input->GetNumberOfLines();

  // 1. Triangles only (vertices and lines are not used).
  vtkSmartPointer<vtkPolyData> surface = vtkBTFTriangleSurface::Triangulate(input, true);
  if (!surface)
  {
    vtkBTFRefuse("the input's polygons could not be triangulated");
  }
  const vtkIdType np = input->GetNumberOfPoints();
  vtkPoints* inPoints = input->GetPoints();
  std::vector<Triangle> triangles;
  triangles.reserve(surface->GetNumberOfPolys());
  {
    auto it = vtk::TakeSmartPointer(surface->GetPolys()->NewIterator());
    for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
    {
      vtkIdType n;
      const vtkIdType* ids;
      it->GetCurrentCell(n, ids);
      if (n == 3)
      {
        triangles.push_back({ static_cast<std::size_t>(ids[0]), static_cast<std::size_t>(ids[1]),
          static_cast<std::size_t>(ids[2]) });
      }
    }
  }
  if (triangles.empty())
  {
    vtkBTFRefuse("the input surface has no triangles after triangulation");
  }

  // The points the triangles use must be finite; they give the bounds.
  std::vector<char> used(np, 0);
  for (const Triangle& t : triangles)
  {
    used[t[0]] = used[t[1]] = used[t[2]] = 1;
  }
  double bounds[6] = { VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX,
    VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
  vtkNew<vtkPoints> usedPoints;
  usedPoints->SetDataTypeToDouble();
  std::vector<vtkIdType> usedIds;
  for (vtkIdType i = 0; i < np; ++i)
  {
    if (!used[i])
    {
      continue;
    }
    double p[3];
    inPoints->GetPoint(i, p);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
    {
      vtkBTFRefuse("point " << i << " of the input has a coordinate that is not finite");
    }
    for (int k = 0; k < 3; ++k)
    {
      bounds[2 * k] = std::min(bounds[2 * k], p[k]);
      bounds[2 * k + 1] = std::max(bounds[2 * k + 1], p[k]);
    }
    usedPoints->InsertNextPoint(p);
    usedIds.push_back(i);
  }
  const double diagonal = std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
    (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
    (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));

  // 2. Merge coincident points into the one of lowest id.
  std::vector<vtkIdType> representative(np);
  for (vtkIdType i = 0; i < np; ++i)
  {
    representative[i] = i;
  }
  {
    vtkNew<vtkPolyData> cloud;
    cloud->SetPoints(usedPoints);
    vtkNew<vtkStaticPointLocator> locator;
    locator->SetDataSet(cloud);
    locator->BuildLocator();
    std::vector<vtkIdType> map(usedIds.size(), -1);
    locator->MergePoints(this->MergeTolerance * diagonal, map.data());
    std::vector<vtkIdType> lowest(usedIds.size(), VTK_ID_MAX);
    for (std::size_t k = 0; k < usedIds.size(); ++k)
    {
      lowest[map[k]] = std::min(lowest[map[k]], usedIds[k]);
    }
    for (std::size_t k = 0; k < usedIds.size(); ++k)
    {
      representative[usedIds[k]] = lowest[map[k]];
      this->NumberOfMergedPoints += lowest[map[k]] != usedIds[k] ? 1 : 0;
    }
  }

  // 3. Collapsed and duplicate triangles.
  {
    std::vector<Triangle> kept;
    kept.reserve(triangles.size());
    for (Triangle t : triangles)
    {
      for (std::size_t& id : t)
      {
        id = static_cast<std::size_t>(representative[id]);
      }
      if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0])
      {
        ++this->NumberOfCollapsedTriangles;
        continue;
      }
      kept.push_back(t);
    }
    std::vector<std::pair<Triangle, std::size_t>> sorted(kept.size());
    for (std::size_t f = 0; f < kept.size(); ++f)
    {
      sorted[f].first = kept[f];
      std::sort(sorted[f].first.begin(), sorted[f].first.end());
      sorted[f].second = f;
    }
    std::sort(sorted.begin(), sorted.end());
    std::vector<char> duplicate(kept.size(), 0);
    for (std::size_t k = 1; k < sorted.size(); ++k)
    {
      if (sorted[k].first == sorted[k - 1].first)
      {
        duplicate[sorted[k].second] = 1;
        ++this->NumberOfDuplicateTriangles;
      }
    }
    triangles.clear();
    for (std::size_t f = 0; f < kept.size(); ++f)
    {
      if (!duplicate[f])
      {
        triangles.push_back(kept[f]);
      }
    }
  }
  if (triangles.empty())
  {
    vtkBTFRefuse("no triangle is left after merging coincident points (all collapsed)");
  }

  // 4. Unreferenced points go; the others keep their order.
  std::vector<vtkIdType> newId(np, -1);
  std::vector<vtkIdType> source;
  for (const Triangle& t : triangles)
  {
    for (std::size_t id : t)
    {
      newId[id] = 0;
    }
  }
  std::vector<Point> points;
  for (vtkIdType i = 0; i < np; ++i)
  {
    if (newId[i] == 0)
    {
      newId[i] = static_cast<vtkIdType>(source.size());
      source.push_back(i);
      double p[3];
      inPoints->GetPoint(i, p);
      points.emplace_back(p[0], p[1], p[2]);
    }
  }
  this->NumberOfUnreferencedPoints =
    np - this->NumberOfMergedPoints - static_cast<vtkIdType>(source.size());
  for (Triangle& t : triangles)
  {
    for (std::size_t& id : t)
    {
      id = static_cast<std::size_t>(newId[id]);
    }
  }

  // 5. Edges: border, manifold (two triangles) or not; orientation by a
  // breadth-first walk over the manifold edges.
  const std::size_t nf = triangles.size();
  struct Side
  {
    std::size_t A, B, Face;
    bool Forward;
    bool operator<(const Side& o) const
    {
      return A < o.A || (A == o.A && (B < o.B || (B == o.B && Face < o.Face)));
    }
  };
  std::vector<Side> sides;
  sides.reserve(3 * nf);
  for (std::size_t f = 0; f < nf; ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      const std::size_t a = triangles[f][k], b = triangles[f][(k + 1) % 3];
      sides.push_back({ std::min(a, b), std::max(a, b), f, a < b });
    }
  }
  std::sort(sides.begin(), sides.end());
  // For each triangle, its neighbours across manifold edges and whether the
  // neighbour runs the shared edge the same way (then one must flip).
  std::vector<std::vector<std::pair<std::size_t, bool>>> neighbours(nf);
  std::vector<char> onBorder(nf, 0);
  vtkIdType borderEdges = 0;
  for (std::size_t k = 0; k < sides.size();)
  {
    std::size_t end = k + 1;
    while (end < sides.size() && sides[end].A == sides[k].A && sides[end].B == sides[k].B)
    {
      ++end;
    }
    if (end - k == 1)
    {
      ++borderEdges;
      onBorder[sides[k].Face] = 1;
    }
    else if (end - k == 2)
    {
      const bool same = sides[k].Forward == sides[k + 1].Forward;
      neighbours[sides[k].Face].emplace_back(sides[k + 1].Face, same);
      neighbours[sides[k + 1].Face].emplace_back(sides[k].Face, same);
    }
    else
    {
      ++this->NumberOfNonManifoldEdges;
    }
    k = end;
  }
  if (this->NumberOfNonManifoldEdges > 0)
  {
    vtkBTFRefuse("the surface has " << this->NumberOfNonManifoldEdges
                                    << " non-manifold edges (shared by more than two triangles)");
  }
  std::vector<signed char> flip(nf, -1);
  const double centre[3] = { 0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]),
    0.5 * (bounds[4] + bounds[5]) };
  std::vector<std::size_t> component;
  for (std::size_t seed = 0; seed < nf; ++seed)
  {
    if (flip[seed] >= 0)
    {
      continue;
    }
    ++this->NumberOfComponents;
    component.clear();
    flip[seed] = 0;
    std::deque<std::size_t> queue{ seed };
    bool closed = true;
    while (!queue.empty())
    {
      const std::size_t f = queue.front();
      queue.pop_front();
      component.push_back(f);
      closed = closed && !onBorder[f];
      for (const auto& neighbour : neighbours[f])
      {
        const signed char wanted = static_cast<signed char>(flip[f] ^ (neighbour.second ? 1 : 0));
        if (flip[neighbour.first] < 0)
        {
          flip[neighbour.first] = wanted;
          queue.push_back(neighbour.first);
        }
        else if (flip[neighbour.first] != wanted)
        {
          vtkBTFRefuse("the surface cannot be oriented consistently (it is non-orientable, "
                       "like a Moebius band)");
        }
      }
    }
    // Keep the orientation most triangles have; a closed component encloses
    // a positive volume.
    std::size_t flipped = 0;
    for (std::size_t f : component)
    {
      flipped += flip[f];
    }
    bool invert = 2 * flipped > component.size();
    if (closed)
    {
      double volume = 0.0;
      for (std::size_t f : component)
      {
        double p[3][3];
        for (int c = 0; c < 3; ++c)
        {
          const Point& q = points[triangles[f][c]];
          for (int k = 0; k < 3; ++k)
          {
            p[c][k] = q[k] - centre[k];
          }
        }
        const double det = p[0][0] * (p[1][1] * p[2][2] - p[1][2] * p[2][1]) -
          p[0][1] * (p[1][0] * p[2][2] - p[1][2] * p[2][0]) +
          p[0][2] * (p[1][0] * p[2][1] - p[1][1] * p[2][0]);
        volume += flip[f] ? -det : det;
      }
      invert = volume < 0.0;
    }
    for (std::size_t f : component)
    {
      flip[f] = static_cast<signed char>(flip[f] ^ (invert ? 1 : 0));
      if (flip[f])
      {
        std::swap(triangles[f][1], triangles[f][2]);
        ++this->NumberOfFlippedTriangles;
      }
    }
  }
  this->NumberOfBorderEdges = borderEdges;

  // 6. Non-manifold vertices: one point per fan of triangles.
  {
    std::vector<std::pair<std::size_t, std::size_t>> duplicated;
    std::size_t reversed = 0;
    SplitVisitor visitor;
    visitor.Duplicated = &duplicated;
    visitor.Reversed = &reversed;
    PMP::orient_polygon_soup(points, triangles, CGAL::parameters::visitor(visitor));
    if (reversed > 0)
    {
      vtkBTFRefuse("CGAL reversed " << reversed << " triangles of a consistently oriented soup");
    }
    for (const auto& copy : duplicated)
    {
      if (copy.second != source.size())
      {
        vtkBTFRefuse(
          "CGAL numbered a split vertex " << copy.second << ", expected " << source.size());
      }
      source.push_back(source[copy.first]);
    }
    this->NumberOfSplitVertices = static_cast<vtkIdType>(duplicated.size());
  }

  // 7. Zero-area triangles, if any, through CGAL's repair.
  std::size_t degenerate = 0;
  for (const Triangle& t : triangles)
  {
    degenerate += CGAL::collinear(points[t[0]], points[t[1]], points[t[2]]) ? 1 : 0;
  }
  if (degenerate > 0)
  {
    Mesh mesh;
    PMP::polygon_soup_to_polygon_mesh(points, triangles, mesh);
    auto meshSource = mesh.add_property_map<Mesh::Vertex_index, vtkIdType>("v:source", -1).first;
    for (Mesh::Vertex_index v : mesh.vertices())
    {
      meshSource[v] = source[static_cast<std::size_t>(v)];
    }
    const std::size_t before = mesh.number_of_faces();
    const bool all = PMP::remove_degenerate_faces(mesh);
    mesh.collect_garbage();
    this->NumberOfDegenerateTriangles =
      static_cast<vtkIdType>(before) - static_cast<vtkIdType>(mesh.number_of_faces());
    if (mesh.number_of_faces() == 0)
    {
      vtkBTFRefuse("no triangle of nonzero area is left (all " << before << " are degenerate)");
    }
    if (!all)
    {
      std::size_t left = 0;
      for (Mesh::Face_index f : mesh.faces())
      {
        left += PMP::is_degenerate_triangle_face(f, mesh) ? 1 : 0;
      }
      vtkWarningMacro(<< left << " zero-area triangles could not be removed");
    }
    points.assign(mesh.points().begin(), mesh.points().end());
    source.clear();
    for (Mesh::Vertex_index v : mesh.vertices())
    {
      source.push_back(meshSource[v]);
    }
    triangles.clear();
    for (Mesh::Face_index f : mesh.faces())
    {
      Triangle t;
      int c = 0;
      for (Mesh::Vertex_index v : mesh.vertices_around_face(mesh.halfedge(f)))
      {
        t[c++] = static_cast<std::size_t>(v);
      }
      triangles.push_back(t);
    }
    std::vector<std::size_t> labels(mesh.number_of_faces());
    auto faceComponent = CGAL::make_property_map(labels);
    this->NumberOfComponents =
      static_cast<vtkIdType>(PMP::connected_components(mesh, faceComponent));
    std::vector<Mesh::Halfedge_index> border;
    PMP::border_halfedges(mesh.faces(), mesh, std::back_inserter(border));
    this->NumberOfBorderEdges = static_cast<vtkIdType>(border.size());
  }

  // The output: points of the input's precision, point data of the point
  // each stands for.
  vtkNew<vtkPoints> outPoints;
  outPoints->SetDataType(inPoints->GetDataType());
  outPoints->SetNumberOfPoints(static_cast<vtkIdType>(points.size()));
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    outPoints->SetPoint(static_cast<vtkIdType>(i), points[i].x(), points[i].y(), points[i].z());
  }
  vtkNew<vtkCellArray> polys;
  polys->AllocateExact(
    static_cast<vtkIdType>(triangles.size()), 3 * static_cast<vtkIdType>(triangles.size()));
  for (const Triangle& t : triangles)
  {
    const vtkIdType ids[3] = { static_cast<vtkIdType>(t[0]), static_cast<vtkIdType>(t[1]),
      static_cast<vtkIdType>(t[2]) };
    polys->InsertNextCell(3, ids);
  }
  output->Initialize();
  output->SetPoints(outPoints);
  output->SetPolys(polys);
  vtkPointData* outPD = output->GetPointData();
  outPD->CopyAllocate(input->GetPointData(), static_cast<vtkIdType>(points.size()));
  for (std::size_t i = 0; i < source.size(); ++i)
  {
    outPD->CopyData(input->GetPointData(), source[i], static_cast<vtkIdType>(i));
  }
  if (this->NumberOfFlippedTriangles > 0 && outPD->GetNormals())
  {
    outPD->RemoveArray(outPD->GetNormals()->GetName());
  }
  vtkFieldData* fd = output->GetFieldData();
  fd->PassData(input->GetFieldData());
  fd->AddArray(Count(DROPPED_CELLS(), this->NumberOfDroppedCells));
  fd->AddArray(Count(MERGED_POINTS(), this->NumberOfMergedPoints));
  fd->AddArray(Count(COLLAPSED_TRIANGLES(), this->NumberOfCollapsedTriangles));
  fd->AddArray(Count(DUPLICATE_TRIANGLES(), this->NumberOfDuplicateTriangles));
  fd->AddArray(Count(UNREFERENCED_POINTS(), this->NumberOfUnreferencedPoints));
  fd->AddArray(Count(FLIPPED_TRIANGLES(), this->NumberOfFlippedTriangles));
  fd->AddArray(Count(SPLIT_VERTICES(), this->NumberOfSplitVertices));
  fd->AddArray(Count(DEGENERATE_TRIANGLES(), this->NumberOfDegenerateTriangles));
  fd->AddArray(Count(COMPONENTS(), this->NumberOfComponents));
  fd->AddArray(Count(BORDER_EDGES(), this->NumberOfBorderEdges));
  return true;
}

//------------------------------------------------------------------------------
void vtkBTFCleanSurface::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MergeTolerance: " << this->MergeTolerance << "\n";
  os << indent << "NumberOfDroppedCells: " << this->NumberOfDroppedCells << "\n";
  os << indent << "NumberOfMergedPoints: " << this->NumberOfMergedPoints << "\n";
  os << indent << "NumberOfCollapsedTriangles: " << this->NumberOfCollapsedTriangles << "\n";
  os << indent << "NumberOfDuplicateTriangles: " << this->NumberOfDuplicateTriangles << "\n";
  os << indent << "NumberOfUnreferencedPoints: " << this->NumberOfUnreferencedPoints << "\n";
  os << indent << "NumberOfFlippedTriangles: " << this->NumberOfFlippedTriangles << "\n";
  os << indent << "NumberOfSplitVertices: " << this->NumberOfSplitVertices << "\n";
  os << indent << "NumberOfDegenerateTriangles: " << this->NumberOfDegenerateTriangles << "\n";
  os << indent << "NumberOfComponents: " << this->NumberOfComponents << "\n";
  os << indent << "NumberOfBorderEdges: " << this->NumberOfBorderEdges << "\n";
  os << indent << "NumberOfNonManifoldEdges: " << this->NumberOfNonManifoldEdges << "\n";
}
