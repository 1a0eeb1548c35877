#version 330 core
in vec3 v_smooth;
flat in vec3 v_flat;
noperspective in vec3 v_linear;
out vec4 frag;
void main() {
    vec3 sum = v_smooth + v_flat + v_linear;
    frag = vec4(sum, 1.0);
}
