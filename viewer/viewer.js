// seat's viewer (docs/viewer.md): loads a `seat generate --glb` file by URL
// (?model=...) or by drag and drop, orbits it, shows or hides the seat, the
// body and the control mesh, draws the pressure legend from the colour scale
// the file carries and the metrics it carries. Sets data-loaded="true" on
// <body> once the model is drawn (data-error with the reason if it fails).
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';

const $ = (id) => document.getElementById(id);
const view = $('view');
const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
renderer.setPixelRatio(window.devicePixelRatio);
view.appendChild(renderer.domElement);

const scene = new THREE.Scene();
scene.background = new THREE.Color(0xeef0f3);
const camera = new THREE.PerspectiveCamera(35, 1, 0.01, 100);
// Lit from the camera's side whichever way it looks, plus sky and ground.
scene.add(new THREE.HemisphereLight(0xffffff, 0x9aa0aa, 1.5));
const headlight = new THREE.DirectionalLight(0xffffff, 1.7);
headlight.position.set(0.5, 1, 1);
camera.add(headlight);
scene.add(camera);
const controls = new OrbitControls(camera, renderer.domElement);
controls.addEventListener('change', render);

const parts = { seat_surface: [], body: [], control_mesh: [] };
let model = null;
let bounds = new THREE.Box3(new THREE.Vector3(-1, 0, -1), new THREE.Vector3(1, 1.5, 1));

function render() {
  renderer.render(scene, camera);
}

function resize() {
  const w = view.clientWidth, h = view.clientHeight;
  renderer.setSize(w, h, false);
  camera.aspect = w / Math.max(h, 1);
  camera.updateProjectionMatrix();
  render();
}
window.addEventListener('resize', resize);

// Views in glTF's frame: the person faces +Z, their left is +X, up is +Y.
const VIEWS = {
  'front-left': { dir: [0.75, 0.45, 1], up: [0, 1, 0] },
  front: { dir: [0, 0, 1], up: [0, 1, 0] },
  left: { dir: [1, 0, 0], up: [0, 1, 0] },
  back: { dir: [0, 0, -1], up: [0, 1, 0] },
  below: { dir: [0, -1, 0], up: [0, 0, 1] },
};

function setView(name) {
  const v = VIEWS[name] ?? VIEWS['front-left'];
  const sphere = bounds.getBoundingSphere(new THREE.Sphere());
  const distance = (1.08 * sphere.radius) / Math.sin(THREE.MathUtils.degToRad(camera.fov / 2));
  const dir = new THREE.Vector3(...v.dir).normalize();
  camera.up.set(...v.up);
  camera.position.copy(sphere.center).addScaledVector(dir, distance);
  camera.near = distance / 100;
  camera.far = distance * 10;
  camera.updateProjectionMatrix();
  controls.target.copy(sphere.center);
  controls.update();
  render();
}

function show(role, visible) {
  for (const object of parts[role]) object.visible = visible;
  render();
}

const toggles = { 'show-seat': 'seat_surface', 'show-body': 'body', 'show-control': 'control_mesh' };
for (const [id, role] of Object.entries(toggles))
  $(id).addEventListener('change', (e) => show(role, e.target.checked));
for (const button of document.querySelectorAll('#views button'))
  button.addEventListener('click', () => setView(button.dataset.view));

// ---- the legend: the colour scale the file carries (colour_scale.h)
function scaleColour(stops, t) {
  const x = Math.min(Math.max(t, 0), 1);
  for (let i = 1; i < stops.length; ++i) {
    if (x <= stops[i][0] || i === stops.length - 1) {
      const [t0, ...a] = stops[i - 1], [t1, ...b] = stops[i];
      const f = t1 > t0 ? (x - t0) / (t1 - t0) : 0;
      return a.map((c, k) => Math.round(c + f * (b[k] - c)));
    }
  }
  return stops[0].slice(1);
}

function drawLegend(scale) {
  const canvas = $('legend-bar'), g = canvas.getContext('2d');
  for (let x = 0; x < canvas.width; ++x) {
    const [r, gr, b] = scaleColour(scale.stops, x / (canvas.width - 1));
    g.fillStyle = `rgb(${r},${gr},${b})`;
    g.fillRect(x, 0, 1, canvas.height);
  }
  const span = Math.log2(scale.high_kpa / scale.low_kpa);
  $('legend-ticks').replaceChildren(...scale.ticks_kpa.map((kpa) => {
    const tick = document.createElement('span');
    tick.style.left = `${(100 * Math.log2(kpa / scale.low_kpa)) / span}%`;
    tick.textContent = String(kpa);
    return tick;
  }));
  $('legend-title').textContent = `pressure, ${scale.unit} (log scale)`;
  const rgb = (c) => `rgb(${c.join(',')})`;
  $('legend-note').innerHTML =
    `seat: contact pressure of the elastic bed; body: importance map. ` +
    `Unloaded: <span style="color:${rgb(scale.neutral.seat)}">&#9632;</span> seat, ` +
    `<span style="color:${rgb(scale.neutral.body)}">&#9632;</span> body.`;
}

// ---- the metrics panel
function fillMetrics(seat) {
  const m = seat.metrics, v = seat.validity;
  const rows = [
    ['supported weight share', `${(100 * m.supported_weight_share).toFixed(1)} %`],
    ['support fraction (TS)', m.support_fraction.toFixed(3)],
    ['peak contact pressure', `${m.contact_peak_pressure_kpa.toFixed(2)} kPa`],
    ['mean contact pressure', `${m.contact_mean_pressure_kpa.toFixed(2)} kPa`],
    ['load on the seat', `${m.contact_load_n.toFixed(0)} N`],
    ['validity', v.valid ? 'valid' : v.words],
    ['structure', seat.structure.code],
  ];
  if (seat.solid) rows.push(['solid', `${seat.solid.thickness_mm} mm, ${seat.solid.volume_cm3.toFixed(0)} cm³`]);
  $('metrics').replaceChildren(...rows.map(([name, value]) => {
    const tr = document.createElement('tr');
    tr.dataset.metric = name;
    if (name === 'validity' && !v.valid) tr.className = 'invalid';
    for (const text of [name, value]) {
      const td = document.createElement('td');
      td.textContent = text;
      tr.append(td);
    }
    return tr;
  }));
}

// ---- loading
function adopt(gltf, name) {
  if (model) scene.remove(model);
  model = gltf.scene;
  for (const list of Object.values(parts)) list.length = 0;
  model.traverse((object) => {
    const role = object.userData?.role;
    if (role in parts) parts[role].push(object);
  });
  scene.add(model);
  for (const [id, role] of Object.entries(toggles)) show(role, $(id).checked);
  bounds = new THREE.Box3().setFromObject(model);
  const seat = gltf.asset?.extras?.seat;
  if (seat) {
    fillMetrics(seat);
    drawLegend(seat.colour_scale);
    $('title').textContent = `seat: ${seat.name}`;
  } else {
    $('status').textContent = 'this file carries no seat metrics (not from seat generate --glb)';
  }
  $('status').textContent ||= `${name}`;
  setView('front-left');
  resize();
  requestAnimationFrame(() => {
    render();
    document.body.dataset.loaded = 'true';
    document.body.dataset.model = name;
  });
}

function failed(error) {
  document.body.dataset.error = String(error?.message ?? error);
  $('status').textContent = `could not load: ${document.body.dataset.error}`;
}

const loader = new GLTFLoader();
function loadUrl(url) {
  document.body.dataset.loaded = 'false';
  loader.load(url, (gltf) => adopt(gltf, url), undefined, failed);
}
function loadFile(file) {
  document.body.dataset.loaded = 'false';
  file.arrayBuffer()
    .then((bytes) => loader.parse(bytes, '', (gltf) => adopt(gltf, file.name), failed))
    .catch(failed);
}

window.addEventListener('dragover', (e) => {
  e.preventDefault();
  document.body.classList.add('dragging');
});
window.addEventListener('dragleave', () => document.body.classList.remove('dragging'));
window.addEventListener('drop', (e) => {
  e.preventDefault();
  document.body.classList.remove('dragging');
  const file = e.dataTransfer?.files?.[0];
  if (file) loadFile(file);
});
$('file').addEventListener('change', (e) => e.target.files[0] && loadFile(e.target.files[0]));

resize();
setView('front-left');
const url = new URLSearchParams(window.location.search).get('model');
if (url) loadUrl(url);
