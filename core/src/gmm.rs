//! Gaussian mixtures (Section IV of the paper).
