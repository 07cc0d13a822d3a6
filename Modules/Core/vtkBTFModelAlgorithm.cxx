#include "vtkBTFModelAlgorithm.h"

#include "vtkBTFModel.h"
#include "vtkDataObjectTypes.h"
#include "vtkDemandDrivenPipeline.h"
#include "vtkInformation.h"
#include "vtkInformationIntegerKey.h"
#include "vtkInformationIntegerRequestKey.h"
#include "vtkInformationVector.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <cstring>

vtkInformationKeyMacro(vtkBTFModelAlgorithm, DATA_TERMS, Integer);

namespace
{
// A request key whose value, after execution, is stored under DATA_TERMS in
// the output's information, so that the pipeline re-executes only when a
// consumer asks for a different number of terms.
class vtkBTFTermsRequestKey : public vtkInformationIntegerRequestKey
{
public:
  vtkBTFTermsRequestKey(const char* name, const char* location)
    : vtkInformationIntegerRequestKey(name, location)
  {
    this->DataKey = vtkBTFModelAlgorithm::DATA_TERMS();
  }
};
}

//------------------------------------------------------------------------------
vtkInformationIntegerRequestKey* vtkBTFModelAlgorithm::REQUESTED_TERMS()
{
  static vtkInformationIntegerRequestKey* key =
    new vtkBTFTermsRequestKey("REQUESTED_TERMS", "vtkBTFModelAlgorithm");
  return key;
}

//------------------------------------------------------------------------------
vtkBTFModelAlgorithm::vtkBTFModelAlgorithm()
{
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(1);
}

//------------------------------------------------------------------------------
vtkBTFModelAlgorithm::~vtkBTFModelAlgorithm() = default;

//------------------------------------------------------------------------------
vtkBTFModel* vtkBTFModelAlgorithm::GetOutput()
{
  return this->GetOutput(0);
}

//------------------------------------------------------------------------------
vtkBTFModel* vtkBTFModelAlgorithm::GetOutput(int port)
{
  return vtkBTFModel::SafeDownCast(this->GetOutputDataObject(port));
}

//------------------------------------------------------------------------------
void vtkBTFModelAlgorithm::SetInputData(vtkDataObject* input)
{
  this->SetInputDataObject(0, input);
}

//------------------------------------------------------------------------------
int vtkBTFModelAlgorithm::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkBTFModel");
  return 1;
}

//------------------------------------------------------------------------------
int vtkBTFModelAlgorithm::FillOutputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkBTFModel");
  return 1;
}

//------------------------------------------------------------------------------
vtkTypeBool vtkBTFModelAlgorithm::ProcessRequest(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (request->Has(vtkDemandDrivenPipeline::REQUEST_DATA_OBJECT()))
  {
    return this->RequestDataObject(request, inputVector, outputVector);
  }
  if (request->Has(vtkDemandDrivenPipeline::REQUEST_INFORMATION()))
  {
    return this->RequestInformation(request, inputVector, outputVector);
  }
  if (request->Has(vtkStreamingDemandDrivenPipeline::REQUEST_UPDATE_EXTENT()))
  {
    return this->RequestUpdateExtent(request, inputVector, outputVector);
  }
  if (request->Has(vtkDemandDrivenPipeline::REQUEST_DATA()))
  {
    return this->RequestData(request, inputVector, outputVector);
  }
  return this->Superclass::ProcessRequest(request, inputVector, outputVector);
}

//------------------------------------------------------------------------------
int vtkBTFModelAlgorithm::RequestDataObject(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  for (int port = 0; port < this->GetNumberOfOutputPorts(); ++port)
  {
    vtkInformation* portInfo = this->GetOutputPortInformation(port);
    const char* type = portInfo->Get(vtkDataObject::DATA_TYPE_NAME());
    vtkInformation* outInfo = outputVector->GetInformationObject(port);
    vtkDataObject* existing = outInfo->Get(vtkDataObject::DATA_OBJECT());
    if (!type || (existing && existing->IsA(type)))
    {
      continue;
    }
    vtkDataObject* created = std::strcmp(type, "vtkBTFModel") == 0
      ? vtkBTFModel::New()
      : vtkDataObjectTypes::NewDataObject(type);
    if (!created)
    {
      vtkErrorMacro(<< "cannot create an output of type " << type);
      return 0;
    }
    outInfo->Set(vtkDataObject::DATA_OBJECT(), created);
    created->Delete();
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkBTFModelAlgorithm::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector*)
{
  return 1;
}

//------------------------------------------------------------------------------
int vtkBTFModelAlgorithm::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector**, vtkInformationVector*)
{
  return 1;
}

//------------------------------------------------------------------------------
void vtkBTFModelAlgorithm::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
