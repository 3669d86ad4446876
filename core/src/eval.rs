//! Evaluation and displays (Figs. 2, 4, 5).
