// Finding and launching the headless Chromium the browser tests run in:
// CHROME_PATH, then puppeteer's own download, then Debian's /usr/bin/chromium.
// WebGL2 runs on SwiftShader (the CPU), so images match on every machine.

import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import puppeteer from 'puppeteer';

export const CHROME_ARGS = [
  '--headless=new',
  '--no-sandbox',
  '--use-angle=swiftshader',
  '--enable-unsafe-swiftshader',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--no-first-run',
  '--disable-gpu-driver-bug-workarounds',
];

export function findChrome() {
  const candidates = [];
  if (process.env.CHROME_PATH) candidates.push(process.env.CHROME_PATH);
  try {
    candidates.push(puppeteer.executablePath());
  } catch {
    // puppeteer has no browser of its own (its download is skipped): fine.
  }
  candidates.push('/usr/bin/chromium', '/usr/bin/chromium-browser', '/usr/bin/google-chrome');
  const found = candidates.find((file) => file && fs.existsSync(file));
  if (!found) {
    throw new Error(
      'No Chromium found for the browser tests. Set CHROME_PATH to a Chrome or Chromium binary, ' +
        'or install one: `apt-get install -y chromium` (Debian/Ubuntu) or `npx puppeteer browsers install chrome`.',
    );
  }
  return found;
}

export async function launchChrome() {
  const userDataDir = fs.mkdtempSync(path.join(os.tmpdir(), 'bh-chrome-'));
  const browser = await puppeteer.launch({
    executablePath: findChrome(),
    headless: true,
    args: [...CHROME_ARGS, `--user-data-dir=${userDataDir}`],
  });
  return { browser, userDataDir };
}
