// The article's own fonts, so that it (and every golden image of it) looks the
// same on every machine whatever fonts that machine has. Three families from
// npm (@fontsource, SIL OFL), each cut down at build time to the characters the
// page's sources can show, as woff2; the few symbols those families lack (→, √,
// ∝, ⌘, ▲, ⁴, ₀, …) come from a DejaVu face cut down to exactly those. What
// the page may render in no font of its own is checked in the browser
// (tests/browser/fonts.test.js asks Chromium which fonts drew every text node).
//
// Used as a Vite plugin (vite.config.js): `import 'virtual:page-fonts.css'`
// loads the @font-face rules and the --font-serif/--font-sans/--font-mono
// stacks; the subset files are written to node_modules/.cache/page-fonts/
// before the build (or the dev server) starts, and Vite bundles them as assets.

import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { createRequire } from 'node:module';
import subsetFont from 'subset-font';
import fontverter from 'fontverter';
import { Blob, Face } from 'harfbuzzjs';

const require = createRequire(import.meta.url);
const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const CACHE = path.join(ROOT, 'node_modules/.cache/page-fonts');
const VIRTUAL = 'virtual:page-fonts.css';

/** Where the page's text comes from: the article, its scripts, its figures, the element's messages. */
const TEXT_SOURCES = ['index.html', 'src', 'figures'];

/**
 * The three stacks the page's CSS uses. `faces` are the weights and styles it
 * sets (strong and headings bold, em italic, the asides' summaries 600); each
 * face is built from the @fontsource slices that hold the page's characters.
 */
export const STACKS = Object.freeze({
  serif: { family: 'Source Serif 4', package: 'source-serif-4', faces: ['400-normal', '400-italic', '700-normal'], symbols: ['dejavu-serif'], generic: 'serif' },
  sans: { family: 'Source Sans 3', package: 'source-sans-3', faces: ['400-normal', '600-normal'], symbols: ['dejavu-sans'], generic: 'sans-serif' },
  mono: { family: 'Source Code Pro', package: 'source-code-pro', faces: ['400-normal'], symbols: ['dejavu-mono', 'dejavu-sans'], generic: 'monospace' },
});
const SLICES = ['latin', 'latin-ext', 'greek'];
const symbolFamily = (stack) => `Page Symbols ${stack[0].toUpperCase()}${stack.slice(1)}`;

function walk(entry) {
  const full = path.join(ROOT, entry);
  if (fs.statSync(full).isFile()) return [full];
  return fs.readdirSync(full, { withFileTypes: true }).flatMap((d) => (d.isDirectory() ? walk(path.join(entry, d.name)) : /\.(js|mjs|html|css)$/.test(d.name) ? [path.join(full, d.name)] : []));
}

/** Every character the page can show: printable ASCII and each other character its sources hold (code points, sorted). */
export function pageCharacters() {
  const set = new Set();
  for (let c = 0x20; c < 0x7f; c++) set.add(c);
  set.add(0xa0); // &nbsp; and the no-break spaces Intl and the typesetting insert
  for (const file of TEXT_SOURCES.flatMap(walk)) {
    for (const ch of fs.readFileSync(file, 'utf8')) {
      const c = ch.codePointAt(0);
      // Letters, marks, numbers, punctuation and symbols; not controls, not the emoji planes.
      if (c > 0x7e && c < 0x10000 && /[\p{L}\p{M}\p{N}\p{P}\p{S}\p{Zs}]/u.test(ch)) set.add(c);
    }
  }
  return [...set].sort((a, b) => a - b);
}

const fontFile = (pkg, slice, face) => require.resolve(`@fontsource/${pkg}/files/${pkg}-${slice}-${face}.woff2`);

async function unicodesOf(woff2) {
  const sfnt = await fontverter.convert(woff2, 'truetype');
  const face = new Face(new Blob(sfnt), 0);
  return new Set(face.collectUnicodes());
}

/** unicode-range of sorted code points, runs of consecutive ones as U+XXXX-YYYY. */
function range(codes) {
  const hex = (c) => c.toString(16).toUpperCase().padStart(4, '0');
  const runs = [];
  for (const c of codes) {
    const last = runs[runs.length - 1];
    if (last && c === last[1] + 1) last[1] = c;
    else runs.push([c, c]);
  }
  return runs.map(([a, b]) => (a === b ? `U+${hex(a)}` : `U+${hex(a)}-${hex(b)}`)).join(', ');
}

/**
 * Builds the subsets into the cache and returns { css, coverage }: coverage
 * maps each stack to the code points its faces draw (the primary family's
 * and its symbols'), the same in every face of the stack.
 */
export async function buildPageFonts(outDir = CACHE) {
  const wanted = pageCharacters();
  fs.mkdirSync(outDir, { recursive: true });
  const rules = [];
  const coverage = {};
  const stacks = [];
  for (const [name, stack] of Object.entries(STACKS)) {
    let covered = null;
    for (const face of stack.faces) {
      const [weight, style] = face.split('-');
      const drawn = new Set();
      for (const slice of SLICES) {
        let source;
        try {
          source = fs.readFileSync(fontFile(stack.package, slice, face));
        } catch {
          continue; // this family has no such slice
        }
        const has = await unicodesOf(source);
        const codes = wanted.filter((c) => has.has(c) && !drawn.has(c));
        if (codes.length === 0) continue;
        codes.forEach((c) => drawn.add(c));
        const file = `${stack.package}-${slice}-${face}.woff2`;
        fs.writeFileSync(path.join(outDir, file), await subsetFont(source, String.fromCodePoint(...codes), { targetFormat: 'woff2' }));
        rules.push(`@font-face { font-family: '${stack.family}'; font-style: ${style}; font-weight: ${weight}; font-display: block; src: url('./${file}') format('woff2'); unicode-range: ${range(codes)}; }`);
      }
      // A character the family draws in one face but not another would change font with the weight: keep the intersection.
      covered = covered ? new Set([...covered].filter((c) => drawn.has(c))) : drawn;
    }
    // What the family lacks, from DejaVu faces (the first that has it) for every weight and style: no faux bold of a symbol.
    const symbols = [];
    for (const pkg of stack.symbols) {
      const source = fs.readFileSync(fontFile(pkg, 'latin', '400-normal'));
      const has = await unicodesOf(source);
      const codes = wanted.filter((c) => !covered.has(c) && !symbols.includes(c) && has.has(c));
      if (codes.length === 0) continue;
      symbols.push(...codes);
      const file = `${pkg}-symbols-${name}.woff2`;
      fs.writeFileSync(path.join(outDir, file), await subsetFont(source, String.fromCodePoint(...codes), { targetFormat: 'woff2' }));
      rules.push(`@font-face { font-family: '${symbolFamily(name)}'; font-style: normal; font-weight: 100 900; font-display: block; src: url('./${file}') format('woff2'); unicode-range: ${range(codes)}; }`);
    }
    coverage[name] = [...covered, ...symbols].sort((a, b) => a - b);
    stacks.push(`  --font-${name}: '${stack.family}', '${symbolFamily(name)}', ${stack.generic};`);
  }
  const css = `/* Generated by scripts/page-fonts.mjs: the page's fonts, subset to its characters. */\n${rules.join('\n')}\n:root {\n${stacks.join('\n')}\n}\n`;
  fs.writeFileSync(path.join(outDir, 'fonts.css'), css);
  fs.writeFileSync(path.join(outDir, 'coverage.json'), JSON.stringify(coverage));
  return { css, coverage };
}

let built = null; // one build a process, however many Vite configs (vitest's projects) load the plugin

/** The Vite plugin: builds the subsets once when the build or the dev server starts (not under vitest: its tests read dist/). */
export function pageFonts() {
  return {
    name: 'page-fonts',
    async buildStart() {
      if (process.env.VITEST) return;
      built ??= buildPageFonts();
      await built;
    },
    resolveId(id) {
      return id === VIRTUAL ? path.join(CACHE, 'fonts.css') : null;
    },
  };
}
