// Counts the GL objects created and deleted through every WebGL2 context on a
// test page, so tests can check that dispose() frees all it made.
const live = { Program: 0, Shader: 0, Buffer: 0, VertexArray: 0, Texture: 0, Framebuffer: 0 };
for (const kind of Object.keys(live)) {
  const proto = WebGL2RenderingContext.prototype;
  const create = proto[`create${kind}`];
  const remove = proto[`delete${kind}`];
  proto[`create${kind}`] = function (...args) { live[kind]++; return create.apply(this, args); };
  proto[`delete${kind}`] = function (object) { if (object) live[kind]--; return remove.call(this, object); };
}
export const liveObjects = () => ({ ...live });
