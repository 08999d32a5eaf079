// The article draws every glyph in a font it ships (scripts/page-fonts.mjs):
// Chromium itself is asked, node by node, which fonts drew the text
// (CSS.getPlatformFontsForNode), so a machine whose fonts differ draws the same
// page, and the goldens do not depend on what happens to be installed.

import fs from 'node:fs';
import path from 'node:path';
import { describe, expect, it } from 'vitest';
import { connect, trackProblems } from './harness.js';
import { DESKTOP, drawFigures, figureIds, openArticle } from './article.js';
import { ROOT } from './server.js';
import { STACKS, pageCharacters } from '../../scripts/page-fonts.mjs';

// The names Chromium reports are the fonts' own (their name tables): ours, their DejaVu
// symbols, and KaTeX's math fonts (bundled with it).
const SHIPPED = [...Object.values(STACKS).map((stack) => stack.family), 'DejaVu', 'KaTeX_'];

describe('the page\'s own fonts', () => {
  it('cover every character its sources hold, in every stack', () => {
    const coverage = JSON.parse(fs.readFileSync(path.join(ROOT, 'node_modules/.cache/page-fonts/coverage.json'), 'utf8'));
    const wanted = pageCharacters();
    for (const stack of Object.keys(STACKS)) {
      const has = new Set(coverage[stack]);
      expect(wanted.filter((c) => !has.has(c)).map((c) => String.fromCodePoint(c)), stack).toEqual([]);
    }
  });

  it('draw every text node of the article, its figures and its views: no system font', async () => {
    const browser = await connect();
    const page = await browser.newPage();
    const problems = trackProblems(page);
    try {
      await openArticle(page, DESKTOP, '?quality=draft');
      await drawFigures(page, await figureIds(page));
      const cdp = await page.createCDPSession();
      await cdp.send('DOM.enable');
      await cdp.send('CSS.enable');
      const { nodes } = await cdp.send('DOM.getFlattenedDocument', { depth: -1, pierce: true });
      const byId = new Map(nodes.map((n) => [n.nodeId, n]));
      // The elements that hold text of their own (a text node with more than white space).
      const holders = new Set(nodes.filter((n) => n.nodeType === 3 && n.nodeValue.trim() && byId.get(n.parentId)?.nodeType === 1).map((n) => n.parentId));
      // KaTeX's MathML copy of each formula is for screen readers: clipped to nothing, never painted.
      const inMathML = (node) => {
        for (let n = node; n; n = byId.get(n.parentId)) if (n.nodeName.toLowerCase() === 'math') return true;
        return false;
      };
      const used = new Map();
      for (const nodeId of holders) {
        const parent = byId.get(nodeId);
        if (['SCRIPT', 'STYLE', 'TITLE', 'NOSCRIPT'].includes(parent.nodeName) || inMathML(parent)) continue;
        const { fonts } = await cdp.send('CSS.getPlatformFontsForNode', { nodeId });
        for (const font of fonts) {
          const key = `${font.familyName}${font.isCustomFont ? '' : ' (system)'}`;
          if (!used.has(key)) used.set(key, parent.nodeName);
        }
      }
      const families = [...used.keys()];
      expect(families.filter((f) => f.endsWith('(system)')), JSON.stringify(Object.fromEntries(used))).toEqual([]);
      expect(families.filter((f) => !SHIPPED.some((name) => f.startsWith(name)))).toEqual([]);
      for (const name of SHIPPED) expect(families.some((f) => f.startsWith(name)), name).toBe(true);
      expect(problems).toEqual([]);
    } finally {
      await page.close();
      await browser.disconnect();
    }
  });
});
