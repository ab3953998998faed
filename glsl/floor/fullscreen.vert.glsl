// One triangle that covers the viewport; no vertex attributes.
// Host inputs: SREFL_HOST_VERTEX_ID (gl_VertexID, or Vulkan's gl_VertexIndex).
void main() {
    vec2 p = vec2((SREFL_HOST_VERTEX_ID << 1) & 2, SREFL_HOST_VERTEX_ID & 2);
    gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
}
