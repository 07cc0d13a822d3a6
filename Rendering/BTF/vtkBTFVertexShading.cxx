#include "vtkBTFVertexShading.h"

#include "vtkBTFAngularGrid.h"
#include "vtkBTFModel.h"
#include "vtkBTFModelAlgorithm.h"
#include "vtkBTFSceneLights.h"
#include "vtkBTFShadingKernel.h"
#include "vtkBTFVocabulary.h"
#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkInformation.h"
#include "vtkInformationIntegerKey.h"
#include "vtkInformationVector.h"
#include "vtkLightCollection.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <atomic>
#include <thread>
#include <vector>

vtkStandardNewMacro(vtkBTFVertexShading);

//------------------------------------------------------------------------------
vtkBTFVertexShading::vtkBTFVertexShading()
{
  this->SetNumberOfInputPorts(2);
  this->SetGeometryMapsArrayName(vtkBTFVocabulary::GeometryMapsArray);
}

//------------------------------------------------------------------------------
vtkBTFVertexShading::~vtkBTFVertexShading()
{
  this->SetGeometryMapsArrayName(nullptr);
}

//------------------------------------------------------------------------------
void vtkBTFVertexShading::SetCamera(vtkCamera* camera)
{
  if (this->Camera != camera)
  {
    this->Camera = camera;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
vtkCamera* vtkBTFVertexShading::GetCamera()
{
  return this->Camera;
}

//------------------------------------------------------------------------------
void vtkBTFVertexShading::SetLights(vtkLightCollection* lights)
{
  if (this->Lights != lights)
  {
    this->Lights = lights;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
vtkLightCollection* vtkBTFVertexShading::GetLights()
{
  return this->Lights;
}

//------------------------------------------------------------------------------
vtkMTimeType vtkBTFVertexShading::GetMTime()
{
  return std::max(this->Superclass::GetMTime(), vtkBTFSceneMTime(this->Camera, this->Lights));
}

//------------------------------------------------------------------------------
int vtkBTFVertexShading::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), port == 0 ? "vtkPolyData" : "vtkBTFModel");
  return 1;
}

//------------------------------------------------------------------------------
int vtkBTFVertexShading::RequestUpdateExtent(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (!this->Superclass::RequestUpdateExtent(request, inputVector, outputVector))
  {
    return 0;
  }
  if (vtkInformation* btfInfo = inputVector[1]->GetInformationObject(0))
  {
    btfInfo->Set(vtkBTFModelAlgorithm::REQUESTED_TERMS(), this->NumberOfTerms);
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkBTFVertexShading::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkBTFModel* model = vtkBTFModel::GetData(inputVector[1]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);

  if (!model || model->GetNumberOfChannels() == 0)
  {
    vtkErrorMacro(<< "input 1 must be a non-empty vtkBTFModel");
    return 0;
  }
  vtkNew<vtkBTFAngularGrid> grid;
  if (!grid->ReadFrom(model))
  {
    vtkErrorMacro(<< "the model is not on a regular angular grid (no AngularGrid array); "
                     "factorize a sample resampled with vtkBTFReparameterize");
    return 0;
  }
  if (!this->Camera)
  {
    vtkErrorMacro(<< "no camera set");
    return 0;
  }
  vtkPointData* pd = input->GetPointData();
  vtkDataArray* normals = pd->GetNormals();
  vtkDataArray* tangents = pd->GetTangents();
  // Optional: its handedness decides whether B is N x T or T x N.
  vtkDataArray* bitangents = pd->GetArray(vtkBTFVocabulary::BitangentsArray);
  if (!normals || !tangents)
  {
    vtkErrorMacro(<< "the surface needs point Normals and Tangents "
                     "(vtkBTFSurfaceFrames computes them)");
    return 0;
  }
  const char* name = this->GeometryMapsArrayName ? this->GeometryMapsArrayName : "";
  vtkDataArray* mapsArray = pd->GetArray(name);
  if (!mapsArray)
  {
    vtkErrorMacro(<< "the surface has no point array '" << name << "' of per-vertex geometry maps");
    return 0;
  }
  const int channels = model->GetNumberOfChannels();
  const int components = mapsArray->GetNumberOfComponents();
  if (components % channels != 0)
  {
    vtkErrorMacro(<< "the point array '" << name << "' has " << components
                  << " components, not N x " << channels << " (terms x the model's channels)");
    return 0;
  }
  const int mapTerms = components / channels;
  const int terms = std::min(this->NumberOfTerms, mapTerms);
  if (model->GetNumberOfTerms() < terms)
  {
    vtkErrorMacro(<< "the model has " << model->GetNumberOfTerms() << " terms, fewer than the "
                  << terms << " of the per-vertex geometry maps to sum");
    return 0;
  }
  vtkSmartPointer<vtkFloatArray> maps = vtkFloatArray::FastDownCast(mapsArray);
  if (!maps)
  {
    maps = vtkSmartPointer<vtkFloatArray>::New();
    maps->DeepCopy(mapsArray);
  }
  const float* mapValues = maps->GetPointer(0);

  const std::vector<vtkBTFSceneLight> lights = vtkBTFGetSceneLights(this->Lights, this->Camera);
  vtkBTFShadingKernel kernel(this->Camera, lights, grid, this->Interpolate);
  kernel.SetModel(model, terms);

  const vtkIdType count = input->GetNumberOfPoints();
  vtkNew<vtkFloatArray> radiance;
  radiance->SetName(RADIANCE());
  radiance->SetNumberOfComponents(3);
  radiance->SetNumberOfTuples(count);
  float* out = radiance->GetPointer(0);

  // Vertices in parallel, in blocks. After each block that the calling
  // thread finishes, the progress is the fraction of all vertices done (a
  // count that only grows, and only that thread reports); once AbortExecute
  // is set the blocks left are skipped and the output is empty.
  const std::thread::id caller = std::this_thread::get_id();
  std::atomic<vtkIdType> done(0);
  std::atomic<bool> aborted(false);
  const vtkIdType block = 1024;
  vtkSMPTools::For(0, (count + block - 1) / block,
    [&](vtkIdType blockBegin, vtkIdType blockEnd)
    {
      std::vector<double> scratch(kernel.ScratchSize());
      for (vtkIdType b = blockBegin; b < blockEnd && !aborted; ++b)
      {
        const vtkIdType end = std::min(count, (b + 1) * block);
        for (vtkIdType id = b * block; id < end; ++id)
        {
          double position[3], normal[3], tangent[3], handedness[3], frame[12];
          input->GetPoint(id, position);
          normals->GetTuple(id, normal);
          tangents->GetTuple(id, tangent);
          if (bitangents)
          {
            bitangents->GetTuple(id, handedness);
          }
          double rgb[3] = { 0.0, 0.0, 0.0 };
          if (vtkBTFMakeShadingFrame(
                position, normal, tangent, bitangents ? handedness : nullptr, frame))
          {
            const float* g[3] = {};
            for (int c = 0; c < channels; ++c)
            {
              g[c] = mapValues + id * components + c * mapTerms;
            }
            kernel.Shade(
              frame,
              [&](const vtkIdType* images, const double* weights, int n, const double l[3],
                double value[3])
              { kernel.ModelValue(g, images, weights, n, l, scratch.data(), value); },
              rgb);
          }
          for (int c = 0; c < 3; ++c)
          {
            out[3 * id + c] = static_cast<float>(rgb[c]);
          }
        }
        const vtkIdType total = done += end - b * block;
        if (std::this_thread::get_id() == caller)
        {
          this->UpdateProgress(static_cast<double>(total) / count);
          aborted = this->GetAbortExecute() != 0;
        }
      }
    });
  if (this->GetAbortExecute())
  {
    output->Initialize();
    return 1;
  }

  vtkNew<vtkUnsignedCharArray> colors;
  colors->SetName(COLORS());
  colors->SetNumberOfComponents(3);
  colors->SetNumberOfTuples(count);
  unsigned char* bytes = colors->GetPointer(0);
  for (vtkIdType v = 0; v < 3 * count; ++v)
  {
    bytes[v] = vtkBTFVocabulary::EncodeSRGB8(this->Exposure * out[v]);
  }
  output->ShallowCopy(input);
  output->GetPointData()->AddArray(radiance);
  output->GetPointData()->SetScalars(colors);
  return 1;
}

//------------------------------------------------------------------------------
void vtkBTFVertexShading::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "GeometryMapsArrayName: "
     << (this->GeometryMapsArrayName ? this->GeometryMapsArrayName : "(none)") << "\n";
  os << indent << "NumberOfTerms: " << this->NumberOfTerms << "\n";
  os << indent << "Interpolate: " << this->Interpolate << "\n";
  os << indent << "Exposure: " << this->Exposure << "\n";
  os << indent << "Camera: " << this->Camera.Get() << "\n";
  os << indent << "Lights: " << this->Lights.Get() << "\n";
}
