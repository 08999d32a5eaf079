// Two builds from one config:
//   vite build             → dist/: the article site (index.html and its assets)
//   vite build --mode lib  → dist/lib/black-hole.js: the renderer as one
//                            self-contained ES module (twgl and the shaders inlined)
import { defineConfig } from 'vite';

export default defineConfig(({ mode }) => {
  if (mode === 'lib') {
    return {
      publicDir: false,
      build: {
        outDir: 'dist/lib',
        emptyOutDir: true,
        minify: false,
        lib: { entry: 'src/index.js', formats: ['es'], fileName: () => 'black-hole.js' },
      },
    };
  }
  return {
    base: './',
    build: { outDir: 'dist', emptyOutDir: true },
    test: {
      testTimeout: 120000,
      hookTimeout: 120000,
      // Unit tests run in Node alone; the browser and stability suites share one
      // Chromium and one static server, started by the global setup.
      projects: [
        { extends: true, test: { name: 'unit', include: ['tests/unit/**/*.test.js'] } },
        { extends: true, test: { name: 'browser', include: ['tests/browser/**/*.test.js', 'tests/stability/**/*.test.js'], globalSetup: ['tests/browser/setup.js'] } },
      ],
    },
  };
});
