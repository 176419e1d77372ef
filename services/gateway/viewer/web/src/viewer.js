// The gateway's /viewer page: runs a grasp through POST /v1/grasp, asks POST /v1/scene for the
// grasp's scene as glTF binary (the same scene `negrasp-cli --scene` writes: the object with a
// colour per part and F red, the posed ShadowHand, every particle's hand translucent) and shows
// it with three.js. The hand mesh comes from the gateway's C++ scene export; this page has no
// kinematics of its own.
//
// For tests and tools, the page keeps a JSON summary of what its three.js scene holds in
// <pre id="scene-state"> (mesh names, triangle counts, colours, visibility) and sets
// document.title to "negrasp viewer: <status>" when a grasp is shown or fails.
//
// URL parameters fill the form and ?run=1 grasps on load, e.g.
//   /viewer?object=mug&instruction=...&mode=smc&n=8&s=10&seed=1&validate=1&run=1
// and mesh_url (with mesh_name and category) loads a mesh file as the upload does.

import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { OBJLoader } from 'three/addons/loaders/OBJLoader.js';
import { PLYLoader } from 'three/addons/loaders/PLYLoader.js';
import { mergeVertices } from 'three/addons/utils/BufferGeometryUtils.js';

const kUploaded = '(uploaded file)';
const kChosenHandColour = 0xd8a25e;  // never red: red is F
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
  };
  $('scene-state').textContent = JSON.stringify(summary);
  if (state.status === 'ok' || state.status === 'error') {
    document.title = `negrasp viewer: ${state.status}`;
  }
}

function isInScene(object) {
  for (let o = object; o; o = o.parent) if (o === scene) return true;
  return false;
}

function layerGroups(meshes) {
  const groups = new Map();
  for (const m of meshes) {
    const name = nodeName(m);
    const key = name.startsWith('particle ') ? 'particles (all)' : name;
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
    check.addEventListener('change', () => {
      for (const m of meshes) m.visible = check.checked;
      requestRender();
      publishState();
    });
    const swatch = document.createElement('span');
    swatch.className = 'swatch';
    swatch.style.background = `#${meshes[0].material.color.getHexString(THREE.SRGBColorSpace)}`;
    label.append(check, swatch, `${name}${meshes.length > 1 ? ` (${meshes.length})` : ''}`);
    box.append(label);
  }
}

// ---- the result in words ---------------------------------------------------------------------

function physicsVerdict(physics) {
  if (physics.state !== 'validated') return physics.state || 'skipped';
  const r = physics.result || {};
  if (r.stable) return 'STABLE';
  return `UNSTABLE${r.reason ? ` (${r.reason})` : ''}`;
}

function mm(metres) { return `${(1000 * (metres || 0)).toFixed(1)} mm`; }

function summaryText(resp) {
  const lines = [];
  const parse = resp.parse || {};
  lines.push(`prompt A        ${parse.promptA || ''}`);
  const forbidden = (parse.parts || []).filter((p) => p.forbidden).map((p) => p.name);
  const forbiddenText = forbidden.join(', ') || parse.forbiddenPart || '(none)';
  lines.push(`forbidden part  ${forbiddenText}`);
  lines.push(`prompt B        ${parse.promptB || ''}`);
  const region = resp.noRegion ? ' (no region)' : '';
  lines.push(`F               ${resp.forbiddenPoints || 0} points${region}`);
  const sample = resp.sample || {};
  const diag = sample.diagnostics || {};
  const count = (sample.particles || []).length;
  lines.push(`grasp           particle ${sample.selected || 0} of ${count}`);
  lines.push(`model           ${sample.model || ''}`);
  const events = diag.resampling || [];
  lines.push(`resampling      ${events.length ? '' : 'none'}`);
  for (const e of events) {
    const distinct = new Set(e.ancestors || []).size;
    lines.push(`  step ${e.step || 0}: ESS ${(e.effectiveSampleSize || 0).toFixed(1)}, ` +
               `${distinct} distinct ancestors`);
  }
  const unique = diag.uniqueParticles || [];
  if (unique.length) lines.push(`unique at end   ${unique[unique.length - 1]}`);
  if (resp.physics) {
    lines.push(`physics         ${physicsVerdict(resp.physics)}`);
    const r = resp.physics.result || {};
    if (resp.physics.state === 'validated') {
      lines.push(`  max penetration ${mm(r.maxPenetrationM)}`);
      for (const d of r.directions || []) {
        const g = (d.gravity || []).map((v) => v.toFixed(0)).join(', ');
        lines.push(`  g (${g}) ${d.held ? 'held   ' : 'DROPPED'} moved ${mm(d.displacementM)}, ` +
                   `turned ${((d.rotationRad || 0) * 180 / Math.PI).toFixed(1)} deg, ` +
                   `${d.contactCount || 0} contacts`);
      }
    }
  }
  for (const w of resp.warnings || []) lines.push(`warning         ${w}`);
  lines.push(`time            ${(resp.totalS || 0).toFixed(3)} s`);
  for (const s of resp.stages || []) {
    const seconds = (s.durationS || 0).toFixed(3);
    lines.push(`  ${(s.stage || '').padEnd(10)} ${seconds} s ${s.code || ''}`);
  }
  return lines.join('\n');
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

// An OBJ or PLY file as the contract's Mesh: packed xyz and triangle indices (vertices merged).
function meshFromFile(name, buffer) {
  let geometry;
  if (name.toLowerCase().endsWith('.ply')) {
    geometry = new PLYLoader().parse(buffer);
  } else if (name.toLowerCase().endsWith('.obj')) {
    const group = new OBJLoader().parse(new TextDecoder().decode(buffer));
    const parts = [];
    group.traverse((o) => { if (o.isMesh) parts.push(o.geometry); });
    if (parts.length === 0) throw new Error(`${name}: no faces`);
    geometry = parts[0];
    if (parts.length > 1) throw new Error(`${name}: ${parts.length} objects; one mesh expected`);
  } else {
    throw new Error(`${name}: the name must end in .obj or .ply`);
  }
  for (const key of Object.keys(geometry.attributes)) {
    if (key !== 'position') geometry.deleteAttribute(key);
  }
  geometry = mergeVertices(geometry);
  const position = geometry.attributes.position;
  const vertices = Array.from(position.array.slice(0, position.count * 3));
  let triangles;
  if (geometry.index) {
    triangles = Array.from(geometry.index.array);
  } else {
    triangles = Array.from({ length: position.count }, (_, i) => i);
  }
  if (triangles.length < 3) throw new Error(`${name}: no triangles`);
  return { vertices, triangles };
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

function parseGlb(buffer) {
  return new Promise((resolve, reject) => {
    new GLTFLoader().parse(buffer, '', resolve, (e) => reject(new Error(`glb: ${e.message || e}`)));
  });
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
  return p;
}

async function main() {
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
  state.status = 'idle';
  publishState();
  const p = applyUrlParameters();
  if (p.has('mesh_url') && !(await loadMeshUrl(p))) return;
  if (p.get('run') === '1') await runGrasp();
}

main();
