#include "vtkBTFRetile.h"

#include "vtkBTFCleanSurface.h"
#include "vtkBTFMetrics.h"
#include "vtkBTFVocabulary.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_segment_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/detect_features.h>
#include <CGAL/Polygon_mesh_processing/distance.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Polygon_mesh_processing/tangential_relaxation.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <vector>

vtkStandardNewMacro(vtkBTFRetile);

namespace
{
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Vector = Kernel::Vector_3;
using Mesh = CGAL::Surface_mesh<Point>;
using Vertex = Mesh::Vertex_index;
using Face = Mesh::Face_index;
using Primitive = CGAL::AABB_face_graph_triangle_primitive<Mesh>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;
using PatchMap = Mesh::Property_map<Face, std::size_t>;
using Segment = Kernel::Segment_3;
using LineTree = CGAL::AABB_tree<
  CGAL::AABB_traits<Kernel, CGAL::AABB_segment_primitive<Kernel, std::vector<Segment>::iterator>>>;
namespace PMP = CGAL::Polygon_mesh_processing;

// How many more vertices CGAL's remeshing leaves than an equilateral mesh of
// the target edge length has (measured on bunny00, 30k and 250k vertices).
constexpr double CountFactor = 1.18;

// Border vertices where the border turns by more than this (degrees) stay.
constexpr double BorderCornerAngle = 30.0;

// Projects a vertex of the mesh being remeshed onto the input: the closest
// point of the input component its faces belong to.
struct Projection
{
  const Mesh* Remeshed = nullptr;
  PatchMap Patch;
  const std::vector<std::unique_ptr<Tree>>* Trees = nullptr;
  Point operator()(Vertex v) const
  {
    for (auto h : CGAL::halfedges_around_target(this->Remeshed->halfedge(v), *this->Remeshed))
    {
      const Face f = this->Remeshed->face(h);
      if (f != Mesh::null_face())
      {
        return (*this->Trees)[this->Patch[f]]->closest_point(this->Remeshed->point(v));
      }
    }
    return this->Remeshed->point(v);
  }
};
}

//------------------------------------------------------------------------------
int vtkBTFRetile::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  const auto start = std::chrono::steady_clock::now();
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  output->Initialize();

  if (!std::isfinite(this->TargetEdgeLength) || this->TargetEdgeLength < 0.0)
  {
    vtkErrorMacro("TargetEdgeLength is " << this->TargetEdgeLength
                                         << ", expected a positive length (or 0: from the count)");
    return 0;
  }
  if (this->TargetEdgeLength == 0.0 &&
    (this->TargetNumberOfVertices < 4 ||
      this->TargetNumberOfVertices > this->MaximumNumberOfVertices))
  {
    vtkErrorMacro("TargetNumberOfVertices is " << this->TargetNumberOfVertices
                                               << ", expected 4 to MaximumNumberOfVertices ("
                                               << this->MaximumNumberOfVertices << ")");
    return 0;
  }
  if (!(this->VertexCountTolerance > 0.0 && this->VertexCountTolerance < 1.0))
  {
    vtkErrorMacro(
      "VertexCountTolerance is " << this->VertexCountTolerance << ", expected a number in (0, 1)");
    return 0;
  }
  if (this->MaximumNumberOfPasses < 1 || this->MaximumNumberOfPasses > 10)
  {
    vtkErrorMacro(
      "MaximumNumberOfPasses is " << this->MaximumNumberOfPasses << ", expected 1 to 10");
    return 0;
  }
  if (this->NumberOfIterations < 1 || this->NumberOfIterations > 100)
  {
    vtkErrorMacro("NumberOfIterations is " << this->NumberOfIterations << ", expected 1 to 100");
    return 0;
  }
  if (!(this->FeatureAngle >= 0.0 && this->FeatureAngle < 180.0))
  {
    vtkErrorMacro("FeatureAngle is " << this->FeatureAngle
                                     << ", expected 0 (no features) to less than 180 degrees");
    return 0;
  }
  if (!std::isfinite(this->MaximumHausdorffDistance) || !(this->MaximumHausdorffDistance > 0.0))
  {
    vtkErrorMacro("MaximumHausdorffDistance is " << this->MaximumHausdorffDistance
                                                 << ", expected a positive fraction");
    return 0;
  }

  // The checks and repairs shared with the other surface filters.
  vtkNew<vtkBTFCleanSurface> clean;
  vtkNew<vtkPolyData> cleaned;
  if (!clean->CleanSurface(input, cleaned))
  {
    vtkErrorMacro(<< clean->GetProblem());
    return 0;
  }
  this->UpdateProgress(0.05);

  // The cleaned input as a CGAL mesh, its components and their trees.
  Mesh original;
  std::vector<Vertex> vertices;
  vertices.reserve(cleaned->GetNumberOfPoints());
  for (vtkIdType i = 0; i < cleaned->GetNumberOfPoints(); ++i)
  {
    double p[3];
    cleaned->GetPoint(i, p);
    vertices.push_back(original.add_vertex(Point(p[0], p[1], p[2])));
  }
  {
    auto it = vtk::TakeSmartPointer(cleaned->GetPolys()->NewIterator());
    for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
    {
      vtkIdType n;
      const vtkIdType* ids;
      it->GetCurrentCell(n, ids);
      if (original.add_face(vertices[ids[0]], vertices[ids[1]], vertices[ids[2]]) ==
        Mesh::null_face())
      {
        vtkErrorMacro(
          "the cleaned surface is not a manifold mesh at triangle " << it->GetCurrentCellId());
        return 0;
      }
    }
  }
  PatchMap patch = original.add_property_map<Face, std::size_t>("f:patch", 0).first;
  const std::size_t components = PMP::connected_components(original, patch);
  std::vector<std::vector<Face>> componentFaces(components);
  for (Face f : original.faces())
  {
    componentFaces[patch[f]].push_back(f);
  }
  std::vector<std::unique_ptr<Tree>> trees;
  for (const auto& faces : componentFaces)
  {
    trees.emplace_back(new Tree(faces.begin(), faces.end(), original));
    trees.back()->accelerate_distance_queries();
  }
  const CGAL::Bbox_3 box = PMP::bbox(original);
  const double diagonal = std::sqrt((box.xmax() - box.xmin()) * (box.xmax() - box.xmin()) +
    (box.ymax() - box.ymin()) * (box.ymax() - box.ymin()) +
    (box.zmax() - box.zmin()) * (box.zmax() - box.zmin()));
  const double area = PMP::area(original);
  if (!(area > 0.0) || !(diagonal > 0.0))
  {
    vtkErrorMacro("the input surface has no area");
    return 0;
  }

  // The edge length, and the vertex count it gives an equilateral mesh.
  const bool byCount = this->TargetEdgeLength == 0.0;
  const double wanted = static_cast<double>(this->TargetNumberOfVertices);
  double length = byCount ? std::sqrt(CountFactor * 2.0 * area / (std::sqrt(3.0) * wanted))
                          : this->TargetEdgeLength;
  const double estimate = CountFactor * 2.0 * area / (std::sqrt(3.0) * length * length);
  if (!(estimate <= static_cast<double>(this->MaximumNumberOfVertices)))
  {
    vtkErrorMacro("TargetEdgeLength " << length << " would give about " << estimate
                                      << " vertices, more than MaximumNumberOfVertices ("
                                      << this->MaximumNumberOfVertices << ")");
    return 0;
  }

  // Feature edges, and the vertices where they do not simply pass through
  // or where a border turns by more than BorderCornerAngle: corners.
  auto feature = original.add_property_map<Mesh::Edge_index, bool>("e:feature", false).first;
  auto corner = original.add_property_map<Vertex, bool>("v:corner", false).first;
  if (this->FeatureAngle > 0.0)
  {
    PMP::detect_sharp_edges(original, this->FeatureAngle, feature);
    for (Vertex v : original.vertices())
    {
      int sharp = 0;
      for (auto h : CGAL::halfedges_around_target(original.halfedge(v), original))
      {
        sharp += feature[original.edge(h)] ? 1 : 0;
      }
      corner[v] = sharp != 0 && sharp != 2;
    }
  }
  for (Mesh::Halfedge_index h : original.halfedges())
  {
    if (original.is_border(h))
    {
      const Vertex v = original.target(h);
      const Vector in = original.point(v) - original.point(original.source(h));
      const Vector out = original.point(original.target(original.next(h))) - original.point(v);
      const double denominator = std::sqrt(in.squared_length() * out.squared_length());
      if (denominator > 0.0 && in * out < std::cos(BorderCornerAngle * M_PI / 180.0) * denominator)
      {
        corner[v] = true;
      }
    }
  }
  // The input's border and feature lines, onto which the vertices that slide
  // along them go back after each iteration.
  std::vector<Segment> lines;
  for (Mesh::Edge_index e : original.edges())
  {
    if (original.is_border(e) || feature[e])
    {
      lines.emplace_back(
        original.point(original.vertex(e, 0)), original.point(original.vertex(e, 1)));
    }
  }
  LineTree lineTree(lines.begin(), lines.end());
  if (!lines.empty())
  {
    lineTree.accelerate_distance_queries();
  }

  const int passes = byCount ? this->MaximumNumberOfPasses : 1;
  const double steps = static_cast<double>(passes) * this->NumberOfIterations;
  Mesh mesh;
  int pass = 0;
  for (; pass < passes; ++pass)
  {
    mesh = original;
    PatchMap meshPatch = mesh.property_map<Face, std::size_t>("f:patch").first;
    auto meshFeature = mesh.property_map<Mesh::Edge_index, bool>("e:feature").first;
    auto meshCorner = mesh.property_map<Vertex, bool>("v:corner").first;
    if (pass > 0)
    {
      std::vector<Mesh::Edge_index> all(mesh.edges().begin(), mesh.edges().end());
      PMP::split_long_edges(
        all, 0.5 * length, mesh, CGAL::parameters::edge_is_constrained_map(meshFeature));
    }
    if (this->ProtectBorders)
    {
      std::vector<Mesh::Edge_index> constrained;
      for (Mesh::Edge_index e : mesh.edges())
      {
        if (mesh.is_border(e) || meshFeature[e])
        {
          constrained.push_back(e);
        }
      }
      PMP::split_long_edges(
        constrained, length, mesh, CGAL::parameters::edge_is_constrained_map(meshFeature));
    }
    Projection projection;
    projection.Remeshed = &mesh;
    projection.Patch = meshPatch;
    projection.Trees = &trees;
    for (int iteration = 0; iteration < this->NumberOfIterations; ++iteration)
    {
      PMP::isotropic_remeshing(mesh.faces(), length, mesh,
        CGAL::parameters::number_of_iterations(1)
          .protect_constraints(this->ProtectBorders != 0)
          .edge_is_constrained_map(meshFeature)
          .vertex_is_constrained_map(meshCorner)
          .face_patch_map(meshPatch)
          .projection_functor(projection));
      // CGAL's remeshing would slide corners too: the vertices on border and
      // feature lines slide here, corners excepted, and go back onto the
      // input's lines.
      if (!this->ProtectBorders && !lines.empty())
      {
        std::vector<Vertex> sliding;
        for (Vertex v : mesh.vertices())
        {
          bool onLine = false;
          for (auto h : CGAL::halfedges_around_target(mesh.halfedge(v), mesh))
          {
            onLine = onLine || mesh.is_border(mesh.edge(h)) || meshFeature[mesh.edge(h)];
          }
          if (onLine && !meshCorner[v])
          {
            sliding.push_back(v);
          }
        }
        PMP::tangential_relaxation(sliding, mesh,
          CGAL::parameters::number_of_iterations(1)
            .edge_is_constrained_map(meshFeature)
            .vertex_is_constrained_map(meshCorner)
            .relax_constraints(true));
        for (Vertex v : sliding)
        {
          mesh.point(v) = lineTree.closest_point(mesh.point(v));
        }
      }
      this->UpdateProgress(0.05 + 0.8 * (pass * this->NumberOfIterations + iteration + 1) / steps);
      if (this->GetAbortExecute())
      {
        return 1;
      }
    }
    mesh.collect_garbage();
    const double count = static_cast<double>(mesh.number_of_vertices());
    if (!byCount || std::abs(count / wanted - 1.0) <= this->VertexCountTolerance ||
      pass + 1 == passes)
    {
      break;
    }
    // The first pass's length again, from finely split edges; then scaled.
    if (pass > 0)
    {
      length *= std::sqrt(count / wanted);
    }
  }
  this->UpdateProgress(0.85);

  // Quality: angles and edge lengths.
  double minimumAngle = 180.0;
  for (Face f : mesh.faces())
  {
    Point p[3];
    int c = 0;
    for (Vertex v : mesh.vertices_around_face(mesh.halfedge(f)))
    {
      p[c++] = mesh.point(v);
    }
    for (int k = 0; k < 3; ++k)
    {
      const Vector a = p[(k + 1) % 3] - p[k], b = p[(k + 2) % 3] - p[k];
      const double denominator = std::sqrt(a.squared_length() * b.squared_length());
      const double cosine =
        denominator > 0.0 ? std::max(-1.0, std::min(1.0, a * b / denominator)) : 1.0;
      minimumAngle = std::min(minimumAngle, std::acos(cosine) * 180.0 / M_PI);
    }
  }
  double sum = 0.0, sum2 = 0.0, shortest = VTK_DOUBLE_MAX, longest = 0.0;
  for (Mesh::Edge_index e : mesh.edges())
  {
    const double l = std::sqrt(
      CGAL::squared_distance(mesh.point(mesh.vertex(e, 0)), mesh.point(mesh.vertex(e, 1))));
    sum += l;
    sum2 += l * l;
    shortest = std::min(shortest, l);
    longest = std::max(longest, l);
  }
  const double edges = static_cast<double>(mesh.number_of_edges());
  const double mean = sum / edges;
  const double deviation = std::sqrt(std::max(0.0, sum2 / edges - mean * mean));

  // Both directions of the Hausdorff distance.
  const auto sampling = CGAL::parameters::use_grid_sampling(true).grid_spacing(0.5 * length);
  const double toInput =
    PMP::approximate_Hausdorff_distance<CGAL::Parallel_if_available_tag>(mesh, original, sampling);
  this->UpdateProgress(0.925);
  const double fromInput =
    PMP::approximate_Hausdorff_distance<CGAL::Parallel_if_available_tag>(original, mesh, sampling);
  const double hausdorff = std::max(toInput, fromInput) / diagonal;
  if (!(hausdorff <= this->MaximumHausdorffDistance))
  {
    vtkErrorMacro("the retiled surface is " << 100.0 * hausdorff
                                            << " % of the bounding-box diagonal away from the "
                                               "input (Hausdorff distance), above the bound of "
                                            << 100.0 * this->MaximumHausdorffDistance
                                            << " %: the edge length " << length
                                            << " is too coarse for the input's detail (retile "
                                               "finer, or keep sharp edges with FeatureAngle)");
    return 0;
  }

  // The output: points, triangles, normals.
  auto normalMap = mesh.add_property_map<Vertex, Vector>("v:normal", Vector(0, 0, 0)).first;
  PMP::compute_vertex_normals(mesh, normalMap);
  const vtkIdType nv = static_cast<vtkIdType>(mesh.number_of_vertices());
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(nv);
  vtkNew<vtkFloatArray> normals;
  normals->SetName(vtkBTFVocabulary::NormalsArray);
  normals->SetNumberOfComponents(3);
  normals->SetNumberOfTuples(nv);
  for (Vertex v : mesh.vertices())
  {
    const vtkIdType i = static_cast<vtkIdType>(v);
    const Point& p = mesh.point(v);
    points->SetPoint(i, p.x(), p.y(), p.z());
    const Vector& n = normalMap[v];
    normals->SetTuple3(i, n.x(), n.y(), n.z());
  }
  vtkNew<vtkCellArray> polys;
  const vtkIdType nf = static_cast<vtkIdType>(mesh.number_of_faces());
  polys->AllocateExact(nf, 3 * nf);
  for (Face f : mesh.faces())
  {
    vtkIdType ids[3];
    int c = 0;
    for (Vertex v : mesh.vertices_around_face(mesh.halfedge(f)))
    {
      ids[c++] = static_cast<vtkIdType>(v);
    }
    polys->InsertNextCell(3, ids);
  }
  output->SetPoints(points);
  output->SetPolys(polys);
  output->GetPointData()->SetNormals(normals);

  vtkFieldData* fd = output->GetFieldData();
  fd->PassData(cleaned->GetFieldData());
  vtkNew<vtkIdTypeArray> count;
  count->SetName(VERTEX_COUNT());
  count->InsertNextValue(nv);
  fd->AddArray(count);
  vtkNew<vtkIntArray> passesArray;
  passesArray->SetName(PASSES());
  passesArray->InsertNextValue(std::min(pass + 1, passes));
  fd->AddArray(passesArray);
  vtkBTFMetrics::Add(fd, TARGET_EDGE_LENGTH(), length);
  vtkBTFMetrics::Add(fd, MEAN_EDGE_LENGTH(), mean);
  vtkBTFMetrics::Add(fd, MINIMUM_ANGLE(), minimumAngle);
  vtkNew<vtkDoubleArray> spread;
  spread->SetName(EDGE_LENGTH_SPREAD());
  spread->SetNumberOfComponents(3);
  spread->InsertNextTuple3(deviation / mean, shortest / mean, longest / mean);
  fd->AddArray(spread);
  vtkBTFMetrics::Add(fd, HAUSDORFF_DISTANCE(), hausdorff);
  vtkBTFMetrics::Add(fd, SECONDS(), vtkBTFMetrics::SecondsSince(start));
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkBTFRetile::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TargetEdgeLength: " << this->TargetEdgeLength << "\n";
  os << indent << "TargetNumberOfVertices: " << this->TargetNumberOfVertices << "\n";
  os << indent << "VertexCountTolerance: " << this->VertexCountTolerance << "\n";
  os << indent << "MaximumNumberOfPasses: " << this->MaximumNumberOfPasses << "\n";
  os << indent << "NumberOfIterations: " << this->NumberOfIterations << "\n";
  os << indent << "FeatureAngle: " << this->FeatureAngle << "\n";
  os << indent << "ProtectBorders: " << (this->ProtectBorders ? "On" : "Off") << "\n";
  os << indent << "MaximumHausdorffDistance: " << this->MaximumHausdorffDistance << "\n";
  os << indent << "MaximumNumberOfVertices: " << this->MaximumNumberOfVertices << "\n";
}
