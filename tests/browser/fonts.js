// Which fonts drew the text of a page, asked of Chromium itself node by node
// (CSS.getPlatformFontsForNode, shadow roots included): the check that the
// article draws every glyph in a font it ships (scripts/page-fonts.mjs), so
// that a machine whose fonts differ draws the same page, and the goldens do
// not depend on what happens to be installed.

import { STACKS } from '../../scripts/page-fonts.mjs';

// The names Chromium reports are the fonts' own (their name tables): ours, their DejaVu
// symbols, and KaTeX's math fonts (bundled with it).
export const SHIPPED = [...Object.values(STACKS).map((stack) => stack.family), 'DejaVu', 'KaTeX_'];

/** Map of each font family that drew text on `page` (' (system)' appended when it is not a web font) to the first element it drew. */
export async function fontsUsed(page) {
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
  await cdp.detach();
  return used;
}
