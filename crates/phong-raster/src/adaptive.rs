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
//! **Small triangles.** A triangle whose projection covers fewer than
//! `SMALL_TRIANGLE_PIXELS` (32) pixels is shaded per-pixel Phong without
//! its bound: there the bound costs more time than the per-pixel lighting
//! it could save (about 0.4 µs per triangle against 10–20 ns per pixel
//! saved, measured). The area is that of the snapped corners (all three
//! inside the guard band; a triangle crossing it is always bounded), so the
//! choice depends on the view's resolution as well as on the scene. Per-pixel
//! Phong is exact, so the budget holds for these triangles trivially.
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
//!   sign = 0 if all dᵢ have one sign, else u·w/(u + w),
//!          u = maxᵢ dᵢ, w = maxᵢ(−dᵢ)                                       (the terminator)
//! Σβᵢdᵢ − L·N = Σβᵢ(L(pᵢ) − L(p))·Nᵢ + L·(m − N)
//! |L·(m − N)| = |L·N|·(1 − |m|),  1 − |m|² = Σ_{i<j} βᵢβⱼ|Nᵢ − Nⱼ|² ≤ ΔN²/3 =: q
//!             ≤ a·q/(1 + √(1 − q))                                           (normal spread)
//! Σβᵢ(L(pᵢ) − L(p))·Nᵢ = (ΣβᵢL(pᵢ) − L(p))·m + Σβᵢ(L(pᵢ) − L(p))·(Nᵢ − m)
//!   |·| ≤ (3/2)·Δp²/(3r²) + √(Σβᵢ|pᵢ − p|²)·√(Σβᵢ|Nᵢ − m|²)/r
//!       ≤ Δp²/(2r²) + Δp·ΔN/(3r)                                            (point lights)
//! ```
//!
//! (`sign`: with `P = Σβᵢ max(0, dᵢ)` and `M = Σβᵢ max(0, −dᵢ)`, the
//! convexity gap `Σβᵢ max(0, dᵢ) − max(0, Σβᵢdᵢ)` is `min(P, M)`, the
//! minimum of two linear functions; its largest value on the triangle is
//! where `P = M` on an edge between a lit and an unlit corner, `u·w/(u + w)`
//! for the pair of corners with the largest `dᵢ` and `−dᵢ`, since that
//! value grows with both; it is at most `min(u, w)` and at least half of
//! it. `a` = the largest `|L·N|` over the cones, `|m| ≤ 1`; the second line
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
//! both plus [`MARGIN`]. Corners whose normals are not unit
//! (`|‖Nᵢ‖² − 1| ≤ UNIT_TOLERANCE`) get no interpolation bound; a light closer to the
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
//! **Cost.** The bound is evaluated in f64 for every triangle that reaches
//! the rasterizer, so it avoids trigonometric calls: an angle is kept as
//! its cosine and sine, sums and differences of angles are the addition
//! formulas, and the arcsines above are sines (`sin δ_L = ρ/D`, the chord
//! `2 sin(δ/2) = sin δ / cos(δ/2)`). The flat bound is skipped where the
//! clamped corner colours (Phong's values at the corners, which the range
//! contains) already differ by more than the budget. Choosing costs about
//! 2,300 instructions per triangle with two point lights, against 7,500
//! with `atan2`, `asin` and `cos` (callgrind, `scenes/uvsphere_shiny.json`
//! at budget 1); the choices are the same on every scene of the repository
//! at every budget of the tables below. The corners' unclamped colours come
//! from the same lanes as Gouraud's colours (which are their clamps), so
//! every lane path makes the same choices; the scalar path (`shade`) can
//! differ from them only where a bound is within a few ULP of the budget.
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

/// Triangles whose projection covers fewer pixels (samples, with
/// supersampling) than this are lit per pixel without evaluating their
/// bound: below it the bound costs more than the per-pixel lighting it can
/// save. Measured on the study's sphere at n = 500, 512², one thread, AVX2
/// (`docs/adaptive-shading.md`, "Small triangles"): of the thresholds 0, 8,
/// 16, 32 and 64, 32 gives the 20,480-triangle sphere (13 pixels per
/// triangle) 1.02× Phong's time, against 1.41× with every bound evaluated,
/// and leaves the 1,280-triangle sphere (218 pixels per triangle) as it was.
pub(crate) const SMALL_TRIANGLE_PIXELS: f64 = 32.0;

/// Added to both bounds: the f32 evaluation of the two paths (normals,
/// barycentrics, dot products, a few ULP of values ≤ 1 each, and `Σβᵢ ≠ 1`
/// by rounding), well below one 8-bit step (`2·10⁻⁴ ≈ 0.05/255`).
pub(crate) const MARGIN: f64 = 2e-4;

/// Largest `|‖Nᵢ‖² − 1|` for which the interpolation bound is used (it
/// implies `|‖Nᵢ‖ − 1| ≤` the same; `phong_math` normals are within 6ε in
/// length, 12ε in squared length; this allows 32 ULP of the square).
const UNIT_TOLERANCE: f64 = 4e-6;

/// Allowance on the cosine bound before it is raised to `n`: the f32
/// rounding of `R·V` or `N·H` at the pixel (a few ULP).
const COS_TOLERANCE: f64 = 1e-5;

/// Relative allowance on the power: the lane polynomial's bound and the
/// effect of `COS_TOLERANCE`-sized input errors on `xⁿ` are both below it.
const POWER_TOLERANCE: f64 = 1e-3;

/// Where `n·(1 − x) ≥ FAR_EXPONENT`, `xⁿ ≤ e^(−n·(1 − x))` (from
/// `ln x ≤ x − 1`) is below [`FAR_POWER`], and the specular bound is that
/// constant instead of a `powf` call (`Powf` only: `Schlick`'s
/// approximation is far larger than `xⁿ` there, and the other options are
/// bounded through `powf` as well, as before).
const FAR_EXPONENT: f64 = 40.0;

/// `e⁻⁴⁰ = 4.248·10⁻¹⁸`, rounded up, times `1 + POWER_TOLERANCE`: a
/// specular factor no pixel of the triangle can exceed (and far below the
/// flush threshold 2⁻³² that makes the pipeline's own value 0).
const FAR_POWER: f64 = 4.26e-18;

/// What [`bounds`] needs of one triangle.
#[derive(Clone, Copy, Debug)]
pub(crate) struct TriangleInput {
    /// Corner positions (world).
    pub(crate) positions: [Vec3; 3],
    /// Corner normals as the mesh has them.
    pub(crate) normals: [Vec3; 3],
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

/// An angle in `[0, π]`, kept as its cosine and sine, so that the bound
/// needs no trigonometric call: sums and differences of angles are the
/// addition formulas, and only the cosines and sines of the results are
/// used. In f64 every value is within a few ULP of the exact one, far
/// below [`MARGIN`].
#[derive(Clone, Copy, Debug)]
struct Angle {
    cos: f64,
    sin: f64,
}

impl Angle {
    const ZERO: Angle = Angle { cos: 1.0, sin: 0.0 };
    const STRAIGHT: Angle = Angle {
        cos: -1.0,
        sin: 0.0,
    };

    /// The angle between two unit vectors (accurate near 0 and π: the sine
    /// comes from the cross product). Not renormalised:
    /// `(a·b)² + |a × b|² = |a|²|b|²` is within a few ULP of 1 for unit
    /// vectors, so the cosine and sine are already within a few ULP.
    fn between_units(a: DVec3, b: DVec3) -> Angle {
        Angle {
            cos: a.dot(b).clamp(-1.0, 1.0),
            sin: a.cross(b).length().min(1.0),
        }
    }

    /// The acute angle of sine `sin` (in `[0, 1]`).
    fn with_sin(sin: f64) -> Angle {
        Angle {
            cos: ((1.0 - sin) * (1.0 + sin)).sqrt(),
            sin,
        }
    }

    /// `self + other`, at most `π`.
    fn plus(self, other: Angle) -> Angle {
        // For angles in [0, π]: a + b ≥ π ⇔ b ≥ π − a ⇔ cos b ≤ −cos a.
        if other.cos <= -self.cos {
            return Self::STRAIGHT;
        }
        Angle {
            cos: self.cos * other.cos - self.sin * other.sin,
            sin: (self.sin * other.cos + self.cos * other.sin).max(0.0),
        }
    }

    /// `self − other`, at least `0`.
    fn minus(self, other: Angle) -> Angle {
        if self.cos >= other.cos {
            return Self::ZERO; // self ≤ other
        }
        Angle {
            cos: self.cos * other.cos + self.sin * other.sin,
            sin: (self.sin * other.cos - self.cos * other.sin).max(0.0),
        }
    }

    /// The chord `2·sin(θ/2) = sin θ / cos(θ/2)` of an acute angle.
    fn chord(self) -> f64 {
        if self.sin == 0.0 {
            return 0.0;
        }
        self.sin / ((1.0 + self.cos) / 2.0).sqrt()
    }
}

/// `cos(0.49·π)`: cones of this half-angle or more give no bound.
const WIDEST_CONE_COS: f64 = 0.031_410_759_078_128_396;

/// A cone of directions: axis and half-angle (below `0.49·π`).
#[derive(Clone, Copy, Debug)]
struct Cone {
    axis: DVec3,
    radius: Angle,
}

/// The cone about the normalised sum of `dirs` holding every direction of
/// `dirs`, or `None` (a zero direction, a sum without direction, `0.49·π`
/// or more).
fn cone(dirs: &[DVec3]) -> Option<Cone> {
    let mut units = [DVec3::ZERO; 4];
    let mut sum = DVec3::ZERO;
    for (u, d) in units.iter_mut().zip(dirs) {
        *u = d.try_normalize()?;
        sum += *u;
    }
    let axis = sum.try_normalize()?;
    // The widest direction has the least cosine (unit vectors); only its
    // angle is computed in full (its sine from the cross product).
    let mut widest = (f64::INFINITY, axis);
    for u in &units[..dirs.len()] {
        let cos = u.dot(axis);
        if cos.is_nan() || cos <= WIDEST_CONE_COS {
            return None;
        }
        if cos < widest.0 {
            widest = (cos, *u);
        }
    }
    let radius = Angle::between_units(widest.1, axis);
    if radius.cos.is_nan() || radius.cos <= WIDEST_CONE_COS {
        return None;
    }
    Some(Cone { axis, radius })
}

/// A light as seen from the triangle.
#[derive(Clone, Copy, Debug)]
struct Seen {
    /// Direction to the light from the centroid.
    axis: DVec3,
    /// Angular radius of the directions to it over the triangle.
    spread: Angle,
    /// Least distance from the light to the triangle (∞ for directional).
    distance: f64,
    /// The light's position (point lights).
    position: Option<DVec3>,
    /// `Iₗ`.
    intensity: DVec3,
}

/// How the point at `position` is seen from a triangle of centroid `c` and
/// radius `rho`: its direction, angular spread `asin(ρ/D)` and least
/// distance `D − ρ`, or `None` when it may be inside the triangle's sphere.
fn seen_point(position: DVec3, c: DVec3, rho: f64) -> Option<(DVec3, Angle, f64)> {
    let to = position - c;
    let d = to.length();
    if d.is_nan() || d <= rho * (1.0 + 1e-9) + 1e-30 {
        return None;
    }
    let inv = 1.0 / d;
    Some((to * inv, Angle::with_sin(rho * inv), d - rho))
}

/// What one light contributes to the bounds over one cone of normals.
#[derive(Clone, Copy, Debug)]
struct Reach {
    /// The largest and smallest `L·N` over the cone and the triangle.
    d_max: f64,
    d_min: f64,
    /// `Sₗ`, the bound on the specular factor.
    specular: f64,
}

/// The largest convexity gap `Σβᵢ max(0, dᵢ) − max(0, Σβᵢdᵢ)` over the
/// triangle's barycentrics `β`, for corner values `d` (the terminator term
/// of the module docs): `u·w/(u + w)` with `u = maxᵢ dᵢ`, `w = maxᵢ(−dᵢ)`
/// when the corners change sign, else 0. Exact up to rounding.
fn terminator_gap(d: [f64; 3]) -> f64 {
    let (neg, pos) = d
        .iter()
        .fold((0.0f64, 0.0f64), |(a, b), &x| (a.max(-x), b.max(x)));
    if neg > 0.0 && pos > 0.0 {
        pos * neg / (pos + neg)
    } else {
        0.0
    }
}

/// The per-channel bounds of one triangle (see the module docs). The flat
/// bound is not computed (∞) where it cannot be within `budget`: where the
/// clamped corner colours, which are Phong's at the corners, already differ
/// by more.
pub(crate) fn bounds(
    lighting: &Lighting<'_>,
    material: &Material,
    t: &TriangleInput,
    budget: Budget,
) -> Bounds {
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
    // (Arrays written out: `[T; 3]::map` is not inlined here.)
    let p = [v(t.positions[0]), v(t.positions[1]), v(t.positions[2])];
    let n = [v(t.normals[0]), v(t.normals[1]), v(t.normals[2])];
    let c = (p[0] + p[1] + p[2]) / 3.0;
    let rho = p
        .iter()
        .map(|q| (*q - c).length_squared())
        .fold(0.0f64, f64::max)
        .sqrt();
    let base = v(material.ke) + v(material.ka) * v(lighting.ambient);
    let shininess = f64::from(material.shininess);
    let eye = seen_point(v(lighting.eye), c, rho);
    // The eye's direction and the chord of its spread, the same for every light.
    let eye_chord = eye.map(|(axis, spread, _)| (axis, spread.chord()));
    let power = lighting.options.power;
    let clamp = |x: DVec3| x.clamp(DVec3::ZERO, DVec3::ONE);
    let corners = [
        v(t.corner_colors[0]),
        v(t.corner_colors[1]),
        v(t.corner_colors[2]),
    ];

    // The specular bound Sₗ of a light over the normals of `cone`.
    let spec_bound = |cone: &Cone, l: &Seen, d_max: f64| -> f64 {
        if !specular || d_max <= 0.0 {
            return 0.0;
        }
        let Some((v_axis, v_chord)) = eye_chord else {
            return 1.0;
        };
        let w = l.axis + v_axis;
        let s = w.length();
        let e = l.spread.chord() + v_chord;
        if s.is_nan() || s <= e {
            return 1.0;
        }
        let spread = cone.radius.plus(Angle::with_sin(e / s));
        let gamma = Angle::between_units(cone.axis, w * (1.0 / s));
        let (gamma_min, gamma_max) = (gamma.minus(spread), gamma.plus(spread));
        let x = match lighting.options.specular {
            SpecularModel::Reflection => {
                let sin2 = gamma_min.sin.powi(2).min(gamma_max.sin.powi(2));
                1.0 - (s - e).powi(2) / 2.0 * sin2
            }
            SpecularModel::HalfVector => gamma_min.cos,
            _ => return 1.0, // a model this bound does not know: no bound
        };
        if x <= 0.0 {
            return 0.0;
        }
        let x = (x + COS_TOLERANCE).min(1.0);
        if power == phong_lighting::SpecularPower::Powf && shininess * (1.0 - x) >= FAR_EXPONENT {
            // xⁿ = e^(n·ln x) ≤ e^(−n·(1 − x)) ≤ e^(−FAR_EXPONENT): no power
            // needs computing far from the highlight.
            return FAR_POWER;
        }
        let powf =
            phong_lighting::f64::specular_power(x, shininess, phong_lighting::SpecularPower::Powf);
        let p = if power == phong_lighting::SpecularPower::Powf {
            powf
        } else {
            phong_lighting::f64::specular_power(x, shininess, power).max(powf)
        };
        (p * (1.0 + POWER_TOLERANCE)).min(1.0)
    };
    let reach = |cone: &Cone, l: &Seen| -> Reach {
        let theta = Angle::between_units(cone.axis, l.axis);
        let spread = cone.radius.plus(l.spread);
        let d_max = theta.minus(spread).cos;
        Reach {
            d_max,
            d_min: theta.plus(spread).cos,
            specular: spec_bound(cone, l, d_max),
        }
    };

    // Flat shading is only bounded where the corners' colours agree
    // within the budget (the range bound contains them all).
    let corner_spread = {
        let clamped = [clamp(corners[0]), clamp(corners[1]), clamp(corners[2])];
        (clamped[0].max(clamped[1]).max(clamped[2]) - clamped[0].min(clamped[1]).min(clamped[2]))
            .max_element()
    };
    let flat_cone = if corner_spread > budget.lsb() / 255.0 {
        None
    } else {
        // The face normal flat shading uses (none for a degenerate face).
        let [p0, p1, p2] = t.positions;
        phong_math::triangle_normal(p0, p1, p2).and_then(|face| cone(&[n[0], n[1], n[2], v(face)]))
    };
    let gouraud_cone = cone(&n);
    if flat_cone.is_none() && gouraud_cone.is_none() {
        return NONE;
    }
    // |‖N‖² − 1| ≤ t implies |‖N‖ − 1| ≤ t (as ‖N‖ + 1 ≥ 1): no square roots.
    let unit = n
        .iter()
        .all(|x| (x.length_squared() - 1.0).abs() <= UNIT_TOLERANCE);
    let longest = |x: &[DVec3; 3]| {
        (x[0] - x[1])
            .length_squared()
            .max((x[1] - x[2]).length_squared())
            .max((x[2] - x[0]).length_squared())
    };
    let (dn2, dp2) = (longest(&n), longest(&p));
    // The normal-spread factor q/(1 + √(1 − q)) and Δp·ΔN, the same for
    // every light.
    let q = (dn2 / 3.0).min(1.0);
    let spread_factor = q / (1.0 + (1.0 - q).sqrt());
    let dp_dn = (dp2 * dn2).sqrt();

    // Range bounds [lo, hi] over each cone, and the interpolation bound.
    let (mut flat_lo, mut flat_hi) = (base, base);
    let (mut lo, mut hi) = (base, base);
    let mut interpolated = corners
        .iter()
        .map(|f| (*f - clamp(*f)).abs())
        .fold(DVec3::ZERO, DVec3::max);
    for light in lighting.lights {
        let l = match *light {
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
                    spread: Angle::ZERO,
                    distance: f64::INFINITY,
                    position: None,
                    intensity: v(intensity),
                }
            }
            _ => return NONE, // a light type this bound does not know
        };
        if l.intensity.min_element() < 0.0 {
            return NONE;
        }
        if let Some(k) = &flat_cone {
            let r = reach(k, &l);
            flat_lo += l.intensity * kd * r.d_min.max(0.0);
            flat_hi += l.intensity * (kd * r.d_max.max(0.0) + ks * r.specular);
        }
        let Some(k) = &gouraud_cone else {
            continue;
        };
        let r = reach(k, &l);
        lo += l.intensity * kd * r.d_min.max(0.0);
        hi += l.intensity * (kd * r.d_max.max(0.0) + ks * r.specular);
        if !unit || r.d_max <= 0.0 {
            continue; // no interpolation bound, or no light on the triangle's front
        }
        let d = std::array::from_fn::<f64, 3, _>(|i| {
            let dir = l
                .position
                .map_or(l.axis, |q| (q - p[i]).normalize_or_zero());
            dir.dot(n[i])
        });
        let sign = terminator_gap(d);
        let a = r.d_max.abs().max(r.d_min.abs()).min(1.0);
        let spread = a * spread_factor;
        let moving = if l.distance.is_finite() {
            let inv = 1.0 / l.distance;
            (0.5 * dp2 * inv + dp_dn / 3.0) * inv
        } else {
            0.0
        };
        interpolated += l.intensity * (kd * (sign + spread + moving) + ks * r.specular);
    }
    let flat = match flat_cone {
        Some(_) => (clamp(flat_hi) - clamp(flat_lo)).max_element() + MARGIN,
        None => f64::INFINITY,
    };
    let gouraud = match gouraud_cone {
        Some(_) => {
            let ranged = clamp(hi) - clamp(lo);
            let e = if unit {
                ranged.min(interpolated)
            } else {
                ranged
            };
            e.max_element() + MARGIN
        }
        None => f64::INFINITY,
    };
    Bounds {
        flat: if flat.is_nan() { f64::INFINITY } else { flat },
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
    use proptest::prelude::*;
    use std::f64::consts::PI;
    use std::hash::{BuildHasher, RandomState};

    /// The angle helpers against `f64` trigonometry: a few ULP of values
    /// ≤ 1 each, so `1e-12` absolute (cosines near ±1 of angles near 0 or π
    /// are the worst case; still far below `MARGIN` = 2·10⁻⁴).
    const TRIG: f64 = 1e-12;

    fn angle_of(t: f64) -> Angle {
        Angle {
            cos: t.cos(),
            sin: t.sin(),
        }
    }

    fn direction() -> impl Strategy<Value = DVec3> {
        (-1.0f64..1.0, -1.0f64..1.0, -1.0f64..1.0)
            .prop_map(|(x, y, z)| DVec3::new(x, y, z))
            .prop_filter("a direction", |v| v.length() > 1e-3)
    }

    proptest! {
        #[test]
        fn sums_and_differences_of_angles_are_the_clamped_ones(a in 0.0..PI, b in 0.0..PI) {
            let (x, y) = (angle_of(a), angle_of(b));
            let sum = x.plus(y);
            let t = (a + b).min(PI);
            prop_assert!((sum.cos - t.cos()).abs() <= TRIG, "cos({a} + {b})");
            prop_assert!((sum.sin - t.sin()).abs() <= TRIG, "sin({a} + {b})");
            let diff = x.minus(y);
            let t = (a - b).max(0.0);
            prop_assert!((diff.cos - t.cos()).abs() <= TRIG, "cos({a} − {b})");
            prop_assert!((diff.sin - t.sin()).abs() <= TRIG, "sin({a} − {b})");
            prop_assert!(sum.sin >= 0.0 && diff.sin >= 0.0);
        }

        #[test]
        fn the_angle_between_two_vectors_is_atan2s(a in direction(), b in direction()) {
            let t = a.cross(b).length().atan2(a.dot(b));
            let g = Angle::between_units(a.normalize(), b.normalize());
            prop_assert!((g.cos - t.cos()).abs() <= TRIG && (g.sin - t.sin()).abs() <= TRIG);
        }

        #[test]
        fn acute_angles_from_their_sine_and_their_chords(s in 0.0f64..=1.0) {
            let g = Angle::with_sin(s);
            let t = s.asin();
            prop_assert!((g.cos - t.cos()).abs() <= TRIG);
            prop_assert!((g.chord() - 2.0 * (t / 2.0).sin()).abs() <= TRIG, "chord of {t}");
        }

        #[test]
        fn a_cone_holds_its_directions(a in direction(), b in direction(), c in direction()) {
            let Some(k) = cone(&[a, b, c]) else {
                // No cone: a direction at 0.49·π or more from the axis.
                let axis = (a.normalize() + b.normalize() + c.normalize()).normalize_or_zero();
                prop_assert!(
                    axis == DVec3::ZERO
                        || [a, b, c].iter().any(|d| d.normalize().dot(axis) <= WIDEST_CONE_COS + 1e-12)
                );
                return Ok(());
            };
            prop_assert!(k.radius.cos > WIDEST_CONE_COS);
            let widest = [a, b, c]
                .iter()
                .map(|d| d.cross(k.axis).length().atan2(d.dot(k.axis)))
                .fold(0.0f64, f64::max);
            prop_assert!((k.radius.sin.atan2(k.radius.cos) - widest).abs() <= 1e-12);
        }
    }

    /// The gap at barycentrics `b` (the quantity `terminator_gap` bounds).
    fn gap_at(d: [f64; 3], b: [f64; 3]) -> f64 {
        let interpolated: f64 = (0..3).map(|i| b[i] * d[i]).sum();
        let clamped: f64 = (0..3).map(|i| b[i] * d[i].max(0.0)).sum();
        clamped - interpolated.max(0.0)
    }

    proptest! {
        /// `terminator_gap` against the gap on a grid of barycentrics and
        /// at its claimed maximiser: never below either (it is a bound),
        /// and reached at the crossing on the edge between the two extreme
        /// corners (it is the maximum, not just a bound). `1e-12`: f64
        /// rounding of sums of values ≤ 1.
        #[test]
        fn the_terminator_gap_is_the_largest_gap(
            d in proptest::array::uniform3(-1.0f64..1.0),
        ) {
            let g = terminator_gap(d);
            let steps = 40;
            for i in 0..=steps {
                for j in 0..=steps - i {
                    let b = [i, j, steps - i - j].map(|k| f64::from(k) / f64::from(steps));
                    prop_assert!(gap_at(d, b) <= g + 1e-12, "{d:?} at {b:?}");
                }
            }
            let (hi, lo) = (0..3).fold((0, 0), |(h, l), k| {
                (if d[k] > d[h] { k } else { h }, if d[k] < d[l] { k } else { l })
            });
            if d[hi] > 0.0 && d[lo] < 0.0 {
                let t = d[hi] / (d[hi] - d[lo]);
                let mut b = [0.0; 3];
                b[hi] = 1.0 - t;
                b[lo] = t;
                prop_assert!((gap_at(d, b) - g).abs() <= 1e-12, "{d:?}: reached at the crossing");
            } else {
                prop_assert_eq!(g, 0.0, "{:?}: one sign, no gap", d);
            }
        }
    }

    #[test]
    fn terminator_gaps_by_hand() {
        assert_eq!(terminator_gap([0.1, 0.2, 0.3]), 0.0, "lit: no gap");
        assert_eq!(terminator_gap([-0.1, -0.2, 0.0]), 0.0, "unlit: no gap");
        // Halfway along the edge between +0.2 and −0.2 both sides are 0.1:
        // half of min(0.2, 0.2), the term this replaced.
        assert!((terminator_gap([0.2, -0.2, 0.05]) - 0.1).abs() < 1e-15);
        assert!((terminator_gap([0.3, -0.1, 0.0]) - 0.075).abs() < 1e-15);
    }

    #[test]
    fn angles_at_the_ends_of_their_range() {
        let right = angle_of(PI / 2.0);
        assert_eq!(right.plus(right).cos, -1.0, "π/2 + π/2 = π exactly");
        assert_eq!(Angle::ZERO.minus(right).cos, 1.0, "0 − π/2 is 0");
        assert_eq!(Angle::STRAIGHT.plus(Angle::ZERO).cos, -1.0);
        assert_eq!(Angle::ZERO.chord(), 0.0);
        assert!((Angle::with_sin(1.0).chord() - 2f64.sqrt()).abs() <= TRIG);
        assert!(cone(&[DVec3::X, -DVec3::X]).is_none(), "no axis");
        assert!(cone(&[DVec3::X, DVec3::ZERO]).is_none(), "a zero direction");
        assert!(cone(&[DVec3::X, DVec3::Y]).is_some(), "45° from the axis");
        let wide = DVec3::new(1.0, 0.0, 0.0);
        let far = DVec3::new((0.99 * PI).cos(), (0.99 * PI).sin(), 0.0);
        assert!(cone(&[wide, far]).is_none(), "0.495·π from the axis");
    }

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
