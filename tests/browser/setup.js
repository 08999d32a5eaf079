// vitest globalSetup: one static server and two headless Chromiums for the
// browser test files; each file connects to one of them by its endpoint.

import fs from 'node:fs';
import path from 'node:path';
import { launchChrome } from './chrome.js';
import { ROOT, startServer } from './server.js';

const BROWSERS = 2;

export default async function setup({ provide }) {
  const lib = path.join(ROOT, 'dist/lib/black-hole.js');
  if (!fs.existsSync(lib)) throw new Error('dist/lib/black-hole.js is missing: run `npm run build` first (npm test does).');
  const { server, url } = await startServer();
  // Two Chromiums: each has one GPU process, whose main thread compiles and draws every
  // WebGL context of that browser in turn, so files side by side on one would wait on each other.
  const browsers = await Promise.all(Array.from({ length: BROWSERS }, () => launchChrome()));
  provide('serverUrl', url);
  provide('browserEndpoints', browsers.map(({ browser }) => browser.wsEndpoint()));
  return async () => {
    for (const { browser, userDataDir } of browsers) {
      await browser.close();
      fs.rmSync(userDataDir, { recursive: true, force: true });
    }
    server.close();
  };
}
