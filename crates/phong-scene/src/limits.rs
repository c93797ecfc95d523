//! The limits a scene file is checked against.

/// At most this many triangles from one icosphere (level 10 has 20 971 520).
///
/// Bigger spheres would take gigabytes before the first pixel; the llvmpipe harness has no
/// limit, but nobody can render such a scene there either.
pub const MAX_GENERATED_TRIANGLES: u64 = 1 << 25;

/// Most latitude bands of a `uv-sphere` (the generator's limit).
pub const MAX_UV_RINGS: u32 = 2048;
/// Most vertices per ring of a `uv-sphere` (the generator's limit).
pub const MAX_UV_SEGMENTS: u32 = 4096;

/// The llvmpipe harness draws at most this many lights (`GL_MAX_LIGHTS`); this renderer
/// takes any number and only warns above it.
pub const HARNESS_MAX_LIGHTS: usize = 8;
