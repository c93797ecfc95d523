//! phong-lighting (placeholder)
