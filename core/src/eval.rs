//! Evaluation and displays (Figs. 2, 4, 5).

pub mod raster;
