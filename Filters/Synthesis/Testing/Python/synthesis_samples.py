"""The sample of the surface synthesis tests: a 32 x 32, 4^4 weave ray
traced with 1 ray per texel, factorized, and its textons."""

import vtkbtf
from btftesting import small_factorization

SIZE = 32


def weave(terms, textons=12, exact=False):
    """(source, factorize, analysis), connected and not yet updated."""
    factorize = small_factorization("Weave", terms, size=SIZE, exact=exact)
    analysis = vtkbtf.vtkBTFTextonAnalysis()
    analysis.SetInputConnection(factorize.GetOutputPort())
    analysis.SetNumberOfTextons(textons)
    return factorize.GetInputAlgorithm(), factorize, analysis
