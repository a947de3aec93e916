// The viewer's record-over-time functions (viewer/web/src/timeline.js), under Node's own test runner.
import assert from "node:assert/strict";
import { test } from "node:test";

import {
  activeTrajectory,
  buildTree,
  graspTime,
  interpolatePose,
  lastAtOrBefore,
  nodeStates,
  stateAt,
} from "../../viewer/web/src/timeline.js";

const items = [{ t: 0 }, { t: 0.1 }, { t: 0.1 }, { t: 0.3 }];

test("lastAtOrBefore: the last item at or before t, -1 before the first", () => {
  assert.equal(lastAtOrBefore(items, -0.01), -1);
  assert.equal(lastAtOrBefore(items, 0), 0);
  assert.equal(lastAtOrBefore(items, 0.1), 2);
  assert.equal(lastAtOrBefore(items, 0.29), 2);
  assert.equal(lastAtOrBefore(items, 5), 3);
  assert.equal(lastAtOrBefore([], 1), -1);
});

test("interpolatePose: positions linear, rotation on the short arc, normalised", () => {
  const a = [0, 0, 0, 0, 0, 0, 1];
  const b = [1, 2, 4, 0, 0, 1, 0]; // 180 degrees about z
  const mid = interpolatePose(a, b, 0.5);
  assert.deepEqual(mid.slice(0, 3), [0.5, 1, 2]);
  assert.ok(Math.abs(mid[5] - Math.SQRT1_2) < 1e-12 && Math.abs(mid[6] - Math.SQRT1_2) < 1e-12);
  // q and -q are the same rotation: the short way from a to -b is no rotation at all.
  const same = interpolatePose(a, [0, 0, 0, 0, 0, 0, -1], 0.5);
  assert.deepEqual(same.slice(3), [0, 0, 0, 1]);
});

const record = {
  samples: [
    { t: 0, links: [[0, 0, 0, 0, 0, 0, 1]], objects: { cup: [0, 0, 0, 0, 0, 0, 1] }, joints: [0], gripper: 0.04, held: "" },
    { t: 0.1, links: [[1, 0, 0, 0, 0, 0, 1]], objects: { cup: [0, 0, 1, 0, 0, 0, 1] }, joints: [1], gripper: 0.02, held: "cup" },
  ],
  events: [
    { t: 0, node: "demo/seq@3", state: "running", detail: "" },
    { t: 0, node: "demo/seq@3/pick@4", state: "running", detail: "" },
    { t: 0.05, node: "demo/seq@3/pick@4", state: "failure", detail: "no plan" },
    { t: 0.05, node: "demo/seq@3/place@5", state: "running", detail: "" },
  ],
  trajectories: [{ t: 0.02, duration: 0.03 }],
};

test("stateAt: between samples, interpolated; held from the earlier sample", () => {
  const s = stateAt(record, 0.025);
  assert.deepEqual(s.links[0].slice(0, 3), [0.25, 0, 0]);
  assert.deepEqual(s.objects.cup.slice(0, 3), [0, 0, 0.25]);
  assert.equal(s.joints[0], 0.25);
  assert.ok(Math.abs(s.gripper - 0.035) < 1e-12);
  assert.equal(s.held, "");
  assert.equal(stateAt(record, 7).held, "cup");
  assert.equal(graspTime(record), 0.1);
});

test("buildTree and nodeStates: nested by path in first-event order; idle before a node's first event", () => {
  const tree = buildTree(record.events);
  assert.equal(tree.length, 1);
  assert.equal(tree[0].name, "demo");
  assert.deepEqual(tree[0].children[0].children.map((n) => n.name), ["pick@4", "place@5"]);
  assert.deepEqual(Object.fromEntries(nodeStates(record.events, 0.01)), {
    "demo/seq@3": { state: "running", detail: "" },
    "demo/seq@3/pick@4": { state: "running", detail: "" },
  });
  assert.deepEqual(nodeStates(record.events, 0.05).get("demo/seq@3/pick@4"), { state: "failure", detail: "no plan" });
});

test("buildTree: the record's tree brings the nodes that never ran, in the tree's order", () => {
  const tree = buildTree(record.events, [
    { node: "demo", parent: "" },
    { node: "demo/seq@3", parent: "demo" },
    { node: "demo/seq@3/pick@4", parent: "demo/seq@3" },
    { node: "demo/seq@3/pick@4/move_arm#1", parent: "demo/seq@3/pick@4" },
    { node: "demo/seq@3/place@5", parent: "demo/seq@3" },
  ]);
  const seq = tree[0].children[0];
  assert.deepEqual(seq.children.map((n) => n.name), ["pick@4", "place@5"]);
  assert.deepEqual(seq.children[0].children.map((n) => n.path), ["demo/seq@3/pick@4/move_arm#1"]);
  assert.equal(nodeStates(record.events, 1).get("demo/seq@3/pick@4/move_arm#1"), undefined); // never ran: idle
});

test("activeTrajectory: the plan being executed, -1 outside", () => {
  assert.equal(activeTrajectory(record, 0.01), -1);
  assert.equal(activeTrajectory(record, 0.03), 0);
  assert.equal(activeTrajectory(record, 0.06), -1);
});
