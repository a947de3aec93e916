// The replay page in a real browser: opens the demo's page in headless Chromium with no network, switches to
// the gripper camera, scrubs the time slider to the grasp with the mouse and the arrow keys, takes a
// screenshot, and checks from the page's state and from the screenshot's pixels that the cup is between the
// fingers. Exit 0 pass, 1 fail, 77 skipped (no Chromium here).
//   node viewer_grasp.mjs PAGE.html SCREENSHOT.png
import { writeFileSync } from "node:fs";
import { resolve } from "node:path";
import { pathToFileURL } from "node:url";

import { decodePng } from "./png.mjs";
import { headlessChromium } from "./webdriver.mjs";

const [page, screenshotPath] = process.argv.slice(2);

const failures = [];
function check(ok, what) {
  console.log(`${ok ? "ok  " : "FAIL"} ${what}`);
  if (!ok) failures.push(what);
}

// Colours of the viewer's materials (viewer/web/src/scene.js), lit: judged by which channel dominates.
function kind([r, g, b]) {
  if (r > 70 && r > 2 * g && r > 2 * b) return "cup";
  if (b > 60 && b > 2 * r && b > 1.5 * g) return "finger";
  return "other";
}

const browser = await headlessChromium();
try {
  await browser.open(pathToFileURL(resolve(page)).href);
  const ready = await browser.waitFor("return document.body && document.body.dataset.ready");
  if (ready !== "true") throw new Error(`the page failed: ${await browser.eval("return document.getElementById('error').textContent")}`);
  const fetched = await browser.eval("return performance.getEntriesByType('resource').map((e) => e.name)");
  check(fetched.length === 0, `the page loads nothing besides itself (fetched: ${JSON.stringify(fetched)})`);

  await browser.click("#view-gripper");
  const { grasp, total, box } = await browser.eval(`
    const box = document.getElementById("scrub").getBoundingClientRect();
    return { grasp: ezsViewer.graspTime, total: ezsViewer.duration,
             box: { left: box.left, top: box.top, width: box.width, height: box.height } };`);
  check(grasp !== null, `the record has a grasp (at ${grasp} s of ${total} s)`);
  // Click the slider where the grasp is (the thumb travels the track minus its own width), then step with the
  // arrow keys (0.02 s each) onto the grasp sample.
  const thumb = 16;
  await browser.clickAt(box.left + thumb / 2 + ((box.width - thumb) * grasp) / total, box.top + box.height / 2);
  for (let i = 0; i < 100; i++) {
    const t = await browser.eval("return ezsViewer.time()");
    if (Math.abs(t - grasp) < 0.011) break;
    await browser.keys("#scrub", t < grasp ? "\uE014" : "\uE012"); // ArrowRight / ArrowLeft
  }
  const probe = await browser.eval("return ezsViewer.probe()");
  const tree = await browser.eval("return ezsViewer.treeStates()");
  check(Math.abs(probe.t - grasp) < 0.011, `scrubbed to the grasp: t = ${probe.t.toFixed(2)} s`);
  check(probe.view === "gripper", "the camera is the gripper close-up");
  check(probe.held !== "" && probe.held === probe.object.id, `the cup is held: ${probe.held}`);
  const closing = Object.entries(tree).find(([path]) => /pick@\d+\/sequence_star#0\/gripper_close#\d+$/.test(path));
  check(closing && closing[1] !== "idle", `the tree shows pick's gripper_close as ${closing && closing[1]}`);

  // The page's state: the line through the two finger pads passes through the (upright) cup's body, between
  // the pads, and the pads are as far apart as the cup is wide plus the pads' thickness.
  const shape = probe.object.shape;
  const [a, b] = probe.fingers.map((f) => f.world);
  const c = probe.object.world;
  const sub = (p, q) => p.map((v, i) => v - q[i]);
  const dot = (p, q) => p.reduce((s, v, i) => s + v * q[i], 0);
  const axis = sub(b, a);
  const s = dot(sub(c, a), axis) / dot(axis, axis);
  const foot = sub(a.map((v, i) => v + s * axis[i]), c);
  const across = Math.hypot(foot[0], foot[1]);
  const gap = Math.hypot(...axis);
  check(s > 0.25 && s < 0.75, `the cup's axis lies between the pads (at ${s.toFixed(2)} of the way from one to the other)`);
  check(across < shape.radius && Math.abs(foot[2]) < shape.length / 2,
        `the pads' line crosses the cup ${(across * 1000).toFixed(1)} mm from its axis (radius ${shape.radius * 1000} mm), ` +
          `${(foot[2] * 1000).toFixed(1)} mm from its centre height (half length ${shape.length * 500} mm)`);
  check(gap < 2 * shape.radius + 0.015, `the pads' centres are ${(gap * 1000).toFixed(1)} mm apart, closed on a ${shape.radius * 2000} mm cup`);

  // The pixels: cup colour at the cup, finger colour at both pads, and finger, cup, finger in that order along
  // the line from one pad to the other.
  const png = await browser.screenshot();
  writeFileSync(screenshotPath, png);
  const image = decodePng(png);
  const [pa, pb] = probe.fingers.map((f) => f.page);
  const pc = probe.object.page;
  check(kind(image.at(pc[0], pc[1])) === "cup", `cup colour at the cup's centre on screen ${JSON.stringify(image.at(pc[0], pc[1]))}`);
  for (const [i, p] of [pa, pb].entries())
    check(kind(image.at(p[0], p[1])) === "finger", `finger colour at pad ${i + 1} on screen ${JSON.stringify(image.at(p[0], p[1]))}`);
  const padToPad = (shot, p, q) => {
    const runs = [];
    const steps = Math.ceil(Math.hypot(q[0] - p[0], q[1] - p[1]));
    for (let k = -5; k <= steps + 5; k++) {
      const x = p[0] + ((q[0] - p[0]) * k) / steps;
      const y = p[1] + ((q[1] - p[1]) * k) / steps;
      if (x < 0 || y < 0 || x >= shot.width || y >= shot.height) continue;
      const here = kind(shot.at(x, y));
      if (here !== "other" && runs[runs.length - 1] !== here) runs.push(here);
    }
    return { runs: runs.join(","), steps };
  };
  const grasped = padToPad(image, pa, pb);
  check(grasped.runs === "finger,cup,finger", `pad to pad on screen: ${grasped.runs} (${grasped.steps} px)`);

  // The control: before the pick (t = 0, the Home key), the same checks must see no cup between the pads.
  await browser.keys("#scrub", "\uE011"); // Home
  const before = await browser.eval("return ezsViewer.probe()");
  const startShot = decodePng(await browser.screenshot());
  const empty = padToPad(startShot, before.fingers[0].page, before.fingers[1].page);
  check(before.t === 0 && !empty.runs.includes("cup"), `control: at t = ${before.t} s pad to pad shows ${empty.runs || "no finger or cup"}`);
} catch (e) {
  failures.push(e.message);
  console.log(`FAIL ${e.message}`);
} finally {
  await browser.quit();
}
console.log(failures.length ? `${failures.length} check(s) failed` : `viewer: the cup is between the fingers; screenshot ${screenshotPath}`);
process.exit(failures.length ? 1 : 0);
