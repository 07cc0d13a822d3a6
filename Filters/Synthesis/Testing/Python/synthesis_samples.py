"""The sample of the surface synthesis tests: a 32 x 32, 4^4 weave ray
traced with 1 ray per texel, factorized, and its textons."""

import vtkbtf

SIZE = 32


def weave(terms, textons=12, exact=False):
    """(source, factorize, analysis), connected and not yet updated."""
    source = vtkbtf.vtkBTFHeightFieldSource()
    source.SetPatternToWeave()
    source.SetTextureSize(SIZE, SIZE)
    source.SetAngularResolution(4, 4, 4, 4)
    source.SetRaysPerTexel(1)
    factorize = vtkbtf.vtkBTFFactorize()
    factorize.SetInputConnection(source.GetOutputPort())
    if exact:
        factorize.SetMethod(vtkbtf.vtkBTFFactorize.Exact)
    factorize.SetNumberOfTerms(terms)
    analysis = vtkbtf.vtkBTFTextonAnalysis()
    analysis.SetInputConnection(factorize.GetOutputPort())
    analysis.SetNumberOfTextons(textons)
    return source, factorize, analysis
