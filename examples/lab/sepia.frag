uniform sampler2D tex;
void main()
{
    vec4 txt = texture2D(tex, gl_TexCoord[0].st);
    // Convert to grayscale using NTSC conversion weights
    float gray = dot(txt.rgb, vec3(0.299, 0.587, 0.114));
    vec4 sepia = vec4(gray * vec3(1.2, 1.0, 0.8), 1.0);
    gl_FragColor = sepia;
}
