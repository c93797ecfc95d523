// The page's loader and controls. The module's exports are plain numbers and
// pointers (crates/phong-web/src/exports.rs), so no generated bindings are
// needed: the pixels are read straight out of the module's memory.
//
// Query parameters: wasm=FILE loads another build (the SIMD128 one is
// phong_web_simd.wasm); test=1 runs the checks of scripts/web-test.sh and
// writes their results into <pre id="result">; bench=N times N frames.

const params = new URLSearchParams(location.search);
const $ = (id) => document.getElementById(id);

function simd128() {
  // The smallest module that uses a v128 value: validates only with SIMD128.
  return WebAssembly.validate(new Uint8Array([0, 97, 115, 109, 1, 0, 0, 0, 1, 5, 1, 96,
    0, 1, 123, 3, 2, 1, 0, 10, 10, 1, 8, 0, 65, 0, 253, 15, 253, 98, 11]));
}

const wasmFile = params.get("wasm") || (simd128() ? "phong_web_simd.wasm" : "phong_web.wasm");
let bytes = await fetch(wasmFile).then((r) => (r.ok ? r.arrayBuffer() : null));
if (!bytes && wasmFile === "phong_web_simd.wasm") {
  bytes = await fetch("phong_web.wasm").then((r) => (r.ok ? r.arrayBuffer() : null));
}
if (!bytes) {
  $("status").textContent = `cannot load ${wasmFile}: run scripts/web-build.sh first`;
  throw new Error("no wasm");
}
const { instance } = await WebAssembly.instantiate(bytes, {});
const w = instance.exports;

function text(len) {
  return new TextDecoder().decode(new Uint8Array(w.memory.buffer, w.phong_text_ptr(), len));
}
function check(status) {
  if (status !== 0) {
    const message = text(w.phong_error());
    $("error").textContent = message;
    throw new Error(message);
  }
  $("error").textContent = "";
}

check(w.phong_init());

// Menus filled from the library's own tables.
for (let i = 0; i < w.phong_material_count(); i++) {
  const option = new Option(text(w.phong_material_name(i)), i);
  option.selected = option.text === "gold";
  $("material").add(option);
}
for (let i = 0; i < w.phong_model_count(); i++) {
  $("mesh").add(new Option(text(w.phong_model_name(i)), `model:${i}`));
}

const WIDTH = 640, HEIGHT = 480;
const NAMES = ["flat", "Gouraud", "Phong"];
const view = { yaw: 0, pitch: 0, distance: 3.2 };
const light = { azimuth: 35.5, elevation: 30.4 };
const canvas = $("view");
const ctx = canvas.getContext("2d", { willReadFrequently: true });
let pending = false;

function applySliders() {
  const v = (id) => Number($(id).value);
  for (const id of ["ka", "kd", "ks"]) $(`${id}-v`).textContent = v(id).toFixed(2);
  $("n-v").textContent = v("n").toFixed(1);
  check(w.phong_set_coefficients(v("ka"), v("kd"), v("ks"), v("n")));
}
function applyMesh() {
  const [kind, a, b] = $("mesh").value.split(":");
  const code = { ico: 0, uv: 1, model: 2 }[kind];
  check(w.phong_set_mesh(code, Number(a), Number(b || 0)));
}
function applyCrease() {
  const deg = Number($("crease").value);
  $("crease-v").textContent = deg >= 180 ? "off" : `${deg}°`;
  check(w.phong_set_crease(deg));
}
const handlers = {
  shading: () => check(w.phong_set_shading(Number($("shading").value))),
  specular: () => check(w.phong_set_specular(Number($("specular").value))),
  material: () => {
    check(w.phong_set_material(Number($("material").value)));
    for (const id of ["ka", "kd", "ks"]) $(id).value = 1;
    $("n").value = w.phong_shininess();
    applySliders();
  },
  ka: applySliders, kd: applySliders, ks: applySliders, n: applySliders,
  mesh: applyMesh,
  crease: applyCrease,
  side: () => {},
};
for (const [id, f] of Object.entries(handlers)) {
  $(id).addEventListener("input", () => { f(); redraw(); });
}

function redraw() {
  if (!pending) {
    pending = true;
    requestAnimationFrame(() => { pending = false; draw(); });
  }
}

// One frame: render each panel, copy it into the canvas. Returns the
// milliseconds spent in the library (render) and in the copy (put).
function draw() {
  const side = $("side").checked;
  const panels = side ? 3 : 1;
  if (canvas.width !== WIDTH * panels) canvas.width = WIDTH * panels;
  canvas.height = HEIGHT;
  $("labels").innerHTML = side
    ? NAMES.map((n) => `<span style="width:${WIDTH}px">${n}</span>`).join("") : "";
  let render = 0, put = 0;
  for (let p = 0; p < panels; p++) {
    const t0 = performance.now();
    check(w.phong_render(p, side ? p : 0xffffffff));
    const t1 = performance.now();
    const pixels = new Uint8ClampedArray(w.memory.buffer, w.phong_frame_ptr(p), w.phong_frame_len(p));
    ctx.putImageData(new ImageData(pixels, WIDTH, HEIGHT), p * WIDTH, 0);
    put += performance.now() - t1;
    render += t1 - t0;
  }
  const each = panels > 1 ? ` (${(render / panels).toFixed(1)} ms a panel)` : "";
  $("status").textContent = `frame ${(render + put).toFixed(1)} ms: render ${render.toFixed(1)} ms${each}, ` +
    `copy ${put.toFixed(1)} ms; ${w.phong_triangles()} triangles, ${WIDTH}×${HEIGHT}` +
    `${panels > 1 ? " ×3" : ""}, single-threaded wasm (${wasmFile})`;
  return { render, put };
}

// Dragging: the camera orbits the origin, or the light moves (shift, or the radio button).
let drag = null;
canvas.addEventListener("pointerdown", (e) => {
  const mode = e.shiftKey || document.querySelector("input[name=drag]:checked").value === "light"
    ? "light" : "camera";
  drag = { x: e.clientX, y: e.clientY, mode };
  canvas.setPointerCapture(e.pointerId);
});
canvas.addEventListener("pointermove", (e) => {
  if (!drag) return;
  const dx = e.clientX - drag.x, dy = e.clientY - drag.y;
  drag.x = e.clientX; drag.y = e.clientY;
  const clamp = (v, lo, hi) => Math.min(hi, Math.max(lo, v));
  if (drag.mode === "camera") {
    view.yaw -= dx * 0.4;
    view.pitch = clamp(view.pitch + dy * 0.4, -85, 85);
    check(w.phong_set_camera(view.yaw, view.pitch, view.distance));
  } else {
    light.azimuth += dx * 0.4;
    light.elevation = clamp(light.elevation - dy * 0.4, -89, 89);
    check(w.phong_set_light(light.azimuth, light.elevation));
  }
  redraw();
});
canvas.addEventListener("pointerup", () => { drag = null; });
canvas.addEventListener("wheel", (e) => {
  e.preventDefault();
  view.distance = Math.min(20, Math.max(1.2, view.distance * Math.exp(e.deltaY * 0.001)));
  check(w.phong_set_camera(view.yaw, view.pitch, view.distance));
  redraw();
}, { passive: false });

$("show-json").addEventListener("click", () => {
  const json = text(w.phong_scene_json());
  const note = w.phong_crease_active() ? "// The crease angle is not part of the scene format.\n" : "";
  $("json").textContent = note + json;
  $("json").hidden = false;
});

check(w.phong_set_camera(view.yaw, view.pitch, view.distance));
check(w.phong_set_light(light.azimuth, light.elevation));
handlers.material();

// Sets a control as a user would, then runs its handler.
function setControl(id, value) {
  const el = $(id);
  if (el.type === "checkbox") el.checked = value; else el.value = value;
  el.dispatchEvent(new Event("input"));
}

function base64(u8) {
  let s = "";
  for (let i = 0; i < u8.length; i += 0x8000) s += String.fromCharCode(...u8.subarray(i, i + 0x8000));
  return btoa(s);
}

if (params.has("test")) {
  // For scripts/web-test.sh: each technique through the menu, the canvas
  // read back, and the scene file of each view.
  for (const id of ["mesh", "material", "specular"]) {
    if (params.has(id)) setControl(id, params.get(id));
  }
  const results = [];
  for (const code of (params.get("shadings") || "0,1,2,3").split(",")) {
    setControl("shading", code);
    draw();
    const pixels = ctx.getImageData(0, 0, WIDTH, HEIGHT).data;
    results.push({ shading: Number(code), width: WIDTH, height: HEIGHT,
      rgba: base64(new Uint8Array(pixels.buffer)), scene: text(w.phong_scene_json()) });
  }
  const out = document.createElement("pre");
  out.id = "result";
  out.textContent = JSON.stringify({ wasm: wasmFile, results });
  document.body.append(out);
} else if (params.has("bench")) {
  // Median and fastest frame time over N frames of each technique (640×480).
  const n = Math.max(1, Number(params.get("bench")));
  const report = {};
  for (const code of ["0", "1", "2", "3"]) {
    setControl("shading", code);
    const times = [];
    draw();
    for (let i = 0; i < n; i++) {
      light.azimuth += 3;
      check(w.phong_set_light(light.azimuth, light.elevation));
      const t = draw();
      times.push(t.render + t.put);
    }
    times.sort((a, b) => a - b);
    report[$("shading").selectedOptions[0].text] = {
      median: Number(times[Math.floor(n / 2)].toFixed(1)), fastest: Number(times[0].toFixed(1)) };
  }
  const out = document.createElement("pre");
  out.id = "bench";
  out.textContent = JSON.stringify({ wasm: wasmFile, triangles: w.phong_triangles(), ms: report });
  document.body.append(out);
} else {
  if (params.has("side")) setControl("side", true);
  if (params.has("mesh")) setControl("mesh", params.get("mesh"));
  draw();
  // The first frame is up (scripts/web-browser.py waits for this for its screenshots);
  // a second one measures a warm frame.
  requestAnimationFrame(() => {
    draw();
    const ready = document.createElement("span");
    ready.id = "ready";
    ready.hidden = true;
    document.body.append(ready);
  });
}
