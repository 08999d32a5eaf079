// The real sky's data and option, in Node: the baked file against d3-celestial's
// own numbers, the orientations, the star index's promise (every star within
// its margin of a cell is in that cell's list, found by the band search), and
// the named errors of a bad sky option.

import fs from 'node:fs';
import { createRequire } from 'node:module';
import { describe, expect, it } from 'vitest';
import { bakeSky, catalogStars } from '../../scripts/sky-data.mjs';
import { decodeSky, encodeSky } from '../../src/sky/catalog.js';
import { EQUATORIAL_TO_GALACTIC, applyMatrix, equatorialDirection, orientationMatrix, starTemperature, starFlux, transpose } from '../../src/physics/skyFrame.js';
import { cubeTexel } from '../../src/sky/starDensity.js';
import { STAR_CELLS, STAR_CELL_ROWS, STAR_MARGIN, buildStarIndex, cellListRow, cubeFace, faceCoordinates, footprintBand, starCell, starsNear } from '../../src/physics/starIndex.js';
import { proceduralStars, skyStars } from '../../src/sky/skyStars.js';
import { resolveScene } from '../../src/physics/scene.js';
import { CAMERA_DEFAULTS } from '../../src/physics/camera.js';
import { angleBetween, normalize } from '../../src/physics/vec3.js';
import { planckChromaticity } from '../../src/physics/color.js';
import { parseAttributes } from '../../src/gl/element/attributes.js';

const require = createRequire(import.meta.url);
const RAD = Math.PI / 180;

describe('the baked sky', () => {
  const sky = decodeSky(bakeSky());

  it('holds every star of stars.8.json, brightest first, each where the catalogue puts it (≤ 6e-5 rad) with its magnitude and B−V', () => {
    const json = JSON.parse(fs.readFileSync(require.resolve('d3-celestial/data/stars.8.json'), 'utf8')).features;
    expect(sky.stars.length).toBe(json.length);
    for (let i = 1; i < sky.stars.length; i++) expect(sky.stars[i].magnitude).toBeGreaterThanOrEqual(sky.stars[i - 1].magnitude);
    const byMagnitude = catalogStars();
    let worst = 0;
    for (let i = 0; i < sky.stars.length; i += 97) {
      const s = byMagnitude[i];
      worst = Math.max(worst, angleBetween(sky.stars[i].direction, equatorialDirection(s.ra, s.dec)));
      expect(sky.stars[i].magnitude).toBeCloseTo(s.magnitude, 3);
      if (Number.isFinite(s.bv)) expect(sky.stars[i].bv).toBeCloseTo(s.bv, 3);
    }
    expect(worst).toBeLessThan(6e-5); // 16 bits an octahedral coordinate
    expect(bakeSky().length).toBeLessThan(440 * 1024);
  });

  it('draws the Milky Way bright at the galactic centre and dark at the galactic poles', () => {
    const level = (d) => {
      // The cube map's axes: equatorial x, z → y, y → −z (catalog.js); its texel by OpenGL's face rules.
      const { face, s: u, t: v } = cubeTexel([d[0], d[2], -d[1]]);
      const n = sky.faceSize;
      return sky.milkyWay[(face * n + Math.min(n - 1, Math.floor(v * n))) * n + Math.min(n - 1, Math.floor(u * n))];
    };
    const galacticToEquatorial = (g) => applyMatrix(transpose(EQUATORIAL_TO_GALACTIC), g);
    expect(level(galacticToEquatorial([1, 0, 0]))).toBeGreaterThan(80); // inside two contours at least, in Sagittarius
    expect(level(galacticToEquatorial([0, 0, 1]))).toBe(0);
    expect(level(galacticToEquatorial([0, 0, -1]))).toBe(0);
  });

  it('round-trips through its encoding and refuses what is not one', () => {
    const faces = new Uint8Array(6 * 4 * 4).map((_, i) => i % 251);
    const bytes = encodeSky([{ ra: 1, dec: -0.5, magnitude: 3.21, bv: null }], faces, 4);
    const back = decodeSky(bytes);
    expect(back.stars[0].bv).toBe(null);
    expect(angleBetween(back.stars[0].direction, equatorialDirection(1, -0.5))).toBeLessThan(6e-5);
    expect(Array.from(back.milkyWay)).toEqual(Array.from(faces));
    expect(() => decodeSky(new Uint8Array(20))).toThrow(/BHSK/);
    expect(() => decodeSky(bytes.slice(0, bytes.length - 1))).toThrow(/header says/);
  });
});

describe('the sky’s orientation and photometry', () => {
  it("'galactic': the north galactic pole on +y, the galactic centre straight behind the hole from the default camera, on the disk's plane", () => {
    const m = orientationMatrix('galactic');
    const toEquatorial = (g) => applyMatrix(transpose(EQUATORIAL_TO_GALACTIC), g);
    const pole = applyMatrix(m, toEquatorial([0, 0, 1]));
    const centre = applyMatrix(m, toEquatorial([1, 0, 0]));
    expect(angleBetween(pole, [0, 1, 0])).toBeLessThan(1e-9);
    const [px, , pz] = CAMERA_DEFAULTS.position;
    expect(angleBetween(centre, normalize([-px, 0, -pz]))).toBeLessThan(1e-9);
  });

  it("'equatorial': Polaris within 0.75° of +y, right ascension 0h on +x, and a rotation, not a mirror", () => {
    const m = orientationMatrix('equatorial');
    expect(applyMatrix(m, equatorialDirection(0, 0))).toEqual([1, 0, 0]);
    expect(angleBetween(applyMatrix(m, equatorialDirection(37.9545 * RAD, 89.2641 * RAD)), [0, 1, 0])).toBeLessThan(0.75 * RAD);
    const [[a, b, c], [d, e, f], [g, h, i]] = m;
    expect(a * (e * i - f * h) - b * (d * i - f * g) + c * (d * h - e * g)).toBe(1);
  });

  it('keeps the magnitudes’ ratios of light and the Sun’s colour for a B−V of 0.65', () => {
    expect(starFlux(4)).toBe(1);
    expect(starFlux(0) / starFlux(5)).toBeCloseTo(100, 9);
    expect(starTemperature(0.65)).toBeGreaterThan(5600);
    expect(starTemperature(0.65)).toBeLessThan(5900);
    expect(starTemperature(null)).toBe(starTemperature(0.65));
    expect(starTemperature(-0.3)).toBeGreaterThan(starTemperature(1.5));
  });
});

describe('the star index', () => {
  const stars = proceduralStars();
  const index = buildStarIndex(stars);

  it('lists, in the cell of any direction, every star within its margin there, and the band search finds them', () => {
    let checked = 0;
    for (let k = 0; k < 3000; k++) {
      const d = normalize([Math.sin(k * 1.7), Math.cos(k * 2.3), Math.sin(k * 0.37 + 1)]);
      const { u, v } = cubeFace(d);
      const near = starsNear(index, d);
      const band = starsNear(index, d, footprintBand(d, 0.5 * STAR_MARGIN / (1.1 * (1 + u * u + v * v))));
      for (const s of stars) {
        const angle = angleBetween(s.direction, d);
        if (angle > 0.3 * STAR_MARGIN / (1 + u * u + v * v)) continue;
        checked++;
        expect(near.some((n) => angleBetween(n.direction, s.direction) < 1e-7)).toBe(true);
        expect(band.some((n) => angleBetween(n.direction, s.direction) < 1e-7)).toBe(true);
      }
      expect(starCell(d)).toBeGreaterThanOrEqual(0);
    }
    expect(checked).toBeGreaterThan(50);
    expect(index.entries / stars.length).toBeGreaterThan(3.5); // about 4 lists a star
    expect(index.entries / stars.length).toBeLessThan(5);
  });

  it('lists each cell in rows by v, each row by u, and gives each star its light and, for a camera at rest, flux × its colour, to float32', () => {
    expect(Number.isInteger(Math.log2(STAR_CELLS))).toBe(true); // stars.glsl finds a cell's row within its face by a mask
    const bounds = STAR_CELL_ROWS + 1;
    const misplaced = [];
    const unsorted = [];
    expect(index.cells.length).toBe(bounds * 6 * STAR_CELLS * STAR_CELLS);
    expect(index.cells.at(-1)).toBe(index.entries);
    for (let cell = 0; cell < index.cells.length / bounds; cell++) {
      const face = Math.floor(cell / (STAR_CELLS * STAR_CELLS));
      const cellRow = Math.floor(cell / STAR_CELLS) % STAR_CELLS;
      for (let row = 0; row < STAR_CELL_ROWS; row++) {
        const start = index.cells[bounds * cell + row];
        const end = index.cells[bounds * cell + row + 1];
        for (let k = start; k < end; k++) {
          const d = [0, 1, 2].map((c) => index.records[4 * k + c]);
          if (cellListRow(cellRow, faceCoordinates(d, face >> 1).v) !== row) misplaced.push({ cell, row, k });
          if (k > start && index.records[4 * k + 3] < index.records[4 * k - 1]) unsorted.push({ cell, row, k });
        }
      }
      if (cell + 1 < index.cells.length / bounds) expect(index.cells[bounds * (cell + 1)]).toBe(index.cells[bounds * cell + STAR_CELL_ROWS]);
    }
    expect(misplaced).toEqual([]);
    expect(unsorted).toEqual([]);
    const byDirection = new Map(stars.map((s) => [s.direction.map(Math.fround).join(), s]));
    for (let k = 0; k < index.entries; k += 7) {
      const star = byDirection.get([0, 1, 2].map((i) => index.records[4 * k + i]).join());
      expect([index.light[2 * k], index.light[2 * k + 1]]).toEqual([star.flux, star.temperature].map(Math.fround));
      const colour = planckChromaticity(star.temperature).map((c) => Math.fround(star.flux * c));
      expect([0, 1, 2].map((i) => index.colour[3 * k + i])).toEqual(colour);
    }
  });
});

describe('the sky option', () => {
  const star = { direction: [0, 0, -1], magnitude: 2, temperature: 5000 };
  it.each([
    [{ stars: [{ ...star, direction: [0, 0, 0] }] }, /sky\.stars\[0\]\.direction: must not be the zero vector/],
    [{ stars: [star, { ...star, magnitude: NaN }] }, /sky\.stars\[1\]\.magnitude: expected a finite number/],
    [{ stars: [{ ...star, temperature: -1 }] }, /sky\.stars\[0\]\.temperature/],
    [{ stars: 'hipparcos' }, /sky\.stars: unknown value "hipparcos"/],
    [{ galaxy: 'andromeda' }, /sky\.galaxy: unknown value "andromeda"/],
    [{ orientation: 'ecliptic' }, /sky\.orientation: unknown value "ecliptic"/],
    [{ orientation: [[1, 0, 0], [0, 1, 0], [0, 0, -1]] }, /determinant \+1/],
    [{ orientation: [[1, 0], [0, 1]] }, /3×3 rotation/],
    [{ brightness: 2 }, /sky: unknown option "brightness"/],
  ])('%j → a named error', (sky, message) => {
    expect(() => resolveScene({ sky })).toThrow(message);
  });

  it('takes a list in the renderer’s axes, never turned by the orientation', () => {
    const scene = resolveScene({ sky: { stars: [{ ...star, direction: [0, 0, -5] }], orientation: 'equatorial' } });
    expect(skyStars(scene.sky, null)).toEqual([{ direction: [0, 0, -1], flux: starFlux(2), temperature: 5000 }]);
    expect(skyStars(resolveScene({}).sky, null)).toEqual([]); // the catalogue, still loading
  });

  it('is read from the element’s attributes, a list or a rotation by property', () => {
    const element = (attributes, byProperty) => ({ getAttribute: (n) => attributes[n] ?? null, hasAttribute: (n) => n in attributes, byProperty });
    expect(parseAttributes(element({})).options.sky).toEqual({ stars: 'catalog', galaxy: 'catalog', orientation: 'galactic' });
    expect(parseAttributes(element({ 'sky-stars': 'procedural', 'sky-galaxy': 'procedural', 'sky-orientation': 'equatorial' })).options.sky).toEqual({ stars: 'procedural', galaxy: 'procedural', orientation: 'equatorial' });
    const list = [star];
    expect(parseAttributes(element({}, { skyStars: list })).options.sky.stars).toBe(list);
  });
});
