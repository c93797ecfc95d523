//! Flat, Gouraud and Phong shading in a watertight, parallel, fixed-point
//! software rasterizer.
//!
//! (Crate docs are written with the pipeline; see `ARCHITECTURE.md`.)

mod scene;
pub use scene::{Camera, MaterialRun, Mesh, Scene};
