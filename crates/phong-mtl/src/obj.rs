//! `.obj` scenes: geometry read by one pass of this crate, materials through
//! [`parse_mtl`].
//!
//! # Design
//!
//! tobj 4.0.5 cannot be trusted with user files on its own: it rejects files
//! that are not UTF-8, `usemtl` followed by a tab and `\` line continuations,
//! it drops smoothing groups (`s`), it reports errors without file or line,
//! and in multi-index mode it gives a corner without a normal the previous
//! corner's normal. So this crate reads the OBJ lines itself, in one pass: it
//! validates every statement and index (errors name file, line and column),
//! parses the numbers (Rust's correctly rounded `f32` parsing, as tobj),
//! resolves relative (negative) indices, records `mtllib`, `usemtl`, `s` and
//! each corner's normal index, and triangulates. That pass is the parser at
//! run time; tobj is not a dependency. tobj is the differential oracle of the
//! tests instead: on every OBJ file of the project (and on generated ones) it
//! reads the file, and a copy holding only our `v` and `f` lines, and must give
//! the same triangles, positions bit for bit (`tests/mtl/tobj_oracle.rs`).
//!
//! Polygons with more than three vertices are split as a fan from their
//! first vertex, `(v₀ vᵢ vᵢ₊₁)` for i = 1…n−2, as tobj does. That is right
//! for convex polygons and for concave ones whose first vertex sees every
//! other vertex; any other concave polygon gets triangles outside its
//! outline (OBJ files from exporters are almost always triangles or convex
//! quads; triangulate concave polygons before export if it matters).
//!
//! The fourth coordinate `w` of a `v` statement is a weight for rational
//! curves (OBJ spec); it is ignored for polygons, with a warning. (tobj
//! would divide x, y, z by w.) Vertex colours after x y z are ignored, with
//! a warning.

use std::collections::HashMap;
use std::io;
use std::path::Path;

use glam::Vec3;
use phong_lighting::Material;
use phong_math::NormalWeighting;

use crate::encoding;
use crate::lexer::{self, Token};
use crate::parse_mtl::{Ctx, number};
use crate::{
    Diagnostic, MtlDefaults, MtlError, MtlLibrary, ObjError, Severity, Strictness, parse_mtl,
};

/// Where [`ObjModel::normals`] come from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Normals {
    /// The file's `vn` normals, as written (not renormalised); a corner
    /// without one has `None` in [`ObjModel::normal_indices`]. The default.
    #[default]
    FromFile,
    /// Per-vertex normals from [`phong_math::vertex_normals`] with this
    /// weighting, one per position; the file's `vn` and smoothing groups are
    /// ignored (every edge is smooth).
    Computed(NormalWeighting),
    /// Normals computed per smoothing group, as the OBJ spec means `s`:
    /// corners of one position share a normal only within one group
    /// (averaged with this weighting over that group's triangles), and
    /// triangles of group 0 (`s off`, or no `s`) are flat (their face
    /// normal at every corner). Edges between groups are hard. The file's
    /// `vn` are ignored; `positions` stay one per OBJ `v`, and `normals` has
    /// one entry per (position, group) pair plus three per flat triangle.
    SmoothingGroups(NormalWeighting),
}

/// Options of [`load_obj`] and [`parse_obj`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct ObjOptions {
    /// How deviations from the OBJ and MTL specs are treated; default
    /// [`Strictness::Lenient`]. In lenient mode an error in an `.mtl` file
    /// becomes a warning and the failing statement is ignored.
    pub strictness: Strictness,
    /// Where normals come from; default [`Normals::FromFile`].
    pub normals: Normals,
    /// How the libraries' materials are read where they are silent (missing
    /// statements, `Ke`, `xyz` colours); default [`MtlDefaults::Grey`].
    pub mtl_defaults: MtlDefaults,
}

/// Triangles `first..first + count` use material `material`, an index into
/// [`ObjModel::materials`]; `None` means the default material
/// ([`Material::default`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct MaterialRun {
    /// First triangle of the run.
    pub first: u32,
    /// Number of triangles (at least 1).
    pub count: u32,
    /// Index into [`ObjModel::materials`], or `None` for the default material.
    pub material: Option<u32>,
}

/// A triangulated OBJ scene.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ObjModel {
    /// One position per OBJ `v` statement, in file order (index 0 is the
    /// OBJ's vertex 1).
    pub positions: Vec<Vec3>,
    /// Counter-clockwise triangles (the OBJ's winding), indexing `positions`;
    /// polygons are fans from their first vertex.
    pub triangles: Vec<[u32; 3]>,
    /// With [`Normals::FromFile`] one normal per OBJ `vn` in file order; with
    /// [`Normals::Computed`] one per position.
    pub normals: Vec<Vec3>,
    /// Per triangle corner, an index into `normals` (`None`: the corner has no
    /// normal in the file).
    pub normal_indices: Vec<[Option<u32>; 3]>,
    /// Per triangle, the OBJ smoothing group (`s n`; 0 for `s off`, `s 0`
    /// or no `s` statement). Faces of group 0 are meant to be flat; an edge
    /// between two groups is a hard edge. [`Normals::SmoothingGroups`]
    /// computes normals that follow them; files without `s` can use a crease
    /// angle instead ([`phong_math::split_creases`]).
    pub smoothing_groups: Vec<u32>,
    /// Material runs covering all triangles in order.
    pub runs: Vec<MaterialRun>,
    /// Every material of every `mtllib` file, in load order, with its name,
    /// read with [`ObjOptions::mtl_defaults`].
    pub materials: Vec<(String, Material)>,
    /// Warnings from the OBJ file and its material libraries.
    pub warnings: Vec<Diagnostic>,
}

/// Loads an `.obj` file and the `.mtl` files it names (relative to the
/// `.obj` file's folder).
///
/// A material library that does not exist is a warning naming it (its
/// materials become the default material); see [`parse_obj`] for the rest.
///
/// # Errors
///
/// [`ObjError::Io`] if the `.obj` file (or an existing `.mtl` file) cannot be
/// read, and the errors of [`parse_obj`].
pub fn load_obj(path: impl AsRef<Path>, options: &ObjOptions) -> Result<ObjModel, ObjError> {
    let path = path.as_ref();
    let name = path.display().to_string();
    let bytes = std::fs::read(path).map_err(|source| ObjError::Io {
        file: name.clone(),
        source,
    })?;
    let dir = path.parent().unwrap_or(Path::new(""));
    parse_obj(&bytes, &name, options, |lib| std::fs::read(dir.join(lib)))
}

/// Parses the bytes of an `.obj` file; `read_mtl` returns the bytes of a
/// material library named by `mtllib` (an [`io::ErrorKind::NotFound`] error
/// becomes a warning, any other error an [`ObjError::Io`]).
///
/// - Geometry: see the module documentation (one validating pass, fan
///   triangulation). Faces with fewer than three vertices, `l` and `p`
///   elements are ignored with a warning; free-form geometry statements
///   (`curv`, `surf`, …) are ignored with a warning.
/// - `mtllib a.mtl b.mtl` loads both; a name with blanks
///   (`mtllib my file.mtl`) is tried whole first. Libraries load in order,
///   and a later material of the same name wins.
/// - `usemtl` applies to the faces after it; names are resolved after all
///   libraries are loaded, so a `usemtl` before its `mtllib` works. An
///   unknown name is a warning and its faces use the default material.
/// - A file that starts with a UTF-16 byte-order mark (as some Windows tools
///   write) is decoded from UTF-16 first, its MTL libraries likewise; a UTF-32
///   one is an error naming the encoding. A coordinate beyond the range of
///   `f32` (`v 1e39 0 0`) is an error saying the number is too large.
/// - `s n` sets the smoothing group of the following faces (see
///   [`ObjModel::smoothing_groups`]).
///
/// # Errors
///
/// [`ObjError::Malformed`] listing every error: unreadable numbers, NaN or
/// infinite coordinates, index 0, indices out of range (positive ones are
/// checked against the whole file, negative ones against the vertices
/// before the face), a float index, a file without faces. (In lenient mode
/// `vt`/`vn` indices in a file that has no `vt`/`vn` at all are dropped with
/// a warning instead, as some exporters write them.) In strict mode
/// also [`ObjError::Mtl`] for an `.mtl` file with errors.
///
/// # Example
///
/// ```
/// use phong_mtl::{parse_obj, ObjOptions};
///
/// let obj = b"mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nusemtl red\nf 1 2 3 4\n";
/// let model = parse_obj(obj, "quad.obj", &ObjOptions::default(), |_| Ok(b"newmtl red\nKd 1 0 0\n".to_vec()))?;
/// assert_eq!(model.triangles, [[0, 1, 2], [0, 2, 3]]);
/// assert_eq!(model.materials[0].1.kd, glam::Vec3::X);
/// assert_eq!(model.runs[0].material, Some(0));
/// # Ok::<(), phong_mtl::ObjError>(())
/// ```
pub fn parse_obj<R>(
    bytes: &[u8],
    file: &str,
    options: &ObjOptions,
    mut read_mtl: R,
) -> Result<ObjModel, ObjError>
where
    R: FnMut(&str) -> io::Result<Vec<u8>>,
{
    if let Some(encoding) = encoding::unsupported(bytes) {
        return Err(ObjError::Malformed {
            errors: vec![encoding::error(file, encoding)],
            warnings: Vec::new(),
        });
    }
    let text = encoding::to_utf8(bytes);
    let mut pass = PrePass::new(file, options.strictness);
    for line in lexer::lines(&text) {
        let toks = lexer::tokens(&line.text);
        pass.statement(line.number, &line.text, &toks);
    }
    pass.finish_validation();
    let PrePass {
        ctx,
        positions,
        normals,
        corners,
        faces,
        usemtl,
        mtllibs,
        ..
    } = pass;
    let Ctx {
        errors, warnings, ..
    } = ctx;
    let mut warnings = warnings;
    if !errors.is_empty() {
        return Err(ObjError::Malformed {
            errors: errors
                .into_iter()
                .filter_map(|e| e.diagnostic().cloned())
                .collect(),
            warnings,
        });
    }

    // Material libraries, in order, each once.
    let mut loaded: Vec<String> = Vec::new();
    let mut libraries: Vec<(String, MtlLibrary)> = Vec::new();
    for lib in &mtllibs {
        for name in split_mtllib(&lib.text, &loaded, &mut read_mtl) {
            if loaded.contains(&name.0) {
                continue;
            }
            loaded.push(name.0.clone());
            match name.1 {
                Ok(bytes) => match parse_mtl(&bytes, &name.0, options.strictness) {
                    Ok(l) => libraries.push((name.0, l)),
                    Err(e) if options.strictness == Strictness::Strict => {
                        return Err(ObjError::Mtl(e));
                    }
                    Err(e) => {
                        for err in &e.errors {
                            if let Some(d) = err.diagnostic() {
                                let mut d = d.clone();
                                d.severity = Severity::Warning;
                                d.message.push_str("; statement ignored");
                                warnings.push(d);
                            }
                        }
                        libraries.push((name.0, e.library));
                    }
                },
                Err(err) if err.kind() == io::ErrorKind::NotFound => {
                    warnings.push(Diagnostic::new(
                        file,
                        lib.line,
                        lib.column,
                        "mtllib",
                        format!(
                            "material library \"{}\" not found; its materials use the default material",
                            name.0
                        ),
                        Severity::Warning,
                    ));
                }
                Err(source) => {
                    return Err(ObjError::Io {
                        file: name.0,
                        source,
                    });
                }
            }
        }
    }
    let mut table: Vec<(String, Material)> = Vec::new();
    let mut by_name: HashMap<String, (u32, usize)> = HashMap::new();
    let mut pending: Vec<Vec<Diagnostic>> = Vec::new();
    for (lib_index, (lib_name, lib)) in libraries.iter().enumerate() {
        warnings.extend(lib.warnings.iter().cloned());
        for m in &lib.materials {
            let (material, conv) = m.to_material_with(options.mtl_defaults);
            let index = u32::try_from(table.len()).unwrap_or(u32::MAX);
            if let Some(&(_, prev_lib)) = by_name.get(&m.name)
                && prev_lib != lib_index
            {
                warnings.push(Diagnostic::new(
                    lib_name,
                    m.line,
                    0,
                    "newmtl",
                    format!(
                        "material \"{}\" is also defined in \"{}\"; this later one is used",
                        m.name, libraries[prev_lib].0
                    ),
                    Severity::Warning,
                ));
            }
            by_name.insert(m.name.clone(), (index, lib_index));
            table.push((m.name.clone(), material));
            pending.push(conv);
        }
    }
    // Resolve usemtl names; conversion warnings only for materials in use.
    let mut resolved: Vec<Option<u32>> = Vec::with_capacity(usemtl.len());
    let mut used = vec![false; table.len()];
    for u in &usemtl {
        match by_name.get(&u.text) {
            Some(&(i, _)) => {
                if let Some(flag) = used.get_mut(i as usize) {
                    *flag = true;
                }
                resolved.push(Some(i));
            }
            None => {
                let why = if mtllibs.is_empty() {
                    "no `mtllib` was given"
                } else {
                    "no loaded material library defines it"
                };
                warnings.push(Diagnostic::new(
                    file,
                    u.line,
                    u.column,
                    "usemtl",
                    format!(
                        "unknown material \"{}\" ({why}); its faces use the default material",
                        u.text
                    ),
                    Severity::Warning,
                ));
                resolved.push(None);
            }
        }
    }
    for (conv, used) in pending.into_iter().zip(&used) {
        if *used {
            warnings.extend(conv);
        }
    }

    // Geometry: the pre-pass's own reading (tobj checks it in the tests).
    let triangles = triangulate(&corners, &faces);

    let tri_count = triangles.len();
    let mut tris = Vec::with_capacity(tri_count);
    let mut normal_indices = Vec::with_capacity(tri_count);
    let mut smoothing_groups = Vec::with_capacity(tri_count);
    let mut runs: Vec<MaterialRun> = Vec::new();
    for (t, (face_index, c)) in triangles.iter().enumerate() {
        let face = &faces[*face_index];
        tris.push([corners[c[0]].v, corners[c[1]].v, corners[c[2]].v]);
        normal_indices.push([corners[c[0]].vn, corners[c[1]].vn, corners[c[2]].vn]);
        smoothing_groups.push(face.smoothing);
        let material = face
            .usemtl
            .and_then(|u| resolved.get(u as usize).copied().flatten());
        let t = u32::try_from(t).unwrap_or(u32::MAX);
        match runs.last_mut() {
            Some(r) if r.material == material => r.count += 1,
            _ => runs.push(MaterialRun {
                first: t,
                count: 1,
                material,
            }),
        }
    }
    let (normals, normal_indices) = match options.normals {
        Normals::FromFile => (normals, normal_indices),
        Normals::Computed(weighting) => {
            let n = phong_math::vertex_normals(&positions, &tris, weighting).map_err(|e| {
                ObjError::Geometry {
                    file: file.to_owned(),
                    message: e.to_string(),
                }
            })?;
            let idx = tris.iter().map(|t| t.map(Some)).collect();
            (n, idx)
        }
        Normals::SmoothingGroups(weighting) => {
            smoothing_group_normals(&positions, &tris, &smoothing_groups, weighting).map_err(
                |e| ObjError::Geometry {
                    file: file.to_owned(),
                    message: e.to_string(),
                },
            )?
        }
    };
    Ok(ObjModel {
        positions,
        triangles: tris,
        normals,
        normal_indices,
        smoothing_groups,
        runs,
        materials: table,
        warnings,
    })
}

/// Normals per (position, smoothing group); flat for group 0.
///
/// Every corner is mapped to a key: `(position, group)` for group ≠ 0, and a
/// fresh key per corner for group 0. `vertex_normals` on the positions of
/// the keys then averages exactly within each group.
#[expect(
    clippy::type_complexity,
    reason = "the two fields of ObjModel it fills"
)]
fn smoothing_group_normals(
    positions: &[Vec3],
    triangles: &[[u32; 3]],
    groups: &[u32],
    weighting: NormalWeighting,
) -> Result<(Vec<Vec3>, Vec<[Option<u32>; 3]>), phong_math::IndexError> {
    let mut keys: HashMap<(u32, u32), u32> = HashMap::new();
    let mut key_positions: Vec<Vec3> = Vec::new();
    let mut key_triangles: Vec<[u32; 3]> = Vec::with_capacity(triangles.len());
    for (t, g) in triangles.iter().zip(groups) {
        let mut k = [0u32; 3];
        for (slot, &v) in k.iter_mut().zip(t) {
            let next = u32::try_from(key_positions.len()).unwrap_or(u32::MAX);
            let p = positions.get(v as usize).copied().unwrap_or(Vec3::ZERO);
            *slot = if *g == 0 {
                key_positions.push(p);
                next
            } else {
                *keys.entry((v, *g)).or_insert_with(|| {
                    key_positions.push(p);
                    next
                })
            };
        }
        key_triangles.push(k);
    }
    let normals = phong_math::vertex_normals(&key_positions, &key_triangles, weighting)?;
    Ok((normals, key_triangles.iter().map(|t| t.map(Some)).collect()))
}

/// The names on an `mtllib` line with the bytes (or error) of each: the
/// whole rest of the line if it names a file, else the blank-separated names.
/// A name in `loaded` (or given twice) is not read again, nor returned.
fn split_mtllib<R>(
    text: &str,
    loaded: &[String],
    read: &mut R,
) -> Vec<(String, io::Result<Vec<u8>>)>
where
    R: FnMut(&str) -> io::Result<Vec<u8>>,
{
    // `\ ` is an escaped blank inside a name (written by some exporters).
    let mut parts: Vec<String> = Vec::new();
    let mut cur = String::new();
    let mut chars = text.chars().peekable();
    while let Some(c) = chars.next() {
        if c == '\\' && chars.peek().is_some_and(|&n| lexer::is_blank(n)) {
            cur.extend(chars.next());
        } else if lexer::is_blank(c) {
            if !cur.is_empty() {
                parts.push(std::mem::take(&mut cur));
            }
        } else {
            cur.push(c);
        }
    }
    if !cur.is_empty() {
        parts.push(cur);
    }
    if parts.len() > 1 && !text.contains('\\') {
        if loaded.iter().any(|l| l == text) {
            return Vec::new();
        }
        if let Ok(bytes) = read(text) {
            return vec![(text.to_owned(), Ok(bytes))];
        }
    }
    let mut out: Vec<(String, io::Result<Vec<u8>>)> = Vec::new();
    for p in parts {
        if !loaded.contains(&p) && !out.iter().any(|(q, _)| *q == p) {
            let r = read(&p);
            out.push((p, r));
        }
    }
    out
}

/// A face corner after index resolution (0-based).
#[derive(Debug, Clone, Copy)]
struct Corner {
    v: u32,
    vn: Option<u32>,
}

#[derive(Debug, Clone, Copy)]
struct Face {
    first_corner: usize,
    corner_count: usize,
    usemtl: Option<u32>,
    smoothing: u32,
}

/// A name-carrying statement (`mtllib`, `usemtl`).
#[derive(Debug)]
struct Named {
    text: String,
    line: u32,
    column: u32,
}

/// A positive index to check once the whole file is read.
#[derive(Debug, Clone, Copy)]
struct Deferred {
    index: i64,
    kind: IndexKind,
    /// The corner whose index this is (its position in `corners`).
    corner: usize,
    line: u32,
    column: u32,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum IndexKind {
    Vertex,
    Texcoord,
    Normal,
}

impl IndexKind {
    fn noun(self) -> &'static str {
        match self {
            Self::Vertex => "vertex",
            Self::Texcoord => "texture coordinate",
            Self::Normal => "normal",
        }
    }
}

#[derive(Debug)]
struct PrePass<'f> {
    ctx: Ctx<'f>,
    positions: Vec<Vec3>,
    normals: Vec<Vec3>,
    texcoords: usize,
    corners: Vec<Corner>,
    faces: Vec<Face>,
    deferred: Vec<Deferred>,
    usemtl: Vec<Named>,
    mtllibs: Vec<Named>,
    current_usemtl: Option<u32>,
    current_smoothing: u32,
    /// Statements ignored with one warning each: keyword → (first line, count, reason).
    ignored: Vec<(String, u32, usize, &'static str)>,
    last_line: u32,
}

const FREE_FORM: &[&str] = &[
    "vp",
    "cstype",
    "deg",
    "bmat",
    "step",
    "curv",
    "curv2",
    "surf",
    "parm",
    "trim",
    "hole",
    "scrv",
    "sp",
    "end",
    "con",
    "mg",
    "bevel",
    "c_interp",
    "d_interp",
    "lod",
    "shadow_obj",
    "trace_obj",
    "ctech",
    "stech",
    "maplib",
    "usemap",
    "call",
    "csh",
];

impl<'f> PrePass<'f> {
    fn new(file: &'f str, strictness: Strictness) -> Self {
        Self {
            ctx: Ctx {
                file,
                strictness,
                errors: Vec::new(),
                warnings: Vec::new(),
            },
            positions: Vec::new(),
            normals: Vec::new(),
            texcoords: 0,
            corners: Vec::new(),
            faces: Vec::new(),
            deferred: Vec::new(),
            usemtl: Vec::new(),
            mtllibs: Vec::new(),
            current_usemtl: None,
            current_smoothing: 0,
            ignored: Vec::new(),
            last_line: 0,
        }
    }

    fn ignore(&mut self, keyword: &str, line: u32, reason: &'static str) {
        if let Some(e) = self.ignored.iter_mut().find(|e| e.0 == keyword) {
            e.2 += 1;
        } else {
            self.ignored.push((keyword.to_owned(), line, 1, reason));
        }
    }

    fn statement(&mut self, n: u32, text: &str, toks: &[Token<'_>]) {
        self.last_line = n;
        let Some((kw, args)) = toks.split_first() else {
            return;
        };
        match kw.text {
            "v" => self.vertex(n, kw, args),
            "vn" => {
                if let Some(v) = self.vec3(n, kw, args) {
                    self.normals.push(v);
                }
                if let Some(t) = args.get(3) {
                    self.ctx.nonconforming(
                        n,
                        t.column,
                        kw.text,
                        &format!("unexpected value \"{}\" after the statement", t.text),
                        "ignored",
                    );
                }
            }
            "vt" => {
                if args.is_empty() {
                    self.ctx
                        .malformed(n, kw.column, kw.text, "expected u [v [w]]");
                }
                self.texcoords += 1;
            }
            "f" | "fo" => self.face(n, kw, args),
            "l" => self.ignore("l", n, "line elements are not drawn; ignored"),
            "p" => self.ignore("p", n, "point elements are not drawn; ignored"),
            "o" | "g" => {}
            "s" => self.smoothing(n, kw, args),
            "mtllib" | "usemtl" => {
                let (Some(first), Some(last)) = (args.first(), args.last()) else {
                    self.ctx.nonconforming(
                        n,
                        kw.column,
                        kw.text,
                        "missing file or material name",
                        "ignored",
                    );
                    if kw.text == "usemtl" {
                        self.current_usemtl = None;
                    }
                    return;
                };
                let named = Named {
                    text: text[first.start..last.end].to_owned(),
                    line: n,
                    column: first.column,
                };
                if kw.text == "mtllib" {
                    self.mtllibs.push(named);
                } else {
                    self.current_usemtl = u32::try_from(self.usemtl.len()).ok();
                    self.usemtl.push(named);
                }
            }
            other if FREE_FORM.contains(&other) => {
                self.ignore(
                    other,
                    n,
                    "free-form geometry and display statements are not supported; ignored",
                );
            }
            other => self.ignore(other, n, "unknown statement; ignored"),
        }
    }

    fn vec3(&mut self, n: u32, kw: &Token<'_>, args: &[Token<'_>]) -> Option<Vec3> {
        let mut v = [0.0f32; 3];
        for (i, slot) in v.iter_mut().enumerate() {
            let Some(t) = args.get(i) else {
                self.ctx.malformed(
                    n,
                    kw.column,
                    kw.text,
                    format!("expected 3 numbers, found {}", args.len()),
                );
                return None;
            };
            match number(t) {
                Ok(x) => *slot = x,
                Err(msg) => {
                    self.ctx.malformed(n, t.column, kw.text, msg);
                    return None;
                }
            }
        }
        Some(Vec3::from_array(v))
    }

    fn vertex(&mut self, n: u32, kw: &Token<'_>, args: &[Token<'_>]) {
        // Push even on error so that later indices keep their meaning.
        let v = self.vec3(n, kw, args).unwrap_or(Vec3::ZERO);
        self.positions.push(v);
        match args.len() {
            0..=3 => {}
            4 => self.ignore(
                "v (w)",
                n,
                "the weight w is for rational curves; ignored for polygons",
            ),
            6 => self.ignore("v (r g b)", n, "vertex colours are not used; ignored"),
            _ => {
                let t = &args[3];
                self.ctx.nonconforming(
                    n,
                    t.column,
                    kw.text,
                    &format!(
                        "expected x y z [w] or x y z r g b, found {} values",
                        args.len()
                    ),
                    "values after z ignored",
                );
            }
        }
        if args.len() > 3 {
            for t in &args[3..] {
                if let Err(msg) = number(t) {
                    self.ctx.malformed(n, t.column, kw.text, msg);
                    break;
                }
            }
        }
    }

    fn smoothing(&mut self, n: u32, kw: &Token<'_>, args: &[Token<'_>]) {
        let Some(t) = args.first() else {
            if self.ctx.nonconforming(
                n,
                kw.column,
                kw.text,
                "missing group number",
                "read as `s off`",
            ) {
                self.current_smoothing = 0;
            }
            return;
        };
        if t.text.eq_ignore_ascii_case("off") {
            self.current_smoothing = 0;
        } else if let Ok(g) = t.text.parse::<u32>() {
            self.current_smoothing = g;
        } else if self.ctx.nonconforming(
            n,
            t.column,
            kw.text,
            &format!("expected a group number or `off`, found \"{}\"", t.text),
            "read as `s off`",
        ) {
            self.current_smoothing = 0;
        }
    }

    /// Resolves one index of a corner; `count` is how many were defined so far.
    fn index(
        &mut self,
        n: u32,
        tok: &Token<'_>,
        part: &str,
        kind: IndexKind,
        count: usize,
    ) -> Option<u32> {
        let idx: i64 = match part.parse() {
            Ok(i) => i,
            Err(_) => {
                self.ctx.malformed(
                    n,
                    tok.column,
                    "f",
                    format!(
                        "expected an integer {} index, found \"{part}\"",
                        kind.noun()
                    ),
                );
                return None;
            }
        };
        let count = i64::try_from(count).unwrap_or(i64::MAX);
        if idx == 0 {
            self.ctx.malformed(
                n,
                tok.column,
                "f",
                format!(
                    "{} index 0 (OBJ indices start at 1; negative ones count back)",
                    kind.noun()
                ),
            );
            None
        } else if idx < 0 {
            let r = count + idx;
            if r < 0 {
                let problem = format!(
                    "relative {} index {idx} points before the first one ({count} defined before this line)",
                    kind.noun()
                );
                // A vt/vn index in a file with no vt/vn at all is a leftover
                // of the exporter, not corruption: lenient mode drops it.
                if kind == IndexKind::Vertex || count > 0 {
                    self.ctx.malformed(n, tok.column, "f", problem);
                } else if self
                    .ctx
                    .nonconforming(n, tok.column, "f", &problem, "index ignored")
                {
                    return Some(u32::MAX);
                }
                return None;
            }
            u32::try_from(r).ok()
        } else {
            // Most indices refer to vertices already read; only forward
            // references wait for the end of the file.
            if idx <= count {
                return u32::try_from(idx - 1).ok();
            }
            self.deferred.push(Deferred {
                index: idx,
                kind,
                corner: self.corners.len(),
                line: n,
                column: tok.column,
            });
            u32::try_from(idx - 1).ok().or_else(|| {
                self.ctx.malformed(
                    n,
                    tok.column,
                    "f",
                    format!("{} index {idx} is too large", kind.noun()),
                );
                None
            })
        }
    }

    fn face(&mut self, n: u32, kw: &Token<'_>, args: &[Token<'_>]) {
        let first_corner = self.corners.len();
        let first_deferred = self.deferred.len();
        let mut ok = true;
        for t in args {
            // `v`, `v/vt`, `v//vn` or `v/vt/vn` (the parts of `split('/')`,
            // found with `split_once`, which searches bytes faster).
            let (v, vt, vn) = match t.text.split_once('/') {
                None => (t.text, None, None),
                Some((v, rest)) => match rest.split_once('/') {
                    None => (v, Some(rest), None),
                    Some((vt, vn)) => (v, Some(vt), Some(vn)),
                },
            };
            if vn.is_some_and(|vn| vn.contains('/')) || v.is_empty() {
                self.ctx.malformed(
                    n,
                    t.column,
                    kw.text,
                    format!("expected v, v/vt, v//vn or v/vt/vn, found \"{}\"", t.text),
                );
                ok = false;
                continue;
            }
            let vi = self.index(n, t, v, IndexKind::Vertex, self.positions.len());
            if let Some(vt) = vt.filter(|s| !s.is_empty()) {
                ok &= self
                    .index(n, t, vt, IndexKind::Texcoord, self.texcoords)
                    .is_some();
            }
            let ni = match vn.filter(|s| !s.is_empty()) {
                Some(vn) => {
                    let r = self.index(n, t, vn, IndexKind::Normal, self.normals.len());
                    ok &= r.is_some();
                    // u32::MAX: an out-of-range index ignored in lenient mode.
                    r.filter(|&i| i != u32::MAX)
                }
                None => None,
            };
            match vi {
                Some(v) => self.corners.push(Corner { v, vn: ni }),
                None => ok = false,
            }
        }
        if !ok {
            self.corners.truncate(first_corner);
            self.deferred.truncate(first_deferred);
            return;
        }
        let corner_count = self.corners.len() - first_corner;
        if corner_count < 3 {
            self.corners.truncate(first_corner);
            self.deferred.truncate(first_deferred);
            self.ctx.nonconforming(
                n,
                kw.column,
                kw.text,
                &format!("a face needs at least 3 vertices, found {corner_count}"),
                "ignored",
            );
            return;
        }
        self.faces.push(Face {
            first_corner,
            corner_count,
            usemtl: self.current_usemtl,
            smoothing: self.current_smoothing,
        });
    }

    fn finish_validation(&mut self) {
        let counts = [self.positions.len(), self.texcoords, self.normals.len()];
        for d in std::mem::take(&mut self.deferred) {
            let count = match d.kind {
                IndexKind::Vertex => counts[0],
                IndexKind::Texcoord => counts[1],
                IndexKind::Normal => counts[2],
            };
            if usize::try_from(d.index).map_or(true, |i| i > count) {
                let problem = format!(
                    "{} index {} is out of range: the file has {count}",
                    d.kind.noun(),
                    d.index
                );
                // As for relative indices: only a file without any vt/vn
                // gets its vt/vn indices dropped (lenient mode).
                match (d.kind, self.ctx.strictness) {
                    (IndexKind::Vertex, _) | (_, Strictness::Strict) => {
                        self.ctx.malformed(d.line, d.column, "f", problem);
                    }
                    _ if count > 0 => {
                        self.ctx.malformed(d.line, d.column, "f", problem);
                    }
                    (kind, Strictness::Lenient) => {
                        let key = if kind == IndexKind::Normal {
                            "f (vn)"
                        } else {
                            "f (vt)"
                        };
                        let reason = if kind == IndexKind::Normal {
                            "normal index out of range; those corners have no normal"
                        } else {
                            "texture coordinate index out of range (texture coordinates are not used)"
                        };
                        self.ignore(key, d.line, reason);
                        if kind == IndexKind::Normal
                            && let Some(c) = self.corners.get_mut(d.corner)
                        {
                            c.vn = None;
                        }
                    }
                }
            }
        }
        if self.positions.len() > u32::MAX as usize {
            self.ctx.malformed(0, 0, "", "more than 2³² − 1 vertices");
        }
        for (kw, line, count, reason) in std::mem::take(&mut self.ignored) {
            let times = if count == 1 {
                String::new()
            } else {
                format!(" ({count} times, the first here)")
            };
            self.ctx.warn(line, 1, &kw, format!("{reason}{times}"));
        }
        if self.faces.is_empty() && self.ctx.errors.is_empty() {
            let line = self.last_line;
            self.ctx.errors.push(MtlError::Malformed(Diagnostic::new(
                self.ctx.file,
                line.max(1),
                0,
                "",
                "no faces with 3 or more vertices: nothing to draw",
                Severity::Error,
            )));
        }
    }
}

/// Fan triangulation: (face index, corner indices) per triangle.
fn triangulate(corners: &[Corner], faces: &[Face]) -> Vec<(usize, [usize; 3])> {
    let _ = corners;
    let mut out = Vec::new();
    for (fi, f) in faces.iter().enumerate() {
        let a = f.first_corner;
        for i in 1..f.corner_count - 1 {
            out.push((fi, [a, a + i, a + i + 1]));
        }
    }
    out
}
