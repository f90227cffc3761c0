// coursekit's 3D view in the browser: an anywidget front end that draws the kernel's scene with three.js (WebGL).
//
// The kernel (coursekit/viz/webview.py) sends the scene as "patches": custom widget messages that carry only what
// changed (vertex arrays as binary buffers, 4x4 matrices, colours, camera, overlays). This module keeps the scene
// in one store per widget model, draws it in every displayed copy of the view, turns the camera itself (arcball
// drag, wheel, keyboard: no kernel round trip), and acknowledges each patch once a frame shows it, so the kernel
// never sends faster than the page draws (back-pressure).
//
// Built into coursekit/viz/static/view.js by `make js` (npm run build, esbuild); that file is committed, so a
// student needs no npm. Nothing is fetched from the network.

import {
  Box3,
  BufferAttribute,
  BufferGeometry,
  Color,
  FrontSide,
  ColorManagement,
  LinearSRGBColorSpace,
  Matrix4,
  Mesh,
  OrthographicCamera,
  PerspectiveCamera,
  Points,
  Scene,
  ShaderMaterial,
  Sphere,
  Vector3,
  WebGLRenderer,
  DoubleSide,
} from "three";
import { LineSegments2 } from "three/examples/jsm/lines/LineSegments2.js";
import { LineSegmentsGeometry } from "three/examples/jsm/lines/LineSegmentsGeometry.js";
import { LineMaterial } from "three/examples/jsm/lines/LineMaterial.js";

// VTK writes colours to the framebuffer as they are; so does this view (no sRGB conversion), to look the same.
ColorManagement.enabled = false;

const MAX_LIGHTS = 8;

// Line segments for three.js's LineMaterial (screen-space widths, round caps), without instancing. three.js's
// LineSegmentsGeometry draws each segment as an instance of an 8-corner template; in a software WebGL
// (SwiftShader: Chromium without a GPU) every instance costs its own setup, about 13 us: 07's 1500 wireframe edges
// took 19.6 ms of a 25 ms frame. Here every segment's corners are written out, each carrying the segment's ends
// as ordinary attributes under the names LineMaterial's shader reads (instanceStart, ...): the same shader, one
// plain indexed draw (7.6 ms). A line no wider than a device pixel gets only the template's middle quad: its round
// caps would reach half a pixel past the ends, as VTK's one-pixel lines do not (4.0 ms). Past MAX_FLAT_SEGMENTS
// memory would outweigh the gain, and LineSegmentsGeometry's instancing is used.
const SEGMENT_TEMPLATES = {
  capped: {
    corners: [-1, 2, 0, 1, 2, 0, -1, 1, 0, 1, 1, 0, -1, 0, 0, 1, 0, 0, -1, -1, 0, 1, -1, 0],
    uvs: [-1, 2, 1, 2, -1, 1, 1, 1, -1, -1, 1, -1, -1, -2, 1, -2],
    index: [0, 2, 1, 2, 3, 1, 2, 4, 3, 4, 5, 3, 4, 6, 5, 6, 7, 5],
  },
  thin: { corners: [-1, 1, 0, 1, 1, 0, -1, 0, 0, 1, 0, 0], uvs: [-1, 1, 1, 1, -1, -1, 1, -1], index: [0, 2, 1, 2, 3, 1] },
};
const MAX_FLAT_SEGMENTS = 65536;

// per corner, its segment's start and end (3 floats each, from 6 per segment)
function spreadEnds(pairs, n, k, start, end) {
  for (let s = 0; s < n; s++) {
    const a = 6 * s;
    for (let v = 0; v < k; v++) {
      const o = 3 * (k * s + v);
      start[o] = pairs[a]; start[o + 1] = pairs[a + 1]; start[o + 2] = pairs[a + 2];
      end[o] = pairs[a + 3]; end[o + 1] = pairs[a + 4]; end[o + 2] = pairs[a + 5];
    }
  }
}

function flatSegments(n, template, withColors) {
  const t = SEGMENT_TEMPLATES[template];
  const k = t.corners.length / 3;
  const m = t.index.length;
  const g = new BufferGeometry();
  const corners = new Float32Array(3 * k * n);
  const uvs = new Float32Array(2 * k * n);
  const index = k * n > 65535 ? new Uint32Array(m * n) : new Uint16Array(m * n);
  for (let s = 0; s < n; s++) {
    corners.set(t.corners, 3 * k * s);
    uvs.set(t.uvs, 2 * k * s);
    for (let i = 0; i < m; i++) index[m * s + i] = t.index[i] + k * s;
  }
  g.setIndex(new BufferAttribute(index, 1));
  g.setAttribute("position", new BufferAttribute(corners, 3));
  g.setAttribute("uv", new BufferAttribute(uvs, 2));
  const names = withColors ? ["instanceStart", "instanceEnd", "instanceColorStart", "instanceColorEnd"]
    : ["instanceStart", "instanceEnd"];
  for (const name of names) g.setAttribute(name, new BufferAttribute(new Float32Array(3 * k * n), 3));
  g.userData.flat = { n, template, withColors, k };
  return g;
}

// The geometry for these segments (6 floats each) and colours (3 bytes a point, or null): `old` rewritten in
// place when it has the same count and template, else a new one.
function segmentsGeometry(old, positions, colors, template, maxFlat = MAX_FLAT_SEGMENTS) {
  const n = positions.length / 6;
  const unit = colors ? Float32Array.from(colors, (c) => c / 255) : null;
  if (n > maxFlat) {
    const g = new LineSegmentsGeometry();
    g.setPositions(positions);
    if (unit) g.setColors(unit);
    return g;
  }
  const f = old && old.userData.flat;
  const same = f && f.n === n && f.template === template && f.withColors === !!colors;
  const g = same ? old : flatSegments(n, template, !!colors);
  const a = g.attributes;
  const k = g.userData.flat.k;
  spreadEnds(positions, n, k, a.instanceStart.array, a.instanceEnd.array);
  a.instanceStart.needsUpdate = a.instanceEnd.needsUpdate = true;
  if (unit) {
    spreadEnds(unit, n, k, a.instanceColorStart.array, a.instanceColorEnd.array);
    a.instanceColorStart.needsUpdate = a.instanceColorEnd.needsUpdate = true;
  }
  // the bounds of the segments themselves (the corner template's would cull them wrongly)
  g.boundingSphere = new Box3().setFromArray(positions).getBoundingSphere(g.boundingSphere || new Sphere());
  return g;
}

// ------------------------------------------------------------------------------------------------------------
// Level of detail while the hand moves, as ParaView and VTK's vtkLODActor do: a mesh of more than
// LOD_MIN_TRIANGLES is drawn, while a drag or the wheel or keys move the view or a bound slider and for
// LOD_HOLD_MS after the last input, as a coarser copy made by vertex clustering; the frame drawn once the hand
// rests is the whole mesh. In a software WebGL (SwiftShader) a frame costs about 0.6 us a triangle: 100k
// triangles draw in 65-80 ms, twice what 30 frames a second leave.
// ------------------------------------------------------------------------------------------------------------
const LOD_MIN_TRIANGLES = 40000;
const LOD_TRIANGLES = 10000;
const LOD_HOLD_MS = 200;

// Vertex clustering: the cells of a uniform grid whose size makes a surface of this area give about `target`
// triangles (a cell ~ h^2 of surface, one vertex each, two triangles a vertex), the vertices of a cell become
// one, and triangles with two corners in one cell go. The vertices on an open surface's border (an edge of one
// triangle) are clustered apart from the others in their cell, so the border stays where it is instead of
// fraying inwards. Made once per topology; the coarse vertices follow the mesh as it moves (clusterMeans). Null
// when it would not save at least half the triangles.
function clusterMesh(positions, index, target) {
  const nv = positions.length / 3;
  const lo = [Infinity, Infinity, Infinity];
  const hi = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < positions.length; i += 3) {
    for (let k = 0; k < 3; k++) {
      const x = positions[i + k];
      if (x < lo[k]) lo[k] = x;
      if (x > hi[k]) hi[k] = x;
    }
  }
  let area = 0;
  for (let f = 0; f < index.length; f += 3) {
    const a = 3 * index[f], b = 3 * index[f + 1], c = 3 * index[f + 2];
    const ux = positions[b] - positions[a], uy = positions[b + 1] - positions[a + 1], uz = positions[b + 2] - positions[a + 2];
    const vx = positions[c] - positions[a], vy = positions[c + 1] - positions[a + 1], vz = positions[c + 2] - positions[a + 2];
    area += 0.5 * Math.hypot(uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx);
  }
  const h = Math.sqrt((2 * area) / target);
  if (!(h > 0) || !Number.isFinite(h)) return null;
  const dims = [0, 1, 2].map((k) => Math.floor((hi[k] - lo[k]) / h) + 1);
  if (dims[0] * dims[1] * dims[2] * 2 > 2 ** 52 || nv * nv > 2 ** 52) return null;
  const edges = new Map(); // edge (lower vertex * nv + higher) -> the triangles that have it
  for (let f = 0; f < index.length; f += 3) {
    for (let e = 0; e < 3; e++) {
      const a = index[f + e], b = index[f + ((e + 1) % 3)];
      const key = a < b ? a * nv + b : b * nv + a;
      edges.set(key, (edges.get(key) || 0) + 1);
    }
  }
  const border = new Uint8Array(nv);
  for (const [key, count] of edges) {
    if (count !== 1) continue;
    const a = Math.floor(key / nv);
    border[a] = 1;
    border[key - a * nv] = 1;
  }
  const cells = new Map();
  const cluster = new Uint32Array(nv);
  for (let i = 0; i < nv; i++) {
    const ix = Math.floor((positions[3 * i] - lo[0]) / h);
    const iy = Math.floor((positions[3 * i + 1] - lo[1]) / h);
    const iz = Math.floor((positions[3 * i + 2] - lo[2]) / h);
    const key = 2 * (ix + dims[0] * (iy + dims[1] * iz)) + border[i];
    let c = cells.get(key);
    if (c === undefined) { c = cells.size; cells.set(key, c); }
    cluster[i] = c;
  }
  const faces = [];
  for (let f = 0; f < index.length; f += 3) {
    const a = cluster[index[f]], b = cluster[index[f + 1]], c = cluster[index[f + 2]];
    if (a !== b && b !== c && a !== c) faces.push(a, b, c);
  }
  if (faces.length > index.length / 2) return null;
  const counts = new Float32Array(cells.size);
  for (let i = 0; i < nv; i++) counts[cluster[i]] += 1;
  return { cluster, counts, n: cells.size, index: Uint32Array.from(faces) };
}

// whether a thing is a mesh large enough to be drawn coarse while the hand moves
function coarsens(t) {
  const index = t.object3d.geometry.index;
  return t.kind === "mesh" && !!index && index.count / 3 > LOD_MIN_TRIANGLES;
}

// each coarse vertex the mean of its cell's vertices (stride 3: positions, or colours as 0..1)
function clusterMeans(lod, values, out) {
  out.fill(0);
  const cl = lod.cluster;
  for (let i = 0; i < cl.length; i++) {
    const o = 3 * cl[i];
    out[o] += values[3 * i]; out[o + 1] += values[3 * i + 1]; out[o + 2] += values[3 * i + 2];
  }
  for (let c = 0; c < lod.n; c++) {
    const k = 1 / lod.counts[c];
    out[3 * c] *= k; out[3 * c + 1] *= k; out[3 * c + 2] *= k;
  }
  return out;
}

// ------------------------------------------------------------------------------------------------------------
// The store: the scene as the kernel last described it (shared by every displayed copy of one view)
// ------------------------------------------------------------------------------------------------------------

function typed(buffers, index, Kind) {
  if (index === undefined || index === null) return null;
  const dv = buffers[index];
  // copy: a message's buffers need not be aligned for a Float32Array view
  const bytes = dv.buffer.slice(dv.byteOffset, dv.byteOffset + dv.byteLength);
  return new Kind(bytes);
}

// The arrays an object's spec carries, by name, as typed arrays (null: the array was removed).
const ARRAY_KINDS = { positions: Float32Array, index: Uint32Array, colors: Uint8Array };

function specArrays(spec, buffers) {
  const out = {};
  const a = spec.arrays || {};
  for (const [name, Kind] of Object.entries(ARRAY_KINDS)) if (name in a) out[name] = typed(buffers, a[name], Kind);
  return out;
}

function makeStore(model) {
  const store = {
    objects: new Map(), // id -> {spec fields, arrays, version}
    camera: null,
    cameraVersion: 0,
    lights: [],
    background: [1, 1, 1],
    texts: [],
    bars: [],
    alt: "",
    tag: null,
    seq: 0,
    version: 0,
    views: new Set(),
    pendingAck: null,
    model,
    state: null, // {epoch, values}: what the scene shown is a function of (see Frames ahead)
    tables: new Map(), // slider model id -> its table of frames ahead
    incoming: new Map(), // tables whose messages are still arriving
  };
  store.busy = { patchMs: 0, patches: 0, drawMs: 0, draws: 0 }; // where the page's time goes (benchmark)
  model.on("msg:custom", (msg, buffers) => {
    if (msg && store.inputAnswered) store.inputAnswered(msg.type === "input" ? msg.seq : msg.input);
    if (msg && msg.type === "ahead") { receiveTable(store, msg, buffers || []); return; }
    if (!msg || msg.type !== "scene") return;
    const t0 = performance.now();
    applyPatch(store, msg, buffers || []);
    store.busy.patchMs += performance.now() - t0;
    store.busy.patches++;
    if (store.reconcile) store.reconcile();
  });
  return store;
}

// ------------------------------------------------------------------------------------------------------------
// Frames ahead (coursekit/viz/ahead.py): for one slider, the fields and arrays of the objects that change with
// it, at every value it can take, made by the kernel while the controls rest. A drag of that slider is drawn
// from the table at once, without a round trip, while the table holds: the same epoch (nothing else changed the
// scene), the other sliders where the table was made, and the scene now showing those other values.
// ------------------------------------------------------------------------------------------------------------

function decodeSpecs(specs, buffers) {
  const out = new Map();
  for (const spec of specs || []) {
    const fields = {};
    for (const [k, v] of Object.entries(spec)) if (k !== "id" && k !== "arrays") fields[k] = v;
    out.set(spec.id, { fields, arrays: specArrays(spec, buffers) });
  }
  return out;
}

function receiveTable(store, msg, buffers) {
  const state = store.state || {};
  if (msg.epoch !== state.epoch) return; // made for a scene this page no longer shows
  let t = store.incoming.get(msg.slider);
  if (msg.part === 0 || !t || t.epoch !== msg.epoch) {
    if (msg.part !== 0) return;
    t = {
      slider: msg.slider, epoch: msg.epoch, others: msg.others || {}, values: msg.values || [],
      base: decodeSpecs(msg.base, buffers), texts: msg.texts || [], bars: msg.bars || [],
      entries: new Array((msg.values || []).length).fill(null), parts: msg.parts, received: 0,
    };
    store.incoming.set(msg.slider, t);
  }
  (msg.entries || []).forEach((e, i) => {
    if (!e) return;
    t.entries[msg.first + i] = {
      objects: decodeSpecs(e.objects, buffers), alt: e.alt, tag: e.tag, texts: e.texts, bars: e.bars,
    };
  });
  t.received++;
  if (t.received === t.parts) {
    store.incoming.delete(msg.slider);
    store.tables.set(msg.slider, t);
    for (const v of store.views) v.root.dataset.ahead = String(store.tables.size);
  }
}

// The entry of table t for a slider value, or -1.
function entryIndex(t, value) {
  const n = t.values.length;
  if (typeof value !== "number" || n === 0) return -1;
  const lo = t.values[0];
  const step = n > 1 ? (t.values[n - 1] - lo) / (n - 1) : 1;
  const k = Math.round((value - lo) / step);
  if (k < 0 || k >= n || !t.entries[k]) return -1;
  return Math.abs(t.values[k] - value) <= 1e-9 * Math.max(1, Math.abs(value)) ? k : -1;
}

// Draw value k of table t: every object the slider moves gets its fields and arrays at that value.
function applyEntry(store, t, k) {
  const e = t.entries[k];
  for (const [id, b] of t.base) {
    let o = store.objects.get(id);
    if (!o) { // shown at other values only (the base has it whole)
      o = { id, kind: b.fields.kind, version: 0, geometryVersion: 0 };
      store.objects.set(id, o);
    }
    const d = e.objects.get(id);
    Object.assign(o, b.fields, d ? d.fields : null);
    for (const name of Object.keys(b.arrays)) {
      const a = d && name in d.arrays ? d.arrays[name] : b.arrays[name];
      if (o[name] !== a) { o[name] = a; o.geometryVersion++; }
    }
    o.version++;
  }
  store.texts = e.texts || t.texts;
  store.bars = e.bars || t.bars;
  store.alt = e.alt;
  store.tag = e.tag;
  store.state = { epoch: t.epoch, values: Object.assign({}, t.others, { [t.slider]: t.values[k] }) };
  store.version++;
  store.aheadDrawn = (store.aheadDrawn || 0) + 1;
  store.fromTable = true;
  for (const v of store.views) v.invalidate();
}

// Show the sliders' values from a table if one holds for them (values: model id -> value, as the page's sliders
// have them); true if drawn (or shown already).
function drawAhead(store, values) {
  const state = store.state;
  if (!state || !state.values) return false;
  let differ = 0;
  for (const [id, v] of Object.entries(values)) if (state.values[id] !== v) differ++;
  if (differ === 0) return true;
  for (const t of store.tables.values()) {
    if (t.epoch !== state.epoch || !(t.slider in values)) continue;
    let holds = true;
    for (const [id, v] of Object.entries(t.others)) {
      if (values[id] !== v || state.values[id] !== v) { holds = false; break; }
    }
    if (!holds) continue;
    const k = entryIndex(t, values[t.slider]);
    if (k >= 0) { applyEntry(store, t, k); return true; }
  }
  return false;
}

function applyPatch(store, msg, buffers) {
  store.fromTable = false;
  if (msg.full) store.objects.clear();
  for (const id of msg.remove || []) store.objects.delete(id);
  for (const spec of msg.objects || []) {
    let o = store.objects.get(spec.id);
    if (!o) {
      o = { id: spec.id, kind: spec.kind, version: 0, geometryVersion: 0 };
      store.objects.set(spec.id, o);
    }
    for (const [k, v] of Object.entries(spec)) {
      if (k === "arrays") continue;
      o[k] = v;
    }
    for (const [name, a] of Object.entries(specArrays(spec, buffers))) { o[name] = a; o.geometryVersion++; }
    o.version++;
  }
  if (msg.camera) { store.camera = msg.camera; store.cameraVersion++; }
  if (msg.lights) store.lights = msg.lights;
  if (msg.background) store.background = msg.background;
  if (msg.texts) store.texts = msg.texts;
  if (msg.bars) store.bars = msg.bars;
  if (typeof msg.alt === "string") store.alt = msg.alt;
  if ("tag" in msg) store.tag = msg.tag;
  if (msg.size) store.size = msg.size;
  if (msg.state) {
    if (!store.state || msg.state.epoch !== store.state.epoch) {
      store.tables.clear();
      store.incoming.clear();
      for (const v of store.views) v.root.dataset.ahead = "0";
    }
    store.state = msg.state;
  }
  store.seq = msg.seq;
  store.version++;
  if (store.views.size === 0) ack(store, msg.seq);
  else {
    store.pendingAck = msg.seq;
    for (const v of store.views) v.invalidate();
  }
}

// Tell the kernel which frame is drawn: every other frame, or after 50 ms (each message to the kernel costs it,
// the server and JupyterLab a little).
function ack(store, seq) {
  store.drawnSeq = Math.max(store.drawnSeq || 0, seq);
  if (seq - (store.ackedSeq || 0) >= 2) { sendAck(store); return; }
  clearTimeout(store.ackTimer);
  store.ackTimer = setTimeout(() => sendAck(store), 50);
}

function sendAck(store) {
  clearTimeout(store.ackTimer);
  if ((store.drawnSeq || 0) <= (store.ackedSeq || 0)) return;
  store.ackedSeq = store.drawnSeq;
  try {
    store.model.send({ type: "ack", seq: store.ackedSeq });
  } catch (e) {
    /* the kernel is gone: nothing to tell */
  }
}

// ------------------------------------------------------------------------------------------------------------
// Materials: VTK's shading (ambient + diffuse + specular per light, two-sided), flat or smooth
// ------------------------------------------------------------------------------------------------------------

const SURFACE_VERTEX = `
  attribute vec3 color;
  uniform vec3 uColor;
  uniform bool uVertexColors;
  varying vec3 vColor;
  varying vec3 vNormal;
  varying vec3 vViewPosition;
  void main() {
    vec4 mv = modelViewMatrix * vec4(position, 1.0);
    vViewPosition = mv.xyz;
    #ifdef SMOOTH
      vNormal = normalMatrix * normal;
    #endif
    vColor = uVertexColors ? color : uColor;
    gl_Position = projectionMatrix * mv;
  }
`;

// The lights' loop written out with constant indices (LIGHTS, a define, is the number of lights): SwiftShader
// (Chromium without a GPU) runs a loop that indexes the uniform arrays several times slower.
function lightTerms() {
  let out = "";
  for (let i = 0; i < MAX_LIGHTS; i++) {
    out += `
    #if LIGHTS > ${i}
      d = max(dot(n, uLightDir[${i}]), 0.0);
      diffuse += d * uLightColor[${i}];
      #ifdef SPECULAR
        if (d > 0.0) specular += pow(max(dot(reflect(-uLightDir[${i}], n), V), 0.0), uSpecularPower) * uLightColor[${i}];
      #endif
    #endif`;
  }
  return out;
}

const SHADE = `
  uniform vec3 uLightDir[${MAX_LIGHTS}];
  uniform vec3 uLightColor[${MAX_LIGHTS}];
  uniform float uAmbient, uDiffuse, uSpecular, uSpecularPower;
  uniform bool uLighting;
  vec3 shade(vec3 color, vec3 n, vec3 viewPosition) {
    if (!uLighting) return color;
    vec3 V = normalize(-viewPosition);
    vec3 diffuse = vec3(0.0);
    vec3 specular = vec3(0.0);
    float d;
    ${lightTerms()}
    return color * (uAmbient + uDiffuse * diffuse) + uSpecular * specular;
  }
`;

const SURFACE_FRAGMENT = `
  uniform float uOpacity;
  varying vec3 vColor;
  varying vec3 vNormal;
  varying vec3 vViewPosition;
  ${SHADE}
  void main() {
    #ifdef SMOOTH
      vec3 n = normalize(vNormal);
      if (!gl_FrontFacing) n = -n;
    #else
      vec3 n = normalize(cross(dFdx(vViewPosition), dFdy(vViewPosition)));
    #endif
    gl_FragColor = vec4(clamp(shade(vColor, n, vViewPosition), 0.0, 1.0), uOpacity);
  }
`;

const POINTS_VERTEX = `
  attribute vec3 color;
  uniform vec3 uColor;
  uniform bool uVertexColors;
  uniform float uSize;
  varying vec3 vColor;
  varying vec3 vViewPosition;
  void main() {
    vec4 mv = modelViewMatrix * vec4(position, 1.0);
    vViewPosition = mv.xyz;
    vColor = uVertexColors ? color : uColor;
    gl_PointSize = uSize;
    gl_Position = projectionMatrix * mv;
  }
`;

const POINTS_FRAGMENT = `
  uniform float uOpacity;
  uniform bool uSpheres;
  varying vec3 vColor;
  varying vec3 vViewPosition;
  ${SHADE}
  void main() {
    vec3 color = vColor;
    if (uSpheres) {
      vec2 c = gl_PointCoord * 2.0 - 1.0;
      c.y = -c.y;
      float r2 = dot(c, c);
      if (r2 > 1.0) discard;
      color = shade(vColor, vec3(c, sqrt(1.0 - r2)), vViewPosition);
    }
    gl_FragColor = vec4(clamp(color, 0.0, 1.0), uOpacity);
  }
`;

function lightUniforms() {
  const dirs = [];
  const cols = [];
  for (let i = 0; i < MAX_LIGHTS; i++) { dirs.push(new Vector3()); cols.push(new Vector3()); }
  return { uLightDir: { value: dirs }, uLightColor: { value: cols } };
}

// the compile-time switches of a material: smooth normals, specular term, number of lights
function materialDefines(o, lights) {
  const d = { LIGHTS: Math.max(1, Math.min(MAX_LIGHTS, lights)) };
  if (o.smooth) d.SMOOTH = 1;
  if ((o.specular ?? 0) > 0) d.SPECULAR = 1;
  return d;
}

function sameDefines(a, b) {
  const ka = Object.keys(a);
  return ka.length === Object.keys(b).length && ka.every((k) => a[k] === b[k]);
}

function surfaceMaterial(o) {
  const m = new ShaderMaterial({
    vertexShader: SURFACE_VERTEX,
    fragmentShader: SURFACE_FRAGMENT,
    defines: { LIGHTS: 1 },
    uniforms: {
      uColor: { value: new Color() },
      uVertexColors: { value: false },
      uOpacity: { value: 1 },
      uAmbient: { value: 0 }, uDiffuse: { value: 1 }, uSpecular: { value: 0 }, uSpecularPower: { value: 1 },
      uLighting: { value: true },
      ...lightUniforms(),
    },
    side: DoubleSide,
  });
  m.extensions = { derivatives: true };
  return m;
}

function pointsMaterial() {
  return new ShaderMaterial({
    vertexShader: POINTS_VERTEX,
    fragmentShader: POINTS_FRAGMENT,
    defines: { LIGHTS: 1 },
    uniforms: {
      uColor: { value: new Color() },
      uVertexColors: { value: false },
      uOpacity: { value: 1 },
      uSize: { value: 4 },
      uSpheres: { value: true },
      uAmbient: { value: 0 }, uDiffuse: { value: 1 }, uSpecular: { value: 0 }, uSpecularPower: { value: 1 },
      uLighting: { value: true },
      ...lightUniforms(),
    },
  });
}

function setCommonUniforms(m, o) {
  const u = m.uniforms;
  const c = o.color || [1, 1, 1];
  u.uColor.value.setRGB(c[0], c[1], c[2]);
  u.uVertexColors.value = !!o.colors;
  u.uOpacity.value = o.opacity === undefined ? 1 : o.opacity;
  u.uAmbient.value = o.ambient ?? 0;
  u.uDiffuse.value = o.diffuse ?? 1;
  u.uSpecular.value = o.specular ?? 0;
  u.uSpecularPower.value = o.specularPower ?? 1;
  u.uLighting.value = o.lighting !== false;
  const translucent = u.uOpacity.value < 1;
  if (m.transparent !== translucent) {
    m.transparent = translucent;
    m.depthWrite = !translucent;
    m.needsUpdate = true;
  }
}

// ------------------------------------------------------------------------------------------------------------
// One displayed copy of the view
// ------------------------------------------------------------------------------------------------------------

const FONT = "'DejaVu Sans', 'Bitstream Vera Sans', Verdana, sans-serif";
let measureContext = null;

// The font size VTK's corner annotation draws at: the largest size f at which the texts of opposite corners
// fit beside each other and above each other in the view, scaled by linear * f^nonlinear, within
// [minSize, maxSize] (vtkCornerAnnotation's rule, which pyvista's add_text uses with linear = font_size / 2).
function cornerFontSize(texts, w, h) {
  if (!texts.length) return 12;
  measureContext = measureContext || document.createElement("canvas").getContext("2d");
  measureContext.font = `100px ${FONT}`;
  const size = {};
  for (const t of texts) {
    const lines = t.text.split("\n");
    const width = Math.max(...lines.map((l) => measureContext.measureText(l).width)) / 100;
    size[t.position] = { width, height: lines.length * 1.15 };
  }
  const get = (p, k) => (size[p] ? size[p][k] : 0);
  const widthUnits = Math.max(get("upper_left", "width") + get("upper_right", "width"),
                              get("lower_left", "width") + get("lower_right", "width"),
                              get("upper_edge", "width"), get("lower_edge", "width"), 1e-6);
  const heightUnits = Math.max(get("upper_left", "height") + get("lower_left", "height"),
                               get("upper_right", "height") + get("lower_right", "height"),
                               get("left_edge", "height"), get("right_edge", "height"), 1e-6);
  const fit = Math.min((w - 8) / widthUnits, (h - 8) / heightUnits);
  const t0 = texts[0];
  let f = (t0.linear ?? 5) * Math.pow(Math.max(fit, 1), t0.nonlinear ?? 0.35);
  f = Math.min(f, t0.maxSize ?? 200, fit);
  f = Math.max(f, t0.minSize ?? 4);
  return Math.floor(f);
}

function hexByte(x) {
  return Math.round(Math.max(0, Math.min(1, x)) * 255);
}

function cssColor(c) {
  return `rgb(${hexByte(c[0])}, ${hexByte(c[1])}, ${hexByte(c[2])})`;
}

// The arcball (coursekit.arcball): normalized coordinates (y up, unit circle inscribed in the shorter side).
function normalized(px, py, w, h) {
  const half = 0.5 * Math.min(w, h);
  return [(px - 0.5 * w) / half, (0.5 * h - py) / half];
}

function projectToSphere(x, y) {
  const d2 = x * x + y * y;
  if (d2 <= 1) return new Vector3(x, y, Math.sqrt(1 - d2));
  const d = Math.sqrt(d2);
  return new Vector3(x / d, y / d, 0);
}

// The rotation matrix (3x3 as Matrix4) of the arcball quaternion q = (p0.p1, p0 x p1): a turn by twice the arc.
function arcballMatrix(p0, p1) {
  const w = p0.dot(p1);
  const v = new Vector3().crossVectors(p0, p1);
  const n = Math.hypot(w, v.x, v.y, v.z) || 1;
  const [qw, qx, qy, qz] = [w / n, v.x / n, v.y / n, v.z / n];
  return new Matrix4().set(
    1 - 2 * (qy * qy + qz * qz), 2 * (qx * qy - qw * qz), 2 * (qx * qz + qw * qy), 0,
    2 * (qx * qy + qw * qz), 1 - 2 * (qx * qx + qz * qz), 2 * (qy * qz - qw * qx), 0,
    2 * (qx * qz - qw * qy), 2 * (qy * qz + qw * qx), 1 - 2 * (qx * qx + qy * qy), 0,
    0, 0, 0, 1,
  );
}

function axisMatrix(axis, degrees) {
  const a = (degrees * Math.PI) / 180;
  return new Matrix4().makeRotationAxis(axis, a);
}

class ViewCopy {
  constructor(store, el) {
    this.store = store;
    this.model = store.model;
    this.el = el;
    // unique in the page: each widget model loads this module afresh, so the counter lives on globalThis
    globalThis.__coursekitViewCount = (globalThis.__coursekitViewCount || 0) + 1;
    this.id = `coursekit-view-${globalThis.__coursekitViewCount}`;
    this.things = new Map(); // object id -> {object3d, version, geometryVersion, kind}
    this.frames = [];
    this.pendingInput = null;
    this.cameraVersion = -1;
    this.drawn = { version: -1, camera: null };
    this.scheduled = false;
    this.build();
    store.views.add(this);
    this.invalidate();
  }

  build() {
    const [w, h] = this.store.size || this.model.get("size") || [600, 400];
    this.w = w;
    this.h = h;
    const root = document.createElement("div");
    root.className = "coursekit-view coursekit-webgl";
    root.id = this.id;
    root.tabIndex = 0;
    root.setAttribute("role", "application");
    root.setAttribute("aria-roledescription", "3D view");
    Object.assign(root.style, {
      position: "relative", width: `${w}px`, height: `${h}px`, outline: "none", flex: "0 0 auto",
      touchAction: "none", userSelect: "none", contain: "strict", // what changes inside never lays out the page
    });
    const help = document.createElement("span");
    help.id = `${this.id}-help`;
    help.textContent = "Drag to turn the view, wheel to zoom; with the view focused, arrow keys turn it, "
      + "plus and minus zoom, 0 returns to the first camera.";
    Object.assign(help.style, {
      position: "absolute", width: "1px", height: "1px", overflow: "hidden", clip: "rect(0 0 0 0)",
      whiteSpace: "nowrap",
    });
    root.setAttribute("aria-describedby", help.id);
    const canvas = document.createElement("canvas");
    canvas.setAttribute("aria-hidden", "true");
    Object.assign(canvas.style, { display: "block", width: `${w}px`, height: `${h}px` });
    const textCanvas = document.createElement("canvas");
    textCanvas.setAttribute("aria-hidden", "true");
    textCanvas.className = "coursekit-view-text";
    Object.assign(textCanvas.style, { position: "absolute", left: "0", top: "0", width: `${w}px`, height: `${h}px`,
                                      pointerEvents: "none" });
    const focusRing = () => { root.style.boxShadow = document.activeElement === root ? "0 0 0 2px #1a73e8" : "none"; };
    root.addEventListener("focus", focusRing);
    root.addEventListener("blur", focusRing);
    root.append(canvas, textCanvas, help);
    this.el.appendChild(root);
    this.root = root;
    root.dataset.ahead = String(this.store.tables.size); // how many sliders this page can draw by itself
    this.canvas = canvas;
    this.textCanvas = textCanvas;

    this.maxFlatSegments = MAX_FLAT_SEGMENTS; // lines of more segments are drawn instanced (a test sets 0)
    this.renderer = new WebGLRenderer({ canvas, antialias: false, alpha: false, preserveDrawingBuffer: false,
                                        powerPreference: "high-performance" });
    this.renderer.outputColorSpace = LinearSRGBColorSpace;
    this.renderer.setPixelRatio(window.devicePixelRatio || 1);
    this.renderer.setSize(w, h, false);
    this.renderer.sortObjects = true;
    this.scene = new Scene();
    this.perspective = new PerspectiveCamera(30, w / h, 0.01, 1000);
    this.ortho = new OrthographicCamera(-1, 1, 1, -1, 0.01, 1000);
    this.cam = { position: new Vector3(0, 0, 5), focal: new Vector3(), up: new Vector3(0, 1, 0),
                 viewAngle: 30, parallel: false, parallelScale: 1 };

    // the page's own instruments (tests and benchmarks read them; nothing here depends on them)
    root.__ck = {
      frames: this.frames,
      state: () => ({ seq: this.drawnSeq ?? null, tag: this.drawnTag ?? null, alt: this.root.getAttribute("aria-label"),
                      digest: this.digest(), camera: this.cameraJSON() }),
      snapshot: (type = "image/png", quality = 0.85) => this.snapshot(type, quality),
      count: () => this.frames.length,
      busy: () => ({ ...this.store.busy }),
      // frames ahead: tables held, entries drawn, and whether the scene now shown came from a table
      // the meshes that have a coarse copy for while the hand moves: their triangles, whole and coarse
      coarse: () => [...this.things].filter(([, t]) => t.coarse && t.coarse.mesh).map(([id, t]) => (
        { id, triangles: t.object3d.geometry.index.count / 3, coarse: t.coarse.lod.index.length / 3 })),
      ahead: () => ({ tables: this.store.tables.size, drawn: this.store.aheadDrawn || 0,
                      fromTable: !!this.store.fromTable }),
      // draw these slider values (model id -> value; the others as shown) from a table, as a drag would
      drawAhead: (values) => drawAhead(this.store, Object.assign({}, (this.store.state || {}).values, values)),
      copy: this,
      // this copy drawn now and read back: RGBA bytes, rows from the bottom, the drawing buffer's size
      readBack: () => {
        const gl = this.renderer.getContext();
        this.draw();
        const px = new Uint8Array(gl.drawingBufferWidth * gl.drawingBufferHeight * 4);
        gl.readPixels(0, 0, gl.drawingBufferWidth, gl.drawingBufferHeight, gl.RGBA, gl.UNSIGNED_BYTE, px);
        return px;
      },
      // milliseconds per frame of n frames drawn back to back (each read back, so the GPU work is counted)
      timeDraws: (n = 20) => {
        const gl = this.renderer.getContext();
        const px = new Uint8Array(4);
        const t0 = performance.now();
        for (let i = 0; i < n; i++) { this.draw(); gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px); }
        return (performance.now() - t0) / n;
      },
    };
    this.listen();
  }

  // -- the store -> three.js objects ---------------------------------------------------------------------------
  sync() {
    const store = this.store;
    const lights = store.lights || [];
    if (lights.length !== (this.lights || []).length) for (const t of this.things.values()) t.version = -1;
    this.lightCount = Math.min(lights.length, MAX_LIGHTS);
    this.lights = lights;
    for (const [id, t] of this.things) {
      if (!store.objects.has(id)) {
        this.scene.remove(t.object3d);
        t.object3d.geometry.dispose();
        t.object3d.material.dispose();
        this.dropCoarse(t);
        this.things.delete(id);
      }
    }
    for (const [id, o] of store.objects) {
      let t = this.things.get(id);
      if (t && t.kind !== o.kind) {
        this.scene.remove(t.object3d);
        this.dropCoarse(t);
        this.things.delete(id);
        t = null;
      }
      if (!t) {
        t = { kind: o.kind, version: -1, geometryVersion: -1, object3d: this.make(o) };
        t.object3d.matrixAutoUpdate = false;
        this.scene.add(t.object3d);
        this.things.set(id, t);
      }
      if (t.version === o.version) continue;
      this.update(t, o);
      t.version = o.version;
    }
    if (this.cameraVersion !== store.cameraVersion && store.camera) {
      this.setCamera(store.camera);
      if (!this.firstCamera) this.firstCamera = store.camera;
      this.cameraVersion = store.cameraVersion;
    }
    this.prepareCoarse();
    const bg = store.background || [1, 1, 1];
    this.renderer.setClearColor(new Color(bg[0], bg[1], bg[2]), 1);
    this.syncOverlays();
    this.setAlt(store.alt || "3D view");
  }

  make(o) {
    if (o.kind === "lines") {
      const m = new LineMaterial({ linewidth: 1, vertexColors: false, worldUnits: false });
      return new LineSegments2(new BufferGeometry(), m); // its geometry: segmentsGeometry
    }
    if (o.kind === "points") return new Points(new BufferGeometry(), pointsMaterial());
    return new Mesh(new BufferGeometry(), surfaceMaterial(o));
  }

  update(t, o) {
    const obj = t.object3d;
    obj.visible = o.visible !== false && !!o.positions && o.positions.length > 0;
    if (o.matrix) obj.matrix.fromArray(o.matrix).transpose(); // the kernel sends rows; three.js stores columns
    else obj.matrix.identity();
    obj.matrixWorldNeedsUpdate = true;
    const geometryChanged = t.geometryVersion !== o.geometryVersion;
    t.geometryVersion = o.geometryVersion;
    if (o.kind === "lines") {
      const m = obj.material;
      const width = o.lineWidth || 1;
      const template = width * (window.devicePixelRatio || 1) <= 1 ? "thin" : "capped";
      const f = obj.geometry.userData.flat;
      if ((geometryChanged || (f && f.template !== template)) && o.positions) {
        const g = segmentsGeometry(obj.geometry, o.positions, o.colors, template, this.maxFlatSegments);
        if (g !== obj.geometry) {
          obj.geometry.dispose();
          obj.geometry = g;
        }
      }
      const c = o.colors ? [1, 1, 1] : o.color || [0, 0, 0]; // three.js multiplies the two; VTK uses the scalars'
      m.color.setRGB(c[0], c[1], c[2]);
      const vertexColors = !!o.colors;
      const transparent = (o.opacity ?? 1) < 1;
      if (m.vertexColors !== vertexColors || m.transparent !== transparent) {
        m.vertexColors = vertexColors;
        m.transparent = transparent;
        m.needsUpdate = true; // a new shader variant: only when these switch
      }
      m.linewidth = width;
      m.opacity = o.opacity ?? 1;
      m.resolution.set(this.w, this.h);
      return;
    }
    const g = obj.geometry;
    if (geometryChanged && o.positions) {
      const pos = g.getAttribute("position");
      if (pos && pos.array.length === o.positions.length) {
        pos.array.set(o.positions);
        pos.needsUpdate = true;
      } else {
        g.setAttribute("position", new BufferAttribute(o.positions, 3));
      }
      if (o.kind === "mesh") {
        if (o.index) g.setIndex(new BufferAttribute(o.index, 1));
        else g.setIndex(null);
      }
      if (o.colors) {
        const col = g.getAttribute("color");
        if (col && col.array.length === o.colors.length) {
          col.array.set(o.colors);
          col.needsUpdate = true;
        } else {
          g.setAttribute("color", new BufferAttribute(o.colors, 3, true));
        }
      } else if (g.getAttribute("color")) {
        g.deleteAttribute("color");
      }
      if (o.kind === "mesh" && o.smooth) t.normalsStale = true; // made when drawn (drawInner), not while coarse
      g.computeBoundingSphere();
    }
    const m = obj.material;
    const defines = materialDefines(o.kind === "mesh" ? o : { specular: o.specular }, (this.store.lights || []).length);
    if (!sameDefines(m.defines, defines)) {
      m.defines = defines;
      m.needsUpdate = true;
    }
    if (o.kind === "mesh") {
      if (o.smooth && g.getAttribute("position") && !g.getAttribute("normal")) t.normalsStale = true;
      const side = o.closed ? FrontSide : DoubleSide;
      if (m.side !== side) { m.side = side; m.needsUpdate = true; }
      m.polygonOffset = !!o.polygonOffset;
      m.polygonOffsetFactor = 1;
      m.polygonOffsetUnits = 1;
    } else {
      m.uniforms.uSize.value = (o.pointSize || 4) * (window.devicePixelRatio || 1);
      m.uniforms.uSpheres.value = o.spheres !== false;
    }
    setCommonUniforms(m, o);
  }

  // The text alternative, kept current but written at most every 200 ms (and always the last one): each change
  // of an attribute costs the page a style pass, and a screen reader reads it when it is asked to, not per frame.
  setAlt(alt) {
    this.wantedAlt = alt;
    if (this.altTimer) return;
    const write = () => {
      if (this.root.getAttribute("aria-label") !== this.wantedAlt) this.root.setAttribute("aria-label", this.wantedAlt);
    };
    write();
    this.altTimer = setTimeout(() => { this.altTimer = null; write(); }, 200);
  }

  // The texts and colour bars over the view, drawn on a 2D canvas: changing them lays out nothing in the page.
  syncOverlays() {
    const store = this.store;
    const texts = (store.texts || []).filter((t) => t.text);
    const key = JSON.stringify([texts, store.bars || []]);
    if (key === this.overlayKey) return;
    this.overlayKey = key;
    const ratio = window.devicePixelRatio || 1;
    const c = this.textCanvas;
    if (c.width !== Math.round(this.w * ratio)) { c.width = Math.round(this.w * ratio); c.height = Math.round(this.h * ratio); }
    const g = c.getContext("2d");
    g.setTransform(ratio, 0, 0, ratio, 0, 0);
    g.clearRect(0, 0, this.w, this.h);
    for (const b of store.bars || []) this.drawBar(g, b);
    if (!texts.length) return;
    const size = cornerFontSize(texts, this.w, this.h);
    const lineHeight = Math.round(size * 1.15);
    const m = 4;
    g.font = `${size}px ${FONT}`;
    g.textBaseline = "top";
    for (const t of texts) {
      const lines = t.text.split("\n");
      const p = t.position || "upper_left";
      g.fillStyle = cssColor(t.color || [0, 0, 0]);
      const blockHeight = lines.length * lineHeight;
      let y = p.startsWith("upper") ? m : p.startsWith("lower") ? this.h - m - blockHeight : (this.h - blockHeight) / 2;
      for (const line of lines) {
        const width = g.measureText(line).width;
        let x = m;
        if (p.endsWith("right")) x = this.w - m - width;
        else if (p === "upper_edge" || p === "lower_edge") x = (this.w - width) / 2;
        g.fillText(line, x, y);
        y += lineHeight;
      }
    }
  }

  // A colour bar as VTK draws it: a vertical strip at (x, y) (fractions of the view, from the lower left), its
  // title above, labels to its right.
  drawBar(g, b) {
    const [x, y] = b.position || [0.89, 0.2];
    const [bw, bh] = b.size || [0.05, 0.6];
    const left = x * this.w;
    const width = Math.max(8, bw * this.w * 0.5);
    const bottom = this.h - y * this.h;
    const height = bh * this.h;
    const colors = b.colors || [];
    const grad = g.createLinearGradient(0, bottom, 0, bottom - height);
    colors.forEach((c, i) => grad.addColorStop(i / Math.max(1, colors.length - 1), cssColor(c)));
    g.fillStyle = grad;
    g.fillRect(left, bottom - height, width, height);
    g.fillStyle = cssColor(b.color || [0, 0, 0]);
    g.textBaseline = "bottom";
    g.font = `${b.titleSize || 12}px ${FONT}`;
    g.fillText(b.title || "", left, bottom - height - 3);
    g.textBaseline = "middle";
    g.font = `${b.labelSize || 11}px ${FONT}`;
    for (const l of b.labels || []) g.fillText(l.text, left + width + 3, bottom - l.at * height);
  }

  // -- camera --------------------------------------------------------------------------------------------------
  setCamera(c) {
    this.cam.position.fromArray(c.position);
    this.cam.focal.fromArray(c.focal);
    this.cam.up.fromArray(c.up);
    this.cam.viewAngle = c.viewAngle ?? 30;
    this.cam.parallel = !!c.parallel;
    this.cam.parallelScale = c.parallelScale ?? 1;
  }

  cameraJSON() {
    const c = this.cam;
    return { position: c.position.toArray(), focal: c.focal.toArray(), up: c.up.toArray(),
             viewAngle: c.viewAngle, parallel: c.parallel, parallelScale: c.parallelScale };
  }

  // x right, y up, z back (towards the viewer), as columns: the arcball's frame in world coordinates
  basis() {
    const c = this.cam;
    const back = new Vector3().subVectors(c.position, c.focal).normalize();
    const right = new Vector3().crossVectors(c.up, back).normalize();
    const up = new Vector3().crossVectors(back, right);
    return new Matrix4().makeBasis(right, up, back);
  }

  // turn the scene by R_view (view coordinates) about the focal point: the camera moves by the inverse
  orbitFrom(start, C, Rview) {
    const Rworld = new Matrix4().multiplyMatrices(C, Rview).multiply(new Matrix4().copy(C).transpose());
    const inv = new Matrix4().copy(Rworld).transpose();
    const offset = new Vector3().subVectors(start.position, start.focal).applyMatrix4(inv);
    this.cam.position.copy(start.focal).add(offset);
    const up = start.up.clone().applyMatrix4(inv);
    // orthogonalize up against the viewing direction
    const back = offset.clone().normalize();
    up.addScaledVector(back, -up.dot(back)).normalize();
    this.cam.up.copy(up);
  }

  snapshotCamera() {
    return { position: this.cam.position.clone(), focal: this.cam.focal.clone(), up: this.cam.up.clone() };
  }

  zoom(f) {
    if (this.cam.parallel) this.cam.parallelScale /= f;
    else {
      const offset = new Vector3().subVectors(this.cam.position, this.cam.focal).divideScalar(f);
      this.cam.position.copy(this.cam.focal).add(offset);
    }
    this.cameraMoved();
  }

  // the page moved the camera, from an input (drag, wheel, keys): coarse meshes until the hand rests
  cameraMoved() {
    this.store.lastInput = performance.now();
    this.invalidate();
    clearTimeout(this.cameraTimer);
    this.cameraTimer = setTimeout(() => this.sendCamera(), 150);
  }

  sendCamera() {
    try {
      this.model.send({ type: "camera", camera: this.cameraJSON() });
    } catch (e) {
      /* kernel gone */
    }
  }

  applyCamera(w, h) {
    const c = this.cam;
    // clipping range from the visible objects' bounding spheres (what VTK's ResetCameraClippingRange does)
    const dir = new Vector3().subVectors(c.focal, c.position).normalize();
    let near = Infinity;
    let far = -Infinity;
    const s = new Sphere();
    for (const t of this.things.values()) {
      const o = t.object3d;
      if (!o.visible) continue;
      const g = o.geometry;
      if (!g.boundingSphere) g.computeBoundingSphere();
      if (!g.boundingSphere || !isFinite(g.boundingSphere.radius)) continue;
      s.copy(g.boundingSphere).applyMatrix4(o.matrix);
      const d = new Vector3().subVectors(s.center, c.position).dot(dir);
      near = Math.min(near, d - s.radius);
      far = Math.max(far, d + s.radius);
    }
    if (!isFinite(near) || !isFinite(far)) { near = 0.01; far = 1000; }
    const span = Math.max(far - near, 1e-6);
    far += 0.01 * span;
    near = Math.max(near - 0.01 * span, far * 1e-3);
    const cam = c.parallel ? this.ortho : this.perspective;
    if (c.parallel) {
      const a = w / h;
      Object.assign(cam, { left: -c.parallelScale * a, right: c.parallelScale * a, top: c.parallelScale,
                           bottom: -c.parallelScale });
    } else {
      cam.fov = c.viewAngle;
      cam.aspect = w / h;
    }
    cam.near = near;
    cam.far = far;
    cam.position.copy(c.position);
    cam.up.copy(c.up);
    cam.lookAt(c.focal);
    cam.updateProjectionMatrix();
    cam.updateMatrixWorld();
    return cam;
  }

  // -- drawing -------------------------------------------------------------------------------------------------
  invalidate() {
    if (this.scheduled || this.disposed) return;
    this.scheduled = true;
    requestAnimationFrame(() => {
      this.scheduled = false;
      if (!this.disposed) this.draw(true);
    });
  }

  draw(counted = false) {
    const t0 = performance.now();
    this.drawInner(counted);
    this.store.busy.drawMs += performance.now() - t0;
    this.store.busy.draws++;
  }

  // -- level of detail while the hand moves (LOD_* above) -----------------------------------------------------
  // The meshes drawn coarse in this frame (each swapped for its clustered copy; drawInner swaps them back), and a
  // whole frame scheduled for when the inputs have rested.
  swapInCoarse() {
    const since = performance.now() - (this.store.lastInput ?? -Infinity);
    if (this.fullFrame || !(since < LOD_HOLD_MS)) return [];
    const out = [];
    for (const t of this.things.values()) {
      if (t.kind !== "mesh" || !t.object3d.visible) continue;
      const mesh = this.coarseMesh(t);
      if (!mesh) continue;
      mesh.matrix.copy(t.object3d.matrix);
      mesh.matrixWorldNeedsUpdate = true;
      mesh.visible = true;
      t.object3d.visible = false;
      out.push(t);
    }
    if (out.length) {
      clearTimeout(this.wholeTimer);
      this.wholeTimer = setTimeout(() => this.invalidate(), LOD_HOLD_MS - since + 1);
    }
    return out;
  }

  // t's coarse copy, brought up to date with t's geometry; null for a mesh too small (or that clusters badly)
  coarseMesh(t) {
    const g = t.object3d.geometry;
    const index = g.index && g.index.array;
    const pos = g.getAttribute("position");
    if (!pos || !coarsens(t)) return null;
    let c = t.coarse;
    if (!c || c.topology !== index) {
      this.dropCoarse(t);
      const lod = clusterMesh(pos.array, index, LOD_TRIANGLES);
      c = t.coarse = { topology: index, lod, version: -1, mesh: null };
      if (lod) {
        const cg = new BufferGeometry();
        cg.setIndex(new BufferAttribute(lod.index, 1));
        cg.setAttribute("position", new BufferAttribute(new Float32Array(3 * lod.n), 3));
        c.mesh = new Mesh(cg, t.object3d.material); // the same material: the same shading
        c.mesh.matrixAutoUpdate = false;
        c.mesh.visible = false;
        this.scene.add(c.mesh);
      }
    }
    if (!c.mesh) return null;
    const smooth = !!t.object3d.material.defines.SMOOTH;
    if (c.version !== t.geometryVersion || smooth !== !!c.mesh.geometry.getAttribute("normal")) {
      const cg = c.mesh.geometry;
      clusterMeans(c.lod, pos.array, cg.getAttribute("position").array);
      cg.getAttribute("position").needsUpdate = true;
      const col = g.getAttribute("color");
      if (col) {
        const means = clusterMeans(c.lod, col.array, new Float32Array(3 * c.lod.n));
        for (let i = 0; i < means.length; i++) means[i] /= 255;
        cg.setAttribute("color", new BufferAttribute(means, 3));
      } else if (cg.getAttribute("color")) {
        cg.deleteAttribute("color");
      }
      if (smooth) cg.computeVertexNormals();
      else if (cg.getAttribute("normal")) cg.deleteAttribute("normal");
      cg.computeBoundingSphere();
      c.version = t.geometryVersion;
    }
    return c.mesh;
  }

  // the coarse copies of new large meshes made while the page is idle, not in a drag's first frame (35 ms at 100k)
  prepareCoarse() {
    if (this.coarseIdle) return;
    const wanted = () => [...this.things.values()].filter(
      (t) => coarsens(t) && !(t.coarse && t.coarse.topology === t.object3d.geometry.index.array));
    if (!wanted().length) return;
    const idle = globalThis.requestIdleCallback || ((f) => setTimeout(f, 200));
    this.coarseIdle = idle(() => {
      this.coarseIdle = null;
      if (!this.disposed) for (const t of wanted()) this.coarseMesh(t);
    });
  }

  dropCoarse(t) {
    if (t.coarse && t.coarse.mesh) {
      this.scene.remove(t.coarse.mesh);
      t.coarse.mesh.geometry.dispose();
    }
    t.coarse = null;
  }

  drawInner(counted) {
    const store = this.store;
    if (this.drawnVersion !== store.version) this.sync();
    const cam = this.applyCamera(this.w, this.h);
    // lights in view coordinates (camera lights as given; scene lights turned into the view)
    const viewDirs = [];
    for (let i = 0; i < this.lightCount; i++) {
      const l = this.lights[i];
      const d = new Vector3().fromArray(l.dir);
      if (l.world) d.transformDirection(cam.matrixWorldInverse);
      viewDirs.push([d.normalize(), l.color]);
    }
    for (const t of this.things.values()) {
      const m = t.object3d.material;
      if (m.uniforms && m.uniforms.uLightDir) {
        viewDirs.forEach(([d, col], i) => {
          m.uniforms.uLightDir.value[i].copy(d);
          m.uniforms.uLightColor.value[i].set(col[0], col[1], col[2]);
        });
      }
      if (t.kind === "lines") t.object3d.material.resolution.set(this.w, this.h);
    }
    const coarse = this.swapInCoarse();
    for (const t of this.things.values()) {
      if (t.normalsStale && t.object3d.visible) { t.object3d.geometry.computeVertexNormals(); t.normalsStale = false; }
    }
    this.renderer.render(this.scene, cam);
    for (const t of coarse) { t.object3d.visible = true; t.coarse.mesh.visible = false; }
    this.drawnCoarse = coarse.length > 0;
    const now = performance.now();
    const newScene = this.drawnVersion !== store.version;
    this.drawnVersion = store.version;
    this.drawnSeq = store.seq;
    this.drawnTag = store.tag;
    if (counted) {
      this.frames.push({ t: now, seq: store.seq, tag: store.tag, input: this.pendingInput, scene: newScene,
                         coarse: this.drawnCoarse });
      if (this.frames.length > 20000) this.frames.splice(0, 10000);
      this.pendingInput = null;
      this.root.dataset.frames = String(this.frames.length);
    }
    if (store.pendingAck !== null) {
      const seq = store.pendingAck;
      store.pendingAck = null;
      ack(store, seq);
    }
  }

  // what this copy shows, as a PNG data URL: the scene and the texts over it
  snapshot(type = "image/png", quality = 0.85) {
    this.fullFrame = true; // a picture is of the whole scene, also in the middle of a drag
    try { this.draw(); } finally { this.fullFrame = false; }
    const out = document.createElement("canvas");
    out.width = this.canvas.width;
    out.height = this.canvas.height;
    const g = out.getContext("2d");
    g.drawImage(this.canvas, 0, 0); // in the same task as the draw: the drawing buffer is still there
    g.drawImage(this.textCanvas, 0, 0, out.width, out.height);
    return out.toDataURL(type, quality);
  }

  // the checksum of what this copy shows: the same sum as the kernel's View.scene_digest()
  digest() {
    const ids = [...this.store.objects.keys()].sort();
    let acc = 0;
    let k = 0;
    const add = (bytes) => {
      const n = bytes.length;
      const padded = new Uint8Array(Math.ceil(n / 4) * 4);
      padded.set(bytes);
      const words = new Uint32Array(padded.buffer);
      for (let i = 0; i < words.length; i++, k++) {
        const weight = (Math.imul(k, 2654435761) + 1) >>> 0;
        acc = (acc + (Math.imul(words[i], weight) >>> 0)) >>> 0;
      }
    };
    for (const id of ids) {
      const o = this.store.objects.get(id);
      if (o.visible === false) continue;
      if (o.positions) add(new Uint8Array(o.positions.buffer, o.positions.byteOffset, o.positions.byteLength));
      if (o.colors) add(o.colors);
      if (o.matrix) add(new Uint8Array(new Float32Array(o.matrix).buffer));
    }
    return acc;
  }

  // -- input ---------------------------------------------------------------------------------------------------
  eventXY(e) {
    const r = this.canvas.getBoundingClientRect();
    const px = ((e.clientX - r.left) * this.w) / (r.width || this.w);
    const py = ((e.clientY - r.top) * this.h) / (r.height || this.h);
    return normalized(px, py, this.w, this.h);
  }

  listen() {
    const root = this.root;
    root.addEventListener("pointerdown", (e) => {
      if (e.button !== 0) return;
      e.preventDefault();
      root.focus({ preventScroll: true });
      try { root.setPointerCapture(e.pointerId); } catch (err) { /* a synthetic pointer has nothing to capture */ }
      const [x, y] = this.eventXY(e);
      const custom = this.model.get("custom_drag") && !(this.model.get("orbit_with_shift") && e.shiftKey);
      this.drag = custom ? { mode: "custom" } : { mode: "orbit", p0: projectToSphere(x, y), start: this.snapshotCamera(), C: this.basis() };
      if (custom) this.sendPointer("press", x, y);
    });
    root.addEventListener("pointermove", (e) => {
      if (!this.drag) return;
      const [x, y] = this.eventXY(e);
      if (this.drag.mode === "custom") { this.store.lastInput = performance.now(); this.sendPointer("drag", x, y); return; }
      if (this.pendingInput === null) this.pendingInput = performance.now();
      this.orbitFrom(this.drag.start, this.drag.C, arcballMatrix(this.drag.p0, projectToSphere(x, y)));
      this.cameraMoved();
    });
    const end = (e) => {
      if (!this.drag) return;
      const [x, y] = this.eventXY(e);
      if (this.drag.mode === "custom") this.sendPointer("release", x, y, true);
      else this.sendCamera();
      this.drag = null;
    };
    root.addEventListener("pointerup", end);
    root.addEventListener("pointercancel", end);
    root.addEventListener("wheel", (e) => {
      e.preventDefault();
      const scale = { 1: 33, 2: 400 }[e.deltaMode] || 1;
      if (this.pendingInput === null) this.pendingInput = performance.now();
      this.zoom(Math.min(2, Math.max(0.5, 1.1 ** ((-e.deltaY * scale) / 100))));
    }, { passive: false });
    root.addEventListener("keydown", (e) => {
      const step = e.shiftKey ? 15 : 5;
      const C = this.basis();
      const turn = { ArrowLeft: [0, 1, 0, -step], ArrowRight: [0, 1, 0, step], ArrowUp: [1, 0, 0, -step],
                     ArrowDown: [1, 0, 0, step] }[e.key];
      if (turn) {
        if (this.pendingInput === null) this.pendingInput = performance.now();
        this.orbitFrom(this.snapshotCamera(), C, axisMatrix(new Vector3(turn[0], turn[1], turn[2]), turn[3]));
        this.cameraMoved();
      } else if (e.key === "+" || e.key === "=") {
        this.zoom(1.1);
      } else if (e.key === "-" || e.key === "_") {
        this.zoom(1 / 1.1);
      } else if ((e.key === "0" || e.key === "Home") && this.firstCamera) {
        this.setCamera(this.firstCamera);
        this.cameraMoved();
      } else {
        return;
      }
      e.preventDefault();
      e.stopPropagation(); // JupyterLab's notebook shortcuts must not see the view's keys
    });
  }

  sendPointer(phase, x, y, force = false) {
    // drags the kernel handles (View.on_drag): moves at most every 30 ms, press and release always
    const now = performance.now();
    if (phase === "drag" && !force && now - (this.lastPointer || 0) < 30) {
      clearTimeout(this.pointerTimer);
      this.pointerTimer = setTimeout(() => this.sendPointer(phase, x, y, true), 30);
      return;
    }
    clearTimeout(this.pointerTimer);
    this.lastPointer = now;
    try {
      this.model.send({ type: "pointer", phase, x, y });
    } catch (e) {
      /* kernel gone */
    }
  }

  dispose() {
    this.disposed = true;
    this.store.views.delete(this);
    clearTimeout(this.cameraTimer);
    clearTimeout(this.wholeTimer);
    for (const t of this.things.values()) {
      t.object3d.geometry.dispose();
      t.object3d.material.dispose();
      this.dropCoarse(t);
    }
    this.renderer.dispose();
    this.root.remove();
  }
}

// ------------------------------------------------------------------------------------------------------------
// Accessible names for ipywidgets' own controls: a slider handle (noUiSlider) gets its slider's description, a
// Play button the name of what it does. ipywidgets 8 leaves both nameless (axe: critical/serious).
// ------------------------------------------------------------------------------------------------------------

const ICON_NAMES = { "fa-play": "play", "fa-pause": "pause", "fa-stop": "stop", "fa-repeat": "repeat",
                     "fa-retweet": "repeat", "fa-refresh": "repeat" };

function nameControls(root) {
  for (const handle of root.querySelectorAll(".noUi-handle")) {
    const widget = handle.closest(".widget-slider, .widget-hslider, .widget-vslider, .jupyter-widgets");
    if (!widget) continue;
    const label = widget.querySelector(".widget-label");
    const name = ((label && label.textContent) || widget.getAttribute("title") || "").trim() || "slider";
    if (handle.getAttribute("aria-label") !== name) handle.setAttribute("aria-label", name);
  }
  for (const button of root.querySelectorAll(".widget-play button, button.jupyter-button")) {
    if (button.textContent.trim() || button.getAttribute("aria-label")) continue;
    const icon = button.querySelector("i, .fa");
    const cls = icon ? [...icon.classList].find((c) => c in ICON_NAMES) : null;
    const name = (cls && ICON_NAMES[cls]) || button.getAttribute("title") || "button";
    button.setAttribute("aria-label", name);
  }
}

const CONTROLS = ".noUi-handle, .widget-play, button.jupyter-button";

function watchControls() {
  if (globalThis.__coursekitControlNames) return;
  globalThis.__coursekitControlNames = true;
  let queued = false;
  const run = () => { queued = false; nameControls(document); };
  const relevant = (n) => n.nodeType === 1 && (n.matches(CONTROLS) || n.querySelector(CONTROLS));
  new MutationObserver((records) => {
    if (queued) return;
    if (!records.some((r) => Array.prototype.some.call(r.addedNodes, relevant))) return;
    queued = true;
    requestAnimationFrame(run);
  }).observe(document.body, { childList: true, subtree: true });
  run();
}

// The sliders bound to this view (model ids in the trait "inputs"): their values go to the kernel as they move.
// ipywidgets sends a model's change only after the kernel has finished with the last one (one message in flight),
// so a drag reaches the kernel once per round trip; these messages do not wait, and the kernel keeps its own
// back-pressure (frames acknowledged). Once the values rest for INPUT_SETTLE_MS they are sent once more, all of
// them: whatever order the kernel met the messages in, its last frame then shows what the sliders show.
const INPUT_SETTLE_MS = 150;
// At most this many inputs unanswered (by a frame that carries its number, or a short reply): a busy kernel or
// page then gets the newest value next instead of a queue of old ones. An answer lost (a restarted kernel) frees
// the slots after INPUT_GIVE_UP_MS.
const INPUTS_IN_FLIGHT = 2;
const INPUT_GIVE_UP_MS = 1000;

function watchInputs(store) {
  const model = store.model;
  const watched = new Map(); // model id -> the slider's model
  let settle = null;
  let retry = null;
  let pending = null; // values not sent yet
  let seq = 0;
  let answered = 0;
  let lastSent = 0;
  const flush = () => {
    if (!pending) return;
    if (model.get("send_inputs") === false) { pending = null; return; } // another view of the controls sends
    const now = performance.now();
    if (seq - answered >= INPUTS_IN_FLIGHT && now - lastSent < INPUT_GIVE_UP_MS) {
      clearTimeout(retry);
      retry = setTimeout(flush, INPUT_GIVE_UP_MS - (now - lastSent));
      return;
    }
    seq += 1;
    lastSent = now;
    const values = pending;
    pending = null;
    try { model.send({ type: "input", seq, values }); } catch (e) { /* no kernel */ }
  };
  store.inputAnswered = (n) => {
    if (typeof n !== "number" || n <= answered) return;
    answered = Math.min(n, seq);
    flush();
  };
  const current = () => {
    const values = {};
    for (const [id, m] of watched) if (m) values[id] = m.get("value");
    return values;
  };
  // a frame from the kernel (its values lag the sliders during a drag): show the sliders' values again if a
  // table holds for them
  store.reconcile = () => {
    if (store.tables.size) drawAhead(store, current());
  };
  const changed = (id) => (m, value) => {
    if (m._state_lock && "value" in m._state_lock) return; // the kernel set it: it has drawn it already
    store.lastInput = performance.now(); // the hand moves a slider: coarse meshes until it rests
    clearTimeout(settle);
    settle = setTimeout(() => { pending = current(); flush(); }, INPUT_SETTLE_MS);
    if (store.tables.size && drawAhead(store, current())) return; // drawn here: the kernel follows through ipywidgets
    pending = Object.assign(pending || {}, { [id]: value });
    flush();
  };
  const update = async () => {
    const manager = model.widget_manager;
    if (!manager || typeof manager.get_model !== "function") return;
    for (const id of model.get("inputs") || []) {
      if (watched.has(id)) continue;
      watched.set(id, null);
      try {
        const m = await manager.get_model(id);
        watched.set(id, m);
        m.on("change:value", changed(id));
      } catch (e) {
        watched.delete(id); // not (yet) known to this page: its own sync still reaches the kernel
      }
    }
  };
  model.on("change:inputs", update);
  update();
}

// ------------------------------------------------------------------------------------------------------------
// anywidget's entry points
// ------------------------------------------------------------------------------------------------------------

// One store per widget model. anywidget hands initialize() and each render() a fresh proxy of the model, so the
// store is found by the model's uid (a trait the kernel sets), not by the proxy.
const STORES = new Map();

function storeFor(model) {
  const key = model.get("uid") || model;
  let s = STORES.get(key);
  if (!s) {
    s = makeStore(model);
    STORES.set(key, s);
    watchInputs(s);
  }
  return s;
}

export default {
  initialize({ model }) {
    storeFor(model);
    watchControls();
    try { model.send({ type: "hello" }); } catch (e) { /* no kernel */ }
  },
  render({ model, el }) {
    watchControls();
    if (model.get("role") === "names") return () => {}; // only names the controls around it
    const store = storeFor(model);
    const copy = new ViewCopy(store, el);
    return () => copy.dispose();
  },
};
