#include "vtkBTFTransferOrientation.h"

#include "BTFTriangleTree.h"
#include "vtkBTFMetrics.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkBTFTransferOrientation);

namespace
{
// v made orthogonal to the unit n and normalized; false if nothing is left.
bool Project(const double n[3], const double v[3], double out[3])
{
  const double d = vtkMath::Dot(n, v);
  for (int k = 0; k < 3; ++k)
  {
    out[k] = v[k] - d * n[k];
  }
  const double length = vtkMath::Norm(out);
  if (!(length > 1e-9 * std::max(1.0, vtkMath::Norm(v))))
  {
    return false;
  }
  for (int k = 0; k < 3; ++k)
  {
    out[k] /= length;
  }
  return true;
}

// v turned about the unit n by angle (v orthogonal to n).
void Rotate(const double n[3], const double v[3], double angle, double out[3])
{
  double cross[3];
  vtkMath::Cross(n, v, cross);
  for (int k = 0; k < 3; ++k)
  {
    out[k] = std::cos(angle) * v[k] + std::sin(angle) * cross[k];
  }
}
}

//------------------------------------------------------------------------------
vtkBTFTransferOrientation::vtkBTFTransferOrientation()
{
  this->SetNumberOfInputPorts(2);
}

//------------------------------------------------------------------------------
void vtkBTFTransferOrientation::SetSourceData(vtkPolyData* source)
{
  this->SetInputDataObject(1, source);
}

//------------------------------------------------------------------------------
int vtkBTFTransferOrientation::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

//------------------------------------------------------------------------------
int vtkBTFTransferOrientation::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* source = vtkPolyData::GetData(inputVector[1], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  output->Initialize();
  if (!input || !source)
  {
    vtkErrorMacro(<< "needs an input (port 0) and a source surface with Tangents (port 1)");
    return 0;
  }
  if (this->Symmetry < 1 || this->Symmetry > 6)
  {
    vtkErrorMacro(<< "Symmetry " << this->Symmetry << " is outside 1 to 6");
    return 0;
  }
  if (!(this->MaximumDistance >= 0.0) || !std::isfinite(this->MaximumDistance))
  {
    vtkErrorMacro(<< "MaximumDistance " << this->MaximumDistance << " is not a finite value >= 0");
    return 0;
  }
  btfatlas::TriangleSet triangles;
  std::string why;
  if (!btfatlas::CollectTriangles(source, triangles, why))
  {
    vtkErrorMacro(<< "the source surface " << why);
    return 0;
  }
  vtkDataArray* tangents = source->GetPointData()->GetArray("Tangents");
  if (!tangents || tangents->GetNumberOfComponents() != 3)
  {
    vtkErrorMacro(<< "the source surface has no point array Tangents of 3 components");
    return 0;
  }
  for (vtkIdType i = 0; i < tangents->GetNumberOfTuples(); ++i)
  {
    const double* t = tangents->GetTuple3(i);
    if (!std::isfinite(t[0]) || !std::isfinite(t[1]) || !std::isfinite(t[2]))
    {
      vtkErrorMacro(<< "the source's tangent at point " << i << " is not finite");
      return 0;
    }
  }
  vtkDataArray* inputNormals = input->GetPointData()->GetArray("Normals");
  if (inputNormals && inputNormals->GetNumberOfComponents() != 3)
  {
    inputNormals = nullptr;
  }
  vtkDataArray* sourceNormals = source->GetPointData()->GetArray("Normals");
  if (sourceNormals && sourceNormals->GetNumberOfComponents() != 3)
  {
    sourceNormals = nullptr;
  }

  btfatlas::Tree tree(triangles.Triangles.cbegin(), triangles.Triangles.cend());
  tree.accelerate_distance_queries();
  double bounds[6];
  source->GetBounds(bounds);
  const double diagonal = std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
    (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
    (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));

  const vtkIdType n = input->GetNumberOfPoints();
  vtkNew<vtkFloatArray> outTangents, outBitangents, outNormals;
  outTangents->SetName("Tangents");
  outBitangents->SetName("Bitangents");
  outNormals->SetName("Normals");
  for (vtkFloatArray* a : { outTangents.Get(), outBitangents.Get(), outNormals.Get() })
  {
    a->SetNumberOfComponents(3);
    a->SetNumberOfTuples(n);
  }
  std::vector<double> distance(n, 0.0);
  std::atomic<vtkIdType> degenerate(0);
  const int symmetry = this->Symmetry;
  vtkSMPTools::For(0, n,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType i = begin; i < end; ++i)
      {
        double p[3], w[3];
        input->GetPoint(i, p);
        const std::size_t t = btfatlas::Closest(tree, triangles, p, w, distance[i]);
        const auto& ids = triangles.Ids[t];
        // The normal.
        double normal[3] = { 0, 0, 0 };
        if (inputNormals)
        {
          inputNormals->GetTuple(i, normal);
        }
        else if (sourceNormals)
        {
          for (int k = 0; k < 3; ++k)
          {
            // GetTuple3's buffer is shared between threads: copy instead.
            double m[3];
            sourceNormals->GetTuple(ids[k], m);
            for (int j = 0; j < 3; ++j)
            {
              normal[j] += w[k] * m[j];
            }
          }
        }
        if (!(vtkMath::Normalize(normal) > 0.0))
        {
          const auto face = triangles.Triangles[t].supporting_plane().orthogonal_vector();
          normal[0] = face.x();
          normal[1] = face.y();
          normal[2] = face.z();
          if (!(vtkMath::Normalize(normal) > 0.0))
          {
            normal[2] = 1.0;
          }
        }
        // The corners' tangents in the normal's plane, aligned modulo 2 pi / N.
        const int main = static_cast<int>(std::max_element(w, w + 3) - w);
        double corner[3][3];
        bool valid[3];
        for (int k = 0; k < 3; ++k)
        {
          double t[3];
          tangents->GetTuple(ids[k], t);
          valid[k] = Project(normal, t, corner[k]);
        }
        double sum[3] = { 0, 0, 0 };
        for (int k = 0; k < 3; ++k)
        {
          if (!valid[k])
          {
            continue;
          }
          double aligned[3] = { corner[k][0], corner[k][1], corner[k][2] };
          if (symmetry > 1 && valid[main] && k != main)
          {
            double best = -2.0;
            for (int r = 0; r < symmetry; ++r)
            {
              double turned[3];
              Rotate(normal, corner[k], 2.0 * vtkMath::Pi() * r / symmetry, turned);
              const double c = vtkMath::Dot(turned, corner[main]);
              if (c > best)
              {
                best = c;
                std::copy(turned, turned + 3, aligned);
              }
            }
          }
          for (int j = 0; j < 3; ++j)
          {
            sum[j] += w[k] * aligned[j];
          }
        }
        double tangent[3];
        if (!Project(normal, sum, tangent))
        {
          ++degenerate;
          if (valid[main])
          {
            std::copy(corner[main], corner[main] + 3, tangent);
          }
          else
          {
            double any[3];
            vtkMath::Perpendiculars(normal, tangent, any, 0.0);
          }
        }
        double bitangent[3];
        vtkMath::Cross(normal, tangent, bitangent);
        outTangents->SetTuple(i, tangent);
        outBitangents->SetTuple(i, bitangent);
        outNormals->SetTuple(i, normal);
      }
    });
  vtkIdType farthest = 0;
  for (vtkIdType i = 1; i < n; ++i)
  {
    if (distance[i] > distance[farthest])
    {
      farthest = i;
    }
  }
  const double relative = n > 0 && diagonal > 0.0 ? distance[farthest] / diagonal : 0.0;
  if (!(relative <= this->MaximumDistance))
  {
    vtkErrorMacro(<< "the input does not lie on the source surface: point " << farthest << " is "
                  << distance[farthest] << " from it (" << relative
                  << " of the source's diagonal, above MaximumDistance " << this->MaximumDistance
                  << ")");
    return 0;
  }

  output->ShallowCopy(input);
  vtkPointData* pd = output->GetPointData();
  pd->SetTangents(outTangents);
  pd->AddArray(outBitangents);
  if (!inputNormals)
  {
    pd->SetNormals(outNormals);
  }
  vtkBTFMetrics::Add(output->GetFieldData(), MAXIMUM_DISTANCE(), relative);
  vtkBTFMetrics::Add(output->GetFieldData(), DEGENERATE(), static_cast<double>(degenerate.load()));
  return 1;
}

//------------------------------------------------------------------------------
void vtkBTFTransferOrientation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Symmetry: " << this->Symmetry << "\n";
  os << indent << "MaximumDistance: " << this->MaximumDistance << "\n";
}
