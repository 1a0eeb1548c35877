#version 330 core
// A triangle with a different w at each corner, so smooth and noperspective differ.
in vec3 a_position;
in float a_w;
in vec3 a_color;
out vec3 v_smooth;
flat out vec3 v_flat;
noperspective out vec3 v_linear;
void main() {
    v_smooth = a_color;
    v_flat = a_color;
    v_linear = a_color;
    gl_Position = vec4(a_position.xy * a_w, 0.0, a_w);
}
