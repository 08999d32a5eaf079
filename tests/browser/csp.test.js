// A guest on a strict page: a host page and the article served under a
// Content-Security-Policy that allows nothing inline and nothing from elsewhere
// (STRICT_CSP in tests/browser/server.js). No securitypolicyviolation event; the
// element styled (its sheet is a constructed one, which no policy refuses) and
// drawing; the article's fonts load as files, not as data: URLs.

import { describe, expect, it } from 'vitest';
import { inject } from 'vitest';
import { connect } from './harness.js';

/** Opens `path` under the strict policy, every violation recorded from before the page's first script. */
async function openStrict(browser, path) {
  const page = await browser.newPage();
  const problems = [];
  page.on('pageerror', (error) => problems.push(`pageerror: ${error.message}`));
  await page.evaluateOnNewDocument(() => {
    window.violations = [];
    document.addEventListener('securitypolicyviolation', (event) => window.violations.push(`${event.violatedDirective}: ${event.blockedURI}`));
  });
  const response = await page.goto(`${inject('serverUrl')}${path}${path.includes('?') ? '&' : '?'}csp=strict`);
  expect(response.headers()['content-security-policy']).toContain("style-src 'self'");
  return { page, problems };
}

const drawnView = (selector) => `(() => { const v = document.querySelector('${selector}'); return v && v.state === 'ready' && v.renderer.stats.frames > 0; })()`;

describe('a page with a strict Content-Security-Policy', () => {
  it('hosts the element, styled and drawing, with no violation', async () => {
    const browser = await connect();
    const { page, problems } = await openStrict(browser, '/tests/pages/strict-host.html');
    try {
      await page.waitForFunction(drawnView('#view'));
      // Styled: the sheet sets the host's display and the view's size from it.
      const styled = await page.$eval('#view', (el) => ({ display: getComputedStyle(el).display, canvas: el.shadowRoot.querySelector('canvas').getBoundingClientRect().width, sheets: el.shadowRoot.adoptedStyleSheets.length, inline: el.shadowRoot.querySelectorAll('style').length }));
      expect(styled.display).toBe('block');
      expect(styled.canvas).toBeGreaterThan(100);
      expect([styled.sheets, styled.inline]).toEqual([1, 0]);
      expect(await page.evaluate(() => window.violations)).toEqual([]);
      expect(problems).toEqual([]);
    } finally {
      await page.close();
      await browser.disconnect();
    }
  });

  it('serves the article with no violation: its fonts as files, its math typeset, its hero drawing', async () => {
    const browser = await connect();
    const { page, problems } = await openStrict(browser, '/dist/index.html');
    try {
      await page.emulateMediaFeatures([{ name: 'prefers-reduced-motion', value: 'reduce' }]);
      await page.waitForFunction(drawnView('#hero-view'));
      await page.evaluate(() => document.fonts.ready);
      const fonts = await page.evaluate(() => [...document.fonts].filter((f) => f.status === 'loaded').length);
      expect(fonts).toBeGreaterThan(3);
      expect(await page.evaluate(() => document.querySelectorAll('.katex').length)).toBeGreaterThan(20);
      expect(await page.evaluate(() => window.violations)).toEqual([]);
      expect(problems).toEqual([]);
    } finally {
      await page.close();
      await browser.disconnect();
    }
  });
});
