#version 330 core
// A spot-light student who works out the ray from the lamp before the light direction.

in vec3 N0;
in vec3 P0;
uniform vec3 lamp;
uniform vec3 aim;
uniform float arc;
uniform bool soft;
uniform vec3 lampColor;
uniform vec3 ambientLight;
uniform vec3 albedo;
out vec4 colorOut;

void main() {
    vec3 base = ambientLight * albedo;
    vec3 ray = normalize(P0 - lamp);
    vec3 n = normalize(N0);
    vec3 toLamp = normalize(lamp - P0);
    float lit = max(dot(n, toLamp), 0.0);
    vec3 axis = normalize(aim - lamp);
    float cosine = dot(axis, ray);
    float hard = cosine < arc ? 0.0 : 1.0;
    float ramp = (cosine - arc) / (1.0 - arc);
    float edge = clamp(ramp, 0.0, 1.0);
    float spot = soft ? edge : hard;
    vec3 lambert = spot * lit * lampColor * albedo;
    vec3 total = base + lambert;
    colorOut = vec4(total, 1.0);
}
