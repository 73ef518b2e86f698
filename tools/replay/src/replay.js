// The optiwb 3D replay page (docs/viz.md). Reads the viz data (`optiwb-viz/1`) embedded in the
// page by `optiwb replay` and draws it with three.js; every pose comes from that data (our C++
// kinematics), nothing here computes forward kinematics. Frames: W is z-up, metres.
// URL parameters: t=<seconds>|end (initial time), traj=ddp|smoothed, bodies=1 (collision bodies).
// window.owbState (mirrored as JSON into <pre id="owb-state">) reports what is drawn, read back
// from the scene graph, for tests and for operators' scripts.
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { ConvexGeometry } from 'three/examples/jsm/geometries/ConvexGeometry.js';

const data = JSON.parse(document.getElementById('owb-data').textContent);
const params = new URLSearchParams(window.location.search);
const state = { ready: false, error: '', webgl: false };
window.owbState = state;

function publishState() {
  const pre = document.getElementById('owb-state');
  if (pre) pre.textContent = JSON.stringify(state);
}

function decodeBase64(text) {
  const bin = atob(text);
  const bytes = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; ++i) bytes[i] = bin.charCodeAt(i);
  return bytes.buffer;
}

function matrix3(rowMajor) {
  const m = new THREE.Matrix4();
  const r = rowMajor;
  m.set(r[0], r[1], r[2], 0, r[3], r[4], r[5], 0, r[6], r[7], r[8], 0, 0, 0, 0, 1);
  return m;
}

function placeFromPose(obj, p, R) {
  obj.position.set(p[0], p[1], p[2]);
  obj.quaternion.setFromRotationMatrix(matrix3(R));
}

// A mesh whose local y axis runs from a to b (three.js cylinders and capsules are along y).
function orientSegment(obj, a, b) {
  const va = new THREE.Vector3(...a);
  const vb = new THREE.Vector3(...b);
  const d = vb.clone().sub(va);
  const len = d.length();
  obj.position.copy(va.clone().add(vb).multiplyScalar(0.5));
  if (len > 0) obj.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), d.normalize());
  return len;
}

function segmentMesh(shape, radius, a, b, material) {
  const len = Math.hypot(b[0] - a[0], b[1] - a[1], b[2] - a[2]);
  const geometry = shape === 'capsule' ? new THREE.CapsuleGeometry(radius, len, 6, 16)
                                       : new THREE.CylinderGeometry(radius, radius, len, 24);
  const mesh = new THREE.Mesh(geometry, material);
  orientSegment(mesh, a, b);
  return mesh;
}

const rad2deg = 180 / Math.PI;
const trajNames = Object.keys(data.trajectories);

// ---------------------------------------------------------------------------------------------
// Scene
const scene = new THREE.Scene();
scene.background = new THREE.Color(0xdfe6ee);
const camera = new THREE.PerspectiveCamera(45, window.innerWidth / window.innerHeight, 0.05, 500);
camera.up.set(0, 0, 1);
let renderer = null;
try {
  renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  renderer.setSize(window.innerWidth, window.innerHeight);
  document.getElementById('view').appendChild(renderer.domElement);
  state.webgl = true;
} catch (e) {
  state.error = 'WebGL unavailable: ' + e.message;
  document.getElementById('view').textContent = state.error;
}

scene.add(new THREE.HemisphereLight(0xffffff, 0x776655, 1.6));
const sunLight = new THREE.DirectionalLight(0xffffff, 1.8);
scene.add(sunLight);

const env = data.environment;
const bounds = new THREE.Box3();
for (const name of trajNames) {
  for (const q of data.trajectories[name].q) bounds.expandByPoint(new THREE.Vector3(q[0], q[1], 0));
}
for (const w of data.task.waypoints) bounds.expandByPoint(new THREE.Vector3(...w.p));
if (env.target) bounds.expandByPoint(new THREE.Vector3(...env.target));
for (const o of env.obstacles) {
  if (o.p) bounds.expandByPoint(new THREE.Vector3(...o.p));
}
const centre = bounds.getCenter(new THREE.Vector3());
const extent = Math.max(2, bounds.getSize(new THREE.Vector3()).length());

// Ground: a grid of 1 m cells in the x-y plane.
const gridSize = Math.ceil(extent + 4);
const grid = new THREE.GridHelper(gridSize, gridSize, 0x888888, 0xbbbbbb);
grid.rotation.x = Math.PI / 2;
grid.position.set(Math.round(centre.x), Math.round(centre.y), 0);
scene.add(grid);
const axes = new THREE.AxesHelper(0.5);
scene.add(axes);

// Forbidden areas (red, on the ground).
const forbiddenMat = new THREE.MeshBasicMaterial({ color: 0xd62728, transparent: true, opacity: 0.45,
                                                    side: THREE.DoubleSide, depthWrite: false });
let forbiddenCount = 0;
for (const poly of env.forbidden_areas.polygons) {
  const shape = new THREE.Shape(poly.map((v) => new THREE.Vector2(v[0], v[1])));
  const mesh = new THREE.Mesh(new THREE.ShapeGeometry(shape), forbiddenMat);
  mesh.position.z = 0.003;
  scene.add(mesh);
  ++forbiddenCount;
}
for (const g of env.forbidden_areas.grids) {
  const cells = g.forbidden_cells;
  if (cells.length === 0) continue;
  const cell = new THREE.PlaneGeometry(g.resolution, g.resolution);
  const inst = new THREE.InstancedMesh(cell, forbiddenMat, cells.length);
  const m = new THREE.Matrix4();
  cells.forEach(([ix, iy], i) => {
    m.makeTranslation(g.origin[0] + (ix + 0.5) * g.resolution, g.origin[1] + (iy + 0.5) * g.resolution, 0.002);
    inst.setMatrixAt(i, m);
  });
  scene.add(inst);
  ++forbiddenCount;
}

// Obstacles (brown).
const obstacleMat = new THREE.MeshStandardMaterial({ color: 0x8c6d4f, roughness: 0.9 });
for (const o of env.obstacles) {
  let mesh = null;
  if (o.shape === 'box') {
    mesh = new THREE.Mesh(new THREE.BoxGeometry(...o.size), obstacleMat);
    placeFromPose(mesh, o.p, o.R);
  } else if (o.shape === 'sphere') {
    mesh = new THREE.Mesh(new THREE.SphereGeometry(o.radius, 32, 16), obstacleMat);
    mesh.position.set(...o.p);
  } else if (o.shape === 'cylinder' || o.shape === 'capsule') {
    mesh = segmentMesh(o.shape, o.radius, o.p0, o.p1, obstacleMat);
  } else if (o.shape === 'mesh') {
    mesh = new THREE.Mesh(new ConvexGeometry(o.vertices.map((v) => new THREE.Vector3(...v))), obstacleMat);
  }
  if (mesh) {
    mesh.name = 'obstacle:' + o.id;
    scene.add(mesh);
  }
}

// Target, sun ray.
if (env.target) {
  const target = new THREE.Mesh(new THREE.SphereGeometry(0.08, 24, 12),
                                new THREE.MeshStandardMaterial({ color: 0x2ca02c, emissive: 0x0a3a0a }));
  target.position.set(...env.target);
  target.name = 'target';
  scene.add(target);
}
if (env.sun) {
  const d = new THREE.Vector3(...env.sun.direction);
  sunLight.position.copy(d.clone().multiplyScalar(20).add(centre));
  sunLight.target.position.copy(centre);
  scene.add(sunLight.target);
  if (env.target && env.sun.elevation > 0) {
    const start = new THREE.Vector3(...env.target);
    const end = start.clone().add(d.clone().multiplyScalar(Math.min(env.sun.ray_length, 3 * extent)));
    // A thin rod rather than a line: WebGL lines are one pixel wide.
    const ray = segmentMesh('cylinder', 0.012, start.toArray(), end.toArray(),
                            new THREE.MeshBasicMaterial({ color: 0xe6b800 }));
    ray.name = 'sun_ray';
    scene.add(ray);
  }
}

// Task: waypoints and their TCP frames.
const taskPoints = data.task.waypoints.map((w) => new THREE.Vector3(...w.p));
scene.add(new THREE.Line(new THREE.BufferGeometry().setFromPoints(taskPoints),
                         new THREE.LineDashedMaterial({ color: 0x333333, dashSize: 0.03, gapSize: 0.02 }))
             .computeLineDistances());
for (const w of data.task.waypoints) {
  const f = new THREE.AxesHelper(0.06);
  placeFromPose(f, w.p, w.R);
  scene.add(f);
}

// TCP and base paths of every trajectory (thin lines, colour per trajectory).
const trajColour = { ddp: 0x1f77b4, smoothed: 0xff7f0e };
const pathGroups = {};
for (const name of trajNames) {
  const tr = data.trajectories[name];
  const g = new THREE.Group();
  const mat = new THREE.LineBasicMaterial({ color: trajColour[name] || 0x000000 });
  g.add(new THREE.Line(new THREE.BufferGeometry().setFromPoints(tr.tcp.p.map((p) => new THREE.Vector3(...p))), mat));
  g.add(new THREE.Line(new THREE.BufferGeometry().setFromPoints(tr.q.map((q) => new THREE.Vector3(q[0], q[1], 0.01))), mat));
  g.name = 'paths:' + name;
  scene.add(g);
  pathGroups[name] = g;
}

// Rover: bodies fixed in B, placed by the base coordinates (x, y, heading) of the sample.
const rover = new THREE.Group();
rover.name = 'rover';
scene.add(rover);
const roverMat = new THREE.MeshStandardMaterial({ color: 0xd9d9cf, roughness: 0.7, metalness: 0.1 });
const wheelMat = new THREE.MeshStandardMaterial({ color: 0x333333, roughness: 0.9 });
for (const b of data.robot.bodies) {
  if (b.attachment !== 'base') continue;
  const mat = b.name.startsWith('wheel') ? wheelMat : roverMat;
  let mesh;
  if (b.shape === 'box') {
    mesh = new THREE.Mesh(new THREE.BoxGeometry(...b.size), mat);
    placeFromPose(mesh, b.p0_B, b.R_B);
  } else if (b.shape === 'sphere') {
    mesh = new THREE.Mesh(new THREE.SphereGeometry(b.radius, 24, 12), mat);
    mesh.position.set(...b.p0_B);
  } else {
    mesh = segmentMesh(b.shape, b.radius, b.p0_B, b.p1_B, mat);
  }
  mesh.name = 'body:' + b.name;
  rover.add(mesh);
}

// Camera and its view cone (a pyramid over the sensor, 1.5 m deep), placed from the data's
// camera pose of the sample (CameraPose in C++).
const cam = data.robot.camera;
const camGroup = new THREE.Group();
camGroup.name = 'camera';
scene.add(camGroup);
{
  const depth = 1.5;
  const hw = depth * cam.sensor_width / 2 / cam.focal_length;
  const hh = depth * cam.sensor_height / 2 / cam.focal_length;
  // Optical axis x; image right = -y, image up = +z.
  const corners = [[depth, hw, hh], [depth, -hw, hh], [depth, -hw, -hh], [depth, hw, -hh]];
  const pts = [];
  for (const c of corners) pts.push(new THREE.Vector3(0, 0, 0), new THREE.Vector3(...c));
  for (let i = 0; i < 4; ++i) pts.push(new THREE.Vector3(...corners[i]), new THREE.Vector3(...corners[(i + 1) % 4]));
  camGroup.add(new THREE.LineSegments(new THREE.BufferGeometry().setFromPoints(pts),
                                      new THREE.LineBasicMaterial({ color: 0x9467bd })));
  const faces = [];
  for (let i = 0; i < 4; ++i) faces.push(0, 0, 0, ...corners[i], ...corners[(i + 1) % 4]);
  const coneGeometry = new THREE.BufferGeometry();
  coneGeometry.setAttribute('position', new THREE.Float32BufferAttribute(faces, 3));
  camGroup.add(new THREE.Mesh(coneGeometry,
                              new THREE.MeshBasicMaterial({ color: 0x9467bd, transparent: true, opacity: 0.12,
                                                            side: THREE.DoubleSide, depthWrite: false })));
}

// The arm: the iiwa visual meshes, one object per link, placed from the data's link frames.
const armMat = new THREE.MeshStandardMaterial({ color: 0xff7300, roughness: 0.45, metalness: 0.2 });
const baseLinkMat = new THREE.MeshStandardMaterial({ color: 0x555555, roughness: 0.5 });
const linkObjects = [];
for (let i = 0; i < 8; ++i) {
  const obj = new THREE.Group();
  obj.name = 'iiwa_link_' + i;
  if (data.iiwa_meshes) {
    const m = data.iiwa_meshes[i];
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.BufferAttribute(new Float32Array(decodeBase64(m.positions_f32_base64)), 3));
    geometry.setIndex(new THREE.BufferAttribute(new Uint32Array(decodeBase64(m.indices_u32_base64)), 1));
    geometry.computeVertexNormals();
    obj.add(new THREE.Mesh(geometry, i === 0 || i === 7 ? baseLinkMat : armMat));
  }
  scene.add(obj);
  linkObjects.push(obj);
}
// The tool (not in the iiwa meshes) and, on request, the simplified collision bodies, spanned
// between the data's skeleton points.
const toolMat = new THREE.MeshStandardMaterial({ color: 0x3f6fd0 });
const bodyMat = new THREE.MeshStandardMaterial({ color: 0x17becf, transparent: true, opacity: 0.35, depthWrite: false });
const armBodies = [];
// A capsule as a unit cylinder stretched along its axis and a sphere at each end: exact for any
// length (a scaled capsule geometry would squash its end caps).
for (const b of data.robot.bodies) {
  if (b.attachment !== 'arm') continue;
  const tool = b.name === 'tool';
  const mat = tool ? toolMat : bodyMat;
  const sphere = new THREE.SphereGeometry(b.radius, 24, 12);
  const parts = { ends: [new THREE.Mesh(sphere, mat)], shaft: null };
  if (b.shape !== 'sphere') {
    parts.ends.push(new THREE.Mesh(sphere, mat));
    parts.shaft = new THREE.Mesh(new THREE.CylinderGeometry(b.radius, b.radius, 1, 24, 1, true), mat);
  }
  const group = new THREE.Group();
  group.name = 'body:' + b.name;
  for (const m of parts.ends) group.add(m);
  if (parts.shaft) group.add(parts.shaft);
  group.visible = tool;
  scene.add(group);
  armBodies.push({ body: b, group, parts, tool });
}
const tcpMarker = new THREE.AxesHelper(0.12);
tcpMarker.name = 'tcp';
scene.add(tcpMarker);

// ---------------------------------------------------------------------------------------------
// Time
let current = trajNames.includes(params.get('traj')) ? params.get('traj')
            : (trajNames.includes('smoothed') ? 'smoothed' : trajNames[0]);
let time = 0;
let showBodies = params.get('bodies') === '1';

function sampleAt(tr, t) {
  const ts = tr.t;
  if (t <= ts[0]) return { k: 0, a: 0 };
  if (t >= ts[ts.length - 1]) return { k: ts.length - 1, a: 0 };
  let lo = 0, hi = ts.length - 1;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (ts[mid] <= t) lo = mid; else hi = mid;
  }
  return { k: lo, a: (t - ts[lo]) / (ts[lo + 1] - ts[lo]) };
}

const lerp3 = (p, q, a) => [p[0] + a * (q[0] - p[0]), p[1] + a * (q[1] - p[1]), p[2] + a * (q[2] - p[2])];
function wrap(a) { return Math.atan2(Math.sin(a), Math.cos(a)); }

// Between samples, poses are interpolated (positions linearly, rotations by slerp) for smooth
// playback; at a sample time they are the data's exactly.
function interpPose(obj, pa, Ra, pb, Rb, a) {
  placeFromPose(obj, pa, Ra);
  if (a > 0) {
    const qb = new THREE.Quaternion().setFromRotationMatrix(matrix3(Rb));
    obj.position.set(...lerp3(pa, pb, a));
    obj.quaternion.slerp(qb, a);
  }
}

function setTime(t) {
  const tr = data.trajectories[current];
  if (!tr) return;
  time = Math.min(Math.max(t, tr.t[0]), tr.t[tr.t.length - 1]);
  const { k, a } = sampleAt(tr, time);
  const k1 = Math.min(k + 1, tr.t.length - 1);
  const q0 = tr.q[k], q1 = tr.q[k1];
  rover.position.set(q0[0] + a * (q1[0] - q0[0]), q0[1] + a * (q1[1] - q0[1]), 0);
  rover.rotation.set(0, 0, q0[2] + a * wrap(q1[2] - q0[2]));
  interpPose(camGroup, tr.camera.p[k], tr.camera.R[k], tr.camera.p[k1], tr.camera.R[k1], a);
  interpPose(tcpMarker, tr.tcp.p[k], tr.tcp.R[k], tr.tcp.p[k1], tr.tcp.R[k1], a);
  for (let i = 0; i < 8; ++i) {
    const l0 = tr.links[k][i], l1 = tr.links[k1][i];
    const obj = linkObjects[i];
    obj.position.set(...lerp3(l0, l1, a));
    obj.quaternion.set(l0[3], l0[4], l0[5], l0[6]);
    if (a > 0) obj.quaternion.slerp(new THREE.Quaternion(l1[3], l1[4], l1[5], l1[6]), a);
  }
  const sk0 = tr.skeleton[k], sk1 = tr.skeleton[k1];
  for (const { body, group, parts, tool } of armBodies) {
    group.visible = tool || showBodies;
    const pa = lerp3(sk0[body.from], sk1[body.from], a);
    parts.ends[0].position.set(...pa);
    if (parts.shaft) {
      const pb = lerp3(sk0[body.to], sk1[body.to], a);
      parts.ends[1].position.set(...pb);
      parts.shaft.scale.set(1, Math.max(orientSegment(parts.shaft, pa, pb), 1e-6), 1);
    }
  }
  updateUi(tr, k, a);
  render();
  updateState(k, a);
}

// ---------------------------------------------------------------------------------------------
// UI
const ui = {
  slider: document.getElementById('time'),
  label: document.getElementById('time-label'),
  play: document.getElementById('play'),
  speed: document.getElementById('speed'),
  traj: document.getElementById('traj'),
  bodies: document.getElementById('bodies'),
  info: document.getElementById('info'),
};
for (const name of ['ddp', 'smoothed']) {
  const opt = document.createElement('option');
  opt.value = name;
  opt.textContent = name === 'ddp' ? 'DDP' : 'smoothed';
  opt.disabled = !trajNames.includes(name);
  if (opt.disabled) opt.textContent += ' (not in this result)';
  ui.traj.appendChild(opt);
}
ui.traj.value = current;
ui.bodies.checked = showBodies;

function costText(c) {
  return c ? `total ${c.total.toFixed(4)} (tv ${c.tv.toFixed(4)}, snv ${c.snv.toFixed(4)})` : '';
}

function updateUi(tr, k, a) {
  const tEnd = tr.t[tr.t.length - 1];
  ui.slider.min = tr.t[0];
  ui.slider.max = tEnd;
  ui.slider.value = time;
  const q = tr.q[k];
  const arm = q.slice(3).map((v) => (v * rad2deg).toFixed(1)).join(' ');
  ui.label.textContent = `t = ${time.toFixed(2)} / ${tEnd.toFixed(2)} s   base (${q[0].toFixed(3)}, ` +
                         `${q[1].toFixed(3)}, ${(q[2] * rad2deg).toFixed(1)}°)   arm [${arm}]°` +
                         (a > 0 ? '  (between samples)' : '');
  ui.info.innerHTML = '';
  const lines = [
    `<b>${data.scenario}</b> — status <b>${data.status}</b>, check ${data.check_verdict}` +
      (data.violations ? ` (${data.violations} violations)` : ''),
    `showing ${tr.label}: ${tr.t.length} samples, cost ${costText(tr.written_cost)}`,
  ];
  if (data.smoothed_note) lines.push(data.smoothed_note);
  if (data.message) lines.push(data.message);
  for (const l of lines) {
    const div = document.createElement('div');
    div.innerHTML = l.replace(/&(?![a-z]+;)/g, '&amp;');
    ui.info.appendChild(div);
  }
}

ui.slider.addEventListener('input', () => { stop(); setTime(parseFloat(ui.slider.value)); });
ui.traj.addEventListener('change', () => { current = ui.traj.value; setTime(time); });
ui.bodies.addEventListener('change', () => { showBodies = ui.bodies.checked; setTime(time); });
let playing = false;
let lastFrame = 0;
function stop() { playing = false; ui.play.textContent = 'Play'; }
ui.play.addEventListener('click', () => {
  const tr = data.trajectories[current];
  if (playing) { stop(); return; }
  if (time >= tr.t[tr.t.length - 1]) setTime(tr.t[0]);
  playing = true;
  ui.play.textContent = 'Pause';
  lastFrame = performance.now();
  requestAnimationFrame(tick);
});
function tick(now) {
  if (!playing) return;
  const tr = data.trajectories[current];
  const dt = (now - lastFrame) / 1000 * parseFloat(ui.speed.value);
  lastFrame = now;
  setTime(time + dt);
  if (time >= tr.t[tr.t.length - 1]) { stop(); return; }
  requestAnimationFrame(tick);
}

// ---------------------------------------------------------------------------------------------
// View
let controls = null;
if (renderer) {
  controls = new OrbitControls(camera, renderer.domElement);
  controls.addEventListener('change', render);
}
{
  const look = new THREE.Vector3(centre.x, centre.y, 0.5);
  camera.position.set(look.x - 0.7 * extent, look.y - 1.0 * extent, 0.75 * extent + 1.5);
  camera.lookAt(look);
  if (controls) { controls.target.copy(look); controls.update(); }
}
window.addEventListener('resize', () => {
  if (!renderer) return;
  camera.aspect = window.innerWidth / window.innerHeight;
  camera.updateProjectionMatrix();
  renderer.setSize(window.innerWidth, window.innerHeight);
  render();
});

let lastRender = { calls: 0, triangles: 0 };
function render() {
  scene.updateMatrixWorld(true);
  if (!renderer) return;
  renderer.render(scene, camera);
  lastRender = { calls: renderer.info.render.calls, triangles: renderer.info.render.triangles };
}

function poseOf(obj) {
  const p = new THREE.Vector3(), q = new THREE.Quaternion(), s = new THREE.Vector3();
  obj.matrixWorld.decompose(p, q, s);
  return [p.x, p.y, p.z, q.x, q.y, q.z, q.w];
}

// What the scene graph draws now, read back from the objects' world matrices.
function updateState(k, a) {
  state.scenario = data.scenario;
  state.status = data.status;
  state.trajectories = trajNames;
  state.trajectory = current;
  state.t = time;
  state.sample = k;
  state.between_samples = a > 0;
  state.links = linkObjects.map(poseOf);
  state.link_meshes = linkObjects.filter((o) => o.children.length > 0).length;
  state.tcp = poseOf(tcpMarker);
  state.camera = poseOf(camGroup);
  state.rover = poseOf(rover);
  state.render = lastRender;
  const named = (prefix) => scene.children.filter((o) => o.name.startsWith(prefix)).length;
  state.scene = {
    obstacles: named('obstacle:'),
    forbidden_areas: forbiddenCount,
    target: named('target') === 1,
    sun_ray: named('sun_ray') === 1,
    paths: trajNames.filter((n) => pathGroups[n].children.length === 2).length,
    rover_bodies: rover.children.length,
    camera_view: camGroup.children.length === 2,
    arm_bodies: armBodies.length,
  };
  state.ready = true;
  publishState();
}

try {
  const t0 = params.get('t');
  const tr = data.trajectories[current];
  if (!tr) throw new Error('the result holds no trajectory');
  setTime(t0 === 'end' ? tr.t[tr.t.length - 1] : (t0 !== null ? parseFloat(t0) : tr.t[0]));
} catch (e) {
  state.error = (state.error ? state.error + '; ' : '') + e.message;
  publishState();
}
