// in:   stars { direction (renderer axes, unit), flux, temperature }
// out:  a spatial index on the sky: the cells of a cube, each listing the stars near it
// twin: starCell and cellListRow in shaders/stars.glsl (starCellTexel, cellListRow)
//
// The sky's stars are found from a direction by the cell of a cube (its six
// faces cut into STAR_CELLS × STAR_CELLS) that holds it. A cell lists every
// star within STAR_MARGIN of it on the face's plane (so a star near an edge
// is listed in each cell it is near, a face's neighbours included): every star
// within that distance of any point of a cell is in the cell's list, and one
// lookup finds them all. A footprint larger than that cannot be served from
// the list (footprintReach), and takes the sky's mean light instead. Each
// list is cut into STAR_CELL_ROWS rows by the stars' second coordinate v on
// the cell's face, and each row sorted by their first, u: a lookup reads only
// the rows its footprint's band of v meets (one, mostly), and in each
// binary-searches the band of u it spans, reading only that (a few stars, not
// the cell's dozens). A star within the footprint's reach lies within that
// band in both coordinates, so no star it could hold is left out.


import { planckChromaticity } from './color.js';

/** Cells along a face's edge: a power of two, so that a shader finds a cell's row within its face by a mask. */
export const STAR_CELLS = 16;
/** Half a cell, in the face's coordinates (each in [−1, 1]; 3.6° at a face's centre, 1.2° at its corners): each star is listed in 4 cells on average. */
export const STAR_MARGIN = 1 / STAR_CELLS;
/** Rows of a cell's list, each by u: of its span in v, margins included, each holds a quarter. */
export const STAR_CELL_ROWS = 4;
/** The height of one of those rows (face units): a cell's span in v, its margins included, over the rows. */
export const STAR_ROW_HEIGHT = (2 / STAR_CELLS + 2 * STAR_MARGIN) / STAR_CELL_ROWS;
/** Star records per row of the texture that holds them: a power of two, so that a shader finds a record's texel by shifts and masks. */
export const STAR_TEXTURE_SHIFT = 10;
export const STAR_TEXTURE_WIDTH = 2 ** STAR_TEXTURE_SHIFT;

// Each face's two in-plane axes, in the order both twins use: face 2a + (negative ? 1 : 0) looks along axis a.
const IN_PLANE = [
  [1, 2],
  [2, 0],
  [0, 1],
];

/** d seen on the plane of the face across `axis` that it points towards: that face, and d's coordinates (u, v) there. */
export function faceCoordinates(d, axis) {
  const major = Math.abs(d[axis]);
  const [i, j] = IN_PLANE[axis];
  return { face: 2 * axis + (d[axis] < 0 ? 1 : 0), u: d[i] / major, v: d[j] / major };
}

/** The face of the cube a direction points through, and its coordinates (u, v) on that face's plane. */
export function cubeFace(d) {
  const ax = Math.abs(d[0]);
  const ay = Math.abs(d[1]);
  const az = Math.abs(d[2]);
  return faceCoordinates(d, ax >= ay && ax >= az ? 0 : ay >= az ? 1 : 2);
}

const cellCoordinate = (u) => Math.min(STAR_CELLS - 1, Math.max(0, Math.floor(((u + 1) / 2) * STAR_CELLS)));

/** The row of cell row `cellRow`'s list that v falls in (twin: cellListRow), clamped to the list's rows. */
export function cellListRow(cellRow, v) {
  const bottom = -1 + (2 * cellRow) / STAR_CELLS - STAR_MARGIN;
  return Math.min(STAR_CELL_ROWS - 1, Math.max(0, Math.floor((v - bottom) / STAR_ROW_HEIGHT)));
}

/** A cell's index from its face, row and column: (face · STAR_CELLS + row) · STAR_CELLS + column. */
const cellIndex = (face, row, column) => (face * STAR_CELLS + row) * STAR_CELLS + column;

/** The index of the cell holding direction d. */
export function starCell(d) {
  const { face, u, v } = cubeFace(d);
  return cellIndex(face, cellCoordinate(v), cellCoordinate(u));
}

/**
 * How far the index's lists reach for a footprint of `radius` (radians on the
 * sky) round direction d: the footprint's extent on d's face plane, where the
 * gnomonic map stretches angles by at most 1 + u² + v² (10% spare for the
 * curvature across the footprint), over STAR_MARGIN. Below 1 every star of the
 * footprint is in d's cell.
 */
export function footprintReach(d, radius) {
  const { u, v } = cubeFace(d);
  return (1.1 * radius * (1 + u * u + v * v)) / STAR_MARGIN;
}

/**
 * Stars → { cells: Float32Array, per cell the first record of each of its
 * STAR_CELL_ROWS rows and the end of its last (STAR_CELL_ROWS + 1 numbers: an
 * R32F texel each), records: Float32Array (the direction x, y, z and u on the
 * cell's face: an RGBA32F texel per entry, in cell order, each cell's by row,
 * each row's by u), light: Float32Array (flux, temperature: an
 * RG32F texel per entry, read only for the stars a footprint holds), colour:
 * Float32Array (flux × planckChromaticity(temperature), the star's light as a
 * camera at rest sees it: an RGB32F texel per entry, so that such a camera's
 * pixels make no colour of their own), entries, maxCount }.
 */
export function buildStarIndex(stars) {
  // Each listing of a star in a cell is an entry: its cell, its star and its u on that cell's face.
  const cellCount = 6 * STAR_CELLS * STAR_CELLS;
  const rowCount = cellCount * STAR_CELL_ROWS; // what entryCell numbers: a cell's row
  const entryCell = [];
  const entryStar = [];
  const entryU = [];
  stars.forEach((star, index) => {
    const d = star.direction;
    for (let axis = 0; axis < 3; axis++) {
      // A star behind this face's plane's 45° cone can still lie within the margin of its edge cells.
      if (Math.abs(d[axis]) < 0.5) continue;
      const { face, u, v } = faceCoordinates(d, axis);
      if (Math.abs(u) > 1 + STAR_MARGIN || Math.abs(v) > 1 + STAR_MARGIN) continue;
      for (let row = cellCoordinate(v - STAR_MARGIN); row <= cellCoordinate(v + STAR_MARGIN); row++) {
        for (let column = cellCoordinate(u - STAR_MARGIN); column <= cellCoordinate(u + STAR_MARGIN); column++) {
          entryCell.push(cellIndex(face, row, column) * STAR_CELL_ROWS + cellListRow(row, v));
          entryStar.push(index);
          entryU.push(u);
        }
      }
    }
  });
  const entries = entryCell.length;
  const uOf = Float64Array.from(entryU);
  // The entries in the order of their cells' rows (a counting sort, which keeps the stars' order), then
  // each row's by u (an insertion sort: a row holds a few dozen, and it keeps equal u in the stars' order).
  const first = new Int32Array(rowCount + 1);
  for (const row of entryCell) first[row + 1] += 1;
  for (let row = 0; row < rowCount; row++) first[row + 1] += first[row];
  const order = new Int32Array(entries);
  const filled = first.slice(0, rowCount);
  entryCell.forEach((row, entry) => {
    order[filled[row]++] = entry;
  });
  for (let row = 0; row < rowCount; row++) {
    const start = first[row];
    const end = first[row + 1];
    for (let k = start + 1; k < end; k++) {
      const entry = order[k];
      const u = uOf[entry];
      let m = k;
      for (; m > start && uOf[order[m - 1]] > u; m--) order[m] = order[m - 1];
      order[m] = entry;
    }
  }
  const cells = new Float32Array((STAR_CELL_ROWS + 1) * cellCount);
  let maxCount = 0;
  for (let cell = 0; cell < cellCount; cell++) {
    for (let k = 0; k <= STAR_CELL_ROWS; k++) cells[(STAR_CELL_ROWS + 1) * cell + k] = first[STAR_CELL_ROWS * cell + k];
    maxCount = Math.max(maxCount, first[STAR_CELL_ROWS * (cell + 1)] - first[STAR_CELL_ROWS * cell]);
  }
  const records = new Float32Array(4 * entries);
  const light = new Float32Array(2 * entries);
  const colour = new Float32Array(3 * entries);
  // Each star's numbers, flat, once (most are listed in four cells).
  const star = new Float64Array(8 * stars.length);
  stars.forEach(({ direction, flux, temperature }, index) => {
    const c = planckChromaticity(temperature);
    star.set([direction[0], direction[1], direction[2], flux, temperature, flux * c[0], flux * c[1], flux * c[2]], 8 * index);
  });
  for (let at = 0; at < entries; at++) {
    const entry = order[at];
    const s = 8 * entryStar[entry];
    records[4 * at] = star[s];
    records[4 * at + 1] = star[s + 1];
    records[4 * at + 2] = star[s + 2];
    records[4 * at + 3] = uOf[entry];
    light[2 * at] = star[s + 3];
    light[2 * at + 1] = star[s + 4];
    colour[3 * at] = star[s + 5];
    colour[3 * at + 1] = star[s + 6];
    colour[3 * at + 2] = star[s + 7];
  }
  return { cells, records, light, colour, entries, maxCount };
}

/**
 * The stars listed in the cell of d whose u and v lie within `band` of d's
 * (all of them without one): [{ direction, flux, temperature, colour }], found
 * as both twins find them: in each row of the cell's list that the band of v
 * meets, by binary search on the row's sorted u.
 */
export function starsNear(index, d, band = Infinity) {
  const { face, u, v } = cubeFace(d);
  const cellRow = cellCoordinate(v);
  const cell = cellIndex(face, cellRow, cellCoordinate(u));
  const bounds = (STAR_CELL_ROWS + 1) * cell;
  const out = [];
  for (let row = cellListRow(cellRow, v - band); row <= cellListRow(cellRow, v + band); row++) {
    const end = index.cells[bounds + row + 1];
    let lo = index.cells[bounds + row];
    let hi = end;
    while (lo < hi) {
      const mid = (lo + hi) >> 1;
      if (index.records[4 * mid + 3] < u - band) lo = mid + 1;
      else hi = mid;
    }
    for (let k = lo; k < end && index.records[4 * k + 3] <= u + band; k++) {
      const r = index.records;
      const colour = [index.colour[3 * k], index.colour[3 * k + 1], index.colour[3 * k + 2]];
      out.push({ direction: [r[4 * k], r[4 * k + 1], r[4 * k + 2]], flux: index.light[2 * k], temperature: index.light[2 * k + 1], colour });
    }
  }
  return out;
}

/** The band of u and of v on d's face that a footprint of `radius` (radians) can reach: as footprintReach stretches it, in the face's units. */
export function footprintBand(d, radius) {
  return footprintReach(d, radius) * STAR_MARGIN;
}
