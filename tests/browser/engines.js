// The three engines the browser tests drive, behind one small interface:
// Chromium (the suite's own, headless, over CDP), Firefox ESR (puppeteer over
// WebDriver BiDi, headful: headless Firefox has no WebGL here) and WebKitGTK,
// Safari's engine (its MiniBrowser through WebKitWebDriver, plain WebDriver
// over HTTP: puppeteer cannot drive it). The headful two run on a virtual
// display (Xvfb) this module starts. Each driver: { name, version, open(path),
// run(fn, ...args) (an async function of the page, its JSON-able result),
// drag(selector, dx) (a mouse drag across an element's centre), errors() (the
// page errors the driver saw), close() }.

import { spawn } from 'node:child_process';
import fs from 'node:fs';
import net from 'node:net';
import os from 'node:os';
import path from 'node:path';
import puppeteer from 'puppeteer';
import { inject } from 'vitest';
import { connect } from './harness.js';

const FIREFOX = ['/usr/bin/firefox-esr', '/usr/bin/firefox'];
const WEBKIT_DRIVER = ['/usr/bin/WebKitWebDriver'];
const MINIBROWSER = ['/usr/lib/x86_64-linux-gnu/webkit2gtk-4.1/MiniBrowser', '/usr/lib/aarch64-linux-gnu/webkit2gtk-4.1/MiniBrowser', '/usr/libexec/webkit2gtk-4.1/MiniBrowser'];
const XVFB = ['/usr/bin/Xvfb'];
const found = (candidates) => candidates.find((file) => fs.existsSync(file)) ?? null;

/** What each engine needs installed, and the Debian line that installs it. */
export const ENGINES = {
  chromium: { missing: () => null },
  firefox: { missing: () => (found(FIREFOX) && found(XVFB) ? null : 'Firefox ESR or Xvfb is not installed (Debian: apt-get install -y firefox-esr xvfb)') },
  webkit: { missing: () => (found(WEBKIT_DRIVER) && found(MINIBROWSER) && found(XVFB) ? null : 'WebKitGTK\'s WebKitWebDriver or Xvfb is not installed (Debian: apt-get install -y webkit2gtk-driver xvfb)') },
};

const freePort = () => new Promise((resolve, reject) => {
  const server = net.createServer();
  server.once('error', reject);
  server.listen(0, '127.0.0.1', () => {
    const { port } = server.address();
    server.close(() => resolve(port));
  });
});

/**
 * A virtual display on a number no other X server holds; resolves once it accepts clients.
 * `first`: where to start looking (each engine its own range, as their files run side by side).
 */
async function startDisplay(first) {
  for (let n = first + (process.pid % 40); n < first + 50; n++) {
    if (fs.existsSync(`/tmp/.X11-unix/X${n}`) || fs.existsSync(`/tmp/.X${n}-lock`)) continue;
    const child = spawn(found(XVFB), [`:${n}`, '-screen', '0', '1280x1024x24', '-nolisten', 'tcp'], { stdio: 'ignore' });
    const up = await new Promise((resolve) => {
      child.once('exit', () => resolve(false));
      const poll = setInterval(() => {
        if (fs.existsSync(`/tmp/.X11-unix/X${n}`)) {
          clearInterval(poll);
          resolve(true);
        }
      }, 50);
      child.once('exit', () => clearInterval(poll));
    });
    if (up) return { display: `:${n}`, stop: () => child.kill() };
  }
  throw new Error('no free X display number for Xvfb');
}

/** The page's own `fn(...args)`, awaited, as WebDriver's execute/async wants it (the last argument is its callback). */
const asyncScript = (fn) => `const done = arguments[arguments.length - 1];
  Promise.resolve((${fn})(...Array.prototype.slice.call(arguments, 0, -1)))
    .then((value) => done({ value }), (error) => done({ error: String(error && error.stack || error) }));`;

function puppeteerDriver(name, browser, version, { shared = false } = {}) {
  let page = null;
  const errors = [];
  return {
    name,
    version,
    errors: () => errors,
    async open(pagePath, { width = 1000, height = 800, reducedMotion = true } = {}) {
      await page?.close();
      page = await browser.newPage();
      page.on('pageerror', (error) => errors.push(`pageerror: ${error.message}`));
      if (reducedMotion) await page.emulateMediaFeatures?.([{ name: 'prefers-reduced-motion', value: 'reduce' }]).catch(() => {});
      await page.setViewport({ width, height });
      await page.goto(`${inject('serverUrl')}${pagePath}`);
    },
    run: (fn, ...args) => page.evaluate(fn, ...args),
    async drag(selector, dx) {
      const box = await (await page.$(selector)).boundingBox();
      const [x, y] = [box.x + box.width / 2, box.y + box.height / 2];
      await page.mouse.move(x, y);
      await page.mouse.down();
      for (let i = 1; i <= 8; i++) await page.mouse.move(x + (dx * i) / 8, y);
      await page.mouse.up();
    },
    async close() {
      await page?.close();
      if (shared) await browser.disconnect();
      else await browser.close();
    },
  };
}

/** Starts `name` ('chromium', 'firefox' or 'webkit'); `display` for the headful two (startDisplay). */
async function launch(name, display) {
  if (name === 'chromium') {
    const browser = await connect();
    return puppeteerDriver('chromium', browser, await browser.version(), { shared: true });
  }
  if (name === 'firefox') {
    const userDataDir = fs.mkdtempSync(path.join(os.tmpdir(), 'black-hole-firefox-'));
    const browser = await puppeteer.launch({ browser: 'firefox', executablePath: found(FIREFOX), headless: false, userDataDir, env: { ...process.env, DISPLAY: display }, protocolTimeout: 110000 });
    const driver = puppeteerDriver('firefox', browser, await browser.version());
    const close = driver.close;
    driver.close = async () => {
      await close();
      fs.rmSync(userDataDir, { recursive: true, force: true });
    };
    return driver;
  }
  return webkitDriver(display);
}

/** WebKitGTK's MiniBrowser through WebKitWebDriver: plain WebDriver commands over HTTP. */
async function webkitDriver(display) {
  const port = await freePort();
  const child = spawn(found(WEBKIT_DRIVER), [`--port=${port}`], { env: { ...process.env, DISPLAY: display }, stdio: 'ignore' });
  const base = `http://127.0.0.1:${port}`;
  const call = async (method, route, body) => {
    const response = await fetch(`${base}${route}`, { method, headers: { 'content-type': 'application/json' }, body: body === undefined ? undefined : JSON.stringify(body) });
    const { value } = await response.json();
    if (!response.ok) throw new Error(`WebKitWebDriver ${method} ${route}: ${value?.error}: ${value?.message}`);
    return value;
  };
  let session = null;
  for (let tries = 0; session === null; tries++) {
    try {
      session = await call('POST', '/session', { capabilities: { alwaysMatch: { 'webkitgtk:browserOptions': { binary: found(MINIBROWSER), args: ['--automation'] } } } });
    } catch (error) {
      if (tries > 100) throw error;
      await new Promise((resolve) => setTimeout(resolve, 100)); // the driver is still starting
    }
  }
  const id = session.sessionId;
  await call('POST', `/session/${id}/timeouts`, { script: 110000, pageLoad: 110000 });
  return {
    name: 'webkit',
    version: `WebKitGTK ${session.capabilities.browserVersion}`,
    // WebDriver passes no page errors on: a page's own list (window.pageErrors) is what there is,
    // and on a page without one, errors from when the driver has loaded it on (none from its load).
    errors: () => [],
    async open(pagePath, { width = 1000, height = 800 } = {}) {
      await call('POST', `/session/${id}/window/rect`, { width, height });
      await call('POST', `/session/${id}/url`, { url: `${inject('serverUrl')}${pagePath}` });
      await call('POST', `/session/${id}/execute/sync`, {
        script: `if (!window.pageErrors) {
          window.pageErrors = [];
          addEventListener('error', (e) => window.pageErrors.push(String(e.message)));
          addEventListener('unhandledrejection', (e) => window.pageErrors.push(String(e.reason && e.reason.message || e.reason)));
        }`,
        args: [],
      });
    },
    async run(fn, ...args) {
      const result = await call('POST', `/session/${id}/execute/async`, { script: asyncScript(fn.toString()), args });
      if (result.error) throw new Error(`in WebKit: ${result.error}`);
      return result.value;
    },
    async drag(selector, dx) {
      // In the viewport's coordinates: this driver takes no element as an action's origin.
      const { x, y } = await call('POST', `/session/${id}/execute/sync`, {
        script: 'const r = document.querySelector(arguments[0]).getBoundingClientRect(); return { x: Math.round(r.left + r.width / 2), y: Math.round(r.top + r.height / 2) };',
        args: [selector],
      });
      const at = (px) => ({ type: 'pointerMove', duration: 16, origin: 'viewport', x: px, y });
      const moves = Array.from({ length: 8 }, (_, i) => at(x + Math.round((dx * (i + 1)) / 8)));
      await call('POST', `/session/${id}/actions`, {
        actions: [{ type: 'pointer', id: 'mouse', parameters: { pointerType: 'mouse' }, actions: [{ ...at(x), duration: 0 }, { type: 'pointerDown', button: 0 }, ...moves, { type: 'pointerUp', button: 0 }] }],
      });
    },
    async close() {
      await call('DELETE', `/session/${id}`).catch(() => {});
      child.kill();
    },
  };
}

/**
 * The engines of this machine, started one at a time as a test asks: use(name)
 * gives its driver (the virtual display started with the first headful one);
 * stop() closes them all.
 */
export function engineRunner() {
  let display = null;
  const open = [];
  return {
    async use(name) {
      if (name !== 'chromium' && !display) display = await startDisplay(name === 'webkit' ? 150 : 100);
      const driver = await launch(name, display?.display);
      open.push(driver);
      return driver;
    },
    async stop() {
      for (const driver of open.splice(0)) await driver.close().catch(() => {});
      display?.stop();
      display = null;
    },
  };
}
