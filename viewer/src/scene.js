// The 3-D scene of the replay (three.js). Everything is placed in NED (x north, y east, z down:
// docs/viewer.md, "What the page shows") inside one group whose matrix turns NED into
// three.js's y-up frame, so depth points down on the screen and each vehicle is posed with its
// logged eta: position (x, y, z) and attitude J1 = Rz(psi) Ry(theta) Rx(phi) (paper eq. 2, ZYX;
// docs/conventions.md section 1).
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { sampleAt, scaleSetters } from './data.js';

// three.js (X, Y, Z) = (north, up, east) = (x, -z, y) of NED: a proper rotation (det +1).
const NED_TO_THREE = new THREE.Matrix4().set(1, 0, 0, 0, 0, 0, -1, 0, 0, 1, 0, 0, 0, 0, 0, 1);
const SATURATED_COLOR = 0xff0000;
const ARROW_COLOR = 0x222222;
const REFERENCE_COLOR = 0x000000;

/** The hull of a vehicle: its `geometry:`, else a generic torpedo sized by its thrusters. */
function hullMesh(vehicle, color) {
  const g = vehicle.geometry;
  let mesh;
  // Opaque until its run has ended (RunActor.show): one shader program (SwiftShader compiles
  // each in tens of milliseconds) for the hulls, the marks, the ducts and the seabed.
  const material = new THREE.MeshPhongMaterial({ color, shininess: 40 });
  let length;
  let radius;
  if (g && g.shape === 'cylinder') {
    length = g.length;
    radius = g.radius;
    const geo = new THREE.CylinderGeometry(radius, radius, length, 40, 1);
    geo.rotateZ(-Math.PI / 2); // its axis (local y) along body x
    mesh = new THREE.Mesh(geo, material);
  } else if (g && g.shape === 'box') {
    [length] = g.size;
    radius = Math.max(g.size[1], g.size[2]) / 2;
    mesh = new THREE.Mesh(new THREE.BoxGeometry(...g.size), material);
  } else if (g && g.shape === 'ellipsoid') {
    length = 2 * g.semi_axes[0];
    radius = Math.max(g.semi_axes[1], g.semi_axes[2]);
    const geo = new THREE.SphereGeometry(1, 40, 20);
    geo.scale(...g.semi_axes);
    mesh = new THREE.Mesh(geo, material);
  } else {
    // Generic hull: a torpedo as long as the thrusters' extent along x (at least 0.5 m).
    const xs = vehicle.thrusters.map((t) => Math.abs(t.position[0]));
    length = Math.max(0.5, 2 * Math.max(0, ...xs));
    radius = length / 8;
    const profile = [];
    for (let k = 0; k <= 24; k++) {
      const s = k / 24; // from tail (0) to nose (1)
      const r = radius * Math.min(1, Math.sqrt(Math.min(s, 1 - s) * 8));
      profile.push(new THREE.Vector2(Math.max(r, 1e-4), (s - 0.5) * length));
    }
    const geo = new THREE.LatheGeometry(profile, 40);
    geo.rotateZ(-Math.PI / 2);
    mesh = new THREE.Mesh(geo, material);
  }
  if (g && g.center) mesh.position.set(...g.center);
  // A dark stripe along the top (-z body side) and the nose, so that roll and heading show.
  const marks = new THREE.MeshPhongMaterial({ color: 0x202020 });
  const fin = new THREE.Mesh(new THREE.BoxGeometry(0.35 * length, 0.012, 0.5 * radius), marks);
  fin.position.set(-0.15 * length + mesh.position.x, mesh.position.y, mesh.position.z - radius - 0.2 * radius);
  const nose = new THREE.Mesh(new THREE.SphereGeometry(0.35 * radius, 16, 8), marks);
  nose.position.set(mesh.position.x + length / 2, mesh.position.y, mesh.position.z);
  const group = new THREE.Group();
  group.add(mesh, fin, nose);
  return { group, material, length, radius };
}

function arrow(direction, length, color, headScale = 0.25) {
  const a = new THREE.ArrowHelper(new THREE.Vector3(...direction).normalize(), new THREE.Vector3(),
    length, color, headScale * length, 0.5 * headScale * length);
  return a;
}

/** The line of n points of a float64 (x, y, z) array, relative to `origin` (float32 on the GPU). */
function lineGeometry(xyz, origin) {
  const n = xyz.length / 3;
  const positions = new Float32Array(3 * n);
  for (let i = 0; i < 3 * n; i++) positions[i] = xyz[i] - origin[i % 3];
  const geo = new THREE.BufferGeometry();
  geo.setAttribute('position', new THREE.BufferAttribute(positions, 3));
  return geo;
}

/** One run in the scene: its vehicle (hull, thrusters, body axes), E, E_d and E's trail. */
class RunActor {
  constructor(run, origin, forceScale) {
    this.run = run;
    this.origin = origin;
    this.forceScale = forceScale;
    this.root = new THREE.Group(); // in NED, relative to origin
    this.vehicle = new THREE.Group();
    this.vehicle.name = `vehicle ${run.label}`;
    const hull = hullMesh(run.vehicle, run.color);
    this.hull = hull;
    this.vehicle.add(hull.group);
    // Body frame axes: x forward (red), y starboard (green), z down (blue).
    const axisLength = Math.max(0.3, 0.6 * hull.length);
    this.vehicle.add(arrow([1, 0, 0], axisLength, 0xd00000, 0.12), arrow([0, 1, 0], axisLength, 0x00a000, 0.12),
      arrow([0, 0, 1], axisLength, 0x0000d0, 0.12));
    this.thrusters = run.vehicle.thrusters.map((t) => {
      const duct = new THREE.Mesh(new THREE.CylinderGeometry(0.2 * hull.radius, 0.2 * hull.radius,
        0.5 * hull.radius, 16), new THREE.MeshPhongMaterial({ color: 0x404040 }));
      duct.position.set(...t.position);
      duct.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), new THREE.Vector3(...t.direction).normalize());
      const force = arrow(t.direction, 0.1, ARROW_COLOR);
      force.position.set(...t.position);
      this.vehicle.add(duct, force);
      return { spec: t, force, direction: new THREE.Vector3(...t.direction).normalize() };
    });
    this.root.add(this.vehicle);
    // E (run colour) and E_d (black): small markers in NED.
    const size = Math.max(0.015, 0.15 * hull.radius);
    this.E = new THREE.Mesh(new THREE.SphereGeometry(size, 16, 8), new THREE.MeshBasicMaterial({ color: run.color }));
    this.E_d = new THREE.Mesh(new THREE.OctahedronGeometry(1.6 * size), new THREE.MeshBasicMaterial({ color: 0x000000, wireframe: true }));
    // E's trail: the whole path of E, drawn up to the current sample (one point, nothing drawn,
    // until the series are unpacked: seriesLoaded).
    const trailMaterial = run.duplicate
      ? new THREE.LineDashedMaterial({ color: run.color, dashSize: 0.15, gapSize: 0.08 })
      : new THREE.LineBasicMaterial({ color: run.color });
    this.trail = new THREE.Line(lineGeometry(run.E, origin), trailMaterial);
    if (run.duplicate) this.trail.computeLineDistances();
    this.trail.frustumCulled = false;
    this.root.add(this.E, this.E_d, this.trail);
    this.index = -1;
  }

  /** The run's whole series are in: the trail becomes E's whole path. */
  seriesLoaded() {
    this.trail.geometry.dispose();
    this.trail.geometry = lineGeometry(this.run.E, this.origin);
    if (this.run.duplicate) this.trail.computeLineDistances();
    this.index = -1;
  }

  /** Poses everything at sample i: the logged eta, E and E_d, thrust arrows. */
  show(i) {
    const r = this.run;
    this.index = i;
    const p = r.pose;
    const o = this.origin;
    this.vehicle.position.set(p[6 * i] - o[0], p[6 * i + 1] - o[1], p[6 * i + 2] - o[2]);
    this.vehicle.rotation.set(p[6 * i + 3], p[6 * i + 4], p[6 * i + 5], 'ZYX');
    this.E.position.set(r.E[3 * i] - o[0], r.E[3 * i + 1] - o[1], r.E[3 * i + 2] - o[2]);
    this.E_d.position.set(r.E_d[3 * i] - o[0], r.E_d[3 * i + 1] - o[1], r.E_d[3 * i + 2] - o[2]);
    this.trail.geometry.setDrawRange(0, i + 1);
    const k = this.thrusters.length;
    this.thrusters.forEach((t, j) => {
      const F = r.thrust[k * i + j];
      const length = Math.min(1.5, Math.abs(F) * this.forceScale); // a diverging run's stay on screen
      t.force.visible = length > 1e-4;
      if (!t.force.visible) return;
      t.force.setDirection(F >= 0 ? t.direction : t.direction.clone().negate());
      const head = Math.min(0.6 * length, 0.06);
      t.force.setLength(length, head, 0.5 * head);
      t.force.setColor(r.saturated[k * i + j] ? SATURATED_COLOR : ARROW_COLOR);
    });
    // A run that has stopped (it ended earlier than the others) fades.
    const ended = i === r.samples - 1 && r.status === 'failed';
    const material = this.hull.material;
    if (material.transparent !== ended) {
      material.transparent = ended;
      material.opacity = ended ? 0.35 : 1.0;
      material.needsUpdate = true;
    }
  }
}

export class ReplayScene {
  constructor(container, data) {
    this.data = data;
    // The canvas gets its size before its WebGL context, and keeps it until the page's size
    // changes (resize): each new size of a context's drawing buffer (multisampled) costs
    // SwiftShader a tenth of a second or more. The renderer works in device pixels (its pixel
    // ratio stays 1: three.js's setPixelRatio would set the size again).
    this.pixelRatio = window.devicePixelRatio || 1;
    const canvas = document.createElement('canvas');
    this.container = container;
    [canvas.width, canvas.height] = this.deviceSize();
    canvas.style.width = `${Math.max(1, container.clientWidth)}px`;
    canvas.style.height = `${Math.max(1, container.clientHeight)}px`;
    this.renderer = new THREE.WebGLRenderer({ canvas, antialias: true });
    container.appendChild(canvas);
    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color(0xd6e4ec);
    this.scene.fog = new THREE.Fog(0xd6e4ec, 25, 90); // water: far things fade
    this.camera = new THREE.PerspectiveCamera(45, 1, 0.01, 2000);
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.enableDamping = false;
    this.controls.addEventListener('change', () => { this.dirty = true; });
    this.controls.addEventListener('start', () => { if (this.view !== 'top') this.view = 'orbit'; });

    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x606060, 2.2));
    const sun = new THREE.DirectionalLight(0xffffff, 1.5);
    sun.position.set(5, 20, 8);
    this.scene.add(sun);

    // Bounds of everything drawn (NED), and the origin every position is taken from, so that
    // float32 vertex positions stay small: the reference paths and the box of E of each run
    // (data.js: from the page data, before the series are unpacked).
    const lo = [Infinity, Infinity, 0];
    const hi = [-Infinity, -Infinity, 0];
    const grow = (c, v) => { if (Number.isFinite(v)) { lo[c] = Math.min(lo[c], v); hi[c] = Math.max(hi[c], v); } };
    const finished = data.runs.filter((r) => r.status !== 'failed');
    for (const run of data.runs) {
      const ref = run.reference;
      for (let i = 0; i < ref.length; i += 3) for (let c = 0; c < 3; c++) grow(c, ref[i + c]);
      // A diverging run's E does not stretch the scene.
      if (finished.includes(run) || !finished.length) for (let c = 0; c < 3; c++) { grow(c, run.E_min[c]); grow(c, run.E_max[c]); }
    }
    this.origin = [(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, 0];
    this.bounds = { lo, hi };
    this.ned = new THREE.Group();
    this.ned.matrixAutoUpdate = false;
    this.ned.matrix.copy(NED_TO_THREE);
    this.scene.add(this.ned);

    this.addEnvironment();
    // Thrust arrows: the largest force of the runs that set the scale is 0.5 m long.
    const peakForce = (run) => run.thrustPeak;
    const fMax = Math.max(0, ...scaleSetters(data.runs, peakForce).map(peakForce));
    this.forceScale = fMax > 0 ? 0.5 / fMax : 0;
    this.forceMax = fMax;
    this.actors = data.runs.map((run) => new RunActor(run, this.origin, this.forceScale));
    for (const a of this.actors) this.ned.add(a.root);
    this.followed = this.actors[0];
    this.currentArrows = null;
    this.updateCurrent();

    this.view = 'path';
    this.t = data.tStart;
    this.dirty = true;
    this.resize();
    this.showTime(this.t);
    this.setView('path');
    new ResizeObserver(() => this.resize()).observe(container);
  }

  /** Sea surface at z = 0, seabed 1 m below the deepest point with a 1 m grid, the reference. */
  addEnvironment() {
    const { lo, hi } = this.bounds;
    const o = this.origin;
    const margin = 15; // the seabed reaches past the views' horizon
    const sizeN = hi[0] - lo[0] + 2 * margin;
    const sizeE = hi[1] - lo[1] + 2 * margin;
    const side = Math.ceil(Math.max(sizeN, sizeE));
    const surface = new THREE.Mesh(new THREE.PlaneGeometry(sizeN, sizeE),
      new THREE.MeshBasicMaterial({ color: 0x4f9fd0, transparent: true, opacity: 0.18, side: THREE.DoubleSide, depthWrite: false }));
    surface.name = 'sea surface';
    this.ned.add(surface); // PlaneGeometry lies in its x-y plane: the NED horizontal at z = 0
    this.seabedDepth = Math.ceil(hi[2] + 1);
    const grid = new THREE.GridHelper(side, side, 0x6d6250, 0x9b8f78);
    grid.rotation.x = Math.PI / 2; // its x-z plane onto NED's x-y plane
    grid.position.set(0, 0, this.seabedDepth - 0.001);
    grid.name = 'seabed grid';
    // The seabed faces up (NED -z; seen from above only): the hulls' kind of material, without
    // highlights, so that no other shader program is needed.
    const bed = new THREE.Mesh(new THREE.PlaneGeometry(side, side),
      new THREE.MeshPhongMaterial({ color: 0xc8b991, specular: 0x000000, shininess: 1 }));
    bed.rotation.x = Math.PI;
    bed.position.set(0, 0, this.seabedDepth);
    this.ned.add(grid, bed);
    // The reference path of E_d, once per distinct trajectory of the runs.
    const drawn = [];
    for (const run of this.data.runs) {
      const ref = run.reference;
      if (drawn.some((d) => d.length === ref.length && d.every((v, i) => v === ref[i]))) continue;
      drawn.push(ref);
      const line = new THREE.Line(lineGeometry(ref, o), new THREE.LineDashedMaterial({ color: REFERENCE_COLOR, dashSize: 0.25, gapSize: 0.15 }));
      line.computeLineDistances();
      line.name = 'reference';
      this.ned.add(line);
    }
    void o;
  }

  /** The current (direction the water flows toward, from north to east) as arrows, of the followed run. */
  updateCurrent() {
    if (this.currentArrows) this.ned.remove(this.currentArrows);
    this.currentArrows = null;
    const c = this.followed.run.current;
    if (!(c.speed > 0)) return;
    const group = new THREE.Group();
    group.name = 'current';
    const a = (c.direction_deg * Math.PI) / 180;
    const dir = [Math.cos(a), Math.sin(a), 0];
    const length = Math.min(3, Math.max(0.4, 20 * c.speed)); // 1 m per 0.05 m/s
    const { lo, hi } = this.bounds;
    const depth = (hi[2] + 0) / 2;
    for (let n = Math.floor(lo[0] - 2); n <= hi[0] + 2; n += 4) {
      for (let e = Math.floor(lo[1] - 2); e <= hi[1] + 2; e += 4) {
        const h = arrow(dir, length, 0x1565c0, 0.2);
        h.position.set(n - this.origin[0], e - this.origin[1], depth);
        group.add(h);
      }
    }
    this.currentArrows = group;
    this.ned.add(group);
  }

  /** The canvas size [device pixels] that fills the container. */
  deviceSize() {
    return [Math.floor(Math.max(1, this.container.clientWidth) * this.pixelRatio),
      Math.floor(Math.max(1, this.container.clientHeight) * this.pixelRatio)];
  }

  resize() {
    const w = Math.max(1, this.container.clientWidth);
    const h = Math.max(1, this.container.clientHeight);
    const [W, H] = this.deviceSize();
    const canvas = this.renderer.domElement;
    if (canvas.width !== W || canvas.height !== H) this.renderer.setSize(W, H, false);
    canvas.style.width = `${w}px`;
    canvas.style.height = `${h}px`;
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    this.dirty = true;
  }

  /** Shows every run at time t (each at its last sample at or before t). */
  showTime(t) {
    this.t = t;
    const before = this.followedPosition();
    const psiBefore = this.followedYaw();
    for (const a of this.actors) a.show(sampleAt(a.run, t));
    this.ned.updateMatrixWorld(true);
    this.track(before, psiBefore);
    this.dirty = true;
  }

  /** The runs' whole series are in (data.js loadSeries): the trails (show a time next). */
  seriesLoaded() {
    for (const a of this.actors) a.seriesLoaded();
    this.dirty = true;
  }

  followedPosition() {
    return this.followed.vehicle.getWorldPosition(new THREE.Vector3());
  }

  followedYaw() {
    const i = Math.max(0, this.followed.index);
    return this.followed.run.pose[6 * i + 5];
  }

  /** Keeps the camera on the followed vehicle: moved with it, and turned with its yaw in the
   *  side and rear views. */
  track(before, psiBefore) {
    if (!this.follow && this.view === 'orbit') return;
    if (this.view === 'path') return;
    const now = this.followedPosition();
    const offset = this.camera.position.clone().sub(this.controls.target);
    if (this.view === 'side' || this.view === 'rear') {
      // NED yaw about down is a rotation by -dpsi about three.js's up.
      offset.applyAxisAngle(new THREE.Vector3(0, 1, 0), -(this.followedYaw() - psiBefore));
    }
    void before;
    this.controls.target.copy(now);
    this.camera.position.copy(now).add(offset);
    this.camera.lookAt(now);
  }

  follow_(actor) {
    this.followed = actor;
    this.updateCurrent();
    if (this.view !== 'path' && this.view !== 'orbit') this.setView(this.view);
    this.dirty = true;
  }

  /** path (the whole scene), top, side (from starboard), rear (from behind), as in Fig. 7. */
  setView(view) {
    this.view = view;
    const target = this.followedPosition();
    const d = Math.max(1.6, 2.8 * this.followed.hull.length);
    const psi = this.followedYaw();
    const toThree = (n, e, down) => new THREE.Vector3(n, -down, e);
    let offset;
    if (view === 'path') {
      const { lo, hi } = this.bounds;
      const span = Math.max(hi[0] - lo[0], hi[1] - lo[1], 4);
      target.set(0, -(hi[2]) / 2, 0);
      offset = toThree(-0.75 * span, -0.45 * span, -0.6 * span);
    } else if (view === 'top') {
      offset = toThree(-1e-3 * d, 0, -2.2 * d); // from above, north up, east right
    } else if (view === 'side') {
      offset = toThree(-Math.sin(psi) * d, Math.cos(psi) * d, -0.05 * d); // starboard side
    } else if (view === 'rear') {
      offset = toThree(-Math.cos(psi) * d, -Math.sin(psi) * d, -0.08 * d); // behind, facing ahead
    } else {
      return;
    }
    this.controls.target.copy(target);
    this.camera.position.copy(target).add(offset);
    this.camera.lookAt(target);
    this.controls.update();
    this.dirty = true;
  }

  /** The pose the scene draws for a run, read back from its vehicle's world matrix (NED). */
  drawnPose(actor) {
    this.ned.updateMatrixWorld(true);
    const m = new THREE.Matrix4().copy(this.ned.matrixWorld).invert().multiply(actor.vehicle.matrixWorld);
    const position = new THREE.Vector3().setFromMatrixPosition(m);
    const euler = new THREE.Euler().setFromRotationMatrix(m, 'ZYX');
    const o = this.origin;
    return {
      index: actor.index,
      t: actor.run.t[actor.index],
      x: position.x + o[0], y: position.y + o[1], z: position.z + o[2],
      phi: euler.x, theta: euler.y, psi: euler.z,
    };
  }

  /** Where the NED point (x, y, z) [m] is drawn on the canvas: {x, y} [px from top left]. */
  project(x, y, z) {
    this.ned.updateMatrixWorld(true);
    this.camera.updateMatrixWorld(true);
    const o = this.origin;
    const p = this.ned.localToWorld(new THREE.Vector3(x - o[0], y - o[1], z - o[2])).project(this.camera);
    const canvas = this.renderer.domElement;
    return { x: ((p.x + 1) / 2) * canvas.clientWidth, y: ((1 - p.y) / 2) * canvas.clientHeight };
  }

  render() {
    this.renderer.render(this.scene, this.camera);
    this.dirty = false;
  }
}
