#version 330 core
// A spot-light student who normalizes the normal where the cosine needs it, inside the dot product.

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
    vec3 toLamp = normalize(lamp - P0);
    float lit = max(dot(normalize(N0), toLamp), 0.0);
    vec3 axis = normalize(aim - lamp);
    vec3 ray = normalize(P0 - lamp);
    float cosine = dot(axis, ray);
    float spot = soft ? clamp((cosine - arc) / (1.0 - arc), 0.0, 1.0) : (cosine < arc ? 0.0 : 1.0);
    colorOut = vec4(ambientLight * albedo + spot * lit * lampColor * albedo, 1.0);
}
