//! Plots (SVG and PNG) with a shipped font. Filled in by the plotting work.
