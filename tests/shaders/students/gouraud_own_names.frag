#version 330 core
// a student's Gouraud shading, the fragment stage: the colour as interpolated

in vec3 shade;

out vec4 outColor;

void main()
{
    outColor = vec4(shade, 1.0);
}
