// The replay page draws a real arm's collision meshes: opens the page of a run on the UR5 (../shared/robots) in
// headless Chromium, checks from the page's state that every mesh shape of the record is drawn with the record's
// triangles, and from the screenshot's pixels that each link mesh in view covers its own centre on screen.
// Exit 0 pass, 1 fail, 77 skipped (no Chromium here).
//   node viewer_meshes.mjs PAGE.html RECORD.json SCREENSHOT.png
import { readFileSync, writeFileSync } from "node:fs";
import { resolve } from "node:path";
import { pathToFileURL } from "node:url";

import { decodePng } from "./png.mjs";
import { headlessChromium } from "./webdriver.mjs";

const [page, recordPath, screenshotPath] = process.argv.slice(2);

const failures = [];
function check(ok, what) {
  console.log(`${ok ? "ok  " : "FAIL"} ${what}`);
  if (!ok) failures.push(what);
}

// The page's background (viewer/web/src/scene.js): a pixel far from it in some channel shows something drawn.
const background = [0xf4, 0xf6, 0xf8];
const drawn = (rgb) => rgb.some((v, i) => Math.abs(v - background[i]) > 24);

const record = JSON.parse(readFileSync(recordPath, "utf8"));
const expected = [];
for (const link of record.scene.links)
  for (const shape of link.shapes)
    if (shape.type === "mesh") expected.push({ link: link.name, triangles: record.scene.meshes[shape.mesh].triangles.length / 3 });

const browser = await headlessChromium();
try {
  await browser.open(pathToFileURL(resolve(page)).href);
  const ready = await browser.waitFor("return document.body && document.body.dataset.ready");
  if (ready !== "true") throw new Error(`the page failed: ${await browser.eval("return document.getElementById('error').textContent")}`);
  check(expected.length >= 7, `the record has ${expected.length} link meshes`);
  const meshes = await browser.eval("return ezsViewer.meshes()");
  check(meshes.length === expected.length, `the page draws ${meshes.length} of them`);
  for (const [i, e] of expected.entries()) {
    const m = meshes[i] || {};
    check(m.link === e.link && m.triangles === e.triangles, `${e.link}: ${m.triangles} triangles drawn, ${e.triangles} in the record`);
  }
  const png = await browser.screenshot();
  writeFileSync(screenshotPath, png);
  const image = decodePng(png);
  const box = await browser.eval(`const b = document.getElementById("view").getBoundingClientRect();
    return { left: b.left, top: b.top, width: b.width, height: b.height };`);
  check(!drawn(image.at(box.left + 2, box.top + 2)), `control: the view's corner is background ${JSON.stringify(image.at(box.left + 2, box.top + 2))}`);
  const inView = meshes.filter((m) => m.visible && m.page[0] > box.left && m.page[0] < box.left + box.width &&
                                      m.page[1] > box.top && m.page[1] < box.top + box.height);
  check(inView.length >= 5, `${inView.length} link meshes in the overview`);
  for (const m of inView) {
    const rgb = image.at(m.page[0], m.page[1]);
    check(drawn(rgb), `${m.link}: drawn at its centre on screen ${JSON.stringify(rgb)}`);
  }
} catch (e) {
  failures.push(e.message);
  console.log(`FAIL ${e.message}`);
} finally {
  await browser.quit();
}
console.log(failures.length ? `${failures.length} check(s) failed` : `viewer: the UR5's meshes are drawn; screenshot ${screenshotPath}`);
process.exit(failures.length ? 1 : 0);
