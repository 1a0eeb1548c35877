// a textured surface, GLSL 1.10: the first texture unit's coordinates
uniform sampler2D colorMap;

void main()
{
    vec2 uv = gl_TexCoord[0].st;
    vec4 texColor = texture2D(colorMap, uv);
    gl_FragColor = texColor;
}
