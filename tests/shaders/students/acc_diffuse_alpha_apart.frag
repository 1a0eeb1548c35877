#version 330 core
// Lambert diffuse: a vec4 result whose alpha is set on its own line, then copied out

in vec3 vN;

uniform vec3 sunDirection;
uniform vec3 sunColour;
uniform vec3 albedo;

out vec4 frag_color;

void main() {
    vec3 N = normalize(vN);
    vec3 towardSun = -normalize(sunDirection);
    float cosTheta = max(dot(N, towardSun), 0.0);
    vec4 result = vec4(cosTheta * sunColour * albedo, 0.0);
    result.a = 1.0;
    frag_color = result;
}
