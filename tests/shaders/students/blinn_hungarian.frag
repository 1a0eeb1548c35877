#version 330 core
// A correct Blinn-Phong with Hungarian-prefixed names: matched by what each input does.
in vec3 v3Normal;
in vec3 v3Position;
uniform vec3 g_v3LightPos;
uniform vec3 g_v3LightColor;
uniform vec3 g_v3EyePos;
uniform vec3 g_v3Ambient;
uniform vec3 g_v3Kd;
uniform vec3 g_v3Ks;
uniform float g_fShininess;
out vec4 v4FragColor;
void main() {
    vec3 v3N = normalize(v3Normal);
    vec3 v3L = normalize(g_v3LightPos - v3Position);
    vec3 v3V = normalize(g_v3EyePos - v3Position);
    vec3 v3H = normalize(v3L + v3V);
    float fNdotL = max(dot(v3N, v3L), 0.0);
    float fNdotH = max(dot(v3N, v3H), 0.0);
    vec3 v3Amb = g_v3Ambient * g_v3Kd;
    vec3 v3Dif = fNdotL * g_v3LightColor * g_v3Kd;
    float fSpec = fNdotL > 0.0 ? pow(fNdotH, g_fShininess) : 0.0;
    vec3 v3Spe = fSpec * g_v3LightColor * g_v3Ks;
    vec3 v3Color = v3Amb + v3Dif + v3Spe;
    v4FragColor = vec4(v3Color, 1.0);
}
