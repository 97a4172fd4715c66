// icetank result playback: loads /result.h5 (or ?file=URL) with h5wasm, draws floes, vessel and tank with
// three.js, plays the snapshots back and plots the hull load with a time cursor. At each snapshot the vessel's
// contacts (.../vessel_contacts, docs/output.md) are drawn as arrows of the normal force on the hull, their
// length in proportion to the force (the largest of the snapshot 0.3 vessel lengths), red where the contact
// is at its crushing limit, yellow elsewhere (Metrikin 2014, Fig. 29d).
// State for tests and the console: window.icetankViewer (ready, snapshotIndex, snapshotCount, floesDrawn,
// contactsDrawn).
import * as THREE from "three";
import { OrbitControls } from "three/addons/controls/OrbitControls.js";
import h5wasm from "h5wasm";

const state = { ready: false, error: null, snapshotIndex: 0, snapshotCount: 0, floesDrawn: 0, contactsDrawn: 0,
                time_s: 0, playing: false };
window.icetankViewer = state;
const $ = (id) => document.getElementById(id);

function num(x) { return typeof x === "bigint" ? Number(x) : x; }
function attr(obj, name, fallback = 0) {
  const a = obj.attrs[name];
  return a === undefined ? fallback : num(a.value);
}
function values(file, path) {   // Float64Array (or a Number array for 64-bit integers)
  const d = file.get(path);
  if (!d) return null;
  const v = d.value;
  return (v instanceof BigInt64Array || v instanceof BigUint64Array) ? Array.from(v, Number) : v;
}

// ---- colours (as io/top_view_render.cpp) ----
const GENERATION = [[240, 244, 248], [160, 214, 250], [255, 228, 120], [255, 168, 92], [236, 100, 100], [196, 128, 220]];
const RAMP = [[48, 92, 200], [64, 200, 220], [244, 224, 72], [206, 44, 36]];
function rampColor(f) {
  const t = Math.min(1, Math.max(0, f)) * 3, k = Math.min(2, Math.floor(t)), u = t - k;
  return RAMP[k].map((c, i) => c + (RAMP[k + 1][i] - c) * u);
}
function idColor(id) {
  let h = (id * 2654435761) >>> 0;
  return [120 + (h & 0x7f), 120 + ((h >>> 8) & 0x7f), 120 + ((h >>> 16) & 0x7f)];
}

// ---- scene ----
const container = $("scene");
const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
renderer.setPixelRatio(window.devicePixelRatio);
container.appendChild(renderer.domElement);
const scene = new THREE.Scene();
scene.background = new THREE.Color(0x1c3e68);
const camera = new THREE.PerspectiveCamera(45, 1, 0.05, 1e6);
camera.up.set(0, 0, 1);   // icetank's world frame: z up, water plane z = 0
const controls = new OrbitControls(camera, renderer.domElement);
scene.add(new THREE.AmbientLight(0xffffff, 0.7));
const sun = new THREE.DirectionalLight(0xffffff, 0.9);
sun.position.set(1, -2, 3);
scene.add(sun);
const floeMaterial = new THREE.MeshBasicMaterial({ vertexColors: true, side: THREE.DoubleSide });
let floeMesh = null;
const vessel = new THREE.Group();
scene.add(vessel);
let contactArrows = null;   // THREE.LineSegments of the current snapshot's contact forces
let vesselLength_m = 1;     // arrow scale: the fluid mesh's extent (set in buildVessel)

function resize() {
  const w = container.clientWidth, h = container.clientHeight;
  renderer.setSize(w, h);
  camera.aspect = w / Math.max(1, h);
  camera.updateProjectionMatrix();
  drawPlot();
}
window.addEventListener("resize", resize);

// ---- data ----
let file = null, snapshots = [], series = null;

function buildTank(t) {
  if (!(t.length_m > 0)) return;
  const L = t.length_m, hw = t.width_m / 2, d = t.depth_m || 1;
  const pts = [[0, -hw], [L, -hw], [L, hw], [0, hw], [0, -hw]].map(([x, y]) => new THREE.Vector3(x, y, 0));
  scene.add(new THREE.Line(new THREE.BufferGeometry().setFromPoints(pts), new THREE.LineBasicMaterial({ color: 0x9aa6b2 })));
  const wallMat = new THREE.MeshStandardMaterial({ color: 0x6c7480, transparent: true, opacity: 0.35, side: THREE.DoubleSide });
  for (const [x, y, w, rot] of [[L / 2, -hw, L, 0], [L / 2, hw, L, 0], [0, 0, 2 * hw, Math.PI / 2], [L, 0, 2 * hw, Math.PI / 2]]) {
    const m = new THREE.Mesh(new THREE.PlaneGeometry(w, d), wallMat);
    m.rotation.x = Math.PI / 2;
    m.rotation.y = rot;
    m.position.set(x, y, -d / 2 + 0.2 * d);
    scene.add(m);
  }
  controls.target.set(L / 2, 0, 0);
  camera.position.set(L / 2, -0.55 * L, 0.4 * L);
}

// The vessel's fluid mesh and its convex collision pieces, as two meshes; the "mesh" selector shows one.
const vesselMaterials = [];
function vesselMesh(pos, color) {
  const geo = new THREE.BufferGeometry();
  geo.setAttribute("position", new THREE.Float32BufferAttribute(pos, 3));
  geo.computeVertexNormals();
  const mat = new THREE.MeshStandardMaterial({ color, side: THREE.DoubleSide });
  vesselMaterials.push(mat);
  return new THREE.Mesh(geo, mat);
}
const vesselParts = { fluid: null, collision: null };
function buildVessel() {
  if (!file.get("/vessel")) return;
  const tri = values(file, "/vessel/fluid_triangles");
  if (tri && tri.length) {
    const v = values(file, "/vessel/fluid_vertices_m"), pos = [];
    for (const k of tri) pos.push(v[3 * k], v[3 * k + 1], v[3 * k + 2]);
    let lo = Infinity, hi = -Infinity;
    for (let k = 0; k < v.length; k += 3) { lo = Math.min(lo, v[k]); hi = Math.max(hi, v[k]); }
    if (hi > lo) vesselLength_m = hi - lo;
    vesselParts.fluid = vesselMesh(pos, 0xe8e8e8);   // fluid meshes in white, as the paper's viewer
  }
  const v = values(file, "/vessel/piece_vertices_m"), pvo = values(file, "/vessel/piece_vertex_offset");
  const fv = values(file, "/vessel/face_vertices"), fo = values(file, "/vessel/face_offset");
  const pfo = values(file, "/vessel/piece_face_offset");
  if (v && pvo && fv && fo && pfo) {   // collision pieces: fan-triangulate every convex face
    const pos = [];
    for (let p = 0; p + 1 < pfo.length; ++p)
      for (let f = pfo[p]; f < pfo[p + 1]; ++f)
        for (let k = fo[f] + 1; k + 1 < fo[f + 1]; ++k)
          for (const c of [fv[fo[f]], fv[k], fv[k + 1]]) { const g = pvo[p] + c; pos.push(v[3 * g], v[3 * g + 1], v[3 * g + 2]); }
    vesselParts.collision = vesselMesh(pos, 0xb22222);
  }
  for (const m of [vesselParts.fluid, vesselParts.collision]) if (m) vessel.add(m);
  applyDisplayOptions();
}

// Solid or wireframe; fluid or collision mesh of the vessel (falls back to the one the file has).
function applyDisplayOptions() {
  const wire = $("style").value === "wireframe";
  floeMaterial.wireframe = wire;
  for (const m of vesselMaterials) m.wireframe = wire;
  const want = $("mesh").value;
  const shown = vesselParts[want] ? want : (vesselParts.fluid ? "fluid" : "collision");
  for (const k of ["fluid", "collision"]) if (vesselParts[k]) vesselParts[k].visible = k === shown;
}

// The water plane z = 0, translucent, over the tank.
function buildWater(t) {
  if (!(t.length_m > 0)) return;
  const m = new THREE.Mesh(new THREE.PlaneGeometry(t.length_m, t.width_m),
                           new THREE.MeshBasicMaterial({ color: 0x1f5f8b, transparent: true, opacity: 0.25,
                                                         side: THREE.DoubleSide, depthWrite: false }));
  m.position.set(t.length_m / 2, 0, -0.001);
  scene.add(m);
}

// Mean wall time per step of each stage (/timings), shown beside the scene.
function stageTimings() {
  const g = file.get("/timings");
  if (!g) return "";
  const parts = [];
  for (const name of g.keys()) {
    const v = values(file, "/timings/" + name);
    if (!v || !v.length) continue;
    let sum = 0;
    for (const x of v) sum += x;
    parts.push(`${name.replace(/_s$/, "")} ${(1e3 * sum / v.length).toFixed(2)} ms`);
  }
  return parts.length ? "stage timings per step: " + parts.join(", ") : "";
}

// The floes of snapshot i as one triangle mesh (fan triangulation: exact for convex outlines).
function showSnapshot(i) {
  i = Math.max(0, Math.min(snapshots.length - 1, i));
  state.snapshotIndex = i;
  const s = snapshots[i];
  const g = s.group;
  const xy = values(file, g + "/vertices_m"), off = values(file, g + "/vertex_offset");
  const n = off.length - 1;
  const mode = $("color").value;
  const colorSource = mode === "speed" ? values(file, g + "/speed_mps") : mode === "id" ? values(file, g + "/id")
                                                                                         : values(file, g + "/generation");
  let vmax = 0;
  if (mode === "speed") for (const v of colorSource) vmax = Math.max(vmax, v);
  let tris = 0;
  for (let f = 0; f < n; ++f) tris += Math.max(0, off[f + 1] - off[f] - 2);
  const pos = new Float32Array(9 * tris), col = new Float32Array(9 * tris);
  let w = 0;
  for (let f = 0; f < n; ++f) {
    const c = mode === "speed" ? rampColor(vmax > 0 ? colorSource[f] / vmax : 0)
            : mode === "id" ? idColor(colorSource[f]) : GENERATION[Math.max(0, colorSource[f]) % GENERATION.length];
    const a = off[f];
    for (let k = a + 1; k + 1 < off[f + 1]; ++k)
      for (const q of [a, k, k + 1]) {
        pos[w] = xy[2 * q]; pos[w + 1] = xy[2 * q + 1]; pos[w + 2] = 0.01;
        col[w] = c[0] / 255; col[w + 1] = c[1] / 255; col[w + 2] = c[2] / 255;
        w += 3;
      }
  }
  const geo = new THREE.BufferGeometry();
  geo.setAttribute("position", new THREE.BufferAttribute(pos, 3));
  geo.setAttribute("color", new THREE.BufferAttribute(col, 3));
  if (floeMesh) { scene.remove(floeMesh); floeMesh.geometry.dispose(); }
  floeMesh = new THREE.Mesh(geo, floeMaterial);
  scene.add(floeMesh);
  state.floesDrawn = n;
  const vp = values(file, g + "/vessel_position_m"), vq = values(file, g + "/vessel_orientation");
  if (vp && vq) {
    vessel.position.set(vp[0], vp[1], vp[2]);
    vessel.quaternion.set(vq[0], vq[1], vq[2], vq[3]);   // stored x, y, z, w
  }
  showContacts(g);
  state.time_s = s.time_s;
  $("scrub").value = String(i);
  $("clock").textContent = `t = ${s.time_s.toFixed(2)} s   step ${s.step}   ${n} floes   (${i + 1}/${snapshots.length})`;
  drawPlot();
}

// The snapshot's vessel contacts as arrows along the normal force on the hull, ending at the contact point.
function showContacts(g) {
  if (contactArrows) { scene.remove(contactArrows); contactArrows.geometry.dispose(); contactArrows = null; }
  state.contactsDrawn = 0;
  const p = values(file, g + "/vessel_contacts/point_m"), n = values(file, g + "/vessel_contacts/normal");
  const f = values(file, g + "/vessel_contacts/normal_force_N");
  const limited = values(file, g + "/vessel_contacts/crushing_limited");
  if (!p || !n || !f || !f.length) return;
  let fmax = 0;
  for (const x of f) fmax = Math.max(fmax, x);
  const scale = fmax > 0 ? 0.3 * vesselLength_m / fmax : 0;
  const pos = new Float32Array(6 * f.length), col = new Float32Array(6 * f.length);
  for (let k = 0; k < f.length; ++k) {
    const len = scale * f[k];
    for (let c = 0; c < 3; ++c) {
      pos[6 * k + c] = p[3 * k + c] - len * n[3 * k + c];   // tail on the ice side
      pos[6 * k + 3 + c] = p[3 * k + c];                    // head at the hull
    }
    const rgb = limited && limited[k] ? [1, 0.25, 0.2] : [1, 0.85, 0.2];
    col.set(rgb, 6 * k);
    col.set(rgb, 6 * k + 3);
  }
  const geo = new THREE.BufferGeometry();
  geo.setAttribute("position", new THREE.BufferAttribute(pos, 3));
  geo.setAttribute("color", new THREE.BufferAttribute(col, 3));
  contactArrows = new THREE.LineSegments(geo, new THREE.LineBasicMaterial({ vertexColors: true, depthTest: false }));
  contactArrows.renderOrder = 1;   // over the hull: the contacts are on its surface
  scene.add(contactArrows);
  state.contactsDrawn = f.length;
}

// A "nice" tick spacing (1, 2 or 5 times a power of ten) for about `count` ticks over `span`.
function tickStep(span, count) {
  const raw = span / Math.max(1, count), p = Math.pow(10, Math.floor(Math.log10(raw)));
  return [1, 2, 5, 10].map((m) => m * p).find((s) => s >= raw);
}

// ---- load plot: contact force x and y over time, cursor at the snapshot time ----
function drawPlot() {
  const cv = $("plot");
  const w = cv.width = cv.clientWidth, h = cv.height = cv.clientHeight;
  const ctx = cv.getContext("2d");
  ctx.fillStyle = "#14222f";
  ctx.fillRect(0, 0, w, h);
  if (!series || series.t.length < 2) return;
  const { t, f } = series;
  let lo = Infinity, hi = -Infinity;
  for (let k = 0; k < f.length; k += 3) { lo = Math.min(lo, f[k], f[k + 1]); hi = Math.max(hi, f[k], f[k + 1]); }
  if (!(hi > lo)) { lo -= 1; hi += 1; }
  const left = 56, bottom = 28, top = 16;
  const X = (x) => left + (w - left - 10) * (x - t[0]) / (t[t.length - 1] - t[0]);
  const Y = (y) => h - bottom - (h - bottom - top) * (y - lo) / (hi - lo);
  ctx.font = "11px sans-serif";
  ctx.fillStyle = "#9ab";
  ctx.strokeStyle = "#345";
  // Axes with ticks: time [s] below, force [N] on the left.
  const dtick = tickStep(t[t.length - 1] - t[0], Math.max(2, Math.floor((w - left) / 80)));
  ctx.textAlign = "center";
  for (let x = Math.ceil(t[0] / dtick) * dtick; x <= t[t.length - 1] + 1e-9; x += dtick) {
    ctx.beginPath(); ctx.moveTo(X(x), top); ctx.lineTo(X(x), h - bottom); ctx.stroke();
    ctx.fillText(Number(x.toPrecision(6)).toString(), X(x), h - bottom + 12);
  }
  ctx.fillText("time [s]", left + (w - left) / 2, h - 3);
  ctx.textAlign = "right";
  const ftick = tickStep(hi - lo, 4);
  for (let y = Math.ceil(lo / ftick) * ftick; y <= hi + 1e-9 * Math.abs(hi); y += ftick) {
    ctx.beginPath(); ctx.moveTo(left, Y(y)); ctx.lineTo(w - 10, Y(y)); ctx.stroke();
    ctx.fillText(Number(y.toPrecision(4)).toString(), left - 4, Y(y) + 4);
  }
  ctx.textAlign = "left";
  ctx.fillText("contact force on the vessel [N], world frame:", left, 11);
  ctx.fillStyle = "#f0c040";
  ctx.fillText("x", left + 250, 11);
  ctx.fillStyle = "#60c0f0";
  ctx.fillText("y", left + 264, 11);
  for (const [comp, color] of [[0, "#f0c040"], [1, "#60c0f0"]]) {
    ctx.strokeStyle = color;
    ctx.beginPath();
    const stride = Math.max(1, Math.floor(t.length / (2 * w)));
    for (let k = 0; k < t.length; k += stride) (k ? ctx.lineTo : ctx.moveTo).call(ctx, X(t[k]), Y(f[3 * k + comp]));
    ctx.stroke();
  }
  ctx.strokeStyle = "#ff5050";
  ctx.beginPath();
  ctx.moveTo(X(state.time_s), 0);
  ctx.lineTo(X(state.time_s), h);
  ctx.stroke();
}

// ---- playback ----
let last = performance.now(), acc = 0;
const FRAME_S = 0.1;   // seconds of wall time per snapshot
function animate(now) {
  requestAnimationFrame(animate);
  const dt = (now - last) / 1000;
  last = now;
  if (state.playing && snapshots.length > 1) {
    acc += dt;
    if (acc >= FRAME_S) {
      acc = 0;
      showSnapshot((state.snapshotIndex + 1) % snapshots.length);
    }
  }
  controls.update();
  renderer.render(scene, camera);
}

function setPlaying(p) {
  state.playing = p;
  $("play").textContent = p ? "pause" : "play";
}

async function main() {
  const params = new URLSearchParams(location.search);
  const url = params.get("file") || "/result.h5";
  const { FS } = await h5wasm.ready;
  const response = await fetch(url);
  if (!response.ok) throw new Error(`cannot fetch ${url}: HTTP ${response.status}`);
  FS.writeFile("result.h5", new Uint8Array(await response.arrayBuffer()));
  file = new h5wasm.File("result.h5", "r");
  const snapGroup = file.get("/snapshots");
  snapshots = (snapGroup ? snapGroup.keys() : []).map((name) => {
    const g = file.get("/snapshots/" + name);
    return { group: "/snapshots/" + name, step: attr(g, "step"), time_s: attr(g, "time_s") };
  }).sort((a, b) => a.step - b.step);
  state.snapshotCount = snapshots.length;
  const tank = file.get("/tank");
  if (tank) {
    const t = { length_m: attr(tank, "length_m"), width_m: attr(tank, "width_m"), depth_m: attr(tank, "depth_m") };
    buildTank(t);
    buildWater(t);
  }
  buildVessel();
  const t = values(file, "/timeseries/time_s"), f = values(file, "/timeseries/contact_force_N");
  if (t && f) series = { t, f };
  $("scrub").max = String(Math.max(0, snapshots.length - 1));
  $("scrub").addEventListener("input", (e) => { setPlaying(false); showSnapshot(Number(e.target.value)); });
  $("play").addEventListener("click", () => setPlaying(!state.playing));
  $("back").addEventListener("click", () => { setPlaying(false); showSnapshot(state.snapshotIndex - 1); });
  $("next").addEventListener("click", () => { setPlaying(false); showSnapshot(state.snapshotIndex + 1); });
  $("color").addEventListener("change", () => showSnapshot(state.snapshotIndex));
  $("style").addEventListener("change", applyDisplayOptions);
  $("mesh").addEventListener("change", applyDisplayOptions);
  window.addEventListener("keydown", (e) => {
    if (e.key === " ") setPlaying(!state.playing);
    if (e.key === "ArrowRight") showSnapshot(state.snapshotIndex + 1);
    if (e.key === "ArrowLeft") showSnapshot(state.snapshotIndex - 1);
    if (e.key === "Home") { setPlaying(false); showSnapshot(0); }
    if (e.key === "End") { setPlaying(false); showSnapshot(snapshots.length - 1); }
  });
  resize();
  if (snapshots.length) showSnapshot(0);
  $("status").textContent = `${url}: ${snapshots.length} snapshots, ${t ? t.length : 0} steps`;
  $("timings").textContent = stageTimings();
  state.ready = true;
  requestAnimationFrame(animate);
}

main().catch((e) => {
  state.error = String(e);
  $("status").textContent = "error: " + e;
  console.error(e);
});
