// Types of 'interstellar-black-hole/shaders': the GLSL sources, for porting
// the shader elsewhere.

import type { BlackHoleOptions } from './index.js';

/** The source files of shaders/ by name ('main.frag', 'plane.glsl', …), unassembled. */
export const SHADER_FILES: Readonly<Record<string, string>>;
/** `name` with its `#include "…"` lines replaced by the named files, each pasted once. */
export function resolveIncludes(name: string, sources?: Readonly<Record<string, string>>): string;
/**
 * The program the renderer compiles for `options`: the vertex and the assembled fragment source, its define header and key,
 * and the values it gives the step rule's uniforms (uStepFactor, uMaxSteps, and uStepFloor, or uMinStep, uMaxStep, uDiskStep),
 * which are the preset's numbers: presets of one march share a program.
 */
export function shaderSources(options?: BlackHoleOptions): { vertex: string; fragment: string; defines: string; key: string; stepUniforms: Readonly<Record<string, number>> };
