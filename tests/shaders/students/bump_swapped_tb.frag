#version 330 core
// a student's bump-mapped, textured surface: own names; lit by the light its vertex stage moved into tangent space

in vec2 uv;
in vec3 tangentLight;

uniform sampler2D colorTex;
uniform sampler2D normalTex;
uniform vec3 ambientLight;

out vec4 fragColour;

vec3 unpackNormal(vec3 texel)
{
    return normalize((texel - 0.5) * 2.0);
}

void main()
{
    vec3 base = texture(colorTex, uv).rgb;
    vec3 n = unpackNormal(texture(normalTex, uv).rgb);
    vec3 l = normalize(tangentLight);
    float lambert = max(dot(l, n), 0.0);
    fragColour = vec4(ambientLight * base + lambert * base, 1.0);
}
