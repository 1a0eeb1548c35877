#version 330 core
// a student's grayscale: own names, a helper for the luminance
in vec2 uv;
uniform sampler2D image;
out vec4 result;

float luminance(vec3 rgb) { return dot(rgb, vec3(0.299, 0.587, 0.114)); }

void main() {
    vec4 px = texture(image, uv);
    float y = luminance(px.rgb);
    result = vec4(vec3(y), px.a);
}
