// The embeddable renderer's public interface; dist/lib/black-hole.js is this
// module bundled. Loading it in a browser defines <black-hole-view>.

import { defineBlackHoleView } from './gl/element/element.js';

export { createBlackHole, WebGLUnavailableError } from './gl/renderer.js';
export { ShaderCompileError } from './gl/program/program.js';
export { configure, memoryUsage } from './gl/page/pageBudget.js';
export { DEFAULT_MEMORY_BUDGET } from './gl/page/memoryBudget.js';
export { DEFAULT_OPTIONS, EFFECT_NAMES, EFFECT_DEFAULTS, OUTPUTS } from './physics/scene.js';
export { PRESET_NAMES, QUALITY_PRESETS } from './physics/presets.js';
export { defineBlackHoleView };

defineBlackHoleView();
