#version 330 core
// bump_map.frag written by hand in GLSL 3.30: its twin, for the same numbers.
uniform sampler2D BumpTex;
in vec4 passcolor;
in vec3 LightDir;
in vec4 texcoord0;
out vec4 fragColor;

void main()
{
    vec3 BumpNorm = vec3(texture(BumpTex, texcoord0.xy));
    BumpNorm = (BumpNorm - 0.5) * 2.0;
    vec3 lVec = normalize(LightDir);
    float diffuse = max(dot(lVec, BumpNorm), 0.0);
    fragColor = vec4(diffuse * passcolor.rgb, passcolor.w);
}
