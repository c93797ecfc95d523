//! The integration tests of phong-math, one binary (one link) with a module per topic.

mod common;
mod creases;
mod interpolate;
mod normalize;
mod reflect_angle;
mod triangle_normal;
mod vertex_normals;
