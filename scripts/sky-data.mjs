// The real sky, baked from the d3-celestial package (BSD-3-Clause, a
// devDependency only) into one binary file the renderer loads lazily
// (src/sky/catalog.js decodes it; its layout is stated there, once):
//   - the Hipparcos stars to magnitude 8 (data/stars.8.json: 41 411 stars, V
//     magnitude and B−V), brightest first, each direction octahedrally
//     encoded in 2 × 16 bits (≤ 6e-5 rad, 12″);
//   - the Milky Way's five brightness contours (data/mw.json) filled on the
//     sphere and sampled into the six faces of an equatorial cube map.
// As a Vite plugin (vite.config.js) the file is served under the dev server
// at /src/sky/sky.bin and emitted beside the bundle (dist/lib/sky.bin for the
// library, dist/assets/sky.bin for the article), where the runtime's
// new URL('./sky.bin', import.meta.url) finds it.

import fs from 'node:fs';
import path from 'node:path';
import { createRequire } from 'node:module';
import { encodeSky, MILKY_WAY_FACE, cubeFaceDirection } from '../src/sky/catalog.js';

const require = createRequire(import.meta.url);
const DATA = path.dirname(require.resolve('d3-celestial/data/stars.8.json'));
export const SKY_FILE = 'sky.bin';

const RAD = Math.PI / 180;

/** The stars of stars.8.json as { ra, dec (rad), magnitude, bv }, brightest first. */
export function catalogStars() {
  const json = JSON.parse(fs.readFileSync(path.join(DATA, 'stars.8.json'), 'utf8'));
  return json.features
    .map((f) => ({ id: f.id, ra: (((f.geometry.coordinates[0] % 360) + 360) % 360) * RAD, dec: f.geometry.coordinates[1] * RAD, magnitude: f.properties.mag, bv: Number(f.properties.bv) }))
    .filter((s) => Number.isFinite(s.magnitude))
    .sort((a, b) => a.magnitude - b.magnitude || a.id - b.id);
}

// The contours are filled on an equirectangular grid (right ascension across,
// declination up) by the even–odd rule along each meridian, counted from the
// south pole: the faintest contour's two rings each go once round the sky
// (the band's edges), every other ring is closed in longitude, and the poles
// lie outside the band, so a meridian enters and leaves each level in turn.
const GRID_W = 2048;
const GRID_H = 1024;

function fillLevel(rings, grid) {
  const columns = Array.from({ length: GRID_W }, () => []);
  for (const ring of rings) {
    for (let i = 1; i < ring.length; i++) {
      const [a, decA] = ring[i - 1];
      const decB = ring[i][1];
      let b = ring[i][0];
      if (b - a > 180) b -= 360;
      if (b - a < -180) b += 360;
      if (a === b) continue;
      const lo = Math.min(a, b);
      const hi = Math.max(a, b);
      // Columns whose centre longitude (mod 360) lies in [lo, hi).
      for (let k = Math.ceil((lo + 360) / (360 / GRID_W) - 0.5); (k + 0.5) * (360 / GRID_W) - 360 < hi; k++) {
        const lon = (k + 0.5) * (360 / GRID_W) - 360;
        if (lon < lo) continue;
        const t = (lon - a) / (b - a);
        columns[((k % GRID_W) + GRID_W) % GRID_W].push(decA + t * (decB - decA));
      }
    }
  }
  for (let x = 0; x < GRID_W; x++) {
    const crossings = columns[x].sort((p, q) => p - q);
    for (let j = 0; j + 1 < crossings.length; j += 2) {
      const y0 = Math.max(0, Math.ceil((crossings[j] + 90) / (180 / GRID_H) - 0.5));
      const y1 = Math.min(GRID_H - 1, Math.floor((crossings[j + 1] + 90) / (180 / GRID_H) - 0.5));
      for (let y = y0; y <= y1; y++) grid[y * GRID_W + x] += 1;
    }
  }
}

/** The number of contours (0…5) holding each cell of the equirectangular grid, the right ascension's 0h at x = 0 (the mw.json longitudes taken mod 360). */
export function milkyWayGrid() {
  const json = JSON.parse(fs.readFileSync(path.join(DATA, 'mw.json'), 'utf8'));
  const grid = new Uint8Array(GRID_W * GRID_H);
  for (const feature of json.features) fillLevel(feature.geometry.coordinates.flat(), grid);
  return { grid, width: GRID_W, height: GRID_H };
}

/** The grid sampled at a direction (equatorial: x to 0h, y to 6h, z to the north pole), bilinearly, as 0…1. */
function sampleGrid({ grid, width, height }, d) {
  const ra = (Math.atan2(d[1], d[0]) / RAD + 360) % 360;
  const dec = Math.asin(Math.max(-1, Math.min(1, d[2]))) / RAD;
  const fx = (ra / 360) * width - 0.5;
  const fy = Math.min(height - 1, Math.max(0, ((dec + 90) / 180) * height - 0.5));
  const x0 = Math.floor(fx);
  const y0 = Math.floor(fy);
  const tx = fx - x0;
  const ty = fy - y0;
  const at = (x, y) => grid[Math.min(height - 1, y) * width + (((x % width) + width) % width)];
  const v = (1 - ty) * ((1 - tx) * at(x0, y0) + tx * at(x0 + 1, y0)) + ty * ((1 - tx) * at(x0, y0 + 1) + tx * at(x0 + 1, y0 + 1));
  return v / 5;
}

/** The six faces of the equatorial cube map (OpenGL's face order and orientation), 8 bits a texel, each texel the mean of 4×4 samples. */
export function milkyWayFaces(size = MILKY_WAY_FACE) {
  const grid = milkyWayGrid();
  const faces = new Uint8Array(6 * size * size);
  const sub = 4;
  for (let face = 0; face < 6; face++) {
    for (let t = 0; t < size; t++) {
      for (let s = 0; s < size; s++) {
        let sum = 0;
        for (let j = 0; j < sub; j++) {
          for (let i = 0; i < sub; i++) {
            const c = cubeFaceDirection(face, (s + (i + 0.5) / sub) / size, (t + (j + 0.5) / sub) / size);
            // The cube map's axes are the catalogue's: GL x, y, z = equatorial x, z (north), −y (see catalog.js).
            sum += sampleGrid(grid, [c[0], -c[2], c[1]]);
          }
        }
        faces[(face * size + t) * size + s] = Math.round((255 * sum) / (sub * sub));
      }
    }
  }
  return faces;
}

/** The whole file, as bytes. */
export function bakeSky() {
  return encodeSky(catalogStars(), milkyWayFaces());
}

/** Vite plugin: serves the baked sky in dev and emits it beside the bundle in builds. */
export function skyData({ into = '' } = {}) {
  let bytes = null;
  const baked = () => (bytes ??= Buffer.from(bakeSky()));
  return {
    name: 'sky-data',
    configureServer(server) {
      server.middlewares.use((req, res, next) => {
        if (!req.url?.startsWith(`/src/sky/${SKY_FILE}`)) return next();
        res.setHeader('content-type', 'application/octet-stream');
        res.end(baked());
      });
    },
    generateBundle() {
      this.emitFile({ type: 'asset', fileName: path.posix.join(into, SKY_FILE), source: baked() });
    },
  };
}
