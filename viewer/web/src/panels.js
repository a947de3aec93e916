// The panels beside the 3D view: the behaviour tree with each node's state at the current time, the
// world-model changes (those of the current step marked), the launch-time check report, the run's messages.
import { buildTree, lastAtOrBefore, nodeStates } from "./timeline.js";

function element(tag, className, text) {
  const e = document.createElement(tag);
  if (className) e.className = className;
  if (text !== undefined) e.textContent = text;
  return e;
}

export class TreePanel {
  constructor(container, events, tree) {
    this.events = events;
    this.rows = new Map(); // node path -> row element
    const build = (nodes, depth) => {
      for (const node of nodes) {
        const row = element("div", "node idle");
        row.style.paddingLeft = `${depth * 14 + 4}px`;
        row.dataset.path = node.path;
        row.append(element("span", "dot"), element("span", "name", node.name), element("span", "detail", ""));
        container.append(row);
        this.rows.set(node.path, row);
        build(node.children, depth + 1);
      }
    };
    build(buildTree(events, tree), 0);
  }

  show(t) {
    const states = nodeStates(this.events, t);
    for (const [path, row] of this.rows) {
      const s = states.get(path);
      const state = s ? s.state : "idle";
      row.className = `node ${state}`;
      row.dataset.state = state;
      row.querySelector(".detail").textContent = s && s.detail ? s.detail : "";
    }
  }

  /** Each node's state as shown (for tests and for copying). */
  states() {
    const out = {};
    for (const [path, row] of this.rows) out[path] = row.dataset.state;
    return out;
  }
}

export class ChangesPanel {
  constructor(container, changes) {
    this.changes = changes;
    this.rows = changes.map((c) => {
      const row = element("div", "change future");
      row.append(element("span", "time", `${c.t.toFixed(2)} s`), element("span", "text", c.change));
      container.append(row);
      return row;
    });
  }

  show(t) {
    // The current step: the changes at the latest time at or before t that has any.
    const last = lastAtOrBefore(this.changes, t);
    const stepTime = last >= 0 ? this.changes[last].t : null;
    this.changes.forEach((c, i) => {
      const done = i <= last;
      this.rows[i].className = `change ${done ? (c.t === stepTime ? "current" : "done") : "future"}`;
    });
    if (last >= 0) this.rows[last].scrollIntoView({ block: "nearest" });
  }
}

export function renderReport(container, report, outcome) {
  container.append(element("div", `outcome ${outcome === "success" ? "ok" : "bad"}`, `outcome: ${outcome}`));
  if (!report || !report.problems || report.problems.length === 0) {
    container.append(element("div", "muted", "launch-time checks: no problems"));
    return;
  }
  container.append(element("div", "muted", `launch-time checks: ${report.errors} error(s), ${report.warnings} warning(s)`));
  for (const p of report.problems) {
    const row = element("div", `problem ${p.severity}`);
    row.append(
      element("span", "where", `${p.file}:${p.line}`),
      element("span", "severity", ` ${p.severity}: `),
      element("span", "message", p.message),
      element("span", "code", ` [${p.code}]`),
    );
    container.append(row);
  }
}

export class MessagesPanel {
  constructor(container, messages) {
    this.messages = messages;
    this.rows = messages.map((m) => {
      const row = element("div", "message future");
      row.append(element("span", "time", `${m.t.toFixed(2)} s`), element("span", "text", m.text));
      container.append(row);
      return row;
    });
  }

  show(t) {
    this.messages.forEach((m, i) => {
      this.rows[i].className = `message ${m.t <= t + 1e-9 ? "done" : "future"}`;
    });
  }
}
