//! phong-raster (placeholder)
