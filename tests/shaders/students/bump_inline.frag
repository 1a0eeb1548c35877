#version 330 core
// A bump-mapping student who writes the highlight in one long line.

in vec2 uv;
in vec3 toLight;
in vec3 toEye;
in vec4 tint;
uniform sampler2D bumps;
uniform vec3 shineColor;
uniform float shine;
out vec4 pixel;

void main() {
    vec3 texel = texture(bumps, uv).rgb;
    vec3 bumped = (texel - 0.5) * 2.0;
    vec3 n = normalize(bumped);
    vec3 l = normalize(toLight);
    vec3 e = normalize(toEye);
    float lambert = max(dot(l, n), 0.0);
    float highlight = lambert > 0.0 ? pow(max(dot(n, normalize(l + e)), 0.0), shine) : 0.0;
    pixel = vec4(lambert * tint.rgb + highlight * shineColor, tint.a);
}
