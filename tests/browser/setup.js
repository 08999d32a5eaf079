// vitest globalSetup: one static server and one headless Chromium for every
// browser test file; each file connects to the browser by its endpoint.

import fs from 'node:fs';
import path from 'node:path';
import { launchChrome } from './chrome.js';
import { ROOT, startServer } from './server.js';

export default async function setup({ provide }) {
  const lib = path.join(ROOT, 'dist/lib/black-hole.js');
  if (!fs.existsSync(lib)) throw new Error('dist/lib/black-hole.js is missing: run `npm run build` first (npm test does).');
  const { server, url } = await startServer();
  const { browser, userDataDir } = await launchChrome();
  provide('serverUrl', url);
  provide('browserEndpoint', browser.wsEndpoint());
  return async () => {
    await browser.close();
    server.close();
    fs.rmSync(userDataDir, { recursive: true, force: true });
  };
}
