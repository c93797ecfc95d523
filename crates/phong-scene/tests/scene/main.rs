//! The integration tests of phong-scene, one binary (one link) with a module per topic.

mod adaptive;
mod edges;
mod errors;
mod round_trip;
