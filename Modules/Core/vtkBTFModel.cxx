#include "vtkBTFModel.h"

#include "vtkBTFSample.h"
#include "vtkBTFVocabulary.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkObjectFactory.h"

#include <algorithm>
#include <cmath>
#include <new>

vtkStandardNewMacro(vtkBTFModel);

namespace
{
const double Identity[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };

template <typename ArrayT>
vtkSmartPointer<ArrayT> NewArray(const char* name, vtkIdType tuples, int components)
{
  auto array = vtkSmartPointer<ArrayT>::New();
  array->SetName(name);
  array->SetNumberOfComponents(components);
  if (tuples > 0)
  {
    if (!array->Allocate(tuples * components))
    {
      return nullptr;
    }
    array->SetNumberOfTuples(tuples);
    array->FillValue(0);
  }
  return array;
}
}

//------------------------------------------------------------------------------
vtkBTFModel::vtkBTFModel()
{
  std::copy(Identity, Identity + 9, this->ColorTransform);
  std::copy(Identity, Identity + 9, this->InverseColorTransform);
}

//------------------------------------------------------------------------------
vtkBTFModel::~vtkBTFModel() = default;

//------------------------------------------------------------------------------
void vtkBTFModel::Initialize()
{
  this->Superclass::Initialize();
  this->Width = this->Height = 0;
  this->NumberOfImages = 0;
  this->NumberOfTerms = 0;
  this->ColorModel = RGB;
  this->LightCosineFactor = false;
  std::copy(Identity, Identity + 9, this->ColorTransform);
  std::copy(Identity, Identity + 9, this->InverseColorTransform);
  this->Tiling[0] = this->Tiling[1] = 1.0;
  this->GeometryMaps.clear();
  this->PAFs.clear();
  this->Spectra.clear();
  this->Quantization = Float32;
  this->GeometryScales.clear();
  this->PAFScales.clear();
}

//------------------------------------------------------------------------------
bool vtkBTFModel::Allocate(int width, int height, vtkIdType m, int n, int channels)
{
  this->Initialize();
  if (width < 1 || height < 1 || m < 1 || n < 1 || (channels != 1 && channels != 3))
  {
    return false;
  }
  try
  {
    for (int c = 0; c < channels; ++c)
    {
      auto maps = NewArray<vtkFloatArray>(
        vtkBTFVocabulary::GeometryMapsArray, static_cast<vtkIdType>(width) * height, n);
      auto pafs = NewArray<vtkFloatArray>("PAFs", m, n);
      if (!maps || !pafs)
      {
        this->Initialize();
        return false;
      }
      this->GeometryMaps.push_back(maps);
      this->PAFs.push_back(pafs);
      this->Spectra.push_back(NewArray<vtkDoubleArray>("Spectrum", 0, 1));
      auto geometryScales = NewArray<vtkDoubleArray>("GeometryScales", n, 1);
      auto pafScales = NewArray<vtkDoubleArray>("PAFScales", n, 1);
      geometryScales->FillValue(1.0);
      pafScales->FillValue(1.0);
      this->GeometryScales.push_back(geometryScales);
      this->PAFScales.push_back(pafScales);
    }
  }
  catch (const std::bad_alloc&)
  {
    this->Initialize();
    return false;
  }
  this->Width = width;
  this->Height = height;
  this->NumberOfImages = m;
  this->NumberOfTerms = n;
  this->Modified();
  return true;
}

//------------------------------------------------------------------------------
bool vtkBTFModel::AllocateSharingPAFs(vtkBTFModel* source, int width, int height)
{
  if (!source || source == this || width < 1 || height < 1 || source->GetNumberOfChannels() < 1)
  {
    this->Initialize();
    return false;
  }
  this->ShallowCopy(source);
  try
  {
    const int n = this->NumberOfTerms;
    for (int c = 0; c < this->GetNumberOfChannels(); ++c)
    {
      auto maps =
        NewArray<vtkFloatArray>("GeometryMaps", static_cast<vtkIdType>(width) * height, n);
      if (!maps)
      {
        this->Initialize();
        return false;
      }
      this->GeometryMaps[c] = maps;
      this->GeometryScales[c] = NewArray<vtkDoubleArray>("GeometryScales", n, 1);
      this->GeometryScales[c]->FillValue(1.0);
      this->PAFScales[c] = NewArray<vtkDoubleArray>("PAFScales", n, 1);
      this->PAFScales[c]->FillValue(1.0);
    }
  }
  catch (const std::bad_alloc&)
  {
    this->Initialize();
    return false;
  }
  this->Width = width;
  this->Height = height;
  this->Quantization = Float32;
  this->Modified();
  return true;
}

//------------------------------------------------------------------------------
vtkFloatArray* vtkBTFModel::GetGeometryMaps(int c)
{
  return c >= 0 && c < this->GetNumberOfChannels() ? this->GeometryMaps[c].Get() : nullptr;
}

//------------------------------------------------------------------------------
vtkFloatArray* vtkBTFModel::GetPAFs(int c)
{
  return c >= 0 && c < this->GetNumberOfChannels() ? this->PAFs[c].Get() : nullptr;
}

//------------------------------------------------------------------------------
vtkDoubleArray* vtkBTFModel::GetSpectrum(int c)
{
  return c >= 0 && c < this->GetNumberOfChannels() ? this->Spectra[c].Get() : nullptr;
}

//------------------------------------------------------------------------------
vtkDoubleArray* vtkBTFModel::GetGeometryScales(int c)
{
  return c >= 0 && c < this->GetNumberOfChannels() ? this->GeometryScales[c].Get() : nullptr;
}

//------------------------------------------------------------------------------
vtkDoubleArray* vtkBTFModel::GetPAFScales(int c)
{
  return c >= 0 && c < this->GetNumberOfChannels() ? this->PAFScales[c].Get() : nullptr;
}

//------------------------------------------------------------------------------
bool vtkBTFModel::SetColorTransform(const double t[9])
{
  double a[3][3], inverse[3][3];
  for (int i = 0; i < 9; ++i)
  {
    if (!std::isfinite(t[i]))
    {
      return false;
    }
    a[i / 3][i % 3] = t[i];
  }
  if (std::abs(vtkMath::Determinant3x3(a)) < 1e-12)
  {
    return false;
  }
  vtkMath::Invert3x3(a, inverse);
  for (int i = 0; i < 9; ++i)
  {
    this->ColorTransform[i] = t[i];
    this->InverseColorTransform[i] = inverse[i / 3][i % 3];
  }
  this->Modified();
  return true;
}

//------------------------------------------------------------------------------
void vtkBTFModel::GetColorTransform(double t[9]) const
{
  std::copy(this->ColorTransform, this->ColorTransform + 9, t);
}

//------------------------------------------------------------------------------
void vtkBTFModel::GetInverseColorTransform(double t[9]) const
{
  std::copy(this->InverseColorTransform, this->InverseColorTransform + 9, t);
}

//------------------------------------------------------------------------------
void vtkBTFModel::ChannelsToRGB(const double channels[3], double rgb[3]) const
{
  double linear[3] = { channels[0], channels[1], channels[2] };
  constexpr double epsilon = vtkBTFVocabulary::LogEpsilon;
  if (this->ColorModel == LogYUV)
  {
    const double scale = std::exp(channels[0]);
    linear[0] = scale - epsilon;
    linear[1] = channels[1] * scale;
    linear[2] = channels[2] * scale;
  }
  else if (this->ColorModel == LogRGB)
  {
    for (int i = 0; i < 3; ++i)
    {
      rgb[i] = std::exp(channels[i]) - epsilon;
    }
    return;
  }
  if (this->ColorModel == RGB)
  {
    std::copy(linear, linear + 3, rgb);
    return;
  }
  const double* m = this->InverseColorTransform;
  for (int i = 0; i < 3; ++i)
  {
    rgb[i] = m[3 * i] * linear[0] + m[3 * i + 1] * linear[1] + m[3 * i + 2] * linear[2];
  }
}

//------------------------------------------------------------------------------
void vtkBTFModel::Evaluate(int x, int y, vtkIdType k, int terms, double rgb[3])
{
  double channels[3] = { 0, 0, 0 };
  const int n = std::max(0, std::min(terms, this->NumberOfTerms));
  const vtkIdType texel = x + static_cast<vtkIdType>(this->Width) * y;
  const int count = this->GetNumberOfChannels();
  for (int c = 0; c < count; ++c)
  {
    const float* g = this->GeometryMaps[c]->GetPointer(texel * this->NumberOfTerms);
    const float* p = this->PAFs[c]->GetPointer(k * this->NumberOfTerms);
    double sum = 0.0;
    for (int i = 0; i < n; ++i)
    {
      sum += static_cast<double>(g[i]) * p[i];
    }
    channels[c] = sum;
  }
  if (count == 1)
  {
    rgb[0] = rgb[1] = rgb[2] = channels[0];
  }
  else
  {
    this->ChannelsToRGB(channels, rgb);
  }
  if (this->LightCosineFactor)
  {
    vtkDataArray* lights = this->GetFieldData()->GetArray(vtkBTFSample::LIGHT_DIRECTIONS());
    const double cosine = lights ? lights->GetComponent(k, 2) : 1.0;
    for (int i = 0; i < 3; ++i)
    {
      rgb[i] *= cosine;
    }
  }
}

//------------------------------------------------------------------------------
void vtkBTFModel::CopyStructure(vtkBTFModel* src)
{
  this->Width = src->Width;
  this->Height = src->Height;
  this->NumberOfImages = src->NumberOfImages;
  this->NumberOfTerms = src->NumberOfTerms;
  this->ColorModel = src->ColorModel;
  this->LightCosineFactor = src->LightCosineFactor;
  std::copy(src->ColorTransform, src->ColorTransform + 9, this->ColorTransform);
  std::copy(
    src->InverseColorTransform, src->InverseColorTransform + 9, this->InverseColorTransform);
  this->Tiling[0] = src->Tiling[0];
  this->Tiling[1] = src->Tiling[1];
  this->Quantization = src->Quantization;
}

//------------------------------------------------------------------------------
void vtkBTFModel::ShallowCopy(vtkDataObject* src)
{
  auto* model = vtkBTFModel::SafeDownCast(src);
  if (model == this)
  {
    return;
  }
  this->Superclass::ShallowCopy(src);
  if (!model)
  {
    return;
  }
  this->CopyStructure(model);
  this->GeometryMaps = model->GeometryMaps;
  this->PAFs = model->PAFs;
  this->Spectra = model->Spectra;
  this->GeometryScales = model->GeometryScales;
  this->PAFScales = model->PAFScales;
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkBTFModel::DeepCopy(vtkDataObject* src)
{
  auto* model = vtkBTFModel::SafeDownCast(src);
  if (model == this)
  {
    return;
  }
  this->Superclass::DeepCopy(src);
  if (!model)
  {
    return;
  }
  this->CopyStructure(model);
  this->GeometryMaps.clear();
  this->PAFs.clear();
  this->Spectra.clear();
  this->GeometryScales.clear();
  this->PAFScales.clear();
  for (int c = 0; c < model->GetNumberOfChannels(); ++c)
  {
    auto geometryScales = vtkSmartPointer<vtkDoubleArray>::New();
    geometryScales->DeepCopy(model->GeometryScales[c]);
    this->GeometryScales.push_back(geometryScales);
    auto pafScales = vtkSmartPointer<vtkDoubleArray>::New();
    pafScales->DeepCopy(model->PAFScales[c]);
    this->PAFScales.push_back(pafScales);
    auto maps = vtkSmartPointer<vtkFloatArray>::New();
    maps->DeepCopy(model->GeometryMaps[c]);
    this->GeometryMaps.push_back(maps);
    auto pafs = vtkSmartPointer<vtkFloatArray>::New();
    pafs->DeepCopy(model->PAFs[c]);
    this->PAFs.push_back(pafs);
    auto spectrum = vtkSmartPointer<vtkDoubleArray>::New();
    spectrum->DeepCopy(model->Spectra[c]);
    this->Spectra.push_back(spectrum);
  }
  this->Modified();
}

//------------------------------------------------------------------------------
unsigned long vtkBTFModel::GetActualMemorySize()
{
  unsigned long size = this->Superclass::GetActualMemorySize();
  for (int c = 0; c < this->GetNumberOfChannels(); ++c)
  {
    size += this->GeometryMaps[c]->GetActualMemorySize() + this->PAFs[c]->GetActualMemorySize() +
      this->Spectra[c]->GetActualMemorySize();
  }
  return size;
}

//------------------------------------------------------------------------------
vtkBTFModel* vtkBTFModel::GetData(vtkInformation* info)
{
  return info ? vtkBTFModel::SafeDownCast(info->Get(DATA_OBJECT())) : nullptr;
}

//------------------------------------------------------------------------------
vtkBTFModel* vtkBTFModel::GetData(vtkInformationVector* v, int i)
{
  return vtkBTFModel::GetData(v->GetInformationObject(i));
}

//------------------------------------------------------------------------------
void vtkBTFModel::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Texture: " << this->Width << " x " << this->Height << "\n";
  os << indent << "NumberOfImages: " << this->NumberOfImages << "\n";
  os << indent << "NumberOfTerms: " << this->NumberOfTerms << "\n";
  os << indent << "NumberOfChannels: " << this->GetNumberOfChannels() << "\n";
  os << indent << "ColorModel: " << this->ColorModel << "\n";
  os << indent << "LightCosineFactor: " << this->LightCosineFactor << "\n";
  os << indent << "Quantization: " << this->Quantization << "\n";
  os << indent << "Tiling: " << this->Tiling[0] << ", " << this->Tiling[1] << "\n";
}
