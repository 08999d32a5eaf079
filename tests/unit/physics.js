// The physics core as the tests see it, plus the vector helpers they use.
export * from '../../src/physics/index.js';
export { cross, dot, normalize } from '../../src/physics/vec3.js';
