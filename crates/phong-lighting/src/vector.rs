//! The lighting equation of [`shade_lanes`](crate::shade_lanes) on one
//! SIMD vector of lanes at a time, written with `pulp`'s vector operations.
//!
//! [`shade_lanes_with`] splits the sixteen lanes into vectors of the width
//! of `S` (one with AVX-512, two with AVX2, sixteen one-lane "vectors" on
//! `pulp::Scalar`) and evaluates the equation on each, with the operations
//! of the scalar path in its order. Written as loops over the sixteen lanes
//! instead, the optimiser unrolled every loop and packed the scalars back
//! into vectors its own way: the lane masks travelled as packed bytes,
//! vectors were split and joined with shuffles, and about a fifth of the
//! instructions were such moves (`docs/raster-performance.md`). Here every
//! value is a whole vector of `S`, so the compiled code is the arithmetic.
//!
//! Each vector operation is one IEEE operation per lane (addition,
//! multiplication, division and square root correctly rounded; comparisons
//! and selections exact; no fused multiply-add), so every instruction set
//! gives the same bits as `pulp::Scalar`, and the same bits as the scalar
//! `shade` wherever the module docs of `lanes` say the lanes do.

use glam::Vec3;
use phong_math::normalize;
use pulp::Simd;

use crate::lanes::{LANES, LaneMask, Lanes, SurfaceLanes, Vec3Lanes, pow_integer, power_floor};
use crate::power::Power;
use crate::{FLUSH_THRESHOLD, Illum, Light, Material, ShadeOptions, SpecularModel};

/// One vector of `S`'s `f32` lanes.
type F<S> = <S as Simd>::f32s;
/// One vector of `S`'s lane masks.
type M<S> = <S as Simd>::m32s;

/// Lanes per vector of `S` (1, 4, 8 or 16), a divisor of [`LANES`]
/// (checked when the function is compiled for `S`).
#[inline(always)]
const fn width<S: Simd>() -> usize {
    let w = size_of::<F<S>>() / size_of::<f32>();
    assert!(LANES.is_multiple_of(w), "sixteen lanes make whole vectors");
    w
}

/// `S`'s operations under short names, so that the equations below read
/// as the scalar ones do, and the power's constants.
#[derive(Clone, Copy)]
struct Ops<S> {
    s: S,
    /// [`CONSTANTS`], through a reference the optimiser cannot see through
    /// in the hot path ([`Ops::opaque`]).
    c: &'static Constants,
}

/// One constant in each of sixteen lanes (the widest vector `pulp` has),
/// so that a vector of any width reads it from memory.
#[repr(C, align(64))]
struct Splat([f32; LANES]);

impl Splat {
    const fn of(v: f32) -> Self {
        Self([v; LANES])
    }
}

/// The constants of the power's polynomials in memory. With AVX2 a
/// constant written as a splat costs a broadcast instruction at each use
/// (sixteen registers do not hold them all, and AVX2 arithmetic has no
/// broadcast operands); read from memory through a reference the
/// optimiser does not see through, it is the arithmetic instruction's
/// memory operand instead: about a quarter of the power's instructions
/// fewer (`docs/raster-performance.md`). The values are the ones the
/// scalar functions use, so the bits do not change.
struct Constants {
    min_positive: Splat,
    lift: Splat,
    lifted: Splat,
    magic: Splat,
    e127: Splat,
    sqrt_2: Splat,
    half: Splat,
    one: Splat,
    minus_32: Splat,
    ln_2: Splat,
    /// `1/j!` for `j` = 2 … 7.
    p: [Splat; 6],
    c1: Splat,
    c3: Splat,
    c5: Splat,
    c7: Splat,
    c9: Splat,
    flush: Splat,
    /// `normalize`'s fast range and its near-unit tolerance.
    min_l2: Splat,
    max: Splat,
    six_eps: Splat,
}

/// 2²³: adding it rounds a value in [0, 2²²] to an integer (ties to even),
/// and its bits OR a small integer k are the float 2²³ + k.
const MAGIC: f32 = 8_388_608.0;

static CONSTANTS: Constants = Constants {
    min_positive: Splat::of(f32::MIN_POSITIVE),
    // 2²⁵: lifts subnormals into the normal range.
    lift: Splat::of(33_554_432.0),
    lifted: Splat::of(25.0),
    magic: Splat::of(MAGIC),
    e127: Splat::of(127.0),
    sqrt_2: Splat::of(core::f32::consts::SQRT_2),
    half: Splat::of(0.5),
    one: Splat::of(1.0),
    minus_32: Splat::of(-32.0),
    ln_2: Splat::of(core::f32::consts::LN_2),
    p: [
        Splat::of(1.0 / 2.0),
        Splat::of(1.0 / 6.0),
        Splat::of(1.0 / 24.0),
        Splat::of(1.0 / 120.0),
        Splat::of(1.0 / 720.0),
        Splat::of(1.0 / 5040.0),
    ],
    c1: Splat::of(C1),
    c3: Splat::of(C3),
    c5: Splat::of(C5),
    c7: Splat::of(C7),
    c9: Splat::of(C9),
    flush: Splat::of(FLUSH_THRESHOLD),
    min_l2: Splat::of(f32::MIN_POSITIVE / f32::EPSILON),
    max: Splat::of(f32::MAX),
    six_eps: Splat::of(6.0 * f32::EPSILON),
};

impl<S: Simd> Ops<S> {
    /// The operations, the constants as the optimiser sees them.
    #[inline(always)]
    fn new(s: S) -> Self {
        Self { s, c: &CONSTANTS }
    }
    /// The operations, the constants behind `black_box`, so that each use
    /// is a load (a memory operand), not a broadcast.
    #[inline(always)]
    fn opaque(s: S) -> Self {
        Self {
            s,
            c: core::hint::black_box(&CONSTANTS),
        }
    }
    /// A constant of [`CONSTANTS`] as a vector.
    #[inline(always)]
    fn k(self, c: &Splat) -> F<S> {
        S::as_simd_f32s(&c.0).0[0]
    }
    #[inline(always)]
    fn f(self, v: f32) -> F<S> {
        self.s.splat_f32s(v)
    }
    #[inline(always)]
    fn add(self, a: F<S>, b: F<S>) -> F<S> {
        self.s.add_f32s(a, b)
    }
    #[inline(always)]
    fn sub(self, a: F<S>, b: F<S>) -> F<S> {
        self.s.sub_f32s(a, b)
    }
    #[inline(always)]
    fn mul(self, a: F<S>, b: F<S>) -> F<S> {
        self.s.mul_f32s(a, b)
    }
    #[inline(always)]
    fn div(self, a: F<S>, b: F<S>) -> F<S> {
        self.s.div_f32s(a, b)
    }
    #[inline(always)]
    fn sqrt(self, a: F<S>) -> F<S> {
        self.s.sqrt_f32s(a)
    }
    /// `-a` (the sign bit flipped, as Rust's negation).
    #[inline(always)]
    fn neg(self, a: F<S>) -> F<S> {
        self.s.neg_f32s(a)
    }
    #[inline(always)]
    fn abs(self, a: F<S>) -> F<S> {
        self.s.abs_f32s(a)
    }
    #[inline(always)]
    fn lt(self, a: F<S>, b: F<S>) -> M<S> {
        self.s.less_than_f32s(a, b)
    }
    #[inline(always)]
    fn le(self, a: F<S>, b: F<S>) -> M<S> {
        self.s.less_than_or_equal_f32s(a, b)
    }
    #[inline(always)]
    fn gt(self, a: F<S>, b: F<S>) -> M<S> {
        self.s.greater_than_f32s(a, b)
    }
    #[inline(always)]
    fn ge(self, a: F<S>, b: F<S>) -> M<S> {
        self.s.greater_than_or_equal_f32s(a, b)
    }
    /// `if m { a } else { b }`, lane by lane.
    #[inline(always)]
    fn sel(self, m: M<S>, a: F<S>, b: F<S>) -> F<S> {
        self.s.select_f32s(m, a, b)
    }
    #[inline(always)]
    fn and(self, a: M<S>, b: M<S>) -> M<S> {
        self.s.and_m32s(a, b)
    }
    /// `a && !b`, lane by lane.
    #[inline(always)]
    fn and_not(self, a: M<S>, b: M<S>) -> M<S> {
        self.s.and_m32s(a, self.s.not_m32s(b))
    }
    /// `m` as words, all ones where set (the form of [`LaneMask`]).
    #[inline(always)]
    fn words(self, m: M<S>) -> <S as Simd>::u32s {
        self.s.select_u32s(m, self.u(u32::MAX), self.u(0))
    }
    /// The lanes of `words` that are all ones.
    #[inline(always)]
    fn mask_of(self, words: <S as Simd>::u32s) -> M<S> {
        self.s.equal_u32s(words, self.u(u32::MAX))
    }
    /// Whether any lane of `m` is set (an OR of its words, which the
    /// compiler turns into one vector test). Used only to skip work whose
    /// lanes would be discarded, so `true` in its place gives the same
    /// bits (cargo-mutants' one equivalent mutant here).
    #[inline(always)]
    fn any(self, m: M<S>) -> bool {
        let words = self.words(m);
        pulp::bytemuck::cast_slice::<_, u32>(core::slice::from_ref(&words))
            .iter()
            .fold(0, |a, &b| a | b)
            != 0
    }
    /// Every lane set.
    #[inline(always)]
    fn all_set(self) -> M<S> {
        self.mask_of(self.u(u32::MAX))
    }
    /// The bits of each lane.
    #[inline(always)]
    fn bits(self, a: F<S>) -> <S as Simd>::u32s {
        self.s.transmute_u32s_f32s(a)
    }
    /// Lanes from their bits.
    #[inline(always)]
    fn float_of(self, a: <S as Simd>::u32s) -> F<S> {
        self.s.transmute_f32s_u32s(a)
    }
    #[inline(always)]
    fn u(self, v: u32) -> <S as Simd>::u32s {
        self.s.splat_u32s(v)
    }
    #[inline(always)]
    fn dot(self, a: V3<S>, b: V3<S>) -> F<S> {
        // `Vec3::dot`'s order: (x·x' + y·y') + z·z'.
        self.add(
            self.add(self.mul(a.x, b.x), self.mul(a.y, b.y)),
            self.mul(a.z, b.z),
        )
    }
}

/// One vector of 3-vectors, structure of arrays.
#[derive(Clone, Copy)]
struct V3<S: Simd> {
    x: F<S>,
    y: F<S>,
    z: F<S>,
}

impl<S: Simd> V3<S> {
    #[inline(always)]
    fn splat(o: Ops<S>, v: Vec3) -> Self {
        Self {
            x: o.f(v.x),
            y: o.f(v.y),
            z: o.f(v.z),
        }
    }
    /// Vector `k` of `v`'s lanes.
    #[inline(always)]
    fn load(v: &Vec3Lanes, k: usize) -> Self {
        Self {
            x: vector::<S>(&v.x, k),
            y: vector::<S>(&v.y, k),
            z: vector::<S>(&v.z, k),
        }
    }
    #[inline(always)]
    fn store(self, v: &mut Vec3Lanes, k: usize) {
        *vector_mut::<S>(&mut v.x, k) = self.x;
        *vector_mut::<S>(&mut v.y, k) = self.y;
        *vector_mut::<S>(&mut v.z, k) = self.z;
    }
    #[inline(always)]
    fn sub(self, o: Ops<S>, b: Self) -> Self {
        Self {
            x: o.sub(self.x, b.x),
            y: o.sub(self.y, b.y),
            z: o.sub(self.z, b.z),
        }
    }
    #[inline(always)]
    fn add(self, o: Ops<S>, b: Self) -> Self {
        Self {
            x: o.add(self.x, b.x),
            y: o.add(self.y, b.y),
            z: o.add(self.z, b.z),
        }
    }
    #[inline(always)]
    fn scale(self, o: Ops<S>, s: F<S>) -> Self {
        Self {
            x: o.mul(self.x, s),
            y: o.mul(self.y, s),
            z: o.mul(self.z, s),
        }
    }
    #[inline(always)]
    fn sel(o: Ops<S>, m: M<S>, a: Self, b: Self) -> Self {
        Self {
            x: o.sel(m, a.x, b.x),
            y: o.sel(m, a.y, b.y),
            z: o.sel(m, a.z, b.z),
        }
    }
}

/// Vector `k` of `l`'s lanes.
#[inline(always)]
fn vector<S: Simd>(l: &Lanes, k: usize) -> F<S> {
    let _ = const { width::<S>() };
    S::as_simd_f32s(&l.0).0[k]
}

/// Vector `k` of `l`'s lanes, to write.
#[inline(always)]
fn vector_mut<S: Simd>(l: &mut Lanes, k: usize) -> &mut F<S> {
    let _ = const { width::<S>() };
    &mut S::as_mut_simd_f32s(&mut l.0).0[k]
}

/// Vector `k` of a mask's lanes.
#[inline(always)]
fn mask<S: Simd>(simd: S, m: &LaneMask, k: usize) -> M<S> {
    Ops::new(simd).mask_of(S::as_simd_u32s(m.words()).0[k])
}

/// Writes vector `k` of a mask's lanes.
#[inline(always)]
fn set_mask<S: Simd>(simd: S, m: &mut LaneMask, k: usize, v: M<S>) {
    S::as_mut_simd_u32s(m.words_mut()).0[k] = Ops::new(simd).words(v);
}

/// `phong_math::normalize` of one vector of lanes: `v` unchanged within
/// 6ε of unit length, `v·(1/√‖v‖²)` where `‖v‖²` is in its fast range, the
/// scalar function itself in the other `active` lanes. Also the lanes that
/// have a direction.
#[inline(always)]
fn normalize_vector<S: Simd>(o: Ops<S>, v: V3<S>, active: M<S>) -> (V3<S>, M<S>) {
    let c = o.c;
    let l2 = o.dot(v, v);
    let fast = o.and(o.ge(l2, o.k(&c.min_l2)), o.le(l2, o.k(&c.max)));
    let one = o.k(&c.one);
    let near_unit = o.le(o.abs(o.sub(l2, one)), o.k(&c.six_eps));
    let s = o.div(one, o.sqrt(l2));
    let mut out = V3::sel(o, near_unit, v, v.scale(o, s));
    let mut ok = fast;
    let slow = o.and_not(active, fast);
    if o.any(slow) {
        // Rare (lengths near underflow or overflow): through memory, lane
        // by lane, out of line.
        let mut lanes = SlowLanes {
            v: Vec3Lanes::ZERO,
            out: Vec3Lanes::ZERO,
            ok: LaneMask::NONE,
            slow: LaneMask::NONE,
        };
        v.store(&mut lanes.v, 0);
        out.store(&mut lanes.out, 0);
        set_mask(o.s, &mut lanes.ok, 0, ok);
        set_mask(o.s, &mut lanes.slow, 0, slow);
        lanes.normalize(width::<S>());
        out = V3::load(&lanes.out, 0);
        ok = mask(o.s, &lanes.ok, 0);
    }
    (out, ok)
}

/// The lanes of one vector that [`normalize_vector`] leaves to the scalar
/// function, in memory.
struct SlowLanes {
    v: Vec3Lanes,
    out: Vec3Lanes,
    ok: LaneMask,
    slow: LaneMask,
}

impl SlowLanes {
    /// `out` and `ok` of the first `width` lanes where `slow`, from
    /// `phong_math::normalize` of `v`.
    #[cold]
    #[inline(never)]
    fn normalize(&mut self, width: usize) {
        for i in 0..width {
            if self.slow.get(i)
                && let Some(u) = normalize(self.v.lane(i))
            {
                self.out.set_lane(i, u);
                self.ok.set(i);
            }
        }
    }
}

/// `x ≥ 1 → 1`, `x ≤ 0 or NaN → 0`, else `inner`: the policy shared by
/// every option.
#[inline(always)]
fn power_policy<S: Simd>(o: Ops<S>, x: F<S>, inner: F<S>) -> F<S> {
    let (zero, one) = (o.f(0.0), o.k(&o.c.one));
    o.sel(o.ge(x, one), one, o.sel(o.gt(x, zero), inner, zero))
}

/// Results below [`FLUSH_THRESHOLD`] become exactly 0.
#[inline(always)]
fn flush<S: Simd>(o: Ops<S>, p: F<S>) -> F<S> {
    o.sel(o.lt(p, o.k(&o.c.flush)), o.f(0.0), p)
}

/// `(e, m)` with `x = 2ᵉ·m`, `m ∈ [√½, √2)`, for finite `x > 0`
/// (subnormals lifted first); any other input gives some finite pair. The
/// exponent is built in `f32` from its integer parts (all exact, below 2⁹),
/// so it equals the integer computation converted.
#[inline(always)]
fn split_exponent<S: Simd>(o: Ops<S>, x: F<S>) -> (F<S>, F<S>) {
    const MANT_MASK: u32 = (1 << 23) - 1;
    let (s, c) = (o.s, o.c);
    let small = o.lt(x, o.k(&c.min_positive));
    let xl = o.sel(small, o.mul(x, o.k(&c.lift)), x);
    let lifted = o.sel(small, o.k(&c.lifted), o.f(0.0));
    let bits = o.bits(xl);
    let field = s.wrapping_dyn_shr_u32s(bits, o.u(23));
    let field = o.sub(
        o.float_of(s.or_u32s(field, o.u(MAGIC.to_bits()))),
        o.k(&c.magic),
    );
    let e = o.sub(o.sub(field, o.k(&c.e127)), lifted);
    let m = o.float_of(s.or_u32s(s.and_u32s(bits, o.u(MANT_MASK)), o.u(127 << 23)));
    let big = o.gt(m, o.k(&c.sqrt_2));
    let m = o.sel(big, o.mul(m, o.k(&c.half)), m);
    let e = o.add(e, o.sel(big, o.k(&c.one), o.f(0.0)));
    (e, m)
}

/// `2ʸ` for `y ∈ [−32, 0]` (other `y` are first replaced by 0): the
/// operations of the scalar `SpecularPower::Fast` path, in its order (see
/// `lanes::specular_power_lanes` for the formula).
#[inline(always)]
fn exp2_poly<S: Simd>(o: Ops<S>, y: F<S>) -> F<S> {
    let (s, c) = (o.s, o.c);
    let in_range = o.and(o.ge(y, o.k(&c.minus_32)), o.le(y, o.f(0.0)));
    let y = o.sel(in_range, y, o.f(0.0));
    // k = ⌈y − ½⌉ as in `lanes`: u = −(y − ½), k = −⌊u⌋.
    let u = o.neg(o.sub(y, o.k(&c.half)));
    let r = o.sub(o.add(u, o.k(&c.magic)), o.k(&c.magic));
    let floor_u = o.sel(o.gt(r, u), o.sub(r, o.k(&c.one)), r);
    let k = o.neg(floor_u);
    let f = o.mul(o.sub(y, k), o.k(&c.ln_2));
    // 1 + f·(1 + f·(P2 + f·(P3 + f·(P4 + f·(P5 + f·(P6 + f·P7)))))), inside out.
    let [p2, p3, p4, p5, p6, p7] = &c.p;
    let mut p = o.k(p7);
    for coefficient in [p6, p5, p4, p3, p2, &c.one, &c.one] {
        p = o.add(o.k(coefficient), o.mul(f, p));
    }
    // 2ᵏ from its exponent field k + 127 ∈ [94, 127], an exact small integer.
    let biased = o.add(o.sub(o.k(&c.e127), floor_u), o.k(&c.magic));
    let field = s.sub_u32s(o.bits(biased), o.u(MAGIC.to_bits()));
    let scale = o.float_of(s.wrapping_dyn_shl_u32s(field, o.u(23)));
    o.mul(p, scale)
}

const C1: f32 = 2.0 / core::f32::consts::LN_2;
const C3: f32 = C1 / 3.0;
const C5: f32 = C1 / 5.0;
const C7: f32 = C1 / 7.0;
const C9: f32 = C1 / 9.0;

/// `log₂ x` as `e + series(t)`, `t = (m − 1)/(m + 1)`, the odd series
/// through `t⁷` (`accurate = false`, the `Fast` option) or `t⁹`.
#[inline(always)]
fn log2_poly<S: Simd>(o: Ops<S>, x: F<S>, accurate: bool) -> F<S> {
    let c = o.c;
    let (e, m) = split_exponent(o, x);
    // m − 1 is exact (Sterbenz), so t keeps full relative accuracy near x = 1.
    let t = o.div(o.sub(m, o.k(&c.one)), o.add(m, o.k(&c.one)));
    let t2 = o.mul(t, t);
    let inner = if accurate {
        o.add(o.k(&c.c7), o.mul(t2, o.k(&c.c9)))
    } else {
        o.k(&c.c7)
    };
    let inner = o.add(o.k(&c.c5), o.mul(t2, inner));
    let inner = o.add(o.k(&c.c3), o.mul(t2, inner));
    let series = o.mul(t, o.add(o.k(&c.c1), o.mul(t2, inner)));
    o.add(e, series)
}

/// The power of one material on one vector of cosines: every option but
/// `Integer` (evaluated on whole [`Lanes`] by the caller), with the
/// policy.
#[inline(always)]
fn eval_power<S: Simd>(o: Ops<S>, x: F<S>, power: Power<f32>) -> F<S> {
    let zero = o.f(0.0);
    match power {
        Power::Powf(n) => {
            let y = o.mul(o.f(n), log2_poly(o, x, true));
            // 2ʸ < 2⁻³² = FLUSH_THRESHOLD exactly when y < −32 (also catches NaN).
            let r = o.sel(o.ge(y, o.k(&o.c.minus_32)), flush(o, exp2_poly(o, y)), zero);
            power_policy(o, x, r)
        }
        Power::Fast(n) => {
            let y = o.mul(o.f(n), log2_poly(o, x, false));
            let r = o.sel(o.ge(y, o.k(&o.c.minus_32)), exp2_poly(o, y), zero);
            power_policy(o, x, r)
        }
        Power::Schlick(n) => {
            let lobe = o.div(x, o.add(o.mul(o.f(n), o.sub(o.k(&o.c.one), x)), x));
            power_policy(o, x, flush(o, lobe))
        }
        // Not reached: `Integer` goes through `lanes::pow_integer`.
        Power::Integer(_) => zero,
    }
}

/// The power of one vector of cosines, every option: `Integer` through
/// `lanes::pow_integer` (in f64, on the vector's lanes put in whole lanes).
#[inline(always)]
fn power_vector<S: Simd>(o: Ops<S>, x: F<S>, power: Power<f32>) -> F<S> {
    if let Power::Integer(e) = power {
        let mut lanes = Lanes::ZERO;
        *vector_mut::<S>(&mut lanes, 0) = x;
        return vector::<S>(&pow_integer(lanes, e), 0);
    }
    eval_power(o, x, power)
}

/// `specular_power_lanes` of every lane: the vector form one lane at a
/// time (`pulp::Scalar`), `Integer` on the whole lanes.
#[inline(always)]
pub(crate) fn power_lanes(x: &Lanes, power: Power<f32>) -> Lanes {
    if let Power::Integer(e) = power {
        return pow_integer(*x, e);
    }
    let o = Ops::new(pulp::Scalar::new());
    Lanes(x.0.map(|x| eval_power(o, x, power)))
}

/// `2^(−32/n)·(1 − 10⁻⁴)`, the cosine below which `lanes::power_floor`
/// skips the power, with the same `2ʸ` as the lanes.
#[inline(always)]
pub(crate) fn exp2_scalar(y: f32) -> f32 {
    exp2_poly(Ops::new(pulp::Scalar::new()), y)
}

/// [`shade_lanes`](crate::shade_lanes) with the vector operations of
/// `simd`: the same equation, options, policy and bits, on every
/// instruction set (`pulp::x86::V3` for AVX2, `V4` for AVX-512,
/// `pulp::Scalar` for any CPU, which `shade_lanes` itself uses).
///
/// Call it from code compiled for `simd`'s instruction set (inside
/// `Simd::vectorize`, as `phong-raster` does, or any
/// `pulp::WithSimd::with_simd`); elsewhere its vector operations are not
/// inlined and it is slow, though still correct.
///
/// The lanes are lit one vector of `simd` after the other, every light on
/// each; a light's specular power is skipped for a vector in which no lit
/// lane reaches the power's flush floor (every such lane's power is 0).
///
/// ```
/// use glam::Vec3;
/// use phong_lighting::{
///     LaneMask, Light, Material, ShadeOptions, SurfaceLanes, Vec3Lanes, shade_lanes,
///     shade_lanes_with,
/// };
/// use pulp::{Simd, WithSimd};
///
/// /// The call as one operation, compiled for each instruction set.
/// struct Shade<'a>(&'a Material, &'a [Light], &'a SurfaceLanes);
///
/// impl WithSimd for Shade<'_> {
///     type Output = Vec3Lanes;
///     #[inline(always)]
///     fn with_simd<S: Simd>(self, simd: S) -> Vec3Lanes {
///         let options = ShadeOptions::default();
///         shade_lanes_with(simd, self.0, Vec3::splat(0.2), self.1, self.2, LaneMask::ALL, &options)
///     }
/// }
///
/// let m = Material { ks: Vec3::splat(0.5), shininess: 10.0, ..Material::default() };
/// let lights = [Light::Point { position: Vec3::new(1.0, 2.0, 3.0), intensity: Vec3::ONE }];
/// let points = SurfaceLanes {
///     position: Vec3Lanes::splat(Vec3::ZERO),
///     normal: Vec3Lanes::splat(Vec3::Z),
///     to_viewer: Vec3Lanes::splat(Vec3::new(0.0, 0.6, 0.8)),
/// };
/// // The widest instruction set this CPU has, chosen at run time.
/// let wide = pulp::Arch::new().dispatch(Shade(&m, &lights, &points));
/// let options = ShadeOptions::default();
/// let one_lane_at_a_time =
///     shade_lanes(&m, Vec3::splat(0.2), &lights, &points, LaneMask::ALL, &options);
/// assert_eq!(wide, one_lane_at_a_time);
/// ```
#[inline(always)]
#[must_use]
pub fn shade_lanes_with<S: Simd>(
    simd: S,
    material: &Material,
    ambient: Vec3,
    lights: &[Light],
    points: &SurfaceLanes,
    active: LaneMask,
    options: &ShadeOptions,
) -> Vec3Lanes {
    let m = material;
    let specular = match m.illum {
        Illum::Color => {
            return Vec3Lanes::select(active, Vec3Lanes::splat(m.kd), Vec3Lanes::ZERO);
        }
        Illum::Diffuse => false,
        Illum::Specular => m.ks != Vec3::ZERO,
    };
    let o = Ops::opaque(simd);
    let base = m.ke + m.ka * ambient;
    let power = Power::new(m.shininess, options.power);
    let floor = power_floor(power);
    let half = options.specular == SpecularModel::HalfVector;
    let mut out = Vec3Lanes::ZERO;
    for k in 0..LANES / width::<S>() {
        let act = mask(simd, &active, k);
        let p = V3::<S>::load(&points.position, k);
        let n = V3::<S>::load(&points.normal, k);
        let v = V3::<S>::load(&points.to_viewer, k);
        let n_dot_v = o.dot(n, v);
        let zero = V3::splat(o, Vec3::ZERO);
        let (mut diffuse, mut spec) = (zero, zero);
        for light in lights {
            let (l, has_direction, intensity) = match *light {
                Light::Point {
                    position,
                    intensity,
                } => {
                    let (l, ok) = normalize_vector(o, V3::splat(o, position).sub(o, p), act);
                    (l, ok, intensity)
                }
                Light::Directional {
                    to_light,
                    intensity,
                } => match normalize(to_light) {
                    Some(l) => (V3::splat(o, l), o.all_set(), intensity),
                    None => continue,
                },
            };
            let il = V3::splat(o, intensity);
            let n_dot_l = o.dot(n, l);
            // Also excludes a NaN from a non-finite normal.
            let lit = o.and(has_direction, o.gt(n_dot_l, o.f(0.0)));
            // ≤ 1 for unit vectors up to rounding, as in `shade`.
            let c = o.sel(o.lt(n_dot_l, o.f(1.0)), n_dot_l, o.f(1.0));
            diffuse = accumulate(o, lit, diffuse, c, il);
            if specular {
                let cos = if half {
                    let h = l.add(o, v);
                    let h2 = o.dot(h, h);
                    let s = o.div(o.add(n_dot_l, n_dot_v), o.sqrt(h2));
                    o.sel(o.gt(h2, o.f(f32::MIN_POSITIVE)), s, o.f(0.0))
                } else {
                    o.sub(o.mul(o.mul(n_dot_l, o.f(2.0)), n_dot_v), o.dot(l, v))
                };
                // Below `floor` every option but Schlick's flushes the
                // power to 0: skip the power when no lit lane reaches it
                // (the shiny case).
                if o.any(o.and(lit, o.ge(cos, o.f(floor)))) {
                    spec = accumulate(o, lit, spec, power_vector(o, cos, power), il);
                }
            }
        }
        V3::<S> {
            x: channel(
                o,
                base.x,
                m.kd.x,
                specular.then_some((m.ks.x, spec.x)),
                diffuse.x,
                act,
            ),
            y: channel(
                o,
                base.y,
                m.kd.y,
                specular.then_some((m.ks.y, spec.y)),
                diffuse.y,
                act,
            ),
            z: channel(
                o,
                base.z,
                m.kd.z,
                specular.then_some((m.ks.z, spec.z)),
                diffuse.z,
                act,
            ),
        }
        .store(&mut out, k);
    }
    out
}

/// `acc + t·Il` in the lanes where the light is `lit`, `acc` elsewhere.
#[inline(always)]
fn accumulate<S: Simd>(o: Ops<S>, lit: M<S>, acc: V3<S>, t: F<S>, il: V3<S>) -> V3<S> {
    V3 {
        x: o.sel(lit, o.add(acc.x, o.mul(t, il.x)), acc.x),
        y: o.sel(lit, o.add(acc.y, o.mul(t, il.y)), acc.y),
        z: o.sel(lit, o.add(acc.z, o.mul(t, il.z)), acc.z),
    }
}

/// One channel of the sum, `(base + kd·diffuse) + ks·specular` (the scalar
/// order), NaN → 0, inactive lanes 0.
#[inline(always)]
fn channel<S: Simd>(
    o: Ops<S>,
    base: f32,
    kd: f32,
    ks: Option<(f32, F<S>)>,
    d: F<S>,
    active: M<S>,
) -> F<S> {
    let lit = o.add(o.f(base), o.mul(d, o.f(kd)));
    let total = match ks {
        Some((ks, s)) => o.add(lit, o.mul(s, o.f(ks))),
        None => lit,
    };
    // A NaN is the one value not equal to itself.
    let finite = o.sel(o.s.equal_f32s(total, total), total, o.f(0.0));
    o.sel(active, finite, o.f(0.0))
}
