//! The integration tests of phong-cli, one binary (one link) with a module per topic.

mod cli;
mod common;
mod diff;
mod edges;
mod harness;
mod outputs;
