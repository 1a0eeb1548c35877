#version 330 core
// a student's Phong: the highlight is added in a block that runs only where the surface is lit
in vec3 worldN;
in vec3 worldP;

uniform vec3 lightAt;
uniform vec3 lightRGB;
uniform vec3 viewerAt;
uniform vec3 ambientRGB;
uniform vec3 baseRGB;
uniform vec3 shineRGB;
uniform float hardness;

out vec4 colourOut;

void main()
{
    vec3 n = normalize(worldN);
    vec3 toLight = normalize(lightAt - worldP);
    vec3 toViewer = normalize(viewerAt - worldP);
    vec3 bounce = reflect(-toLight, n);

    float lit = max(dot(n, toLight), 0.0);
    vec3 colour = ambientRGB * baseRGB + lit * lightRGB * baseRGB;

    float shine = 0.0;
    if (lit > 0.0) {
        shine = pow(max(dot(bounce, toViewer), 0.0), hardness);
    }
    colour += shine * lightRGB * shineRGB;
    colourOut = vec4(colour, 1.0);
}
