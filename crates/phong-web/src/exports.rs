//! The functions the page's JavaScript calls: plain `extern "C"` exports of
//! numbers and pointers into this module's memory, so a twenty-line loader
//! (`web/phong.js`) needs no generated bindings.
//!
//! This is the crate's only `unsafe` code, and the only unsafe thing in it
//! is `#[unsafe(no_mangle)]`: exporting a function under its own name is
//! unsafe because two items of one name in a link would clash. Every export
//! is named `phong_*`, a prefix no other crate of the module uses (the page's
//! module is this crate and its Rust dependencies only), which is the
//! `SAFETY` argument of each item below. No export dereferences a pointer:
//! the page reads the buffers through the pointers and lengths returned here,
//! which stay valid until the next call that renders or resizes.
//!
//! Status codes: 0 = done, 1 = refused (the reason is in the text buffer,
//! [`phong_text_ptr`] / the length returned by [`phong_error`]).
#![allow(
    unsafe_code,
    reason = "#[unsafe(no_mangle)] on the page's exports; nothing else is unsafe here"
)]

use std::cell::RefCell;

use phong_lighting::{SpecularModel, builtin_materials};
use phong_raster::Shading;

use crate::app::{App, MODELS, MeshChoice};

thread_local! {
    /// The page's state (wasm32 has one thread; natively, one per thread).
    static APP: RefCell<Option<App>> = const { RefCell::new(None) };
    /// Text handed to the page: a name, the scene JSON, the last error.
    static TEXT: RefCell<String> = const { RefCell::new(String::new()) };
}

/// Puts `text` into the text buffer and returns its length in bytes.
fn put_text(text: &str) -> u32 {
    TEXT.with_borrow_mut(|t| {
        t.clear();
        t.push_str(text);
        u32::try_from(t.len()).unwrap_or(u32::MAX)
    })
}

/// Runs `f` on the state (made on first use) and turns its result into a status code.
fn with_app(f: impl FnOnce(&mut App) -> Result<(), String>) -> i32 {
    APP.with_borrow_mut(|slot| {
        let result = match slot {
            Some(app) => f(app),
            None => App::new().and_then(|mut app| {
                let r = f(&mut app);
                *slot = Some(app);
                r
            }),
        };
        match result {
            Ok(()) => 0,
            Err(message) => {
                put_text(&message);
                1
            }
        }
    })
}

/// The shading technique of a menu code: 0 flat, 1 Gouraud, 2 Phong,
/// 3 Phong with SLERP.
// Code 4 is adaptive shading at the default budget (0.5 of an 8-bit step).
fn shading(code: u32) -> Result<Shading, String> {
    usize::try_from(code)
        .ok()
        .and_then(|i| Shading::ALL.get(i).copied())
        .ok_or_else(|| {
            format!(
                "shading {code}: the codes are 0 to {}",
                Shading::ALL.len() - 1
            )
        })
}

/// Makes the state (the starting scene); 0 on success.
// SAFETY: `phong_` prefix: no other symbol of the module has this name.
#[unsafe(no_mangle)]
pub extern "C" fn phong_init() -> i32 {
    with_app(|_| Ok(()))
}

/// The length of the last error message, now in the text buffer.
// SAFETY: `phong_` prefix: no other symbol of the module has this name.
#[unsafe(no_mangle)]
pub extern "C" fn phong_error() -> u32 {
    TEXT.with_borrow(|t| u32::try_from(t.len()).unwrap_or(u32::MAX))
}

/// Where the text buffer starts (valid until the next call that writes text).
// SAFETY: `phong_` prefix: no other symbol of the module has this name.
#[unsafe(no_mangle)]
pub extern "C" fn phong_text_ptr() -> *const u8 {
    TEXT.with_borrow(|t| t.as_ptr())
}

/// Resizes each panel to `width`×`height`.
// SAFETY: `phong_` prefix: no other symbol of the module has this name.
#[unsafe(no_mangle)]
pub extern "C" fn phong_set_size(width: u32, height: u32) -> i32 {
    with_app(|app| app.set_size(width, height))
}

/// Sets the technique of the single view: 0 flat, 1 Gouraud, 2 Phong, 3 Phong with SLERP.
// SAFETY: `phong_` prefix: no other symbol of the module has this name.
#[unsafe(no_mangle)]
pub extern "C" fn phong_set_shading(code: u32) -> i32 {
    with_app(|app| {
        app.set_shading(shading(code)?);
        Ok(())
    })
}

/// Sets the specular model: 0 reflection (Phong), 1 half vector (Blinn).
// SAFETY: `phong_` prefix: no other symbol of the module has this name.
#[unsafe(no_mangle)]
pub extern "C" fn phong_set_specular(code: u32) -> i32 {
    with_app(|app| {
        let model = usize::try_from(code)
            .ok()
            .and_then(|i| SpecularModel::ALL.get(i).copied())
            .ok_or_else(|| format!("specular {code}: the codes are 0 and 1"))?;
        app.set_specular(model);
        Ok(())
    })
}

/// How many built-in materials there are.
// SAFETY: `phong_` prefix: no other symbol of the module has this name.
#[unsafe(no_mangle)]
pub extern "C" fn phong_material_count() -> u32 {
    u32::try_from(builtin_materials().len()).unwrap_or(0)
}

/// Built-in material `index`'s name into the text buffer; its length (0 past the end).
// SAFETY: `phong_` prefix: no other symbol of the module has this name.
#[unsafe(no_mangle)]
pub extern "C" fn phong_material_name(index: u32) -> u32 {
    let name = usize::try_from(index)
        .ok()
        .and_then(|i| builtin_materials().get(i))
        .map_or("", |b| b.name);
    put_text(name)
}

/// Picks built-in material `index`; multipliers back to 1, `n` to the table's.
// SAFETY: `phong_` prefix: no other symbol of the module has this name.
#[unsafe(no_mangle)]
pub extern "C" fn phong_set_material(index: u32) -> i32 {
    with_app(|app| app.set_material(usize::try_from(index).unwrap_or(usize::MAX)))
}

/// The current exponent `n` (the slider follows a change of material).
// SAFETY: `phong_` prefix: no other symbol of the module has this name.
#[unsafe(no_mangle)]
pub extern "C" fn phong_shininess() -> f64 {
    APP.with_borrow(|a| {
        a.as_ref()
            .map_or(0.0, |a| f64::from(a.material().shininess))
    })
}

/// The sliders: multipliers of `ka`, `kd`, `ks` and the exponent `n`.
// SAFETY: `phong_` prefix: no other symbol of the module has this name.
#[unsafe(no_mangle)]
pub extern "C" fn phong_set_coefficients(ka: f64, kd: f64, ks: f64, n: f64) -> i32 {
    with_app(|app| app.set_coefficients(ka, kd, ks, n))
}

/// How many embedded models there are.
// SAFETY: `phong_` prefix: no other symbol of the module has this name.
#[unsafe(no_mangle)]
pub extern "C" fn phong_model_count() -> u32 {
    u32::try_from(MODELS.len()).unwrap_or(0)
}

/// Model `index`'s name into the text buffer; its length (0 past the end).
// SAFETY: `phong_` prefix: no other symbol of the module has this name.
#[unsafe(no_mangle)]
pub extern "C" fn phong_model_name(index: u32) -> u32 {
    let name = usize::try_from(index)
        .ok()
        .and_then(|i| MODELS.get(i))
        .map_or("", |m| m.name);
    put_text(name)
}

/// The mesh: `kind` 0 = icosphere of level `a`, 1 = UV sphere of `a` rings
/// and `b` segments, 2 = embedded model `a`.
// SAFETY: `phong_` prefix: no other symbol of the module has this name.
#[unsafe(no_mangle)]
pub extern "C" fn phong_set_mesh(kind: u32, a: u32, b: u32) -> i32 {
    with_app(|app| {
        let choice = match kind {
            0 => MeshChoice::Icosphere(a),
            1 => MeshChoice::UvSphere(a, b),
            2 => MeshChoice::Model(usize::try_from(a).unwrap_or(usize::MAX)),
            _ => return Err(format!("mesh kind {kind}: the kinds are 0, 1 and 2")),
        };
        app.set_mesh(choice)
    })
}

/// The crease angle in degrees (180 = off).
// SAFETY: `phong_` prefix: no other symbol of the module has this name.
#[unsafe(no_mangle)]
pub extern "C" fn phong_set_crease(degrees: f64) -> i32 {
    with_app(|app| app.set_crease(degrees))
}

/// The camera's orbit: yaw and pitch in degrees, distance from the origin.
// SAFETY: `phong_` prefix: no other symbol of the module has this name.
#[unsafe(no_mangle)]
pub extern "C" fn phong_set_camera(yaw: f64, pitch: f64, distance: f64) -> i32 {
    with_app(|app| app.set_camera(yaw, pitch, distance))
}

/// The light's direction: azimuth and elevation in degrees.
// SAFETY: `phong_` prefix: no other symbol of the module has this name.
#[unsafe(no_mangle)]
pub extern "C" fn phong_set_light(azimuth: f64, elevation: f64) -> i32 {
    with_app(|app| app.set_light(azimuth, elevation))
}

/// Renders panel `panel` with technique `code` (as [`phong_set_shading`]; any other
/// value, e.g. `u32::MAX`, = the single view's technique).
// SAFETY: `phong_` prefix: no other symbol of the module has this name.
#[unsafe(no_mangle)]
pub extern "C" fn phong_render(panel: u32, code: u32) -> i32 {
    with_app(|app| {
        let technique = shading(code).ok();
        app.render(usize::try_from(panel).unwrap_or(usize::MAX), technique)
            .map(|_| ())
    })
}

/// Where panel `panel`'s RGBA8 pixels start (`4·width·height` bytes, valid
/// until the next render or resize).
// SAFETY: `phong_` prefix: no other symbol of the module has this name.
#[unsafe(no_mangle)]
pub extern "C" fn phong_frame_ptr(panel: u32) -> *const u8 {
    APP.with_borrow(|a| {
        a.as_ref()
            .map_or(std::ptr::null(), |a| a.panel(panel as usize).as_ptr())
    })
}

/// The length of panel `panel`'s pixels in bytes.
// SAFETY: `phong_` prefix: no other symbol of the module has this name.
#[unsafe(no_mangle)]
pub extern "C" fn phong_frame_len(panel: u32) -> u32 {
    APP.with_borrow(|a| {
        a.as_ref().map_or(0, |a| {
            u32::try_from(a.panel(panel as usize).len()).unwrap_or(0)
        })
    })
}

/// Triangles in the scene.
// SAFETY: `phong_` prefix: no other symbol of the module has this name.
#[unsafe(no_mangle)]
pub extern "C" fn phong_triangles() -> u32 {
    APP.with_borrow(|a| {
        a.as_ref()
            .map_or(0, |a| u32::try_from(a.triangles()).unwrap_or(u32::MAX))
    })
}

/// Whether the crease angle is on (then the scene JSON does not carry it): 1 or 0.
// SAFETY: `phong_` prefix: no other symbol of the module has this name.
#[unsafe(no_mangle)]
pub extern "C" fn phong_crease_active() -> u32 {
    APP.with_borrow(|a| u32::from(a.as_ref().is_some_and(App::crease_active)))
}

/// The state as a scene file into the text buffer; its length.
// SAFETY: `phong_` prefix: no other symbol of the module has this name.
#[unsafe(no_mangle)]
pub extern "C" fn phong_scene_json() -> u32 {
    let json = APP.with_borrow(|a| a.as_ref().map(App::scene_json).unwrap_or_default());
    put_text(&json)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn codes_map_to_the_menu_and_bad_ones_are_refused_with_a_message() {
        assert_eq!(shading(0), Ok(Shading::Flat), "0 is flat");
        assert_eq!(shading(3), Ok(Shading::PhongSlerp), "3 is Phong-SLERP");
        assert_eq!(
            shading(4),
            Ok(Shading::Adaptive(phong_raster::Budget::DEFAULT)),
            "4 is adaptive at the default budget"
        );
        assert!(shading(5).is_err(), "5 is no technique");
        assert_eq!(phong_init(), 0, "the starting scene builds");
        assert_eq!(
            phong_set_mesh(7, 0, 0),
            1,
            "an unknown mesh kind is refused"
        );
        let n = phong_error() as usize;
        let text = TEXT.with_borrow(|t| t.clone());
        assert_eq!(n, text.len(), "the error length is the text's");
        assert!(
            text.contains("mesh kind 7"),
            "the message names the value: {text}"
        );
        assert_eq!(phong_set_camera(f64::NAN, 0.0, 3.0), 1, "NaN is refused");
        assert_eq!(phong_set_size(64, 48), 0, "a small canvas");
        assert_eq!(phong_render(0, 2), 0, "renders");
        assert_eq!(phong_frame_len(0), 64 * 48 * 4, "one RGBA8 panel");
        assert!(!phong_frame_ptr(0).is_null(), "the panel's pixels exist");
        assert_eq!(phong_render(3, 2), 1, "there are three panels");
        let count = phong_material_count();
        assert_eq!(count, 29, "the OpenGL table has 29 materials");
        assert_eq!(phong_material_name(count), 0, "past the end: empty");
        assert!(phong_material_name(0) > 0, "a name");
        assert_eq!(phong_set_material(count), 1, "past the end is refused");
        assert!(phong_scene_json() > 100, "the scene as JSON");
    }
}
