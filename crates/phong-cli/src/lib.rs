//! phong-cli (placeholder)
