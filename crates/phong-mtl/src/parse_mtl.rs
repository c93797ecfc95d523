//! The `.mtl` parser.

use std::path::Path;

use glam::Vec3;

use crate::encoding;
use crate::lexer::{self, Line, Token};
use crate::{
    Channel, ColorSpec, Diagnostic, Dissolve, MapKind, MtlError, MtlErrors, MtlMaterial,
    ReflectionType, Severity, Strictness, TextureMap, TextureOptions, UnknownStatement,
};

/// The materials of one `.mtl` file, in file order, and the warnings found
/// while reading it.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct MtlLibrary {
    /// The materials in file order. Two materials may share a name (a
    /// warning in lenient mode); [`get`](Self::get) returns the later one.
    pub materials: Vec<MtlMaterial>,
    /// Warnings (severity [`Severity::Warning`]) in file order.
    pub warnings: Vec<Diagnostic>,
}

impl MtlLibrary {
    /// The material with this name; the last one when the name repeats
    /// (the rule `usemtl` follows, as tobj does).
    pub fn get(&self, name: &str) -> Option<&MtlMaterial> {
        self.materials.iter().rev().find(|m| m.name == name)
    }
}

/// Parses the bytes of an `.mtl` file.
///
/// `file` is only used in diagnostics. Every statement of the Wavefront MTL
/// spec is recognised (see [`MtlMaterial`]); unknown statements are kept and
/// reported as warnings. Keywords are matched ignoring ASCII case (`KD` reads
/// as `Kd`, with a warning). A file that starts with a UTF-16 byte-order mark is
/// decoded from UTF-16 first (a UTF-32 one is an error naming the encoding); a
/// number beyond the range of `f32` (`1e39`) is an error saying it is too large.
/// The text need not be UTF-8: each line is decoded
/// on its own, and a name with invalid bytes is converted lossily with a
/// warning, while a number with invalid bytes is an error. What counts as an
/// error or a warning is listed on [`Strictness`].
///
/// Parsing never panics, allocates O(input) and runs in time linear in the
/// input length.
///
/// # Errors
///
/// [`MtlErrors`] with every error of the file (a failing statement is
/// skipped and parsing goes on), and what could be read.
///
/// # Example
///
/// ```
/// use phong_mtl::{parse_mtl, ColorSpec, Strictness};
///
/// let lib = parse_mtl(b"newmtl red\nKd 0.5\nNs 60\n", "red.mtl", Strictness::Strict)?;
/// assert_eq!(lib.materials[0].kd, Some(ColorSpec::Rgb(glam::Vec3::splat(0.5))));
///
/// let err = parse_mtl(b"newmtl a\n\nKd 0,3 0 0\n", "pippo.mtl", Strictness::Lenient)
///     .unwrap_err();
/// assert_eq!(err.to_string(), "pippo.mtl:3:4: Kd: expected a number, found \"0,3\"");
/// # Ok::<(), phong_mtl::MtlErrors>(())
/// ```
pub fn parse_mtl(
    bytes: &[u8],
    file: &str,
    strictness: Strictness,
) -> Result<MtlLibrary, MtlErrors> {
    let mut p = Parser {
        ctx: Ctx {
            file,
            strictness,
            errors: Vec::new(),
            warnings: Vec::new(),
        },
        materials: Vec::new(),
        state: State::BeforeFirst,
        seen: Vec::new(),
        by_name: std::collections::HashMap::new(),
    };
    if let Some(encoding) = encoding::unsupported(bytes) {
        p.ctx
            .errors
            .push(MtlError::Malformed(encoding::error(file, encoding)));
    } else {
        for line in lexer::lines(&encoding::to_utf8(bytes)) {
            p.line(&line);
        }
    }
    let library = MtlLibrary {
        materials: p.materials,
        warnings: p.ctx.warnings,
    };
    if p.ctx.errors.is_empty() {
        Ok(library)
    } else {
        Err(MtlErrors {
            errors: p.ctx.errors,
            library,
        })
    }
}

/// Reads the file at `path` and parses it with [`parse_mtl`]; diagnostics
/// name the file as `path.display()` prints it.
///
/// # Errors
///
/// [`MtlError::Io`] (inside [`MtlErrors`]) if the file cannot be read, and
/// otherwise the errors of [`parse_mtl`].
pub fn load_mtl(path: impl AsRef<Path>, strictness: Strictness) -> Result<MtlLibrary, MtlErrors> {
    let path = path.as_ref();
    let name = path.display().to_string();
    match std::fs::read(path) {
        Ok(bytes) => parse_mtl(&bytes, &name, strictness),
        Err(source) => Err(MtlErrors {
            errors: vec![MtlError::Io { file: name, source }],
            library: MtlLibrary::default(),
        }),
    }
}

/// Diagnostics sink shared by the MTL and OBJ parsers.
#[derive(Debug)]
pub(crate) struct Ctx<'f> {
    pub(crate) file: &'f str,
    pub(crate) strictness: Strictness,
    pub(crate) errors: Vec<MtlError>,
    pub(crate) warnings: Vec<Diagnostic>,
}

impl Ctx<'_> {
    /// The error `msg` at `line:column`, in statement `stmt` of this file.
    fn error_at(&self, line: u32, column: u32, stmt: &str, msg: impl Into<String>) -> Diagnostic {
        Diagnostic::new(self.file, line, column, stmt, msg, Severity::Error)
    }

    pub(crate) fn malformed(&mut self, line: u32, column: u32, stmt: &str, msg: impl Into<String>) {
        let d = self.error_at(line, column, stmt, msg);
        self.errors.push(MtlError::Malformed(d));
    }

    pub(crate) fn warn(&mut self, line: u32, column: u32, stmt: &str, msg: impl Into<String>) {
        self.warnings.push(Diagnostic::new(
            self.file,
            line,
            column,
            stmt,
            msg,
            Severity::Warning,
        ));
    }

    /// Text the spec does not allow but whose meaning is clear: an error in
    /// strict mode (returns false), a warning `problem; action` in lenient
    /// mode (returns true: go on).
    pub(crate) fn nonconforming(
        &mut self,
        line: u32,
        column: u32,
        stmt: &str,
        problem: &str,
        action: &str,
    ) -> bool {
        let d = self.error_at(line, column, stmt, problem);
        self.strict_error(MtlError::Malformed, d, action)
    }

    /// In strict mode the error `kind(problem)` (returns false); in lenient
    /// mode the warning `problem; action` at the same place (returns true: go
    /// on).
    fn strict_error(
        &mut self,
        kind: fn(Diagnostic) -> MtlError,
        problem: Diagnostic,
        action: &str,
    ) -> bool {
        match self.strictness {
            Strictness::Strict => {
                self.errors.push(kind(problem));
                false
            }
            Strictness::Lenient => {
                self.warnings.push(Diagnostic {
                    message: format!("{}; {action}", problem.message),
                    severity: Severity::Warning,
                    ..problem
                });
                true
            }
        }
    }
}

/// Parses a finite `f32`; the error message quotes the token.
pub(crate) fn number(tok: &Token<'_>) -> Result<f32, String> {
    match tok.text.parse::<f32>() {
        Ok(v) if v.is_finite() => Ok(v),
        // "1e39" is finite but beyond f32 (which rounds it to infinity): say so.
        Ok(_) if tok.text.parse::<f64>().is_ok_and(f64::is_finite) => Err(format!(
            "the number \"{}\" is too large: values are 32-bit floats, at most ±3.4028235e38",
            tok.text
        )),
        Ok(_) => Err(format!("expected a finite number, found \"{}\"", tok.text)),
        Err(_) => Err(format!("expected a number, found \"{}\"", tok.text)),
    }
}

/// Which slot of a material a statement fills.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Kw {
    Newmtl,
    Ka,
    Kd,
    Ks,
    Ke,
    Tf,
    Ns,
    Ni,
    D,
    Tr,
    Illum,
    Sharpness,
    MapAat,
    Map(MapKind),
}

/// Keywords: spelling, slot, and whether it is a non-standard alias that
/// deserves a warning.
const KEYWORDS: &[(&str, Kw, bool)] = &[
    ("newmtl", Kw::Newmtl, false),
    ("Ka", Kw::Ka, false),
    ("Kd", Kw::Kd, false),
    ("Ks", Kw::Ks, false),
    ("Ke", Kw::Ke, false),
    ("Tf", Kw::Tf, false),
    ("Kt", Kw::Tf, true),
    ("Ns", Kw::Ns, false),
    ("Ni", Kw::Ni, false),
    ("d", Kw::D, false),
    ("Tr", Kw::Tr, false),
    ("illum", Kw::Illum, false),
    ("sharpness", Kw::Sharpness, false),
    ("map_aat", Kw::MapAat, false),
    ("map_Ka", Kw::Map(MapKind::Ambient), false),
    ("map_Kd", Kw::Map(MapKind::Diffuse), false),
    ("map_Ks", Kw::Map(MapKind::Specular), false),
    ("map_Ke", Kw::Map(MapKind::Emissive), false),
    ("map_Ns", Kw::Map(MapKind::Shininess), false),
    ("map_d", Kw::Map(MapKind::Dissolve), false),
    ("bump", Kw::Map(MapKind::Bump), false),
    ("map_bump", Kw::Map(MapKind::Bump), false),
    ("map_Bump", Kw::Map(MapKind::Bump), false),
    ("disp", Kw::Map(MapKind::Displacement), false),
    ("decal", Kw::Map(MapKind::Decal), false),
    ("refl", Kw::Map(MapKind::Reflection), false),
];

/// Looks a keyword up: exact spelling first, then ignoring ASCII case.
fn lookup(word: &str) -> Option<(&'static str, Kw, bool, bool)> {
    if let Some(&(s, kw, alias)) = KEYWORDS.iter().find(|(s, _, _)| *s == word) {
        return Some((s, kw, alias, true));
    }
    KEYWORDS
        .iter()
        .find(|(s, _, _)| s.eq_ignore_ascii_case(word))
        .map(|&(s, kw, alias)| (s, kw, alias, false))
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum State {
    /// No `newmtl` yet.
    BeforeFirst,
    /// The last `newmtl` failed: skip its statements quietly.
    Skipping,
    /// Statements go to the last material.
    In,
}

#[derive(Debug)]
struct Parser<'f> {
    ctx: Ctx<'f>,
    materials: Vec<MtlMaterial>,
    state: State,
    /// Singleton statements seen in the current material, with their line.
    seen: Vec<(Kw, u32)>,
    /// Line of the latest material of each name (duplicate check in O(1)).
    by_name: std::collections::HashMap<String, u32>,
}

impl Parser<'_> {
    fn line(&mut self, line: &Line<'_>) {
        let text: &str = &line.text;
        let toks = lexer::tokens(text);
        let Some((kw_tok, args)) = toks.split_first() else {
            return;
        };
        let n = line.number;
        let stmt = kw_tok.text;
        let Some((canonical, kw, alias, exact)) = lookup(stmt) else {
            self.unknown(line, kw_tok, args);
            return;
        };
        if alias {
            self.ctx.warn(
                n,
                kw_tok.column,
                stmt,
                format!(
                    "`{stmt}` is not in the MTL spec; read as `{}`",
                    alias_target(kw)
                ),
            );
        } else if !exact {
            self.ctx.warn(
                n,
                kw_tok.column,
                stmt,
                format!("the MTL spec spells this keyword `{canonical}`; read as `{canonical}`"),
            );
        }
        if kw == Kw::Newmtl {
            self.newmtl(line, kw_tok, args);
            return;
        }
        match self.state {
            State::BeforeFirst => {
                self.ctx.nonconforming(
                    n,
                    kw_tok.column,
                    stmt,
                    "statement before the first `newmtl`",
                    "ignored",
                );
                return;
            }
            State::Skipping => return,
            State::In => {}
        }
        if !matches!(kw, Kw::Map(_)) {
            if let Some(&(_, first)) = self.seen.iter().find(|(k, _)| *k == kw) {
                self.ctx.warn(
                    n,
                    kw_tok.column,
                    stmt,
                    format!("already given on line {first}; the later value is used"),
                );
            } else {
                self.seen.push((kw, n));
            }
        }
        match kw {
            Kw::Newmtl => {}
            Kw::Ka | Kw::Kd | Kw::Ks | Kw::Ke | Kw::Tf => {
                if let Some(c) = self.color(n, kw_tok, args, line.lossy) {
                    let m = self.current();
                    let slot = match kw {
                        Kw::Ka => &mut m.ka,
                        Kw::Kd => &mut m.kd,
                        Kw::Ks => &mut m.ks,
                        Kw::Ke => &mut m.ke,
                        _ => &mut m.tf,
                    };
                    *slot = Some(c);
                }
            }
            Kw::Ns => {
                if let Some(v) = self.scalar(n, kw_tok, args, 0.0, f32::MAX) {
                    self.current().ns = Some(v);
                }
            }
            Kw::Ni => {
                if let Some(v) = self.scalar(n, kw_tok, args, 0.001, 10.0) {
                    self.current().ni = Some(v);
                }
            }
            Kw::Tr => {
                if let Some(v) = self.scalar(n, kw_tok, args, 0.0, 1.0) {
                    self.current().tr = Some(v);
                }
            }
            Kw::Sharpness => {
                if let Some(v) = self.scalar(n, kw_tok, args, 0.0, 1000.0) {
                    self.current().sharpness = Some(v);
                }
            }
            Kw::D => {
                let (halo, rest) = match args.split_first() {
                    Some((h, rest)) if h.text.eq_ignore_ascii_case("-halo") => (true, rest),
                    _ => (false, args),
                };
                if let Some(factor) = self.scalar(n, kw_tok, rest, 0.0, 1.0) {
                    self.current().d = Some(Dissolve { factor, halo });
                }
            }
            Kw::Illum => {
                if let Some(v) = self.illum(n, kw_tok, args) {
                    self.current().illum = Some(v);
                }
            }
            Kw::MapAat => {
                let Some(first) = args.first() else {
                    self.ctx
                        .malformed(n, kw_tok.column, stmt, "expected `on` or `off`");
                    return;
                };
                let Some(v) = on_off(first.text) else {
                    self.ctx.malformed(
                        n,
                        first.column,
                        stmt,
                        format!("expected `on` or `off`, found \"{}\"", first.text),
                    );
                    return;
                };
                if self.extra(n, stmt, &args[1..]) {
                    self.current().map_aat = Some(v);
                }
            }
            Kw::Map(kind) => {
                if let Some(map) = self.texture(line, kw_tok, args, kind) {
                    self.current().maps.push(map);
                }
            }
        }
    }

    fn current(&mut self) -> &mut MtlMaterial {
        if self.materials.is_empty() {
            // Unreachable by construction (state In implies a material);
            // kept total so that no input can panic.
            self.materials.push(MtlMaterial::default());
        }
        let last = self.materials.len() - 1;
        &mut self.materials[last]
    }

    fn newmtl(&mut self, line: &Line<'_>, kw: &Token<'_>, args: &[Token<'_>]) {
        let n = line.number;
        let (Some(first), Some(last)) = (args.first(), args.last()) else {
            self.ctx
                .malformed(n, kw.column, kw.text, "missing material name");
            self.state = State::Skipping;
            return;
        };
        let name = line.text[first.start..last.end].to_owned();
        if args.len() > 1 {
            self.ctx.warn(
                n,
                first.column,
                kw.text,
                format!(
                    "material name \"{name}\" contains blanks, which the MTL spec forbids; \
                     the whole rest of the line is the name"
                ),
            );
        }
        if line.lossy {
            self.ctx.warn(
                n,
                first.column,
                kw.text,
                format!(
                    "material name is not valid UTF-8; invalid bytes replaced by U+FFFD: \"{name}\""
                ),
            );
        }
        if let Some(&prev_line) = self.by_name.get(&name) {
            let ok = self.ctx.nonconforming(
                n,
                first.column,
                kw.text,
                &format!("a material named \"{name}\" was already defined on line {prev_line}"),
                "both are kept and `usemtl` uses this later one",
            );
            if !ok {
                self.state = State::Skipping;
                return;
            }
        }
        self.by_name.insert(name.clone(), n);
        self.materials.push(MtlMaterial {
            name,
            file: self.ctx.file.to_owned(),
            line: n,
            ..MtlMaterial::default()
        });
        self.seen.clear();
        self.state = State::In;
    }

    fn unknown(&mut self, line: &Line<'_>, kw: &Token<'_>, args: &[Token<'_>]) {
        let n = line.number;
        if self.state == State::Skipping {
            return;
        }
        let value = match (args.first(), args.last()) {
            (Some(f), Some(l)) => line.text[f.start..l.end].to_owned(),
            _ => String::new(),
        };
        if self.state == State::BeforeFirst {
            self.ctx.warn(
                n,
                kw.column,
                kw.text,
                "unknown statement before the first `newmtl`; ignored",
            );
            return;
        }
        self.ctx.warn(
            n,
            kw.column,
            kw.text,
            "unknown statement; kept as data, not used",
        );
        let keyword = kw.text.to_owned();
        self.current().unknown.push(UnknownStatement {
            keyword,
            value,
            line: n,
        });
    }

    /// Reports extra tokens; returns whether to go on using the statement.
    fn extra(&mut self, n: u32, stmt: &str, rest: &[Token<'_>]) -> bool {
        match rest.first() {
            None => true,
            Some(t) => self.ctx.nonconforming(
                n,
                t.column,
                stmt,
                &format!("unexpected value \"{}\" after the statement", t.text),
                "ignored",
            ),
        }
    }

    /// One number in `[lo, hi]`, clamped in lenient mode.
    fn scalar(
        &mut self,
        n: u32,
        kw: &Token<'_>,
        args: &[Token<'_>],
        lo: f32,
        hi: f32,
    ) -> Option<f32> {
        let stmt = kw.text;
        let Some((tok, rest)) = args.split_first() else {
            self.ctx.malformed(n, kw.column, stmt, "expected a number");
            return None;
        };
        let v = match number(tok) {
            Ok(v) => v,
            Err(msg) => {
                self.ctx.malformed(n, tok.column, stmt, msg);
                return None;
            }
        };
        if !self.extra(n, stmt, rest) {
            return None;
        }
        self.clamp(n, tok, stmt, v, lo, hi)
    }

    /// `v` clamped to `[lo, hi]`. A value outside the spec's range is an
    /// error in strict mode (`None`), a warning in lenient mode (the bound).
    fn clamp(
        &mut self,
        n: u32,
        tok: &Token<'_>,
        stmt: &str,
        v: f32,
        lo: f32,
        hi: f32,
    ) -> Option<f32> {
        let (bound, side) = if v < lo {
            (lo, "below the minimum")
        } else if v > hi {
            (hi, "above the maximum")
        } else {
            return Some(v);
        };
        let problem = format!("{} is {side} {bound}", tok.text);
        let problem = self.ctx.error_at(n, tok.column, stmt, problem);
        self.ctx
            .strict_error(
                MtlError::OutOfRange,
                problem,
                &format!("clamped to {bound}"),
            )
            .then_some(bound)
    }

    fn illum(&mut self, n: u32, kw: &Token<'_>, args: &[Token<'_>]) -> Option<u32> {
        let stmt = kw.text;
        let Some((tok, rest)) = args.split_first() else {
            self.ctx
                .malformed(n, kw.column, stmt, "expected an integer 0-10");
            return None;
        };
        let value: f64 = if let Ok(i) = tok.text.parse::<i64>() {
            i as f64
        } else {
            match tok.text.parse::<f64>() {
                Ok(f) if f.is_finite() && f.fract() == 0.0 => {
                    if !self.ctx.nonconforming(
                        n,
                        tok.column,
                        stmt,
                        &format!("expected an integer, found \"{}\"", tok.text),
                        &format!("read as {f}"),
                    ) {
                        return None;
                    }
                    f
                }
                _ => {
                    self.ctx.malformed(
                        n,
                        tok.column,
                        stmt,
                        format!("expected an integer 0-10, found \"{}\"", tok.text),
                    );
                    return None;
                }
            }
        };
        if !self.extra(n, stmt, rest) {
            return None;
        }
        // Integral, so the rounding to f32 keeps it on its side of 0 and 10,
        // and a value in [0, 10] is exact and casts exactly.
        self.clamp(n, tok, stmt, value as f32, 0.0, 10.0)
            .map(|v| v as u32)
    }

    fn color(
        &mut self,
        n: u32,
        kw: &Token<'_>,
        args: &[Token<'_>],
        lossy: bool,
    ) -> Option<ColorSpec> {
        let stmt = kw.text;
        let Some(first) = args.first() else {
            self.ctx.malformed(
                n,
                kw.column,
                stmt,
                "expected `r [g b]`, `spectral file [factor]` or `xyz x [y z]`",
            );
            return None;
        };
        if first.text.eq_ignore_ascii_case("spectral") {
            let Some(file) = args.get(1) else {
                self.ctx
                    .malformed(n, first.column, stmt, "spectral: missing .rfl file name");
                return None;
            };
            if lossy {
                self.ctx.warn(
                    n,
                    file.column,
                    stmt,
                    "file name is not valid UTF-8; invalid bytes replaced by U+FFFD",
                );
            }
            let factor = match args.get(2) {
                None => 1.0,
                Some(t) => match number(t) {
                    Ok(v) => self.clamp(n, t, stmt, v, 0.0, f32::MAX)?,
                    Err(msg) => {
                        self.ctx.malformed(n, t.column, stmt, msg);
                        return None;
                    }
                },
            };
            if !self.extra(n, stmt, args.get(3..).unwrap_or(&[])) {
                return None;
            }
            return Some(ColorSpec::Spectral {
                file: file.text.to_owned(),
                factor,
            });
        }
        let (xyz, values) = if first.text.eq_ignore_ascii_case("xyz") {
            (true, &args[1..])
        } else {
            (false, args)
        };
        // `r` alone means g = b = r; otherwise exactly three numbers, and
        // any further values are extra.
        let want = if values.len() == 1 { 1 } else { 3 };
        if values.is_empty() {
            let what = if xyz {
                "xyz: expected x [y z]"
            } else {
                "expected r [g b]"
            };
            self.ctx.malformed(n, kw.column, stmt, what);
            return None;
        }
        let mut c = [0.0f32; 3];
        for (i, t) in values.iter().take(want).enumerate() {
            match number(t) {
                Ok(v) => c[i] = v,
                Err(msg) => {
                    self.ctx.malformed(n, t.column, stmt, msg);
                    return None;
                }
            }
        }
        if values.len() == 2 {
            self.ctx
                .malformed(n, values[1].column, stmt, "expected 1 or 3 values, found 2");
            return None;
        }
        if want == 1 {
            c = [c[0]; 3];
        }
        if !self.extra(n, stmt, &values[want..]) {
            return None;
        }
        for (i, comp) in c.iter_mut().enumerate() {
            if *comp < 0.0 {
                let tok = values[i.min(want - 1)];
                *comp = self.clamp(n, &tok, stmt, *comp, 0.0, f32::MAX)?;
            }
        }
        let v = Vec3::from_array(c);
        Some(if xyz {
            ColorSpec::Xyz(v)
        } else {
            ColorSpec::Rgb(v)
        })
    }

    fn texture(
        &mut self,
        line: &Line<'_>,
        kw: &Token<'_>,
        args: &[Token<'_>],
        kind: MapKind,
    ) -> Option<TextureMap> {
        let n = line.number;
        let stmt = kw.text;
        let mut opts = TextureOptions::default();
        let mut file: Option<(usize, usize, u32)> = None;
        let mut options_after_file = false;
        let mut i = 0;
        while i < args.len() {
            let t = &args[i];
            // Tokens that must stay for the file name when none was seen yet.
            let keep = usize::from(file.is_none());
            let avail = args.len() - i - 1;
            if let Some(opt) = OPTIONS.iter().find(|o| **o == t.text) {
                if file.is_some() {
                    options_after_file = true;
                }
                let used = self.option(
                    n,
                    stmt,
                    t,
                    opt,
                    &args[i + 1..],
                    avail.saturating_sub(keep),
                    &mut opts,
                )?;
                i += 1 + used;
                continue;
            }
            if file.is_none() && t.text.len() > 1 && t.text.starts_with('-') && number(t).is_err() {
                // Unknown option: it takes the numbers or on/off words that
                // follow it, or else one word, always leaving the file name.
                let max = avail.saturating_sub(keep);
                let mut used = args[i + 1..]
                    .iter()
                    .take(max)
                    .take_while(|a| number(a).is_ok() || on_off(a.text).is_some())
                    .count();
                if used == 0 && max > 0 && !args[i + 1].text.starts_with('-') {
                    used = 1;
                }
                let text = line.text[t.start..args[i + used].end].to_owned();
                self.ctx.warn(
                    n,
                    t.column,
                    stmt,
                    format!("unknown texture option \"{text}\"; kept as data, not used"),
                );
                opts.unknown.push(text);
                i += 1 + used;
                continue;
            }
            if options_after_file {
                self.ctx.malformed(
                    n,
                    t.column,
                    stmt,
                    format!(
                        "unexpected \"{}\" after the options that follow the file name",
                        t.text
                    ),
                );
                return None;
            }
            file = Some(match file {
                None => (t.start, t.end, t.column),
                Some((s, _, c)) => (s, t.end, c),
            });
            i += 1;
        }
        let Some((s, e, col)) = file else {
            self.ctx.malformed(n, kw.column, stmt, "missing file name");
            return None;
        };
        if options_after_file {
            self.ctx.warn(
                n,
                col,
                stmt,
                "options after the file name (the MTL spec puts them before it); read as options",
            );
        }
        if line.lossy {
            self.ctx.warn(
                n,
                col,
                stmt,
                "file name is not valid UTF-8; invalid bytes replaced by U+FFFD",
            );
        }
        if opts.reflection_type.is_some() && kind != MapKind::Reflection {
            self.ctx.warn(
                n,
                kw.column,
                stmt,
                "-type is only meaningful on `refl`; kept",
            );
        }
        Some(TextureMap {
            kind,
            file: line.text[s..e].to_owned(),
            options: opts,
            line: n,
        })
    }

    /// The value `table` gives the option's word (the first of `avail`, matched
    /// exactly), or `None` after a malformed-statement error: "`opt`: expected
    /// `expected`" at the option when there is no word, the same with "found …"
    /// at the word when the table does not have it.
    #[expect(
        clippy::too_many_arguments,
        reason = "private, called only by `option`, which has these in hand"
    )]
    fn one_of<T: Copy>(
        &mut self,
        n: u32,
        stmt: &str,
        opt_tok: &Token<'_>,
        opt: &str,
        avail: &[Token<'_>],
        expected: &str,
        table: &[(&str, T)],
    ) -> Option<T> {
        let Some(t) = avail.first() else {
            self.ctx.malformed(
                n,
                opt_tok.column,
                stmt,
                format!("{opt}: expected {expected}"),
            );
            return None;
        };
        if let Some(&(_, v)) = table.iter().find(|(word, _)| *word == t.text) {
            return Some(v);
        }
        self.ctx.malformed(
            n,
            t.column,
            stmt,
            format!("{opt}: expected {expected}, found \"{}\"", t.text),
        );
        None
    }

    /// Parses the arguments of one known option; returns how many tokens it used.
    #[expect(
        clippy::too_many_arguments,
        reason = "private, called only by `texture`"
    )]
    fn option(
        &mut self,
        n: u32,
        stmt: &str,
        opt_tok: &Token<'_>,
        opt: &str,
        rest: &[Token<'_>],
        max: usize,
        opts: &mut TextureOptions,
    ) -> Option<usize> {
        let avail = &rest[..max.min(rest.len())];
        let missing = |p: &mut Self, what: &str| {
            p.ctx
                .malformed(n, opt_tok.column, stmt, format!("{opt}: expected {what}"));
        };
        let num = |p: &mut Self, t: &Token<'_>| match number(t) {
            Ok(v) => Some(v),
            Err(msg) => {
                p.ctx.malformed(n, t.column, stmt, format!("{opt}: {msg}"));
                None
            }
        };
        match opt {
            "-blendu" | "-blendv" | "-cc" | "-clamp" => {
                let Some(t) = avail.first() else {
                    missing(self, "`on` or `off`");
                    return None;
                };
                let Some(v) = on_off(t.text) else {
                    self.ctx.malformed(
                        n,
                        t.column,
                        stmt,
                        format!("{opt}: expected `on` or `off`, found \"{}\"", t.text),
                    );
                    return None;
                };
                match opt {
                    "-blendu" => opts.blend_u = Some(v),
                    "-blendv" => opts.blend_v = Some(v),
                    "-cc" => opts.color_correction = Some(v),
                    _ => opts.clamp = Some(v),
                }
                Some(1)
            }
            "-bm" | "-boost" => {
                let Some(t) = avail.first() else {
                    missing(self, "a number");
                    return None;
                };
                let v = num(self, t)?;
                if opt == "-bm" {
                    opts.bump_multiplier = Some(v);
                } else {
                    opts.boost = Some(v);
                }
                Some(1)
            }
            "-mm" => {
                let (Some(a), Some(b)) = (avail.first(), avail.get(1)) else {
                    missing(self, "base and gain");
                    return None;
                };
                let a = num(self, a)?;
                let b = num(self, b)?;
                opts.range = Some([a, b]);
                Some(2)
            }
            "-o" | "-s" | "-t" => {
                let vals: Vec<f32> = avail.iter().take(3).map_while(|t| number(t).ok()).collect();
                if vals.is_empty() {
                    match avail.first() {
                        Some(t) => {
                            num(self, t)?;
                        }
                        None => missing(self, "u [v [w]]"),
                    }
                    return None;
                }
                let d = if opt == "-s" { 1.0 } else { 0.0 };
                let v = Vec3::new(
                    vals[0],
                    vals.get(1).copied().unwrap_or(d),
                    vals.get(2).copied().unwrap_or(d),
                );
                match opt {
                    "-o" => opts.offset = Some(v),
                    "-s" => opts.scale = Some(v),
                    _ => opts.turbulence = Some(v),
                }
                Some(vals.len())
            }
            "-texres" => {
                let Some(t) = avail.first() else {
                    missing(self, "a resolution");
                    return None;
                };
                match t.text.parse::<u32>() {
                    Ok(v) => opts.resolution = Some(v),
                    Err(_) => {
                        self.ctx.malformed(
                            n,
                            t.column,
                            stmt,
                            format!("-texres: expected a whole number, found \"{}\"", t.text),
                        );
                        return None;
                    }
                }
                Some(1)
            }
            "-imfchan" => {
                let expected = "one of r g b m l z";
                opts.channel =
                    Some(self.one_of(n, stmt, opt_tok, opt, avail, expected, &CHANNELS)?);
                Some(1)
            }
            _ => {
                // "-type"
                let expected =
                    "sphere or cube_top, cube_bottom, cube_front, cube_back, cube_left, cube_right";
                opts.reflection_type =
                    Some(self.one_of(n, stmt, opt_tok, opt, avail, expected, &REFLECTION_TYPES)?);
                Some(1)
            }
        }
    }
}

/// The words of `-imfchan`.
const CHANNELS: [(&str, Channel); 6] = [
    ("r", Channel::Red),
    ("g", Channel::Green),
    ("b", Channel::Blue),
    ("m", Channel::Matte),
    ("l", Channel::Luminance),
    ("z", Channel::Depth),
];

/// The words of `-type`.
const REFLECTION_TYPES: [(&str, ReflectionType); 7] = [
    ("sphere", ReflectionType::Sphere),
    ("cube_top", ReflectionType::CubeTop),
    ("cube_bottom", ReflectionType::CubeBottom),
    ("cube_front", ReflectionType::CubeFront),
    ("cube_back", ReflectionType::CubeBack),
    ("cube_left", ReflectionType::CubeLeft),
    ("cube_right", ReflectionType::CubeRight),
];

/// The texture options of the MTL spec.
const OPTIONS: &[&str] = &[
    "-blendu", "-blendv", "-bm", "-boost", "-cc", "-clamp", "-imfchan", "-mm", "-o", "-s", "-t",
    "-texres", "-type",
];

fn on_off(s: &str) -> Option<bool> {
    if s.eq_ignore_ascii_case("on") {
        Some(true)
    } else if s.eq_ignore_ascii_case("off") {
        Some(false)
    } else {
        None
    }
}

fn alias_target(kw: Kw) -> &'static str {
    KEYWORDS
        .iter()
        .find(|(_, k, alias)| *k == kw && !alias)
        .map_or("?", |(s, _, _)| s)
}
