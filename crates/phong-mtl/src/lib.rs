//! phong-mtl (placeholder)
