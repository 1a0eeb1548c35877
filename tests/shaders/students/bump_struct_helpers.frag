#version 330 core
// A bump-mapping student who gathers the vectors in a struct a helper fills, and hands the struct, under the same
// name, to the helper that works out the highlight.

in vec2 uv;
in vec3 toLight;
in vec3 toEye;
in vec4 tint;
uniform sampler2D bumps;
uniform vec3 shineColor;
uniform float shine;
out vec4 pixel;

struct Frame {
    vec3 n;
    vec3 l;
    vec3 e;
};

Frame gather(vec2 at) {
    Frame f;
    vec3 texel = texture(bumps, at).rgb;
    f.n = normalize((texel - 0.5) * 2.0);
    f.l = normalize(toLight);
    f.e = normalize(toEye);
    return f;
}

float highlight(Frame f, float power) {
    vec3 h = normalize(f.l + f.e);
    return pow(max(dot(f.n, h), 0.0), power);
}

void main() {
    Frame f = gather(uv);
    float lambert = max(dot(f.l, f.n), 0.0);
    float spec = lambert > 0.0 ? highlight(f, shine) : 0.0;
    pixel = vec4(lambert * tint.rgb + spec * shineColor, tint.a);
}
