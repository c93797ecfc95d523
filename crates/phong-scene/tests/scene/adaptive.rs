//! The `shading: "adaptive"` and `adaptive_budget` keys: parsed, checked,
//! written back and turned into render options.

use std::path::Path;

use phong_raster::{Budget, Shading};
use phong_scene::{ErrorKind, SceneFile, save};
use proptest::prelude::*;

const MINIMAL: &str = r#"{"resolution": [32, 24],
 "camera": {"eye": [0, 0, 3], "target": [0, 0, 0], "up": [0, 1, 0], "fovy_deg": 45, "near": 0.1, "far": 10},
 "objects": [{"mesh": {"generator": "icosphere", "level": 1}}]"#;

fn scene(extra: &str) -> String {
    format!("{MINIMAL}{extra}}}")
}

fn parse(text: &str) -> Result<SceneFile, phong_scene::SceneError> {
    SceneFile::parse(text, "s.json", Path::new(""))
}

#[test]
fn adaptive_without_a_budget_takes_the_default() {
    let s = parse(&scene(r#", "shading": "adaptive""#)).expect("valid");
    assert_eq!(s.shading, Shading::Adaptive(Budget::DEFAULT));
    assert_eq!(
        s.render_options().shading,
        Shading::Adaptive(Budget::new(0.5).expect("in range"))
    );
}

#[test]
fn the_budget_is_read_and_written_back() {
    let s = parse(&scene(
        r#", "shading": "adaptive", "adaptive_budget": 1.25"#,
    ))
    .expect("valid");
    let b = Budget::new(1.25).expect("in range");
    assert_eq!(s.shading, Shading::Adaptive(b));
    assert_eq!(s.render_options().shading, Shading::Adaptive(b));
    let text = save(&s);
    assert!(text.contains("\"adaptive_budget\": 1.25"), "{text}");
    assert_eq!(parse(&text).expect("written scene parses"), s);
    // Other shadings write no budget.
    let p = parse(&scene(r#", "shading": "phong""#)).expect("valid");
    assert!(!save(&p).contains("adaptive_budget"));
}

#[test]
fn bad_budgets_name_the_key() {
    for (extra, says) in [
        (
            r#", "shading": "phong", "adaptive_budget": 1"#,
            "only with \"shading\": \"adaptive\"",
        ),
        (
            r#", "adaptive_budget": 1"#,
            "only with \"shading\": \"adaptive\"",
        ),
        (
            r#", "shading": "adaptive", "adaptive_budget": -0.5"#,
            "must be in [0, 255]",
        ),
        (
            r#", "shading": "adaptive", "adaptive_budget": 300"#,
            "must be in [0, 255]",
        ),
        (
            r#", "shading": "adaptive", "adaptive_budget": "1""#,
            "expected a finite number",
        ),
    ] {
        let e = parse(&scene(extra)).expect_err(extra);
        let text = e.to_string();
        assert_eq!(e.kind, ErrorKind::Invalid, "{text}");
        assert!(text.contains("adaptive_budget"), "names the key: {text}");
        assert!(text.contains(says), "{extra}: {text}");
        assert!(text.contains("s.json"), "names the file: {text}");
    }
}

proptest! {
    /// Every budget in range survives a round trip exactly.
    #[test]
    fn any_budget_round_trips(b in 0.0f64..=255.0) {
        let s = parse(&scene(&format!(r#", "shading": "adaptive", "adaptive_budget": {b:?}"#)))
            .map_err(|e| TestCaseError::fail(e.to_string()))?;
        prop_assert_eq!(s.shading.budget().map(Budget::lsb), Some(b));
        let back = parse(&save(&s)).map_err(|e| TestCaseError::fail(e.to_string()))?;
        prop_assert_eq!(back, s);
    }
}
