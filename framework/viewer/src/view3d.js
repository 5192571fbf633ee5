// The 3D view: environment, object, goal ghost, path, the robot's links, fingertips, contacts and force arrows
// (three.js).
import {
  BoxGeometry,
  BufferGeometry,
  CapsuleGeometry,
  Color,
  ConeGeometry,
  CylinderGeometry,
  DirectionalLight,
  Float32BufferAttribute,
  Group,
  HemisphereLight,
  Line,
  LineBasicMaterial,
  LineSegments,
  Mesh,
  MeshBasicMaterial,
  MeshStandardMaterial,
  PerspectiveCamera,
  Quaternion,
  Scene,
  SphereGeometry,
  Vector3,
  WebGLRenderer,
  EdgesGeometry,
  AlwaysStencilFunc,
  NotEqualStencilFunc,
  ReplaceStencilOp,
  KeepStencilOp,
} from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { fingerCenter, norm, normalize, objectCenter, scale, sub, transformPoint, transformVector } from './plan.js';

export const COLORS = {
  background: '#f4f5f7',
  object: '#e07b39',
  objectEdges: '#8a4216',
  environment: '#9aa3ad',
  environmentEdges: '#6b7480',
  goal: '#2e9e4f',
  path: '#3d5a80',
  envContact: '#263238',
  envForce: '#00796b',
  relocating: '#e6194b',
  robot: '#4a6fa5',
  fingers: ['#1f77b4', '#9467bd', '#17becf', '#8c564b', '#7f7f7f', '#bcbd22', '#393b79', '#637939'],
};

export function fingerColor(i) {
  return COLORS.fingers[i % COLORS.fingers.length];
}

/** Non-indexed geometry with normals shared across edges flatter than the crease angle (boxes flat, cylinders smooth). */
function creasedGeometry(mesh, creaseDeg = 50) {
  const v = mesh.vertices;
  const t = mesh.triangles;
  const nt = t.length / 3;
  const nv = v.length / 3;
  const fn = new Float64Array(nt * 3); // area-weighted face normals
  const fu = new Float64Array(nt * 3); // unit face normals
  for (let f = 0; f < nt; f++) {
    const a = 3 * t[3 * f], b = 3 * t[3 * f + 1], c = 3 * t[3 * f + 2];
    const ux = v[b] - v[a], uy = v[b + 1] - v[a + 1], uz = v[b + 2] - v[a + 2];
    const wx = v[c] - v[a], wy = v[c + 1] - v[a + 1], wz = v[c + 2] - v[a + 2];
    const nx = uy * wz - uz * wy, ny = uz * wx - ux * wz, nz = ux * wy - uy * wx;
    const l = Math.hypot(nx, ny, nz);
    fn[3 * f] = nx;
    fn[3 * f + 1] = ny;
    fn[3 * f + 2] = nz;
    if (l > 0) {
      fu[3 * f] = nx / l;
      fu[3 * f + 1] = ny / l;
      fu[3 * f + 2] = nz / l;
    }
  }
  // vertex -> faces
  const count = new Uint32Array(nv + 1);
  for (let i = 0; i < t.length; i++) count[t[i] + 1]++;
  for (let i = 0; i < nv; i++) count[i + 1] += count[i];
  const fill = count.slice(0, nv);
  const faces = new Uint32Array(t.length);
  for (let i = 0; i < t.length; i++) faces[fill[t[i]]++] = (i / 3) | 0;
  const cosCrease = Math.cos((creaseDeg * Math.PI) / 180);
  const pos = new Float32Array(t.length * 3);
  const nor = new Float32Array(t.length * 3);
  for (let f = 0; f < nt; f++) {
    for (let corner = 0; corner < 3; corner++) {
      const vi = t[3 * f + corner];
      const o = 9 * f + 3 * corner;
      pos[o] = v[3 * vi];
      pos[o + 1] = v[3 * vi + 1];
      pos[o + 2] = v[3 * vi + 2];
      let sx = 0, sy = 0, sz = 0;
      for (let m = count[vi]; m < count[vi + 1]; m++) {
        const g = faces[m];
        if (fu[3 * f] * fu[3 * g] + fu[3 * f + 1] * fu[3 * g + 1] + fu[3 * f + 2] * fu[3 * g + 2] >= cosCrease) {
          sx += fn[3 * g];
          sy += fn[3 * g + 1];
          sz += fn[3 * g + 2];
        }
      }
      const l = Math.hypot(sx, sy, sz);
      if (l > 0) {
        nor[o] = sx / l;
        nor[o + 1] = sy / l;
        nor[o + 2] = sz / l;
      } else {
        nor[o + 2] = 1;
      }
    }
  }
  const g = new BufferGeometry();
  g.setAttribute('position', new Float32BufferAttribute(pos, 3));
  g.setAttribute('normal', new Float32BufferAttribute(nor, 3));
  g.computeBoundingSphere();
  return g;
}

function setPose(obj, pose) {
  obj.position.set(pose.p[0], pose.p[1], pose.p[2]);
  obj.quaternion.set(pose.q[0], pose.q[1], pose.q[2], pose.q[3]);
}

const UP = new Vector3(0, 1, 0);

/** An arrow of shaft + cone whose head tip is at `tip`, pointing along `dir`, `length` long. */
class Arrow {
  constructor(material, shaftGeometry, headGeometry, unit) {
    this.unit = unit;
    this.group = new Group();
    this.shaft = new Mesh(shaftGeometry, material);
    this.head = new Mesh(headGeometry, material);
    this.group.add(this.shaft, this.head);
    this.group.visible = false;
    this._q = new Quaternion();
    this._d = new Vector3();
  }
  set(tip, dir, length, material) {
    const u = this.unit;
    const headLen = Math.min(0.4 * length, 0.07 * u);
    const headRad = Math.max(headLen * 0.45, 0.004 * u);
    const shaftRad = Math.min(0.012 * u, headRad * 0.5);
    const shaftLen = Math.max(length - headLen, 0);
    const d = this._d.set(dir[0], dir[1], dir[2]);
    this.group.quaternion.copy(this._q.setFromUnitVectors(UP, d));
    this.group.position.set(tip[0] - dir[0] * length, tip[1] - dir[1] * length, tip[2] - dir[2] * length);
    this.shaft.scale.set(shaftRad, Math.max(shaftLen, 1e-9), shaftRad);
    this.shaft.visible = shaftLen > 0;
    this.head.position.set(0, shaftLen, 0);
    this.head.scale.set(headRad, headLen, headRad);
    if (material) {
      this.shaft.material = material;
      this.head.material = material;
    }
    this.group.visible = true;
  }
}

/**
 * Builds the 3D view inside `container`. Returns {setFrame(k), render(), resize(), resetCamera(),
 * objectScreenPosition(), ok, error}.
 */
export function createView3D(container, model) {
  const scene = new Scene();
  scene.background = new Color(COLORS.background);
  const camera = new PerspectiveCamera(40, 1, 0.01, 1000);
  camera.up.set(0, 0, 1);

  let renderer = null;
  let error = null;
  try {
    // Probe first: three.js logs console errors when it cannot get a context.
    const probe = document.createElement('canvas').getContext('webgl2');
    if (!probe) throw new Error('no WebGL 2 context');
    const lose = probe.getExtension('WEBGL_lose_context');
    if (lose) lose.loseContext();
    renderer = new WebGLRenderer({ antialias: true, preserveDrawingBuffer: true, stencil: true });
    renderer.setPixelRatio(window.devicePixelRatio || 1);
    renderer.domElement.className = 'dx-canvas';
    container.appendChild(renderer.domElement);
  } catch (e) {
    error = 'WebGL is not available in this browser, so the 3D view cannot be shown (' + (e && e.message ? e.message : e) + ').';
    const div = document.createElement('div');
    div.className = 'dx-view-error';
    div.textContent = error;
    container.appendChild(div);
  }

  // Lights: soft sky/ground fill and two directional lights, fixed in the world (z up).
  const hemi = new HemisphereLight(0xffffff, 0x9a9a9a, 1.7);
  hemi.position.set(0, 0, 1);
  const key = new DirectionalLight(0xffffff, 1.6);
  key.position.set(0.45, -1, 1.6);
  const fill = new DirectionalLight(0xffffff, 0.5);
  fill.position.set(-1, 0.8, 0.4);
  scene.add(hemi, key, fill);

  const u = model.object.size;

  // Environment.
  const envMat = new MeshStandardMaterial({ color: COLORS.environment, roughness: 0.9, metalness: 0, transparent: true, opacity: 0.45, depthWrite: false });
  const envEdgeMat = new LineBasicMaterial({ color: COLORS.environmentEdges, transparent: true, opacity: 0.8 });
  for (const b of model.environment) {
    const g = new Group();
    const geom = creasedGeometry(b.mesh);
    g.add(new Mesh(geom, envMat));
    g.add(new LineSegments(new EdgesGeometry(geom, 60), envEdgeMat));
    setPose(g, b.pose);
    scene.add(g);
  }

  // Drawing order (all in three's transparent pass, by renderOrder): the translucent environment (0), then the object
  // (1, opaque but drawn after the environment, so it shows in its own colour through bodies in front of it; their
  // edges still cross it), then the object's edges, the goal ghost, the path and the fingertips (2), then contacts
  // and arrows (3). The object marks its pixels in the stencil buffer, and the goal ghost and the path (references,
  // not bodies) are not drawn over them.
  const MARK = { stencilWrite: true, stencilRef: 1, stencilFunc: AlwaysStencilFunc, stencilZPass: ReplaceStencilOp };
  const UNMARKED = { stencilWrite: true, stencilRef: 1, stencilFunc: NotEqualStencilFunc, stencilFail: KeepStencilOp, stencilZFail: KeepStencilOp, stencilZPass: KeepStencilOp };

  // Object and goal ghost.
  const objectGroup = new Group();
  let objectMesh = null;
  if (model.object.mesh) {
    const geom = creasedGeometry(model.object.mesh);
    const edges = new EdgesGeometry(geom, 60);
    objectMesh = new Mesh(
      geom,
      new MeshStandardMaterial({ color: COLORS.object, roughness: 0.7, metalness: 0, transparent: true, opacity: 1, polygonOffset: true, polygonOffsetFactor: 1, polygonOffsetUnits: 1, ...MARK }),
    );
    objectMesh.renderOrder = 1;
    const objectEdges = new LineSegments(edges, new LineBasicMaterial({ color: COLORS.objectEdges, transparent: true }));
    objectEdges.renderOrder = 2;
    objectGroup.add(objectMesh, objectEdges);
    if (model.goal) {
      const ghost = new Group();
      ghost.add(
        new Mesh(
          geom,
          new MeshBasicMaterial({ color: COLORS.goal, transparent: true, opacity: 0.18, depthWrite: false, polygonOffset: true, polygonOffsetFactor: 4, polygonOffsetUnits: 4, ...UNMARKED }),
        ),
      );
      ghost.add(new LineSegments(edges, new LineBasicMaterial({ color: COLORS.goal, transparent: true, opacity: 0.9, ...UNMARKED })));
      for (const c of ghost.children) c.renderOrder = 2;
      setPose(ghost, model.goal);
      scene.add(ghost);
    }
  }
  scene.add(objectGroup);

  // The object's path (its centroid over the steps).
  if (model.steps.length > 1) {
    const pts = [];
    for (const s of model.steps) pts.push(...objectCenter(model, s.pose));
    const g = new BufferGeometry();
    g.setAttribute('position', new Float32BufferAttribute(pts, 3));
    const path = new Line(g, new LineBasicMaterial({ color: COLORS.path, transparent: true, ...UNMARKED }));
    path.renderOrder = 2;
    scene.add(path);
  }

  // The robot's links (plan.robot_visual): one three.js mesh per part, moved per step. Shared unit geometries are
  // scaled per part (a cylinder and a capsule along their local z, as in dexplan), capsules are built per size
  // (their caps must stay round). Solid parts are opaque; faint ones (workspaces, rails) are drawn with the
  // translucent environment and write no depth.
  const robotMeshes = [];
  const robotGroup = new Group();
  if (model.robot) {
    const unit = {
      sphere: new SphereGeometry(1, 24, 12),
      box: new BoxGeometry(1, 1, 1),
      cylinder: new CylinderGeometry(1, 1, 1, 24).rotateX(Math.PI / 2),
    };
    const meshGeoms = model.robot.meshes.map((m) => (m ? creasedGeometry(m) : null));
    const capsules = new Map();
    const materials = new Map();
    const material = (color, opacity) => {
      const key = color + '/' + opacity;
      if (!materials.has(key)) {
        const faint = opacity < 1;
        materials.set(key, new MeshStandardMaterial({ color, roughness: 0.55, metalness: 0.1, transparent: faint, opacity, depthWrite: !faint }));
      }
      return materials.get(key);
    };
    // Parts of fingers that never touch the object (most robots of a large delta array) are drawn faded, so that
    // the ones at work and the object stand out.
    const touching = new Set();
    for (const st of model.steps) st.active.forEach((i) => touching.add(i));
    for (const part of model.robot.parts) {
      let geom = null;
      const idle = part.finger >= 0 && !touching.has(part.finger);
      const opacity = idle ? Math.min(part.opacity, 0.3 * part.opacity + 0.05) : part.opacity;
      const m = new Mesh(undefined, material(part.color, Number(opacity.toFixed(3))));
      const s = part.size;
      if (part.mesh >= 0) {
        geom = meshGeoms[part.mesh];
      } else if (part.shape === 'capsule') {
        const key = s[0] + '/' + s[2];
        if (!capsules.has(key)) capsules.set(key, new CapsuleGeometry(s[0], s[2], 6, 16).rotateX(Math.PI / 2));
        geom = capsules.get(key);
      } else if (part.shape === 'box') {
        geom = unit.box;
        m.scale.set(s[0], s[1], s[2]);
      } else if (part.shape === 'cylinder') {
        geom = unit.cylinder;
        m.scale.set(s[0], s[1], s[2]);
      } else if (part.shape === 'ellipsoid') {
        geom = unit.sphere;
        m.scale.set(s[0], s[1], s[2]);
      } else {
        geom = unit.sphere;
        m.scale.setScalar(s[0]);
      }
      if (!geom) geom = unit.sphere;
      m.geometry = geom;
      m.visible = false;
      m.renderOrder = opacity < 1 ? 0 : 1;
      robotMeshes.push(m);
      robotGroup.add(m);
    }
  }
  scene.add(robotGroup);

  // Fingertips.
  const sphereGeom = new SphereGeometry(1, 32, 16);
  const fingerMats = [];
  const fingers = [];
  for (let i = 0; i < model.numFingers; i++) {
    fingerMats.push(new MeshStandardMaterial({ color: fingerColor(i), roughness: 0.5, metalness: 0, transparent: true, opacity: 0.55, depthWrite: false }));
    const m = new Mesh(sphereGeom, fingerMats[i]);
    m.scale.setScalar(model.fingerRadius);
    m.visible = false;
    m.renderOrder = 2;
    fingers.push(m);
    scene.add(m);
  }
  const relocMat = new MeshStandardMaterial({ color: COLORS.relocating, emissive: COLORS.relocating, emissiveIntensity: 0.35, roughness: 0.5, transparent: true, opacity: 0.8, depthWrite: false });
  const liftedMat = new MeshStandardMaterial({ color: COLORS.relocating, roughness: 0.5, transparent: true, opacity: 0.3, depthWrite: false });

  // Environment contacts: dots and short lines along the normal (drawn out of the object).
  const maxEnv = model.steps.reduce((m, s) => Math.max(m, s.env.length), 0);
  const dotGeom = new SphereGeometry(1, 12, 8);
  // Contacts and arrows are drawn after the translucent environment and fingertips (which write no depth), so they
  // show through those, while the opaque object still hides what is behind it.
  const OVERLAY = 3;
  const dotMat = new MeshBasicMaterial({ color: COLORS.envContact, transparent: true });
  const dots = [];
  for (let i = 0; i < maxEnv; i++) {
    const d = new Mesh(dotGeom, dotMat);
    d.scale.setScalar(0.05 * u);
    d.visible = false;
    d.renderOrder = OVERLAY;
    dots.push(d);
    scene.add(d);
  }
  const normalGeom = new BufferGeometry();
  const normalPos = new Float32Array(Math.max(1, maxEnv) * 6);
  normalGeom.setAttribute('position', new Float32BufferAttribute(normalPos, 3));
  const normalLines = new LineSegments(normalGeom, new LineBasicMaterial({ color: COLORS.envContact, transparent: true }));
  normalLines.renderOrder = OVERLAY;
  normalLines.frustumCulled = false;
  normalGeom.setDrawRange(0, 0);
  scene.add(normalLines);

  // Relocation paths: the fingertips' travel between contacts at a relocation step (robots with a planner).
  const maxTravel = model.steps.reduce((m, s) => Math.max(m, s.relocationPaths.reduce((n, w) => n + w.length - 1, 0)), 0);
  const travelGeom = new BufferGeometry();
  const travelPos = new Float32Array(Math.max(1, maxTravel) * 6);
  travelGeom.setAttribute('position', new Float32BufferAttribute(travelPos, 3));
  const travelLines = new LineSegments(travelGeom, new LineBasicMaterial({ color: COLORS.relocating, transparent: true }));
  travelLines.renderOrder = OVERLAY;
  travelLines.frustumCulled = false;
  travelGeom.setDrawRange(0, 0);
  scene.add(travelLines);

  // Force arrows: one factor for all, the largest force in the plan drawn 25% of the object's size.
  const baseForceScale = model.maxForce > 0 ? (0.25 * u) / model.maxForce : 0;
  let forceScale = baseForceScale;
  const shaftGeom = new CylinderGeometry(1, 1, 1, 10);
  shaftGeom.translate(0, 0.5, 0);
  const headGeom = new ConeGeometry(1, 1, 16);
  headGeom.translate(0, 0.5, 0);
  const envForceMat = new MeshStandardMaterial({ color: COLORS.envForce, roughness: 0.6, transparent: true });
  const robotForceMats = fingerMats.map((m, i) => new MeshStandardMaterial({ color: new Color(fingerColor(i)).multiplyScalar(0.75), roughness: 0.6, transparent: true }));
  const arrows = [];
  function arrow(k) {
    while (arrows.length <= k) {
      const a = new Arrow(envForceMat, shaftGeom, headGeom, u);
      a.shaft.renderOrder = OVERLAY;
      a.head.renderOrder = OVERLAY;
      arrows.push(a);
      scene.add(a.group);
    }
    return arrows[k];
  }

  let frame = 0;
  function currentPose() {
    return model.steps.length ? model.steps[frame].pose : model.start;
  }

  function setFrame(k) {
    frame = k;
    const step = model.steps[k];
    setPose(objectGroup, currentPose());
    const state = model.robot && model.robot.states.length ? model.robot.states[Math.min(k, model.robot.states.length - 1)] : null;
    for (let p = 0; p < robotMeshes.length; p++) {
      const pose = state ? state[p] : null;
      robotMeshes[p].visible = !!pose;
      if (pose) setPose(robotMeshes[p], pose);
    }
    let na = 0;
    const drawForce = (pose, at, f, mat) => {
      if (!f || forceScale <= 0) return;
      const mag = norm(f);
      if (!(mag > 1e-9 * model.maxForce)) return;
      const dir = normalize(transformVector(pose, f));
      // The arrow ends at the contact point, pushing on the object.
      arrow(na++).set(transformPoint(pose, at), dir, mag * forceScale, mat);
    };
    for (let i = 0; i < fingers.length; i++) {
      const m = fingers[i];
      m.visible = false;
      if (!step) continue;
      const c = step.fingers[i];
      const relocating = step.relocating.includes(i);
      if (c) {
        m.position.fromArray(fingerCenter(model, step.pose, c));
        m.material = relocating ? relocMat : fingerMats[i];
        m.visible = true;
        drawForce(step.pose, c.position, step.fingerForces[i], robotForceMats[i]);
      } else if (relocating && step.lifted[i]) {
        m.position.fromArray(fingerCenter(model, step.pose, step.lifted[i]));
        m.material = liftedMat;
        m.visible = true;
      }
    }
    const env = step ? step.env : [];
    for (let i = 0; i < dots.length; i++) {
      const c = env[i];
      dots[i].visible = !!c;
      if (!c) continue;
      const p = transformPoint(step.pose, c.position);
      dots[i].position.fromArray(p);
      if (c.normal) {
        const q = transformPoint(step.pose, sub(c.position, scale(c.normal, 0.18 * u)));
        normalPos.set(p, 6 * i);
        normalPos.set(q, 6 * i + 3);
      } else {
        normalPos.fill(0, 6 * i, 6 * i + 6);
      }
      drawForce(step.pose, c.position, c.force, envForceMat);
    }
    let segments = 0;
    for (const w of step ? step.relocationPaths : []) {
      for (let j = 0; j + 1 < w.length; j++, segments++) {
        travelPos.set(w[j], 6 * segments);
        travelPos.set(w[j + 1], 6 * segments + 3);
      }
    }
    travelGeom.setDrawRange(0, 2 * segments);
    travelGeom.attributes.position.needsUpdate = true;
    normalGeom.setDrawRange(0, 2 * env.length);
    normalGeom.attributes.position.needsUpdate = true;
    for (let i = na; i < arrows.length; i++) arrows[i].group.visible = false;
  }

  // Camera: look at the whole scene from the front-right, above, so that every corner of the bounds is in view.
  const viewDir = new Vector3(Math.sin(0.6) * Math.cos(0.5), -Math.cos(0.6) * Math.cos(0.5), Math.sin(0.5)).normalize();
  let controls = null;
  function resetCamera() {
    const b = model.bounds;
    const center = new Vector3().fromArray(b.empty ? [0, 0, 0] : b.center());
    const back = viewDir.clone();
    const right = new Vector3().crossVectors(camera.up, back).normalize();
    const up = new Vector3().crossVectors(back, right);
    const tv = Math.tan(((camera.fov / 2) * Math.PI) / 180);
    const th = tv * camera.aspect;
    let dist = 0;
    const corners = b.empty ? [[0, 0, 0]] : b.corners();
    for (const c of corners) {
      const r = new Vector3().fromArray(c).sub(center);
      const x = Math.abs(r.dot(right)), y = Math.abs(r.dot(up)), z = r.dot(back);
      dist = Math.max(dist, z + x / th, z + y / tv);
    }
    dist = Math.max(dist * 1.08, u * 1.5);
    const size = model.sceneSize;
    camera.near = Math.max(dist, size) * 1e-3;
    camera.far = (dist + size) * 20;
    camera.position.copy(center).addScaledVector(back, dist);
    camera.lookAt(center);
    camera.updateProjectionMatrix();
    if (controls) {
      controls.target.copy(center);
      controls.update();
    }
  }

  let width = 0, height = 0;
  function resize() {
    const w = Math.max(1, container.clientWidth || 800);
    const h = Math.max(1, container.clientHeight || 600);
    if (w === width && h === height) return false;
    width = w;
    height = h;
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
    if (renderer) renderer.setSize(w, h);
    return true;
  }

  function render() {
    if (renderer) renderer.render(scene, camera);
  }

  resize();
  resetCamera();
  if (renderer) {
    controls = new OrbitControls(camera, renderer.domElement);
    controls.target.fromArray(model.bounds.empty ? [0, 0, 0] : model.bounds.center());
    controls.update();
    controls.addEventListener('change', render);
  }

  const tmp = new Vector3();
  function objectScreenPosition() {
    tmp.fromArray(objectCenter(model, currentPose())).project(camera);
    const rect = (renderer ? renderer.domElement : container).getBoundingClientRect();
    return {
      x: rect.left + window.scrollX + ((tmp.x + 1) / 2) * rect.width,
      y: rect.top + window.scrollY + ((1 - tmp.y) / 2) * rect.height,
    };
  }

  function toScreen(p) {
    tmp.fromArray(p).project(camera);
    const rect = (renderer ? renderer.domElement : container).getBoundingClientRect();
    return {
      x: rect.left + window.scrollX + ((tmp.x + 1) / 2) * rect.width,
      y: rect.top + window.scrollY + ((1 - tmp.y) / 2) * rect.height,
      inFront: tmp.z > -1 && tmp.z < 1,
    };
  }

  /** The screen rectangle of the object's bounding box at the current step, and the canvas's size (page pixels). */
  function objectScreenBox() {
    const corners = model.object.box.empty ? [model.object.centroid] : model.object.box.corners();
    let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
    for (const c of corners) {
      const q = toScreen(transformPoint(currentPose(), c));
      x0 = Math.min(x0, q.x);
      y0 = Math.min(y0, q.y);
      x1 = Math.max(x1, q.x);
      y1 = Math.max(y1, q.y);
    }
    const rect = (renderer ? renderer.domElement : container).getBoundingClientRect();
    return { x0, y0, x1, y1, width: rect.width, height: rect.height };
  }

  /** The robot's parts drawn at the current step: {link, finger, color, opacity, x, y} of each one's centre on screen. */
  function robotScreenParts() {
    const out = [];
    if (!model.robot) return out;
    model.robot.parts.forEach((part, p) => {
      const m = robotMeshes[p];
      if (!m.visible) return;
      const q = toScreen([m.position.x, m.position.y, m.position.z]);
      out.push({ link: part.link, finger: part.finger, color: part.color, opacity: part.opacity, x: q.x, y: q.y, inFront: q.inFront });
    });
    return out;
  }

  function setRobotVisible(visible) {
    robotGroup.visible = !!visible;
  }

  /** Arrow lengths times `m` (1: the largest force in the plan is 25% of the object's size). */
  function setForceMultiplier(m) {
    forceScale = baseForceScale * m;
    setFrame(frame);
  }

  return {
    setFrame,
    render,
    resize,
    resetCamera,
    setForceMultiplier,
    objectScreenPosition,
    objectScreenBox,
    robotScreenParts,
    setRobotVisible,
    ok: !!renderer,
    error,
    hasObject: !!objectMesh,
  };
}
