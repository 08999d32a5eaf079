// 'interstellar-black-hole/shaders': the GLSL sources, for people who port the
// shader to another engine. SHADER_FILES are the small files of shaders/ as
// they are; shaderSources(options) is the exact program the renderer compiles
// for those options (the generated define header, then main.frag with its
// includes). The uniforms it reads are listed in shaders/uniforms.glsl; the
// step rule's among them come with it, the preset's numbers.

import { sceneDefines } from './gl/program/defines.js';
import { stepUniforms } from './gl/frame/uniforms.js';
import { resolveScene } from './physics/scene.js';
import { SHADER_FILES, fragmentSource, resolveIncludes, vertexSource } from './gl/program/shaderSource.js';

export { SHADER_FILES, resolveIncludes };

/**
 * { vertex, fragment, defines, key, stepUniforms } of the program createBlackHole would compile for
 * `options`; stepUniforms: the values it gives the step rule's uniforms (uStepFactor, uMaxSteps, …).
 */
export function shaderSources(options = {}) {
  const scene = resolveScene(options);
  const { header, key } = sceneDefines(scene);
  return { vertex: vertexSource(), fragment: fragmentSource(header), defines: header, key, stepUniforms: stepUniforms(scene.quality) };
}
