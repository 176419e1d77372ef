// The gateway's /viewer page: runs a grasp through POST /v1/grasp, asks POST /v1/scene for the
// grasp's scene as glTF binary (the same scene `negrasp-cli --scene` writes: the object with a
// colour per part and F red, the posed ShadowHand, every particle's hand translucent) and shows
// it with three.js. The hand mesh comes from the gateway's C++ scene export; this page has no
// kinematics of its own.
//
// With the look-ahead asked for (GraspRequest.return_lookahead), the scene also holds one marker
// mesh per step, "lookahead/step i" (every particle's occupied look-ahead contacts x̂_c at step
// i), and a slider (or Play) shows one step at a time with each final particle's path through
// its ancestry up to that step. The object's points come back with the
// grounding's labels and confidences (return_grounding) and are drawn as a point layer, coloured
// by part (F red) or by the grounding's confidence.
//
// For tests and tools, the page keeps a JSON summary of what its three.js scene holds in
// <pre id="scene-state"> (mesh names, triangle counts, colours, visibility, the look-ahead step
// shown and where its markers are, the point colours) and sets document.title to
// "negrasp viewer: <status>" when a grasp is shown or fails.
//
// URL parameters fill the form and ?run=1 grasps on load, e.g.
//   /viewer?object=mug&instruction=...&mode=smc&n=8&s=10&seed=1&validate=1&run=1
// and mesh_url (with mesh_name and category) loads a mesh file as the upload does.

import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

import { meshFromFile, parseGlb } from './mesh_files.js';
import { ancestryRows, mm, physicsVerdict, summaryText } from './summary.js';

const kUploaded = '(uploaded file)';
const kChosenHandColour = 0xd8a25e;  // never red: red is F
const kForbiddenRgb = [0.86, 0.12, 0.12];  // hand::kForbiddenColour, as the .glb draws F
const kLookaheadPrefix = 'lookahead/step ';  // clients/cli/grasp_scene.h kLookaheadMeshPrefix
// Part colours for labels the .glb has no mesh for (never red).
const kPartPalette = [[0.35, 0.55, 0.85], [0.45, 0.75, 0.45], [0.85, 0.7, 0.3], [0.6, 0.45, 0.8]];
// The confidence ramp: low confidence pale, high confidence dark green.
const kLowConfidenceRgb = [0.88, 0.88, 0.85];
const kHighConfidenceRgb = [0.1, 0.45, 0.2];
const kModeNames = {
  full: 'STEERING_MODE_FULL', bon: 'STEERING_MODE_BON', cfg: 'STEERING_MODE_CFG',
  smc: 'STEERING_MODE_SMC', single: 'STEERING_MODE_SINGLE',
};

const $ = (id) => document.getElementById(id);

const state = {
  status: 'loading',   // loading, idle, running, ok, error
  error: '',
  webgl: false,
  frames: 0,
  request: null,
  response: null,
  glb: null,           // ArrayBuffer of the last scene
  root: null,          // the glTF scene in the three.js scene
  uploadedMesh: null,  // {vertices: [...], triangles: [...]} of the uploaded file
  lookahead: [],       // [step] -> its marker mesh or null (a step with no occupied slot)
  lookaheadStep: 0,
  lookaheadOn: true,   // the layer's checkbox
  paths: null,         // THREE.Group of one line per final particle through its ancestry
  points: null,        // THREE.Points of the object's points, coloured from the grounding
  pointColours: 'part',
  playTimer: null,
};

// ---- three.js setup -------------------------------------------------------------------------

const view = $('view');
let renderer = null;
const scene = new THREE.Scene();
scene.background = new THREE.Color(0xffffff);
const camera = new THREE.PerspectiveCamera(40, 1, 0.005, 50);
camera.position.set(0.35, 0.25, 0.35);
scene.add(new THREE.HemisphereLight(0xffffff, 0x667788, 2.0));
const sun = new THREE.DirectionalLight(0xffffff, 1.6);
sun.position.set(1, 2, 1.5);
scene.add(sun);
const grid = new THREE.GridHelper(0.6, 12, 0xbbbbbb, 0xdddddd);
grid.name = 'grid';
scene.add(grid);
let controls = null;

try {
  renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  view.appendChild(renderer.domElement);
  controls = new OrbitControls(camera, renderer.domElement);
  controls.target.set(0, 0.05, 0);
  controls.update();
  controls.addEventListener('change', requestRender);
  state.webgl = true;
} catch (e) {
  state.error = `WebGL is not available: ${e.message}`;
}

function resize() {
  if (!renderer) return;
  const w = Math.max(1, view.clientWidth), h = Math.max(1, view.clientHeight);
  renderer.setSize(w, h, false);
  camera.aspect = w / h;
  camera.updateProjectionMatrix();
  requestRender();
}
window.addEventListener('resize', resize);

// Renders on demand (orbit, layer toggles, a new scene), not in a loop: idle pages cost nothing
// and headless Chromium's virtual time does not spend itself drawing frames.
let renderPending = false;
function requestRender() {
  if (!renderer || renderPending) return;
  renderPending = true;
  requestAnimationFrame(() => {
    renderPending = false;
    renderer.render(scene, camera);
    state.frames += 1;
    if (state.status === 'ok') publishState();  // what is drawn now, frames counted
  });
}

// ---- what the scene holds, for people (layers) and tests (scene-state) ----------------------

// The glTF node name of a mesh (GLTFLoader keeps the original in userData.name).
function nodeName(object) {
  for (let o = object; o; o = o.parent) {
    if (o.userData && o.userData.name) return o.userData.name;
  }
  return object.name;
}

function meshesOf(root) {
  const out = [];
  if (!root) return out;
  root.traverse((o) => { if (o.isMesh) out.push(o); });
  return out;
}

function publishState() {
  const meshes = meshesOf(state.root).map((m) => {
    const index = m.geometry.index;
    const triangles = (index ? index.count : m.geometry.attributes.position.count) / 3;
    const c = m.material.color;
    return {
      name: nodeName(m),
      triangles,
      colour: [c.r, c.g, c.b].map((v) => Math.round(v * 1000) / 1000),
      opacity: m.material.opacity,
      visible: m.visible,
      inScene: isInScene(m),
    };
  });
  const resp = state.response;
  const summary = {
    status: state.status,
    error: state.error,
    webgl: state.webgl,
    frames: state.frames,
    meshes,
    object: meshes.filter((m) => m.name.startsWith('object')).length,
    forbidden: meshes.filter((m) => m.name.endsWith('(F)')).length,
    hand: meshes.filter((m) => m.name === 'hand').length,
    particles: meshes.filter((m) => m.name.startsWith('particle ')).length,
    forbiddenPoints: resp ? (resp.forbiddenPoints || 0) : 0,
    physics: resp && resp.physics ? physicsVerdict(resp.physics) : '',
    lookahead: lookaheadState(),
    points: pointsState(),
  };
  $('scene-state').textContent = JSON.stringify(summary);
  if (state.status === 'ok' || state.status === 'error') {
    document.title = `negrasp viewer: ${state.status}`;
  }
}

// Which look-ahead step is shown and where its markers are (world frame, from the geometry
// three.js draws), so a test can tell that the slider moved them.
function lookaheadState() {
  const shown = state.lookahead.filter((m) => m && m.visible && isInScene(m));
  const box = new THREE.Box3();
  for (const m of shown) box.expandByObject(m);
  const centre = box.isEmpty() ? null : box.getCenter(new THREE.Vector3()).toArray()
    .map((v) => Math.round(v * 1e5) / 1e5);
  const lines = state.paths ? state.paths.children : [];
  return {
    steps: state.lookahead.length,
    step: state.lookaheadStep,
    shown: shown.map((m) => nodeName(m)),
    centre,
    paths: lines.length,
    pathVertices: lines.filter((l) => l.visible)
      .reduce((n, l) => n + Math.min(l.geometry.drawRange.count, l.userData.length), 0),
  };
}

// The point layer's colours as drawn (its colour attribute): how many are F's red, and a sum
// that changes when the colouring does.
function pointsState() {
  const p = state.points;
  if (!p) return { count: 0 };
  const colours = p.geometry.attributes.color.array;
  let red = 0, sum = 0;
  const distinct = new Set();
  for (let i = 0; i < colours.length; i += 3) {
    const rgb = [colours[i], colours[i + 1], colours[i + 2]];
    if (rgb.every((v, k) => Math.abs(v - kForbiddenRgb[k]) < 1e-3)) red += 1;
    sum += rgb[0] + rgb[1] + rgb[2];
    distinct.add(rgb.map((v) => Math.round(v * 100)).join(','));
  }
  return {
    count: colours.length / 3,
    mode: state.pointColours,
    visible: p.visible && isInScene(p),
    red,
    distinct: distinct.size,
    sum: Math.round(sum * 1000) / 1000,
  };
}

function isInScene(object) {
  for (let o = object; o; o = o.parent) if (o === scene) return true;
  return false;
}

function layerGroups(meshes) {
  const groups = new Map();
  for (const m of meshes) {
    const name = nodeName(m);
    let key = name;
    if (name.startsWith('particle ')) key = 'particles (all)';
    if (name.startsWith(kLookaheadPrefix)) key = 'look-ahead contacts, paths (slider)';
    if (!groups.has(key)) groups.set(key, []);
    groups.get(key).push(m);
  }
  return groups;
}

function showLayers() {
  const box = $('layers');
  box.replaceChildren();
  for (const [name, meshes] of layerGroups(meshesOf(state.root))) {
    const label = document.createElement('label');
    const check = document.createElement('input');
    check.type = 'checkbox';
    check.checked = true;
    const isLookahead = nodeName(meshes[0]).startsWith(kLookaheadPrefix);
    check.addEventListener('change', () => {
      if (isLookahead) {
        state.lookaheadOn = check.checked;
        showLookaheadStep(state.lookaheadStep);
      } else {
        for (const m of meshes) m.visible = check.checked;
      }
      requestRender();
      publishState();
    });
    const swatch = document.createElement('span');
    swatch.className = 'swatch';
    swatch.style.background = `#${meshes[0].material.color.getHexString(THREE.SRGBColorSpace)}`;
    label.append(check, swatch, `${name}${meshes.length > 1 ? ` (${meshes.length})` : ''}`);
    box.append(label);
  }
  if (state.points) {
    const label = document.createElement('label');
    const check = document.createElement('input');
    check.type = 'checkbox';
    check.id = 'points-layer';
    check.checked = state.points.visible;
    check.addEventListener('change', () => {
      state.points.visible = check.checked;
      requestRender();
      publishState();
    });
    label.append(check, `object points (${state.points.geometry.attributes.position.count})`);
    box.append(label);
  }
}

// ---- look-ahead: one step's markers at a time -----------------------------------------------

// The .glb's look-ahead meshes by step (the response says how many steps were recorded).
function collectLookahead(root, numSteps) {
  const bySteps = new Array(numSteps).fill(null);
  for (const m of meshesOf(root)) {
    const name = nodeName(m);
    if (!name.startsWith(kLookaheadPrefix)) continue;
    const step = Number(name.slice(kLookaheadPrefix.length));
    if (Number.isInteger(step) && step >= 0 && step < numSteps) bySteps[step] = m;
  }
  return bySteps;
}

function lookaheadCaption(step) {
  const l = (state.response && state.response.sample && state.response.sample.lookahead) || {};
  const n = l.numParticles || 0, steps = l.numSteps || 0;
  const phi = (l.potential || []).slice(step * n, (step + 1) * n);
  const d = (l.forbiddenDistanceM || []).slice(step * n, (step + 1) * n).filter((v) => v < 1e8);
  const meanPhi = phi.length ? phi.reduce((a, b) => a + b, 0) / phi.length : 0;
  const nearest = d.length ? ` nearest to F ${mm(Math.min(...d))},` : '';
  const events = ((state.response.sample.diagnostics || {}).resampling || [])
    .filter((e) => (e.step || 0) === step);
  return `step ${step} of ${steps} (t = ${(step / Math.max(1, steps)).toFixed(2)}):` +
         `${nearest} mean potential ${meanPhi.toFixed(2)}` +
         `${events.length ? ', resampled after it' : ''}`;
}

// One line per final particle through the mean of its occupied look-ahead contacts at each step
// (a step without one repeats the previous point); the returned grasp's line in the hand's colour.
function makePaths(root, resp) {
  const l = ((resp.sample || {}).lookahead) || {};
  if (!l.numSteps || !l.numParticles) return null;
  const contacts = l.contacts || [];
  const group = new THREE.Group();
  group.name = 'look-ahead paths';
  group.rotation.x = -Math.PI / 2;  // the object frame, z up, as makePoints
  ancestryRows(l, ((resp.sample.diagnostics || {}).resampling) || []).forEach((rows, k) => {
    const xyz = [];
    let last = null;
    rows.forEach((row, i) => {
      const sum = [0, 0, 0];
      let count = 0;
      for (let j = 0; j < 8; ++j) {
        const at = ((i * l.numParticles + row) * 8 + j) * 4;
        if (!(contacts[at + 3] > 0.5)) continue;
        for (let c = 0; c < 3; ++c) sum[c] += contacts[at + c];
        count += 1;
      }
      if (count) last = sum.map((v) => v / count);
      xyz.push(...(last || [0, 0, 0]));
    });
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.Float32BufferAttribute(xyz, 3));
    const chosen = k === (resp.sample.selected || 0);
    const line = new THREE.Line(geometry, new THREE.LineBasicMaterial({
      color: chosen ? kChosenHandColour : 0x6a3d9a, depthTest: false,
      transparent: !chosen, opacity: chosen ? 1 : 0.6,
    }));
    line.renderOrder = 11;
    line.userData.length = rows.length;
    group.add(line);
  });
  root.add(group);
  return group;
}

function showLookaheadStep(step) {
  state.lookaheadStep = step;
  state.lookahead.forEach((m, i) => { if (m) m.visible = state.lookaheadOn && i === step; });
  if (state.paths) {
    for (const line of state.paths.children) {
      line.geometry.setDrawRange(0, step + 1);  // the path so far
      line.visible = state.lookaheadOn;
    }
  }
  if (state.lookahead.length) $('lookahead-caption').textContent = lookaheadCaption(step);
  requestRender();
}

function stopPlaying() {
  if (state.playTimer) clearInterval(state.playTimer);
  state.playTimer = null;
  $('lookahead-play').textContent = 'Play';
}

function setupLookahead() {
  stopPlaying();
  const numSteps = (((state.response || {}).sample || {}).lookahead || {}).numSteps || 0;
  state.lookahead = collectLookahead(state.root, numSteps);
  state.paths = makePaths(state.root, state.response);
  const slider = $('lookahead-step');
  $('lookahead-box').hidden = numSteps === 0;
  slider.max = String(Math.max(0, numSteps - 1));
  slider.value = slider.max;
  if (numSteps > 0) showLookaheadStep(numSteps - 1);
}

// ---- the object's points, coloured by part or by the grounding's confidence -----------------

// The colour of each part label (index into parse.parts): the .glb's colour of that part where
// it has one, so points and mesh agree.
function partColours(root, parts) {
  const byName = new Map();
  for (const m of meshesOf(root)) {
    const name = nodeName(m).replace(/^object\//, '').replace(/ \(F\)$/, '');
    byName.set(name, m.material.color);
  }
  return parts.map((p, i) => {
    const c = byName.get(p.name);
    return c ? [c.r, c.g, c.b] : kPartPalette[i % kPartPalette.length];
  });
}

function colourPoints() {
  const p = state.points;
  if (!p) return;
  const { labels, confidence, forbidden, parts } = p.userData;
  const colours = p.geometry.attributes.color.array;
  for (let i = 0; i < colours.length / 3; ++i) {
    let rgb;
    const c = Math.min(1, Math.max(0, confidence[i] === undefined ? 1 : confidence[i]));
    if (state.pointColours === 'confidence') {
      // F stays red, darker where the grounding was less sure.
      rgb = forbidden.has(i) ? kForbiddenRgb.map((v, k) => (k === 0 ? v * (0.35 + 0.65 * c) : v))
        : kLowConfidenceRgb.map((v, k) => v + (kHighConfidenceRgb[k] - v) * c);
    } else {
      rgb = forbidden.has(i) ? kForbiddenRgb : (parts[labels[i]] || [0.6, 0.6, 0.6]);
    }
    colours.set(rgb, 3 * i);
  }
  p.geometry.attributes.color.needsUpdate = true;
  requestRender();
}

// THREE.Points of response.objectPoints under the .glb's object-frame root (z up), so they sit
// on the mesh; null without points.
function makePoints(root, resp) {
  const xyz = (resp.objectPoints || {}).xyz || [];
  if (xyz.length < 3) return null;
  const g = resp.grounding || {};
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.Float32BufferAttribute(xyz, 3));
  geometry.setAttribute('color', new THREE.Float32BufferAttribute(new Float32Array(xyz.length), 3));
  const material = new THREE.PointsMaterial({
    size: 3, sizeAttenuation: false, vertexColors: true,
  });
  const points = new THREE.Points(geometry, material);
  points.name = 'object points';
  points.userData = {
    labels: g.labels || [],
    confidence: g.confidence || [],
    forbidden: new Set(g.forbiddenIndices || []),
    parts: partColours(root, (resp.parse || {}).parts || []),
  };
  const frame = new THREE.Group();
  frame.name = 'object points frame (z up)';
  frame.rotation.x = -Math.PI / 2;  // common/scene: the .glb's root maps +z to +y the same way
  frame.add(points);
  root.add(frame);
  // Confidence needs a grounding that ran.
  $('colour-confidence').disabled = !(g.confidence && g.confidence.length);
  return points;
}

// ---- the form --------------------------------------------------------------------------------

function setStatus(text, isError = false) {
  const el = $('status');
  el.textContent = text;
  el.className = isError ? 'error' : '';
}

function fail(message) {
  state.status = 'error';
  state.error = message;
  setStatus(message, true);
  $('run').disabled = false;
  publishState();
}

async function loadObjects() {
  const select = $('object');
  let names = ['mug'];
  try {
    const r = await fetch('/viewer/objects.json');
    if (r.ok) names = await r.json();
  } catch (e) { /* keep the default */ }
  select.replaceChildren();
  for (const n of [...names, kUploaded]) {
    const o = document.createElement('option');
    o.value = n;
    o.textContent = n === kUploaded ? n : `built-in ${n}`;
    select.append(o);
  }
}

// Makes a mesh file the object to grasp; false (and the reason shown) when it cannot be read.
function useMeshFile(name, buffer) {
  try {
    state.uploadedMesh = meshFromFile(name, buffer);
    $('object').value = kUploaded;
    setStatus(`${name}: ${state.uploadedMesh.vertices.length / 3} vertices, ` +
              `${state.uploadedMesh.triangles.length / 3} triangles`);
    return true;
  } catch (e) {
    state.uploadedMesh = null;
    fail(e.message);
    return false;
  }
}

// ?mesh_url=URL&mesh_name=cup.obj&category=cup: the file input's path for links and tests (the
// URL must be same-origin or a data: URL).
async function loadMeshUrl(p) {
  const url = p.get('mesh_url');
  const name = p.get('mesh_name') || new URL(url, window.location.href).pathname;
  try {
    const r = await fetch(url);
    if (!r.ok) throw new Error(`HTTP ${r.status}`);
    if (p.has('category')) $('upload-category').value = p.get('category');
    return useMeshFile(name, await r.arrayBuffer());
  } catch (e) {
    fail(`mesh_url: ${e.message}`);
    return false;
  }
}

function buildRequest() {
  const request = {
    instruction: $('instruction').value,
    steering: {
      mode: $('mode').value,
      numParticles: Number($('particles').value),
      numSteps: Number($('steps').value),
      seed: String($('seed').value || '0'),
    },
    validate: $('validate').checked,
    returnAllParticles: true,
    returnLookahead: $('lookahead').checked,
    returnGrounding: true,
  };
  const choice = $('object').value;
  if (choice === kUploaded) {
    if (!state.uploadedMesh) throw new Error('choose an OBJ or PLY file first');
    request.object = { category: $('upload-category').value.trim(), mesh: state.uploadedMesh };
  } else {
    request.object = { category: choice };
  }
  return request;
}

async function postJson(path, body) {
  const headers = { 'Content-Type': 'application/json' };
  const token = $('token').value.trim();
  if (token) headers.Authorization = `Bearer ${token}`;
  const r = await fetch(path, {
    method: 'POST',
    headers,
    body: JSON.stringify(body),
  });
  if (!r.ok) {
    let message = `${path}: HTTP ${r.status}`;
    try {
      const status = await r.json();
      message = `${path}: ${status.status || r.status}: ${status.message || ''}`;
    } catch (e) { /* not JSON */ }
    throw new Error(message);
  }
  return r;
}

// Looks at the object and the chosen hand from the front right, both in view.
function frameGrasp(root) {
  const box = new THREE.Box3();
  for (const m of meshesOf(root)) {
    const name = nodeName(m);
    if (name.startsWith('object') || name === 'hand') box.expandByObject(m);
  }
  if (box.isEmpty()) box.setFromObject(root);
  const centre = box.getCenter(new THREE.Vector3());
  const radius = Math.max(0.03, box.getSize(new THREE.Vector3()).length() / 2);
  const distance = 1.15 * radius / Math.sin(THREE.MathUtils.degToRad(camera.fov / 2));
  controls.target.copy(centre);
  const direction = new THREE.Vector3(0.75, 0.5, 1.0).normalize();
  camera.position.copy(centre).addScaledVector(direction, distance);
  camera.near = distance / 100;
  camera.far = distance * 100;
  camera.updateProjectionMatrix();
  controls.update();
  let floor = Infinity;
  for (const m of meshesOf(root)) {
    if (!nodeName(m).startsWith('object')) continue;
    floor = Math.min(floor, new THREE.Box3().setFromObject(m).min.y);
  }
  grid.position.y = Number.isFinite(floor) ? floor : box.min.y;
}

// The chosen hand in its own colour (the .glb draws it and the particles in one grey), and
// translucent particles that do not hide what is behind them.
function styleHands(root) {
  for (const m of meshesOf(root)) {
    const name = nodeName(m);
    if (name === 'hand') {
      m.material = m.material.clone();
      m.material.color.setHex(kChosenHandColour);
    } else if (name.startsWith('particle ')) {
      m.material.depthWrite = false;
    } else if (name.startsWith(kLookaheadPrefix)) {
      // Drawn over everything: look-ahead contacts inside the object or behind the hand count.
      m.material.depthTest = false;
      m.renderOrder = 10;
    }
  }
}

async function runGrasp() {
  if (!state.webgl) {
    fail(state.error);
    return;
  }
  $('run').disabled = true;
  state.status = 'running';
  state.error = '';
  setStatus('Grasping...');
  publishState();
  try {
    const request = buildRequest();
    const response = await (await postJson('/v1/grasp', request)).json();
    setStatus('Building the scene...');
    const glbResponse = await postJson('/v1/scene', { request, response, particles: true });
    const glb = await glbResponse.arrayBuffer();
    const gltf = await parseGlb(glb.slice(0));
    if (state.root) scene.remove(state.root);
    state.root = gltf.scene;
    scene.add(state.root);
    state.request = request;
    state.response = response;
    state.glb = glb;
    styleHands(state.root);
    frameGrasp(state.root);
    state.points = makePoints(state.root, response);
    if (state.pointColours === 'confidence' && $('colour-confidence').disabled) {
      state.pointColours = 'part';
      $('colour-part').checked = true;
    }
    colourPoints();
    setupLookahead();
    showLayers();
    $('summary').textContent = summaryText(response);
    $('download-glb').disabled = false;
    $('download-json').disabled = false;
    state.status = 'ok';
    const verdict = response.physics ? physicsVerdict(response.physics) : 'not asked';
    setStatus(`Done: ${(response.totalS || 0).toFixed(2)} s at the gateway. Physics: ${verdict}.`);
  } catch (e) {
    fail(e.message || String(e));
    return;
  }
  $('run').disabled = false;
  // Report after the frame with the grasp is drawn, so a screenshot taken then shows it.
  requestRender();
  requestAnimationFrame(() => requestAnimationFrame(publishState));
}

function download(name, blob) {
  const a = document.createElement('a');
  a.href = URL.createObjectURL(blob);
  a.download = name;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(a.href), 1000);
}

function applyUrlParameters() {
  const p = new URLSearchParams(window.location.search);
  if (p.has('object')) {
    const select = $('object');
    if (![...select.options].some((o) => o.value === p.get('object'))) {
      const o = document.createElement('option');  // a name the list lacks goes to the gateway
      o.value = o.textContent = p.get('object');
      select.prepend(o);
    }
    select.value = p.get('object');
  }
  if (p.has('instruction')) $('instruction').value = p.get('instruction');
  if (p.has('mode')) $('mode').value = kModeNames[p.get('mode')] || p.get('mode');
  if (p.has('n')) $('particles').value = p.get('n');
  if (p.has('s')) $('steps').value = p.get('s');
  if (p.has('seed')) $('seed').value = p.get('seed');
  if (p.has('validate')) $('validate').checked = p.get('validate') !== '0';
  if (p.has('lookahead')) $('lookahead').checked = p.get('lookahead') !== '0';
  return p;
}

async function main() {
  // An error outside runGrasp's try (a frame callback, a control) still ends the page's wait.
  window.addEventListener('error', (e) => fail(`page error: ${e.message}`));
  resize();
  await loadObjects();
  $('form').addEventListener('submit', (e) => {
    e.preventDefault();
    runGrasp();
  });
  $('upload').addEventListener('change', async () => {
    const file = $('upload').files[0];
    if (file) useMeshFile(file.name, await file.arrayBuffer());
  });
  $('download-glb').addEventListener('click', () => {
    download('negrasp-scene.glb', new Blob([state.glb], { type: 'model/gltf-binary' }));
  });
  $('download-json').addEventListener('click', () => {
    const text = JSON.stringify({ request: state.request, response: state.response }, null, 2);
    download('negrasp-grasp.json', new Blob([text], { type: 'application/json' }));
  });
  $('lookahead-step').addEventListener('input', () => {
    stopPlaying();
    showLookaheadStep(Number($('lookahead-step').value));
    publishState();
  });
  $('lookahead-play').addEventListener('click', () => {
    if (state.playTimer) {
      stopPlaying();
      return;
    }
    $('lookahead-play').textContent = 'Pause';
    const slider = $('lookahead-step');
    if (Number(slider.value) >= Number(slider.max)) slider.value = '0';
    showLookaheadStep(Number(slider.value));
    state.playTimer = setInterval(() => {
      const next = Number(slider.value) + 1;
      if (next > Number(slider.max)) {
        stopPlaying();
        return;
      }
      slider.value = String(next);
      showLookaheadStep(next);
      publishState();
    }, 150);
  });
  for (const id of ['colour-part', 'colour-confidence']) {
    $(id).addEventListener('change', () => {
      state.pointColours = $(id).value;
      colourPoints();
      publishState();
    });
  }
  state.status = 'idle';
  publishState();
  const p = applyUrlParameters();
  if (p.has('mesh_url') && !(await loadMeshUrl(p))) return;
  if (p.get('run') === '1') await runGrasp();
}

main();
