#version 330 core
// Flat shading, the fragment stage: the colour arrives `flat` (the provoking vertex's,
// the same at every fragment of a triangle) and is written as it came.
// shaderdbg inspect color --shader flat_shading

flat in vec3 v_color;

out vec4 frag_color;

void main() {
    vec3 color = v_color;
    frag_color = vec4(color, 1.0);
}
