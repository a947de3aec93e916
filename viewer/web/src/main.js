// The replay viewer: reads the record embedded in the page, builds the 3D workcell and the panels, and plays
// the run back (play, pause, scrub, speed). `window.ezsViewer` exposes the state shown, for tests and for the
// browser console.
import { WorkcellScene } from "./scene.js";
import { ChangesPanel, MessagesPanel, TreePanel, renderReport } from "./panels.js";
import { activeTrajectory, duration, graspTime, stateAt } from "./timeline.js";

const $ = (id) => document.getElementById(id);

function readRecord() {
  const record = JSON.parse($("ezs-record").textContent);
  if (typeof record.format !== "string" || !record.format.startsWith("ezskiros-record/"))
    throw new Error("not an ezskiros run record");
  return record;
}

function formatTime(t) {
  return `${t.toFixed(2)} s`;
}

function start() {
  const record = readRecord();
  document.title = `ezskiros: ${record.outcome} (seed ${record.seed})`;
  renderReport($("report"), record.report, record.outcome);
  const total = duration(record);
  const tree = new TreePanel($("tree"), record.events, record.tree || []);
  const changes = new ChangesPanel($("changes"), record.world_changes);
  const messages = new MessagesPanel($("messages"), record.messages);
  const slider = $("scrub");
  slider.max = String(total);

  const workcell = record.scene && record.samples.length ? new WorkcellScene($("view"), record) : null;
  if (!workcell) $("stage").classList.add("empty");

  let t = 0;
  let playing = false;
  let speed = 1;
  let lastFrame = null;

  function show() {
    slider.value = String(t);
    $("time").textContent = `${formatTime(t)} / ${formatTime(total)}`;
    $("play").textContent = playing ? "Pause" : "Play";
    tree.show(t);
    changes.show(t);
    messages.show(t);
    if (workcell) workcell.show(stateAt(record, t), activeTrajectory(record, t));
  }

  function seek(time) {
    t = Math.min(total, Math.max(0, Number(time)));
    show();
  }

  function frame(now) {
    if (playing) {
      if (lastFrame !== null) t += ((now - lastFrame) / 1000) * speed;
      lastFrame = now;
      if (t >= total) {
        t = total;
        playing = false;
      }
      show();
    }
    if (playing) requestAnimationFrame(frame);
    else lastFrame = null;
  }

  function play() {
    if (playing) return;
    if (t >= total) t = 0;
    playing = true;
    requestAnimationFrame(frame);
    show();
  }

  function pause() {
    playing = false;
    show();
  }

  $("play").addEventListener("click", () => (playing ? pause() : play()));
  slider.addEventListener("input", () => {
    playing = false;
    seek(slider.value);
  });
  $("speed").addEventListener("change", (e) => {
    speed = Number(e.target.value);
  });
  for (const button of document.querySelectorAll("[data-view]")) {
    button.addEventListener("click", () => {
      if (!workcell) return;
      workcell.view(button.dataset.view);
      show();
    });
  }
  const resize = () => {
    if (!workcell) return;
    const box = $("stage").getBoundingClientRect();
    workcell.resize(Math.floor(box.width), Math.floor(box.height));
  };
  window.addEventListener("resize", resize);
  resize();
  if (workcell) workcell.view("overview");
  show();

  window.ezsViewer = {
    ready: true,
    record,
    duration: total,
    graspTime: graspTime(record),
    time: () => t,
    playing: () => playing,
    seek,
    play,
    pause,
    treeStates: () => tree.states(),
    /**
     * Where the object `id` (default: the one held now, else the first dynamic one) and the two fingers are in
     * the scene as drawn: world positions (m) and page positions (CSS pixels).
     */
    probe(id) {
      if (!workcell) return null;
      const state = stateAt(record, t);
      const objectId = id || state.held || (record.scene.objects.find((o) => o.dynamic) || {}).id;
      const canvasBox = $("view").getBoundingClientRect();
      const describe = (object3d) => {
        const w = workcell.worldPosition(object3d);
        const s = workcell.project(w);
        return { world: [w.x, w.y, w.z], page: [canvasBox.left + s.x, canvasBox.top + s.y], visible: s.visible };
      };
      return {
        t,
        held: state.held,
        view: workcell.viewName,
        object: {
          id: objectId,
          shape: (record.scene.objects.find((o) => o.id === objectId) || {}).shape,
          ...describe(workcell.objects.get(objectId)),
        },
        fingers: workcell.fingers.map(describe),
      };
    },
    /** The record's meshes as drawn: per shape, its link, mesh index, triangles, and its centre (world, page). */
    meshes() {
      if (!workcell) return [];
      const canvasBox = $("view").getBoundingClientRect();
      return workcell.drawnMeshes().map(({ link, mesh, triangles, centre }) => {
        const s = workcell.project(centre);
        return { link, mesh, triangles, world: [centre.x, centre.y, centre.z], page: [canvasBox.left + s.x, canvasBox.top + s.y], visible: s.visible };
      });
    },
  };
  document.body.dataset.ready = "true";
}

try {
  start();
} catch (e) {
  document.body.dataset.ready = "error";
  $("error").textContent = `ezskiros view: ${e.message}`;
  throw e;
}
