// Shader excerpts on the page are cut from the real sources.
import { describe, expect, it } from 'vitest';
import { extractFunction } from '../../src/page/excerpts.js';
import { SHADER_FILES } from '../../src/gl/program/shaderSource.js';

describe('shader excerpts', () => {
  it('cut a whole function, signature to closing brace', () => {
    const text = extractFunction(SHADER_FILES['plane.glsl'], 'rk4Step');
    expect(text.startsWith('vec2 rk4Step(vec2 s, float dphi) {')).toBe(true);
    expect(text.endsWith('}')).toBe(true);
    expect(SHADER_FILES['plane.glsl']).toContain(text);
  });

  it('fail loudly on a function that is not there', () => {
    expect(() => extractFunction(SHADER_FILES['plane.glsl'], 'noSuchThing')).toThrow(/no function noSuchThing/);
  });
});
