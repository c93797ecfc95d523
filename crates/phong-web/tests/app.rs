//! The page's state, natively: its scene file renders its pixels, the sphere
//! is where the camera puts it, every control changes what it should, and
//! bad input is refused with a message that names it.

use std::path::Path;

use phong_lighting::SpecularModel;
use phong_raster::{Renderer, Shading};
use phong_web::{App, MODELS, MeshChoice, read_embedded};
use proptest::prelude::*;

/// `phong render` of the page's scene file, as RGBA8: the scene file read
/// back by `phong-scene` and drawn with the options it asks for.
fn render_scene_file(app: &App) -> Vec<u8> {
    let json = app.scene_json();
    // The embedded models' files, served by name as the page serves them.
    let loaded = phong_scene::parse(&json, "page.json", Path::new(""), read_embedded)
        .unwrap_or_else(|e| panic!("the page's scene file loads: {e}\n{json}"));
    let o = &loaded.options;
    let mut rgba = vec![0; 4 * o.width as usize * o.height as usize];
    Renderer::new(o)
        .and_then(|mut r| r.render_rgba8(&loaded.scene, o, &mut rgba))
        .expect("the scene file renders");
    rgba
}

fn small_app() -> App {
    let mut app = App::new().expect("the starting scene builds");
    app.set_size(160, 120).expect("a valid size");
    app
}

fn background(app: &App) -> [u8; 4] {
    let json: serde_like::Scene = serde_like::parse(&app.scene_json());
    json.background
}

/// Just enough of the scene file to read the background and the camera,
/// without the crate under test.
mod serde_like {
    pub(super) struct Scene {
        pub(super) background: [u8; 4],
        pub(super) eye_distance: f64,
        pub(super) fovy_deg: f64,
    }

    fn numbers_after(json: &str, key: &str, n: usize) -> Vec<f64> {
        let start = json
            .find(key)
            .unwrap_or_else(|| panic!("{key} in the scene file"))
            + key.len();
        json[start..]
            .split(|c: char| !(c.is_ascii_digit() || c == '.' || c == '-' || c == 'e'))
            .filter(|s| !s.is_empty() && s.parse::<f64>().is_ok())
            .take(n)
            .map(|s| s.parse().expect("a number"))
            .collect()
    }

    pub(super) fn parse(json: &str) -> Scene {
        let bg = numbers_after(json, "\"background\"", 3);
        let eye = numbers_after(json, "\"eye\"", 3);
        let target = numbers_after(json, "\"target\"", 3);
        #[expect(
            clippy::cast_possible_truncation,
            clippy::cast_sign_loss,
            reason = "in [0, 255]"
        )]
        let q = |v: f64| (255.0 * v).round() as u8;
        Scene {
            background: [q(bg[0]), q(bg[1]), q(bg[2]), 255],
            eye_distance: ((eye[0] - target[0]).powi(2)
                + (eye[1] - target[1]).powi(2)
                + (eye[2] - target[2]).powi(2))
            .sqrt(),
            fovy_deg: numbers_after(json, "\"fovy_deg\"", 1)[0],
        }
    }
}

fn pixel(rgba: &[u8], width: usize, x: usize, y: usize) -> [u8; 4] {
    let i = 4 * (y * width + x);
    [rgba[i], rgba[i + 1], rgba[i + 2], rgba[i + 3]]
}

#[test]
fn the_embedded_files_are_served_by_name_and_nothing_else() {
    for m in MODELS {
        let obj = read_embedded(&Path::new("models").join(m.file)).expect("the OBJ");
        assert_eq!(obj, m.obj, "{}", m.file);
        for (file, bytes) in m.mtl {
            assert_eq!(
                read_embedded(Path::new(file)).expect("the MTL"),
                *bytes,
                "{file}"
            );
        }
    }
    let e = read_embedded(Path::new("nope.obj")).expect_err("no such model");
    assert_eq!(e.kind(), std::io::ErrorKind::NotFound, "{e}");
}

#[test]
fn the_scene_file_renders_the_pages_pixels_for_every_control() {
    let mut app = small_app();
    let check = |app: &mut App, what: &str| {
        let page = app.render(0, None).expect("renders").to_vec();
        assert!(
            page == render_scene_file(app),
            "{what}: the scene file draws other pixels than the page"
        );
    };
    check(&mut app, "the starting view");
    for s in Shading::ALL {
        app.set_shading(s);
        check(&mut app, s.name());
    }
    app.set_specular(SpecularModel::HalfVector);
    app.set_material(7).expect("a built-in material");
    app.set_coefficients(0.5, 1.7, 2.0, 12.5).expect("in range");
    app.set_camera(123.0, -40.0, 2.5).expect("in range");
    app.set_light(-70.0, 60.0).expect("in range");
    check(
        &mut app,
        "half vector, material 7, sliders, camera and light moved",
    );
    for choice in [
        MeshChoice::Icosphere(0),
        MeshChoice::UvSphere(6, 12),
        MeshChoice::Model(0),
        MeshChoice::Model(1),
        MeshChoice::Model(2),
    ] {
        app.set_mesh(choice).expect("the mesh builds");
        check(&mut app, &format!("{choice:?}"));
    }
}

#[test]
fn the_sphere_is_where_the_camera_puts_it() {
    let mut app = small_app();
    let scene = serde_like::parse(&app.scene_json());
    let bg = background(&app);
    let (w, h) = (160usize, 120usize);
    // The unit sphere's silhouette radius in pixels, from the camera alone.
    let r = (1.0 / scene.eye_distance).asin().tan() / (scene.fovy_deg.to_radians() / 2.0).tan()
        * h as f64
        / 2.0;
    for s in [Shading::Flat, Shading::Gouraud, Shading::Phong] {
        let rgba = app.render(0, Some(s)).expect("renders").to_vec();
        for y in 0..h {
            for x in 0..w {
                let d = ((x as f64 + 0.5 - w as f64 / 2.0).powi(2)
                    + (y as f64 + 0.5 - h as f64 / 2.0).powi(2))
                .sqrt();
                let px = pixel(&rgba, w, x, y);
                if d < 0.9 * r {
                    assert_ne!(px, bg, "{s:?}: ({x}, {y}) inside the sphere is background");
                } else if d > 1.1 * r {
                    assert_eq!(
                        px, bg,
                        "{s:?}: ({x}, {y}) outside the sphere is not background"
                    );
                }
            }
        }
    }
}

#[test]
fn each_control_changes_the_image() {
    let mut app = small_app();
    app.set_mesh(MeshChoice::Icosphere(1)).expect("builds");
    let before = app.render(0, None).expect("renders").to_vec();
    let changed = |app: &mut App, what: &str, f: &dyn Fn(&mut App)| {
        f(app);
        let now = app.render(0, None).expect("renders").to_vec();
        assert_ne!(now, before, "{what} changed nothing");
        now
    };
    for s in [Shading::Flat, Shading::Gouraud] {
        changed(&mut app, s.name(), &|a| a.set_shading(s));
        app.set_shading(Shading::Phong);
    }
    changed(&mut app, "half vector", &|a| {
        a.set_specular(SpecularModel::HalfVector)
    });
    app.set_specular(SpecularModel::Reflection);
    changed(&mut app, "ks", &|a| {
        a.set_coefficients(1.0, 1.0, 0.0, 51.2).expect("ok")
    });
    app.set_material(4).expect("a material");
    changed(&mut app, "camera", &|a| {
        a.set_camera(40.0, 20.0, 3.2).expect("ok")
    });
    changed(&mut app, "light", &|a| {
        a.set_light(-60.0, 10.0).expect("ok")
    });
    // A crease angle below the icosphere's dihedral angles facets it; 180° restores it.
    let mut app = small_app();
    app.set_mesh(MeshChoice::Icosphere(1)).expect("builds");
    let smooth = app.render(0, None).expect("renders").to_vec();
    app.set_crease(10.0).expect("an angle");
    assert!(app.crease_active(), "10° is a crease angle");
    assert_eq!(app.triangles(), 80, "splitting keeps the triangles");
    let creased = app.render(0, None).expect("renders").to_vec();
    assert_ne!(creased, smooth, "the crease angle changed nothing");
    app.set_crease(180.0).expect("off");
    assert!(!app.crease_active(), "180° is off");
    let restored = app.render(0, None).expect("renders").to_vec();
    assert_eq!(restored, smooth, "180° gives the sphere's own normals back");
}

#[test]
fn the_side_by_side_panels_are_the_three_techniques() {
    let mut app = small_app();
    let panels: Vec<Vec<u8>> = [Shading::Flat, Shading::Gouraud, Shading::Phong]
        .into_iter()
        .enumerate()
        .map(|(p, s)| app.render(p, Some(s)).expect("renders").to_vec())
        .collect();
    for (p, s) in [Shading::Flat, Shading::Gouraud, Shading::Phong]
        .into_iter()
        .enumerate()
    {
        app.set_shading(s);
        assert_eq!(
            app.render(0, None).expect("renders"),
            panels[p].as_slice(),
            "panel {p} is {s:?}"
        );
        assert_eq!(
            app.panel(p),
            panels[p].as_slice(),
            "panel {p} keeps its image"
        );
    }
    assert_ne!(panels[0], panels[1], "flat and Gouraud differ");
    assert_ne!(panels[1], panels[2], "Gouraud and Phong differ");
}

#[test]
fn bad_input_is_refused_with_its_value_and_changes_nothing() {
    let mut app = small_app();
    let before = app.render(0, None).expect("renders").to_vec();
    let json = app.scene_json();
    let cases: Vec<(Result<(), String>, &str)> = vec![
        (app.set_size(0, 10), "0×10"),
        (app.set_size(10, 5000), "10×5000"),
        (app.set_material(29), "material 29"),
        (app.set_coefficients(f64::NAN, 1.0, 1.0, 1.0), "finite"),
        (app.set_coefficients(5.0, 1.0, 1.0, 1.0), "ka×5"),
        (app.set_coefficients(1.0, 1.0, 1.0, -1.0), "n -1"),
        (app.set_camera(0.0, 90.0, 3.0), "pitch 90"),
        (app.set_camera(0.0, 0.0, 1.0), "distance 1"),
        (app.set_camera(f64::INFINITY, 0.0, 3.0), "finite"),
        (app.set_light(0.0, 90.0), "elevation 90"),
        (app.set_mesh(MeshChoice::Icosphere(7)), "level 7"),
        (app.set_mesh(MeshChoice::UvSphere(1, 3)), "rings"),
        (app.set_mesh(MeshChoice::Model(3)), "model 3"),
        (app.set_crease(0.0), "0°"),
        (app.set_crease(f64::NAN), "finite"),
        (app.render(3, None).map(|_| ()), "panel 3"),
    ];
    for (result, needle) in cases {
        let message = result.expect_err(needle);
        assert!(
            message.contains(needle),
            "the message names {needle}: {message}"
        );
    }
    assert_eq!(
        app.scene_json(),
        json,
        "refused input left the scene file alone"
    );
    assert_eq!(
        app.render(0, None).expect("renders"),
        before.as_slice(),
        "and the image"
    );
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, ..ProptestConfig::default() })]

    /// Any orbit in range looks at the sphere: the centre pixel is the sphere
    /// (lit at least by the ambient term), a corner is background unless the
    /// sphere is close enough to cover it.
    #[test]
    fn any_camera_and_light_in_range_show_the_sphere(
        yaw in -1.0e4f64..1.0e4, pitch in -85.0f64..=85.0, distance in 1.2f64..=20.0,
        azimuth in -720.0f64..720.0, elevation in -89.0f64..=89.0,
    ) {
        let mut app = App::new().expect("builds");
        app.set_size(32, 24).expect("a valid size");
        app.set_camera(yaw, pitch, distance).expect("in range");
        app.set_light(azimuth, elevation).expect("in range");
        let bg = background(&app);
        let rgba = app.render(0, None).expect("renders").to_vec();
        prop_assert_ne!(pixel(&rgba, 32, 16, 12), bg, "the centre is the sphere");
        // The corner's direction from the view axis, against the sphere's
        // angular radius asin(1/d): background when the sphere is well
        // inside it, the sphere when it is well outside.
        let scene = serde_like::parse(&app.scene_json());
        let t = (scene.fovy_deg.to_radians() / 2.0).tan();
        let corner = (t * (1.0 + (32.0f64 / 24.0).powi(2)).sqrt()).atan();
        let sphere = (1.0 / distance).asin();
        if sphere < 0.9 * corner {
            prop_assert_eq!(pixel(&rgba, 32, 0, 0), bg, "the corner is background");
        } else if sphere > 1.1 * corner {
            prop_assert_ne!(pixel(&rgba, 32, 0, 0), bg, "the sphere covers the corner");
        }
    }

    /// The sliders accept exactly their ranges; outside them nothing changes.
    #[test]
    fn coefficients_outside_their_ranges_are_refused(
        ka in -1.0f64..5.0, kd in -1.0f64..5.0, ks in -1.0f64..5.0, n in -10.0f64..10_010.0,
    ) {
        let mut app = App::new().expect("builds");
        let before = app.material();
        let in_range = [ka, kd, ks].iter().all(|s| (0.0..=4.0).contains(s)) && (0.0..=10_000.0).contains(&n);
        let result = app.set_coefficients(ka, kd, ks, n);
        prop_assert_eq!(result.is_ok(), in_range, "accepted iff in range: {:?}", result);
        if in_range {
            #[expect(clippy::cast_possible_truncation, reason = "the format's f64 → f32")]
            let expected = n as f32;
            prop_assert_eq!(app.material().shininess, expected, "n is the slider's");
        } else {
            prop_assert_eq!(app.material(), before, "a refused value changes nothing");
        }
    }
}
