#version 100
#extension GL_OES_standard_derivatives : enable
precision mediump float;
varying vec2 v_uv;
uniform float u_gain;
uniform sampler2D u_tex;
void main() {
    vec4 texel = texture2D(u_tex, v_uv);
    float ramp = v_uv.x * u_gain;
    float slope = dFdx(ramp);
    gl_FragColor = vec4(ramp, texel.g, slope, 1.0);
}
