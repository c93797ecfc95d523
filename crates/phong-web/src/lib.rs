//! The interactive page: the real `phong-raster` compiled to
//! `wasm32-unknown-unknown`, drawing into a `<canvas>` through `ImageData`
//! (no WebGL, so the page shows the library's own pixels).
//!
//! [`App`] is the page's state, in safe Rust and tested natively; the
//! [`exports`] module is the thin `extern "C"` surface the page's JavaScript
//! (`web/phong.js`) calls. Build and serve with `scripts/web-build.sh` and
//! `scripts/web-serve.sh`; `scripts/web-test.sh` checks the page in headless
//! Chromium against `phong render`.
//!
//! The crate depends on `phong-raster` without its default features: no
//! rayon (a page has one thread) and no clock (`std::time::Instant::now`
//! panics on this target); the page times each frame with
//! `performance.now()` around the call.

mod app;
pub mod exports;

pub use app::{
    App, MAX_CANVAS_SIDE, MAX_ICOSPHERE_LEVEL, MODELS, MeshChoice, Model, PANELS, read_embedded,
};
