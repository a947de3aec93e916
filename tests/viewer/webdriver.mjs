// Just enough of the W3C WebDriver protocol to drive Debian's Chromium through chromedriver over HTTP with
// Node's fetch: no npm package, no browser download.
import { spawn } from "node:child_process";
import { existsSync } from "node:fs";
import { createServer } from "node:net";

const ELEMENT = "element-6066-11e4-a52e-4f735466cecf";

function freePort() {
  return new Promise((resolve, reject) => {
    const server = createServer();
    server.once("error", reject);
    server.listen(0, "127.0.0.1", () => {
      const { port } = server.address();
      server.close(() => resolve(port));
    });
  });
}

export class Browser {
  static async start({ chromedriver, chromium, args }) {
    const port = await freePort();
    const driver = spawn(chromedriver, [`--port=${port}`, "--allowed-ips=127.0.0.1"], { stdio: ["ignore", "ignore", "pipe"] });
    let stderr = "";
    driver.stderr.on("data", (d) => (stderr += d));
    const base = `http://127.0.0.1:${port}`;
    for (let i = 0; ; i++) {
      try {
        const status = await (await fetch(`${base}/status`)).json();
        if (status.value && status.value.ready) break;
      } catch {
        // not listening yet
      }
      if (i > 100) {
        driver.kill();
        throw new Error(`chromedriver did not start: ${stderr}`);
      }
      await new Promise((r) => setTimeout(r, 100));
    }
    const browser = new Browser(base, driver);
    const session = await browser.call("POST", "/session", {
      capabilities: { alwaysMatch: { browserName: "chrome", "goog:chromeOptions": { binary: chromium, args } } },
    });
    browser.session = session.sessionId;
    return browser;
  }

  constructor(base, driver) {
    this.base = base;
    this.driver = driver;
  }

  async call(method, path, body) {
    const response = await fetch(`${this.base}${path}`, {
      method,
      headers: { "content-type": "application/json" },
      body: body === undefined ? undefined : JSON.stringify(body),
    });
    const json = await response.json();
    if (!response.ok) throw new Error(`WebDriver ${method} ${path}: ${json.value && json.value.message}`);
    return json.value;
  }

  cmd(method, path, body) {
    return this.call(method, `/session/${this.session}${path}`, body);
  }

  open(url) {
    return this.cmd("POST", "/url", { url });
  }

  /** Runs `script` (a function body) in the page; returns its JSON-able result. */
  eval(script, ...args) {
    return this.cmd("POST", "/execute/sync", { script, args });
  }

  async waitFor(script, timeoutMs = 15000) {
    const until = Date.now() + timeoutMs;
    for (;;) {
      const value = await this.eval(script);
      if (value) return value;
      if (Date.now() > until) throw new Error(`timed out waiting for: ${script}`);
      await new Promise((r) => setTimeout(r, 50));
    }
  }

  async element(css) {
    return (await this.cmd("POST", "/element", { using: "css selector", value: css }))[ELEMENT];
  }

  async click(css) {
    return this.cmd("POST", `/element/${await this.element(css)}/click`, {});
  }

  /** A mouse click at viewport CSS pixel (x, y), as a person would. */
  clickAt(x, y) {
    return this.cmd("POST", "/actions", {
      actions: [
        {
          type: "pointer",
          id: "mouse",
          parameters: { pointerType: "mouse" },
          actions: [
            { type: "pointerMove", x: Math.round(x), y: Math.round(y), origin: "viewport", duration: 0 },
            { type: "pointerDown", button: 0 },
            { type: "pointerUp", button: 0 },
          ],
        },
      ],
    });
  }

  async keys(css, text) {
    return this.cmd("POST", `/element/${await this.element(css)}/value`, { text });
  }

  async screenshot() {
    return Buffer.from(await this.cmd("GET", "/screenshot"), "base64");
  }

  async quit() {
    try {
      if (this.session) await this.cmd("DELETE", "");
    } finally {
      this.driver.kill();
    }
  }
}

/**
 * Debian's Chromium, headless, with no network: WebGL on SwiftShader, a 1280 x 800 window, every host name
 * unresolvable. Where Chromium or chromedriver is not installed the calling test is skipped (exit 77), or fails
 * where EZS_REQUIRE_BROWSER=1 (CI, scripts/test.sh).
 */
export async function headlessChromium() {
  const chromium = process.env.EZS_CHROMIUM || "/usr/bin/chromium";
  const chromedriver = process.env.EZS_CHROMEDRIVER || "/usr/bin/chromedriver";
  if (!existsSync(chromium) || !existsSync(chromedriver)) {
    const required = process.env.EZS_REQUIRE_BROWSER === "1";
    console.log(`${required ? "FAIL" : "skipped"}: ${chromium} or ${chromedriver} is not installed (Debian: chromium chromium-driver)`);
    process.exit(required ? 1 : 77);
  }
  return Browser.start({
    chromedriver,
    chromium,
    args: [
      "--headless=new",
      "--no-sandbox",
      "--disable-gpu",
      "--use-angle=swiftshader",
      "--enable-unsafe-swiftshader",
      "--window-size=1280,800",
      "--force-device-scale-factor=1",
      "--disable-background-networking",
      "--disable-component-update",
      "--disable-default-apps",
      "--disable-sync",
      "--no-first-run",
      "--host-resolver-rules=MAP * ~NOTFOUND",
    ],
  });
}
