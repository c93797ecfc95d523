// The surface points and lights that `benches/shade.rs` and `examples/shade_cost.rs`
// both shade (included by both, so the instruction counts and the timings are of
// the same workload). Needs `DVec3`, `Vec3`, `Light` and `SurfacePoint` in scope.

const BATCH: usize = 1024;

/// A small deterministic generator (xorshift64*), so every run shades the same points.
struct Rng(u64);

impl Rng {
    fn next_f64(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11) as f64 / (1u64 << 53) as f64
    }

    fn unit(&mut self) -> DVec3 {
        let z = 2.0 * self.next_f64() - 1.0;
        let phi = std::f64::consts::TAU * self.next_f64();
        let r = (1.0 - z * z).max(0.0).sqrt();
        DVec3::new(r * phi.cos(), r * phi.sin(), z)
    }
}

/// Surface points whose normals lean towards +z (about two thirds lit by a light above).
fn points() -> Vec<SurfacePoint> {
    let mut rng = Rng(0x5eed_1975);
    (0..BATCH)
        .map(|_| {
            let normal = (rng.unit() + DVec3::new(0.0, 0.0, 0.6)).normalize();
            let to_viewer = (rng.unit() + DVec3::new(0.0, 0.0, 1.5)).normalize();
            let position = rng.unit() * 0.5;
            SurfacePoint {
                position: position.as_vec3(),
                normal: normal.as_vec3(),
                to_viewer: to_viewer.as_vec3(),
            }
        })
        .collect()
}

/// `count` lights: alternately point and directional, spread over the upper half.
fn lights(count: usize) -> Vec<Light> {
    let mut rng = Rng(0x0b11_2677);
    (0..count)
        .map(|i| {
            let dir = (rng.unit() + DVec3::new(0.0, 0.0, 1.2))
                .normalize()
                .as_vec3();
            let intensity = Vec3::splat(0.8 / count as f32);
            if i % 2 == 0 {
                Light::Point {
                    position: dir * 5.0,
                    intensity,
                }
            } else {
                Light::Directional {
                    to_light: dir,
                    intensity,
                }
            }
        })
        .collect()
}
