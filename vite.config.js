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
      include: ['tests/**/*.test.js'],
      globalSetup: ['tests/browser/setup.js'],
      testTimeout: 120000,
      hookTimeout: 120000,
    },
  };
});
