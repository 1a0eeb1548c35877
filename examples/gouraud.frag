#version 330 core
in vec3 v_color;
out vec4 frag;
void main() {
    vec3 color = v_color;
    frag = vec4(color, 1.0);
}
