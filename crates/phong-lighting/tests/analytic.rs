//! Analytic truths of the lighting equation, for the f32 and the f64 path.

/// `xⁿ` by binary exponentiation in double-double arithmetic (Dekker's exact
/// product via `mul_add`): about 10⁻³⁰ relative for the exponents used here.
fn pow_double_double(x: f64, mut n: u32) -> (f64, f64) {
    let mul = |(ah, al): (f64, f64), (bh, bl): (f64, f64)| {
        let p = ah * bh;
        let e = ah.mul_add(bh, -p) + (ah * bl + al * bh);
        let s = p + e;
        (s, e - (s - p))
    };
    let (mut acc, mut base) = ((1.0, 0.0), (x, 0.0));
    while n > 0 {
        if n & 1 == 1 {
            acc = mul(acc, base);
        }
        base = mul(base, base);
        n >>= 1;
    }
    acc
}

/// One copy of the tests per precision.
macro_rules! analytic_tests {
    ($module:ident, $path:path, $t:ident, $V:ident) => {
        mod $module {
            use glam::$V;
            use $path::{
                FLUSH_THRESHOLD, Illum, Light, Material, ShadeOptions, SpecularModel, SpecularPower,
                SurfacePoint, shade, shade_clamped, specular_power,
            };

            const MODELS: [SpecularModel; 2] =
                [SpecularModel::Reflection, SpecularModel::HalfVector];
            const POWERS: [SpecularPower; 4] = [
                SpecularPower::Powf,
                SpecularPower::Integer,
                SpecularPower::Fast,
                SpecularPower::Schlick,
            ];
            /// Exponents from the lecture (5, 10, 500) and the hard ends.
            const EXPONENTS: [$t; 9] = [0.0, 0.5, 1.0, 5.0, 10.0, 32.0, 76.8, 500.0, 1e4];
            /// A few ULP of a sum of three products of values in [0, 1].
            const EPS: $t = 8.0 * $t::EPSILON;

            fn all_options() -> impl Iterator<Item = ShadeOptions> {
                MODELS.into_iter().flat_map(|specular| {
                    POWERS
                        .into_iter()
                        .map(move |power| ShadeOptions { specular, power })
                })
            }

            fn plastic(n: $t) -> Material {
                Material {
                    ka: $V::new(0.1, 0.2, 0.3),
                    kd: $V::new(0.5, 0.4, 0.3),
                    ks: $V::new(0.7, 0.6, 0.5),
                    ke: $V::ZERO,
                    shininess: n,
                    illum: Illum::Specular,
                }
            }

            fn at_origin(normal: $V, to_viewer: $V) -> SurfacePoint {
                SurfacePoint {
                    position: $V::ZERO,
                    normal,
                    to_viewer,
                }
            }

            fn sun(to_light: $V, intensity: $V) -> Light {
                Light::Directional {
                    to_light,
                    intensity,
                }
            }

            /// Every channel of `got` within `tol` of `want` (`what` names the case).
            fn assert_near(got: $V, want: $V, tol: $t, what: &str) {
                assert!(
                    (got - want).abs().max_element() <= tol,
                    "{what}: {got} vs {want}"
                );
            }

            const IA: $V = $V::new(0.25, 0.5, 1.0);
            const IL: $V = $V::new(0.9, 0.8, 0.7);

            #[test]
            fn light_along_normal_gives_exactly_kd_il_diffuse() {
                let m = Material {
                    ks: $V::ZERO,
                    ..plastic(1.0)
                };
                // Viewer off to the side: only the diffuse term is tested here.
                let p = at_origin($V::Z, $V::X);
                for options in all_options() {
                    let i = shade(&m, $V::ZERO, &[sun($V::Z, IL)], &p, &options);
                    assert_eq!(i, m.kd * IL, "{options:?}");
                }
                // A point light straight above, any distance.
                for h in [1e-3, 1.0, 7.0, 1e6] {
                    let lamp = Light::Point {
                        position: $V::new(0.0, 0.0, h),
                        intensity: IL,
                    };
                    let i = shade(&m, $V::ZERO, &[lamp], &p, &ShadeOptions::default());
                    assert_eq!(i, m.kd * IL, "height {h}");
                }
            }

            #[test]
            fn grazing_and_below_horizon_light_gives_ambient_only() {
                for n in EXPONENTS {
                    let m = plastic(n);
                    for options in all_options() {
                        for to_light in [
                            $V::X,
                            -$V::Z,
                            $V::new(1.0, 0.0, -1e-3),
                            $V::new(0.3, -0.4, -0.8),
                        ] {
                            for to_viewer in [$V::Z, $V::X, $V::new(-1.0, 0.0, 1.0).normalize()] {
                                let p = at_origin($V::Z, to_viewer);
                                let i = shade(&m, IA, &[sun(to_light, IL)], &p, &options);
                                assert_eq!(
                                    i,
                                    m.ka * IA,
                                    "n {n} {options:?} L {to_light} V {to_viewer}"
                                );
                            }
                        }
                    }
                }
            }

            #[test]
            fn viewer_along_r_gives_the_full_specular_term() {
                // L and V symmetric about N = z: R = V exactly for every angle where
                // the components are exact (angles of the form atan(a/b) with small a, b
                // are not needed: 3-4-5 triangles give exact unit vectors).
                let l = $V::new(0.6, 0.0, 0.8);
                let v = $V::new(-0.6, 0.0, 0.8);
                for n in EXPONENTS {
                    let m = plastic(n);
                    let p = at_origin($V::Z, v);
                    for power in POWERS {
                        let options = ShadeOptions {
                            specular: SpecularModel::Reflection,
                            power,
                        };
                        let i = shade(&m, $V::ZERO, &[sun(l, IL)], &p, &options);
                        let expected = m.kd * IL * 0.8 + m.ks * IL;
                        // R·V = 2(0.8)(0.64 − 0.36 ... ) is 1 up to rounding; (1 − ε)ⁿ for n = 1e4
                        // differs from 1 by up to n·ε.
                        let tol = (1.0 + n) * 4.0 * $t::EPSILON;
                        assert_near(i, expected, tol, &format!("n {n} {power:?}"));
                    }
                }
            }

            /// "Only lights with L·N > 0 contribute": a light exactly at the
            /// horizon (L·N = 0) adds nothing, although its mirror direction
            /// R = −L and its half vector both lean towards this viewer
            /// (R·V = 0.6, N·H = 0.89), and a point light behind the surface
            /// adds nothing either.
            #[test]
            fn light_at_the_horizon_contributes_nothing() {
                let m = Material {
                    ke: $V::new(0.05, 0.0, 0.1),
                    ..plastic(1.0)
                };
                let p = SurfacePoint {
                    position: $V::new(3.0, -2.0, 5.0),
                    normal: $V::Z,
                    to_viewer: $V::new(-0.6, 0.0, 0.8),
                };
                let base = m.ke + m.ka * IA;
                let horizon = [
                    sun($V::X, IL),
                    Light::Point {
                        position: p.position + $V::new(4.0, 0.0, 0.0),
                        intensity: IL,
                    },
                    Light::Point {
                        position: p.position - $V::new(0.0, 0.0, 1.0),
                        intensity: IL,
                    },
                ];
                for options in all_options() {
                    for light in horizon {
                        let i = shade(&m, IA, &[light], &p, &options);
                        assert_eq!(i, base, "{light:?} {options:?}");
                    }
                }
            }

            #[test]
            fn mirror_direction_gives_exactly_ks_il_for_every_n() {
                // L = V = N: R·V = 1 and N·H = 1 exactly.
                for n in EXPONENTS {
                    let m = Material {
                        kd: $V::ZERO,
                        ..plastic(n)
                    };
                    for options in all_options() {
                        let i = shade(
                            &m,
                            $V::ZERO,
                            &[sun($V::Z, IL)],
                            &at_origin($V::Z, $V::Z),
                            &options,
                        );
                        assert_eq!(i, m.ks * IL, "n {n} {options:?}");
                    }
                }
            }

            /// The documented error of each option against the exact `xⁿ`,
            /// relative (`docs/lighting.md`, `specular_power`). Schlick is a
            /// different function: it is compared with its own closed form,
            /// which it evaluates with four roundings.
            fn power_bound(power: SpecularPower, n: f64) -> f64 {
                let eps = $t::EPSILON as f64;
                match power {
                    SpecularPower::Powf => 2.0 * eps,
                    SpecularPower::Integer if eps > 1e-10 => 2.0 * eps,
                    SpecularPower::Integer => (4.0 + n) * eps,
                    SpecularPower::Fast => 1e-5,
                    SpecularPower::Schlick => 4.0 * eps,
                    other => panic!("no bound stated for {other:?}"),
                }
            }

            /// The exact value of the option's function at `x`, in f64.
            fn power_closed_form(x: f64, n: f64, power: SpecularPower) -> f64 {
                match power {
                    SpecularPower::Schlick => x / (n * (1.0 - x) + x),
                    _ => x.powf(n),
                }
            }

            /// Its slope at `x` (for the error carried in from a rounded cosine).
            fn power_slope(x: f64, n: f64, power: SpecularPower) -> f64 {
                match power {
                    SpecularPower::Schlick => n / (n * (1.0 - x) + x).powi(2),
                    _ => n * x.powf(n - 1.0),
                }
            }

            #[test]
            fn phong_and_blinn_agree_where_they_must() {
                // L = V = N: both cosines are 1, both terms are ks·Il exactly.
                for n in EXPONENTS {
                    let m = plastic(n);
                    let p = at_origin($V::Z, $V::Z);
                    for power in POWERS {
                        let [phong, blinn] = MODELS.map(|specular| {
                            shade(&m, IA, &[sun($V::Z, IL)], &p, &ShadeOptions { specular, power })
                        });
                        assert_eq!(phong, blinn, "n {n} {power:?}");
                        assert_eq!(phong, m.ka * IA + m.kd * IL + m.ks * IL, "n {n} {power:?}");
                    }
                }
            }

            #[test]
            fn phong_and_blinn_differ_at_60_degrees_as_the_closed_form_says() {
                // L = N = z, V at 60° from N in the xz-plane. Phong: R = 2(L·N)N − L = N
                // exactly, so R·V = V.z = ½ exactly. Blinn: H = unit(L + V) is at 30°,
                // N·H = (1 + V.z)/|L + V| = cos 30° = √3/2 (taken below from the rounded
                // V.x, exactly in f64). Diffuse: kd·Il·(L·N) = kd·Il.
                let v = $V::new((3.0 as $t).sqrt() / 2.0, 0.0, 0.5);
                let vx = v.x as f64;
                let cos_h = 1.5 / (vx * vx + 2.25).sqrt();
                let p = at_origin($V::Z, v);
                let eps = $t::EPSILON as f64;
                for n in EXPONENTS {
                    let m = plastic(n);
                    let nf = n as f64;
                    for power in POWERS {
                        let [phong, blinn] = [(SpecularModel::Reflection, 0.5, 0.0), (SpecularModel::HalfVector, cos_h, 4.0 * eps)]
                            .map(|(specular, cos, d_cos): (SpecularModel, f64, f64)| {
                                let got = shade(&m, IA, &[sun($V::Z, IL)], &p, &ShadeOptions { specular, power });
                                // The documented relative error of the option, the error
                                // carried in from the computed cosine (H is normalised:
                                // 4ε per component, and N·H = H.z), and the flush: a
                                // term below FLUSH_THRESHOLD may come out as 0.
                                let exact = power_closed_form(cos, nf, power);
                                let tol = power_bound(power, nf) * exact
                                    + power_slope(cos, nf, power) * d_cos
                                    + FLUSH_THRESHOLD as f64;
                                for c in 0..3 {
                                    let ks_il = (m.ks[c] * IL[c]) as f64;
                                    let rest = (m.ka[c] * IA[c] + m.kd[c] * IL[c]) as f64;
                                    let expected = rest + ks_il * if exact < FLUSH_THRESHOLD as f64 { 0.0 } else { exact };
                                    // The three-term sum rounds: EPS of a sum of values in [0, 1].
                                    let err = (got[c] as f64 - expected).abs();
                                    assert!(
                                        err <= ks_il * tol + EPS as f64,
                                        "n {n} {specular:?} {power:?} channel {c}: {} vs {expected}",
                                        got[c]
                                    );
                                }
                                (got, exact)
                            });
                        // Where either term survives the flush, the two models must differ
                        // (½ⁿ against (√3/2)ⁿ, or Schlick's 1/(n + 1) against its value at √3/2).
                        if n > 0.0 && blinn.1 >= 2.0 * FLUSH_THRESHOLD as f64 {
                            assert!(blinn.0.x > phong.0.x, "n {n} {power:?}: Blinn {} vs Phong {}", blinn.0, phong.0);
                        }
                    }
                }
            }

            #[test]
            fn opposite_light_and_viewer_has_no_half_vector() {
                // L = −V with L·N > 0 means the viewer is below the surface; H is undefined.
                let l = $V::new(0.6, 0.0, 0.8);
                let p = at_origin($V::Z, -l);
                let m = plastic(10.0);
                let options = ShadeOptions {
                    specular: SpecularModel::HalfVector,
                    power: SpecularPower::Powf,
                };
                let i = shade(&m, IA, &[sun(l, IL)], &p, &options);
                assert_eq!(i, m.ka * IA + m.kd * IL * 0.8, "diffuse only, no NaN");
            }

            #[test]
            fn lights_add() {
                let m = plastic(20.0);
                let p = SurfacePoint {
                    position: $V::new(0.5, -1.0, 2.0),
                    normal: $V::new(0.0, 0.6, 0.8),
                    to_viewer: $V::new(0.48, 0.6, 0.64),
                };
                let a = sun($V::new(1.0, 2.0, 3.0), IL);
                let b = Light::Point {
                    position: $V::new(-3.0, 4.0, 5.0),
                    intensity: $V::new(0.3, 0.2, 0.1),
                };
                for options in all_options() {
                    let both = shade(&m, IA, &[a, b], &p, &options);
                    let only_a = shade(&m, IA, &[a], &p, &options);
                    let only_b = shade(&m, IA, &[b], &p, &options);
                    let ambient = shade(&m, IA, &[], &p, &options);
                    assert_eq!(ambient, m.ka * IA, "no lights: ambient");
                    let sum = only_a + only_b - ambient;
                    assert_near(both, sum, EPS, &format!("{options:?}"));
                }
            }

            #[test]
            fn n_zero_gives_the_full_specular_wherever_it_is_defined() {
                let m = Material {
                    kd: $V::ZERO,
                    ..plastic(0.0)
                };
                let l = $V::new(0.6, 0.0, 0.8);
                for options in all_options() {
                    // R·V > 0: term = ks·Il.
                    let p = at_origin($V::Z, $V::new(0.0, 0.6, 0.8));
                    assert_eq!(
                        shade(&m, $V::ZERO, &[sun(l, IL)], &p, &options),
                        m.ks * IL,
                        "{options:?}"
                    );
                }
                // R·V < 0 (V on the light's side, far from R): 0, not 0⁰ = 1.
                let p = at_origin($V::Z, $V::new(0.96, 0.0, 0.28));
                let r_dot_v: $t = 2.0 * 0.8 * 0.28 - (0.6 * 0.96 + 0.8 * 0.28);
                assert!(r_dot_v <= 0.0, "the test geometry has R·V ≤ 0");
                let options = ShadeOptions::default();
                assert_eq!(
                    shade(&m, $V::ZERO, &[sun(l, IL)], &p, &options),
                    $V::ZERO,
                    "R·V ≤ 0"
                );
            }

            #[test]
            fn huge_n_gives_the_known_power() {
                // (cos 0.5°)^10000 = exp(10⁴·ln cos θ), ln cos θ = −θ²/2 − θ⁴/12 − …,
                // θ = π/360: exp(−0.380771…) = 0.683330 5… (the series by hand; the
                // issue's 0.683259 is off in the fifth digit). f64 powf agrees to 1e-11
                // (x is within 2⁻⁵³ of cos θ, which moves xⁿ by ≤ n·2⁻⁵³ ≈ 1e-12).
                let x: f64 = 0.5f64.to_radians().cos();
                let exact = x.powf(1e4);
                assert!(
                    (exact - 0.683_330_5).abs() < 1e-7,
                    "reference value {exact}"
                );
                let n: $t = 1e4;
                // The option is judged against the exact power of the rounded input:
                // x rounded to f32 moves xⁿ by up to n·|Δx| ≈ 6e-4, which is the
                // input's error, not the option's. (x as $t)^10⁴ by squaring in
                // double-double is exact to ~10⁻³⁰.
                let xt = x as $t;
                let (hi, lo) = super::pow_double_double(xt as f64, 10_000);
                for power in [
                    SpecularPower::Powf,
                    SpecularPower::Integer,
                    SpecularPower::Fast,
                ] {
                    let got = specular_power(xt, n, power) as f64;
                    let err = ((got - hi) - lo).abs();
                    let tol = power_bound(power, 1e4) * hi;
                    assert!(err <= tol, "{power:?}: {got} vs {hi}: error {err:e} > {tol:e}");
                }
            }

            #[test]
            fn zero_normal_gives_emission_and_ambient_only() {
                let m = Material {
                    ke: $V::new(0.01, 0.02, 0.03),
                    ..plastic(10.0)
                };
                let lights = [
                    sun($V::Z, IL),
                    Light::Point {
                        position: $V::ONE,
                        intensity: IL,
                    },
                ];
                for options in all_options() {
                    let i = shade(&m, IA, &lights, &at_origin($V::ZERO, $V::Z), &options);
                    assert_eq!(i, m.ke + m.ka * IA, "{options:?}");
                }
            }

            #[test]
            fn a_light_without_direction_contributes_nothing() {
                let m = plastic(10.0);
                let p = at_origin($V::Z, $V::Z);
                let at_point = Light::Point {
                    position: $V::ZERO,
                    intensity: IL,
                };
                let zero_dir = sun($V::ZERO, IL);
                for options in all_options() {
                    assert_eq!(
                        shade(&m, IA, &[at_point, zero_dir], &p, &options),
                        m.ka * IA,
                        "{options:?}"
                    );
                }
            }

            #[test]
            fn illum_selects_the_terms() {
                let m = Material {
                    ke: $V::new(0.05, 0.0, 0.0),
                    ..plastic(10.0)
                };
                let lights = [sun($V::Z, IL)];
                let p = at_origin($V::Z, $V::Z);
                let o = ShadeOptions::default();
                let color = Material {
                    illum: Illum::Color,
                    ..m
                };
                assert_eq!(
                    shade(&color, IA, &lights, &p, &o),
                    m.kd,
                    "illum 0: kd, no ke"
                );
                let diffuse = Material {
                    illum: Illum::Diffuse,
                    ..m
                };
                assert_eq!(
                    shade(&diffuse, IA, &lights, &p, &o),
                    m.ke + m.ka * IA + m.kd * IL,
                    "illum 1"
                );
                assert_eq!(
                    shade(&m, IA, &lights, &p, &o),
                    m.ke + m.ka * IA + m.kd * IL + m.ks * IL,
                    "illum 2"
                );
                let dull = Material { ks: $V::ZERO, ..m };
                assert_eq!(
                    shade(&dull, IA, &lights, &p, &o),
                    shade(&diffuse, IA, &lights, &p, &o),
                    "ks = 0"
                );
            }

            #[test]
            fn clamped_is_clamped() {
                let m = plastic(1.0);
                let strong = [sun($V::Z, $V::splat(10.0))];
                let p = at_origin($V::Z, $V::Z);
                let o = ShadeOptions::default();
                assert!(
                    shade(&m, IA, &strong, &p, &o).max_element() > 1.0,
                    "unclamped exceeds 1"
                );
                assert_eq!(shade_clamped(&m, IA, &strong, &p, &o), $V::ONE, "clamped");
                let negative = [sun($V::Z, $V::splat(-1.0))];
                assert_eq!(
                    shade_clamped(&Material { ka: $V::ZERO, ..m }, IA, &negative, &p, &o),
                    $V::ZERO,
                    "clamped below"
                );
            }
        }
    };
}

analytic_tests!(f32_path, phong_lighting, f32, Vec3);
analytic_tests!(f64_path, phong_lighting::f64, f64, DVec3);
