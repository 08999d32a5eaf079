// Builds from one config:
//   vite build                     → dist/: the article site (index.html and its assets)
//   vite build --mode lib          → dist/lib/black-hole.js: the renderer as one
//                                    self-contained ES module (twgl and the shaders inlined)
//   vite build --mode lib-physics  → dist/lib/physics.js: the CPU twin, for Node or a browser
//   vite build --mode lib-shaders  → dist/lib/shaders.js: the GLSL sources, for porters
// `npm run build:lib` runs the three library builds; each file stands alone but
// for the baked sky (scripts/sky-data.mjs), which the renderer loads from beside itself.
import { defineConfig } from 'vite';
import { figureData } from './scripts/figure-data.mjs';
import { pageFonts } from './scripts/page-fonts.mjs';
import { skyData } from './scripts/sky-data.mjs';

const LIBRARIES = {
  // The renderer finds the baked sky beside itself (new URL('./sky.bin', import.meta.url)): emitted there, not inlined.
  lib: { entry: 'src/index.js', fileName: 'black-hole.js', empty: true, plugins: [skyData()] },
  'lib-physics': { entry: 'src/physics/index.js', fileName: 'physics.js', empty: false },
  'lib-shaders': { entry: 'src/shaders.js', fileName: 'shaders.js', empty: false },
};

export default defineConfig(({ mode }) => {
  const library = LIBRARIES[mode];
  if (library) {
    return {
      publicDir: false,
      plugins: library.plugins ?? [],
      build: {
        outDir: 'dist/lib',
        emptyOutDir: library.empty,
        minify: false,
        lib: { entry: library.entry, formats: ['es'], fileName: () => library.fileName },
      },
    };
  }
  return {
    base: './',
    // The article's own fonts, subset to its characters (scripts/page-fonts.mjs), and the
    // figures' fixed numbers, computed at build time (scripts/figure-data.mjs).
    plugins: [pageFonts(), figureData(), skyData({ into: 'assets' })],
    // Fonts as files, never inlined as data: URLs, which a page's policy (font-src 'self') refuses.
    build: { outDir: 'dist', emptyOutDir: true, assetsInlineLimit: (file) => (/\.(woff2?|ttf)$/.test(file) ? false : undefined) },
    test: {
      testTimeout: 120000,
      hookTimeout: 120000,
      // Three files at a time on two cores: a browser file spends much of its time waiting on
      // Chromium (whose GPU process is SwiftShader, on the CPU), so the cores stay busy; each
      // page has a window of its own (tests/browser/harness.js), so none is a hidden tab.
      maxWorkers: 3,
      // Unit tests run in Node alone; the browser and stability suites share one
      // Chromium and one static server, started by the global setup.
      projects: [
        { extends: true, test: { name: 'unit', include: ['tests/unit/**/*.test.js'] } },
        { extends: true, test: { name: 'browser', include: ['tests/browser/**/*.test.js', 'tests/stability/**/*.test.js'], globalSetup: ['tests/browser/setup.js'] } },
      ],
    },
  };
});
