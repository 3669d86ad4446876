"""Gaussian mixtures of the babble core (`babble::gmm`): batch EM with scikit-learn's
conventions (`fit_em`), log-densities, conditioning (Gaussian mixture regression, as
gmr), marginals and sampling, on NumPy arrays."""
from ._babble import Gmm, fit_em

__all__ = ["Gmm", "fit_em"]
