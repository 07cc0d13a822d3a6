#include "vtkBTFPolyDataMapper.h"

#include "vtkActor.h"
#include "vtkAlgorithmOutput.h"
#include "vtkBTFAngularGrid.h"
#include "vtkBTFConcentricMap.h"
#include "vtkBTFMapperDeclarations.h"
#include "vtkBTFMapperPerPixelFS.h"
#include "vtkBTFMapperPerVertexFS.h"
#include "vtkBTFMapperPerVertexVS.h"
#include "vtkBTFModel.h"
#include "vtkBTFModelAlgorithm.h"
#include "vtkBTFSceneLights.h"
#include "vtkBTFVocabulary.h"
#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkFloatArray.h"
#include "vtkInformation.h"
#include "vtkInformationIntegerRequestKey.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLError.h"
#include "vtkOpenGLHelper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkOpenGLVertexBufferObjectGroup.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkShader.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <utility>
#include <vector>

vtkStandardNewMacro(vtkBTFPolyDataMapper);

namespace
{
constexpr int MaximumLights = 16;

// Source weights of an area-averaging resampling from n to m < n samples.
std::vector<std::vector<std::pair<int, float>>> AreaWeights(int n, int m)
{
  std::vector<std::vector<std::pair<int, float>>> weights(m);
  const double ratio = static_cast<double>(n) / m;
  for (int i = 0; i < m; ++i)
  {
    const double begin = i * ratio, end = (i + 1) * ratio;
    for (int k = static_cast<int>(std::floor(begin)); k < n && k < end; ++k)
    {
      const double overlap = std::min<double>(end, k + 1) - std::max<double>(begin, k);
      if (overlap > 1e-12)
      {
        weights[i].emplace_back(k, static_cast<float>(overlap / ratio));
      }
    }
  }
  return weights;
}

// One mip level down: layers x h x w RGBA floats to layers x h2 x w2.
std::vector<float> Downsample(
  const std::vector<float>& source, int layers, int w, int h, int w2, int h2)
{
  const auto wx = AreaWeights(w, w2), wy = AreaWeights(h, h2);
  std::vector<float> rows(static_cast<size_t>(layers) * h * w2 * 4, 0.0f);
  for (int g = 0; g < layers; ++g)
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w2; ++x)
      {
        float* out = &rows[((static_cast<size_t>(g) * h + y) * w2 + x) * 4];
        for (const auto& [k, weight] : wx[x])
        {
          const float* in = &source[((static_cast<size_t>(g) * h + y) * w + k) * 4];
          for (int j = 0; j < 4; ++j)
          {
            out[j] += weight * in[j];
          }
        }
      }
  std::vector<float> result(static_cast<size_t>(layers) * h2 * w2 * 4, 0.0f);
  for (int g = 0; g < layers; ++g)
    for (int y = 0; y < h2; ++y)
      for (const auto& [k, weight] : wy[y])
        for (int x = 0; x < w2; ++x)
        {
          float* out = &result[((static_cast<size_t>(g) * h2 + y) * w2 + x) * 4];
          const float* in = &rows[((static_cast<size_t>(g) * h + k) * w2 + x) * 4];
          for (int j = 0; j < 4; ++j)
          {
            out[j] += weight * in[j];
          }
        }
  return result;
}

// Clears the OpenGL error flags; true if any was set.
bool ClearGLErrors()
{
  bool any = false;
  for (int i = 0; i < 16 && glGetError() != GL_NO_ERROR; ++i)
  {
    any = true;
  }
  return any;
}

std::vector<signed char> ToBytes(const std::vector<float>& values)
{
  std::vector<signed char> bytes(values.size());
  constexpr long levels = vtkBTFVocabulary::Int8Levels;
  for (size_t i = 0; i < values.size(); ++i)
  {
    bytes[i] =
      static_cast<signed char>(std::max(-levels, std::min(levels, std::lround(values[i]))));
  }
  return bytes;
}
}

//------------------------------------------------------------------------------
struct vtkBTFPolyDataMapper::Internals
{
  vtkOpenGLRenderWindow* Context = nullptr;
  unsigned int GeometryHandle = 0;
  vtkNew<vtkTextureObject> GeometryMaps; // wraps GeometryHandle (2D array)
  vtkNew<vtkTextureObject> PAFs;
  vtkNew<vtkTextureObject> OmegaLookup;

  // What the textures hold (Model is set once they hold it).
  vtkBTFModel* Model = nullptr;
  vtkMTimeType ModelTime = 0;
  int MaximumTerms = 0;
  int Terms = 0;
  int Channels = 0;
  int LayersPerChannel = 0;
  int Blocks[2] = { 1, 1 };
  int Grid[4] = { 1, 1, 1, 1 };
  std::vector<float> TermScales; // per uploaded term, 4 per layer

  // The layers the shader evaluates this frame and their scales.
  int LayerCount = 0;
  std::vector<int> LayerList; // padded to a multiple of 4
  std::vector<float> LayerScales;
  int ColorModel = 0;
  float InverseColor[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
  bool LightCosine = false;
  int LookupMode = 0;
  int LookupSize = 0;
  int AppliedFilter = -1;
  bool Active = false;
  int Uploads = 0;
  std::string Format;

  // The lights of this frame, in view coordinates.
  int NumberOfLights = 0;
  float LightVector[MaximumLights][3];
  float LightColor[MaximumLights][3];
  int LightPositional[MaximumLights];

  // What the compiled shader was built for.
  std::string ShaderKey;
  vtkTimeStamp ShaderKeyTime;
  int ShaderLights = 1;
  bool Handedness = false;

  // The depth pre-pass: its programs and their VAOs, swapped with the
  // primitives' own while it draws.
  bool DepthPass = false;
  vtkOpenGLHelper DepthPrimitives[vtkOpenGLPolyDataMapper::PrimitiveEnd];

  void SwapDepthPrograms(vtkOpenGLHelper* primitives)
  {
    for (int i = 0; i < vtkOpenGLPolyDataMapper::PrimitiveEnd; ++i)
    {
      vtkOpenGLHelper& a = primitives[i];
      vtkOpenGLHelper& b = this->DepthPrimitives[i];
      std::swap(a.Program, b.Program);
      std::swap(a.VAO, b.VAO);
      std::swap(a.ShaderSourceTime, b.ShaderSourceTime);
      std::swap(a.AttributeUpdateTime, b.AttributeUpdateTime);
      std::swap(a.ShaderChangeValue, b.ShaderChangeValue);
    }
  }

  void ReleaseTextures(vtkWindow* window)
  {
    if (this->GeometryHandle && this->Context)
    {
      this->Context->MakeCurrent();
      GLuint handle = this->GeometryHandle;
      glDeleteTextures(1, &handle);
    }
    this->GeometryHandle = 0;
    if (window)
    {
      this->GeometryMaps->ReleaseGraphicsResources(window);
      this->PAFs->ReleaseGraphicsResources(window);
      this->OmegaLookup->ReleaseGraphicsResources(window);
    }
    this->Model = nullptr;
    this->LookupSize = 0;
    this->AppliedFilter = -1;
    this->Active = false;
  }
};

//------------------------------------------------------------------------------
vtkBTFPolyDataMapper::vtkBTFPolyDataMapper()
  : Internal(new Internals)
{
  this->SetNumberOfInputPorts(2);
  // The optional handedness of the frame (vtkBTFSurfaceFrames).
  this->MapDataArrayToVertexAttribute(
    "bitangentMC", "Bitangents", vtkDataObject::FIELD_ASSOCIATION_POINTS, -1);
}

//------------------------------------------------------------------------------
vtkBTFPolyDataMapper::~vtkBTFPolyDataMapper()
{
  // The superclass's destructor releases only its own resources. A context
  // still set means the window is alive (its finalization would have
  // released this mapper and cleared it).
  if (this->Internal->Context)
  {
    this->Internal->ReleaseTextures(this->Internal->Context);
  }
}

//------------------------------------------------------------------------------
int vtkBTFPolyDataMapper::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkBTFModel");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
    return 1;
  }
  return this->Superclass::FillInputPortInformation(port, info);
}

//------------------------------------------------------------------------------
void vtkBTFPolyDataMapper::SetModelConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(1, output);
}

//------------------------------------------------------------------------------
void vtkBTFPolyDataMapper::SetModelData(vtkBTFModel* model)
{
  this->SetInputDataObject(1, model);
}

//------------------------------------------------------------------------------
vtkBTFModel* vtkBTFPolyDataMapper::GetModel()
{
  if (this->GetNumberOfInputConnections(1) < 1)
  {
    return nullptr;
  }
  return vtkBTFModel::SafeDownCast(this->GetInputDataObject(1, 0));
}

//------------------------------------------------------------------------------
int vtkBTFPolyDataMapper::GetNumberOfUploadedTerms() const
{
  return this->Internal->Model ? this->Internal->Terms : 0;
}

//------------------------------------------------------------------------------
int vtkBTFPolyDataMapper::GetNumberOfTextureUploads() const
{
  return this->Internal->Uploads;
}

//------------------------------------------------------------------------------
int vtkBTFPolyDataMapper::GetNumberOfEvaluatedLayers() const
{
  return this->Internal->Model ? this->Internal->LayerCount : 0;
}

//------------------------------------------------------------------------------
const char* vtkBTFPolyDataMapper::GetTextureFormat() const
{
  return this->Internal->Format.c_str();
}

//------------------------------------------------------------------------------
// Render-time parameters: no Modified(), which would make the superclass
// rebuild its buffer objects and shaders.
void vtkBTFPolyDataMapper::SetNumberOfTerms(int terms)
{
  this->NumberOfTerms = std::max(1, terms);
}

void vtkBTFPolyDataMapper::SetTilingFactor(double u, double v)
{
  this->TilingFactor[0] = u;
  this->TilingFactor[1] = v;
}

void vtkBTFPolyDataMapper::SetGeometryMapFilter(int filter)
{
  this->GeometryMapFilter = std::max(static_cast<int>(Nearest), std::min(filter, 2));
}

void vtkBTFPolyDataMapper::SetExposure(double exposure)
{
  this->Exposure = exposure;
}

void vtkBTFPolyDataMapper::SetEncodeSRGB(bool encode)
{
  this->EncodeSRGB = encode;
}

// Compiled-in parameters: the shader key notices them.
void vtkBTFPolyDataMapper::SetInverseOmega(int mode)
{
  this->InverseOmega = std::max(static_cast<int>(Analytic), std::min(mode, 2));
}

void vtkBTFPolyDataMapper::SetInterpolate(bool interpolate)
{
  this->Interpolate = interpolate;
}

void vtkBTFPolyDataMapper::SetPAFEvaluation(int mode)
{
  this->PAFEvaluation = mode == PerVertex ? PerVertex : PerPixel;
}

void vtkBTFPolyDataMapper::SetDepthPrePass(bool prepass)
{
  this->DepthPrePass = prepass;
}

//------------------------------------------------------------------------------
void vtkBTFPolyDataMapper::ReportError(const std::string& message)
{
  if (message != this->LastError)
  {
    vtkErrorMacro(<< message);
  }
  this->LastError = message;
}

//------------------------------------------------------------------------------
bool vtkBTFPolyDataMapper::CheckInputs(vtkBTFModel* model)
{
  if (!model || model->GetNumberOfChannels() < 1 || model->GetNumberOfTerms() < 1)
  {
    this->ReportError("no BTF model (input 1) or an empty one");
    return false;
  }
  if (model->GetNumberOfChannels() != 1 && model->GetNumberOfChannels() != 3)
  {
    this->ReportError("the model must have 1 or 3 channels");
    return false;
  }
  vtkNew<vtkBTFAngularGrid> grid;
  if (!grid->ReadFrom(model) || grid->GetNumberOfImages() != model->GetNumberOfImages())
  {
    this->ReportError("the model is not on a regular angular grid (AngularGrid); resample the "
                      "sample with vtkBTFReparameterize before factorizing it");
    return false;
  }
  vtkPolyData* input = this->GetInput();
  vtkPointData* pd = input ? input->GetPointData() : nullptr;
  if (!pd || !pd->GetTCoords() || pd->GetTCoords()->GetNumberOfComponents() < 2 ||
    !pd->GetNormals() || pd->GetNormals()->GetNumberOfComponents() != 3 || !pd->GetTangents() ||
    pd->GetTangents()->GetNumberOfComponents() != 3)
  {
    this->ReportError("the surface needs point TCoords (2 components), Normals and Tangents "
                      "(vtkBTFSurfaceFrames computes them)");
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkBTFPolyDataMapper::RenderPiece(vtkRenderer* ren, vtkActor* actor)
{
  if (this->GetNumberOfInputConnections(1) > 0)
  {
    if (vtkAlgorithm* producer = this->GetInputAlgorithm(1, 0))
    {
      // Demand-driven terms: a factorization upstream computes no more than
      // the mapper will upload.
      vtkInformation* info = this->GetInputInformation(1, 0);
      if (this->MaximumNumberOfTerms < VTK_INT_MAX)
      {
        info->Set(vtkBTFModelAlgorithm::REQUESTED_TERMS(), this->MaximumNumberOfTerms);
      }
      else
      {
        info->Remove(vtkBTFModelAlgorithm::REQUESTED_TERMS());
      }
      producer->Update(this->GetInputConnection(1, 0)->GetIndex());
    }
  }
  if (!this->Static && this->GetInputAlgorithm())
  {
    this->GetInputAlgorithm()->Update();
  }
  if (!this->CheckInputs(this->GetModel()))
  {
    return;
  }
  if (actor->GetProperty()->GetInterpolation() == VTK_FLAT)
  {
    this->ReportError("flat interpolation drops the point normals the BTF frame needs");
    return;
  }
  this->Superclass::RenderPiece(ren, actor);
}

//------------------------------------------------------------------------------
void vtkBTFPolyDataMapper::BuildBufferObjects(vtkRenderer* ren, vtkActor* actor)
{
  // The superclass sends tangents only when they are floats; send any type.
  vtkDataArray* tangents = this->CurrentInput->GetPointData()->GetTangents();
  if (tangents && !vtkFloatArray::SafeDownCast(tangents))
  {
    vtkOpenGLRenderWindow* renWin = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
    this->VBOs->CacheDataArray("tangentMC", tangents, renWin->GetVBOCache(), VTK_FLOAT);
  }
  this->Superclass::BuildBufferObjects(ren, actor);
}

//------------------------------------------------------------------------------
// What one upload puts in the textures: sizes, the PAF block layout and the
// texel format.
struct vtkBTFPolyDataMapper::TextureLayout
{
  int Channels = 0;
  int Terms = 0;      // uploaded per channel
  int ModelTerms = 0; // the model's (the stride of its arrays)
  int PerChannel = 0; // layers per channel, ceil(Terms / 4)
  int Layers = 0;
  int Width = 0;
  int Height = 0;
  int Grid[4] = { 1, 1, 1, 1 };
  int Blocks[2] = { 1, 1 };
  bool Bytes = false; // RGBA8_SNORM with the model's per-term scales
  bool Half = false;

  GLenum InternalFormat() const
  {
    return this->Bytes ? GL_RGBA8_SNORM : (this->Half ? GL_RGBA16F : GL_RGBA32F);
  }
  const char* FormatName() const
  {
    return this->Bytes ? "RGBA8_SNORM" : (this->Half ? "RGBA16F" : "RGBA32F");
  }
  // A value as the texture stores it (Int8: in units of its scale).
  float Stored(double value, double scale) const
  {
    if (!this->Bytes)
    {
      return static_cast<float>(value);
    }
    return scale > 0.0 ? static_cast<float>(value / scale) : 0.0f;
  }
};

//------------------------------------------------------------------------------
bool vtkBTFPolyDataMapper::PlanTextures(
  vtkOpenGLRenderWindow* renWin, vtkBTFModel* model, int terms, TextureLayout& layout)
{
  vtkNew<vtkBTFAngularGrid> grid;
  grid->ReadFrom(model);
  int* n = layout.Grid;
  grid->GetResolution(n);
  layout.Channels = model->GetNumberOfChannels();
  layout.Terms = terms;
  layout.ModelTerms = model->GetNumberOfTerms();
  layout.PerChannel = (terms + 3) / 4;
  layout.Layers = layout.Channels * layout.PerChannel;
  layout.Width = model->GetWidth();
  layout.Height = model->GetHeight();
  const int layers = layout.Layers;

  GLint maxLayers = 0, max2D = 0;
  renWin->GetState()->vtkglGetIntegerv(GL_MAX_ARRAY_TEXTURE_LAYERS, &maxLayers);
  renWin->GetState()->vtkglGetIntegerv(GL_MAX_TEXTURE_SIZE, &max2D);
  const int max3D = vtkTextureObject::GetMaximumTextureSize3D(renWin);
  std::ostringstream problem;
  if (layers > GetMaximumNumberOfLayers() || layers > maxLayers)
  {
    problem << layout.Channels << " channels x " << terms << " terms need " << layers
            << " texture layers; at most " << std::min(GetMaximumNumberOfLayers(), maxLayers)
            << " fit in one pass (lower MaximumNumberOfTerms)";
  }
  else if (layout.Width > max2D || layout.Height > max2D)
  {
    problem << "geometry maps of " << layout.Width << " x " << layout.Height
            << " texels exceed GL_MAX_TEXTURE_SIZE " << max2D;
  }
  layout.Blocks[0] = std::max(1, std::min(layers, max3D / std::max(1, n[0])));
  layout.Blocks[1] = (layers + layout.Blocks[0] - 1) / layout.Blocks[0];
  if (problem.str().empty() &&
    (max3D < n[0] || layout.Blocks[1] * n[1] > max3D || n[2] * n[3] > max3D))
  {
    problem << "the PAF volume (" << n[0] << " x " << n[1] << " x " << n[2] * n[3] << " per block, "
            << layers << " blocks) exceeds GL_MAX_3D_TEXTURE_SIZE " << max3D;
  }
  if (!problem.str().empty())
  {
    this->ReportError(problem.str());
    return false;
  }

  // Int8 models are uploaded as signed normalized bytes when every term has
  // its scales; their product (times the levels squared) goes to the shader.
  layout.Bytes = model->GetQuantization() == vtkBTFModel::Int8;
  for (int c = 0; layout.Bytes && c < layout.Channels; ++c)
  {
    vtkDoubleArray* gs = model->GetGeometryScales(c);
    vtkDoubleArray* ps = model->GetPAFScales(c);
    layout.Bytes = gs && ps && gs->GetNumberOfValues() >= layout.ModelTerms &&
      ps->GetNumberOfValues() >= layout.ModelTerms;
  }
  layout.Half = model->GetQuantization() == vtkBTFModel::Float16;
  return true;
}

//------------------------------------------------------------------------------
void vtkBTFPolyDataMapper::ComputeTermScales(vtkBTFModel* model, const TextureLayout& layout)
{
  Internals& in = *this->Internal;
  in.TermScales.assign(static_cast<size_t>(4) * layout.Layers, 0.0f);
  constexpr double levels = vtkBTFVocabulary::Int8Levels;
  // A term whose geometry maps or PAFs are all zero adds nothing: scale 0,
  // so that a layer of such terms is not evaluated.
  auto zero = [&](vtkFloatArray* values, int t)
  {
    const float* v = values->GetPointer(0);
    for (vtkIdType k = 0; k < values->GetNumberOfTuples(); ++k)
    {
      if (v[k * layout.ModelTerms + t] != 0.0f)
      {
        return false;
      }
    }
    return true;
  };
  for (int g = 0; g < layout.Layers; ++g)
  {
    const int c = g / layout.PerChannel, q = g % layout.PerChannel;
    for (int j = 0; j < 4 && 4 * q + j < layout.Terms; ++j)
    {
      const int t = 4 * q + j;
      if (zero(model->GetGeometryMaps(c), t) || zero(model->GetPAFs(c), t))
      {
        continue;
      }
      in.TermScales[4 * g + j] = layout.Bytes
        ? static_cast<float>(model->GetGeometryScales(c)->GetValue(t) *
            model->GetPAFScales(c)->GetValue(t) * levels * levels)
        : 1.0f;
    }
  }
}

//------------------------------------------------------------------------------
void vtkBTFPolyDataMapper::UpdateLayerList()
{
  Internals& in = *this->Internal;
  const int terms = std::min(this->NumberOfTerms, in.Terms);
  in.LayerList.clear();
  in.LayerScales.clear();
  for (int g = 0; g < in.Channels * in.LayersPerChannel; ++g)
  {
    const int q = g % in.LayersPerChannel;
    float scale[4];
    bool any = false;
    for (int j = 0; j < 4; ++j)
    {
      scale[j] = 4 * q + j < terms ? in.TermScales[4 * g + j] : 0.0f;
      any = any || scale[j] != 0.0f;
    }
    if (any)
    {
      in.LayerList.push_back(g);
      in.LayerScales.insert(in.LayerScales.end(), scale, scale + 4);
    }
  }
  in.LayerCount = static_cast<int>(in.LayerList.size());
  in.LayerList.resize(std::max<size_t>(4, (in.LayerList.size() + 3) / 4 * 4), 0);
}

//------------------------------------------------------------------------------
bool vtkBTFPolyDataMapper::UploadGeometryMaps(
  vtkOpenGLRenderWindow* renWin, vtkBTFModel* model, const TextureLayout& layout)
{
  Internals& in = *this->Internal;
  const int layers = layout.Layers, width = layout.Width, height = layout.Height;
  // Level 0, then the mipmaps, as one 2D array texture.
  std::vector<float> level(static_cast<size_t>(layers) * width * height * 4, 0.0f);
  for (int g = 0; g < layers; ++g)
  {
    const int c = g / layout.PerChannel, q = g % layout.PerChannel;
    const float* maps = model->GetGeometryMaps(c)->GetPointer(0);
    for (vtkIdType x = 0; x < static_cast<vtkIdType>(width) * height; ++x)
    {
      for (int j = 0; j < 4 && 4 * q + j < layout.Terms; ++j)
      {
        const int t = 4 * q + j;
        level[(static_cast<size_t>(g) * width * height + x) * 4 + j] =
          layout.Stored(maps[x * layout.ModelTerms + t],
            layout.Bytes ? model->GetGeometryScales(c)->GetValue(t) : 1);
      }
    }
  }
  ClearGLErrors();
  GLuint handle = 0;
  glGenTextures(1, &handle);
  in.GeometryHandle = handle;
  in.GeometryMaps->SetContext(renWin);
  in.GeometryMaps->AssignToExistingTexture(handle, GL_TEXTURE_2D_ARRAY);
  in.GeometryMaps->SetAutoParameters(0);
  in.GeometryMaps->Activate();
  renWin->GetState()->vtkglPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  const GLenum type = layout.Bytes ? GL_BYTE : GL_FLOAT;
  int w = width, h = height, levels = 0;
  for (;;)
  {
    if (layout.Bytes)
    {
      const std::vector<signed char> data = ToBytes(level);
      glTexImage3D(GL_TEXTURE_2D_ARRAY, levels, layout.InternalFormat(), w, h, layers, 0, GL_RGBA,
        type, data.data());
    }
    else
    {
      glTexImage3D(GL_TEXTURE_2D_ARRAY, levels, layout.InternalFormat(), w, h, layers, 0, GL_RGBA,
        type, level.data());
    }
    ++levels;
    if (w == 1 && h == 1)
    {
      break;
    }
    const int w2 = std::max(1, w / 2), h2 = std::max(1, h / 2);
    level = Downsample(level, layers, w, h, w2, h2);
    w = w2;
    h = h2;
  }
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_BASE_LEVEL, 0);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAX_LEVEL, levels - 1);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_T, GL_REPEAT);
  in.GeometryMaps->Deactivate();
  in.AppliedFilter = -1;
  return !ClearGLErrors();
}

//------------------------------------------------------------------------------
bool vtkBTFPolyDataMapper::UploadPAFs(
  vtkOpenGLRenderWindow* renWin, vtkBTFModel* model, const TextureLayout& layout)
{
  Internals& in = *this->Internal;
  // One n_sv x n_tv block per layer, t_l slabs stacked in z.
  const int* n = layout.Grid;
  const int sizeX = n[0] * layout.Blocks[0], sizeY = n[1] * layout.Blocks[1], sizeZ = n[2] * n[3];
  std::vector<float> volume(static_cast<size_t>(sizeX) * sizeY * sizeZ * 4, 0.0f);
  for (int g = 0; g < layout.Layers; ++g)
  {
    const int c = g / layout.PerChannel, q = g % layout.PerChannel;
    const int x0 = (g % layout.Blocks[0]) * n[0], y0 = (g / layout.Blocks[0]) * n[1];
    const float* pafs = model->GetPAFs(c)->GetPointer(0);
    for (int z = 0; z < sizeZ; ++z)
      for (int itv = 0; itv < n[1]; ++itv)
        for (int isv = 0; isv < n[0]; ++isv)
        {
          const vtkIdType k = (static_cast<vtkIdType>(z) * n[1] + itv) * n[0] + isv;
          float* out =
            &volume[((static_cast<size_t>(z) * sizeY + y0 + itv) * sizeX + x0 + isv) * 4];
          for (int j = 0; j < 4 && 4 * q + j < layout.Terms; ++j)
          {
            const int t = 4 * q + j;
            out[j] = layout.Stored(pafs[k * layout.ModelTerms + t],
              layout.Bytes ? model->GetPAFScales(c)->GetValue(t) : 1);
          }
        }
  }
  in.PAFs->SetContext(renWin);
  in.PAFs->SetInternalFormat(layout.InternalFormat());
  in.PAFs->SetFormat(GL_RGBA);
  in.PAFs->SetDataType(layout.Bytes ? GL_BYTE : GL_FLOAT);
  in.PAFs->SetWrapS(vtkTextureObject::ClampToEdge);
  in.PAFs->SetWrapT(vtkTextureObject::ClampToEdge);
  in.PAFs->SetWrapR(vtkTextureObject::ClampToEdge);
  in.PAFs->SetMinificationFilter(vtkTextureObject::Linear);
  in.PAFs->SetMagnificationFilter(vtkTextureObject::Linear);
  bool created;
  if (layout.Bytes)
  {
    std::vector<signed char> data = ToBytes(volume);
    created = in.PAFs->Create3DFromRaw(sizeX, sizeY, sizeZ, 4, VTK_SIGNED_CHAR, data.data());
  }
  else
  {
    created = in.PAFs->Create3DFromRaw(sizeX, sizeY, sizeZ, 4, VTK_FLOAT, volume.data());
  }
  return created && !ClearGLErrors();
}

//------------------------------------------------------------------------------
bool vtkBTFPolyDataMapper::UploadOmegaLookup(vtkOpenGLRenderWindow* renWin)
{
  Internals& in = *this->Internal;
  const int size = this->LookupTableSize;
  vtkNew<vtkFloatArray> table;
  ComputeInverseOmegaTable(this->InverseOmega, size, table);
  in.OmegaLookup->ReleaseGraphicsResources(renWin);
  in.OmegaLookup->SetContext(renWin);
  in.OmegaLookup->SetInternalFormat(GL_RG32F);
  in.OmegaLookup->SetFormat(GL_RG);
  in.OmegaLookup->SetDataType(GL_FLOAT);
  in.OmegaLookup->SetWrapS(vtkTextureObject::ClampToEdge);
  in.OmegaLookup->SetWrapT(vtkTextureObject::ClampToEdge);
  in.OmegaLookup->SetMinificationFilter(vtkTextureObject::Linear);
  in.OmegaLookup->SetMagnificationFilter(vtkTextureObject::Linear);
  if (!in.OmegaLookup->Create2DFromRaw(size, size, 2, VTK_FLOAT, table->GetPointer(0)))
  {
    this->ReportError("the Omega^-1 lookup texture could not be created");
    return false;
  }
  in.LookupSize = size;
  in.LookupMode = this->InverseOmega;
  return true;
}

//------------------------------------------------------------------------------
bool vtkBTFPolyDataMapper::UploadTextures(vtkRenderer* ren, vtkBTFModel* model)
{
  Internals& in = *this->Internal;
  auto* renWin = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  const int maximumTerms = std::min(model->GetNumberOfTerms(), this->MaximumNumberOfTerms);
  const bool current = in.Model == model && in.ModelTime == model->GetMTime() &&
    in.MaximumTerms == maximumTerms && in.Context == renWin;
  if (!current)
  {
    if (in.Context)
    {
      in.ReleaseTextures(in.Context);
    }
    in.Context = renWin;
    TextureLayout layout;
    if (!this->PlanTextures(renWin, model, maximumTerms, layout))
    {
      return false;
    }
    this->ComputeTermScales(model, layout);
    if (!this->UploadGeometryMaps(renWin, model, layout) ||
      !this->UploadPAFs(renWin, model, layout))
    {
      in.ReleaseTextures(renWin);
      this->ReportError("the BTF textures could not be created");
      return false;
    }

    in.Terms = layout.Terms;
    in.Channels = layout.Channels;
    in.LayersPerChannel = layout.PerChannel;
    std::copy(layout.Blocks, layout.Blocks + 2, in.Blocks);
    std::copy(layout.Grid, layout.Grid + 4, in.Grid);
    in.ColorModel = model->GetColorModel();
    double inverse[9];
    model->GetInverseColorTransform(inverse);
    std::copy(inverse, inverse + 9, in.InverseColor);
    in.LightCosine = model->GetLightCosineFactor();
    in.Model = model;
    in.ModelTime = model->GetMTime();
    in.MaximumTerms = maximumTerms;
    in.Format = layout.FormatName();
    ++in.Uploads;
  }

  // The Omega^-1 lookup table, when used.
  if (this->InverseOmega != Analytic &&
    (in.LookupSize != this->LookupTableSize || in.LookupMode != this->InverseOmega))
  {
    return this->UploadOmegaLookup(renWin);
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkBTFPolyDataMapper::ComputeInverseOmegaTable(int mode, int size, vtkFloatArray* table)
{
  size = std::max(2, size);
  table->SetNumberOfComponents(2);
  table->SetNumberOfTuples(static_cast<vtkIdType>(size) * size);
  for (int j = 0; j < size; ++j)
  {
    for (int i = 0; i < size; ++i)
    {
      const double p[2] = { -1.0 + 2.0 * i / (size - 1), -1.0 + 2.0 * j / (size - 1) };
      double st[2];
      if (mode == LookupXY)
      {
        vtkBTFConcentricMap::XYToSquare(p[0], p[1], st);
      }
      else
      {
        vtkBTFConcentricMap::DiskToSquare(p[0], p[1], st);
      }
      table->SetTuple2(static_cast<vtkIdType>(j) * size + i, st[0], st[1]);
    }
  }
}

//------------------------------------------------------------------------------
void vtkBTFPolyDataMapper::UpdateLights(vtkRenderer* ren)
{
  Internals& in = *this->Internal;
  vtkCamera* camera = ren->GetActiveCamera();
  vtkMatrix4x4* view = camera->GetModelViewTransformMatrix();
  in.NumberOfLights = 0;
  const std::vector<vtkBTFSceneLight> lights = vtkBTFGetSceneLights(ren->GetLights(), camera);
  if (lights.size() > static_cast<size_t>(MaximumLights))
  {
    vtkWarningMacro(<< "only the first " << MaximumLights << " lights are used");
  }
  for (const vtkBTFSceneLight& light : lights)
  {
    if (in.NumberOfLights == MaximumLights)
    {
      break;
    }
    // World coordinates (as vtkBTFSoftwareRenderer) to view coordinates.
    const double world[4] = { light.Vector[0], light.Vector[1], light.Vector[2],
      light.Positional ? 1.0 : 0.0 };
    double vc[4];
    view->MultiplyPoint(world, vc);
    if (!light.Positional)
    {
      vtkMath::Normalize(vc);
    }
    const int i = in.NumberOfLights;
    for (int c = 0; c < 3; ++c)
    {
      in.LightVector[i][c] = static_cast<float>(vc[c]);
      in.LightColor[i][c] = static_cast<float>(light.Color[c]);
    }
    in.LightPositional[i] = light.Positional ? 1 : 0;
    ++in.NumberOfLights;
  }
}

//------------------------------------------------------------------------------
void vtkBTFPolyDataMapper::RenderPieceStart(vtkRenderer* ren, vtkActor* actor)
{
  Internals& in = *this->Internal;
  in.Active = false;
  vtkBTFModel* model = this->GetModel();
  if (!this->UploadTextures(ren, model))
  {
    this->Superclass::RenderPieceStart(ren, actor);
    return;
  }
  this->UpdateLights(ren);
  this->UpdateLayerList();
  in.ShaderLights = std::max(1, in.NumberOfLights);
  if (this->PAFEvaluation == PerVertex && !this->CheckVaryings(ren))
  {
    this->Superclass::RenderPieceStart(ren, actor);
    return;
  }

  // What the shader compiles in; a change rebuilds it. PAFs per vertex
  // compile in the number of layers (their varyings).
  std::ostringstream key;
  vtkDataArray* bitangents = this->CurrentInput->GetPointData()->GetArray("Bitangents");
  in.Handedness = bitangents && bitangents->GetNumberOfComponents() == 3;
  key << in.Channels << " " << in.LayersPerChannel << " " << in.ShaderLights << " "
      << this->InverseOmega << " " << this->Interpolate << " " << in.Handedness << " "
      << in.ColorModel << " " << this->PAFEvaluation;
  if (this->PAFEvaluation == PerVertex)
  {
    key << " " << in.LayerCount;
  }
  if (key.str() != in.ShaderKey)
  {
    in.ShaderKey = key.str();
    in.ShaderKeyTime.Modified();
  }

  this->Superclass::RenderPieceStart(ren, actor);

  in.GeometryMaps->Activate();
  if (in.AppliedFilter != this->GeometryMapFilter)
  {
    const GLint minFilter = this->GeometryMapFilter == Nearest
      ? GL_NEAREST
      : (this->GeometryMapFilter == Linear ? GL_LINEAR : GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER, minFilter);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAG_FILTER,
      this->GeometryMapFilter == Nearest ? GL_NEAREST : GL_LINEAR);
    in.AppliedFilter = this->GeometryMapFilter;
  }
  in.PAFs->Activate();
  if (this->InverseOmega != Analytic)
  {
    in.OmegaLookup->Activate();
  }
  in.Active = true;
  this->LastError.clear();
}

//------------------------------------------------------------------------------
bool vtkBTFPolyDataMapper::CheckVaryings(vtkRenderer* ren)
{
  const Internals& in = *this->Internal;
  auto* renWin = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  GLint vertexOut = 0, fragmentIn = 0;
  renWin->GetState()->vtkglGetIntegerv(GL_MAX_VERTEX_OUTPUT_COMPONENTS, &vertexOut);
  renWin->GetState()->vtkglGetIntegerv(GL_MAX_FRAGMENT_INPUT_COMPONENTS, &fragmentIn);
  const int available = std::min(vertexOut, fragmentIn);
  // A vec4 per layer and light, the cosines of the view and the lights (four
  // per vec4) and the texture coordinates.
  const int needed = 4 * in.LayerCount * in.ShaderLights + 4 * (in.ShaderLights / 4 + 1) + 2;
  if (needed > available)
  {
    std::ostringstream problem;
    problem << "PAFs per vertex for " << in.LayerCount << " layers x " << in.ShaderLights
            << " lights need " << needed << " varying components; the GL passes " << available
            << " (lower NumberOfTerms or use PAFs per pixel)";
    this->ReportError(problem.str());
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkBTFPolyDataMapper::RenderPieceDraw(vtkRenderer* ren, vtkActor* actor)
{
  // Nothing without the textures (the error was reported).
  Internals& in = *this->Internal;
  if (!in.Active)
  {
    return;
  }
  if (!this->DepthPrePass)
  {
    this->Superclass::RenderPieceDraw(ren, actor);
    return;
  }
  // Depth first with the depth-only programs (swapped in for the
  // primitives' own), colour writes off; then the BTF where the depth is the
  // nearest (the same vertex stage gives the same depth: gl_Position is
  // invariant).
  vtkOpenGLState* state = static_cast<vtkOpenGLRenderWindow*>(ren->GetRenderWindow())->GetState();
  in.SwapDepthPrograms(this->Primitives);
  in.DepthPass = true;
  {
    vtkOpenGLState::ScopedglColorMask colorMask(state);
    state->vtkglColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    this->Superclass::RenderPieceDraw(ren, actor);
  }
  in.DepthPass = false;
  in.SwapDepthPrograms(this->Primitives);
  vtkOpenGLState::ScopedglDepthFunc depthFunc(state);
  state->vtkglDepthFunc(GL_LEQUAL);
  this->Superclass::RenderPieceDraw(ren, actor);
}

//------------------------------------------------------------------------------
void vtkBTFPolyDataMapper::RenderPieceFinish(vtkRenderer* ren, vtkActor* actor)
{
  Internals& in = *this->Internal;
  this->Superclass::RenderPieceFinish(ren, actor);
  if (in.Active)
  {
    in.GeometryMaps->Deactivate();
    in.PAFs->Deactivate();
    if (this->InverseOmega != Analytic)
    {
      in.OmegaLookup->Deactivate();
    }
    in.Active = false;
  }
}

//------------------------------------------------------------------------------
bool vtkBTFPolyDataMapper::GetNeedToRebuildShaders(
  vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* actor)
{
  const bool superclass = this->Superclass::GetNeedToRebuildShaders(cellBO, ren, actor);
  return superclass || cellBO.ShaderSourceTime < this->Internal->ShaderKeyTime;
}

//------------------------------------------------------------------------------
std::string vtkBTFPolyDataMapper::GetShaderDefines() const
{
  const Internals& in = *this->Internal;
  std::ostringstream defines;
  defines << "#define BTF_CHANNELS " << std::max(1, in.Channels) << "\n"
          << "#define BTF_LAYERS_PER_CHANNEL " << std::max(1, in.LayersPerChannel) << "\n"
          << "#define BTF_LAYERS " << std::max(1, in.Channels * in.LayersPerChannel) << "\n"
          << "#define BTF_VERTEX_LAYERS " << in.LayerCount << "\n"
          << "#define BTF_VERTEX_ARRAY " << std::max(1, in.LayerCount) * in.ShaderLights << "\n"
          << "#define BTF_LIGHTS " << in.ShaderLights << "\n"
          << "#define BTF_OMEGA " << this->InverseOmega << "\n"
          << "#define BTF_NEAREST " << (this->Interpolate ? 0 : 1) << "\n"
          << "#define BTF_HANDEDNESS " << (in.Handedness ? 1 : 0) << "\n"
          << "#define BTF_COLOR_RGB " << vtkBTFModel::RGB << "\n"
          << "#define BTF_COLOR_LINEAR_TRANSFORM " << vtkBTFModel::LinearTransform << "\n"
          << "#define BTF_COLOR_LOG_YUV " << vtkBTFModel::LogYUV << "\n"
          << "#define BTF_COLOR_LOG_RGB " << vtkBTFModel::LogRGB << "\n"
          << "#define BTF_COLOR_MODEL " << in.ColorModel << "\n"
          << "#define BTF_LOG_EPSILON " << std::scientific << vtkBTFVocabulary::LogEpsilon << "\n";
  return defines.str();
}

//------------------------------------------------------------------------------
void vtkBTFPolyDataMapper::ReplaceShaderNormal(
  std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer*, vtkActor*)
{
  std::string vs = shaders[vtkShader::Vertex]->GetSource();
  std::string fs = shaders[vtkShader::Fragment]->GetSource();
  const bool perVertex = this->PAFEvaluation == PerVertex;
  if (this->Internal->DepthPass)
  {
    for (std::string* source : { &vs, &fs })
    {
      vtkShaderProgram::Substitute(*source, "//VTK::Normal::Dec", "");
      vtkShaderProgram::Substitute(*source, "//VTK::Normal::Impl", "");
    }
  }
  else if (perVertex)
  {
    // The frame is built in the vertex stage (vtkBTFMapperPerVertexVS).
    vtkShaderProgram::Substitute(vs, "//VTK::Normal::Dec",
      std::string("in vec3 normalMC;\n"
                  "in vec3 tangentMC;\n") +
        (this->Internal->Handedness ? "in vec3 bitangentMC;\n" : "") +
        "uniform mat3 normalMatrix;\n");
    vtkShaderProgram::Substitute(vs, "//VTK::Normal::Impl", "");
    vtkShaderProgram::Substitute(fs, "//VTK::Normal::Dec", "");
    vtkShaderProgram::Substitute(fs, "//VTK::Normal::Impl", "");
  }
  else
  {
    if (this->Internal->Handedness)
    {
      // As vtkBTFSoftwareRenderer: B = N x T, or T x N where the interpolated
      // `Bitangents` point the other way.
      vtkShaderProgram::Substitute(vs, "//VTK::Normal::Dec",
        "in vec3 bitangentMC;\n"
        "out vec3 btfBitangentVC;\n"
        "//VTK::Normal::Dec");
      vtkShaderProgram::Substitute(vs, "//VTK::Normal::Impl",
        "btfBitangentVC = normalMatrix * bitangentMC;\n"
        "  //VTK::Normal::Impl");
      vtkShaderProgram::Substitute(fs, "//VTK::Normal::Dec",
        "in vec3 btfBitangentVC;\n"
        "//VTK::Normal::Dec");
      vtkShaderProgram::Substitute(fs, "//VTK::Normal::Impl",
        "//VTK::Normal::Impl\n"
        "  if (dot(btfBitangentVC, btfB) < 0.0)\n"
        "  {\n"
        "    btfB = -btfB;\n"
        "  }\n");
    }
    vtkShaderProgram::Substitute(vs, "//VTK::Normal::Dec",
      "in vec3 normalMC;\n"
      "in vec3 tangentMC;\n"
      "uniform mat3 normalMatrix;\n"
      "out vec3 btfNormalVC;\n"
      "out vec3 btfTangentVC;\n");
    vtkShaderProgram::Substitute(vs, "//VTK::Normal::Impl",
      "btfNormalVC = normalMatrix * normalMC;\n"
      "  btfTangentVC = normalMatrix * tangentMC;\n");
    vtkShaderProgram::Substitute(fs, "//VTK::Normal::Dec",
      "in vec3 btfNormalVC;\n"
      "in vec3 btfTangentVC;\n");
    vtkShaderProgram::Substitute(fs, "//VTK::Normal::Impl",
      "vec3 btfT, btfB, btfN;\n"
      "  btfFrame(btfNormalVC, btfTangentVC, btfT, btfB, btfN);\n");
  }
  shaders[vtkShader::Vertex]->SetSource(vs);
  shaders[vtkShader::Fragment]->SetSource(fs);
}

//------------------------------------------------------------------------------
void vtkBTFPolyDataMapper::ReplaceShaderTCoord(
  std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer*, vtkActor*)
{
  std::string vs = shaders[vtkShader::Vertex]->GetSource();
  std::string fs = shaders[vtkShader::Fragment]->GetSource();
  const bool depth = this->Internal->DepthPass;
  vtkShaderProgram::Substitute(vs, "//VTK::TCoord::Dec",
    depth ? ""
          : "in vec2 tcoord;\n"
            "out vec2 btfTCoordVS;\n");
  vtkShaderProgram::Substitute(vs, "//VTK::TCoord::Impl", depth ? "" : "btfTCoordVS = tcoord;\n");
  vtkShaderProgram::Substitute(fs, "//VTK::TCoord::Dec", depth ? "" : "in vec2 btfTCoordVS;\n");
  vtkShaderProgram::Substitute(fs, "//VTK::TCoord::Impl", "");
  shaders[vtkShader::Vertex]->SetSource(vs);
  shaders[vtkShader::Fragment]->SetSource(fs);
}

//------------------------------------------------------------------------------
void vtkBTFPolyDataMapper::ReplaceShaderPositionVC(
  std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer*, vtkActor*)
{
  std::string vs = shaders[vtkShader::Vertex]->GetSource();
  std::string fs = shaders[vtkShader::Fragment]->GetSource();
  // Every program of the mapper, the depth-only one included, computes
  // gl_Position by the same invariant expression.
  if (this->Internal->DepthPass)
  {
    vtkShaderProgram::Substitute(vs, "//VTK::PositionVC::Dec", "invariant gl_Position;\n");
    vtkShaderProgram::Substitute(
      vs, "//VTK::PositionVC::Impl", "gl_Position = MCDCMatrix * vertexMC;\n");
    vtkShaderProgram::Substitute(vs, "//VTK::Camera::Dec", "uniform mat4 MCDCMatrix;\n");
    vtkShaderProgram::Substitute(fs, "//VTK::PositionVC::Dec", "");
    vtkShaderProgram::Substitute(fs, "//VTK::PositionVC::Impl", "");
  }
  else
  {
    vtkShaderProgram::Substitute(vs, "//VTK::Camera::Dec",
      "uniform mat4 MCDCMatrix;\n"
      "uniform mat4 MCVCMatrix;");
    if (this->PAFEvaluation == PerVertex)
    {
      // The fragments need no position: no varying for it.
      vtkShaderProgram::Substitute(vs, "//VTK::PositionVC::Dec",
        "invariant gl_Position;\n" + this->GetShaderDefines() + vtkBTFMapperDeclarations +
          "out vec4 btfVertexPAF[BTF_VERTEX_ARRAY];\n"
          "out vec4 btfVertexCosines[BTF_LIGHTS / 4 + 1];\n"
          "uniform int cameraParallel;\n");
      vtkShaderProgram::Substitute(vs, "//VTK::PositionVC::Impl",
        std::string("vec4 vertexVC = MCVCMatrix * vertexMC;\n"
                    "  gl_Position = MCDCMatrix * vertexMC;\n") +
          vtkBTFMapperPerVertexVS);
      vtkShaderProgram::Substitute(fs, "//VTK::PositionVC::Dec", "");
      vtkShaderProgram::Substitute(fs, "//VTK::PositionVC::Impl", "");
    }
    else
    {
      vtkShaderProgram::Substitute(
        fs, "//VTK::Camera::Dec", "uniform int cameraParallel;\n", false);
      vtkShaderProgram::Substitute(vs, "//VTK::PositionVC::Dec",
        "invariant gl_Position;\n"
        "out vec4 vertexVCVSOutput;");
      vtkShaderProgram::Substitute(vs, "//VTK::PositionVC::Impl",
        "vertexVCVSOutput = MCVCMatrix * vertexMC;\n"
        "  gl_Position = MCDCMatrix * vertexMC;\n");
      vtkShaderProgram::Substitute(fs, "//VTK::PositionVC::Dec", "in vec4 vertexVCVSOutput;");
      vtkShaderProgram::Substitute(
        fs, "//VTK::PositionVC::Impl", "vec4 vertexVC = vertexVCVSOutput;");
    }
  }
  shaders[vtkShader::Vertex]->SetSource(vs);
  shaders[vtkShader::Fragment]->SetSource(fs);
}

//------------------------------------------------------------------------------
void vtkBTFPolyDataMapper::ReplaceShaderLight(
  std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer*, vtkActor*)
{
  std::string fs = shaders[vtkShader::Fragment]->GetSource();
  if (this->Internal->DepthPass)
  {
    vtkShaderProgram::Substitute(fs, "//VTK::Light::Dec", "");
    vtkShaderProgram::Substitute(
      fs, "//VTK::Light::Impl", "gl_FragData[0] = vec4(0.0, 0.0, 0.0, opacity);\n");
  }
  else if (this->PAFEvaluation == PerVertex)
  {
    vtkShaderProgram::Substitute(fs, "//VTK::Light::Dec",
      this->GetShaderDefines() + vtkBTFMapperDeclarations +
        "in vec4 btfVertexPAF[BTF_VERTEX_ARRAY];\n"
        "in vec4 btfVertexCosines[BTF_LIGHTS / 4 + 1];\n"
        "//VTK::Light::Dec");
    vtkShaderProgram::Substitute(fs, "//VTK::Light::Impl", vtkBTFMapperPerVertexFS);
  }
  else
  {
    vtkShaderProgram::Substitute(fs, "//VTK::Light::Dec",
      this->GetShaderDefines() + vtkBTFMapperDeclarations + "//VTK::Light::Dec");
    vtkShaderProgram::Substitute(fs, "//VTK::Light::Impl", vtkBTFMapperPerPixelFS);
  }
  shaders[vtkShader::Fragment]->SetSource(fs);
}

//------------------------------------------------------------------------------
void vtkBTFPolyDataMapper::SetMapperShaderParameters(
  vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* actor)
{
  this->Superclass::SetMapperShaderParameters(cellBO, ren, actor);
  const Internals& in = *this->Internal;
  vtkShaderProgram* program = cellBO.Program;
  if (!in.Active || !program->IsUniformUsed("btfGeometryMaps"))
  {
    return;
  }
  program->SetUniformi("btfGeometryMaps", in.GeometryMaps->GetTextureUnit());
  program->SetUniformi("btfPAFs", in.PAFs->GetTextureUnit());
  if (this->InverseOmega != Analytic && program->IsUniformUsed("btfOmegaLookup"))
  {
    program->SetUniformi("btfOmegaLookup", in.OmegaLookup->GetTextureUnit());
    program->SetUniformf("btfOmegaLookupSize", static_cast<float>(in.LookupSize));
  }
  program->SetUniformi("btfLayerCount", in.LayerCount);
  if (in.LayerCount > 0)
  {
    glUniform4iv(program->FindUniform("btfLayerList"),
      static_cast<GLsizei>(in.LayerList.size() / 4), in.LayerList.data());
    program->SetUniform4fv("btfLayerScale", in.LayerCount, in.LayerScales.data());
  }
  const float grid[4] = { static_cast<float>(in.Grid[0]), static_cast<float>(in.Grid[1]),
    static_cast<float>(in.Grid[2]), static_cast<float>(in.Grid[3]) };
  program->SetUniform4f("btfGrid", grid);
  program->SetUniform2i("btfPAFBlocks", in.Blocks);
  const float tiling[2] = { static_cast<float>(this->TilingFactor[0]),
    static_cast<float>(this->TilingFactor[1]) };
  program->SetUniform2f("btfTiling", tiling);
  program->SetUniformf("btfExposure", static_cast<float>(this->Exposure));
  program->SetUniformi("btfEncodeSRGB", this->EncodeSRGB ? 1 : 0);
  if (program->IsUniformUsed("btfInverseColor"))
  {
    program->SetUniform3fv("btfInverseColor", 3, in.InverseColor);
  }
  program->SetUniformi("btfLightCosine", in.LightCosine ? 1 : 0);
}

//------------------------------------------------------------------------------
void vtkBTFPolyDataMapper::SetLightingShaderParameters(
  vtkOpenGLHelper& cellBO, vtkRenderer*, vtkActor*)
{
  const Internals& in = *this->Internal;
  vtkShaderProgram* program = cellBO.Program;
  if (!in.Active || !program->IsUniformUsed("btfNumberOfLights"))
  {
    return;
  }
  const int count = std::min(in.NumberOfLights, in.ShaderLights);
  program->SetUniformi("btfNumberOfLights", count);
  if (count > 0)
  {
    program->SetUniform3fv("btfLightVector", count, in.LightVector);
    program->SetUniform3fv("btfLightColor", count, in.LightColor);
    program->SetUniform1iv("btfLightPositional", count, in.LightPositional);
  }
}

//------------------------------------------------------------------------------
void vtkBTFPolyDataMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  this->Internal->ReleaseTextures(window);
  for (vtkOpenGLHelper& helper : this->Internal->DepthPrimitives)
  {
    helper.ReleaseGraphicsResources(window);
  }
  this->Internal->Context = nullptr;
  this->Internal->ShaderKey.clear();
  this->Superclass::ReleaseGraphicsResources(window);
}

//------------------------------------------------------------------------------
void vtkBTFPolyDataMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "InverseOmega: " << this->InverseOmega << "\n";
  os << indent << "LookupTableSize: " << this->LookupTableSize << "\n";
  os << indent << "Interpolate: " << this->Interpolate << "\n";
  os << indent << "NumberOfTerms: " << this->NumberOfTerms << "\n";
  os << indent << "MaximumNumberOfTerms: " << this->MaximumNumberOfTerms << "\n";
  os << indent << "TilingFactor: " << this->TilingFactor[0] << ", " << this->TilingFactor[1]
     << "\n";
  os << indent << "GeometryMapFilter: " << this->GeometryMapFilter << "\n";
  os << indent << "Exposure: " << this->Exposure << "\n";
  os << indent << "EncodeSRGB: " << this->EncodeSRGB << "\n";
  os << indent << "PAFEvaluation: " << (this->PAFEvaluation == PerVertex ? "PerVertex" : "PerPixel")
     << "\n";
  os << indent << "DepthPrePass: " << this->DepthPrePass << "\n";
  os << indent << "UploadedTerms: " << this->GetNumberOfUploadedTerms() << "\n";
}
