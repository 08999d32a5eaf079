#version 300 es
// One triangle that covers the whole viewport; the fragment shader does the work.
in vec2 position;
void main() {
  gl_Position = vec4(position, 0.0, 1.0);
}
