// The record over time: which sample pair brackets a time, the poses between them, and the state of every
// behaviour-tree node at a time. Pure functions over the record (docs/record-format.md), no three.js, no DOM.

/** Index of the last element of `items` whose `t` is <= `t` (-1 if none); `items` sorted by t. */
export function lastAtOrBefore(items, t) {
  let lo = 0;
  let hi = items.length - 1;
  let found = -1;
  while (lo <= hi) {
    const mid = (lo + hi) >> 1;
    if (items[mid].t <= t + 1e-9) {
      found = mid;
      lo = mid + 1;
    } else {
      hi = mid - 1;
    }
  }
  return found;
}

function lerp(a, b, u) {
  return a + (b - a) * u;
}

/** Pose [x y z qx qy qz qw] between two poses (position lerp, quaternion nlerp on the short arc). */
export function interpolatePose(a, b, u) {
  const dot = a[3] * b[3] + a[4] * b[4] + a[5] * b[5] + a[6] * b[6];
  const s = dot < 0 ? -1 : 1;
  const q = [3, 4, 5, 6].map((i) => lerp(a[i], s * b[i], u));
  const n = Math.hypot(q[0], q[1], q[2], q[3]) || 1;
  return [lerp(a[0], b[0], u), lerp(a[1], b[1], u), lerp(a[2], b[2], u), q[0] / n, q[1] / n, q[2] / n, q[3] / n];
}

/** The arm's links, the objects and the gripper at time t, interpolated between the two samples around it. */
export function stateAt(record, t) {
  const samples = record.samples;
  if (samples.length === 0) return null;
  const i = Math.max(0, lastAtOrBefore(samples, t));
  const a = samples[i];
  const b = samples[Math.min(i + 1, samples.length - 1)];
  const u = b.t > a.t ? Math.min(1, Math.max(0, (t - a.t) / (b.t - a.t))) : 0;
  const objects = {};
  for (const id of Object.keys(a.objects)) objects[id] = interpolatePose(a.objects[id], (b.objects[id] || a.objects[id]), u);
  return {
    t,
    links: a.links.map((p, k) => interpolatePose(p, b.links[k] || p, u)),
    objects,
    joints: a.joints.map((q, k) => lerp(q, b.joints[k], u)),
    gripper: lerp(a.gripper, b.gripper, u),
    held: a.held,
  };
}

/** The record's duration: its last sample or event. */
export function duration(record) {
  const last = (xs) => (xs.length ? xs[xs.length - 1].t : 0);
  return Math.max(last(record.samples), last(record.events));
}

/** The first time an object is held: the moment of the grasp (null if nothing was grasped). */
export function graspTime(record) {
  const s = record.samples.find((x) => x.held);
  return s ? s.t : null;
}

/**
 * The behaviour tree as the record names it: node paths from the task
 * ("demo/sequence_star@3/pick@4/sequence_star#0/move_arm#2"), nested by their '/' segments: the record's
 * `tree` (every node, also those that never ran) in its order, then any node only the events name.
 */
export function buildTree(events, tree = []) {
  const root = { name: "", path: "", children: [], byName: new Map() };
  for (const e of [...tree, ...events]) {
    let node = root;
    let path = "";
    for (const segment of e.node.split("/")) {
      path = path ? `${path}/${segment}` : segment;
      if (!node.byName.has(segment)) {
        const child = { name: segment, path, children: [], byName: new Map() };
        node.byName.set(segment, child);
        node.children.push(child);
      }
      node = node.byName.get(segment);
    }
  }
  return root.children;
}

/** Each node's state at time t: its last event at or before t ("idle" before its first). */
export function nodeStates(events, t) {
  const states = new Map();
  for (const e of events) {
    if (e.t > t + 1e-9) break;
    states.set(e.node, { state: e.state, detail: e.detail });
  }
  return states;
}

/** The trajectory being executed at time t (index), or -1. */
export function activeTrajectory(record, t) {
  return record.trajectories.findIndex((p) => t >= p.t - 1e-9 && t <= p.t + p.duration + 1e-9);
}
