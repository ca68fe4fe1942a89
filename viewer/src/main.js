// The anthroplan viewer: plays an exported .glb (every link a node keyframed in the world frame, z up) with a
// timeline slider, and shows a result record's metrics. Everything it needs is bundled into one page.
import * as THREE from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';

const view = document.getElementById('view');
const slider = document.getElementById('slider');
const play = document.getElementById('play');
const timeLabel = document.getElementById('time');
const message = document.getElementById('message');

const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
renderer.setPixelRatio(window.devicePixelRatio);
view.appendChild(renderer.domElement);
const scene = new THREE.Scene();
scene.background = new THREE.Color(0xe8edf3);
scene.add(new THREE.HemisphereLight(0xffffff, 0x667080, 1.6));
const sun = new THREE.DirectionalLight(0xffffff, 1.8);
sun.position.set(3, 5, 4);
scene.add(sun);
const camera = new THREE.PerspectiveCamera(40, 1, 0.01, 200);
camera.position.set(3, 2, 3);
const controls = new OrbitControls(camera, renderer.domElement);

// The state a test (or a curious user, from the console) can read.
const state = { loaded: false, duration: 0, time: 0, mixer: null, root: null, playing: false };
window.anthroplanViewer = state;

function resize() {
  const w = view.clientWidth, h = view.clientHeight;
  renderer.setSize(w, h, false);
  camera.aspect = w / Math.max(1, h);
  camera.updateProjectionMatrix();
}
window.addEventListener('resize', resize);

function render() {
  renderer.render(scene, camera);
}

function setTime(t) {
  state.time = Math.min(Math.max(t, 0), state.duration);
  if (state.mixer) state.mixer.setTime(state.time);
  timeLabel.textContent = `${state.time.toFixed(2)} / ${state.duration.toFixed(2)} s`;
  render();
}

slider.addEventListener('input', () => setTime((slider.value / 1000) * state.duration));

let last = 0;
function tick(now) {
  if (!state.playing) return;
  const dt = last ? (now - last) / 1000 : 0;
  last = now;
  let t = state.time + dt;
  if (t >= state.duration) { t = state.duration; state.playing = false; play.textContent = 'Play'; }
  slider.value = String(Math.round((t / Math.max(state.duration, 1e-9)) * 1000));
  setTime(t);
  if (state.playing) requestAnimationFrame(tick);
}
play.addEventListener('click', () => {
  state.playing = !state.playing;
  play.textContent = state.playing ? 'Pause' : 'Play';
  if (state.playing) {
    if (state.time >= state.duration) setTime(0);
    last = 0;
    requestAnimationFrame(tick);
  }
});

/// Loads a .glb from an ArrayBuffer; resolves when the scene is shown at time 0.
function loadGlb(buffer) {
  return new Promise((resolve, reject) => {
    new GLTFLoader().parse(buffer, '', (gltf) => {
      if (state.root) scene.remove(state.root);
      const root = new THREE.Group();
      root.rotation.x = -Math.PI / 2;  // anthroplan's z up to three.js's y up
      root.add(gltf.scene);
      scene.add(root);
      state.root = root;
      const clip = gltf.animations[0];
      state.mixer = new THREE.AnimationMixer(gltf.scene);
      state.duration = clip ? clip.duration : 0;
      if (clip) {
        // Played once and held at its end: the slider's end is the goal, not the wrapped-around start.
        const action = state.mixer.clipAction(clip);
        action.setLoop(THREE.LoopOnce, 1);
        action.clampWhenFinished = true;
        action.play();
      }
      state.mixer.setTime(0);
      // Frame the figure: the animated nodes' bounding box at the start.
      const box = new THREE.Box3();
      const animated = new Set(clip ? clip.tracks.map((t) => t.name.split('.')[0]) : []);
      root.updateMatrixWorld(true);
      gltf.scene.traverse((o) => { if (o.isMesh && animated.has(o.name)) box.expandByObject(o); });
      if (box.isEmpty()) box.setFromObject(root);
      const centre = box.getCenter(new THREE.Vector3());
      const size = box.getSize(new THREE.Vector3()).length();
      controls.target.copy(centre);
      camera.position.copy(centre).add(new THREE.Vector3(1.2, 0.7, 1.0).normalize().multiplyScalar(1.8 * size + 0.5));
      camera.near = size / 100;
      camera.far = size * 100 + 50;
      camera.updateProjectionMatrix();
      controls.update();
      slider.disabled = play.disabled = false;
      slider.value = '0';
      message.textContent = '';
      state.loaded = true;
      resize();
      setTime(0);
      resolve(state);
    }, (error) => { message.textContent = `Cannot read the .glb: ${error.message || error}`; reject(error); });
  });
}

/// Shows the record's status, times, counts and metrics.
function showRecord(record) {
  const rows = [];
  const add = (k, v) => rows.push(`<tr><td>${k}</td><td>${v}</td></tr>`);
  const fmt = (v) => (typeof v === 'number' ? (Number.isInteger(v) ? String(v) : v.toPrecision(4)) : JSON.stringify(v));
  add('problem', record.problem);
  add('planner', record.planner);
  add('status', record.status);
  for (const group of ['times_s', 'counts', 'metrics']) {
    for (const [k, v] of Object.entries(record[group] || {})) {
      if (v !== null && typeof v === 'object') continue;
      add(`${group === 'times_s' ? 'time ' : ''}${k}`, fmt(v));
    }
  }
  document.getElementById('metrics').innerHTML = rows.join('');
  state.record = record;
}

document.getElementById('glb').addEventListener('change', async (e) => {
  const file = e.target.files[0];
  if (file) await loadGlb(await file.arrayBuffer());
});
document.getElementById('record').addEventListener('change', async (e) => {
  const file = e.target.files[0];
  if (!file) return;
  try { showRecord(JSON.parse(await file.text())); } catch (err) { message.textContent = `Cannot read the record: ${err.message}`; }
});

state.loadGlb = loadGlb;
state.setTime = setTime;
resize();
render();
