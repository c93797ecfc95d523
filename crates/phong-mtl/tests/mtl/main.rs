//! The integration tests of phong-mtl, one binary (one link) with a module per topic.

mod common;
mod mtl_cases;
mod mtl_defaults;
mod obj_cases;
mod properties;
mod shared_data;
mod tobj_oracle;
