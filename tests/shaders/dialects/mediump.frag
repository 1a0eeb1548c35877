#version 300 es
// Formulas whose mediump results a 16-bit GPU rounds: checked against numpy's float16.
precision mediump float;
in float x;
uniform highp float h;
out vec4 o;
void main() {
    float y = x * x + 1.0;
    float far = x * 300.0 * x;
    highp float exact = h * h + 1.0;
    float w = x;
    w += 0.1;
    float r = sqrt(x);
    float mixed = h * x;
    o = vec4(y, far, exact, w + r + mixed);
}
