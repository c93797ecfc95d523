//! Labelled figures: 8-bit RGBA canvases, text, and panels side by side.
//!
//! Text comes from `noto-sans-mono-bitmap` (Noto Sans Mono, pre-rasterised and anti-aliased
//! at 16, 20 and 24 pixels, bundled in the crate), blended over the canvas with its
//! coverage as alpha:
//!
//! ```text
//! out = round(bg + (fg − bg) · coverage / 255)
//! ```
//!
//! in 8-bit sRGB-encoded values, like any text on screen. The rendered panels themselves
//! are copied unchanged, so a labelled figure keeps every pixel of each render.

use noto_sans_mono_bitmap::{FontWeight, RasterHeight, get_raster, get_raster_width};

/// An 8-bit RGBA image, row 0 at the top.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Canvas {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// `width · height` pixels, row by row.
    pub pixels: Vec<[u8; 4]>,
}

/// Text sizes (raster heights of the bundled font).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TextSize {
    /// 16 px regular: details such as times.
    Small,
    /// 20 px bold: panel titles.
    Title,
    /// 24 px bold: figure headings.
    Heading,
}

impl TextSize {
    fn font(self) -> (FontWeight, RasterHeight) {
        match self {
            TextSize::Small => (FontWeight::Regular, RasterHeight::Size16),
            TextSize::Title => (FontWeight::Bold, RasterHeight::Size20),
            TextSize::Heading => (FontWeight::Bold, RasterHeight::Size24),
        }
    }

    /// Line height in pixels.
    pub fn height(self) -> u32 {
        self.font().1.val() as u32
    }

    /// Advance of one character in pixels (the font is monospaced).
    pub fn advance(self) -> u32 {
        let (w, h) = self.font();
        get_raster_width(w, h) as u32
    }
}

/// Width of `text` in pixels at `size`.
pub fn text_width(text: &str, size: TextSize) -> u32 {
    text.chars().count() as u32 * size.advance()
}

/// `text` cut to at most `max_width` pixels, ending in `...` if it was cut.
pub fn fit_text(text: &str, size: TextSize, max_width: u32) -> String {
    if text_width(text, size) <= max_width {
        return text.to_owned();
    }
    let keep = (max_width / size.advance().max(1)).saturating_sub(3) as usize;
    let mut out: String = text.chars().take(keep).collect();
    out.push_str("...");
    out
}

impl Canvas {
    /// A canvas filled with `fill`.
    pub fn new(width: u32, height: u32, fill: [u8; 4]) -> Canvas {
        Canvas {
            width,
            height,
            pixels: vec![fill; width as usize * height as usize],
        }
    }

    /// Wraps RGBA8 bytes (`width · height · 4` of them, as `Frame::to_rgba8` gives);
    /// `None` if the length does not match.
    pub fn from_rgba8(width: u32, height: u32, bytes: &[u8]) -> Option<Canvas> {
        if bytes.len() as u64 != u64::from(width) * u64::from(height) * 4 {
            return None;
        }
        let pixels = bytes
            .chunks_exact(4)
            .map(|c| [c[0], c[1], c[2], c[3]])
            .collect();
        Some(Canvas {
            width,
            height,
            pixels,
        })
    }

    /// The pixels as RGBA8 bytes.
    pub fn to_rgba8(&self) -> Vec<u8> {
        self.pixels.iter().flatten().copied().collect()
    }

    /// The pixel at `(x, y)`, or `None` outside.
    pub fn get(&self, x: u32, y: u32) -> Option<[u8; 4]> {
        (x < self.width && y < self.height).then(|| self.pixels[(y * self.width + x) as usize])
    }

    /// Copies `src` with its top-left corner at `(x, y)`, clipped to this canvas.
    pub fn blit(&mut self, src: &Canvas, x: u32, y: u32) {
        for sy in 0..src.height {
            let dy = y + sy;
            if dy >= self.height {
                break;
            }
            for sx in 0..src.width {
                let dx = x + sx;
                if dx >= self.width {
                    break;
                }
                self.pixels[(dy * self.width + dx) as usize] =
                    src.pixels[(sy * src.width + sx) as usize];
            }
        }
    }

    /// Fills the rectangle `(x, y, w, h)`, clipped.
    pub fn fill_rect(&mut self, x: u32, y: u32, w: u32, h: u32, color: [u8; 4]) {
        for py in y..(y.saturating_add(h)).min(self.height) {
            for px in x..(x.saturating_add(w)).min(self.width) {
                self.pixels[(py * self.width + px) as usize] = color;
            }
        }
    }

    /// Draws `text` with its top-left corner at `(x, y)`, clipped; characters the font
    /// lacks are drawn as `?`. Returns the width drawn.
    pub fn draw_text(&mut self, x: u32, y: u32, text: &str, size: TextSize, color: [u8; 3]) -> u32 {
        let (weight, height) = size.font();
        let advance = size.advance();
        let mut pen = x;
        for c in text.chars() {
            let glyph = get_raster(c, weight, height).or_else(|| get_raster('?', weight, height));
            if let Some(g) = glyph {
                for (gy, row) in g.raster().iter().enumerate() {
                    for (gx, &cover) in row.iter().enumerate() {
                        let (px, py) = (pen + gx as u32, y + gy as u32);
                        if cover == 0 || px >= self.width || py >= self.height {
                            continue;
                        }
                        let p = &mut self.pixels[(py * self.width + px) as usize];
                        for k in 0..3 {
                            p[k] = blend(p[k], color[k], cover);
                        }
                        p[3] = 255;
                    }
                }
            }
            pen += advance;
        }
        pen - x
    }
}

/// `bg + (fg − bg)·a/255`, rounded.
fn blend(bg: u8, fg: u8, a: u8) -> u8 {
    let (bg, fg, a) = (i32::from(bg), i32::from(fg), i32::from(a));
    let v = bg * 255 + (fg - bg) * a;
    ((v + 127) / 255).clamp(0, 255) as u8
}

/// One labelled image of a figure.
#[derive(Clone, Debug)]
pub struct Panel {
    /// The render.
    pub image: Canvas,
    /// First label line (bold), e.g. `Gouraud`.
    pub title: String,
    /// Second label line, e.g. `3.2 ms`; may be empty.
    pub detail: String,
}

/// Background of figures.
pub const FIGURE_BACKGROUND: [u8; 4] = [24, 24, 28, 255];
/// Colour of titles.
pub const TITLE_COLOR: [u8; 3] = [240, 240, 240];
/// Colour of details.
pub const DETAIL_COLOR: [u8; 3] = [170, 170, 180];
/// Gap between panels and around the figure, in pixels.
pub const GAP: u32 = 12;

/// Lays out `panels` in rows of `columns`, each image with its two label lines below, and
/// `heading` (if any) across the top. Panels may differ in size; each cell is as large as
/// the largest image.
pub fn compose(panels: &[Panel], columns: usize, heading: Option<&str>) -> Canvas {
    let columns = columns.clamp(1, panels.len().max(1));
    let rows = panels.len().div_ceil(columns);
    let cell_w = panels.iter().map(|p| p.image.width).max().unwrap_or(0);
    let cell_h = panels.iter().map(|p| p.image.height).max().unwrap_or(0);
    let label_h = 4 + TextSize::Title.height() + TextSize::Small.height() + 4;
    let head_h = heading.map_or(0, |_| TextSize::Heading.height() + GAP / 2);
    let width = GAP + columns as u32 * (cell_w + GAP);
    let width = width.max(heading.map_or(0, |h| text_width(h, TextSize::Heading) + 2 * GAP));
    let height = GAP + head_h + rows as u32 * (cell_h + label_h + GAP);
    let mut canvas = Canvas::new(width, height, FIGURE_BACKGROUND);
    if let Some(h) = heading {
        canvas.draw_text(GAP, GAP, h, TextSize::Heading, TITLE_COLOR);
    }
    for (i, p) in panels.iter().enumerate() {
        let (col, row) = ((i % columns) as u32, (i / columns) as u32);
        let x = GAP + col * (cell_w + GAP);
        let y = GAP + head_h + row * (cell_h + label_h + GAP);
        canvas.blit(
            &p.image,
            x + (cell_w - p.image.width) / 2,
            y + (cell_h - p.image.height) / 2,
        );
        let ty = y + cell_h + 4;
        let title = fit_text(&p.title, TextSize::Title, cell_w);
        canvas.draw_text(x, ty, &title, TextSize::Title, TITLE_COLOR);
        let detail = fit_text(&p.detail, TextSize::Small, cell_w);
        canvas.draw_text(
            x,
            ty + TextSize::Title.height(),
            &detail,
            TextSize::Small,
            DETAIL_COLOR,
        );
    }
    canvas
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn blend_endpoints_are_exact() {
        for bg in [0u8, 7, 128, 255] {
            for fg in [0u8, 99, 255] {
                assert_eq!(blend(bg, fg, 0), bg, "no coverage keeps the background");
                assert_eq!(
                    blend(bg, fg, 255),
                    fg,
                    "full coverage gives the text colour"
                );
            }
        }
        assert_eq!(blend(0, 255, 128), 128, "half coverage is half way");
    }

    #[test]
    fn text_marks_pixels_inside_its_box_only() {
        let mut c = Canvas::new(100, 40, [0, 0, 0, 255]);
        let w = c.draw_text(10, 5, "Phong", TextSize::Title, [255, 255, 255]);
        assert_eq!(w, 5 * TextSize::Title.advance(), "monospaced advance");
        let mut lit = 0;
        for y in 0..40 {
            for x in 0..100 {
                let p = c.get(x, y).expect("inside");
                if p[0] > 0 {
                    lit += 1;
                    assert!(
                        (10..10 + w).contains(&x) && (5..25).contains(&y),
                        "pixel ({x},{y}) outside"
                    );
                }
            }
        }
        assert!(lit > 50, "the glyphs cover a fair number of pixels: {lit}");
    }

    #[test]
    fn text_is_clipped_not_panicking() {
        let mut c = Canvas::new(8, 8, [0, 0, 0, 255]);
        c.draw_text(
            4,
            4,
            "clipped text with ×·é and 漢",
            TextSize::Heading,
            [255, 0, 0],
        );
        c.draw_text(400, 400, "far away", TextSize::Small, [255, 0, 0]);
    }

    #[test]
    fn compose_keeps_panel_pixels() {
        let a = Canvas::new(20, 10, [255, 0, 0, 255]);
        let b = Canvas::new(20, 10, [0, 255, 0, 255]);
        let fig = compose(
            &[
                Panel {
                    image: a,
                    title: "a".into(),
                    detail: "1 ms".into(),
                },
                Panel {
                    image: b,
                    title: "b".into(),
                    detail: String::new(),
                },
            ],
            2,
            None,
        );
        assert_eq!(
            fig.get(GAP, GAP),
            Some([255, 0, 0, 255]),
            "first panel at the margin"
        );
        assert_eq!(
            fig.get(GAP + 20 + GAP, GAP),
            Some([0, 255, 0, 255]),
            "second panel after a gap"
        );
        assert_eq!(fig.get(0, 0), Some(FIGURE_BACKGROUND), "margin");
    }

    #[test]
    fn fit_text_cuts_long_labels() {
        let adv = TextSize::Small.advance();
        assert_eq!(
            fit_text("short", TextSize::Small, 100 * adv),
            "short",
            "fits"
        );
        let cut = fit_text("a very long label indeed", TextSize::Small, 10 * adv);
        assert_eq!(cut, "a very ...", "cut to ten characters");
    }

    #[test]
    fn from_rgba8_checks_length() {
        assert!(Canvas::from_rgba8(2, 2, &[0; 15]).is_none(), "short buffer");
        let c = Canvas::from_rgba8(2, 1, &[1, 2, 3, 4, 5, 6, 7, 8]).expect("right length");
        assert_eq!(c.to_rgba8(), vec![1, 2, 3, 4, 5, 6, 7, 8], "round trip");
    }

    proptest::proptest! {
        #[test]
        fn fit_text_fits(text in "\\PC{0,60}", chars in 3u32..80) {
            let max = chars * TextSize::Small.advance();
            let out = fit_text(&text, TextSize::Small, max);
            proptest::prop_assert!(text_width(&out, TextSize::Small) <= max);
        }

        #[test]
        fn compose_places_every_panel_inside(
            sizes in proptest::collection::vec((1u32..40, 1u32..40), 1..8),
            columns in 1usize..5,
            title in "\\PC{0,30}",
        ) {
            let panels: Vec<Panel> = sizes
                .iter()
                .map(|&(w, h)| Panel { image: Canvas::new(w, h, [9, 9, 9, 255]), title: title.clone(), detail: title.clone() })
                .collect();
            let fig = compose(&panels, columns, Some(&title));
            let cols = columns.min(panels.len()) as u32;
            let cell_w = sizes.iter().map(|s| s.0).max().unwrap_or(0);
            proptest::prop_assert!(fig.width >= GAP + cols * (cell_w + GAP));
            proptest::prop_assert_eq!(fig.pixels.len(), (fig.width * fig.height) as usize);
        }
    }
}
