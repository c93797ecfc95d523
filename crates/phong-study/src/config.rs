//! What the study measures: the axes of the candidate matrix and how they are crossed.

use phong_lighting::SpecularPower;
use phong_raster::Shading;

/// A tessellated unit sphere, by generator and resolution.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum MeshSpec {
    /// `phong_raster::icosphere(level)`: 20·4^level triangles.
    Icosphere {
        /// Subdivision level (0 is the icosahedron).
        level: u32,
    },
    /// `phong_raster::uv_sphere(rings, 2·rings)`: latitude–longitude sphere
    /// with twice as many segments as rings, so that its quads are about square
    /// at the equator.
    UvSphere {
        /// Number of rings (latitude bands).
        rings: u32,
    },
}

impl MeshSpec {
    /// Short name of the generator family: `"ico"` or `"uv"`.
    pub fn family(self) -> &'static str {
        match self {
            Self::Icosphere { .. } => "ico",
            Self::UvSphere { .. } => "uv",
        }
    }

    /// A label such as `ico3` or `uv16` (rings), used in tables and the CSV.
    pub fn label(self) -> String {
        match self {
            Self::Icosphere { level } => format!("ico{level}"),
            Self::UvSphere { rings } => format!("uv{rings}"),
        }
    }

    /// The spec of a [`MeshSpec::label`] (`icoL` or `uvR`), or `None`.
    ///
    /// ```
    /// use phong_study::MeshSpec;
    /// assert_eq!(MeshSpec::from_label("ico3"), Some(MeshSpec::Icosphere { level: 3 }));
    /// assert_eq!(MeshSpec::from_label("uv16"), Some(MeshSpec::UvSphere { rings: 16 }));
    /// assert_eq!(MeshSpec::from_label("cube"), None);
    /// ```
    pub fn from_label(label: &str) -> Option<MeshSpec> {
        if let Some(level) = label.strip_prefix("ico") {
            level.parse().ok().map(|level| Self::Icosphere { level })
        } else {
            let rings = label.strip_prefix("uv")?;
            rings.parse().ok().map(|rings| Self::UvSphere { rings })
        }
    }

    /// The mesh: `icosphere(level)` or `uv_sphere(rings, 2·rings)`.
    pub fn build(self) -> phong_raster::Mesh {
        match self {
            Self::Icosphere { level } => phong_raster::icosphere(level),
            Self::UvSphere { rings } => phong_raster::uv_sphere(rings, 2 * rings),
        }
    }
}

/// One point of the candidate matrix: what is rendered and compared with the truth.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Candidate {
    /// Tessellation of the sphere.
    pub mesh: MeshSpec,
    /// Where lighting is evaluated.
    pub shading: Shading,
    /// Phong exponent `n`.
    pub shininess: f32,
    /// How `x^n` is evaluated by the rasterizer (the truth always uses the exact power in f64).
    pub power: SpecularPower,
}

/// The study's parameters.
///
/// The candidates are *not* the full cross product of every axis; they are
/// two sweeps, each answering one question (see [`StudyConfig::candidates`]):
///
/// ```text
/// convergence sweep:  shadings × (icosphere levels ∪ UV rings) × shininess,  power = Powf
/// power sweep:        power_shadings × power_meshes × shininess × powers
/// ```
///
/// The power option only changes how `x^n` is evaluated, whose error does not
/// depend on the tessellation, so sweeping it over two meshes (coarse and fine)
/// is enough; crossing it with every tessellation would multiply the run time
/// by four and repeat the same numbers.
#[derive(Clone, Debug, PartialEq)]
pub struct StudyConfig {
    /// Image width in pixels. Full: 512. Quick: 256.
    pub width: u32,
    /// Image height in pixels. Full: 512. Quick: 256.
    pub height: u32,
    /// Shading techniques of the convergence sweep. Both modes: all four.
    pub shadings: Vec<Shading>,
    /// Icosphere subdivision levels. Full: 0..=7 (20 to 327,680 triangles). Quick: 0..=5.
    pub icosphere_levels: Vec<u32>,
    /// UV-sphere ring counts (segments = 2·rings). Full: 3 to 256 (about 24 to 260,000
    /// triangles). Quick: 4, 8, 16, 32.
    pub uv_rings: Vec<u32>,
    /// Phong exponents: the lecture's 5, 10 and 500 and a mid value, 50. Quick: 10 and 500.
    pub shininess: Vec<f32>,
    /// Specular power options of the power sweep. Both modes: all four.
    pub powers: Vec<SpecularPower>,
    /// Techniques of the power sweep. Both modes: Gouraud and Phong.
    pub power_shadings: Vec<Shading>,
    /// Meshes of the power sweep. Full: icospheres of level 3 and 6 (1,280 and 81,920
    /// triangles). Quick: level 3.
    pub power_meshes: Vec<MeshSpec>,
    /// Timed renders per candidate after the warm-up round; the median is reported.
    /// Full: 15. Quick: 3.
    pub repeats: u32,
    /// Render threads (`RenderOptions::threads`). Both modes: `Some(1)`, because one
    /// thread is what a shared machine times most stably, and the ratios between
    /// techniques are what the study reports.
    pub threads: Option<usize>,
    /// Convergence orders are fitted over meshes with at least this many triangles
    /// (the coarsest meshes are not yet in the asymptotic regime). Full: 300. Quick: 300.
    pub fit_min_triangles: u32,
    /// A second fit uses only the meshes with at least this many triangles, where
    /// even the n = 500 highlight spans several triangles (the asymptotic regime).
    /// Full: 20,000. Quick: 5,000.
    pub fine_fit_min_triangles: u32,
}

impl StudyConfig {
    /// The configuration for the published numbers (512×512, 4 exponents, up to
    /// 327,680 triangles, 400 candidates, 15 timed repeats); about five minutes
    /// in a release build on a 2-core machine.
    pub fn full() -> Self {
        Self {
            width: 512,
            height: 512,
            shadings: all_shadings(),
            icosphere_levels: (0..=7).collect(),
            uv_rings: vec![3, 4, 6, 8, 11, 16, 23, 32, 45, 64, 91, 128, 181, 256],
            shininess: vec![5.0, 10.0, 50.0, 500.0],
            powers: all_powers(),
            power_shadings: vec![Shading::Gouraud, Shading::Phong],
            power_meshes: vec![
                MeshSpec::Icosphere { level: 3 },
                MeshSpec::Icosphere { level: 6 },
            ],
            repeats: 15,
            threads: Some(1),
            fit_min_triangles: 300,
            fine_fit_min_triangles: 20_000,
        }
    }

    /// A configuration that CI can afford (256×256, exponents 10 and 500, up to
    /// 20,480 triangles, 3 timed repeats): seconds in an optimised build.
    pub fn quick() -> Self {
        Self {
            width: 256,
            height: 256,
            shadings: all_shadings(),
            icosphere_levels: (0..=5).collect(),
            uv_rings: vec![4, 8, 16, 32],
            shininess: vec![10.0, 500.0],
            powers: all_powers(),
            power_shadings: vec![Shading::Gouraud, Shading::Phong],
            power_meshes: vec![MeshSpec::Icosphere { level: 3 }],
            repeats: 3,
            threads: Some(1),
            fit_min_triangles: 300,
            fine_fit_min_triangles: 5_000,
        }
    }

    /// Every candidate, without duplicates, in a fixed order: the convergence sweep
    /// (exact power) first, then the power sweep's entries that it does not already hold.
    pub fn candidates(&self) -> Vec<Candidate> {
        let mut out: Vec<Candidate> = Vec::new();
        let meshes: Vec<MeshSpec> = self
            .icosphere_levels
            .iter()
            .map(|&level| MeshSpec::Icosphere { level })
            .chain(
                self.uv_rings
                    .iter()
                    .map(|&rings| MeshSpec::UvSphere { rings }),
            )
            .collect();
        let mut push = |c: Candidate| {
            if !out.contains(&c) {
                out.push(c);
            }
        };
        for &shininess in &self.shininess {
            for &mesh in &meshes {
                for &shading in &self.shadings {
                    push(Candidate {
                        mesh,
                        shading,
                        shininess,
                        power: SpecularPower::Powf,
                    });
                }
            }
        }
        for &shininess in &self.shininess {
            for &mesh in &self.power_meshes {
                for &shading in &self.power_shadings {
                    for &power in &self.powers {
                        push(Candidate {
                            mesh,
                            shading,
                            shininess,
                            power,
                        });
                    }
                }
            }
        }
        out
    }

    /// Checks the parameters: a non-empty image of at most 4096×4096 pixels, at least
    /// one candidate, finite non-negative exponents, icosphere levels ≤ 8, 2 ≤ rings ≤ 1024,
    /// at least one repeat, `threads` not `Some(0)`.
    ///
    /// # Errors
    /// [`crate::StudyError::InvalidConfig`] naming the first parameter out of range.
    pub fn validate(&self) -> Result<(), crate::StudyError> {
        let bad = |what: &str| Err(crate::StudyError::InvalidConfig(what.to_owned()));
        if self.width == 0 || self.height == 0 || self.width > 4096 || self.height > 4096 {
            return bad("width and height must be in 1..=4096");
        }
        if self.shininess.iter().any(|n| !n.is_finite() || *n < 0.0) {
            return bad("shininess values must be finite and >= 0");
        }
        if self.icosphere_levels.iter().any(|&l| l > 8) {
            return bad("icosphere levels must be <= 8");
        }
        let bad_rings = |r: u32| !(2..=1024).contains(&r);
        if self.uv_rings.iter().copied().any(bad_rings)
            || self.power_meshes.iter().any(|m| match *m {
                MeshSpec::UvSphere { rings } => bad_rings(rings),
                MeshSpec::Icosphere { level } => level > 8,
            })
        {
            return bad("UV rings must be in 2..=1024 and icosphere levels <= 8");
        }
        if self.repeats == 0 {
            return bad("repeats must be >= 1");
        }
        if self.threads == Some(0) {
            return bad("threads must be None (all cores) or Some(n >= 1)");
        }
        if self.candidates().is_empty() {
            return bad("the configuration has no candidate");
        }
        Ok(())
    }
}

/// The budgets (8-bit steps) at which adaptive shading is measured.
pub const ADAPTIVE_BUDGETS: [f64; 4] = [0.25, 0.5, 1.0, 2.0];

/// The techniques of the study: the lecture's four in its order, then
/// adaptive shading at each of [`ADAPTIVE_BUDGETS`].
fn all_shadings() -> Vec<Shading> {
    let mut s = vec![
        Shading::Flat,
        Shading::Gouraud,
        Shading::Phong,
        Shading::PhongSlerp,
    ];
    s.extend(
        ADAPTIVE_BUDGETS
            .iter()
            .filter_map(|&b| phong_raster::Budget::new(b).map(Shading::Adaptive)),
    );
    s
}

/// The four specular power options, the reference first.
fn all_powers() -> Vec<SpecularPower> {
    vec![
        SpecularPower::Powf,
        SpecularPower::Integer,
        SpecularPower::Fast,
        SpecularPower::Schlick,
    ]
}

/// Name of a shading technique, as written in tables, the CSV and plot legends.
pub fn shading_name(shading: Shading) -> &'static str {
    match shading {
        // The study's budgets are told apart.
        Shading::Adaptive(b) => match b.lsb() {
            0.25 => "adaptive-0.25",
            0.5 => "adaptive-0.5",
            1.0 => "adaptive-1",
            2.0 => "adaptive-2",
            _ => "adaptive",
        },
        // The scene format's name, so a new technique needs no entry here.
        other => other.name(),
    }
}

/// Name of a specular power option, as written in tables and the CSV.
pub fn power_name(power: SpecularPower) -> &'static str {
    match power {
        SpecularPower::Powf => "powf",
        SpecularPower::Integer => "integer",
        SpecularPower::Fast => "fast",
        SpecularPower::Schlick => "schlick",
        _ => "other",
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    proptest::proptest! {
        /// `from_label` inverts `label`, and `build` makes the generator's mesh.
        #[test]
        fn labels_round_trip(level in 0u32..5, rings in 2u32..40) {
            for spec in [MeshSpec::Icosphere { level }, MeshSpec::UvSphere { rings }] {
                proptest::prop_assert_eq!(MeshSpec::from_label(&spec.label()), Some(spec));
            }
            let ico = MeshSpec::Icosphere { level }.build();
            proptest::prop_assert_eq!(ico.triangles.len(), 20 * 4usize.pow(level));
            let uv = MeshSpec::UvSphere { rings }.build();
            proptest::prop_assert_eq!(uv.triangles.len(), phong_raster::uv_sphere(rings, 2 * rings).triangles.len());
        }

        /// Anything that is not `ico` or `uv` followed by a count is refused.
        #[test]
        fn other_labels_are_refused(label in "[a-z]{0,4}[0-9]{0,3}") {
            let parsed = MeshSpec::from_label(&label);
            let well_formed = ["ico", "uv"].iter().any(|p| {
                label.strip_prefix(p).is_some_and(|n| !n.is_empty() && n.parse::<u32>().is_ok())
            });
            proptest::prop_assert_eq!(parsed.is_some(), well_formed);
        }
    }

    #[test]
    fn candidates_are_unique_and_cover_both_sweeps() {
        for config in [StudyConfig::quick(), StudyConfig::full()] {
            let c = config.candidates();
            for (i, a) in c.iter().enumerate() {
                assert!(!c[i + 1..].contains(a), "duplicate candidate {a:?}");
            }
            let meshes = config.icosphere_levels.len() + config.uv_rings.len();
            let convergence = config.shadings.len() * meshes * config.shininess.len();
            // The power sweep adds every non-Powf option (Powf is already in the
            // convergence sweep because its meshes are icospheres of listed levels).
            let power = config.power_shadings.len()
                * config.power_meshes.len()
                * config.shininess.len()
                * (config.powers.len() - 1);
            assert_eq!(c.len(), convergence + power, "candidate count");
            assert!(config.validate().is_ok(), "preset must validate");
        }
    }

    proptest::proptest! {
        #[test]
        fn candidate_count_follows_the_design(
            levels in proptest::collection::btree_set(0u32..6, 0..4),
            rings in proptest::collection::btree_set(2u32..40, 0..4),
            shininess in proptest::collection::btree_set(1u32..600, 1..3),
            n_shadings in 0usize..=4,
        ) {
            let mut c = StudyConfig::quick();
            c.icosphere_levels = levels.into_iter().collect();
            c.uv_rings = rings.into_iter().collect();
            c.shininess = shininess.into_iter().map(|n| n as f32).collect();
            c.shadings = all_shadings()[..n_shadings].to_vec();
            // The power sweep's mesh is ico3; its Powf entries are already in the
            // convergence sweep only if ico3 is listed and the technique is swept.
            let meshes = c.icosphere_levels.len() + c.uv_rings.len();
            let convergence = c.shadings.len() * meshes * c.shininess.len();
            let overlap = if c.icosphere_levels.contains(&3) {
                c.power_shadings.iter().filter(|s| c.shadings.contains(s)).count()
            } else {
                0
            };
            let power = c.power_shadings.len() * c.shininess.len() * c.powers.len()
                - overlap * c.shininess.len();
            let cands = c.candidates();
            proptest::prop_assert_eq!(cands.len(), convergence + power);
            for (i, a) in cands.iter().enumerate() {
                proptest::prop_assert!(!cands[i + 1..].contains(a), "duplicate {:?}", a);
            }
        }
    }

    #[test]
    fn validate_rejects_bad_parameters() {
        let mut c = StudyConfig::quick();
        c.width = 0;
        assert!(c.validate().is_err(), "zero width");
        let mut c = StudyConfig::quick();
        c.shininess.push(f32::NAN);
        assert!(c.validate().is_err(), "NaN shininess");
        let mut c = StudyConfig::quick();
        c.repeats = 0;
        assert!(c.validate().is_err(), "zero repeats");
        let mut c = StudyConfig::quick();
        c.threads = Some(0);
        assert!(c.validate().is_err(), "zero threads");
        let mut c = StudyConfig::quick();
        c.uv_rings.push(1);
        assert!(c.validate().is_err(), "one ring");
        let mut c = StudyConfig::quick();
        c.shadings.clear();
        c.power_shadings.clear();
        assert!(c.validate().is_err(), "no candidate");
    }
}
