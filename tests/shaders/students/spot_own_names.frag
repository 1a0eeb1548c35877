#version 330 core
// a student's spot light: the cone in a helper, the hard and the soft edge

in vec3 normalEye;
in vec3 posEye;

uniform vec3 lightPos;
uniform vec3 spotTarget;
uniform float cosCutoff;
uniform bool softEdge;
uniform vec3 lightColor;
uniform vec3 ambient;
uniform vec3 albedo;

out vec4 color;

float coneFactor(vec3 toFrag)
{
    vec3 axis = normalize(spotTarget - lightPos);
    float c = dot(axis, toFrag);
    float hard = c < cosCutoff ? 0.0 : 1.0;
    float soft = clamp((c - cosCutoff) / (1.0 - cosCutoff), 0.0, 1.0);
    return softEdge ? soft : hard;
}

void main()
{
    vec3 n = normalize(normalEye);
    vec3 l = normalize(lightPos - posEye);
    float lambert = max(dot(n, l), 0.0);
    float cone = coneFactor(normalize(posEye - lightPos));
    vec3 lit = ambient * albedo + cone * lambert * lightColor * albedo;
    color = vec4(lit, 1.0);
}
