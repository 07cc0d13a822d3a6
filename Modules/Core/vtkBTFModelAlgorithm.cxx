#include "vtkBTFModelAlgorithm.h"

#include "vtkBTFModel.h"
#include "vtkCompositeDataPipeline.h"
#include "vtkDataObjectTypes.h"
#include "vtkInformation.h"
#include "vtkInformationIntegerKey.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"

#include <algorithm>
#include <cstring>

vtkInformationKeyMacro(vtkBTFModelAlgorithm, REQUESTED_TERMS, Integer);
vtkInformationKeyMacro(vtkBTFModelAlgorithm, DATA_TERMS, Integer);

namespace
{
// The terms a consumer asks of an output in this update; VTK_INT_MAX if none.
int RequestedTerms(vtkInformation* outInfo)
{
  return outInfo->Has(vtkBTFModelAlgorithm::REQUESTED_TERMS())
    ? outInfo->Get(vtkBTFModelAlgorithm::REQUESTED_TERMS())
    : VTK_INT_MAX;
}

// VTK's default executive, plus the terms requests of vtkBTFModelAlgorithm:
// an output re-executes when the algorithm's answer to its request differs
// from the DATA_TERMS its model records, the answer is recorded after each
// execution, and a request is removed from the output's information when the
// update that carried it ends (the data pass from that port, or Update()
// when no data pass was needed).
class vtkBTFModelExecutive : public vtkCompositeDataPipeline
{
public:
  static vtkBTFModelExecutive* New();
  vtkTypeMacro(vtkBTFModelExecutive, vtkCompositeDataPipeline);

  vtkTypeBool ProcessRequest(vtkInformation* request, vtkInformationVector** inInfoVec,
    vtkInformationVector* outInfoVec) override
  {
    const vtkTypeBool result = this->Superclass::ProcessRequest(request, inInfoVec, outInfoVec);
    if (request->Has(REQUEST_DATA()))
    {
      this->EndRequests(request->Has(FROM_OUTPUT_PORT()) ? request->Get(FROM_OUTPUT_PORT()) : -1);
    }
    return result;
  }

  vtkTypeBool Update(int port, vtkInformationVector* requests) override
  {
    const vtkTypeBool result = this->Superclass::Update(port, requests);
    this->EndRequests(port);
    return result;
  }

protected:
  vtkBTFModelExecutive() = default;
  ~vtkBTFModelExecutive() override = default;

  int NeedToExecuteData(
    int port, vtkInformationVector** inInfoVec, vtkInformationVector* outInfoVec) override
  {
    if (this->Superclass::NeedToExecuteData(port, inInfoVec, outInfoVec))
    {
      return 1;
    }
    auto* algorithm = vtkBTFModelAlgorithm::SafeDownCast(this->GetAlgorithm());
    const int ports = outInfoVec->GetNumberOfInformationObjects();
    for (int i = std::max(port, 0); algorithm && i < (port < 0 ? ports : port + 1); ++i)
    {
      vtkInformation* outInfo = outInfoVec->GetInformationObject(i);
      vtkDataObject* data = outInfo->Get(vtkDataObject::DATA_OBJECT());
      vtkInformation* dataInfo = data ? data->GetInformation() : nullptr;
      if (!dataInfo || !dataInfo->Has(vtkBTFModelAlgorithm::DATA_TERMS()) ||
        dataInfo->Get(vtkBTFModelAlgorithm::DATA_TERMS()) !=
          algorithm->TermsForRequest(RequestedTerms(outInfo)))
      {
        return 1;
      }
    }
    return 0;
  }

  void ExecuteDataEnd(vtkInformation* request, vtkInformationVector** inInfoVec,
    vtkInformationVector* outInfoVec) override
  {
    this->Superclass::ExecuteDataEnd(request, inInfoVec, outInfoVec);
    auto* algorithm = vtkBTFModelAlgorithm::SafeDownCast(this->GetAlgorithm());
    for (int i = 0; algorithm && i < outInfoVec->GetNumberOfInformationObjects(); ++i)
    {
      vtkInformation* outInfo = outInfoVec->GetInformationObject(i);
      if (vtkDataObject* data = outInfo->Get(vtkDataObject::DATA_OBJECT()))
      {
        data->GetInformation()->Set(
          vtkBTFModelAlgorithm::DATA_TERMS(), algorithm->TermsForRequest(RequestedTerms(outInfo)));
      }
    }
  }

private:
  // Remove the request of output port `port` (every port if -1).
  void EndRequests(int port)
  {
    vtkInformationVector* outInfoVec = this->GetOutputInformation();
    const int ports = outInfoVec->GetNumberOfInformationObjects();
    for (int i = std::max(port, 0); i < (port < 0 ? ports : std::min(port + 1, ports)); ++i)
    {
      outInfoVec->GetInformationObject(i)->Remove(vtkBTFModelAlgorithm::REQUESTED_TERMS());
    }
  }

  vtkBTFModelExecutive(const vtkBTFModelExecutive&) = delete;
  void operator=(const vtkBTFModelExecutive&) = delete;
};
vtkStandardNewMacro(vtkBTFModelExecutive);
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
vtkExecutive* vtkBTFModelAlgorithm::CreateDefaultExecutive()
{
  return vtkBTFModelExecutive::New();
}

//------------------------------------------------------------------------------
int vtkBTFModelAlgorithm::TermsForRequest(int requested)
{
  for (int port = 0; port < this->GetNumberOfInputPorts(); ++port)
  {
    for (int i = 0; i < this->GetNumberOfInputConnections(port); ++i)
    {
      if (auto* producer = vtkBTFModelAlgorithm::SafeDownCast(this->GetInputAlgorithm(port, i)))
      {
        return producer->TermsForRequest(requested);
      }
    }
  }
  return 0;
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
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  int port = request->Has(vtkExecutive::FROM_OUTPUT_PORT())
    ? request->Get(vtkExecutive::FROM_OUTPUT_PORT())
    : 0;
  port = std::max(port, 0);
  vtkInformation* outInfo = port < outputVector->GetNumberOfInformationObjects()
    ? outputVector->GetInformationObject(port)
    : nullptr;
  for (int p = 0; p < this->GetNumberOfInputPorts(); ++p)
  {
    for (int i = 0; i < inputVector[p]->GetNumberOfInformationObjects(); ++i)
    {
      if (!vtkBTFModelAlgorithm::SafeDownCast(this->GetInputAlgorithm(p, i)))
      {
        continue;
      }
      vtkInformation* inInfo = inputVector[p]->GetInformationObject(i);
      if (outInfo && outInfo->Has(REQUESTED_TERMS()))
      {
        inInfo->CopyEntry(outInfo, REQUESTED_TERMS());
      }
      else
      {
        inInfo->Remove(REQUESTED_TERMS());
      }
    }
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkBTFModelAlgorithm::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
