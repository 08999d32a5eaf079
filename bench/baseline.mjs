// Builds the renderer as it was at a given commit (default: BASELINE below, the last
// commit before the real sky) into bench/.baseline/, so that bench/sky.js can time
// today's frame against it in one run, on one page. The old sources are taken from
// git (git archive), built with this checkout's node_modules.

import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

/** The commit the sky's cost is measured against: main before the catalogue, the point stars and the sky pass. */
export const BASELINE = '1e80976';
const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
export const BASELINE_DIR = path.join(root, 'bench/.baseline');

export function buildBaseline(commit = BASELINE) {
  const out = path.join(BASELINE_DIR, `${commit}.js`);
  if (fs.existsSync(out)) return out;
  const work = fs.mkdtempSync(path.join(os.tmpdir(), 'black-hole-baseline-'));
  try {
    execFileSync('sh', ['-c', `git -C "${root}" archive ${commit} | tar -x -C "${work}"`]);
    fs.symlinkSync(path.join(root, 'node_modules'), path.join(work, 'node_modules'));
    execFileSync('npx', ['vite', 'build', '--mode', 'lib', '--logLevel', 'error'], { cwd: work, stdio: 'inherit' });
    fs.mkdirSync(BASELINE_DIR, { recursive: true });
    fs.copyFileSync(path.join(work, 'dist/lib/black-hole.js'), out);
  } finally {
    fs.rmSync(work, { recursive: true, force: true });
  }
  return out;
}

if (process.argv[1] === fileURLToPath(import.meta.url)) console.log(buildBaseline(process.argv[2]));
