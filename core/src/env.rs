//! Environments f : M → S (Section V).
