#version 120
// A GLSL 1.x Gouraud fragment stage: the interpolated colour.
varying vec3 shade;

void main() {
    gl_FragColor = vec4(shade, 1.0);
}
