#version 330 core
// a student's grayscale: the channels averaged, not weighted by the eye's sensitivity

in vec2 uv;

uniform sampler2D photo;

out vec4 fragColour;

float luminance(vec3 c)
{
    return (c.r + c.g + c.b) / 3.0;
}

void main()
{
    vec4 rgba = texture(photo, uv);
    float lum = luminance(rgba.rgb);
    fragColour = vec4(lum, lum, lum, rgba.a);
}
