#version 330 core
// Gouraud shading, the fragment stage: the colour lit at the vertices arrives
// interpolated (smooth: perspective-correct) and is written as it came.
// shaderdbg inspect color --shader gouraud

in vec3 v_color;

out vec4 frag_color;

void main() {
    vec3 color = v_color;
    frag_color = vec4(color, 1.0);
}
