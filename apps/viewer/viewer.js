// The viewer page's script: loads the plan's glTF (inlined as base64) with three.js, plays its
// "disassembly" animation, and keeps the step list, the slider and the tree in step with it.
// window.blockplanViewer tells tests what the page is doing (ready, step, frames, errors) and lets
// them jump to a step or seek to a time.
import * as THREE from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';

const data = JSON.parse(document.getElementById('blockplan-data').textContent);
const steps = data.steps;
const viewer = (window.blockplanViewer = { ready: false, step: 0, steps: steps.length, frames: 0, errors: [] });
const highlight = new THREE.Color(0x7a3d00), black = new THREE.Color(0, 0, 0);

function fail(message) {
  viewer.errors.push(String(message));
  const box = document.getElementById('error');
  box.style.display = 'block';
  box.textContent = 'The viewer could not show this plan: ' + message;
}

function glbBytes() {
  const text = atob(document.getElementById('blockplan-glb').textContent.trim());
  const bytes = new Uint8Array(text.length);
  for (let i = 0; i < text.length; ++i) bytes[i] = text.charCodeAt(i);
  return bytes.buffer;
}

function setName(names) {
  const shown = names.slice(0, 4).join(', ');
  return '{' + shown + (names.length > 4 ? ', … ' + (names.length - 4) + ' more' : '') + '}';
}

function stepText(k) {
  const s = steps[k];
  return setName(s.moving) + ' along ' + s.direction_text + (s.turned ? ', after turning over' : '') +
    (s.held ? ', the rest held' : '');
}

const canvas = document.getElementById('canvas');
const renderer = new THREE.WebGLRenderer({ canvas, antialias: true });
renderer.setPixelRatio(window.devicePixelRatio);
const scene = new THREE.Scene();
scene.background = new THREE.Color(0xf3f3f1);
scene.add(new THREE.HemisphereLight(0xffffff, 0x8d8d8d, 2.2));
const sun = new THREE.DirectionalLight(0xffffff, 2.0);
sun.position.set(1, 2, 1.5);
scene.add(sun);
const camera = new THREE.PerspectiveCamera(40, 1, 0.001, 1000);
const controls = new OrbitControls(camera, canvas);

function resize() {
  const w = canvas.clientWidth, h = canvas.clientHeight;
  if (canvas.width !== Math.floor(w * renderer.getPixelRatio()) || canvas.height !== Math.floor(h * renderer.getPixelRatio())) {
    renderer.setSize(w, h, false);
    camera.aspect = w / Math.max(1, h);
    camera.updateProjectionMatrix();
  }
}

let mixer = null, action = null, time = 0, playing = false, arrow = null;
const nodeObject = new Map();  // glTF node index → Object3D
const arrows = new Map();      // step → [from, to] in scene coordinates

function objectsOf(node) {
  const meshes = [];
  nodeObject.get(node)?.traverse((o) => { if (o.isMesh) meshes.push(o); });
  return meshes;
}

function setTime(t) {
  time = Math.min(Math.max(t, 0), data.duration);
  if (!mixer) return;
  // reaching the end pauses a clamped action, and a paused one ignores setTime: wake it first
  action.paused = false;
  action.enabled = true;
  mixer.setTime(time);
}

function stepAt(t) {
  // the step under way at t (or the next one); steps.length once everything is apart
  for (let k = 0; k < steps.length; ++k) if (t < steps[k].end - 1e-9) return k;
  return steps.length;
}

/// Where step k's set goes, in scene coordinates: its box centre from the move's start to its end.
function arrowOf(k) {
  if (!arrows.has(k)) {
    const keep = time;
    const centre = (t) => {
      setTime(t);
      scene.updateMatrixWorld(true);
      return new THREE.Box3().setFromObject(nodeObject.get(steps[k].node)).getCenter(new THREE.Vector3());
    };
    arrows.set(k, [centre(steps[k].move), centre(steps[k].end)]);
    setTime(keep);
  }
  return arrows.get(k);
}

/// Parts outside the subassembly step k acts on (sets already gone from it, and everything that was
/// never in it) are drawn pale, as in the step pictures of `blockplan render`.
function dimOutside(k) {
  const inside = new Set();
  if (k < steps.length) {
    const sub = steps[k].subassembly - 1;  // data.tree is indexed by glTF node − 1
    for (const c of data.tree[sub].children)
      if (data.tree[c].step < 0 || data.tree[c].step >= k) for (const m of objectsOf(c + 1)) inside.add(m);
  }
  for (const m of objectsOf(1)) {
    const pale = k < steps.length && !inside.has(m);
    if (m.material.transparent === pale) continue;
    m.material.transparent = pale;
    m.material.opacity = pale ? 0.18 : 1;
    m.material.depthWrite = !pale;
    m.material.needsUpdate = true;
  }
}

let shownStep = -1;
function showStep(k) {
  if (k === shownStep) return;
  if (shownStep >= 0 && shownStep < steps.length)
    for (const m of objectsOf(steps[shownStep].node)) m.material.emissive.copy(black);
  shownStep = k;
  viewer.step = k;
  document.getElementById('slider').value = String(k);
  document.getElementById('position').textContent = Math.min(k + 1, steps.length) + ' / ' + steps.length;
  const list = document.getElementById('steps').children;
  for (let i = 0; i < list.length; ++i) {
    list[i].classList.toggle('current', i === k);
    list[i].classList.toggle('done', i < k);
  }
  if (k < list.length) list[k].scrollIntoView({ block: 'nearest' });
  for (const el of document.querySelectorAll('#tree .current')) el.classList.remove('current');
  if (arrow) { scene.remove(arrow); arrow.dispose(); arrow = null; }
  dimOutside(k);
  const caption = document.getElementById('caption');
  if (k >= steps.length) {
    caption.textContent = data.assembly + ': all ' + steps.length + ' steps done; played backwards, this is the assembly sequence';
    return;
  }
  caption.textContent = 'Step ' + (k + 1) + ' of ' + steps.length + ': ' + stepText(k);
  document.getElementById('tree-node-' + steps[k].node)?.classList.add('current');
  for (const m of objectsOf(steps[k].node)) m.material.emissive.copy(highlight);
  const [from, to] = arrowOf(k);
  const length = from.distanceTo(to);
  if (length > 0) {
    arrow = new THREE.ArrowHelper(to.clone().sub(from).normalize(), from, length, 0xc00000, length * 0.2, length * 0.08);
    arrow.traverse((o) => { if (o.material) { o.material.depthTest = false; o.renderOrder = 10; } });
    scene.add(arrow);
  }
}

function jump(k) {
  k = Math.min(Math.max(k, 0), steps.length);
  setPlaying(false);
  setTime(k < steps.length ? steps[k].start : data.duration);
  showStep(k);
}

function setPlaying(on) {
  playing = on && steps.length > 0;
  if (playing && time >= data.duration) setTime(0);
  document.getElementById('play-icon').setAttribute('d', playing ? 'M3 2h4v12H3zM9 2h4v12H9z' : 'M3 2v12l11-6z');
}

function buildSteps() {
  const list = document.getElementById('steps');
  steps.forEach((s, k) => {
    const li = document.createElement('li');
    li.textContent = stepText(k);
    li.title = s.moving.join(', ');
    li.addEventListener('click', () => jump(k));
    list.appendChild(li);
  });
}

function buildTree() {
  const nodes = data.tree;
  const firstSplit = new Map();  // tree node → the first step that takes a set out of it
  steps.forEach((s, k) => { if (!firstSplit.has(s.subassembly)) firstSplit.set(s.subassembly, k); });
  const item = (i, depth) => {
    const n = nodes[i], li = document.createElement('li');
    const label = n.children.length ? n.name + ' (' + countParts(i) + ' parts)' : n.name;
    const target = n.step >= 0 ? n.step : firstSplit.get(i + 1);
    let head;
    if (n.children.length) {
      const details = document.createElement('details');
      details.open = depth < 2;
      head = document.createElement('summary');
      details.appendChild(head);
      const ul = document.createElement('ul');
      // children are built when first opened, so that a tree of thousands of nodes costs nothing
      const fill = () => { if (!ul.childElementCount) for (const c of n.children) ul.appendChild(item(c, depth + 1)); };
      if (details.open) fill();
      details.addEventListener('toggle', fill);
      details.appendChild(ul);
      li.appendChild(details);
    } else {
      head = document.createElement('span');
      head.className = 'leaf';
      li.appendChild(head);
    }
    head.id = 'tree-node-' + (i + 1);
    head.textContent = label;
    if (target !== undefined) {
      head.title = 'step ' + (target + 1);
      head.addEventListener('click', () => jump(target));
    }
    return li;
  };
  document.getElementById('tree').appendChild(item(0, 0));
}

const partCounts = new Map();
function countParts(i) {
  if (!partCounts.has(i)) {
    const n = data.tree[i];
    partCounts.set(i, n.part ? 1 : n.children.reduce((sum, c) => sum + countParts(c), 0));
  }
  return partCounts.get(i);
}

/// Frames the assembly together and apart: the box of the parts at the start and at the end.
function frameCamera(root) {
  const box = new THREE.Box3();
  for (const t of [data.duration, 0]) {
    setTime(t);
    root.updateMatrixWorld(true);
    box.union(new THREE.Box3().setFromObject(root));
  }
  const centre = box.getCenter(new THREE.Vector3());
  const radius = Math.max(1e-6, box.getSize(new THREE.Vector3()).length() / 2);
  const distance = radius / Math.sin(THREE.MathUtils.degToRad(camera.fov / 2)) * 1.05;
  camera.position.copy(centre).add(new THREE.Vector3(1, 0.8, 1.4).normalize().multiplyScalar(distance));
  camera.near = distance / 100;
  camera.far = distance * 100;
  camera.updateProjectionMatrix();
  controls.target.copy(centre);
  controls.update();
}

function start(gltf) {
  scene.add(gltf.scene);
  gltf.parser.associations.forEach((where, object) => {
    if (where.nodes !== undefined && !nodeObject.has(where.nodes)) nodeObject.set(where.nodes, object);
  });
  if (gltf.animations.length) {
    mixer = new THREE.AnimationMixer(gltf.scene);
    action = mixer.clipAction(gltf.animations[0]);
    action.setLoop(THREE.LoopOnce, 1);
    action.clampWhenFinished = true;
    action.play();
  }
  frameCamera(gltf.scene);
  buildSteps();
  buildTree();
  const slider = document.getElementById('slider');
  slider.max = String(steps.length);
  slider.addEventListener('input', () => jump(Number(slider.value)));
  document.getElementById('play').addEventListener('click', () => setPlaying(!playing));
  document.getElementById('previous').addEventListener('click', () => jump(stepAt(time) - 1));
  document.getElementById('next').addEventListener('click', () => jump(stepAt(time) + 1));
  window.addEventListener('keydown', (e) => {
    if (e.target instanceof HTMLInputElement) return;
    if (e.key === ' ') { setPlaying(!playing); e.preventDefault(); }
    if (e.key === 'ArrowLeft') jump(stepAt(time) - 1);
    if (e.key === 'ArrowRight') jump(stepAt(time) + 1);
  });
  jump(0);
  viewer.jump = jump;
  viewer.seek = (t) => { setPlaying(false); setTime(t); showStep(stepAt(time)); };
  viewer.ready = true;
}

document.getElementById('title').textContent = data.assembly;
document.getElementById('summary').textContent =
  data.parts + ' parts, ' + steps.length + ' steps' + (data.method ? ', method ' + data.method : '') + ', units ' + data.units;

const timer = new THREE.Timer();
function loop(now) {
  timer.update(now);
  const dt = timer.getDelta();
  if (playing) {
    setTime(time + dt);
    if (time >= data.duration) setPlaying(false);
    showStep(stepAt(time));
  }
  resize();
  controls.update();
  renderer.render(scene, camera);
  viewer.frames += 1;
  requestAnimationFrame(loop);
}

try {
  new GLTFLoader().parse(glbBytes(), '', (gltf) => { try { start(gltf); } catch (e) { fail(e); } }, fail);
} catch (e) {
  fail(e);
}
requestAnimationFrame(loop);
