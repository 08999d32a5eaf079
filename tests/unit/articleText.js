// The article's prose as a reader reads it, block by block: index.html
// without markup, code or formulas (formulas sit in data-tex attributes,
// code in <pre>/<code>). Each paragraph, caption, heading or table cell is
// its own block, so no run of words is counted across two of them.

const BLOCK = /<\/?(p|h[1-6]|figcaption|summary|li|td|th|div|section|figure|header|details|table|tr)\b[^>]*>/g;

export function articleBlocks(html) {
  return html
    .replace(/<(script|style|pre|code)[\s\S]*?<\/\1>/g, ' ')
    .replace(BLOCK, '\n')
    .replace(/<[^>]+>/g, ' ')
    .replace(/&nbsp;/g, ' ')
    .replace(/&amp;/g, '&')
    .replace(/&[a-z]+;/g, ' ')
    .split('\n')
    .map((block) => block.replace(/\s+/g, ' ').trim())
    .filter(Boolean);
}
