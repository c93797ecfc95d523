//! phong-study (placeholder)
