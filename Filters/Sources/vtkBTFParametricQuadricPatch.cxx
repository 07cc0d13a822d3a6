#include "vtkBTFParametricQuadricPatch.h"

#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkBTFParametricQuadricPatch);

//------------------------------------------------------------------------------
vtkBTFParametricQuadricPatch::vtkBTFParametricQuadricPatch()
{
  this->MinimumU = -1.0;
  this->MaximumU = 1.0;
  this->MinimumV = -1.0;
  this->MaximumV = 1.0;
  this->JoinU = 0;
  this->JoinV = 0;
  this->TwistU = 0;
  this->TwistV = 0;
  this->ClockwiseOrdering = 1;
  this->DerivativesAvailable = 1;
}

//------------------------------------------------------------------------------
void vtkBTFParametricQuadricPatch::Evaluate(double uvw[3], double Pt[3], double Duvw[9])
{
  const double u = uvw[0], v = uvw[1];
  Pt[0] = u;
  Pt[1] = v;
  Pt[2] = this->A * u * u + this->B * v * v;
  double* Du = Duvw;
  double* Dv = Duvw + 3;
  double* Dw = Duvw + 6;
  Du[0] = 1.0;
  Du[1] = 0.0;
  Du[2] = 2.0 * this->A * u;
  Dv[0] = 0.0;
  Dv[1] = 1.0;
  Dv[2] = 2.0 * this->B * v;
  Dw[0] = Dw[1] = Dw[2] = 0.0;
}

//------------------------------------------------------------------------------
double vtkBTFParametricQuadricPatch::EvaluateScalar(double*, double Pt[3], double*)
{
  return Pt[2];
}

//------------------------------------------------------------------------------
void vtkBTFParametricQuadricPatch::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "A: " << this->A << "\n";
  os << indent << "B: " << this->B << "\n";
}
