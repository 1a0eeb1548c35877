#version 330 core
#define EXPONENT shine
// A Blinn-Phong student with a macro, a helper that shades what main hands it, a sum written a term a line and
// two declarations on one line.

in vec3 normalIn;
in vec3 worldPos;
uniform vec3 lampPos; uniform vec3 lampColor;
uniform vec3 viewerPos;
uniform vec3 ambientTerm;
uniform vec3 baseColor; uniform vec3 glossColor;
uniform float shine;
out vec4 pixel;

vec4 shade(vec3 nrm, vec3 toLamp, vec3 toViewer) {
    vec3 halfway = normalize(toLamp + toViewer);
    float lit = max(dot(nrm, toLamp), 0.0);
    float gloss = max(dot(nrm, halfway), 0.0);
    float power = lit > 0.0 ? pow(gloss, EXPONENT) : 0.0;
    vec3 sum = ambientTerm * baseColor
             + lit * lampColor * baseColor
             + power * lampColor * glossColor;
    return vec4(sum, 1.0);
}

void main() {
    vec3 n = normalize(normalIn); vec3 l = normalize(lampPos - worldPos);
    vec3 v = normalize(viewerPos - worldPos);
    pixel = shade(n, l, v);
}
