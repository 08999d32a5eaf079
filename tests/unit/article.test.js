// The article's text: our own words (no run of eight words shared with the
// seed tutorial, counted through hashed shingles in tests/fixtures, made by
// scripts/seed-shingles.mjs), figures numbered in reading order, and the
// figures that carry the argument outside collapsed asides.

import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { articleBlocks } from './articleText.js';
import { SHINGLE_WORDS, shingles } from './shingles.js';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const html = fs.readFileSync(path.join(ROOT, 'index.html'), 'utf8');
const seed = JSON.parse(fs.readFileSync(path.join(ROOT, 'tests/fixtures/seed-shingles.json'), 'utf8'));

describe('the article', () => {
  it(`shares no run of ${SHINGLE_WORDS} words with the seed tutorial (headings may keep the seed's)`, () => {
    expect(seed.words).toBe(SHINGLE_WORDS);
    const seedRuns = new Set(seed.hashes);
    const shared = [];
    for (const block of articleBlocks(html.replace(/<h[1-6][\s\S]*?<\/h[1-6]>/g, ' '))) {
      for (const [hash, run] of shingles(block)) if (seedRuns.has(hash)) shared.push(run);
    }
    expect(shared).toEqual([]);
    expect(articleBlocks(html).join(' ').split(' ').length).toBeGreaterThan(3000); // the prose is all there
  });

  it('numbers every figure in reading order', () => {
    const figures = [...html.matchAll(/<figure id="([^"]+)"[\s\S]*?<\/figure>/g)];
    const numbers = figures.map((m) => Number(/<strong>Figure (\d+)\.<\/strong>/.exec(m[0])?.[1]));
    expect(numbers).toEqual(figures.map((_, i) => i + 1));
    // Every "Figure n" the prose mentions exists.
    for (const m of html.matchAll(/Figures? (\d+)(?: and (\d+))?/g)) {
      for (const n of [m[1], m[2]].filter(Boolean)) expect(Number(n)).toBeLessThanOrEqual(figures.length);
    }
  });

  it('keeps every figure out of the collapsed asides', () => {
    for (const aside of html.matchAll(/<details class="aside">[\s\S]*?<\/details>/g)) expect(aside[0]).not.toContain('<figure');
  });
});
