// Reads the page's VIEW JSON into a model that the 3D view, the plots and the info panel share.
// Everything here is plain data and arithmetic (no DOM, no three.js), so it also runs under Node.

// ---- small vector / quaternion helpers (quaternions are [x, y, z, w]) ----

export function isNum(v) {
  return typeof v === 'number' && Number.isFinite(v);
}

function vec3(a) {
  return Array.isArray(a) && a.length >= 3 && isNum(a[0]) && isNum(a[1]) && isNum(a[2]) ? [a[0], a[1], a[2]] : null;
}

export function add(a, b) {
  return [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
}

export function sub(a, b) {
  return [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
}

export function scale(a, s) {
  return [a[0] * s, a[1] * s, a[2] * s];
}

export function norm(a) {
  return Math.hypot(a[0], a[1], a[2]);
}

export function normalize(a) {
  const n = norm(a);
  return n > 0 ? [a[0] / n, a[1] / n, a[2] / n] : [0, 0, 0];
}

export function quatRotate(q, v) {
  // v' = v + 2w (u x v) + 2 u x (u x v), u = (qx, qy, qz)
  const [x, y, z, w] = q;
  const tx = 2 * (y * v[2] - z * v[1]);
  const ty = 2 * (z * v[0] - x * v[2]);
  const tz = 2 * (x * v[1] - y * v[0]);
  return [v[0] + w * tx + (y * tz - z * ty), v[1] + w * ty + (z * tx - x * tz), v[2] + w * tz + (x * ty - y * tx)];
}

/** Rotation angle (degrees, 0..180) between two unit quaternions. */
export function quatAngleDeg(a, b) {
  const d = Math.abs(a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]);
  return (2 * Math.acos(Math.min(1, d)) * 180) / Math.PI;
}

/** A pose [x, y, z, qx, qy, qz, qw] as {p, q} with a unit quaternion, or null when malformed. */
export function toPose(a) {
  if (!Array.isArray(a) || a.length < 7 || !a.slice(0, 7).every(isNum)) return null;
  const n = Math.hypot(a[3], a[4], a[5], a[6]);
  if (!(n > 1e-12)) return null;
  return { p: [a[0], a[1], a[2]], q: [a[3] / n, a[4] / n, a[5] / n, a[6] / n] };
}

export const IDENTITY_POSE = { p: [0, 0, 0], q: [0, 0, 0, 1] };

export function transformPoint(pose, v) {
  return add(quatRotate(pose.q, v), pose.p);
}

export function transformVector(pose, v) {
  return quatRotate(pose.q, v);
}

// ---- meshes ----

/** {vertices: Float64Array (xyz), triangles: Uint32Array (ijk)} with out-of-range triangles dropped, or null. */
export function readMesh(m) {
  if (!m || !Array.isArray(m.vertices) || !Array.isArray(m.triangles)) return null;
  const nv = Math.floor(m.vertices.length / 3);
  if (nv === 0) return null;
  const vertices = new Float64Array(nv * 3);
  for (let i = 0; i < nv * 3; i++) {
    const v = m.vertices[i];
    vertices[i] = isNum(v) ? v : 0;
  }
  const tris = [];
  for (let t = 0; t + 2 < m.triangles.length; t += 3) {
    const i = m.triangles[t], j = m.triangles[t + 1], k = m.triangles[t + 2];
    if ([i, j, k].every((x) => Number.isInteger(x) && x >= 0 && x < nv)) tris.push(i, j, k);
  }
  return { vertices, triangles: Uint32Array.from(tris) };
}

function meshBox(mesh, pose, box) {
  const v = mesh.vertices;
  for (let i = 0; i < v.length; i += 3) box.addPoint(pose ? transformPoint(pose, [v[i], v[i + 1], v[i + 2]]) : [v[i], v[i + 1], v[i + 2]]);
  return box;
}

export class Box3 {
  constructor() {
    this.min = [Infinity, Infinity, Infinity];
    this.max = [-Infinity, -Infinity, -Infinity];
  }
  get empty() {
    return !(this.min[0] <= this.max[0] && this.min[1] <= this.max[1] && this.min[2] <= this.max[2]);
  }
  addPoint(p) {
    for (let i = 0; i < 3; i++) {
      if (p[i] < this.min[i]) this.min[i] = p[i];
      if (p[i] > this.max[i]) this.max[i] = p[i];
    }
    return this;
  }
  addBox(b) {
    if (!b.empty) {
      this.addPoint(b.min);
      this.addPoint(b.max);
    }
    return this;
  }
  corners() {
    const out = [];
    for (let i = 0; i < 8; i++) out.push([i & 1 ? this.max[0] : this.min[0], i & 2 ? this.max[1] : this.min[1], i & 4 ? this.max[2] : this.min[2]]);
    return out;
  }
  center() {
    return scale(add(this.min, this.max), 0.5);
  }
  size() {
    return sub(this.max, this.min);
  }
  diagonal() {
    return this.empty ? 0 : norm(this.size());
  }
  intersect(b) {
    const r = new Box3();
    for (let i = 0; i < 3; i++) {
      r.min[i] = Math.max(this.min[i], b.min[i]);
      r.max[i] = Math.min(this.max[i], b.max[i]);
    }
    return r;
  }
  expanded(m) {
    const r = new Box3();
    r.min = this.min.map((x) => x - m);
    r.max = this.max.map((x) => x + m);
    return r;
  }
}

// ---- the plan ----

function readContact(c) {
  if (!c || typeof c !== 'object') return null;
  const position = vec3(c.position);
  if (!position) return null;
  const n = vec3(c.normal);
  return {
    position,
    normal: n && norm(n) > 0 ? normalize(n) : null,
    surfacePoint: Number.isInteger(c.surface_point) ? c.surface_point : null,
    signedDistance: isNum(c.signed_distance) ? c.signed_distance : null,
  };
}

function contactChanged(a, b, tol) {
  if (!a || !b) return !a !== !b;
  if (a.surfacePoint !== null && b.surfacePoint !== null && a.surfacePoint !== b.surfacePoint) return true;
  return norm(sub(a.position, b.position)) > tol;
}

export function fmtNum(v, digits) {
  return isNum(v) ? Number(v.toPrecision(digits)).toString() : null;
}

// ---- the robot's visual geometry (plan.robot_visual) ----

const SHAPES = ['sphere', 'box', 'cylinder', 'capsule', 'ellipsoid'];

function colorText(c) {
  return typeof c === 'string' && /^#[0-9a-fA-F]{6}$/.test(c) ? c : '#8c96a0';
}

/** How far a part reaches from its frame's origin (for the camera's bounds). */
function partRadius(part, meshes) {
  const s = part.size;
  switch (part.shape) {
    case 'sphere': return s[0];
    case 'box': return 0.5 * norm(s);
    case 'cylinder': return Math.hypot(s[0], 0.5 * s[2]);
    case 'capsule': return s[0] + 0.5 * s[2];
    case 'ellipsoid': return Math.max(s[0], s[1], s[2]);
    default: {
      const m = meshes[part.mesh];
      let r = 0;
      if (m) for (let i = 0; i < m.vertices.length; i += 3) r = Math.max(r, Math.hypot(m.vertices[i], m.vertices[i + 1], m.vertices[i + 2]));
      return r;
    }
  }
}

/**
 * plan.robot_visual as {meshes: [mesh|null], parts: [{link, finger, shape|null, size, mesh, color, opacity,
 * radius}], states: per step an array of pose|null per part}, or null when the plan has none. Step 0 gives every
 * part drawn there; later steps [part, pose...] for parts that moved or appeared and [part] for parts removed.
 */
export function readRobotVisual(rv, stepCount) {
  if (!rv || typeof rv !== 'object' || !Array.isArray(rv.parts) || !Array.isArray(rv.steps)) return null;
  const meshes = (Array.isArray(rv.meshes) ? rv.meshes : []).map(readMesh);
  const parts = [];
  for (const p of rv.parts) {
    if (!p || typeof p !== 'object') continue;
    const shape = SHAPES.includes(p.shape) ? p.shape : null;
    const size = vec3(p.size) || [1, 1, 1];
    const mesh = Number.isInteger(p.mesh) && meshes[p.mesh] ? p.mesh : -1;
    const part = {
      link: typeof p.link === 'string' ? p.link : '',
      finger: Number.isInteger(p.finger) ? p.finger : -1,
      shape: mesh >= 0 ? null : shape || 'sphere',
      size,
      mesh,
      color: colorText(p.color),
      opacity: isNum(p.opacity) && p.opacity > 0 ? Math.min(1, p.opacity) : 1,
    };
    part.radius = partRadius(part, meshes);
    parts.push(part);
  }
  if (parts.length === 0) return null;
  const states = [];
  let current = new Array(parts.length).fill(null);
  for (let k = 0; k < stepCount; k++) {
    const changes = Array.isArray(rv.steps[k]) ? rv.steps[k] : [];
    if (changes.length) {
      current = current.slice();
      for (const c of changes) {
        if (!Array.isArray(c) || !Number.isInteger(c[0]) || c[0] < 0 || c[0] >= parts.length) continue;
        current[c[0]] = c.length >= 8 ? toPose(c.slice(1, 8)) : null;
      }
    }
    states.push(current);
  }
  return { meshes, parts, states };
}

/**
 * The model of a VIEW JSON:
 *   title, plan (raw), found, message (why there is nothing to play, or null), numFingers,
 *   object {mesh, centroid, size}, environment [{mesh, pose}], robot (readRobotVisual, or null), fingerRadius,
 *   start, goal,
 *   steps [{pose, time (s, or null), timestep, relocation, mode, env: [{position, normal, force}], fingers: [contact|null],
 *           fingerForces: [vec|null], active: [i], relocating: [i], lifted: [contact|null]}],
 *   series (per step arrays for the plots; series.time the seconds of each step when the plan is timed, else
 *   null), rewardHistory ({iteration, seconds, reward, best} arrays or null),
 *   maxForce, bounds (Box3 to frame the camera on), sceneSize.
 */
export function buildModel(view) {
  const v = view && typeof view === 'object' ? view : {};
  const plan = v.plan && typeof v.plan === 'object' ? v.plan : {};
  const scene = v.scene && typeof v.scene === 'object' ? v.scene : {};
  const rawSteps = Array.isArray(plan.steps) ? plan.steps.filter((s) => s && typeof s === 'object') : [];

  // Object geometry.
  const objectMesh = readMesh(scene.object);
  let centroid = [0, 0, 0];
  const objBox = new Box3();
  if (objectMesh) {
    const vv = objectMesh.vertices;
    const n = vv.length / 3;
    let sx = 0, sy = 0, sz = 0;
    for (let i = 0; i < vv.length; i += 3) {
      sx += vv[i];
      sy += vv[i + 1];
      sz += vv[i + 2];
    }
    centroid = [sx / n, sy / n, sz / n];
    meshBox(objectMesh, null, objBox);
  } else {
    // No mesh: size the object from the contact points on it.
    for (const s of rawSteps) {
      for (const c of [...(s.environment_contacts || []), ...(s.robot_contacts || [])]) {
        const p = c && vec3(c.position);
        if (p) objBox.addPoint(p);
      }
    }
  }
  let objectSize = objBox.empty ? 0 : Math.max(...objBox.size());
  if (!(objectSize > 0)) objectSize = 1;

  // Environment.
  const environment = [];
  for (const b of Array.isArray(scene.environment) ? scene.environment : []) {
    const mesh = readMesh(b);
    if (!mesh) continue;
    environment.push({ mesh, pose: toPose(b && b.pose) || IDENTITY_POSE });
  }

  // Fingers.
  let numFingers = Number.isInteger(plan.num_fingers) && plan.num_fingers > 0 ? plan.num_fingers : 0;
  for (const s of rawSteps) if (Array.isArray(s.robot_contacts)) numFingers = Math.max(numFingers, s.robot_contacts.length);

  const start = toPose(plan.start) || (rawSteps.length && toPose(rawSteps[0].object_pose)) || IDENTITY_POSE;
  const goal = toPose(plan.goal);

  // Steps.
  const tol = 1e-6 * objectSize;
  const steps = [];
  let prevPose = start;
  let prevFingers = new Array(numFingers).fill(null); // before step 0 no finger touches: step 0 places them
  let maxForce = 0;
  for (let k = 0; k < rawSteps.length; k++) {
    const s = rawSteps[k];
    const pose = toPose(s.object_pose) || prevPose;
    const envForces = Array.isArray(s.environment_forces) ? s.environment_forces : [];
    const env = [];
    (Array.isArray(s.environment_contacts) ? s.environment_contacts : []).forEach((c, i) => {
      const rc = readContact(c);
      if (!rc) return;
      const f = vec3(envForces[i]);
      env.push({ position: rc.position, normal: rc.normal, signedDistance: rc.signedDistance, force: f });
      if (f) maxForce = Math.max(maxForce, norm(f));
    });
    const rcs = Array.isArray(s.robot_contacts) ? s.robot_contacts : [];
    const fingers = [];
    for (let i = 0; i < numFingers; i++) fingers.push(readContact(rcs[i]));
    const active = [];
    fingers.forEach((c, i) => c && active.push(i));

    // Robot forces: the active fingers' point contacts in finger order, the same number of points per finger.
    const raw = (Array.isArray(s.robot_forces) ? s.robot_forces : []).map(vec3).filter(Boolean);
    const fingerForces = new Array(numFingers).fill(null);
    if (active.length > 0 && raw.length > 0) {
      const per = Math.max(1, Math.floor(raw.length / active.length));
      active.forEach((fi, j) => {
        const from = j * per;
        const to = j === active.length - 1 ? raw.length : Math.min(raw.length, from + per);
        if (from >= to) return;
        let f = [0, 0, 0];
        for (let m = from; m < to; m++) f = add(f, raw[m]);
        fingerForces[fi] = f;
        maxForce = Math.max(maxForce, norm(f));
      });
    }

    const relocation = s.relocation === true;
    const relocating = [];
    const lifted = new Array(numFingers).fill(null);
    if (relocation) {
      for (let i = 0; i < numFingers; i++) {
        if (contactChanged(prevFingers[i], fingers[i], tol)) {
          relocating.push(i);
          if (!fingers[i]) lifted[i] = prevFingers[i];
        }
      }
    }

    // The fingertips' travel (world frame) from the robot's relocation planner, where it has one.
    const relocationPaths = [];
    const rp = s.relocation_path;
    if (relocation && rp && rp.found === true && Array.isArray(rp.fingertips)) {
      for (const w of rp.fingertips) {
        const pts = (Array.isArray(w) ? w : []).map(vec3).filter(Boolean);
        if (pts.length >= 2) relocationPaths.push(pts);
      }
    }

    steps.push({
      index: k,
      time: isNum(s.time_s) ? s.time_s : null,
      pose,
      relocationPaths,
      timestep: Number.isInteger(s.timestep) ? s.timestep : null,
      relocation,
      mode: typeof s.environment_mode === 'string' ? s.environment_mode : '',
      env,
      fingers,
      fingerForces,
      active,
      relocating,
      lifted,
    });
    prevPose = pose;
    prevFingers = fingers;
  }

  // Per-step series for the plots: against time where a Level-3 optimizer timed every step (non-decreasing
  // seconds), else against the step index.
  const n = steps.length;
  const timed = n > 0 && steps.every((s, k) => s.time !== null && (k === 0 || s.time >= steps[k - 1].time));
  const series = {
    step: steps.map((s) => s.index),
    time: timed ? steps.map((s) => s.time) : null,
    x: steps.map((s) => s.pose.p[0]),
    y: steps.map((s) => s.pose.p[1]),
    z: steps.map((s) => s.pose.p[2]),
    angleFromStart: steps.map((s) => quatAngleDeg(start.q, s.pose.q)),
    angleToGoal: steps.map((s) => (goal ? quatAngleDeg(goal.q, s.pose.q) : null)),
    envContacts: steps.map((s) => s.env.length),
    fingersInContact: steps.map((s) => s.active.length),
    relocating: steps.map((s) => s.relocating.length),
    envForce: steps.map((s) => s.env.reduce((a, c) => a + (c.force ? norm(c.force) : 0), 0)),
    robotForce: steps.map((s) => s.fingerForces.reduce((a, f) => a + (f ? norm(f) : 0), 0)),
  };

  // The search's reward per Level-1 iteration: [iteration, seconds, reward, best_reward].
  let rewardHistory = null;
  const rh = plan.search && Array.isArray(plan.search.reward_history) ? plan.search.reward_history : [];
  const rows = rh.filter((r) => Array.isArray(r) && r.length >= 3 && isNum(r[0]) && isNum(r[2]));
  if (rows.length > 0) {
    rows.sort((a, b) => a[0] - b[0]);
    let best = -Infinity;
    rewardHistory = { iteration: [], seconds: [], reward: [], best: [] };
    for (const r of rows) {
      best = Math.max(best, r[2], isNum(r[3]) ? r[3] : -Infinity);
      rewardHistory.iteration.push(r[0]);
      rewardHistory.seconds.push(isNum(r[1]) ? r[1] : null);
      rewardHistory.reward.push(r[2]);
      rewardHistory.best.push(isNum(r[3]) ? r[3] : best);
    }
  }

  const robot = readRobotVisual(plan.robot_visual, steps.length);

  // What the camera frames: the object along its path (and at the start and goal), the fingers that touch it and
  // the solid parts of the robot that belong to them (or to no finger) within three object sizes of the path, over
  // every step; of the environment only
  // what is just around the path (a 200 x 200 plate, or a placeholder floor 1000 m below, would leave the object a
  // dot), and nothing of robots' faint context parts (workspaces, rails) or of fingers that never touch.
  const pathBox = new Box3();
  const objCorners = objBox.empty ? [[0, 0, 0]] : objBox.corners();
  const poses = [start, ...steps.map((s) => s.pose)];
  if (goal) poses.push(goal);
  for (const pose of poses) for (const c of objCorners) pathBox.addPoint(transformPoint(pose, c));
  const bounds = new Box3().addBox(pathBox);
  const touching = new Set();
  for (const s of steps) {
    s.fingers.forEach((c, i) => {
      if (!c) return;
      touching.add(i);
      bounds.addPoint(transformPoint(s.pose, c.position));
    });
  }
  if (robot) {
    // Within a few object sizes of the path: a large robot (an array of deltas, a long arm) is framed where it
    // works on the object.
    const near = pathBox.expanded(3 * objectSize);
    const robotBox = new Box3();
    robot.parts.forEach((part, p) => {
      if (part.opacity < 0.5 || (part.finger >= 0 && !touching.has(part.finger))) return;
      for (const state of robot.states) {
        const pose = state[p];
        if (!pose) continue;
        robotBox.addBox(new Box3().addPoint(pose.p).expanded(part.radius));
      }
    });
    bounds.addBox(robotBox.intersect(near));
  }
  const envBox = new Box3();
  for (const b of environment) meshBox(b.mesh, b.pose, envBox);
  bounds.addBox(envBox.intersect(pathBox.expanded(0.5 * objectSize)));
  const sceneSize = Math.max(bounds.diagonal(), objectSize);

  const fr = scene.finger_radius;
  const fingerRadius = isNum(fr) && fr > 0 ? fr : 0.02 * sceneSize;

  const found = plan.found === true;
  let message = null;
  if (!found) {
    const it = plan.search && isNum(plan.search.level1_iterations) ? ` after ${plan.search.level1_iterations} Level-1 iterations` : '';
    message = `No plan was found${it}. The view shows the start pose and the goal.`;
  } else if (n === 0) {
    message = 'The plan has no steps. The view shows the start pose and the goal.';
  }

  const summary = plan.summary && typeof plan.summary === 'object' ? plan.summary : {};
  const rewards = plan.rewards && typeof plan.rewards === 'object' ? plan.rewards : {};

  return {
    title: typeof v.title === 'string' && v.title ? v.title : typeof plan.task_file === 'string' ? plan.task_file.split(/[\\/]/).pop() : 'plan',
    plan,
    found,
    message,
    numFingers,
    object: { mesh: objectMesh, centroid, size: objectSize, box: objBox },
    environment,
    robot,
    fingerRadius,
    start,
    goal,
    steps,
    series,
    rewardHistory,
    maxForce,
    bounds,
    sceneSize,
    summary,
    rewards,
  };
}

/** The object centroid's world position at a pose. */
export function objectCenter(model, pose) {
  return transformPoint(pose, model.object.centroid);
}

/** Where finger i's sphere centre is in the world at a step (or null): object_pose * (position - normal * r). */
export function fingerCenter(model, pose, contact) {
  const local = contact.normal ? sub(contact.position, scale(contact.normal, model.fingerRadius)) : contact.position;
  return transformPoint(pose, local);
}
