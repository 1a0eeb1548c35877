#version 330 core
// Interpolation qualifiers; "sample" is an ordinary identifier before GLSL 4.00.

flat in int vMaterialId;
noperspective in vec2 vScreenUv;
centroid in vec3 vNormal;
smooth in vec4 vColor;

layout(location = 0) out vec4 fragColor;

uniform sampler2DArray uLayers;

void main()
{
    vec4 sample = texture(uLayers, vec3(vScreenUv, float(vMaterialId)));
    if (vMaterialId < 0)
        sample = vec4(1.0, 0.0, 1.0, 1.0);
    float sample2 = sample.a * 0.5;
    vec3 n = normalize(vNormal);
    float light = dot(n, normalize(vec3(0.3, 0.8, 0.5))) * 0.5 + 0.5;
    fragColor = vec4(sample.rgb * vColor.rgb * light, sample2 + vColor.a * 0.5);
}
