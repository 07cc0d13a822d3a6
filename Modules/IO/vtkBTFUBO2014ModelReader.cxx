#include "vtkBTFUBO2014ModelReader.h"

#include "vtkBTFModel.h"
#include "vtkBTFSample.h"
#include "vtkBTFUBO2014Reader.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

vtkStandardNewMacro(vtkBTFUBO2014ModelReader);

namespace
{
// UBO2014's YUV to RGB matrix (btflib's undecorrelate.m).
const double YUVToRGB[9] = { 1.0, 0.0, 1.13983, 1.0, -0.39465, -0.5806, 1.0, 2.03211, 0.0 };

void KeepMessage(vtkObject*, unsigned long, void* clientData, void* callData)
{
  if (callData)
  {
    *static_cast<std::string*>(clientData) = static_cast<const char*>(callData);
  }
}

int IntField(vtkFieldData* fd, const char* name, int fallback)
{
  vtkDataArray* array = fd->GetArray(name);
  return array && array->GetNumberOfTuples() > 0 ? static_cast<int>(array->GetComponent(0, 0))
                                                 : fallback;
}
}

//------------------------------------------------------------------------------
vtkBTFUBO2014ModelReader::vtkBTFUBO2014ModelReader()
{
  this->SetNumberOfInputPorts(0);
}

//------------------------------------------------------------------------------
vtkBTFUBO2014ModelReader::~vtkBTFUBO2014ModelReader()
{
  this->SetFileName(nullptr);
}

//------------------------------------------------------------------------------
int vtkBTFUBO2014ModelReader::CanReadFile(const char* name)
{
  vtkNew<vtkBTFUBO2014Reader> reader;
  return reader->CanReadFile(name);
}

//------------------------------------------------------------------------------
int vtkBTFUBO2014ModelReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkBTFModel* model = vtkBTFModel::GetData(outputVector);
  model->Initialize();

  // The stored factors: the file reader's port 1, which does not decode.
  vtkNew<vtkBTFUBO2014Reader> reader;
  reader->SetFileName(this->FileName);
  std::string message;
  vtkNew<vtkCallbackCommand> keep;
  keep->SetCallback(KeepMessage);
  keep->SetClientData(&message);
  reader->AddObserver(vtkCommand::ErrorEvent, keep);
  std::string pipelineMessage;
  vtkNew<vtkCallbackCommand> keepPipeline;
  keepPipeline->SetCallback(KeepMessage);
  keepPipeline->SetClientData(&pipelineMessage);
  reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, keepPipeline);
  if (!reader->GetExecutive()->Update(1))
  {
    vtkErrorMacro(<< (message.empty() ? "cannot read the file" : message));
    return 0;
  }
  vtkImageData* factors = reader->GetFactorsOutput();
  vtkFieldData* fd = factors->GetFieldData();
  const int channels = reader->GetNumberOfChannels();
  if (channels != 3)
  {
    vtkErrorMacro(<< "UBO2014 file '" << this->FileName << "': the model needs 3 colour channels, "
                  << "the file has " << channels);
    return 0;
  }
  // "!FMF..." (not "!DFMF...").
  const bool fmf = std::string(reader->GetSignature()).rfind("!FMF", 0) == 0;
  const int storedModel = IntField(fd, "ColorModel", 0);
  int colorModel = vtkBTFModel::RGB;
  if (fmf)
  {
    colorModel = IntField(fd, "DynamicRangeReduction", 0) ? vtkBTFModel::LogRGB : vtkBTFModel::RGB;
  }
  else if (storedModel == 11)
  {
    colorModel = vtkBTFModel::LogYUV;
  }
  else if (storedModel != 0)
  {
    vtkErrorMacro(<< "UBO2014 file '" << this->FileName << "': colour model " << storedModel
                  << " has no BTF model equivalent (0 and 11 do)");
    return 0;
  }

  int terms = 0;
  for (int c = 0; c < channels; ++c)
  {
    vtkDataArray* spatial =
      factors->GetPointData()->GetArray(("SpatialFactors" + std::to_string(c)).c_str());
    terms = std::max(terms, spatial ? spatial->GetNumberOfComponents() : 0);
  }
  const int width = reader->GetWidth(), height = reader->GetHeight();
  const vtkIdType images =
    static_cast<vtkIdType>(reader->GetNumberOfViews()) * reader->GetNumberOfLights();
  if (terms < 1 || !model->Allocate(width, height, images, terms, channels))
  {
    vtkErrorMacro(<< "UBO2014 file '" << this->FileName << "': cannot allocate a model of " << terms
                  << " terms");
    return 0;
  }
  // Double files hold values beyond float's range: each one is checked.
  auto copy = [&](vtkDataArray* from, vtkFloatArray* to, const std::string& what, int c)
  {
    for (vtkIdType t = 0; t < from->GetNumberOfTuples(); ++t)
    {
      for (int i = 0; i < from->GetNumberOfComponents(); ++i)
      {
        const double value = from->GetComponent(t, i);
        const float converted = static_cast<float>(value);
        if (!std::isfinite(converted))
        {
          std::ostringstream msg;
          msg << "UBO2014 file '" << this->FileName << "': " << what << " " << t << ", component "
              << i << " of channel " << c << " is " << value
              << ", beyond the range of the model's floats";
          vtkErrorMacro(<< msg.str());
          return false;
        }
        to->SetTypedComponent(t, i, converted);
      }
    }
    return true;
  };
  for (int c = 0; c < channels; ++c)
  {
    const std::string suffix = std::to_string(c);
    vtkDataArray* spatial = factors->GetPointData()->GetArray(("SpatialFactors" + suffix).c_str());
    vtkDataArray* angular = fd->GetArray(("AngularFactors" + suffix).c_str());
    vtkDataArray* singular = fd->GetArray(("SingularValues" + suffix).c_str());
    if (!copy(spatial, model->GetGeometryMaps(c), "S*V^T at texel", c) ||
      !copy(angular, model->GetPAFs(c), "U at image", c))
    {
      model->Initialize();
      return 0;
    }
    vtkDoubleArray* spectrum = model->GetSpectrum(c);
    for (vtkIdType i = 0; singular && i < singular->GetNumberOfTuples(); ++i)
    {
      spectrum->InsertNextValue(singular->GetComponent(i, 0));
    }
  }
  model->SetColorModel(colorModel);
  if (colorModel == vtkBTFModel::LogYUV)
  {
    double inverse[3][3], forward[3][3];
    for (int i = 0; i < 9; ++i)
    {
      inverse[i / 3][i % 3] = YUVToRGB[i];
    }
    vtkMath::Invert3x3(inverse, forward);
    model->SetColorTransform(&forward[0][0]);
  }
  model->SetLightCosineFactor(IntField(fd, "CosineFlag", 0) == 0);
  for (const char* name : { vtkBTFSample::VIEW_DIRECTIONS(), vtkBTFSample::LIGHT_DIRECTIONS() })
  {
    model->GetFieldData()->AddArray(fd->GetAbstractArray(name));
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkBTFUBO2014ModelReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
}
