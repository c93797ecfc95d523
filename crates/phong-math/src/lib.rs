//! phong-math (placeholder)
