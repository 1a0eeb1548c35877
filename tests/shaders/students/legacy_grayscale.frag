#version 110
// black and white: the texel's luminance in every channel
uniform sampler2D image;

void main()
{
    vec4 t = texture2D(image, gl_TexCoord[0].xy);
    float lum = dot(t.rgb, vec3(0.299, 0.587, 0.114));
    gl_FragColor = vec4(vec3(lum), t.a);
}
