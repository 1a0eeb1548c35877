#version 330 core
// A spot-light student who finds the light direction through a helper's out parameter and works out the ray
// from the lamp first.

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

void towards(in vec3 to, in vec3 from, out vec3 direction) {
    direction = normalize(to - from);
}

void main() {
    vec3 ray = normalize(P0 - lamp);
    vec3 n = normalize(N0);
    vec3 toLamp;
    towards(lamp, P0, toLamp);
    float lit = max(dot(n, toLamp), 0.0);
    vec3 axis = normalize(aim - lamp);
    float cosine = dot(axis, ray);
    float hard = cosine < arc ? 0.0 : 1.0;
    float ramp = (cosine - arc) / (1.0 - arc);
    float edge = clamp(ramp, 0.0, 1.0);
    float spot = soft ? edge : hard;
    vec3 base = ambientLight * albedo;
    vec3 lambert = spot * lit * lampColor * albedo;
    colorOut = vec4(base + lambert, 1.0);
}
