// Helpers for the browser tests: a page on the shared Chromium that fails the
// test on any page error, and one-call rendering through tests/pages/render.html.

import puppeteer from 'puppeteer';
import { afterAll, beforeAll, inject } from 'vitest';

/** How long a wait on a page may last before it fails: vitest's test limit is 120 s. */
const WAIT_LIMIT_MS = 100000;

/**
 * The worker's Chromium (of the two the global setup starts). Its newPage() opens each page in a browser context of
 * its own, that is a window of its own: test files run side by side, and a
 * page that shares a window with another is a background tab, hidden, where
 * nothing is drawn and no animation frame comes (the views stop off screen).
 * Closing the page closes its context.
 */
export async function connect() {
  // The worker's browser: files in one worker share one, workers side by side use both.
  const endpoints = inject('browserEndpoints');
  const worker = Number(process.env.VITEST_POOL_ID ?? 1);
  // One DevTools call may wait as long as a long test may run (puppeteer's own limit is 180 s): a
  // page's synchronous GL call waits behind every draw queued in the GPU process, and under load
  // (two suites at once, or the page at 2560×1440 beside it) that queue can be long.
  const browser = await puppeteer.connect({ browserWSEndpoint: endpoints[worker % endpoints.length], protocolTimeout: 290000 });
  browser.newPage = async () => {
    const context = await browser.createBrowserContext();
    const page = await context.newPage();
    page.once('close', () => context.close().catch(() => {}));
    // Waits end on a signal of the page; this only bounds them, below the test's own limit,
    // so that a machine under load (another suite beside this one) is slow, never failed.
    page.setDefaultTimeout(WAIT_LIMIT_MS);
    page.setDefaultNavigationTimeout(WAIT_LIMIT_MS);
    return page;
  };
  return browser;
}

/**
 * Collects what should never happen on `page`: page errors and console errors
 * (and warnings with `warnings: true`); returns the list, filled as they come.
 */
export function trackProblems(page, { warnings = false } = {}) {
  const problems = [];
  const kinds = warnings ? ['error', 'warn'] : ['error'];
  page.on('pageerror', (error) => problems.push(`pageerror: ${error.message}`));
  page.on('console', (message) => {
    if (kinds.includes(message.type())) problems.push(`${message.type()}: ${message.text()}`);
  });
  return problems;
}

/** Opens `page` (a path under the repository root; at `viewport`'s size if given); `errors` collects page errors and console errors. */
export async function openPage(browser, pagePath = '/tests/pages/render.html', { viewport } = {}) {
  const page = await browser.newPage();
  if (viewport) await page.setViewport(viewport);
  const errors = [];
  page.on('pageerror', (error) => errors.push(`pageerror: ${error.message}`));
  page.on('console', (message) => {
    if (message.type() === 'error') errors.push(`console: ${message.text()}`);
  });
  page.on('requestfailed', (request) => errors.push(`request failed: ${request.url()}`));
  await page.goto(`${inject('serverUrl')}${pagePath}`);
  await page.waitForFunction('window.harnessReady === true');
  return { page, errors };
}

/**
 * Registers the suite's page: opened before its tests on the shared browser,
 * closed after them. Returns { page, errors } filled in once it is open.
 */
export function usePage(pagePath, { viewport } = {}) {
  const context = { browser: null, page: null, errors: [] };
  beforeAll(async () => {
    context.browser = await connect();
    Object.assign(context, await openPage(context.browser, pagePath, { viewport }));
    await throttleIfAsked(context.page);
  });
  afterAll(async () => {
    await context.page?.close();
    await context.browser?.disconnect();
  });
  return context;
}

/**
 * Registers a page of the suite's own on the shared browser, what should never happen on it
 * tracked (trackProblems): `open(page)` readies it (its screen, its address) before the tests,
 * within `timeout` ms if given; it is closed after them. Returns { browser, page, problems },
 * filled in once it is open.
 */
export function useBrowserPage(open = async () => {}, { warnings = false, timeout } = {}) {
  const context = { browser: null, page: null, problems: [] };
  beforeAll(async () => {
    context.browser = await connect();
    context.page = await context.browser.newPage();
    context.problems = trackProblems(context.page, { warnings });
    await open(context.page);
  }, timeout);
  afterAll(async () => {
    await context.page?.close();
    await context.browser?.disconnect();
  });
  return context;
}

/**
 * Evaluates `expression` (a promise of the page's: 'window.makeGallery(24)')
 * and waits for what it settles to, up to `limitMs`. The page keeps the
 * promise and the wait polls for it in calls of a minute at most, so that a
 * long wait is not cut by the DevTools protocol's own limit on one call (180 s).
 */
export async function evaluateLong(page, expression, limitMs = 280000) {
  await page.evaluate(`window.longSettled = undefined; Promise.resolve(${expression}).then(
    (value) => { window.longSettled = { value }; },
    (error) => { window.longSettled = { error: String(error && error.stack || error) }; })`);
  const deadline = Date.now() + limitMs;
  for (;;) {
    const left = deadline - Date.now();
    if (left <= 0) throw new Error(`evaluateLong: ${expression} did not settle in ${limitMs} ms`);
    try {
      await page.waitForFunction('window.longSettled !== undefined', { timeout: Math.min(left, 60000), polling: 200 });
      break;
    } catch (error) {
      if (error.name !== 'TimeoutError') throw error;
    }
  }
  const settled = await page.evaluate(() => window.longSettled);
  if (settled.error) throw new Error(settled.error);
  return settled.value;
}

/**
 * Renders `options` at width×height in the page; returns { width, height, data: Uint8Array (RGBA, top row first), stats }.
 * The page's one renderer is set to the scene (its compiled programs kept); `{ fresh: true }` uses a new one.
 */
export async function renderInPage(page, width, height, options, how = {}) {
  const result = await page.evaluate((w, h, o, f) => window.renderFrame(w, h, o, f), width, height, options, how);
  return { ...result, data: new Uint8Array(Buffer.from(result.base64, 'base64')) };
}

/** RGBA of pixel (x, y) counted from the top-left. */
export function pixel(image, x, y) {
  const i = (y * image.width + x) * 4;
  return Array.from(image.data.subarray(i, i + 4));
}

/**
 * With CPU_THROTTLE=N in the environment, slows `page`'s CPU N times
 * (Emulation.setCPUThrottlingRate), to show that a test waits on signals, not
 * on time: `CPU_THROTTLE=4 npx vitest run tests/browser/figure-goldens.test.js`.
 */
export async function throttleIfAsked(page) {
  const rate = Number(process.env.CPU_THROTTLE ?? 1);
  if (!(rate > 1)) return;
  const cdp = await page.createCDPSession();
  await cdp.send('Emulation.setCPUThrottlingRate', { rate });
}
