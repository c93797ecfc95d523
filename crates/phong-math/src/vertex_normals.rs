//! `vertex_normals`: per-vertex normals from the faces around each vertex.

use alloc::vec;
use alloc::vec::Vec;

use glam::DVec3;

use crate::error::{IndexError, check_indices};
use crate::real::{Real, Wide};
use crate::wide::{self, Edges};

/// How the faces around a vertex are weighted when their normals are summed.
///
/// Every weighting sums `wᵢ·n̂ᵢ` over the faces `i` that use the vertex and
/// normalises the sum; they differ in `wᵢ`:
///
/// ```text
/// Uniform   wᵢ = 1                                  (the lecture)
/// Area      wᵢ = |Nᵢ| = 2·areaᵢ
/// Angle     wᵢ = αᵢ, the face's angle at the vertex
/// Max       wᵢ = sin αᵢ / (|e₁||e₂|),  e₁, e₂ the face's edges at the vertex
/// ```
///
/// Shared by the `f32` and `f64` functions. `#[non_exhaustive]`: weightings
/// will be added, so a `match` outside this crate needs a wildcard arm.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "kebab-case"))]
#[non_exhaustive]
pub enum NormalWeighting {
    /// The lecture's `N = N̂1 + N̂2 + … + N̂n`: every face counts the same.
    /// Depends on the triangulation (a quad split in two counts twice).
    #[default]
    Uniform,
    /// Face area: large faces dominate. Fast, but a long sliver drags the
    /// normal of its small neighbours.
    Area,
    /// The face's interior angle at the vertex. Independent of how a planar
    /// region is triangulated (the cube corner gets `−(1,1,1)/√3` however
    /// each side is split). Source: G. Thürmer, C. A. Wüthrich, "Computing
    /// vertex normals from polygonal facets", Journal of Graphics Tools
    /// 3(1), 1998, 43–46.
    Angle,
    /// `sin α / (|e₁||e₂|)`, equivalently `(e₁ × e₂)/(|e₁|²|e₂|²)`: exact
    /// when the vertex and its neighbours lie on a sphere. Source: N. Max,
    /// "Weights for computing vertex normals from facet normals", Journal of
    /// Graphics Tools 4(2), 1999, 1–6.
    Max,
}

impl NormalWeighting {
    /// Every weighting once, the default first. The scene format's
    /// `weighting` key and the command line's `--weighting` take exactly
    /// these names.
    pub const ALL: [NormalWeighting; 4] = [
        NormalWeighting::Uniform,
        NormalWeighting::Area,
        NormalWeighting::Angle,
        NormalWeighting::Max,
    ];

    /// The weighting's name in scene files and on the command line:
    /// `uniform`, `area`, `angle` or `max`.
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            NormalWeighting::Uniform => "uniform",
            NormalWeighting::Area => "area",
            NormalWeighting::Angle => "angle",
            NormalWeighting::Max => "max",
        }
    }

    /// The weighting named `name` (as [`NormalWeighting::name`] gives it),
    /// exactly: no case folding.
    ///
    /// ```
    /// use phong_math::NormalWeighting;
    /// assert_eq!(NormalWeighting::from_name("angle"), Some(NormalWeighting::Angle));
    /// assert_eq!(NormalWeighting::from_name("Area"), None);
    /// ```
    #[must_use]
    pub fn from_name(name: &str) -> Option<NormalWeighting> {
        NormalWeighting::ALL.into_iter().find(|w| w.name() == name)
    }

    /// One line on the weighting, for help texts (`phong --help`).
    #[must_use]
    pub const fn summary(self) -> &'static str {
        match self {
            NormalWeighting::Uniform => {
                "Every face counts the same (the lecture's sum of unit face normals)"
            }
            NormalWeighting::Area => "Faces weighted by their area",
            NormalWeighting::Angle => {
                "Faces weighted by their interior angle at the vertex (Thürmer & Wüthrich 1998)"
            }
            NormalWeighting::Max => {
                "e1×e2 / (|e1|²·|e2|²), exact for vertices on a sphere (Max 1999)"
            }
        }
    }
}

/// The name, as [`NormalWeighting::name`] gives it.
impl core::fmt::Display for NormalWeighting {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.write_str(self.name())
    }
}

/// Below this fraction of `Σ|wᵢ|` a sum of face normals is rounding noise.
/// Face normals carry ~2ε of error each, so a sum under 16ε·Σ|wᵢ| has no
/// reliable direction; it is reported as cancelled (zero).
const CANCEL: f64 = 16.0 * f64::EPSILON;

#[derive(Clone, Copy, Default)]
struct Acc {
    sum: DVec3,
    weight: f64,
    uniform: DVec3,
    faces: u32,
}

/// The `f64` kernel of `vertex_normals` for positions of any precision.
pub(crate) fn vertex_normals_wide<T: Wide>(
    positions: &[T],
    triangles: &[[u32; 3]],
    weighting: NormalWeighting,
) -> Result<Vec<DVec3>, IndexError> {
    check_indices(triangles, positions.len())?;
    let scale = MeshScale::new(triangles, |i| positions[i as usize].wide());
    let mut acc = vec![Acc::default(); positions.len()];
    for tri in triangles {
        let v = tri.map(|i| positions[i as usize].wide());
        let Some(face) = FaceWeights::new(v, &scale, weighting, T::EXACT_PRODUCTS) else {
            continue; // degenerate or non-finite: skipped
        };
        for (corner, &i) in tri.iter().enumerate() {
            let a = &mut acc[i as usize];
            let w = face.weight[corner];
            a.sum += face.normal * w;
            a.weight += w;
            a.uniform += face.normal;
            a.faces += 1;
        }
    }
    Ok(acc.into_iter().map(finish).collect())
}

/// The body of `vertex_normals` for both precisions.
pub(crate) fn vertex_normals<V: Wide>(
    positions: &[V],
    triangles: &[[u32; 3]],
    weighting: NormalWeighting,
) -> Result<Vec<V>, IndexError> {
    let normals = vertex_normals_wide(positions, triangles, weighting)?;
    Ok(normals.into_iter().map(V::narrow).collect())
}

fn finish(a: Acc) -> DVec3 {
    if a.faces == 0 {
        return DVec3::ZERO;
    }
    let uniform = || unit_or_zero(a.uniform, f64::from(a.faces));
    // Area and Max weights can underflow or overflow for faces more than
    // 2^±450 away from the mesh's extent; fall back to uniform weights then.
    if !(a.weight > 0.0 && a.weight.is_finite() && a.sum.is_finite()) {
        return uniform();
    }
    unit_or_zero(a.sum, a.weight)
}

fn unit_or_zero(sum: DVec3, weight: f64) -> DVec3 {
    let len = wide::length(sum);
    if len <= CANCEL * weight {
        DVec3::ZERO
    } else {
        wide::normalize(sum).unwrap_or(DVec3::ZERO)
    }
}

/// A power-of-two factor that brings the mesh's extent to about 1, so that
/// areas and Max weights of every face are in one consistent unit.
pub(crate) struct MeshScale {
    /// Edges are `(½b − ½a)·f1·f2`: the halving cannot overflow.
    f1: f64,
    f2: f64,
}

impl MeshScale {
    fn new(triangles: &[[u32; 3]], pos: impl Fn(u32) -> DVec3) -> Self {
        let mut lo = DVec3::splat(f64::INFINITY);
        let mut hi = DVec3::splat(f64::NEG_INFINITY);
        for &i in triangles.iter().flatten() {
            let p = pos(i);
            if p.is_finite() {
                lo = lo.min(p);
                hi = hi.max(p);
            }
        }
        let extent = wide::max_abs(hi * 0.5 - lo * 0.5);
        if !(extent > 0.0 && extent.is_finite()) {
            return Self { f1: 1.0, f2: 1.0 };
        }
        // (½b − ½a)·2^−k with 2^k ≤ extent: every edge ends up below 2.
        let k = -Real::exponent(extent);
        Self {
            f1: f64::exp2i(k / 2),
            f2: f64::exp2i(k - k / 2),
        }
    }
}

/// One face's unit normal and the weight it gives each of its corners.
pub(crate) struct FaceWeights {
    pub(crate) normal: DVec3,
    pub(crate) weight: [f64; 3],
}

impl FaceWeights {
    fn new(
        v: [DVec3; 3],
        scale: &MeshScale,
        weighting: NormalWeighting,
        exact: bool,
    ) -> Option<Self> {
        let edges = Edges::new(v, 1.0)?;
        let normal = wide::normalize(edges.cross_direction(exact))?;
        let weight = match weighting {
            NormalWeighting::Uniform => [1.0; 3],
            _ => {
                let h = v.map(|p| p * 0.5);
                let mesh_units =
                    [h[1] - h[0], h[2] - h[1], h[0] - h[2]].map(|e| e * scale.f1 * scale.f2);
                // One power of two for all three edges (exact), so that the
                // cross product and the corner dot products share a unit.
                let m = wide::max_abs(mesh_units[0])
                    .max(wide::max_abs(mesh_units[1]))
                    .max(wide::max_abs(mesh_units[2]));
                if !(m > 0.0 && m.is_finite()) {
                    return None;
                }
                let k = Real::exponent(m);
                let local = Edges {
                    e: mesh_units.map(|e| e * f64::exp2i(-k)),
                    origin: edges.origin,
                };
                let c = wide::length(local.cross_unscaled(exact));
                match weighting {
                    NormalWeighting::Area => [Real::ldexp(c, 2 * k); 3],
                    NormalWeighting::Angle => core::array::from_fn(|i| {
                        // Corner i: edges e[i] (to i+1) and −e[i+2] (to i+2).
                        let dot = -local.e[i].dot(local.e[(i + 2) % 3]);
                        Real::atan2(c, dot)
                    }),
                    _ => core::array::from_fn(|i| {
                        let l1 = local.e[i].length_squared();
                        let l2 = local.e[(i + 2) % 3].length_squared();
                        Real::ldexp(c / (l1 * l2), -2 * k)
                    }),
                }
            }
        };
        Some(Self { normal, weight })
    }
}

macro_rules! impl_vertex_normals {
    ($F:ident, $V:ident) => {
        /// Per-vertex unit normals of a triangle mesh: the normalised,
        /// weighted sum of the unit normals of the faces around each vertex.
        ///
        /// ```text
        /// N_v = Σ_{faces i ∋ v} wᵢ·n̂ᵢ,   n̂_v = N_v / |N_v|
        /// ```
        ///
        /// `weighting` picks `wᵢ` (see [`NormalWeighting`]); `Uniform` is the
        /// lecture's `N̂1 + N̂2 + … + N̂n`. Faces are counter-clockwise
        /// ([`triangle_normal`]); degenerate faces (zero area, non-finite
        /// coordinates) are skipped.
        ///
        /// Every output is unit length or exactly `ZERO`, never NaN: `ZERO`
        /// for a vertex used by no usable face and for one whose face
        /// normals cancel (`|N_v| ≤ 16ε·Σwᵢ`, ε = `f64::EPSILON`: below that
        /// the sum is rounding noise). The output has one normal per
        /// position, in the same order.
        ///
        /// All sums run in `f64` (`f32` input is widened and the result
        /// rounded once). Area and Max weights are taken in units of the
        /// mesh's extent (a power of two, exact), so any scale works; for a
        /// vertex whose faces are all more than 2^±450 away from that extent
        /// (`f64` only) the weights fall back to `Uniform`.
        ///
        /// # Errors
        ///
        /// [`IndexError`] for the first triangle corner (in order) whose
        /// index is `≥ positions.len()`; nothing is computed then.
        ///
        /// # Error bound
        ///
        /// `f32`: each component within 1 ulp of the exact normalised sum
        /// for the given mesh (the `f64` sum has ≲ 10⁻¹⁵ relative error
        /// away from cancellation). `f64`: within `(4 + 16·Σwᵢ/|N_v|)·ε`.
        /// Tested: planar fans give the plane normal, the Max weighting is
        /// exact on a sphere, the cube corner (Angle) is `−(1,1,1)/√3`.
        pub fn vertex_normals(
            positions: &[$V],
            triangles: &[[u32; 3]],
            weighting: NormalWeighting,
        ) -> Result<Vec<$V>, IndexError> {
            $crate::vertex_normals::vertex_normals(positions, triangles, weighting)
        }
    };
}
pub(crate) use impl_vertex_normals;

#[cfg(test)]
mod name_tests {
    use super::NormalWeighting;
    use alloc::string::ToString;
    use alloc::vec::Vec;
    use proptest::prelude::*;

    #[test]
    fn names_are_the_scene_words_and_parse_back() {
        let names: Vec<&str> = NormalWeighting::ALL.iter().map(|v| v.name()).collect();
        assert_eq!(
            names,
            ["uniform", "area", "angle", "max"],
            "the scene format's words, in its order"
        );
        for v in NormalWeighting::ALL {
            assert_eq!(
                NormalWeighting::from_name(v.name()),
                Some(v),
                "{v:?} parses back"
            );
            assert_eq!(v.to_string(), v.name(), "Display is the name");
            assert!(v.summary().len() > 10, "{v:?} has a line of help");
        }
        assert_eq!(
            NormalWeighting::ALL[0],
            NormalWeighting::default(),
            "the default first"
        );
    }

    proptest! {
        #[test]
        fn from_name_knows_exactly_the_names(word in "[a-zA-Z-]{0,12}") {
            let known = NormalWeighting::ALL.iter().any(|v| v.name() == word);
            prop_assert_eq!(NormalWeighting::from_name(&word).is_some(), known, "{}", word);
        }
    }
}

#[cfg(all(test, feature = "serde"))]
mod serde_tests {
    use super::NormalWeighting;
    use alloc::format;
    use alloc::string::ToString;
    use proptest::prelude::*;

    #[test]
    fn written_as_the_scene_words() {
        for w in NormalWeighting::ALL {
            let text = serde_json::to_string(&w).expect("serializes");
            assert_eq!(text, format!("\"{}\"", w.name()), "{w:?}");
        }
        let err = serde_json::from_str::<NormalWeighting>("\"Area\"").expect_err("exact");
        assert!(err.to_string().contains("Area"), "names the value: {err}");
    }

    proptest! {
        #[test]
        fn round_trips(w in proptest::sample::select(NormalWeighting::ALL.to_vec())) {
            let text = serde_json::to_string(&w).expect("serializes");
            prop_assert_eq!(serde_json::from_str::<NormalWeighting>(&text).ok(), Some(w));
        }
    }
}
