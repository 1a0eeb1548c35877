#version 330 core
// A Phong student whose helper's parameters carry the paper's names; main works the values out and passes them.

in vec3 vN;
in vec3 vP;
uniform vec3 lightPos;
uniform vec3 lightColor;
uniform vec3 eyePos;
uniform vec3 ambient;
uniform vec3 kd;
uniform vec3 ks;
uniform float shininess;
out vec4 outColor;

vec3 shade(vec3 normal, vec3 light_dir, float n_dot_l, float r_dot_v) {
    vec3 diffuse = n_dot_l * lightColor * kd;
    float spec_power = n_dot_l > 0.0 ? pow(r_dot_v, shininess) : 0.0;
    return ambient * kd + diffuse + spec_power * lightColor * ks;
}

void main() {
    vec3 N = normalize(vN);
    vec3 L = normalize(lightPos - vP);
    vec3 V = normalize(eyePos - vP);
    vec3 R = reflect(-L, N);
    float lambert = max(dot(N, L), 0.0);
    float highlight = max(dot(R, V), 0.0);
    outColor = vec4(shade(N, L, lambert, highlight), 1.0);
}
