//! Adaptive shading: per triangle, the cheapest evaluation whose error
//! against per-pixel Phong is provably within a budget.
//!
//! For every triangle that reaches the rasterizer, [`bounds`] computes two
//! conservative bounds, from what setup knows (corner positions and normals,
//! the material, the lights, the eye), on the largest difference at any
//! pixel of the triangle, per channel of the clamped linear colour:
//!
//! - `E_flat`: flat shading (one `shade` at the centroid with the face
//!   normal) against per-pixel Phong;
//! - `E_gouraud`: Gouraud shading (clamped corner colours, interpolated)
//!   against per-pixel Phong.
//!
//! The triangle is shaded flat if `255·E_flat ≤ B`, Gouraud if
//! `255·E_gouraud ≤ B`, per-pixel Phong otherwise (`B` = [`Budget`] in
//! 8-bit steps). A pixel shaded Phong is bit for bit the pixel of
//! `Shading::Phong`, one shaded Gouraud that of `Shading::Gouraud`.
//!
//! # The bound
//!
//! Notation: corners `pᵢ`, unit corner normals `Nᵢ`, a pixel's
//! perspective-correct barycentrics `βᵢ` (the same in both techniques),
//! `p = Σβᵢpᵢ`, `m = ΣβᵢNᵢ`, `N = m/|m|`. Per channel the unclamped intensity
//! is `f = A + Σₗ Iₗ·kd·max(0, Lₗ·N) + Σₗ Iₗ·ks·sₗ` with `A = ke + ka·Ia`
//! constant, `sₗ = max(0, R·V)ⁿ` (or `max(0, N·H)ⁿ`) and the specular term
//! only where `L·N > 0`. Phong gives `clamp(f(p))`, Gouraud `Σβᵢ·clamp(fᵢ)`.
//! The bounds need `kd, ks, Iₗ ≥ 0` (otherwise the triangle is Phong).
//!
//! **Cones.** Every interpolated normal lies in the cone of half-angle
//! `α = maxᵢ ∠(Nᵢ, N_c)` about `N_c = normalize(ΣNᵢ)` when `α < 90°` (the cone is
//! convex, and `normalize` keeps it). With the centroid `c` and
//! `ρ = maxᵢ |pᵢ − c|`, every point of the triangle is within `ρ` of `c`, so a
//! point light at distance `D > ρ` from `c` is seen within
//! `δ_L = asin(ρ/D)` of `L_c`, the eye within `δ_V = asin(ρ/D_V)` of `V_c`
//! (a directional light: `δ_L = 0`). `w = L + V` then moves by at most
//! `e = 2 sin(δ_L/2) + 2 sin(δ_V/2)` (chords), so with `s = |L_c + V_c| > e`
//! the half vector stays within `α_H = asin(e/s)` of `H_c` and
//! `|L + V| ≥ s − e`.
//!
//! **Range bound (flat and Gouraud).** Over the triangle `∠(L, N)` lies in
//! `θ ± (α + δ_L)` with `θ = ∠(L_c, N_c)`, so `L·N` lies in
//! `[d_min, d_max] = [cos(θ + α + δ_L), cos(θ − α − δ_L)]` (clamped to
//! `[0°, 180°]`), and `sₗ ≤ Sₗ` (below). Hence `f ∈ [F_lo, F_hi]` with
//! `F_lo = A + Σ Iₗ·kd·max(0, d_min)`, `F_hi = A + Σ Iₗ·(kd·max(0, d_max) + ks·Sₗ)`.
//! Phong's pixels, Gouraud's corners (and their convex combinations) and the
//! flat colour (its face normal added to the cone) all lie in
//! `[clamp(F_lo), clamp(F_hi)]`, so each differs from Phong by at most
//! `clamp(F_hi) − clamp(F_lo)`. This is first order in the triangle's size:
//! it lets flat shading through where the lighting is constant (a plane
//! under directional lights, a material with `illum 0`, no lights, a
//! saturated region), and it is what bounds Gouraud inside a saturated
//! highlight.
//!
//! **Specular bound `Sₗ`.** Writing `N·H = cos γ`, `L·V = cos φ` and
//! `K = normalize(L − V)`:
//! `R·V = 2(L·N)(V·N) − L·V = (1 + cos φ)(N·H)² − (1 − cos φ)(N·K)² − cos φ
//! ≤ 1 − (1 + L·V)·sin²γ`, and `1 + L·V = |L + V|²/2 ≥ (s − e)²/2`.
//! `γ` lies in `[γ_min, γ_max] = ∠(N_c, H_c) ∓ (α + α_H)`, so
//! `R·V ≤ x = 1 − ((s − e)²/2)·min(sin²γ_min, sin²γ_max)` (reflection) and
//! `N·H ≤ x = cos γ_min` (half vector); `Sₗ = P(min(1, x + 10⁻⁵))·(1 + 10⁻³)`
//! with `P` the configured power (`x ↦ xⁿ`, monotone), the `10⁻⁵` and `10⁻³`
//! covering the f32 evaluation of `R·V` (a few ULP, raised to `n ≤ 10⁴`)
//! and the lane polynomial's stated relative bound
//! (`xⁿ·(4 + 2|n·log₂x|)·ε`, below 10⁻³ wherever `xⁿ` exceeds the flush
//! threshold). Where `d_max ≤ 0`, `Sₗ = 0` (no specular term without
//! `L·N > 0`). Near grazing (`1 + L·V → 0`) the bound tends to 1: the
//! reflection term is nearly constant there in `N`, and the bound gives up.
//!
//! **Interpolation bound (Gouraud).** With `fᵢ` the corners' unclamped
//! values, `|Σβᵢ clamp(fᵢ) − clamp(f(p))| ≤ Over + |Σβᵢfᵢ − f(p)|`, where
//! `Over = maxᵢ dist(fᵢ, [0, 1])` (`clamp` is 1-Lipschitz and
//! `Σβᵢ clamp(fᵢ)` is its own clamp). The specular parts of both lie in
//! `[0, Iₗ·ks·Sₗ]`, so they differ by at most `Iₗ·ks·Sₗ`: if no highlight can
//! reach the triangle, none is missed. The diffuse part of light `l`, with
//! `dᵢ = L(pᵢ)·Nᵢ`:
//!
//! ```text
//! |Σβᵢ max(0, dᵢ) − max(0, L(p)·N)| ≤ sign + |Σβᵢdᵢ − L(p)·N|
//!   sign = 0 if all dᵢ have one sign, else min(maxᵢ(−dᵢ), maxᵢ dᵢ)      (the terminator)
//! Σβᵢdᵢ − L·N = Σβᵢ(L(pᵢ) − L(p))·Nᵢ + L·(m − N)
//! |L·(m − N)| = |L·N|·(1 − |m|),  1 − |m|² = Σ_{i<j} βᵢβⱼ|Nᵢ − Nⱼ|² ≤ ΔN²/3 =: q
//!             ≤ a·q/(1 + √(1 − q))                                           (normal spread)
//! Σβᵢ(L(pᵢ) − L(p))·Nᵢ = (ΣβᵢL(pᵢ) − L(p))·m + Σβᵢ(L(pᵢ) − L(p))·(Nᵢ − m)
//!   |·| ≤ (3/2)·Δp²/(3r²) + √(Σβᵢ|pᵢ − p|²)·√(Σβᵢ|Nᵢ − m|²)/r
//!       ≤ Δp²/(2r²) + Δp·ΔN/(3r)                                            (point lights)
//! ```
//!
//! (`a` = the largest `|L·N|` over the cones, `|m| ≤ 1`; the second line
//! uses Cauchy–Schwarz and `Σβᵢ|Nᵢ − m|² = Σ_{i<j}βᵢβⱼ|Nᵢ − Nⱼ|²`.) For a
//! directional light the normal-spread line is the whole diffuse error and
//! is nearly exact at the centroid of an equilateral triangle: the bound
//! is tight there.
//!
//! `ΔN = max |Nᵢ − Nⱼ|`, `Δp` = the longest edge, `r = D − ρ` the least
//! distance from the light to the triangle; `L(p) = (Lₚ − p)/|Lₚ − p|` has
//! `|DL| ≤ 1/r` and `|D²L[h, h]| ≤ 3|h|²/r²`, linear interpolation errs by
//! at most `½·sup|D²L|·Σβᵢ|pᵢ − p|²`, and
//! `Σβᵢ|pᵢ − p|² = Σ_{i<j}βᵢβⱼ|pᵢ − pⱼ|² ≤ Δp²/3`. All terms are second order
//! in the triangle's size (the lecture's O(h²) of Gouraud away from
//! highlights), except `sign` and `Over`, which are first order where a
//! corner is clamped or the terminator crosses the triangle.
//!
//! `E_gouraud = min(range, interpolation)` per channel, `E_flat = range`,
//! both plus [`MARGIN`]. Corners whose normals are not unit (within
//! `UNIT_TOLERANCE`) get no interpolation bound; a light closer to the
//! centroid than `ρ`, an eye within the triangle's sphere, a cone of 90° or
//! more, or a half vector that can vanish give no bound at all (Phong).
//!
//! **Where it is loose.** The cones are round, so a long thin triangle gets
//! the cone of its longest extent in every direction; `ΔN²/3` and `Δp²/3`
//! take the worst edge for all three pairs; the range bound adds the
//! normal and light spreads although they partly cancel; `sign` and `Over`
//! charge the whole triangle for a clamp or terminator at one corner. The
//! test `a_loosened_bound_is_caught` (tests/adaptive.rs) measures the
//! slack: how much the budget can be raised before a pixel of the random
//! cases exceeds it.
//!
//! **8-bit output.** The bound is on linear values; after
//! `round(255·clamp(I))` two values within `B/255` differ by at most
//! `⌊B⌋ + 1` steps (the rounding step).

use glam::{DVec3, Vec3};
use phong_lighting::{Illum, Light, Material, SpecularModel};

use crate::shader::Lighting;

/// The error budget of [`Shading::Adaptive`](crate::Shading::Adaptive): the
/// largest difference, in 8-bit steps (1/255 of linear intensity), that it
/// may add against per-pixel Phong at any pixel of the linear image.
///
/// A finite value in `[0, 255]` (`-0` is stored as `+0`), so equality and
/// hashing compare the value exactly. [`Budget::default`] is
/// [`Budget::DEFAULT`], half a step: below the rounding step of the 8-bit
/// output.
///
/// ```
/// use phong_raster::Budget;
/// assert_eq!(Budget::new(0.5), Some(Budget::DEFAULT));
/// assert_eq!(Budget::new(f64::NAN), None);
/// assert_eq!(Budget::new(-1.0), None);
/// assert_eq!(Budget::new(2.0).map(Budget::lsb), Some(2.0));
/// ```
#[derive(Clone, Copy, Debug, PartialEq, PartialOrd)]
pub struct Budget(f64);

impl Budget {
    /// Half an 8-bit step.
    pub const DEFAULT: Budget = Budget(0.5);
    /// The largest budget, 255 steps (everything may be flat).
    pub const MAX: f64 = 255.0;

    /// A budget of `lsb` 8-bit steps; `None` unless finite and in `[0, 255]`.
    #[must_use]
    pub fn new(lsb: f64) -> Option<Budget> {
        (lsb.is_finite() && (0.0..=Self::MAX).contains(&lsb)).then_some(Budget(lsb + 0.0))
    }

    /// The budget in 8-bit steps.
    #[must_use]
    pub fn lsb(self) -> f64 {
        self.0
    }
}

impl Default for Budget {
    fn default() -> Self {
        Self::DEFAULT
    }
}

impl Eq for Budget {}

impl std::hash::Hash for Budget {
    fn hash<H: std::hash::Hasher>(&self, state: &mut H) {
        self.0.to_bits().hash(state);
    }
}

/// The evaluation a triangle got (see [`RenderStats`](crate::RenderStats)
/// and [`adaptive_choices`](crate::adaptive_choices)).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Technique {
    /// One lighting evaluation for the face.
    Flat,
    /// Lighting at the corners, colours interpolated.
    Gouraud,
    /// Lighting at every pixel.
    Phong,
}

impl Technique {
    /// The three, cheapest first.
    pub const ALL: [Technique; 3] = [Technique::Flat, Technique::Gouraud, Technique::Phong];

    /// `flat`, `gouraud` or `phong`.
    #[must_use]
    pub fn as_str(self) -> &'static str {
        match self {
            Technique::Flat => "flat",
            Technique::Gouraud => "gouraud",
            Technique::Phong => "phong",
        }
    }
}

/// Added to both bounds: the f32 evaluation of the two paths (normals,
/// barycentrics, dot products, a few ULP of values ≤ 1 each, and `Σβᵢ ≠ 1`
/// by rounding), well below one 8-bit step (`2·10⁻⁴ ≈ 0.05/255`).
pub(crate) const MARGIN: f64 = 2e-4;

/// Largest `|‖Nᵢ‖ − 1|` for which the interpolation bound is used
/// (`phong_math` normals are within 6ε; this allows 32 ULP).
const UNIT_TOLERANCE: f64 = 4e-6;

/// Allowance on the cosine bound before it is raised to `n`: the f32
/// rounding of `R·V` or `N·H` at the pixel (a few ULP).
const COS_TOLERANCE: f64 = 1e-5;

/// Relative allowance on the power: the lane polynomial's bound and the
/// effect of `COS_TOLERANCE`-sized input errors on `xⁿ` are both below it.
const POWER_TOLERANCE: f64 = 1e-3;

/// What [`bounds`] needs of one triangle.
#[derive(Clone, Copy, Debug)]
pub(crate) struct TriangleInput {
    /// Corner positions (world).
    pub(crate) positions: [Vec3; 3],
    /// Corner normals as the mesh has them.
    pub(crate) normals: [Vec3; 3],
    /// The face normal flat shading uses (zero for a degenerate face).
    pub(crate) face_normal: Vec3,
    /// The corners' unclamped intensities (Gouraud's before the clamp).
    pub(crate) corner_colors: [Vec3; 3],
}

/// The two bounds of one triangle, largest channel, in linear intensity
/// (`f64::INFINITY` where none holds).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Bounds {
    /// Flat shading against per-pixel Phong.
    pub(crate) flat: f64,
    /// Gouraud shading against per-pixel Phong.
    pub(crate) gouraud: f64,
}

impl Bounds {
    /// The cheapest technique within `budget`.
    pub(crate) fn choose(self, budget: Budget) -> Technique {
        let b = budget.lsb() / 255.0;
        if self.flat <= b {
            Technique::Flat
        } else if self.gouraud <= b {
            Technique::Gouraud
        } else {
            Technique::Phong
        }
    }
}

/// A cone of directions: axis and half-angle (radians, < π/2).
#[derive(Clone, Copy, Debug)]
struct Cone {
    axis: DVec3,
    radius: f64,
}

/// The cone about the normalised sum of `dirs` holding every direction of
/// `dirs`, or `None` (a zero direction, a sum without direction, 90° or more).
fn cone(dirs: &[DVec3]) -> Option<Cone> {
    let mut sum = DVec3::ZERO;
    for d in dirs {
        sum += d.try_normalize()?;
    }
    let axis = sum.try_normalize()?;
    let radius = dirs.iter().map(|d| angle(*d, axis)).fold(0.0f64, f64::max);
    (radius < 0.49 * std::f64::consts::PI).then_some(Cone { axis, radius })
}

/// The angle between two non-zero vectors, accurate near 0 and π.
fn angle(a: DVec3, b: DVec3) -> f64 {
    a.cross(b).length().atan2(a.dot(b))
}

/// A light as seen from the triangle.
#[derive(Clone, Copy, Debug)]
struct Seen {
    /// Direction to the light from the centroid.
    axis: DVec3,
    /// Angular radius of the directions to it over the triangle.
    spread: f64,
    /// Least distance from the light to the triangle (∞ for directional).
    distance: f64,
    /// The light's position (point lights).
    position: Option<DVec3>,
    /// `Iₗ`.
    intensity: DVec3,
}

/// How the point at `position` is seen from a triangle of centroid `c` and
/// radius `rho`: its direction, angular spread and least distance, or `None`
/// when it may be inside the triangle's sphere.
fn seen_point(position: DVec3, c: DVec3, rho: f64) -> Option<(DVec3, f64, f64)> {
    let to = position - c;
    let d = to.length();
    if d.is_nan() || d <= rho * (1.0 + 1e-9) + 1e-30 {
        return None;
    }
    Some((to / d, (rho / d).asin(), d - rho))
}

/// The per-channel bounds of one triangle (see the module docs).
pub(crate) fn bounds(lighting: &Lighting<'_>, material: &Material, t: &TriangleInput) -> Bounds {
    const NONE: Bounds = Bounds {
        flat: f64::INFINITY,
        gouraud: f64::INFINITY,
    };
    let v = |v: Vec3| v.as_dvec3();
    let kd = v(material.kd);
    let ks = v(material.ks);
    let finite =
        t.positions.iter().all(|p| p.is_finite()) && t.normals.iter().all(|n| n.is_finite());
    if !finite {
        return NONE;
    }
    if material.illum == Illum::Color {
        // Every technique gives clamp(kd).
        return Bounds {
            flat: MARGIN,
            gouraud: MARGIN,
        };
    }
    let specular = material.illum == Illum::Specular && material.ks != Vec3::ZERO;
    if kd.min_element() < 0.0 || (specular && ks.min_element() < 0.0) {
        return NONE;
    }
    let p = t.positions.map(v);
    let n = t.normals.map(v);
    let c = (p[0] + p[1] + p[2]) / 3.0;
    let rho = p.iter().map(|q| (*q - c).length()).fold(0.0f64, f64::max);
    let base = v(material.ke) + v(material.ka) * v(lighting.ambient);
    let shininess = f64::from(material.shininess);
    let eye = seen_point(v(lighting.eye), c, rho);

    let mut lights = Vec::with_capacity(lighting.lights.len());
    for light in lighting.lights {
        let seen = match *light {
            Light::Point {
                position,
                intensity,
            } => {
                let Some((axis, spread, distance)) = seen_point(v(position), c, rho) else {
                    return NONE;
                };
                Seen {
                    axis,
                    spread,
                    distance,
                    position: Some(v(position)),
                    intensity: v(intensity),
                }
            }
            Light::Directional {
                to_light,
                intensity,
            } => {
                let Some(axis) = v(to_light).try_normalize() else {
                    continue; // no direction: the light adds nothing
                };
                Seen {
                    axis,
                    spread: 0.0,
                    distance: f64::INFINITY,
                    position: None,
                    intensity: v(intensity),
                }
            }
        };
        if seen.intensity.min_element() < 0.0 {
            return NONE;
        }
        lights.push(seen);
    }

    // The specular bound Sₗ of a light over the normals of `cone`.
    let spec_bound = |cone: &Cone, l: &Seen, d_max: f64| -> f64 {
        if !specular || d_max <= 0.0 {
            return 0.0;
        }
        let Some((v_axis, v_spread, _)) = eye else {
            return 1.0;
        };
        let w = l.axis + v_axis;
        let s = w.length();
        let e = 2.0 * (l.spread / 2.0).sin() + 2.0 * (v_spread / 2.0).sin();
        if s.is_nan() || s <= e {
            return 1.0;
        }
        let h_spread = (e / s).asin();
        let gamma = angle(cone.axis, w);
        let gamma_min = (gamma - cone.radius - h_spread).max(0.0);
        let gamma_max = (gamma + cone.radius + h_spread).min(std::f64::consts::PI);
        let x = match lighting.options.specular {
            SpecularModel::Reflection => {
                let sin2 = gamma_min.sin().powi(2).min(gamma_max.sin().powi(2));
                1.0 - (s - e).powi(2) / 2.0 * sin2
            }
            SpecularModel::HalfVector => gamma_min.cos(),
        };
        if x <= 0.0 {
            return 0.0;
        }
        let x = (x + COS_TOLERANCE).min(1.0);
        let power = lighting.options.power;
        let p = phong_lighting::f64::specular_power(x, shininess, power).max(
            phong_lighting::f64::specular_power(x, shininess, phong_lighting::SpecularPower::Powf),
        );
        (p * (1.0 + POWER_TOLERANCE)).min(1.0)
    };

    // The range bound over the normals of `cone`: clamp(F_hi) − clamp(F_lo).
    let range = |cone: &Cone| -> DVec3 {
        let mut lo = base;
        let mut hi = base;
        for l in &lights {
            let theta = angle(cone.axis, l.axis);
            let spread = cone.radius + l.spread;
            let d_max = (theta - spread).max(0.0).cos();
            let d_min = (theta + spread).min(std::f64::consts::PI).cos();
            lo += l.intensity * kd * d_min.max(0.0);
            hi += l.intensity * (kd * d_max.max(0.0) + ks * spec_bound(cone, l, d_max));
        }
        let clamp = |x: DVec3| x.clamp(DVec3::ZERO, DVec3::ONE);
        clamp(hi) - clamp(lo)
    };

    let flat = {
        let face = v(t.face_normal);
        match cone(&[n[0], n[1], n[2], face]) {
            Some(k) if face != DVec3::ZERO => range(&k).max_element() + MARGIN,
            _ => f64::INFINITY,
        }
    };
    let Some(k) = cone(&n) else {
        return Bounds {
            flat,
            gouraud: f64::INFINITY,
        };
    };
    let ranged = range(&k);
    let unit = n.iter().all(|x| (x.length() - 1.0).abs() <= UNIT_TOLERANCE);
    let interpolated = if unit {
        let pairs = [(0, 1), (1, 2), (2, 0)];
        let dn2 = pairs
            .map(|(i, j)| (n[i] - n[j]).length_squared())
            .into_iter()
            .fold(0.0f64, f64::max);
        let dp2 = pairs
            .map(|(i, j)| (p[i] - p[j]).length_squared())
            .into_iter()
            .fold(0.0f64, f64::max);
        let corners = t.corner_colors.map(v);
        let over = corners
            .iter()
            .map(|f| (*f - f.clamp(DVec3::ZERO, DVec3::ONE)).abs())
            .fold(DVec3::ZERO, DVec3::max);
        let mut err = over;
        for l in &lights {
            let theta = angle(k.axis, l.axis);
            let d_max = (theta - k.radius - l.spread).max(0.0).cos();
            if d_max <= 0.0 {
                continue; // no light reaches the triangle's front
            }
            let d = std::array::from_fn::<f64, 3, _>(|i| {
                let dir = l
                    .position
                    .map_or(l.axis, |q| (q - p[i]).normalize_or_zero());
                dir.dot(n[i])
            });
            let (neg, pos) = d
                .iter()
                .fold((0.0f64, 0.0f64), |(a, b), &x| (a.max(-x), b.max(x)));
            let sign = neg.min(pos);
            let q = (dn2 / 3.0).min(1.0);
            let d_min = (theta + k.radius + l.spread)
                .min(std::f64::consts::PI)
                .cos();
            let a = d_max.abs().max(d_min.abs()).min(1.0);
            let spread = a * q / (1.0 + (1.0 - q).sqrt());
            let moving = if l.distance.is_finite() {
                let r = l.distance;
                0.5 * dp2 / (r * r) + (dp2 * dn2).sqrt() / (3.0 * r)
            } else {
                0.0
            };
            err += l.intensity * (kd * (sign + spread + moving) + ks * spec_bound(&k, l, d_max));
        }
        err
    } else {
        DVec3::INFINITY
    };
    let gouraud = ranged.min(interpolated).max_element() + MARGIN;
    Bounds {
        flat,
        gouraud: if gouraud.is_nan() {
            f64::INFINITY
        } else {
            gouraud
        },
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::hash::{BuildHasher, RandomState};

    #[test]
    fn budgets_are_finite_and_in_range() {
        assert_eq!(Budget::new(0.0).map(Budget::lsb), Some(0.0));
        assert_eq!(Budget::new(255.0).map(Budget::lsb), Some(255.0));
        for bad in [
            -1e-9,
            255.000_001,
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
        ] {
            assert_eq!(Budget::new(bad), None, "{bad}");
        }
        let z = Budget::new(-0.0).expect("−0 is 0");
        assert_eq!(z.lsb().to_bits(), 0, "stored as +0");
        assert_eq!(Budget::default(), Budget::DEFAULT);
    }

    #[test]
    fn equal_budgets_hash_equal() {
        let h = RandomState::new();
        let a = Budget::new(0.5).expect("in range");
        assert_eq!(h.hash_one(a), h.hash_one(Budget::DEFAULT));
        assert_eq!(
            h.hash_one(Budget::new(-0.0).expect("in range")),
            h.hash_one(Budget::new(0.0).expect("in range"))
        );
        assert_ne!(
            h.hash_one(a),
            h.hash_one(Budget::new(1.0).expect("in range"))
        );
    }

    #[test]
    fn the_cheapest_technique_within_budget_is_chosen() {
        let b = Budget::new(0.51).expect("in range");
        let step = 1.0 / 255.0;
        let choose = |flat: f64, gouraud: f64| Bounds { flat, gouraud }.choose(b);
        assert_eq!(
            choose(0.5 * step, 0.1 * step),
            Technique::Flat,
            "flat first"
        );
        assert_eq!(
            choose(0.51 * step, 0.51 * step),
            Technique::Flat,
            "≤, not <"
        );
        assert_eq!(choose(0.6 * step, 0.51 * step), Technique::Gouraud);
        assert_eq!(choose(f64::INFINITY, 0.52 * step), Technique::Phong);
        assert_eq!(
            choose(f64::NAN, f64::NAN),
            Technique::Phong,
            "NaN is no bound"
        );
        assert_eq!(
            Technique::ALL.map(Technique::as_str),
            ["flat", "gouraud", "phong"]
        );
    }
}
